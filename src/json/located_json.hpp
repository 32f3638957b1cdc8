// Located JSON: parsing with nlohmann-json that keeps what btcheck needs most and nlohmann's DOM
// loses, namely where each value was written and the fact that a key was written twice (its
// DOM keeps the last one silently). Shared by the domain/task reader and the reader of LLM
// responses (Code-BT), so both report file:line:col alike.
//
// The text is parsed once through the SAX interface with an input iterator that counts consumed
// bytes; the handler builds the DOM itself, records the line:col of every value and key,
// rejects duplicate keys and caps nesting before any deep structure exists.
//
// The location index is a vector in document (pre-order) order with each value's subtree
// size, not a map keyed by JSON pointer: the walk always knows a value's ordinal, and a
// pointer-keyed hash map cost about 150 bytes and 2 us per value, i.e. 5 GB and minutes for a
// hostile 64 MiB array of zeros.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::json {

// Order-preserving DOM, so that "the first unknown key" is the first one in the file.
using Json = nlohmann::ordered_json;

inline constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;
// Far deeper than the format needs (5 levels) and far below where nlohmann's recursive
// copy/compare/dump overflow the stack (about 100,000 levels).
inline constexpr std::size_t kMaxDepth = 64;
// Values (scalars, arrays, objects) in one document. Parsing costs at most about 100 bytes per
// value (the DOM, its index and a string's own heap block), so this bounds memory at about
// 400 MiB whatever the shape; real files hold a few thousand (docs/limits.md).
inline constexpr std::size_t kMaxValues = std::size_t{1} << 22;

// One JSON value in document order. Offsets fit 32 bits because files are capped at 64 MiB.
struct IndexEntry {
  std::uint32_t offset = 0;  // of the value's first character
  std::int32_t line = 0;
  std::int32_t column = 0;
  std::int32_t key_line = 0;  // of the key introducing it, when it is an object member
  std::int32_t key_column = 0;
  std::uint32_t size = 1;  // values in its subtree, itself included: the next sibling's distance
};

struct ParsedJson {
  Json root;
  // A deque grows without copying, which keeps the peak memory of a huge file down.
  std::deque<IndexEntry> index;
};

// Parses `text` (the contents of `file`), throwing InputError at file:line:col on a syntax
// error, a duplicate key, nesting deeper than kMaxDepth, a NUL byte, a number out of range or
// a file larger than kMaxFileBytes.
ParsedJson parse_located_json(const std::string& text, const std::string& file);

// Maps locations reported on a decoded JSON string back to the raw file. Without escapes the
// two agree; with them ("\n" inside a multi-line formula, "\u00e9") every escape shortens the
// decoded text, and a "\n" makes the fragment parser think a new line started. JSON strings
// hold no raw line breaks, so every location maps onto the string's own line.
class EmbeddedText {
 public:
  // `raw` starts just after the opening quote; nlohmann has already validated the string.
  EmbeddedText(std::string_view raw, std::string_view decoded, SourceLocation start)
      : start_(std::move(start)) {
    const std::size_t first = raw.find_first_of("\\\"");
    if (first == std::string_view::npos || raw[first] != '\\') return;  // no escapes
    int raw_column = 0;
    std::size_t i = 0;
    while (i < raw.size() && raw[i] != '"') {
      columns_.push_back(raw_column);
      if (raw[i] == '\\') {
        std::size_t width = raw.substr(i + 1, 1) == "u" ? 6 : 2;
        // A surrogate pair (two \u escapes) decodes to a single code point.
        if (width == 6 && i + 12 <= raw.size() && (raw[i + 2] == 'd' || raw[i + 2] == 'D') &&
            std::string_view("89abAB").find(raw[i + 3]) != std::string_view::npos &&
            raw[i + 6] == '\\' && raw[i + 7] == 'u') {
          width = 12;
        }
        i += width;
        raw_column += static_cast<int>(width);
      } else {
        ++i;  // one code point: skip its continuation bytes
        while (i < raw.size() && (static_cast<unsigned char>(raw[i]) & 0xC0) == 0x80)
          ++i;
        ++raw_column;
      }
    }
    columns_.push_back(raw_column);
    // Where each line of the decoded text starts, in code points, counted as the fragment
    // parser counts them (a newline ends a line; other code points advance the column).
    line_starts_.push_back(0);
    std::size_t point = 0;
    for (std::size_t j = 0; j < decoded.size(); ++j) {
      const auto c = static_cast<unsigned char>(decoded[j]);
      if ((c & 0xC0) == 0x80) continue;
      ++point;
      if (c == '\n') line_starts_.push_back(point);
    }
  }

