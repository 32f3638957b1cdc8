// Reads behaviour-tree XML (BehaviorTree.CPP formats 3 and 4, BeSimulator) into the tree model.
//
// tinyxml2 does the XML parsing, but it is not safe on hostile input by itself (see
// shared/notes/input-hazards.md): its duplicate-attribute check is quadratic, it fails past ~100
// nesting levels with a terse message, it accepts several root elements, text and stray end tags
// after the root, and it reports lines but no columns. So every file first goes through a linear
// lexical pre-scan that enforces the limits in ReadOptions before tinyxml2 sees the text, records
// the line and column of every start tag and attribute name (in text order, which is the order
// of a pre-order walk of tinyxml2's DOM), and remembers lexical facts that sharpen tinyxml2's
// error messages (where a mismatched end tag is, which element is never closed).
//
// Decisions, with the BehaviorTree.CPP 4.10 behaviour they were weighed against:
// - Content after the root element (a second top-level element, text, a stray end tag) is an
//   error "content after the root element"; BT.CPP silently uses the first root. So is text
//   before the root. Comments and processing instructions around the root are fine (XML allows
//   them).
// - <BehaviorTree> without ID: allowed when it is the only <BehaviorTree> of its file (BT.CPP
//   4.10 throws "The tag <BehaviorTree> must have the attribute [ID]" otherwise) and named
//   "BehaviorTree_<n>" like BT.CPP does, n counting ID-less trees in reading order.
// - Duplicate tree IDs are kept (a verifier reports them); TreeDocument::find_tree returns the
//   last, as BT.CPP's map does.
// - main_tree_to_execute of the first file wins (BT.CPP ignores the included files' attribute).
//   Without it: the only <BehaviorTree> of the first file; if the first file has none, the only
//   tree of all; otherwise none (the compile step decides).
// - <include path> is relative to the including file's directory (BT.CPP 4.10 does the same).
//   A file on the current include chain is a cycle (BT.CPP crashes on it). A file already read
//   through another include (a diamond) is not read again: re-reading would duplicate its trees
//   and a chain of diamonds would be exponential. ros_pkg is refused: btcheck has no ROS.
// - A second <TreeNodesModel> in one file is a structure problem (BT.CPP 4.10 refuses it); a
//   lenient reading still merges it. Unknown elements inside a node model (Groot's metadata)
//   are skipped unless they look like a misspelt port element.
// - Name translation (SequenceStar -> SequenceWithMemory ...) happens only in format-3 files
//   (<root> without BTCPP_format, or "3"); see btcpp_names.hpp.
#include <tinyxml2.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <unordered_map>

#include "btcheck/diagnostics/files.hpp"
#include "btcheck/tree/btcpp_names.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::tree {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

[[noreturn]] void fail(SourceLocation where, const std::string& message, std::string help = {}) {
  throw InputError(std::move(where), message, std::move(help));
}

std::string ticked(std::string_view s) {
  return '`' + std::string(s) + '`';
}

bool is_xml_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_ascii_alpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
// tinyxml2's own name rules (XMLUtil::IsNameStartChar / IsNameChar), so that the pre-scan sees the
// same tags tinyxml2 does: every byte >= 0x80 counts as a name character.
bool is_name_start(char c) {
  return static_cast<unsigned char>(c) >= 0x80 || is_ascii_alpha(c) || c == ':' || c == '_';
}
bool is_name_char(char c) {
  return is_name_start(c) || (c >= '0' && c <= '9') || c == '.' || c == '-';
}

bool is_true(std::string_view value) {
  return parse_btcpp_bool(value) == true;
}

std::string trimmed(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_xml_space(s[b]))
    ++b;
  while (e > b && is_xml_space(s[e - 1]))
    --e;
  return std::string(s.substr(b, e - b));
}

struct Position {
  int line = 0;
  int column = 0;
};

// Line and column of increasing byte offsets in one pass (location_of_offset would rescan the text
// from the start for every element: quadratic on big files).
class PositionTracker {
 public:
  PositionTracker(std::string_view text, std::size_t start) : text_(text), pos_(start) {}

  Position at(std::size_t offset) {
    for (; pos_ < offset && pos_ < text_.size(); ++pos_) {
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '\n') {  // tinyxml2 counts lines by '\n' too
        ++line_;
        column_ = 1;
      } else if ((c & 0xC0) != 0x80) {  // columns count code points, not UTF-8 continuation bytes
        ++column_;
      }
    }
    return {line_, column_};
  }

 private:
  std::string_view text_;
  std::size_t pos_;
  int line_ = 1;
  int column_ = 1;
};

// ------------------------------------------------------------------------------------------------
// Pre-scan

struct TagRecord {
  std::string_view name;
  Position at;
  std::uint32_t first_attribute = 0;
  std::uint32_t attribute_count = 0;
};

struct PreScan {
  std::vector<TagRecord> tags;          // every start tag, in text order
  std::vector<Position> attributes;     // attribute-name positions, tag after tag
  std::optional<Position> before_root;  // first text before the root element
  bool before_root_is_bracket = false;  // ... is "]": the tail of a DOCTYPE internal subset
  std::optional<Position> after_root;   // first element, text or end tag after the root closed
  std::optional<Position> root_end;     // the root's end tag (or its start tag, if self-closing)
  struct Mismatch {
    std::uint32_t open_tag;
    Position close_at;
    std::string close_name;
  };
  std::optional<Mismatch> mismatch;       // first end tag that does not close the innermost element
  std::optional<std::uint32_t> unclosed;  // innermost element still open at the end of the text
};

