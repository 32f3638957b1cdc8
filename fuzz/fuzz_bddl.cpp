// The BDDL reader: parse_bddl_task over a fixed base domain (the household domain,
// domains/household/domain.json). The first byte's bit 0 sets
// BddlOptions::declare_missing_predicates.
#include <cstddef>
#include <cstdint>
#include <string>

#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/load.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {
const char* const kDomain = "domains/household/domain.json";
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::repository_domain(kDomain);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  domain::BddlOptions options;
  options.declare_missing_predicates = (data[0] & 1) != 0;
  const std::string text = fuzz::text_of(data + 1, size - 1);
  fuzz::expect_input_error([&] {
    (void)domain::parse_bddl_task(text, "problem0.bddl", fuzz::repository_domain(kDomain), options);
  });
  return 0;
}