  const SourceLocation& start() const { return start_; }

  // O(1) per location, so remapping a big formula's every term stays linear.
  SourceLocation map(const SourceLocation& reported) const {
    if (columns_.empty() || reported.file != start_.file || !reported.known()) return reported;
    const std::size_t last_point = columns_.size() - 1;
    std::size_t point = 0;
    if (reported.line >= start_.line) {
      const auto line =
          std::min(static_cast<std::size_t>(reported.line - start_.line), line_starts_.size() - 1);
      const int first_column = line == 0 ? start_.column : 1;
      // A column past the line's end is clamped to its last position (its newline).
      const std::size_t line_end =
          line + 1 < line_starts_.size() ? line_starts_[line + 1] - 1 : last_point;
      const auto offset = static_cast<std::size_t>(std::max(0, reported.column - first_column));
      point = std::min({line_starts_[line] + offset, line_end, last_point});
    }
    return SourceLocation{start_.file, start_.line, start_.column + columns_[point]};
  }

  bool needs_mapping() const { return !columns_.empty(); }

 private:
  SourceLocation start_;
  std::vector<int> columns_;  // raw column offset of each decoded code point (and of the end)
  std::vector<std::size_t> line_starts_;  // code point index where each decoded line starts
};

// Schema walk

inline std::string_view type_name(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "number";
    case Json::value_t::string:
      return "string";
    case Json::value_t::array:
      return "array";
    case Json::value_t::object:
      return "object";
    default:
      return "binary";
  }
}

// A value in the document with its ordinal in the index; `label` names it in messages (its
// key, or the key of the array it is an entry of).
struct Node {
  const Json* value;
  std::size_t ordinal;
  std::string label;
};

class Walker {
 public:
  Walker(const std::string& text, const std::string& file, ParsedJson doc)
      : text_(text), file_(file), doc_(std::move(doc)) {}

  Node root() const { return Node{&doc_.root, 0, ""}; }
  const std::string& file() const { return file_; }

  SourceLocation at(const Node& node) const {
    const IndexEntry& e = doc_.index[node.ordinal];
    return SourceLocation{file_, e.line, e.column};
  }

  // The key introducing `node` when it is an object member, else the value itself.
  SourceLocation key_of(const Node& node) const {
    const IndexEntry& e = doc_.index[node.ordinal];
    if (e.key_line > 0) return SourceLocation{file_, e.key_line, e.key_column};
    return at(node);
  }

  // The members or elements of a container, in file order, with their ordinals.
  template <typename Visit>
  void for_each_child(const Node& node, Visit&& visit) const {
    std::size_t ordinal = node.ordinal + 1;
    if (node.value->is_object()) {
      for (const auto& [key, value] : node.value->items()) {
        visit(Node{&value, ordinal, key});
        ordinal += doc_.index[ordinal].size;
      }
    } else {
      for (const auto& element : *node.value) {
        visit(Node{&element, ordinal, node.label});
        ordinal += doc_.index[ordinal].size;
      }
    }
  }

  [[noreturn]] void fail(const Node& node, const std::string& message,
                         const std::string& help = {}) const {
    throw InputError(at(node), message, help);
  }

  // Checks that `node` is an object with only `allowed` keys (reporting the first stray key in
  // file order, with a suggestion) and returns its members by allowed key.
  class Object {
   public:
    std::optional<Node> get(std::string_view key) const {
      for (const auto& m : members_) {
        if (m.label == key) return m;
      }
      return std::nullopt;
    }
    const Node& self() const { return self_; }

   private:
    friend class Walker;
    Node self_;
    std::vector<Node> members_;
  };

  Object object(const Node& node, std::string_view what,
                std::initializer_list<std::string_view> allowed) const {
    return object(node, what, allowed,
                  [&](const Node& member, std::string message, std::string help) {
                    throw InputError(key_of(member), std::move(message), std::move(help));
                  });
  }

