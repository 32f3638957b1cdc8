// Located JSON parsing (located_json.hpp): the SAX handler that builds the DOM and the
// location index.
#include "json/located_json.hpp"

#include <algorithm>
#include <iterator>
#include <optional>

namespace btcheck::json {
namespace {

// ---------------------------------------------------------------------------------------------
// Locations

struct TextPos {
  std::size_t offset = 0;  // byte offset of the value's first character
  int line = 1;
  int column = 1;  // code points, as location_of_offset counts them
};

// Turns increasing byte offsets into line:col in total linear time; calling
// location_of_offset for each of a million values would be quadratic.
class LineCounter {
 public:
  explicit LineCounter(std::string_view text) : text_(text) {}

  TextPos at(std::size_t offset) {
    offset = std::min(offset, text_.size());
    for (; pos_.offset < offset; ++pos_.offset) {
      const auto c = static_cast<unsigned char>(text_[pos_.offset]);
      if (c == '\n') {
        ++pos_.line;
        pos_.column = 1;
      } else if ((c & 0xC0) != 0x80) {  // same rule as location_of_offset: skip continuations
        ++pos_.column;
      }
    }
    return pos_;
  }

 private:
  std::string_view text_;
  TextPos pos_;
};

// An input iterator over the text that publishes how many bytes the parser has consumed. The
// counter lives in the caller's frame (no global state); nlohmann copies the iterator.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, const char* base, std::size_t* consumed)
      : p_(p), base_(base), consumed_(consumed) {}

  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    *consumed_ = static_cast<std::size_t>(p_ - base_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  // Unused by nlohmann's adapter (it compares with !=), kept for a complete iterator.
  [[maybe_unused]] friend bool operator==(const CountingIterator& a, const CountingIterator& b) {
    return a.p_ == b.p_;
  }
  friend bool operator!=(const CountingIterator& a, const CountingIterator& b) {
    return a.p_ != b.p_;
  }

 private:
  const char* p_;
  const char* base_;
  std::size_t* consumed_;
};

std::string clean_syntax_message(const std::string& what) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error
  // while parsing value - invalid literal; last read: 'tru,'; expected ..." — the prefix
  // repeats the location we print anyway and "last read" can be long raw input.
  std::string msg = what;
  if (const auto colon = msg.find(": ");
      msg.rfind("[json.exception.", 0) == 0 && colon != std::string::npos) {
    msg.erase(0, colon + 2);
  }
  if (const auto last = msg.find("; last read: '"); last != std::string::npos) {
    const auto close = msg.find("'; ", last + 14);
    msg.erase(last, close == std::string::npos ? std::string::npos : close + 1 - last);
  }
  const std::string_view prefix = "syntax error while parsing ";
  if (msg.rfind(prefix, 0) == 0)
    msg = "JSON syntax error while parsing " + msg.substr(prefix.size());
  else
    msg = "JSON syntax error: " + msg;
  if (msg.size() > 200) msg = msg.substr(0, 200) + "...";
  return msg;
}

struct SaxProblem {
  std::size_t offset = 0;
  std::string message;
  std::string help;
  SourceLocation where;  // when known directly (a duplicate key), instead of `offset`
};

// Builds the DOM and the location index from SAX events, stopping (returning false) at the
// first duplicate key or excessive nesting so nothing deep or ambiguous is ever built.
class IndexingSax {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  IndexingSax(std::string_view text, const std::size_t& consumed, ParsedJson& out)
      : text_(text), consumed_(consumed), lines_(text), out_(out) {}

  const std::optional<SaxProblem>& problem() const { return problem_; }

  bool null() { return scalar(Json(nullptr)); }
  bool boolean(bool b) { return scalar(Json(b)); }
  bool number_integer(number_integer_t n) { return scalar(Json(n)); }
  bool number_unsigned(number_unsigned_t n) { return scalar(Json(n)); }
  bool number_float(number_float_t x, const string_t&) { return scalar(Json(x)); }
  bool string(string_t& s) { return scalar(Json(std::move(s))); }
  bool binary(binary_t&) { return fail(token_start(), "binary values are not JSON"); }

  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    const std::size_t start = token_start();
    Frame& frame = frames_.back();
    frame.key = std::move(k);
    frame.key_pos = lines_.at(start);
    last_end_ = consumed_;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::json::exception& ex) {
    if (ex.id == 406) {  // out_of_range: a number like 1e999 that lexed fine but overflows
      const std::size_t start = token_start();
      std::size_t end = start;
      while (end < text_.size() &&
             std::string_view("+-.0123456789eE").find(text_[end]) != std::string_view::npos &&
             end - start < 40) {
        ++end;
      }
      std::string shown(text_.substr(start, end - start));
      if (end - start == 40) shown += "...";
      return fail(start, "number `" + shown + "` is out of range");
    }
    return fail(syntax_error_offset(position, last_token, ex.what()),
                clean_syntax_message(ex.what()));
  }

