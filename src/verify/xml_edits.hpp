// Text edits on a tree file for the fixes lint offers (BT002's wrong case, BT036's compact
// form): where an element's name, its ID attribute and its end tag are in the text. Private
// to src/verify.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::verify::detail {

// Byte ranges [begin, end) in a file's text.
struct TextRange {
  std::size_t begin = 0;
  std::size_t end = 0;
};

struct ElementText {
  TextRange name;                    // the element name of the start tag
  std::optional<TextRange> id;       // ` ID="..."` with the space before it
  std::optional<TextRange> end_tag;  // the name in the matching `</name>` (none: self-closing)
  bool self_closing = false;
};

// The element whose start tag's `<` is at `where` (line and column as the reader gives them)
// in `text`; nullopt when the text there is not a start tag or its end tag cannot be found
// for certain (then no fix is offered).
std::optional<ElementText> element_at(std::string_view text, const SourceLocation& where);

// The attribute whose name starts at `where`: its name, and its value inside the quotes;
// nullopt when the text there is not `name="value"`.
struct AttributeText {
  TextRange name;
  TextRange value;
};
std::optional<AttributeText> attribute_at(std::string_view text, const SourceLocation& where);

// An edit replacing `range` of the file `file` (whose text is `text`) with `replacement`.
TextEdit edit_of(std::string_view text, const std::string& file, TextRange range,
                 std::string replacement);

// Fixes on a document's files (none when the text is not where the reader put it):
// the attribute at `where` renamed, or its value replaced; the ID of an element (SubTree).
std::optional<Fix> rename_attribute_fix(const tree::TreeDocument& document,
                                        const SourceLocation& where, const std::string& name);
std::optional<Fix> attribute_value_fix(const tree::TreeDocument& document,
                                       const SourceLocation& where, const std::string& value);
std::optional<Fix> element_id_fix(const tree::TreeDocument& document, const tree::Node& node,
                                  const std::string& id);

}  // namespace btcheck::verify::detail
