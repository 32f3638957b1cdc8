// Encodings of Python source (source_encoding.hpp): the pure parts, then the decoding of a whole
// text, which asks Python's codec registry for the encodings CPython does not know itself.
#include "codebt/code_rules.hpp"
#include "codebt/embedded_python.hpp"

#include "codebt/source_encoding.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace btcheck::codebt {
namespace {

using embedded::ensure_interpreter;
using embedded::GilLock;
using embedded::PendingException;
using embedded::py;
using embedded::PyRef;

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\f';
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.';
}

// CPython compares only the first 12 characters, lowercased, with `_` read as `-`, to tell the
// two encodings its tokenizer knows by itself; every other name goes to the codec registry as
// written.
std::string normal_encoding_name(const std::string& name) {
  std::string head = name.substr(0, 12);
  for (char& c : head)
    c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto is = [&](std::string_view full) { return head == full; };
  const auto starts = [&](std::string_view prefix) { return head.starts_with(prefix); };
  if (is("utf-8") || starts("utf-8-")) return "utf-8";
  if (is("latin-1") || is("iso-8859-1") || is("iso-latin-1") || starts("latin-1-") ||
      starts("iso-8859-1-") || starts("iso-latin-1-"))
    return "iso-8859-1";
  return name;
}

// The cookie on one line, if the line is a comment that holds one.
std::optional<CodingCookie> cookie_on_line(std::string_view line, std::size_t line_offset) {
  std::size_t i = 0;
  while (i < line.size() && is_blank(line[i]))
    ++i;
  if (i == line.size() || line[i] != '#') return std::nullopt;
  for (std::size_t at = line.find("coding", i); at != std::string_view::npos;
       at = line.find("coding", at + 1)) {
    std::size_t p = at + 6;
    if (p >= line.size() || (line[p] != ':' && line[p] != '=')) continue;
    ++p;
    while (p < line.size() && (line[p] == ' ' || line[p] == '\t'))
      ++p;
    std::size_t end = p;
    while (end < line.size() && is_name_char(line[end]))
      ++end;
    if (end == p) continue;
    CodingCookie cookie;
    cookie.name = std::string(line.substr(p, end - p));
    cookie.normalized = normal_encoding_name(cookie.name);
    cookie.offset = line_offset + p;
    return cookie;
  }
  return std::nullopt;
}

// Line 2 may hold the cookie only when line 1 is blank or a comment (a `#!` line, typically).
bool blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!is_blank(c)) return false;
  }
  return true;
}

}  // namespace

std::string translate_newlines(std::string_view text) {
  if (text.find('\r') == std::string_view::npos) return std::string(text);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
      continue;
    }
    out += '\n';
    if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
  }
  return out;
}

std::optional<CodingCookie> find_coding_cookie(std::string_view text) {
  const std::size_t end1 = std::min(text.find('\n'), text.size());
  const std::string_view line1 = text.substr(0, end1);
  if (auto cookie = cookie_on_line(line1, 0)) return cookie;
  if (end1 == text.size() || !blank_or_comment(line1)) return std::nullopt;
  const std::size_t start2 = end1 + 1;
  const std::size_t end2 = std::min(text.find('\n', start2), text.size());
  return cookie_on_line(text.substr(start2, end2 - start2), start2);
}

std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u;
  };
  const unsigned lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (byte(at + 1) < low || byte(at + 1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
  return length;
}

std::optional<std::size_t> first_invalid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {
      ++i;
      continue;
    }
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) return i;
    i += length;
  }
  return std::nullopt;
}

std::string displayable_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

SourceLocation location_of_byte(std::string_view text, std::size_t offset,
                                const std::string& file) {
  offset = std::min(offset, text.size());
  const std::size_t newline = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  const std::size_t line_start = newline == std::string_view::npos ? 0 : newline + 1;
  const int line =
      1 + static_cast<int>(std::count(
              text.begin(), text.begin() + static_cast<std::ptrdiff_t>(line_start), '\n'));
  int column = 1;
  for (std::size_t i = line_start; i < offset; ++column)
    i += std::max<std::size_t>(utf8_sequence_length(text, i), 1);
  return {file, line, column};
}

