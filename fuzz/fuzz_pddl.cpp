// The PDDL reader: parse_domain_pddl on the input; when the input holds a second part after a
// line `;;;; problem`, that part is read by parse_task_pddl over the domain of the first part,
// or over fixtures/pddl/blocks.pddl when the first part is not a domain.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {
const char* const kDomain = "fixtures/pddl/blocks.pddl";
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::repository_domain(kDomain);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = fuzz::text_of(data, size);
  static const std::string kSeparator = "\n;;;; problem\n";
  const std::size_t split = input.find(kSeparator);
  const std::string domain_text = input.substr(0, split);
  std::optional<domain::Domain> read;
  fuzz::expect_input_error([&] { read = domain::parse_domain_pddl(domain_text, "domain.pddl"); });
  if (split == std::string::npos) {
    // A problem alone, over the fixed domain.
    fuzz::expect_input_error([&] {
      (void)domain::parse_task_pddl(domain_text, "problem.pddl", fuzz::repository_domain(kDomain));
    });
    return 0;
  }
  const std::string task_text = input.substr(split + kSeparator.size());
  fuzz::expect_input_error([&] {
    (void)domain::parse_task_pddl(task_text, "problem.pddl",
                                  read ? *read : fuzz::repository_domain(kDomain));
  });
  return 0;
}
