// Helpers over a file's text shared by the report renderers. Private to src/report.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btcheck::report::detail {

// Where each line of a text starts, so that quoting a line is constant time: renderers quote one
// line per finding, and a scan from the top for each would make 50,000 findings quadratic.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = text.find('\n'); i != std::string_view::npos; i = text.find('\n', i + 1))
      starts_.push_back(i + 1);
  }

  // Line `line` (1-based) without its line break, or nullopt when there is none.
  std::optional<std::string_view> line(int line) const {
    if (line < 1 || static_cast<std::size_t>(line) > starts_.size()) return std::nullopt;
    const std::size_t start = starts_[static_cast<std::size_t>(line) - 1];
    if (start >= text_.size() && line > 1) return std::nullopt;  // past a final newline
    std::size_t stop = text_.find('\n', start);
    if (stop == std::string_view::npos) stop = text_.size();
    std::string_view out = text_.substr(start, stop - start);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    return out;
  }

 private:
  std::string_view text_;
  std::vector<std::size_t> starts_;
};

// The line indexes of a report's sources, each built the first time a finding quotes it.
template <typename Sources>
class SourceLines {
 public:
  explicit SourceLines(const Sources& sources) : sources_(sources) {}

  std::optional<std::string_view> line(const std::string& file, int line) {
    auto it = indexes_.find(file);
    if (it == indexes_.end()) {
      const auto source = sources_.find(file);
      if (source == sources_.end()) return std::nullopt;
      it = indexes_.emplace(file, LineIndex(source->second)).first;
    }
    return it->second.line(line);
  }

 private:
  const Sources& sources_;
  std::map<std::string, LineIndex, std::less<>> indexes_;
};

}  // namespace btcheck::report::detail
