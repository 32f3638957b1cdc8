// The Code-BT lint layer: codebt::lint_code over a fixed domain
// (fixtures/codebt/serve/domain.json), with CPython's parser embedded (started once, in
// LLVMFuzzerInitialize). The first byte picks: bit 0 the file is an LLM response
// (`answer.json`) rather than raw code (`plan.py`); bit 1 `allow_and_or`; bit 2 the text is two
// rounds split at a line `##ROUND`, the first a context round. A converted tree is written back
// as XML.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "btcheck/codebt/lint.hpp"
#include "btcheck/codebt/python.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/tree/tree.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {
const char* const kDomain = "fixtures/codebt/serve/domain.json";
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::repository_domain(kDomain);
  codebt::start_python();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string text = fuzz::text_of(data + 1, size - 1);
  const std::string file = (mode & 1) ? "answer.json" : "plan.py";
  std::vector<codebt::CodeFile> rounds;
  static const std::string kSeparator = "\n##ROUND\n";
  const std::size_t split = (mode & 4) ? text.find(kSeparator) : std::string::npos;
  if (split == std::string::npos) {
    rounds.push_back({file, text});
  } else {
    rounds.push_back({"round1.py", text.substr(0, split)});
    rounds.push_back({file, text.substr(split + kSeparator.size())});
  }
  codebt::CodeLintOptions options;
  options.program.allow_and_or = (mode & 2) != 0;
  codebt::CodeLintResult result;
  if (!fuzz::expect_input_error(
          [&] { result = codebt::lint_code(rounds, fuzz::repository_domain(kDomain), options); }))
    return 0;
  if (result.tree)
    fuzz::expect_input_error(
        [&] { (void)tree::write_tree_xml(*result.tree, tree::Dialect::btcpp_v4); });
  return 0;
}