  // As above, but a stray key goes to `stray(member, message, help)` and is left out, for
  // formats whose own reader ignores keys it does not know (BeSimulator's tasks).
  template <typename Stray>
  Object object(const Node& node, std::string_view what,
                std::initializer_list<std::string_view> allowed, Stray&& stray) const {
    if (!node.value->is_object()) {
      fail(node, std::string(what) + " must be a JSON object, got " +
                     std::string(type_name(*node.value)));
    }
    Object out;
    out.self_ = node;
    for_each_child(node, [&](Node member) {
      bool known = false;
      for (auto a : allowed)
        known = known || a == member.label;
      if (!known) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        std::string help = "allowed keys: ";
        for (const auto& n : names) {
          help += (&n == &names.front() ? "" : ", ") + n;
        }
        stray(member,
              "unknown key `" + member.label + "` in " + std::string(what) +
                  did_you_mean(member.label, names),
              std::move(help));
        return;
      }
      out.members_.push_back(std::move(member));
    });
    return out;
  }

  Node require(const Object& obj, std::string_view key, std::string_view what) const {
    if (auto m = obj.get(key)) return *m;
    fail(obj.self(), "missing required key `" + std::string(key) + "` in " + std::string(what));
  }

  std::string string(const Node& node) const {
    if (!node.value->is_string()) {
      fail(node,
           "`" + node.label + "` must be a string, got " + std::string(type_name(*node.value)));
    }
    return node.value->get<std::string>();
  }

  std::string optional_string(const Object& obj, std::string_view key,
                              std::string fallback = {}) const {
    if (auto m = obj.get(key)) return string(*m);
    return fallback;
  }

  // Name syntax (non-empty, no `?`, spaces or parentheses) is validate()'s job, so that both
  // readers report it alike.
  std::string name(const Object& obj, std::string_view what) const {
    return string(require(obj, "name", what));
  }

  bool optional_bool(const Object& obj, std::string_view key, bool fallback) const {
    const auto m = obj.get(key);
    if (!m) return fallback;
    if (!m->value->is_boolean()) {
      fail(*m,
           "`" + m->label + "` must be true or false, got " + std::string(type_name(*m->value)));
    }
    return m->value->get<bool>();
  }

  int optional_count(const Object& obj, std::string_view key, int fallback) const {
    const auto m = obj.get(key);
    if (!m) return fallback;
    const Json& v = *m->value;
    const std::string expected = "`" + m->label + "` must be a non-negative integer, got ";
    if (v.is_number_unsigned()) {
      const auto n = v.get<std::uint64_t>();
      if (n > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
        fail(*m, "`" + m->label + "` is too large (at most " +
                     std::to_string(std::numeric_limits<int>::max()) + ")");
      }
      return static_cast<int>(n);
    }
    if (v.is_number()) fail(*m, expected + number_text(*m));  // negative or fractional
    fail(*m, expected + std::string(type_name(v)));
  }

  std::vector<Node> array(const Node& node) const {
    if (!node.value->is_array()) {
      fail(node,
           "`" + node.label + "` must be an array, got " + std::string(type_name(*node.value)));
    }
    std::vector<Node> out;
    out.reserve(node.value->size());
    for_each_child(node, [&](Node element) { out.push_back(std::move(element)); });
    return out;
  }

  std::vector<Node> optional_array(const Object& obj, std::string_view key) const {
    if (auto m = obj.get(key)) return array(*m);
    return {};
  }

  // An array entry that must be a string (atoms in a task).
  std::string entry_string(const Node& node) const {
    if (!node.value->is_string()) {
      fail(node, "each entry of `" + node.label + "` must be a string, got " +
                     std::string(type_name(*node.value)));
    }
    return node.value->get<std::string>();
  }

  // The number exactly as written: blackboard values keep their text ("1.50" stays "1.50").
  std::string number_text(const Node& node) const {
    const std::size_t start = offset_of(node);
    std::size_t end = start;
    while (end < text_.size() &&
           std::string_view("+-.0123456789eE").find(text_[end]) != std::string_view::npos) {
      ++end;
    }
    return text_.substr(start, end - start);
  }

  // The string value's text with the location of its first character (after the quote).
  EmbeddedText embedded(const Node& node, const std::string& decoded) const {
    SourceLocation start = at(node);
    ++start.column;  // the opening quote is one code point; strings hold no raw newlines
    const std::size_t raw = std::min(offset_of(node) + 1, text_.size());
    return EmbeddedText(std::string_view(text_).substr(raw), decoded, std::move(start));
  }

 private:
  std::size_t offset_of(const Node& node) const { return doc_.index[node.ordinal].offset; }

  const std::string& text_;
  const std::string& file_;
  ParsedJson doc_;
};

}  // namespace btcheck::json