// Linear in the text size. Throws InputError when a limit of `options` is exceeded; everything
// else that is malformed is left for tinyxml2 to report.
PreScan pre_scan(std::string_view text, std::size_t start, const std::string& file,
                 const ReadOptions& options) {
  PreScan scan;
  PositionTracker track(text, start);
  std::vector<std::uint32_t> open;  // tags not closed yet (at most max_depth of them)
  bool root_seen = false, root_done = false;
  const std::size_t n = text.size();
  std::size_t i = start;
  auto skip_past = [&](std::string_view terminator, std::size_t from) {
    const std::size_t j = text.find(terminator, from);
    i = j == std::string_view::npos ? n : j + terminator.size();
  };
  auto note_outside = [&](std::size_t offset) {  // something other than a comment/PI at top level
    if (!root_seen) {
      if (!scan.before_root) {
        scan.before_root = track.at(offset);
        scan.before_root_is_bracket = text[offset] == ']';
      }
    } else if (root_done && !scan.after_root) {
      scan.after_root = track.at(offset);
    }
  };

  while (i < n) {
    if (text[i] != '<') {
      std::size_t j = text.find('<', i);
      if (j == std::string_view::npos) j = n;
      if (open.empty()) {
        std::size_t k = i;
        while (k < j && is_xml_space(text[k]))
          ++k;
        if (k < j) note_outside(k);
      }
      i = j;
      continue;
    }
    const std::string_view rest = text.substr(i);
    // The same constructs, in the same order, as tinyxml2's XMLDocument::Identify.
    if (rest.starts_with("<?")) {
      skip_past("?>", i + 2);
    } else if (rest.starts_with("<!--")) {
      skip_past("-->", i + 4);
    } else if (rest.starts_with("<![CDATA[")) {
      skip_past("]]>", i + 9);
    } else if (rest.starts_with("<!")) {
      skip_past(">", i + 2);  // tinyxml2 ends <!DOCTYPE ...> at the first '>' too
    } else if (rest.starts_with("</")) {
      std::size_t k = i + 2;
      while (k < n && is_name_char(text[k]))
        ++k;
      const std::string_view name = text.substr(i + 2, k - i - 2);
      if (open.empty()) {
        note_outside(i);
      } else {
        if (scan.tags[open.back()].name != name && !scan.mismatch)
          scan.mismatch = PreScan::Mismatch{open.back(), track.at(i), std::string(name)};
        open.pop_back();
        if (open.empty()) {
          root_done = true;
          scan.root_end = track.at(i);
        }
      }
      skip_past(">", k);
    } else if (i + 1 < n && is_name_start(text[i + 1])) {
      const bool top_level = open.empty();
      if (top_level) {
        if (root_done && !scan.after_root) scan.after_root = track.at(i);
        root_seen = true;
      }
      TagRecord tag;
      tag.at = track.at(i);
      tag.first_attribute = static_cast<std::uint32_t>(scan.attributes.size());
      std::size_t k = i + 1;
      while (k < n && is_name_char(text[k]))
        ++k;
      tag.name = text.substr(i + 1, k - i - 1);
      const std::size_t depth = open.size() + 1;
      if (depth > static_cast<std::size_t>(std::max(options.max_depth, 1)))
        fail({file, tag.at.line, tag.at.column},
             "nesting deeper than " + std::to_string(options.max_depth) +
                 " elements (<root> and <BehaviorTree> included)",
             "btcheck parses XML with tinyxml2 9 (Debian 12), which reads at most 98 nested "
             "elements; BehaviorTree.CPP 4 loads trees up to 256 deep with its own copy. Move "
             "deep parts into <SubTree>s (each SubTree starts its own nesting)");
      bool self_closing = false;
      while (k < n) {
        const char c = text[k];
        if (is_xml_space(c)) {
          ++k;
        } else if (c == '>') {
          ++k;
          break;
        } else if (c == '/') {
          ++k;
          if (k < n && text[k] == '>') {
            self_closing = true;
            ++k;
            break;
          }
        } else if (is_name_start(c)) {
          const Position at = track.at(k);
          while (k < n && is_name_char(text[k]))
            ++k;
          if (++tag.attribute_count > options.max_attributes_per_element)
            fail({file, tag.at.line, tag.at.column},
                 "element " + ticked("<" + std::string(tag.name) + ">") + " has more than " +
                     std::to_string(options.max_attributes_per_element) + " attributes");
          scan.attributes.push_back(at);
          while (k < n && is_xml_space(text[k]))
            ++k;
          if (k < n && text[k] == '=') {
            ++k;
            while (k < n && is_xml_space(text[k]))
              ++k;
            if (k < n && (text[k] == '"' || text[k] == '\'')) {
              const std::size_t q = text.find(text[k], k + 1);
              k = q == std::string_view::npos ? n : q + 1;
            }
          }
        } else if (c == '<') {
          break;  // the tag never ended; tinyxml2 reports it, and the '<' is lexed next
        } else {
          ++k;  // garbage inside a tag; tinyxml2 reports it
        }
      }
      scan.tags.push_back(tag);
      if (!self_closing) {
        open.push_back(static_cast<std::uint32_t>(scan.tags.size() - 1));
      } else if (top_level) {
        root_done = true;
        scan.root_end = tag.at;
      }
      i = k;
    } else {
      ++i;  // a '<' that starts nothing; tinyxml2 reports it
    }
  }
  if (!open.empty()) scan.unclosed = open.back();
  return scan;
}

// ------------------------------------------------------------------------------------------------
// One parsed file

struct ElementPlace {
  Position at;
  std::uint32_t first_attribute = 0;
  std::uint32_t attribute_count = 0;  // 0 when the pre-scan disagrees: attributes get `at`
};

struct ParsedFile {
  std::string display;  // the path as shown in messages
  std::string text;
  std::size_t start = 0;  // after a UTF-8 byte-order mark
  PreScan scan;
  tinyxml2::XMLDocument xml{true, tinyxml2::PRESERVE_WHITESPACE};
  std::unordered_map<const XMLElement*, ElementPlace> places;
  bool exact = false;  // pre-scan and tinyxml2 agree on every element

