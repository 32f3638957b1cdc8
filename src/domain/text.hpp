// Small text helpers of the domain readers and the validator, one copy for all: messages quote
// hostile names shortened, count arguments, and match keywords in any case. Private to
// src/domain.
#pragma once

#include <string>
#include <string_view>

namespace btcheck::domain {

// Hostile names can be megabytes long; messages show the start of them.
inline std::string shortened(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return text;
  std::size_t cut = kShown;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
    --cut;
  return text.substr(0, cut) + "...";
}

inline std::string quoted(const std::string& name) {
  return "`" + shortened(name) + "`";
}
inline std::string quoted_var(const std::string& name) {
  return "`?" + shortened(name) + "`";
}

inline std::string lower_ascii(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

inline std::string arguments(std::size_t n) {
  return n == 0 ? "no arguments" : n == 1 ? "1 argument" : std::to_string(n) + " arguments";
}

}  // namespace btcheck::domain
