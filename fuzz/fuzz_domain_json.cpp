// The JSON domain and task reader: parse_domain_json on the input, and parse_task_json on the
// same input over a fixed domain (fixtures/json/kitchen.domain.json). The first byte picks which
// (bit 0: domain, bit 1: task; both when neither). A BeSimulator annotation's `annotates` is
// read from disk relative to a folder that does not exist.
#include <cstddef>
#include <cstdint>
#include <string>

#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {
const char* const kDomain = "fixtures/json/kitchen.domain.json";
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::repository_domain(kDomain);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::uint8_t mode = data[0] & 3;
  if (mode == 0) mode = 3;
  const std::string text = fuzz::text_of(data + 1, size - 1);
  if (mode & 1)
    fuzz::expect_input_error(
        [&] { (void)domain::parse_domain_json(text, "/nonexistent-btcheck-fuzz/domain.json"); });
  if (mode & 2)
    fuzz::expect_input_error([&] {
      (void)domain::parse_task_json(text, "/nonexistent-btcheck-fuzz/task.json",
                                    fuzz::repository_domain(kDomain));
    });
  return 0;
}
