// Helpers over a file's text shared by the report renderers. Private to src/report.
#pragma once

#include <optional>
#include <string_view>

namespace btcheck::report::detail {

// Line `line` (1-based) of `text` without its line break, or nullopt when there is none.
inline std::optional<std::string_view> line_of(std::string_view text, int line) {
  if (line < 1) return std::nullopt;
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) return std::nullopt;
    start = nl + 1;
  }
  if (start >= text.size() && line > 1) return std::nullopt;  // past a final newline
  std::size_t stop = text.find('\n', start);
  if (stop == std::string_view::npos) stop = text.size();
  std::string_view out = text.substr(start, stop - start);
  if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
  return out;
}

}  // namespace btcheck::report::detail
