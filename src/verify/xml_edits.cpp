// element_at / edit_of: a small scanner over the text of a file that the reader has already
// parsed (so the text is well-formed XML where it is used), to place fix edits exactly.
#include "verify/xml_edits.hpp"

#include "btcheck/diagnostics/selection.hpp"

namespace btcheck::verify::detail {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool is_name_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '_' || c == '-' || c == '.' || c == ':';
}

// The attribute `name="value"` at offset `k`; nullopt when there is none.
std::optional<AttributeText> attribute_from(std::string_view text, std::size_t k) {
  AttributeText out;
  out.name.begin = k;
  while (k < text.size() && is_name_char(text[k]))
    ++k;
  out.name.end = k;
  if (out.name.end == out.name.begin) return std::nullopt;
  while (k < text.size() && is_space(text[k]))
    ++k;
  if (k >= text.size() || text[k] != '=') return std::nullopt;
  ++k;
  while (k < text.size() && is_space(text[k]))
    ++k;
  if (k >= text.size() || (text[k] != '"' && text[k] != '\'')) return std::nullopt;
  const std::size_t close = text.find(text[k], k + 1);
  if (close == std::string_view::npos) return std::nullopt;
  out.value = {k + 1, close};
  return out;
}

struct StartTag {
  TextRange name;
  std::optional<TextRange> id;
  std::size_t end = 0;  // after `>`
  bool self_closing = false;
};

// The start tag at `i` (text[i] == '<'), or nullopt when it is none.
std::optional<StartTag> start_tag_at(std::string_view text, std::size_t i) {
  if (i >= text.size() || text[i] != '<') return std::nullopt;
  StartTag tag;
  std::size_t k = i + 1;
  tag.name.begin = k;
  while (k < text.size() && is_name_char(text[k]))
    ++k;
  tag.name.end = k;
  if (tag.name.end == tag.name.begin) return std::nullopt;
  while (k < text.size()) {
    const std::size_t space = k;
    while (k < text.size() && is_space(text[k]))
      ++k;
    if (k >= text.size()) return std::nullopt;
    if (text[k] == '>') {
      tag.end = k + 1;
      return tag;
    }
    if (text.substr(k, 2) == "/>") {
      tag.end = k + 2;
      tag.self_closing = true;
      return tag;
    }
    const std::optional<AttributeText> attribute = attribute_from(text, k);
    if (!attribute) return std::nullopt;
    k = attribute->value.end + 1;
    if (text.substr(attribute->name.begin, attribute->name.end - attribute->name.begin) == "ID")
      tag.id = TextRange{space, k};
  }
  return std::nullopt;
}

// Skips a comment, CDATA section, processing instruction or declaration at `i`; returns the
// offset after it, or `i` when none starts there (npos when it is not closed).
std::size_t skip_markup(std::string_view text, std::size_t i) {
  struct Markup {
    std::string_view open, close;
  };
  for (const Markup m :
       {Markup{"<!--", "-->"}, Markup{"<![CDATA[", "]]>"}, Markup{"<?", "?>"}, Markup{"<!", ">"}}) {
    if (text.substr(i, m.open.size()) != m.open) continue;
    const std::size_t close = text.find(m.close, i + m.open.size());
    return close == std::string_view::npos ? close : close + m.close.size();
  }
  return i;
}

}  // namespace

std::optional<ElementText> element_at(std::string_view text, const SourceLocation& where) {
  const std::size_t at = offset_of_position(text, where.line, where.column);
  const std::optional<StartTag> start = start_tag_at(text, at);
  if (!start) return std::nullopt;
  ElementText out;
  out.name = start->name;
  out.id = start->id;
  out.self_closing = start->self_closing;
  if (out.self_closing) return out;
  // The matching end tag: count the elements opened and closed after the start tag.
  int depth = 1;
  std::size_t i = start->end;
  while ((i = text.find('<', i)) != std::string_view::npos) {
    const std::size_t skipped = skip_markup(text, i);
    if (skipped == std::string_view::npos) return std::nullopt;
    if (skipped != i) {
      i = skipped;
      continue;
    }
    if (text.substr(i, 2) == "</") {
      std::size_t k = i + 2;
      while (k < text.size() && is_name_char(text[k]))
        ++k;
      if (--depth == 0) {
        const TextRange name{i + 2, k};
        const std::string_view opened =
            text.substr(start->name.begin, start->name.end - start->name.begin);
        if (text.substr(name.begin, name.end - name.begin) != opened) return std::nullopt;
        out.end_tag = name;
        return out;
      }
      i = k;
      continue;
    }
    const std::optional<StartTag> nested = start_tag_at(text, i);
    if (!nested) return std::nullopt;
    if (!nested->self_closing) ++depth;
    i = nested->end;
  }
  return std::nullopt;
}

std::optional<AttributeText> attribute_at(std::string_view text, const SourceLocation& where) {
  const std::size_t k = offset_of_position(text, where.line, where.column);
  if (k == std::string_view::npos) return std::nullopt;
  return attribute_from(text, k);
}

TextEdit edit_of(std::string_view text, const std::string& file, TextRange range,
                 std::string replacement) {
  TextEdit edit;
  edit.begin = location_of_offset(text, range.begin, file);
  edit.end = location_of_offset(text, range.end, file);
  edit.replacement = std::move(replacement);
  return edit;
}

namespace {

const std::string* text_of(const tree::TreeDocument& document, const std::string& file) {
  const auto it = document.texts.find(file);
  return it == document.texts.end() ? nullptr : &it->second;
}

std::optional<Fix> one_edit_fix(std::string message, TextEdit edit) {
  return Fix{std::move(message), {std::move(edit)}};
}

}  // namespace

std::optional<Fix> rename_attribute_fix(const tree::TreeDocument& document,
                                        const SourceLocation& where, const std::string& name) {
  const std::string* text = text_of(document, where.file);
  const std::optional<AttributeText> attribute = text ? attribute_at(*text, where) : std::nullopt;
  if (!attribute) return std::nullopt;
  return one_edit_fix("rename the attribute to `" + name + "`",
                      edit_of(*text, where.file, attribute->name, name));
}

std::optional<Fix> attribute_value_fix(const tree::TreeDocument& document,
                                       const SourceLocation& where, const std::string& value) {
  const std::string* text = text_of(document, where.file);
  const std::optional<AttributeText> attribute = text ? attribute_at(*text, where) : std::nullopt;
  if (!attribute) return std::nullopt;
  return one_edit_fix("write `" + value + "`", edit_of(*text, where.file, attribute->value, value));
}

std::optional<Fix> element_id_fix(const tree::TreeDocument& document, const tree::Node& node,
                                  const std::string& id) {
  const std::string* text = text_of(document, node.where.file);
  const std::optional<ElementText> element = text ? element_at(*text, node.where) : std::nullopt;
  if (!element || !element->id) return std::nullopt;
  const std::size_t quote = text->find_first_of("\"'", element->id->begin);
  if (quote == std::string::npos || quote + 1 >= element->id->end) return std::nullopt;
  return one_edit_fix("write ID=\"" + id + "\"",
                      edit_of(*text, node.where.file, {quote + 1, element->id->end - 1}, id));
}

}  // namespace btcheck::verify::detail
