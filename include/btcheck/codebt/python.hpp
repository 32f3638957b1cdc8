// Python's own parser, embedded: code is parsed by CPython 3.11 (compile with PyCF_ONLY_AST,
// nothing is executed, nothing is imported) and its AST converted to the project's model
// (ast.hpp). A syntax error is reported as Python reports it: its message, line and column.
//
// Columns: Python's SyntaxError counts characters, its AST nodes count UTF-8 bytes; both are
// converted to characters (code points) counted from 1, the unit of every btcheck location.
// A source file's bytes are read as CPython 3.11 reads them (PEP 263: a UTF-8 byte order mark, a
// coding cookie on line 1 or 2); text that is already Unicode (an LLM response's `code` string)
// is read as UTF-8, with cookies as plain comments (docs/codebt.md, "Encodings").
//
// CPython has one interpreter per process: libpython is opened and the interpreter started on
// first use (isolated config: no environment variables, no site import, no signal handlers), and
// it lives until the process exits. btcheck is not linked with libpython; inside a process that
// already has Python (a Python host), that Python is used. Parsing holds Python's global lock, so
// parses are serialised; everything else (the rules, conversion) runs on any thread without it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "btcheck/codebt/ast.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::codebt {

struct ParseLimits {
  std::size_t max_bytes = 4u << 20;  // larger code is a finding, not parsed
  int max_depth = 400;               // AST nesting converted (Python itself stops near 100-200)
};

// What the bytes given to parse_python are.
enum class CodeOrigin {
  // The bytes of a Python source file: a UTF-8 byte order mark or a coding cookie says the
  // encoding, UTF-8 otherwise, as when CPython reads a module.
  source_file,
  // Text that already is Unicode, as UTF-8: the cookie is a comment and U+FEFF a character, as
  // for Python's compile() of a str.
  unicode_text,
};

struct ParseResult {
  std::optional<Module> module;            // present when the code parsed
  std::optional<Diagnostic> syntax_error;  // present when it did not (rule CB001)
  // The code as Python read it: UTF-8, the byte order mark removed, a source file's line breaks
  // as "\n" (CPython counts a lone "\r" as one). Every position in `module` and
  // `syntax_error` is a position in it, so it is the text to quote and to fix. When the bytes
  // could not be decoded, they are shown with U+FFFD for each bad byte.
  std::string text;
};

// Parses `code` (the contents of `file_name`, used in locations). Never throws for bad code;
// throws InputError at `file_name` when libpython cannot be loaded (saying what to install), and
// std::runtime_error when the interpreter itself cannot start.
ParseResult parse_python(std::string_view code, const std::string& file_name,
                         const ParseLimits& limits = {},
                         CodeOrigin origin = CodeOrigin::source_file);

// Loads libpython and starts the interpreter now (otherwise the first parse does), so that
// start-up is not counted in the first parse (benchmarks) and failures surface early; throws
// std::runtime_error when it cannot.
void start_python();

}  // namespace btcheck::codebt