  SourceLocation at(Position p) const { return {display, p.line, p.column}; }
  SourceLocation where(const XMLElement* e) const {
    const auto it = places.find(e);
    if (it == places.end()) return {display, e->GetLineNum(), 0};
    return at(it->second.at);
  }
  SourceLocation where(const XMLElement* e, std::size_t attribute) const {
    const auto it = places.find(e);
    if (it == places.end()) return {display, e->GetLineNum(), 0};
    if (attribute >= it->second.attribute_count) return at(it->second.at);
    return at(scan.attributes[it->second.first_attribute + attribute]);
  }
};

std::vector<const XMLElement*> elements_in_preorder(const tinyxml2::XMLDocument& xml) {
  std::vector<const XMLElement*> out;
  const XMLElement* e = xml.FirstChildElement();
  while (e != nullptr) {
    out.push_back(e);
    if (const XMLElement* child = e->FirstChildElement()) {
      e = child;
      continue;
    }
    while (e != nullptr) {
      if (const XMLElement* next = e->NextSiblingElement()) {
        e = next;
        break;
      }
      const tinyxml2::XMLNode* parent = e->Parent();
      e = parent != nullptr ? parent->ToElement() : nullptr;
    }
  }
  return out;
}

std::size_t child_count(const XMLElement* e) {
  std::size_t count = 0;
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
    ++count;
  return count;
}

std::size_t attribute_count(const XMLElement* e) {
  std::size_t count = 0;
  for (const auto* a = e->FirstAttribute(); a != nullptr; a = a->Next())
    ++count;
  return count;
}

// Gives every element its place. Normally the k-th element of a pre-order walk is the k-th start
// tag of the pre-scan; if the two ever disagree (a lexing difference), columns are found the way a
// person would: the element's "<name" on its line, scanning forward from the previous element.
void place_elements(ParsedFile& file) {
  const auto elements = elements_in_preorder(file.xml);
  const auto& tags = file.scan.tags;
  file.exact = elements.size() == tags.size();
  for (std::size_t k = 0; file.exact && k < elements.size(); ++k)
    file.exact =
        tags[k].name == elements[k]->Name() && tags[k].at.line == elements[k]->GetLineNum();
  file.places.reserve(elements.size());
  if (file.exact) {
    for (std::size_t k = 0; k < elements.size(); ++k) {
      const bool same_count = attribute_count(elements[k]) == tags[k].attribute_count;
      file.places[elements[k]] = {tags[k].at, tags[k].first_attribute,
                                  same_count ? tags[k].attribute_count : 0};
    }
    return;
  }
  std::vector<std::size_t> line_starts{file.start};
  for (std::size_t i = file.start; i < file.text.size(); ++i)
    if (file.text[i] == '\n') line_starts.push_back(i + 1);
  const std::string_view text = file.text;
  std::size_t cursor = file.start;
  for (const XMLElement* e : elements) {
    const int line = e->GetLineNum();
    Position at{line, 0};
    if (line >= 1 && static_cast<std::size_t>(line) <= line_starts.size()) {
      const std::size_t begin = line_starts[line - 1];
      const std::size_t end =
          static_cast<std::size_t>(line) < line_starts.size() ? line_starts[line] : text.size();
      const std::string needle = std::string("<") + e->Name();
      for (std::size_t p = text.find(needle, std::max(cursor, begin));
           p != std::string_view::npos && p < end; p = text.find(needle, p + 1)) {
        const std::size_t after = p + needle.size();
        if (after < text.size() && is_name_char(text[after])) continue;
        at.column = location_of_offset(text.substr(begin, p - begin + 1), p - begin, {}).column;
        cursor = p + 1;
        break;
      }
    }
    file.places[e] = {at, 0, 0};
  }
}

std::string element_name_in(const char* error_str) {
  // tinyxml2's ErrorStr() ends with ": XMLElement name=<name>" for element and attribute errors.
  const std::string_view s = error_str != nullptr ? error_str : "";
  const std::string_view key = "XMLElement name=";
  const auto p = s.find(key);
  if (p == std::string_view::npos) return {};
  return trimmed(s.substr(p + key.size()));
}

