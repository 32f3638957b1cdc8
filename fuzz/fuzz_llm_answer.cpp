// LLM answers: codebt::extract_code, which never throws for a bad response (its problems are
// findings). The first byte picks the file name (bit 0: `answer.py`, raw code; otherwise
// `answer.json`) and bit 1 whether a domain checks an API selection
// (fixtures/codebt/serve/domain.json). Every position it gives is mapped back into the file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "btcheck/codebt/response.hpp"
#include "btcheck/domain/load.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {
const char* const kDomain = "fixtures/codebt/serve/domain.json";
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::repository_domain(kDomain);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string text = fuzz::text_of(data + 1, size - 1);
  const std::string file = (mode & 1) ? "answer.py" : "answer.json";
  const domain::Domain* domain = (mode & 2) ? &fuzz::repository_domain(kDomain) : nullptr;
  codebt::ExtractedCode code;
  // extract_code documents that it never throws: an InputError is a finding as well.
  try {
    code = codebt::extract_code(text, file, domain);
  } catch (const std::exception& e) {
    fuzz::finding(std::string("extract_code threw: ") + e.what());
  }
  // Map every line start and the end of every line of the code into the file.
  int line = 1, column = 1;
  for (char c : code.code) {
    if (c == '\n') {
      (void)code.map_to_file(line, column);
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++column;
    }
  }
  (void)code.map_to_file(line, column);
  (void)code.map_to_file(line + 1, 1);
  return 0;
}
