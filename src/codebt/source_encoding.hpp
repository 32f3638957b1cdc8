// How CPython 3.11 turns a source file's bytes into text (PEP 263): line breaks, the UTF-8 byte
// order mark, the coding cookie, UTF-8 validity, and decoding with the cookie's codec
// (docs/codebt.md, "Encodings"). Private to src/codebt.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "btcheck/codebt/python.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::codebt {

inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

// "\r\n" and a lone "\r" become "\n", as CPython's tokenizer reads source: it counts a lone
// carriage return as a line break, so btcheck's lines must too.
std::string translate_newlines(std::string_view text);

struct CodingCookie {
  std::string name;        // as written: "latin-1", "UTF8", "foo"
  std::string normalized;  // CPython's normal name: "utf-8", "iso-8859-1", else `name`
  std::size_t offset = 0;  // of the name, in the text searched
};

// The coding cookie of `text` (after any BOM, line breaks translated), as CPython 3.11 finds it:
// on line 1, or on line 2 when line 1 holds only blanks or a comment; the line starts with
// optional blanks (space, tab, form feed) and `#`, and somewhere after it `coding` is followed by
// `:` or `=`, optional spaces or tabs, and a name of ASCII letters, digits, `-`, `_`, `.`
// (PEP 263's regex `^[ \t\f]*#.*?coding[:=][ \t]*([-\w.]+)`, first match on the line).
std::optional<CodingCookie> find_coding_cookie(std::string_view text);

// The length of the valid UTF-8 sequence starting at `text[at]` (1 to 4), or 0 when it is not
// one (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence_length(std::string_view text, std::size_t at);

// The offset of the first byte that does not start a valid UTF-8 sequence.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

// `text` with every byte that is not part of a valid UTF-8 sequence replaced by U+FFFD: text a
// report can quote, in which the bad byte keeps its one column.
std::string displayable_utf8(std::string_view text);

// The location of byte `offset` of `text`, counting lines by "\n" and columns by characters
// (a valid UTF-8 sequence or a single invalid byte is one), as displayable_utf8 shows them.
SourceLocation location_of_byte(std::string_view text, std::size_t offset, const std::string& file);

// The code as text for Python's parser: a source file decoded as CPython decodes it (BOM,
// cookie, codec), or Unicode text checked to be UTF-8; a NUL byte is refused either way.
struct DecodedCode {
  std::string text;                  // ParseResult::text
  std::optional<std::string> parse;  // what Python parses, when it is not `text`
  std::optional<Diagnostic> error;   // a CB001 where the text cannot be read
};
DecodedCode decode_code(std::string_view code, const std::string& file, CodeOrigin origin);

}  // namespace btcheck::codebt
