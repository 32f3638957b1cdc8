// Reader for btcheck's JSON domain and task format (docs/domain-format.md).
//
// nlohmann-json alone loses what btcheck needs most: where each value was written, and the
// fact that a key was written twice (its DOM keeps the last one silently). So the text is
// parsed once through the SAX interface with an input iterator that counts consumed bytes;
// the handler builds the DOM itself, records the line:col of every value and key, rejects
// duplicate keys and caps nesting before any deep structure exists.
//
// The schema walk then reads the DOM and reports every problem at the value's own location.
// Formulas and effects are PDDL text inside JSON strings; they are parsed by the shared PDDL
// fragment parser with the string's position, so their errors point into the JSON file too.
//
// The location index is a vector in document (pre-order) order with each value's subtree
// size, not a map keyed by JSON pointer: the walk always knows a value's ordinal, and a
// pointer-keyed hash map cost about 150 bytes and 2 us per value, i.e. 5 GB and minutes for a
// hostile 64 MiB array of zeros.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {
namespace {

// Order-preserving DOM, so that "the first unknown key" is the first one in the file.
using Json = nlohmann::ordered_json;

constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;
// Far deeper than the format needs (5 levels) and far below where nlohmann's recursive
// copy/compare/dump overflow the stack (about 100,000 levels).
constexpr std::size_t kMaxDepth = 64;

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
  friend bool operator==(const CountingIterator& a, const CountingIterator& b) {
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
    const TextPos pos = lines_.at(start);
    if (const auto [it, fresh] = frame.seen.try_emplace(k, pos); !fresh) {
      return fail(start,
                  "duplicate key `" + k + "` (first at " + std::to_string(it->second.line) + ':' +
                      std::to_string(it->second.column) + ')',
                  "JSON parsers disagree on which value wins; keep exactly one");
    }
    frame.key = std::move(k);
    frame.key_pos = pos;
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
    std::unordered_map<std::string, TextPos> seen;  // objects: key -> where first written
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

  bool scalar(Json&& value) {
    place(std::move(value));
    return true;
  }

  bool open(Json&& container) {
    if (frames_.size() >= kMaxDepth) {
      return fail(token_start(), "JSON nesting is too deep (the limit is " +
                                     std::to_string(kMaxDepth) + " levels)");
    }
    const std::size_t ordinal = out_.index.size();
    Json* node = place(std::move(container));
    frames_.push_back(Frame{node, ordinal, {}, {}, {}});
    return true;
  }

  bool close() {
    const std::size_t ordinal = frames_.back().ordinal;
    out_.index[ordinal].size = static_cast<std::uint32_t>(out_.index.size() - ordinal);
    frames_.pop_back();
    last_end_ = consumed_;
    return true;
  }

  bool fail(std::size_t offset, std::string message, std::string help = {}) {
    if (!problem_) problem_ = SaxProblem{offset, std::move(message), std::move(help)};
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

ParsedJson parse_json(const std::string& text, const std::string& file) {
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
        sax.problem().value_or(SaxProblem{consumed, "JSON syntax error", {}});
    throw InputError(location_of_offset(text, problem.offset, file), problem.message, problem.help);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// PDDL text embedded in JSON strings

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

  void remap(SourceLocation& where) const { where = map(where); }
  void remap(Term& term) const { remap(term.where); }
  void remap(Parameter& param) const { remap(param.where); }
  void remap(AtomTemplate& atom) const {
    remap(atom.where);
    for (auto& t : atom.args)
      remap(t);
  }
  void remap(Formula& f) const {
    remap(f.where);
    for (auto& t : f.args)
      remap(t);
    for (auto& v : f.variables)
      remap(v);
    for (auto& c : f.children)
      remap(c);
  }
  void remap(Effect& e) const {
    remap(e.where);
    for (auto& v : e.forall)
      remap(v);
    remap(e.condition);
    for (auto& a : e.add)
      remap(a);
    for (auto& a : e.del)
      remap(a);
  }
  void remap(GroundAtom& atom) const { remap(atom.where); }

 private:
  SourceLocation start_;
  std::vector<int> columns_;  // raw column offset of each decoded code point (and of the end)
  std::vector<std::size_t> line_starts_;  // code point index where each decoded line starts
};

// Runs a fragment parser on embedded text and moves every location it produced, including
// those of its errors, onto the raw file.
template <typename Parse>
auto parse_embedded(const EmbeddedText& text, Parse&& parse) {
  if (!text.needs_mapping()) return parse();
  try {
    auto result = parse();
    if constexpr (std::is_same_v<decltype(result), std::vector<Effect>>) {
      for (auto& e : result)
        text.remap(e);
    } else {
      text.remap(result);
    }
    return result;
  } catch (const InputError& error) {
    throw InputError(text.map(error.where()), error.message(), error.help());
  }
}

// ---------------------------------------------------------------------------------------------
// Schema walk

std::string_view type_name(const Json& v) {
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
        throw InputError(key_of(member),
                         "unknown key `" + member.label + "` in " + std::string(what) +
                             did_you_mean(member.label, names),
                         help);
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

// ---------------------------------------------------------------------------------------------
// Domain

class DomainReader {
 public:
  explicit DomainReader(const Walker& w) : w_(w) {}

  Domain read() const {
    const auto root =
        w_.object(w_.root(), "a domain file",
                  {"domain", "description", "types", "constants", "predicates", "conditions",
                   "actions", "events", "queries", "predicates_are_conditions"});
    Domain d;
    d.name = w_.string(w_.require(root, "domain", "a domain file"));
    if (d.name.empty()) w_.fail(*root.get("domain"), "`domain` must not be empty");
    d.description = w_.optional_string(root, "description");
    for (const auto& n : w_.optional_array(root, "types"))
      d.types.push_back(type(n));
    for (const auto& n : w_.optional_array(root, "constants")) {
      d.constants.push_back(object_decl(n, "a constant"));
    }
    for (const auto& n : w_.optional_array(root, "predicates")) {
      d.predicates.push_back(predicate(n));
    }
    for (const auto& n : w_.optional_array(root, "conditions")) {
      d.conditions.push_back(condition(n));
    }
    for (const auto& n : w_.optional_array(root, "actions"))
      d.actions.push_back(action(n));
    for (const auto& n : w_.optional_array(root, "events"))
      d.events.push_back(event(n));
    for (const auto& n : w_.optional_array(root, "queries"))
      d.queries.push_back(query(n));
    d.predicates_are_conditions = w_.optional_bool(root, "predicates_are_conditions", false);
    d.source_file = w_.file();
    return d;
  }

 private:
  TypeDecl type(const Node& node) const {
    const auto obj = w_.object(node, "a type", {"name", "parent"});
    TypeDecl t;
    t.name = w_.name(obj, "a type");
    t.where = w_.at(*obj.get("name"));
    t.parent = w_.optional_string(obj, "parent");
    return t;
  }

  ObjectDecl object_decl(const Node& node, std::string_view what) const {
    const auto obj = w_.object(node, what, {"name", "type"});
    ObjectDecl o;
    o.name = w_.name(obj, what);
    o.where = w_.at(*obj.get("name"));
    o.type = w_.optional_string(obj, "type", "object");
    return o;
  }

  // `untyped` is what a parameter without "type" accepts: objects, or strings for a query.
  std::vector<Parameter> params(const Walker::Object& owner,
                                std::string_view untyped = "object") const {
    std::vector<Parameter> out;
    for (const auto& node : w_.optional_array(owner, "params")) {
      const auto obj = w_.object(node, "a parameter", {"name", "type"});
      Parameter p;
      p.name = w_.name(obj, "a parameter");
      p.where = w_.at(*obj.get("name"));
      p.type = w_.optional_string(obj, "type", std::string(untyped));
      out.push_back(std::move(p));
    }
    return out;
  }

  Formula formula(const Walker::Object& obj, std::string_view key) const {
    const auto node = obj.get(key);
    if (!node) return Formula::truth();
    const std::string text = w_.string(*node);
    const EmbeddedText embedded = w_.embedded(*node, text);
    return parse_embedded(embedded, [&] { return parse_formula_text(text, embedded.start()); });
  }

  std::vector<Effect> effects(const Walker::Object& obj) const {
    const auto node = obj.get("effect");
    if (!node) return {};  // "(and)": no change
    const std::string text = w_.string(*node);
    const EmbeddedText embedded = w_.embedded(*node, text);
    return parse_embedded(embedded, [&] { return parse_effect_text(text, embedded.start()); });
  }

  Predicate predicate(const Node& node) const {
    const auto obj = w_.object(node, "a predicate", {"name", "params", "description"});
    Predicate p;
    p.name = w_.name(obj, "a predicate");
    p.where = w_.at(*obj.get("name"));
    p.params = params(obj);
    p.description = w_.optional_string(obj, "description");
    return p;
  }

  Condition condition(const Node& node) const {
    const auto obj = w_.object(node, "a condition", {"name", "description", "params", "formula"});
    Condition c;
    c.name = w_.name(obj, "a condition");
    c.where = w_.at(*obj.get("name"));
    c.description = w_.optional_string(obj, "description");
    c.params = params(obj);
    // No default: a condition that tests nothing would make every check pass vacuously.
    w_.require(obj, "formula", "a condition");
    c.formula = formula(obj, "formula");
    return c;
  }

  FailureOutcome failure_outcome(const Node& node) const {
    const auto obj = w_.object(node, "a failure outcome", {"name", "description", "effect"});
    FailureOutcome f;
    f.name = w_.name(obj, "a failure outcome");
    f.where = w_.at(*obj.get("name"));
    f.description = w_.optional_string(obj, "description");
    f.effects = effects(obj);
    return f;
  }

  Action action(const Node& node) const {
    const auto obj = w_.object(node, "an action",
                               {"name", "description", "params", "precondition", "effect",
                                "duration", "failure_outcomes"});
    Action a;
    a.name = w_.name(obj, "an action");
    a.where = w_.at(*obj.get("name"));
    a.description = w_.optional_string(obj, "description");
    a.params = params(obj);
    a.precondition = formula(obj, "precondition");
    a.effects = effects(obj);
    a.duration_ticks = w_.optional_count(obj, "duration", 0);
    for (const auto& n : w_.optional_array(obj, "failure_outcomes")) {
      a.failure_outcomes.push_back(failure_outcome(n));
    }
    return a;
  }

  ExogenousEvent event(const Node& node) const {
    const auto obj = w_.object(
        node, "an event", {"name", "description", "params", "guard", "effect", "max_occurrences"});
    ExogenousEvent e;
    e.name = w_.name(obj, "an event");
    e.where = w_.at(*obj.get("name"));
    e.description = w_.optional_string(obj, "description");
    e.params = params(obj);
    e.guard = formula(obj, "guard");
    e.effects = effects(obj);
    e.max_occurrences = w_.optional_count(obj, "max_occurrences", 1);
    return e;
  }

  // Answers are written as an object from argument to object name; their order and locations
  // are not kept (the model is a map), so validate() reports a bad answer at the query's name.
  Query query(const Node& node) const {
    const auto obj =
        w_.object(node, "a query", {"name", "description", "params", "returns", "answers"});
    Query q;
    q.name = w_.name(obj, "a query");
    q.where = w_.at(*obj.get("name"));
    q.description = w_.optional_string(obj, "description");
    q.params = params(obj, "string");
    q.returns = w_.optional_string(obj, "returns", "object");
    if (const auto answers = obj.get("answers")) {
      if (!answers->value->is_object()) {
        w_.fail(*answers,
                "`answers` must be an object, got " + std::string(type_name(*answers->value)));
      }
      w_.for_each_child(*answers, [&](const Node& answer) {
        if (!answer.value->is_string()) {
          w_.fail(answer, "answer `" + answer.label + "` must be an object name (a string), got " +
                              std::string(type_name(*answer.value)));
        }
        q.answers.emplace(answer.label, answer.value->get<std::string>());
      });
    }
    return q;
  }

  const Walker& w_;
};

// ---------------------------------------------------------------------------------------------
// Task

class TaskReader {
 public:
  TaskReader(const Walker& w, const Domain& domain) : w_(w), domain_(domain) {}

  Task read() const {
    const auto root = w_.object(w_.root(), "a task file",
                                {"task", "domain", "description", "objects", "init", "unknown",
                                 "one_of", "goal", "blackboard"});
    Task t;
    const Node name = w_.require(root, "task", "a task file");
    t.name = w_.string(name);
    if (t.name.empty()) w_.fail(name, "`task` must not be empty");
    t.where = w_.at(name);
    if (const auto d = root.get("domain")) {
      const std::string domain_name = w_.string(*d);
      if (domain_name != domain_.name) {
        w_.fail(*d, "task `" + t.name + "` is for domain `" + domain_name +
                        "`, but the domain given is `" + domain_.name + "`");
      }
    }
    t.description = w_.optional_string(root, "description");
    for (const auto& n : w_.optional_array(root, "objects")) {
      const auto obj = w_.object(n, "an object", {"name", "type"});
      ObjectDecl o;
      o.name = w_.name(obj, "an object");
      o.where = w_.at(*obj.get("name"));
      o.type = w_.optional_string(obj, "type", "object");
      t.objects.push_back(std::move(o));
    }
    for (const auto& n : w_.optional_array(root, "init"))
      t.init.push_back(atom(n));
    for (const auto& n : w_.optional_array(root, "unknown"))
      t.unknown.push_back(atom(n));
    for (const auto& group : w_.optional_array(root, "one_of")) {
      if (!group.value->is_array()) {
        w_.fail(group, "each entry of `one_of` must be an array of atoms, got " +
                           std::string(type_name(*group.value)));
      }
      std::vector<GroundAtom> atoms;
      for (const auto& n : w_.array(group))
        atoms.push_back(atom(n));
      // Exactly one atom of an empty group cannot be true: the task would have no state.
      if (atoms.empty()) w_.fail(group, "a `one_of` group must list at least one atom");
      t.one_of.push_back(std::move(atoms));
    }
    if (const auto g = root.get("goal")) {
      const std::string text = w_.string(*g);
      const EmbeddedText embedded = w_.embedded(*g, text);
      t.goal = parse_embedded(embedded, [&] { return parse_formula_text(text, embedded.start()); });
    }
    if (const auto b = root.get("blackboard")) blackboard(*b, t.blackboard);
    t.source_file = w_.file();
    return t;
  }

 private:
  GroundAtom atom(const Node& node) const {
    const std::string text = w_.entry_string(node);
    const EmbeddedText embedded = w_.embedded(node, text);
    return parse_embedded(embedded, [&] { return parse_ground_atom(text, embedded.start()); });
  }

  void blackboard(const Node& node, std::map<std::string, std::string>& out) const {
    if (!node.value->is_object()) {
      w_.fail(node, "`blackboard` must be an object, got " + std::string(type_name(*node.value)));
    }
    w_.for_each_child(node, [&](const Node& entry) {
      const Json& value = *entry.value;
      if (value.is_string()) {
        out.emplace(entry.label, value.get<std::string>());
      } else if (value.is_boolean()) {
        out.emplace(entry.label, value.get<bool>() ? "true" : "false");
      } else if (value.is_number()) {
        out.emplace(entry.label, w_.number_text(entry));
      } else {
        w_.fail(entry, "blackboard value `" + entry.label +
                           "` must be a string, number or boolean, got " +
                           std::string(type_name(value)));
      }
    });
  }

  const Walker& w_;
  const Domain& domain_;
};

// Reads a whole file, refusing more than the size cap without reading it all.
std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(SourceLocation{path, 0, 0}, "cannot read `" + path + "`: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path, 0, 0},
                     "cannot open `" + path + "`: " + std::generic_category().message(errno));
  }
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) {
      throw InputError(SourceLocation{path, 0, 0}, "file is too large (more than 64 MiB)");
    }
  }
  if (in.bad()) throw InputError(SourceLocation{path, 0, 0}, "cannot read `" + path + "`");
  return text;
}

}  // namespace

Domain parse_domain_json(const std::string& text, const std::string& file_name) {
  const Walker walker(text, file_name, parse_json(text, file_name));
  Domain domain = DomainReader(walker).read();
  validate(domain);
  return domain;
}

Domain load_domain_json(const std::string& path) {
  return parse_domain_json(read_file(path), path);
}

Task parse_task_json(const std::string& text, const std::string& file_name, const Domain& domain) {
  const Walker walker(text, file_name, parse_json(text, file_name));
  Task task = TaskReader(walker, domain).read();
  validate(task, domain);
  return task;
}

Task load_task_json(const std::string& path, const Domain& domain) {
  return parse_task_json(read_file(path), path, domain);
}

}  // namespace btcheck::domain