// tinyxml2's error, in words, at the most precise place known.
[[noreturn]] void fail_malformed(const ParsedFile& file) {
  const auto& xml = file.xml;
  const auto& scan = file.scan;
  const int line = xml.ErrorLineNum();
  const SourceLocation at_line{file.display, line, 0};
  // The pre-scan's positioned facts first, unless they lie after content after the root (then
  // that content is the first problem).
  const auto& after = scan.after_root;
  auto before_after_root = [&](Position p) {
    return !after || p.line < after->line || (p.line == after->line && p.column < after->column);
  };
  if (xml.ErrorID() == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT && scan.mismatch &&
      before_after_root(scan.mismatch->close_at)) {
    const auto& open = scan.tags[scan.mismatch->open_tag];
    fail(file.at(scan.mismatch->close_at),
         "malformed XML: mismatched element: " + ticked("</" + scan.mismatch->close_name + ">") +
             " closes " + ticked("<" + std::string(open.name) + ">") + " (line " +
             std::to_string(open.at.line) + ")");
  }
  if (xml.ErrorID() == tinyxml2::XML_ERROR_PARSING && scan.unclosed &&
      before_after_root(scan.tags[*scan.unclosed].at)) {
    const auto& open = scan.tags[*scan.unclosed];
    fail(file.at(open.at), "malformed XML: element " + ticked("<" + std::string(open.name) + ">") +
                               " is never closed");
  }
  // tinyxml2 reports the line where the offending node starts, which is at or after the root's end.
  if (after && scan.root_end && line >= scan.root_end->line)
    fail(file.at(*after), "content after the root element",
         "an XML file has exactly one root element; BehaviorTree.CPP would silently ignore the "
         "rest");
  const std::string element = element_name_in(xml.ErrorStr());
  const std::string named = element.empty() ? std::string() : " " + ticked(element);
  switch (xml.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      fail(at_line, "malformed XML: mismatched element" + named);
    case tinyxml2::XML_ERROR_PARSING:
      fail(at_line, "malformed XML: a `<` that starts no element, or an unclosed element");
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      fail(at_line, "malformed XML: cannot read element" + named);
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      fail(at_line, "malformed XML: bad attribute in element" + named,
           "attributes need a quoted value (name=\"value\") and distinct names");
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      fail(at_line, "malformed XML: bad text");
    case tinyxml2::XML_ERROR_PARSING_CDATA:
      fail(at_line, "malformed XML: unterminated CDATA section");
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      fail(at_line, "malformed XML: unterminated comment");
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      fail(at_line, "malformed XML: bad `<?...?>` declaration");
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
      fail(at_line, "malformed XML: bad `<!...>` declaration");
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      fail({file.display, 0, 0}, "empty file: no XML element in it");
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      fail(at_line, "nesting deeper than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                        " elements (tinyxml2's limit)");
    default:
      fail(at_line, std::string("malformed XML: ") + xml.ErrorName());
  }
}

// Checks the raw text, pre-scans it and parses it. Throws InputError on anything unusable.
void parse_file(ParsedFile& file, const ReadOptions& options) {
  const std::string& text = file.text;
  if (text.size() > options.max_bytes)
    fail({file.display, 0, 0}, "file too large: more than " + std::to_string(options.max_bytes) +
                                   " bytes (the input size limit)");
  if (text.starts_with("\xEF\xBB\xBF")) file.start = 3;  // tinyxml2 skips the BOM too
  if (std::all_of(text.begin() + static_cast<std::ptrdiff_t>(file.start), text.end(), is_xml_space))
    fail({file.display, 0, 0}, "empty file");
  // tinyxml2 silently accepts NUL bytes after the root element, and a UTF-16 file is full of them.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    fail(location_of_offset(text, nul, file.display), "NUL byte in the file",
         "btcheck reads UTF-8 text; is this a binary or UTF-16 file?");
  file.scan = pre_scan(text, file.start, file.display, options);
  if (file.xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) fail_malformed(file);
  place_elements(file);
  // tinyxml2 accepts what XML forbids outside the root element; see the decisions at the top.
  int elements = 0;
  for (const tinyxml2::XMLNode* n = file.xml.FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (const XMLElement* e = n->ToElement()) {
      if (++elements == 2)
        fail(file.where(e),
             "content after the root element: a second root element " +
                 ticked("<" + std::string(e->Name()) + ">"),
             "an XML file has exactly one root element; BehaviorTree.CPP would silently ignore "
             "the rest");
    } else if (const tinyxml2::XMLText* t = n->ToText()) {
      const std::string_view value = t->Value() != nullptr ? t->Value() : "";
      if (std::all_of(value.begin(), value.end(), is_xml_space)) continue;
      const SourceLocation where = elements == 0 && file.scan.before_root
                                       ? file.at(*file.scan.before_root)
                                       : SourceLocation{file.display, t->GetLineNum(), 0};
      if (elements > 0) fail(where, "content after the root element");
      if (file.scan.before_root_is_bracket)
        fail(where, "DOCTYPE internal subsets are not supported");
      fail(where, "text before the root element");
    }
  }
  if (elements == 0) fail({file.display, 0, 0}, "empty file: no XML element in it");
  // A stray end tag after the root leaves no trace in tinyxml2's DOM; trust the pre-scan for it
  // only when it agrees with tinyxml2 on every element.
  if (file.exact && file.scan.after_root)
    fail(file.at(*file.scan.after_root), "content after the root element");
}

// ------------------------------------------------------------------------------------------------
// Files on disk

std::string canonical_key(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  return p.string();
}

// Through the project's capped reader: a huge file or a device that never ends (/dev/zero)
// cannot exhaust memory or time.
std::string read_text(const fs::path& path, const std::string& display, const SourceLocation& site,
                      const ReadOptions& options) {
  InputFileOptions read;
  read.what = "a tree file";
  read.max_bytes = options.max_bytes;
  read.blame = site;
  read.display = display;
  return read_input_file(path.string(), read);
}

// ------------------------------------------------------------------------------------------------
// The model

const std::vector<std::string>& root_children() {
  static const std::vector<std::string> names{"BehaviorTree", "TreeNodesModel", "include"};
  return names;
}

CategoryTag explicit_category(std::string_view tag) {
  if (tag == "Action") return CategoryTag::action;
  if (tag == "Condition") return CategoryTag::condition;
  if (tag == "Control") return CategoryTag::control;
  if (tag == "Decorator") return CategoryTag::decorator;
  return CategoryTag::none;
}

// A node model's `children` (btcheck's extension): "2", "1..3" or "2.." into the model's
// min/max; false when it is none of these.
bool parse_child_counts(std::string_view text, NodeModel& model) {
  auto number = [](std::string_view digits, int* out) {
    if (digits.empty() || digits.size() > 6) return false;
    int value = 0;
    for (const char c : digits) {
      if (c < '0' || c > '9') return false;
      value = value * 10 + (c - '0');
    }
    *out = value;
    return true;
  };
  const std::size_t dots = text.find("..");
  int low = 0, high = -1;
  if (dots == std::string_view::npos) {
    if (!number(text, &low)) return false;
    high = low;
  } else {
    if (!number(text.substr(0, dots), &low)) return false;
    const std::string_view rest = text.substr(dots + 2);
    if (!rest.empty() && (!number(rest, &high) || high < low)) return false;
  }
  model.min_children = low;
  model.max_children = high;
  return true;
}

std::string attribute_or_empty(const XMLElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value != nullptr ? value : "";
}

class Loader {
 public:
  explicit Loader(const ReadOptions& options) : options_(options) {}

  TreeDocument load_path(const std::string& path) {
    const fs::path p(path);
    std::string text = read_text(p, path, {path, 0, 0}, options_);
    allow_includes_under(p);
    read_file(std::move(text), path, canonical_key(p), true);
    return std::move(doc_);
  }

  TreeDocument load_text(const std::string& text, const std::string& file_name) {
    const fs::path p = file_name.empty() ? fs::path("<input>") : fs::path(file_name);
    allow_includes_under(p);
    read_file(text, file_name, canonical_key(p), true);
    return std::move(doc_);
  }

 private:
  // The folders includes may resolve into: the first file's, and the caller's include roots.
  void allow_includes_under(const fs::path& first_file) {
    std::error_code ec;
    fs::path folder = first_file.parent_path();
    if (folder.empty()) folder = ".";
    include_roots_.push_back(fs::weakly_canonical(fs::absolute(folder, ec), ec));
    for (const std::string& root : options_.include_roots)
      include_roots_.push_back(fs::weakly_canonical(fs::absolute(root, ec), ec));
  }

  // True when `path`, after symbolic links, lies inside one of the include roots.
  bool inside_include_roots(const fs::path& path) const {
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) return false;
    for (const fs::path& root : include_roots_) {
      const auto r = std::mismatch(root.begin(), root.end(), real.begin(), real.end()).first;
      // A trailing empty component ("dir/") is a path that ends in a separator.
      if (r == root.end() || (std::next(r) == root.end() && r->empty())) return true;
    }
    return false;
  }

  void read_file(std::string text, const std::string& display, const std::string& key, bool top) {
    ParsedFile file;
    file.display = display;
    file.text = std::move(text);
    parse_file(file, options_);
    const XMLElement* root = file.xml.RootElement();
    const bool tree_file = top || std::string_view(root->Name()) == "root";
    if (tree_file) {
      doc_.files.push_back(display);
      if (options_.keep_texts) doc_.texts.emplace(display, file.text);
    }
    open_keys_.push_back(key);
    open_files_.push_back(display);
    if (std::string_view(root->Name()) == "root") {
      read_btcpp_root(file, root, top);
    } else if (top) {
      read_besimulator(file, root);
    } else {
      problem(ReadProblem::Kind::malformed_include, file.where(root),
              "an included file must have a <root> element, not " +
                  ticked("<" + std::string(root->Name()) + ">"));
    }
    open_keys_.pop_back();
    open_files_.pop_back();
    done_keys_.insert(key);
  }

  void read_btcpp_root(const ParsedFile& file, const XMLElement* root, bool top) {
    bool v3 = true;
    if (const char* format = root->Attribute("BTCPP_format")) {
      const std::string_view f = format;
      if (f == "4") {
        v3 = false;
      } else if (f != "3") {
        problem(ReadProblem::Kind::structure,
                file.where(root, attribute_index(root, "BTCPP_format")),
                "unsupported BTCPP_format " + ticked(f) + "; expected 3 or 4");
        v3 = false;  // lenient: read as the current format
      }
    }
    if (top) {
      doc_.dialect = v3 ? Dialect::btcpp_v3 : Dialect::btcpp_v4;
      doc_.where = file.where(root);
      if (const char* format = root->Attribute("BTCPP_format")) doc_.format_attribute = format;
      if (root->Attribute("main_tree_to_execute") != nullptr)
        doc_.main_tree_attribute = file.where(root, attribute_index(root, "main_tree_to_execute"));
    }
    int local_trees = 0;
    for (const XMLElement* e = root->FirstChildElement("BehaviorTree"); e != nullptr;
         e = e->NextSiblingElement("BehaviorTree"))
      ++local_trees;
    std::string last_local_id;
    const XMLElement* first_models = nullptr;
    for (const XMLElement* e = root->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string_view name = e->Name();
      if (name == "BehaviorTree") {
        if (read_tree(file, e, v3, local_trees)) last_local_id = doc_.trees.back().id;
      } else if (name == "TreeNodesModel") {
        if (first_models != nullptr)
          problem(ReadProblem::Kind::structure, file.where(e),
                  "a second <TreeNodesModel> (the first is at line " +
                      std::to_string(file.where(first_models).line) +
                      "): BehaviorTree.CPP 4.10 supports only one in a file",
                  "move its entries into the first <TreeNodesModel>");
        first_models = first_models ? first_models : e;
        read_models(file, e, v3);
      } else if (name == "include") {
        read_include(file, e);
      } else {
        problem(ReadProblem::Kind::structure, file.where(e),
                "unknown element " + ticked("<" + std::string(name) + ">") + " in <root>" +
                    did_you_mean(name, root_children()),
                "<root> holds <BehaviorTree>, <TreeNodesModel> and <include> elements");
      }
    }
    if (!top) return;
    if (const char* main = root->Attribute("main_tree_to_execute")) {
      doc_.main_tree = main;
    } else if (local_trees == 1) {
      doc_.main_tree = last_local_id;
    } else if (local_trees == 0 && doc_.trees.size() == 1) {
      doc_.main_tree = doc_.trees.front().id;
    }
  }

  static std::size_t attribute_index(const XMLElement* e, std::string_view name) {
    std::size_t i = 0;
    for (const auto* a = e->FirstAttribute(); a != nullptr; a = a->Next(), ++i)
      if (name == a->Name()) return i;
    return i;
  }

  // The one element child of `parent` that is a tree's root node (lenient: the first, or
  // nullptr when there is none).
  const XMLElement* only_child(const ParsedFile& file, const XMLElement* parent,
                               const std::string& what) {
    const XMLElement* child = parent->FirstChildElement();
    if (child == nullptr) {
      problem(ReadProblem::Kind::structure, file.where(parent), what + " has no root node",
              "a tree holds exactly one node, usually a <Sequence> or <Fallback>");
      return nullptr;
    }
    if (const XMLElement* second = child->NextSiblingElement())
      problem(ReadProblem::Kind::structure, file.where(second),
              what + " must have exactly one root node; this is a second one",
              "wrap the nodes in a <Sequence> (or another control node)");
    return child;
  }

  // False when a lenient reading left the tree out (it has no root node).
  bool read_tree(const ParsedFile& file, const XMLElement* e, bool v3, int local_trees) {
    BehaviorTree tree;
    tree.where = file.where(e);
    tree.id = attribute_or_empty(e, "ID");
    if (tree.id.empty()) {
      if (local_trees > 1)
        problem(ReadProblem::Kind::structure, tree.where,
                "<BehaviorTree> needs an `ID` attribute when the file has several trees");
      tree.id = "BehaviorTree_" + std::to_string(unnamed_trees_++);
    }
    const XMLElement* child = only_child(file, e, "<BehaviorTree ID=\"" + tree.id + "\">");
    if (child == nullptr) return false;  // lenient: recorded; a tree without a node is left out
    tree.root = read_btcpp_node(file, child, v3);
    doc_.trees.push_back(std::move(tree));
    return true;
  }

  // Recursion depth is bounded by the pre-scan's max_depth (and tinyxml2's own 100).
  Node read_btcpp_node(const ParsedFile& file, const XMLElement* e, bool v3) {
    Node node;
    node.tag = e->Name();
    node.where = file.where(e);
    const std::string_view tag = node.tag;
    const CategoryTag explicit_cat = explicit_category(tag);
    const bool subtree = tag == "SubTree" || (v3 && tag == "SubTreePlus");
    // A format-3 <SubTree> maps every attribute to a parent blackboard key (no literals), and
    // shares the parent's blackboard only with __shared_blackboard="true".
    const bool plain_v3_subtree = v3 && tag == "SubTree";
    const bool has_id = explicit_cat != CategoryTag::none || subtree;
    if (has_id) {
      const std::string id = attribute_or_empty(e, "ID");
      if (id.empty())
        problem(ReadProblem::Kind::structure, node.where,
                ticked("<" + node.tag + ">") + " needs an `ID` attribute");
      if (subtree) {
        node.type = "SubTree";
        node.category = CategoryTag::subtree;
        node.subtree_id = id;
      } else {
        node.type = id;
        node.category = explicit_cat;
      }
    } else {
      node.type = node.tag;
    }
    if (v3) node.type = std::string(detail::v4_type_of_v3(node.type));
    std::size_t index = 0;
    for (const auto* a = e->FirstAttribute(); a != nullptr; a = a->Next(), ++index) {
      const std::string_view name = a->Name();
      if (has_id && name == "ID") continue;
      if (name == "name") {
        node.name = a->Value();
        continue;
      }
      Port port{std::string(name), a->Value(), file.where(e, index)};
      if (v3) {
        if (node.type == "Parallel") port.name = std::string(detail::v4_parallel_port_of_v3(name));
        if (tag == "SubTreePlus" && name == "__autoremap") port.name = "_autoremap";
        if (plain_v3_subtree) {
          if (name == "__shared_blackboard") {
            if (!is_true(port.value)) continue;  // isolated is the format-4 default
            port.name = "_autoremap";
            port.value = "true";
          } else if (!port.value.empty() &&
                     !(port.value.front() == '{' && port.value.back() == '}')) {
            port.value = "{" + port.value + "}";
          }
        }
      }
      node.ports.push_back(std::move(port));
    }
    node.children.reserve(child_count(e));  // a wide node would otherwise be copied log(n) times
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
      node.children.push_back(read_btcpp_node(file, c, v3));
    return node;
  }

  // BT.CPP does not check <TreeNodesModel>'s contents, and Groot 1 writes artifacts there
  // (<SubTreePlus ID=".."/> models, <Undefined ID=""/>, <Condition ID=""/>, stray ports): those
  // are read or skipped; only a misspelt element name or a missing ID attribute stops the reading.
  void read_models(const ParsedFile& file, const XMLElement* models, bool v3) {
    static const std::vector<std::string> categories{"Action", "Condition", "Control", "Decorator",
                                                     "SubTree"};
    static const std::vector<std::string> port_tags{"input_port", "output_port", "inout_port",
                                                    "bidirectional_port"};
    for (const XMLElement* m = models->FirstChildElement(); m != nullptr;
         m = m->NextSiblingElement()) {
      std::string tag = m->Name();
      if (v3 && tag == "SubTreePlus") tag = "SubTree";
      if (tag == "BlackboardEntry") {  // btcheck's extension: an entry the application sets
        const std::string name = attribute_or_empty(m, "name");
        if (name.empty())
          problem(ReadProblem::Kind::structure, file.where(m),
                  "<BlackboardEntry> needs a `name` attribute",
                  "declare an entry the application sets: <BlackboardEntry name=\"goal\"/>");
        else
          doc_.blackboard_entries.push_back(name);
        continue;
      }
      if (std::find(categories.begin(), categories.end(), tag) == categories.end()) {
        const std::string hint = did_you_mean(tag, categories);
        if (hint.empty()) continue;
        problem(ReadProblem::Kind::structure, file.where(m),
                "unknown element " + ticked("<" + tag + ">") + " in <TreeNodesModel>" + hint,
                "a node model is <Action>, <Condition>, <Control>, <Decorator> or <SubTree>");
        continue;
      }
      NodeModel model;
      model.category = tag;
      model.where = file.where(m);
      if (m->Attribute("ID") == nullptr) {
        problem(ReadProblem::Kind::structure, model.where,
                ticked("<" + tag + ">") + " in <TreeNodesModel> needs an `ID` attribute");
        continue;
      }
      model.id = m->Attribute("ID");
      if (model.id.empty()) continue;  // Groot's placeholder for a node not yet named
      if (const char* children = m->Attribute("children"))
        if (!parse_child_counts(children, model)) {
          problem(ReadProblem::Kind::structure, file.where(m, attribute_index(m, "children")),
                  "`children` of node model " + ticked(model.id) + " must be a count (\"2\"), " +
                      "a range (\"1..3\") or a lower bound (\"2..\"), got " + ticked(children));
        }
      for (const XMLElement* p = m->FirstChildElement(); p != nullptr;
           p = p->NextSiblingElement()) {
        const std::string_view ptag = p->Name();
        PortModel port;
        if (ptag == "input_port") {
          port.direction = "input";
        } else if (ptag == "output_port") {
          port.direction = "output";
        } else if (ptag == "inout_port" || ptag == "bidirectional_port") {
          port.direction = "inout";
        } else {
          // Groot keeps metadata here; only a misspelt port element is worth stopping for.
          const std::string hint = did_you_mean(ptag, port_tags);
          if (!hint.empty())
            problem(ReadProblem::Kind::structure, file.where(p),
                    "unknown element " + ticked("<" + std::string(ptag) + ">") + " in node model " +
                        ticked(model.id) + hint);
          continue;
        }
        port.name = attribute_or_empty(p, "name");
        if (port.name.empty()) {
          problem(ReadProblem::Kind::structure, file.where(p),
                  ticked("<" + std::string(ptag) + ">") + " needs a `name` attribute");
          continue;
        }
        port.type = attribute_or_empty(p, "type");
        if (const char* def = p->Attribute("default")) {
          port.default_value = def;
          port.has_default = true;
        }
        if (const char* required = p->Attribute("required")) {
          const std::optional<bool> value = parse_btcpp_bool(required);
          if (!value)
            problem(ReadProblem::Kind::structure, file.where(p, attribute_index(p, "required")),
                    "`required` of port " + ticked(port.name) + " must be true or false, got " +
                        ticked(required));
          port.required = value.value_or(false);
        }
        port.description = trimmed(p->GetText() != nullptr ? p->GetText() : "");
        if (port.description.empty()) port.description = attribute_or_empty(p, "description");
        model.ports.push_back(std::move(port));
      }
      doc_.models.push_back(std::move(model));
    }
  }

  void read_include(const ParsedFile& file, const XMLElement* e) {
    const SourceLocation site = file.where(e);
    if (e->Attribute("ros_pkg") != nullptr) {
      problem(ReadProblem::Kind::missing_include, file.where(e, attribute_index(e, "ros_pkg")),
              "ros_pkg includes are not supported", "give the path relative to this file instead");
      return;
    }
    const std::string path = attribute_or_empty(e, "path");
    if (path.empty()) {
      problem(ReadProblem::Kind::structure, site, "<include> needs a `path` attribute");
      return;
    }
    fs::path resolved(path);
    if (resolved.is_relative()) resolved = fs::path(file.display).parent_path() / resolved;
    resolved = resolved.lexically_normal();
    const std::string display = resolved.string();
    const std::string key = canonical_key(resolved);
    doc_.includes.push_back(IncludeEdge{file.display, display, site, false});
    const std::size_t edge = doc_.includes.size() - 1;
    if (!inside_include_roots(resolved)) {
      problem(ReadProblem::Kind::missing_include, site,
              "<include> of " + ticked(path) + " resolves to " + ticked(key) +
                  ", outside the tree's folder " + ticked(include_roots_.front().string()),
              "btcheck reads includes only inside the folder of the tree file it was given, so "
              "that a tree cannot make it read other files; move the file there, or allow its "
              "folder with --include-root DIR");
      return;
    }
    if (const auto it = std::find(open_keys_.begin(), open_keys_.end(), key);
        it != open_keys_.end()) {
      if (options_.lenient) return;  // the verifier finds the cycle in doc_.includes
      std::string chain;
      for (auto f = open_files_.begin() + (it - open_keys_.begin()); f != open_files_.end(); ++f)
        chain += *f + " -> ";
      fail(site, "include cycle: " + chain + display);
    }
    if (open_keys_.size() >= static_cast<std::size_t>(std::max(options_.max_include_depth, 1))) {
      problem(
          ReadProblem::Kind::structure, site,
          "includes nested deeper than " + std::to_string(options_.max_include_depth) + " files");
      return;
    }
    if (done_keys_.count(key) != 0) return;  // read already, through another include
    if (!options_.lenient) {
      read_file(read_text(resolved, display, site, options_), display, key, false);
      return;
    }
    std::string text;
    try {
      text = read_text(resolved, display, site, options_);
    } catch (const InputError& error) {
      problem(ReadProblem::Kind::missing_include, error.where(), error.message(), error.help());
      return;
    }
    doc_.includes[edge].followed = true;
    const std::size_t trees_before = doc_.trees.size(), models_before = doc_.models.size();
    const auto open_depth = open_keys_.size();
    try {
      read_file(std::move(text), display, key, false);
    } catch (const InputError& error) {
      // A malformed included file: what it held so far is dropped, the reading goes on.
      doc_.trees.resize(trees_before);
      doc_.models.resize(models_before);
      open_keys_.resize(open_depth);
      open_files_.resize(open_depth);
      done_keys_.insert(key);
      problem(ReadProblem::Kind::malformed_include, error.where(), error.message(), error.help());
    }
  }

  void read_besimulator(const ParsedFile& file, const XMLElement* top) {
    doc_.dialect = Dialect::besimulator;
    doc_.where = file.where(top);
    BehaviorTree tree;
    tree.where = doc_.where;
    const XMLElement* root = top;
    if (std::string_view(top->Name()) == "BehaviorTree") {
      tree.id = attribute_or_empty(top, "ID");
      root = only_child(file, top, "<BehaviorTree>");
      if (root == nullptr) return;  // lenient: recorded
    }
    if (tree.id.empty()) tree.id = "BehaviorTree";
    tree.root = read_besimulator_node(file, root);
    doc_.main_tree = tree.id;
    doc_.trees.push_back(std::move(tree));
  }

  // Read as BeSimulator's loader (creat_bt.py) reads it: a control by its tag, an action by
  // `class`, a condition by `instance_name` (by `class` only when it has no instance_name, the
  // form write_tree_xml uses for a condition named apart from its type). `instance_name` is
  // also the node's name. Its published trees put `class` on every node
  // (`<Sequence class="SequenceNode">`, `<Condition class="X?" instance_name="X?">`); where that
  // class is not what names the node it is ignored, so it is no port either. Attributes that
  // name the node are not ports; the rest are.
  Node read_besimulator_node(const ParsedFile& file, const XMLElement* e) {
    Node node;
    node.tag = e->Name();
    node.where = file.where(e);
    const std::string cls = attribute_or_empty(e, "class");
    const std::string instance = attribute_or_empty(e, "instance_name");
    std::vector<std::string_view> consumed{"instance_name", "class"};
    if (node.tag == "Action") {
      if (cls.empty()) fail(node.where, "BeSimulator <Action> needs a `class` attribute");
      node.type = cls;
      node.category = CategoryTag::action;
    } else if (node.tag == "Condition") {
      if (instance.empty() && cls.empty())
        fail(node.where, "BeSimulator <Condition> needs an `instance_name` attribute");
      node.type = instance.empty() ? cls : instance;
      node.category = CategoryTag::condition;
    } else {
      node.type = node.tag;
    }
    if (!cls.empty() && options_.lenient) check_ignored_class(file, e, node.tag, cls, instance);
    node.name = instance;
    if (instance.empty() && e->Attribute("name") != nullptr) {
      node.name = e->Attribute("name");
      consumed.push_back("name");
    }
    std::size_t index = 0;
    for (const auto* a = e->FirstAttribute(); a != nullptr; a = a->Next(), ++index) {
      if (std::find(consumed.begin(), consumed.end(), std::string_view(a->Name())) !=
          consumed.end())
        continue;
      node.ports.push_back(Port{a->Name(), a->Value(), file.where(e, index)});
    }
    node.children.reserve(child_count(e));
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
      node.children.push_back(read_besimulator_node(file, c));
    return node;
  }

  static std::string with_article(std::string_view noun) {
    const bool vowel = !noun.empty() &&
                       std::string_view("AEIOUaeiou").find(noun.front()) != std::string_view::npos;
    return (vowel ? "an " : "a ") + ticked(noun);
  }

  // A `class` that is not what names the node changes nothing, so it is only recorded, for the
  // verifier's warning (BT033), when the reading is lenient.
  void check_ignored_class(const ParsedFile& file, const XMLElement* e, const std::string& tag,
                           const std::string& cls, const std::string& instance) {
    if (tag == "Action") return;  // its class is its API
    if (tag == "Condition") {
      if (!instance.empty() && cls != instance)
        ignored_class(file, e,
                      ticked(cls) + " differs from `instance_name` " + ticked(instance) +
                          ": BeSimulator looks a condition up by its instance_name, so "
                          "this node is the condition " +
                          ticked(instance));
      return;
    }
    // BeSimulator's own spelling is the tag with "Node" appended (SequenceNode).
    if (cls != tag && cls != tag + "Node")
      ignored_class(file, e,
                    ticked(cls) + " disagrees with the tag " + ticked("<" + tag + ">") +
                        ": BeSimulator chooses a control by its tag, so this node is " +
                        with_article(tag));
  }

  void ignored_class(const ParsedFile& file, const XMLElement* e, const std::string& why) {
    doc_.problems.push_back(ReadProblem{ReadProblem::Kind::besim_class,
                                        file.where(e, attribute_index(e, "class")),
                                        "BeSimulator `class` " + why + "; the class is ignored",
                                        "write the class BeSimulator would: " + expected_class(e)});
  }

  static std::string expected_class(const XMLElement* e) {
    const std::string_view tag = e->Name();
    if (tag == "Condition") return "class=\"" + attribute_or_empty(e, "instance_name") + "\"";
    return "class=\"" + std::string(tag) + "Node\", or leave it out";
  }

  // A recoverable problem: thrown, or recorded when the reading is lenient.
  void problem(ReadProblem::Kind kind, SourceLocation where, std::string message,
               std::string help = {}) {
    if (!options_.lenient) fail(std::move(where), message, std::move(help));
    doc_.problems.push_back(
        ReadProblem{kind, std::move(where), std::move(message), std::move(help)});
  }

  const ReadOptions& options_;
  std::vector<fs::path> include_roots_;  // canonical
  TreeDocument doc_;
  std::vector<std::string> open_keys_;   // canonical paths of the include chain being read
  std::vector<std::string> open_files_;  // the same, as displayed
  std::set<std::string> done_keys_;      // files read completely
  int unnamed_trees_ = 0;
};

}  // namespace

TreeDocument load_tree_file(const std::string& path, const ReadOptions& options) {
  return Loader(options).load_path(path);
}

TreeDocument parse_tree_string(const std::string& text, const std::string& file_name,
                               const ReadOptions& options) {
  return Loader(options).load_text(text, file_name);
}

}  // namespace btcheck::tree
