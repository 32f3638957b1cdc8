#include "codebt/text_lines.hpp"

#include <algorithm>

namespace btcheck::codebt {
namespace {

bool starts_point(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // not a UTF-8 continuation byte
}

}  // namespace

TextLines::TextLines(std::string_view text) : text_(text) {
  starts_.push_back(0);
  bool ascii = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts_.push_back(i + 1);
    if (static_cast<unsigned char>(text[i]) >= 0x80) ascii = false;
  }
  if (ascii) return;
  checkpoints_.reserve(text.size() / kStride + 1);
  std::size_t points = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i % kStride == 0) checkpoints_.push_back(points);
    if (starts_point(text[i])) ++points;
  }
  if (text.size() % kStride == 0) checkpoints_.push_back(points);
}

std::string_view TextLines::line_text(int line) const {
  if (line < 1 || static_cast<std::size_t>(line) > starts_.size()) return {};
  const std::size_t start = starts_[static_cast<std::size_t>(line) - 1];
  const std::size_t next = static_cast<std::size_t>(line) < starts_.size()
                               ? starts_[static_cast<std::size_t>(line)] - 1
                               : text_.size();
  return text_.substr(start, next - start);
}

std::size_t TextLines::line_start(int line) const {
  if (line < 1) return 0;
  if (static_cast<std::size_t>(line) > starts_.size()) return text_.size();
  return starts_[static_cast<std::size_t>(line) - 1];
}

std::size_t TextLines::points_before(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  if (checkpoints_.empty()) return offset;
  const std::size_t block = offset / kStride;
  std::size_t points = checkpoints_[block];
  for (std::size_t i = block * kStride; i < offset; ++i)
    if (starts_point(text_[i])) ++points;
  return points;
}

std::size_t TextLines::offset_of_point(std::size_t point) const {
  if (checkpoints_.empty()) return std::min(point, text_.size());
  // The last checkpoint at or before `point`, then at most kStride bytes forward.
  const auto after = std::upper_bound(checkpoints_.begin(), checkpoints_.end(), point);
  const std::size_t block = static_cast<std::size_t>(after - checkpoints_.begin()) - 1;
  std::size_t points = checkpoints_[block];
  std::size_t i = block * kStride;
  // Step to the start of the point-th code point: past `points` starts, then past its tail.
  for (; i < text_.size(); ++i) {
    if (starts_point(text_[i])) {
      if (points == point) return i;
      ++points;
    }
  }
  return text_.size();
}

int TextLines::character_column(int line, long byte_column) const {
  if (line < 1 || static_cast<std::size_t>(line) > starts_.size() || byte_column < 0)
    return static_cast<int>(byte_column) + 1;
  const std::size_t start = starts_[static_cast<std::size_t>(line) - 1];
  const std::size_t end = std::min(text_.size(), start + static_cast<std::size_t>(byte_column));
  return static_cast<int>(points_before(end) - points_before(start)) + 1;
}

std::size_t TextLines::offset_of(int line, int column) const {
  if (line < 1) return 0;
  if (static_cast<std::size_t>(line) > starts_.size()) return text_.size();
  const std::size_t start = line_start(line);
  const std::size_t end = start + line_text(line).size();
  const std::size_t point =
      points_before(start) + static_cast<std::size_t>(std::max(column, 1)) - 1;
  return std::min(offset_of_point(point), end);
}

}  // namespace btcheck::codebt
