// The BeSimulator task description reader: parse_besim_task.
#include <cstddef>
#include <cstdint>
#include <string>

#include "btcheck/domain/besim.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error([&] { (void)domain::parse_besim_task(text, "task.json"); });
  return 0;
}