 private:
  struct Frame {
    Json* node;
    std::size_t ordinal;  // of the container in the index
    std::string key;      // objects: the member being read and where its key is
    TextPos key_pos;
  };

  // Where the token just lexed begins. Between the end of the previous token and this one valid
  // JSON holds only whitespace and one `,` or `:` (a number's one-character lookahead can only
  // have consumed such a character or a closing bracket), so a forward scan finds it exactly.
  std::size_t token_start() const {
    std::size_t i = last_end_;
    if (i == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // nlohmann skips a UTF-8 BOM
    while (i < text_.size()) {
      const char c = text_[i];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != ',' && c != ':') break;
      ++i;
    }
    return i;
  }

  // nlohmann's position counts the characters read, the offending one included, so by itself
  // it names a token's last character. The first is the useful place for a token that lexed
  // fine but is out of place ("unexpected string literal") and for a misspelt literal; a bad
  // character inside a string or number is best named itself. nlohmann's token text runs from
  // the last string or number it started, so it is used only for those two kinds of token.
  std::size_t syntax_error_offset(std::size_t position, const std::string& token,
                                  std::string_view what) const {
    const std::size_t bad = position > 0 ? std::min(position - 1, text_.size()) : 0;
    const auto says = [&](std::string_view s) { return what.find(s) != std::string_view::npos; };
    if (says("- unexpected string literal") || says("- unexpected number literal")) {
      if (!token.empty() && token.size() <= position &&
          text_.substr(position - token.size(), token.size()) == token) {
        return position - token.size();
      }
      return bad;
    }
    // A whole literal ending at `position`, or a literal's prefix ending before `bad`.
    const bool whole = says("- unexpected true literal") || says("- unexpected false literal") ||
                       says("- unexpected null literal");
    if (!whole && !says("- invalid literal")) return bad;
    const std::size_t end = whole ? std::min(position, text_.size()) : bad;
    std::size_t best = whole ? bad : end;
    for (std::string_view literal : {"true", "false", "null"}) {
      for (std::size_t k = whole ? literal.size() : literal.size() - 1; k > 0; --k) {
        if (k <= end && text_.substr(end - k, k) == literal.substr(0, k) && end - k < best) {
          best = end - k;
          break;
        }
        if (whole) break;  // only the complete literal counts
      }
    }
    return best;
  }

  // Records the value's location and stores it in its parent; returns the stored value.
  Json* place(Json&& value) {
    if (out_.index.size() >= kMaxValues) {
      fail(token_start(), "the document has more than " + std::to_string(kMaxValues) +
                              " values, the JSON size limit (docs/limits.md)");
      return nullptr;
    }
    const TextPos pos = lines_.at(token_start());
    IndexEntry entry;
    entry.offset = static_cast<std::uint32_t>(pos.offset);
    entry.line = pos.line;
    entry.column = pos.column;
    last_end_ = consumed_;
    if (frames_.empty()) {
      out_.index.push_back(entry);
      out_.root = std::move(value);
      return &out_.root;
    }
    Frame& f = frames_.back();
    if (f.node->is_object()) {
      entry.key_line = f.key_pos.line;
      entry.key_column = f.key_pos.column;
      out_.index.push_back(entry);
      // Appending directly: ordered_map::operator[] searches linearly, which would make an
      // object with many keys quadratic. Keys are already known to be unique.
      auto* object = f.node->get_ptr<Json::object_t*>();
      object->emplace_back(f.key, std::move(value));
      return &object->back().second;
    }
    out_.index.push_back(entry);
    f.node->push_back(std::move(value));
    return &f.node->back();
  }

  bool scalar(Json&& value) { return place(std::move(value)) != nullptr; }

  bool open(Json&& container) {
    if (frames_.size() >= kMaxDepth) {
      return fail(token_start(), "JSON nesting is too deep (the limit is " +
                                     std::to_string(kMaxDepth) + " levels)");
    }
    const std::size_t ordinal = out_.index.size();
    Json* node = place(std::move(container));
    if (node == nullptr) return false;
    frames_.push_back(Frame{node, ordinal, {}, {}});
    return true;
  }

