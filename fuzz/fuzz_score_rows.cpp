// Score datasets: score::parse_dataset (JSONL rows or a manifest array). Rows are read, not
// scored: scoring opens the files a row names.
#include <cstddef>
#include <cstdint>
#include <string>

#include "btcheck/score/score.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error([&] { (void)score::parse_dataset(text, "data/rows.jsonl"); });
  return 0;
}
