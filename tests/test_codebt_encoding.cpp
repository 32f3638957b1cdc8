// Encodings of Python source, compared with CPython 3.11 (docs/codebt.md, "Encodings"): the
// UTF-8 byte order mark, PEP 263 coding cookies on line 1 or 2, decoding with the cookie's codec,
// invalid UTF-8, line breaks. Each row of the table says what btcheck reports and what
// `python3 file.py` says (its last line of stderr, `{file}` for the path); a test runs the real
// interpreter on every row and checks that it still says so and that it accepts exactly the
// rows btcheck accepts.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "btcheck/codebt/python.hpp"

namespace btcheck::codebt {
namespace {

struct EncodingCase {
  const char* name;
  std::string bytes;
  // btcheck's CB001 finding: message, line, column ("" when the code parses).
  const char* message;
  int line;
  int column;
  // The last line `python3 -I file.py` writes to stderr, "OK" when it runs.
  const char* python;
};

const std::vector<EncodingCase>& source_file_cases() {
  static const std::vector<EncodingCase> cases = {
      {"bom", "\xef\xbb\xbfx = 1\n", "", 0, 0, "OK"},
      {"bom_cookie_utf8", "\xef\xbb\xbf# -*- coding: utf-8 -*-\nx = 1\n", "", 0, 0, "OK"},
      {"bom_cookie_latin1", "\xef\xbb\xbf# -*- coding: latin-1 -*-\nx = 1\n",
       "encoding problem: iso-8859-1 with BOM", 1, 15,
       "SyntaxError: encoding problem: iso-8859-1 with BOM"},
      {"bom_cookie_unknown", "\xef\xbb\xbf# coding: foo\nx = 1\n", "encoding problem: foo with BOM",
       1, 11, "SyntaxError: encoding problem: foo with BOM"},
      {"bom_utf8sig", "\xef\xbb\xbf# coding: utf-8-sig\nx = 1\n", "", 0, 0, "OK"},
      {"bom_cookie_line2", "\xef\xbb\xbf#!py\n# coding: latin-1\nx = 1\n",
       "encoding problem: iso-8859-1 with BOM", 2, 11,
       "SyntaxError: encoding problem: iso-8859-1 with BOM"},
      {"bom_UTF8", "\xef\xbb\xbf# coding: UTF8\nx = 1\n", "encoding problem: UTF8 with BOM", 1, 11,
       "SyntaxError: encoding problem: UTF8 with BOM"},
      {"bom_only", "\xef\xbb\xbf", "", 0, 0, "OK"},
      {"double_bom", "\xef\xbb\xbf\xef\xbb\xbfx = 1\n", "invalid non-printable character U+FEFF", 1,
       1, "SyntaxError: invalid non-printable character U+FEFF"},
      {"bom_syntax_col", "\xef\xbb\xbfx = (1 2)\n", "invalid syntax. Perhaps you forgot a comma?",
       1, 6, "SyntaxError: invalid syntax. Perhaps you forgot a comma?"},
      {"unknown_l1", "# -*- coding: foo -*-\nx = 1\n", "unknown encoding: foo", 1, 15,
       "SyntaxError: encoding problem: foo"},
      {"unknown_l2", "#!/usr/bin/env python\n# -*- coding: foo -*-\nx = 1\n",
       "unknown encoding: foo", 2, 15, "SyntaxError: encoding problem: foo"},
      {"unknown_l2_after_code", "x = 1\n# -*- coding: foo -*-\n", "", 0, 0, "OK"},
      {"unknown_l3", "#\n#\n# coding: foo\nx = 1\n", "", 0, 0, "OK"},
      {"code_then_cookie", "x = 1  # coding: foo\n", "", 0, 0, "OK"},
      {"vim_style", "# vim: set fileencoding=foo :\nx = 1\n", "unknown encoding: foo", 1, 25,
       "SyntaxError: encoding problem: foo"},
      {"formfeed", "\f# coding: foo\nx = 1\n", "unknown encoding: foo", 1, 12,
       "SyntaxError: encoding problem: foo"},
      {"tab_after_colon", "#coding:\tfoo\nx = 1\n", "unknown encoding: foo", 1, 10,
       "SyntaxError: encoding problem: foo"},
      {"no_name", "# coding: \nx = 1\n", "", 0, 0, "OK"},
      {"dash_name", "# coding:  -*- coding: latin-1\nx = 1\n", "unknown encoding: -", 1, 12,
       "SyntaxError: encoding problem: -"},
      {"uppercase", "# CODING: foo\nx = 1\n", "", 0, 0, "OK"},
      {"no_newline", "# coding: foo", "unknown encoding: foo", 1, 11,
       "SyntaxError: encoding problem: foo"},
      {"latin1", "# coding: latin-1\nx = \"\xe9\"\n", "", 0, 0, "OK"},
      {"latin1_suffix", "# coding: Latin_1-foo\nx = \"\xe9\"\n", "", 0, 0, "OK"},
      {"latin1_syntax_col", "# coding: latin-1\nx = \"\xe9\xe9\" +\n", "invalid syntax", 2, 11,
       "SyntaxError: invalid syntax"},
      {"cp1252", "# coding: cp1252\nx = \"\x80\"\n", "", 0, 0, "OK"},
      {"euc_jp", "# coding: euc-jp\nx = \"\xa4\xa2\"\n", "", 0, 0, "OK"},
      {"ascii_bad", "# coding: ascii\nx = \"\xe9\"\n",
       "'ascii' codec can't decode byte 0xe9 in position 21: ordinal not in range(128)", 2, 6,
       "SyntaxError: encoding problem: ascii"},
      {"utf16", "# coding: utf-16\nx = 1\n",
       "'utf-16-le' codec can't decode byte 0x0a in position 22: truncated data", 2, 6,
       "SyntaxError: encoding problem: utf-16"},
      {"rot13", "# coding: rot13\nx = 1\n",
       "'rot13' is not a text encoding; use codecs.decode() to handle arbitrary codecs", 1, 11,
       "SyntaxError: encoding problem: rot13"},
      {"no_cookie_bad", "x = \"\xe9\"\n",
       "Non-UTF-8 code starting with '\\xe9', but no encoding declared; see "
       "https://peps.python.org/pep-0263/ for details",
       1, 6,
       "SyntaxError: Non-UTF-8 code starting with '\\xe9' in file {file} on line 1, but no "
       "encoding declared; see https://peps.python.org/pep-0263/ for details"},
      {"no_cookie_bad_comment", "x = 1  # caf\xe9\n",
       "Non-UTF-8 code starting with '\\xe9', but no encoding declared; see "
       "https://peps.python.org/pep-0263/ for details",
       1, 13,
       "SyntaxError: Non-UTF-8 code starting with '\\xe9' in file {file} on line 1, but no "
       "encoding declared; see https://peps.python.org/pep-0263/ for details"},
      {"overlong", "x = \"\xc0\xaf\"\n",
       "Non-UTF-8 code starting with '\\xc0', but no encoding declared; see "
       "https://peps.python.org/pep-0263/ for details",
       1, 6,
       "SyntaxError: Non-UTF-8 code starting with '\\xc0' in file {file} on line 1, but no "
       "encoding declared; see https://peps.python.org/pep-0263/ for details"},
      {"surrogate", "x = \"\xed\xa0\x80\"\n",
       "Non-UTF-8 code starting with '\\xed', but no encoding declared; see "
       "https://peps.python.org/pep-0263/ for details",
       1, 6,
       "SyntaxError: Non-UTF-8 code starting with '\\xed' in file {file} on line 1, but no "
       "encoding declared; see https://peps.python.org/pep-0263/ for details"},
      {"utf8_cookie_bad_comment", "# coding: utf-8\n# \xe9\nx = 1\n", "", 0, 0, "OK"},
      {"bom_bad_comment", "\xef\xbb\xbf# \xe9\nx = 1\n", "", 0, 0, "OK"},
      {"utf8_alias_bad_comment", "# coding: utf8\n# \xe9\nx = 1\n",
       "'utf-8' codec can't decode byte 0xe9 in position 17: invalid continuation byte", 2, 3,
       "SyntaxError: encoding problem: utf8"},
      {"crlf", "#!python\r\n# coding: foo\r\nx = 1\r\n", "unknown encoding: foo", 2, 11,
       "SyntaxError: encoding problem: foo"},
      {"cr_only", "#!python\r# coding: foo\rx = 1\r", "unknown encoding: foo", 2, 11,
       "SyntaxError: encoding problem: foo"},
      {"cr_only_syntax", "x = 1\ry = (\r", "'(' was never closed", 2, 5,
       "SyntaxError: '(' was never closed"},
      {"utf8_cookie_bad_string", "# coding: utf-8\nx = \"\xe9\"\n",
       "(unicode error) 'utf-8' codec can't decode byte 0xe9 in position 0: unexpected end of data",
       2, 6,
       "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xe9 in position 0: "
       "unexpected end of data"},
      {"bom_bad_string", "\xef\xbb\xbfx = \"\xff\"\n",
       "(unicode error) 'utf-8' codec can't decode byte 0xff in position 0: invalid start byte", 1,
       6,
       "SyntaxError: (unicode error) 'utf-8' codec can't decode byte 0xff in position 0: invalid "
       "start byte"},

  };
  return cases;
}

TEST(CodeBtEncoding, SourceFilesReadAsCPythonReadsThem) {
  for (const EncodingCase& c : source_file_cases()) {
    SCOPED_TRACE(c.name);
    const ParseResult result = parse_python(c.bytes, "plan.py");
    if (std::string(c.message).empty()) {
      EXPECT_TRUE(result.module.has_value())
          << (result.syntax_error ? result.syntax_error->message : "");
      continue;
    }
    ASSERT_TRUE(result.syntax_error.has_value());
    EXPECT_EQ(result.syntax_error->rule_id, "CB001");
    EXPECT_EQ(result.syntax_error->message, c.message);
    EXPECT_EQ(result.syntax_error->begin.line, c.line);
    EXPECT_EQ(result.syntax_error->begin.column, c.column);
  }
}

// The text a parse reads: decoded, without the BOM, "\n" line breaks; string constants hold
// the characters the encoding gives.
TEST(CodeBtEncoding, DecodedTextAndConstants) {
  const auto constant = [](const std::string& bytes) {
    const ParseResult result = parse_python(bytes, "plan.py");
    EXPECT_TRUE(result.module.has_value());
    if (!result.module || result.module->body.size() != 1) return std::string("?");
    return result.module->body[0].value.string_value;
  };
  EXPECT_EQ(constant("# coding: latin-1\n'caf\xe9'\n"), "caf\xc3\xa9");
  EXPECT_EQ(constant("# coding: cp1252\n'\x80'\n"), "\xe2\x82\xac");
  EXPECT_EQ(constant("# coding: euc-jp\n'\xa4\xa2'\n"), "\xe3\x81\x82");
  EXPECT_EQ(parse_python("# coding: latin-1\nx = '\xe9'\r\n", "plan.py").text,
            "# coding: latin-1\nx = '\xc3\xa9'\n");
  EXPECT_EQ(parse_python("\xef\xbb\xbfx = 1\r\ny = 2\r", "plan.py").text, "x = 1\ny = 2\n");
  // A column after latin-1 characters counts them as one each, as in the decoded text.
  const ParseResult call =
      parse_python("# coding: latin-1\nif \xe9t\xe9():\n    pass\n", "plan.py");
  ASSERT_TRUE(call.module.has_value());
  EXPECT_EQ(call.module->body[0].value.span.end_column, 9);
  // Bad bytes in a comment of a declared UTF-8 file pass, as in CPython, and are quoted as
  // U+FFFD.
  EXPECT_EQ(parse_python("# coding: utf-8\nx = 1  # \xe9\n", "plan.py").text,
            "# coding: utf-8\nx = 1  # \xef\xbf\xbd\n");
  // An undecodable file is still shown, with U+FFFD for the bytes that are not UTF-8.
  EXPECT_EQ(parse_python("# coding: ascii\nx = '\xe9'\n", "plan.py").text,
            "# coding: ascii\nx = '\xef\xbf\xbd'\n");
}

// Text that is Unicode already (a response's `code` string) is read as compile() reads a str:
// the cookie is a comment, U+FEFF a character Python refuses.
TEST(CodeBtEncoding, UnicodeTextIgnoresCookiesAndKeepsTheBom) {
  const ParseResult cookie =
      parse_python("# coding: latin-1\n'caf\xc3\xa9'\n", "r.json", {}, CodeOrigin::unicode_text);
  ASSERT_TRUE(cookie.module.has_value());
  EXPECT_EQ(cookie.module->body.at(0).value.string_value, "caf\xc3\xa9");  // not mojibake
  EXPECT_EQ(cookie.text, "# coding: latin-1\n'caf\xc3\xa9'\n");
  EXPECT_TRUE(
      parse_python("# coding: foo\nx = 1\n", "r.json", {}, CodeOrigin::unicode_text).module);
  const ParseResult bom =
      parse_python("\xef\xbb\xbfx = 1\n", "r.json", {}, CodeOrigin::unicode_text);
  ASSERT_TRUE(bom.syntax_error.has_value());
  EXPECT_EQ(bom.syntax_error->message, "invalid non-printable character U+FEFF");
  EXPECT_EQ(bom.syntax_error->begin.line, 1);
  EXPECT_EQ(bom.syntax_error->begin.column, 1);
  const ParseResult bad =
      parse_python("x = 1\ny = '\xe9'\n", "r.json", {}, CodeOrigin::unicode_text);
  ASSERT_TRUE(bad.syntax_error.has_value());
  EXPECT_EQ(bad.syntax_error->message,
            "Non-UTF-8 code starting with '\\xe9' (a response is read as UTF-8)");
  EXPECT_EQ(bad.syntax_error->begin.line, 2);
  EXPECT_EQ(bad.syntax_error->begin.column, 6);
}

// --- the real interpreter --------------------------------------------------------------

std::string run_command(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (const std::size_t got = fread(buffer.data(), 1, buffer.size(), pipe.get()))
    out.append(buffer.data(), got);
  return out;
}

std::string last_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.pop_back();
  const std::size_t newline = text.rfind('\n');
  return newline == std::string::npos ? text : text.substr(newline + 1);
}

// Every row's file is run by python3 3.11 (each is a few assignments, nothing else), when it is
// installed: it must still say what the table says, and accept exactly what btcheck accepts. The
// runs are started together, so the table costs about one interpreter start per core.
TEST(CodeBtEncoding, TableMatchesTheRealInterpreter) {
  if (run_command("python3 -c 'import sys; print(sys.version_info[:2])' 2>/dev/null") !=
      "(3, 11)\n")
    GTEST_SKIP() << "python3 3.11 is not installed";
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("btcheck_encoding_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string command;
  for (const EncodingCase& c : source_file_cases()) {
    const fs::path file = dir / (std::string(c.name) + ".py");
    std::ofstream(file, std::ios::binary) << c.bytes;
    command += "(python3 -I -S -B '" + file.string() + "' >'" + file.string() +
               ".out' 2>&1 && echo OK >>'" + file.string() + ".out') & ";
  }
  run_command(command + "wait");
  for (const EncodingCase& c : source_file_cases()) {
    SCOPED_TRACE(c.name);
    const fs::path file = dir / (std::string(c.name) + ".py");
    std::ifstream in(file.string() + ".out", std::ios::binary);
    std::string said = last_line(std::string(std::istreambuf_iterator<char>(in), {}));
    if (const std::size_t at = said.find(file.string()); at != std::string::npos)
      said.replace(at, file.string().size(), "{file}");
    EXPECT_EQ(said, c.python);
    EXPECT_EQ(said == "OK", std::string(c.message).empty());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace btcheck::codebt