  bool close() {
    const Frame& frame = frames_.back();
    const std::size_t ordinal = frame.ordinal;
    out_.index[ordinal].size = static_cast<std::uint32_t>(out_.index.size() - ordinal);
    // Growth leaves up to half of a container unused; a finished one gives it back, so that
    // memory stays proportional to the values read (docs/limits.md gives the factor).
    if (frame.node->is_object()) {
      if (!unique_keys(frame)) return false;
      frame.node->get_ptr<Json::object_t*>()->shrink_to_fit();
    } else {
      frame.node->get_ptr<Json::array_t*>()->shrink_to_fit();
    }
    frames_.pop_back();
    last_end_ = consumed_;
    return true;
  }

  // Duplicate keys are found when their object is complete, by sorting its keys: a map of the
  // keys seen so far would cost more memory than the object itself.
  bool unique_keys(const Frame& frame) {
    // ordered_map is a vector of members underneath; index it as one.
    const Json::object_t::Container& members = *frame.node->get_ptr<const Json::object_t*>();
    if (members.size() < 2) return true;
    std::vector<std::uint32_t> order(members.size());
    for (std::uint32_t i = 0; i < order.size(); ++i)
      order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return members[a].first < members[b].first;
    });
    // The duplicate reported is the one written first: the smallest second occurrence.
    std::optional<std::pair<std::uint32_t, std::uint32_t>> first_duplicate;  // (first, again)
    for (std::size_t i = 1; i < order.size(); ++i)
      if (members[order[i]].first == members[order[i - 1]].first &&
          (!first_duplicate || order[i] < first_duplicate->second))
        first_duplicate = std::pair{order[i - 1], order[i]};
    if (!first_duplicate) return true;
    const IndexEntry& first = member_entry(frame, first_duplicate->first);
    const IndexEntry& again = member_entry(frame, first_duplicate->second);
    problem_ = SaxProblem{0,
                          "duplicate key `" + members[first_duplicate->second].first +
                              "` (first at " + std::to_string(first.key_line) + ':' +
                              std::to_string(first.key_column) + ')',
                          "JSON parsers disagree on which value wins; keep exactly one",
                          SourceLocation{{}, again.key_line, again.key_column}};
    return false;
  }

  // The index entry of the object's `member`-th value: children follow their parent in
  // document order, each subtree `size` entries long.
  const IndexEntry& member_entry(const Frame& frame, std::uint32_t member) const {
    std::size_t at = frame.ordinal + 1;
    for (std::uint32_t i = 0; i < member; ++i)
      at += out_.index[at].size;
    return out_.index[at];
  }

  bool fail(std::size_t offset, std::string message, std::string help = {}) {
    if (!problem_) problem_ = SaxProblem{offset, std::move(message), std::move(help), {}};
    return false;
  }

  std::string_view text_;
  const std::size_t& consumed_;
  std::size_t last_end_ = 0;
  LineCounter lines_;
  ParsedJson& out_;
  std::vector<Frame> frames_;
  std::optional<SaxProblem> problem_;
};

}  // namespace

ParsedJson parse_located_json(const std::string& text, const std::string& file) {
  if (text.size() > kMaxFileBytes) {
    throw InputError(
        SourceLocation{file, 0, 0},
        "file is too large (" + std::to_string(text.size()) + " bytes; the limit is 64 MiB)");
  }
  // nlohmann's lexer takes a NUL byte for the end of the input and would silently ignore
  // whatever follows it; JSON allows none anywhere (inside strings it must be escaped).
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(location_of_offset(text, nul, file),
                     "the file contains a NUL byte, which JSON does not allow");
  }
  ParsedJson out;
  std::size_t consumed = 0;
  IndexingSax sax(text, consumed, out);
  const char* base = text.data();
  bool ok = false;
  try {
    ok = Json::sax_parse(CountingIterator(base, base, &consumed),
                         CountingIterator(base + text.size(), base, &consumed), &sax);
  } catch (const nlohmann::json::exception& ex) {
    // sax_parse reports through parse_error; this is a safety net for anything else it throws.
    throw InputError(SourceLocation{file, 0, 0}, clean_syntax_message(ex.what()));
  }
  if (!ok || sax.problem()) {
    const SaxProblem problem =
        sax.problem().value_or(SaxProblem{consumed, "JSON syntax error", {}, {}});
    const SourceLocation where =
        problem.where.known() ? SourceLocation{file, problem.where.line, problem.where.column}
                              : location_of_offset(text, problem.offset, file);
    throw InputError(where, problem.message, problem.help);
  }
  return out;
}

}  // namespace btcheck::json
