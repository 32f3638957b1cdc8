// Lines and character columns of a UTF-8 text. Every query is O(1) or O(log n) after one
// linear pass, so that positions for every node and finding of a 50,000-line file stay linear
// in its size (scanning from the start of the text or of a line per query made them
// quadratic: a 1 MB line with 50,000 nodes, or 50,000 findings each quoting their code).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace btcheck::codebt {

class TextLines {
 public:
  explicit TextLines(std::string_view text);

  std::size_t line_count() const { return starts_.size(); }
  // The text of 1-based `line` without its line break; empty past the end.
  std::string_view line_text(int line) const;
  // Byte offset where 1-based `line` starts (the text's size past the end).
  std::size_t line_start(int line) const;

  // 1-based character column of the 0-based byte column `byte_column` on 1-based `line`.
  // Outside the text it is byte_column + 1, as for a position Python invented.
  int character_column(int line, long byte_column) const;
  // Byte offset of the 1-based (line, character column), clamped to the line's end.
  std::size_t offset_of(int line, int column) const;

 private:
  // Code points in text_[0, offset).
  std::size_t points_before(std::size_t offset) const;
  // The byte offset of the code point with index `point` (the text's size past the end).
  std::size_t offset_of_point(std::size_t point) const;

  std::string_view text_;
  std::vector<std::size_t> starts_;
  // Code points before every kStride-th byte; empty when the text is ASCII (bytes are points).
  std::vector<std::size_t> checkpoints_;
  static constexpr std::size_t kStride = 64;
};

}  // namespace btcheck::codebt