namespace {

const char* const kEncodingHelp =
    "save the code as UTF-8, or name its encoding on line 1 or 2: `# -*- coding: latin-1 -*-` "
    "(PEP 263)";

// `bytes` decoded (strictly) by the codec that Python's registry has for `encoding`, as UTF-8:
// what CPython does with a source file whose cookie names a codec. On failure: Python's message
// and, for a byte the codec cannot decode, its offset.
struct CodecOutcome {
  std::string text;
  std::optional<std::string> error;
  std::optional<std::size_t> bad_byte;
};

CodecOutcome decode_with_codec(std::string_view bytes, const std::string& encoding) {
  ensure_interpreter();
  GilLock lock;
  CodecOutcome out;
  PyRef decoded(py().PyUnicode_Decode(bytes.data(), static_cast<Py_ssize_t>(bytes.size()),
                                      encoding.c_str(), "strict"));
  if (decoded) {
    Py_ssize_t size = 0;
    if (const char* data = py().PyUnicode_AsUTF8AndSize(decoded.get(), &size)) {
      out.text.assign(data, static_cast<std::size_t>(size));
      return out;
    }
  }
  const bool undecodable = py().PyErr_ExceptionMatches(*py().PyExc_UnicodeDecodeError);
  const PendingException error;
  const std::string message = error.message();
  out.error = message.empty() ? error.describe() : message;
  Py_ssize_t start = 0;
  if (undecodable && py().PyUnicodeDecodeError_GetStart(error.value.get(), &start) == 0)
    out.bad_byte = static_cast<std::size_t>(start);
  py().PyErr_Clear();
  return out;
}

Diagnostic finding_at(const SourceLocation& where, int width, std::string message,
                      std::string help) {
  Diagnostic finding =
      rules::python_syntax_error.finding(where, std::move(message), std::move(help));
  finding.end = {where.file, where.line, where.column + width};
  return finding;
}

class CodeReader {
 public:
  CodeReader(std::string_view code, const std::string& file, CodeOrigin origin)
      : file_(file), origin_(origin) {
    out_.text = origin == CodeOrigin::source_file ? translate_newlines(code) : std::string(code);
  }

  DecodedCode read() {
    decode();
    return std::move(out_);
  }

 private:
  void decode() {
    const bool source_file = origin_ == CodeOrigin::source_file;
    // The byte order mark is not part of the text: columns on line 1 do not count it.
    const bool bom = source_file && out_.text.starts_with(kUtf8Bom);
    if (bom) out_.text.erase(0, kUtf8Bom.size());
    if (refuse_nul()) return;
    const std::optional<CodingCookie> cookie =
        source_file ? find_coding_cookie(out_.text) : std::nullopt;
    const std::string encoding = cookie ? cookie->normalized : "utf-8";
    if (bom && encoding != "utf-8")
      return fail_at_cookie(*cookie, fmt::format("encoding problem: {} with BOM", encoding));
    if (encoding == "utf-8") {
      const std::optional<std::size_t> bad = first_invalid_utf8(out_.text);
      if (!bad) return;
      const std::string start = fmt::format("Non-UTF-8 code starting with '\\x{:02x}'",
                                            static_cast<unsigned char>(out_.text[*bad]));
      if (!source_file) return fail_at_byte(*bad, start + " (a response is read as UTF-8)");
      if (!bom && !cookie)
        return fail_at_byte(*bad, start +
                                      ", but no encoding declared; see "
                                      "https://peps.python.org/pep-0263/ for details");
      // Declared UTF-8 (a BOM, or a cookie whose normal name is `utf-8`; an alias such as
      // `utf8` goes to the codec below, which refuses every bad byte): CPython checks only the
      // bytes it decodes (names, strings) and lets others by in comments. Its parser gets the
      // bytes as they are, to decide as it does; findings quote the text with U+FFFD for the
      // bad bytes, which can only be in comments at the ends of lines, so no column moves.
      out_.parse = std::move(out_.text);
      out_.text = displayable_utf8(*out_.parse);
      return;
    }
    CodecOutcome decoded = decode_with_codec(out_.text, encoding);
    if (decoded.error) {
      if (decoded.bad_byte || !cookie)
        return fail_at_byte(decoded.bad_byte.value_or(0), std::move(*decoded.error));
      return fail_at_cookie(*cookie, std::move(*decoded.error));
    }
    out_.text = std::move(decoded.text);
    refuse_nul();  // a codec can decode other bytes into U+0000
  }

  // CPython stops at a NUL byte and parses only what precedes it: it is refused, at its place.
  bool refuse_nul() {
    const std::size_t nul = out_.text.find('\0');
    if (nul == std::string::npos) return false;
    fail_at_byte(nul, "source code cannot contain null bytes");
    out_.error->help = "remove the NUL byte; Python source is text";
    return true;
  }

  void fail_at_byte(std::size_t offset, std::string message) {
    out_.error = finding_at(location_of_byte(out_.text, offset, file_), 1, std::move(message),
                            kEncodingHelp);
    out_.text = displayable_utf8(out_.text);
  }

  void fail_at_cookie(const CodingCookie& cookie, std::string message) {
    out_.error =
        finding_at(location_of_byte(out_.text, cookie.offset, file_),
                   static_cast<int>(cookie.name.size()), std::move(message), kEncodingHelp);
    out_.text = displayable_utf8(out_.text);
  }

  const std::string& file_;
  CodeOrigin origin_;
  DecodedCode out_;
};

}  // namespace

DecodedCode decode_code(std::string_view code, const std::string& file, CodeOrigin origin) {
  return CodeReader(code, file, origin).read();
}

}  // namespace btcheck::codebt
