// The hash behind a record's `input_hash`: 64-bit FNV-1a over length-framed fields. It detects
// that a row or a file it names changed since an earlier run (--resume); it is not meant to
// resist someone forging a collision, which a dataset's author has no reason to do.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace btcheck::score {

class InputHash {
 public:
  // Each field is framed by its length, so that ("ab", "c") and ("a", "bc") differ.
  InputHash& add(std::string_view field) {
    add_number(field.size());
    bytes(field);
    return *this;
  }

  InputHash& add_number(std::uint64_t value) {
    for (int i = 0; i < 8; ++i)
      byte(static_cast<unsigned char>(value >> (8 * i)));
    return *this;
  }

  std::uint64_t value() const { return state_; }
  std::string hex() const { return fmt::format("{:016x}", state_); }

 private:
  void bytes(std::string_view text) {
    for (const char c : text)
      byte(static_cast<unsigned char>(c));
  }
  void byte(unsigned char c) {
    state_ ^= c;
    state_ *= 0x100000001b3ULL;  // the FNV-1a 64-bit prime
  }

  std::uint64_t state_ = 0xcbf29ce484222325ULL;  // the FNV-1a 64-bit offset basis
};

}  // namespace btcheck::score
