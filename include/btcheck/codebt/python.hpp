// Python's own parser, embedded: code is parsed by CPython 3.11 (compile with PyCF_ONLY_AST,
// nothing is executed, nothing is imported) and its AST converted to the project's model
// (ast.hpp). A syntax error is reported as Python reports it: its message, line and column.
//
// Columns: Python's SyntaxError counts characters, its AST nodes count UTF-8 bytes; both are
// converted to characters (code points) counted from 1, the unit of every btcheck location.
// The code is read as UTF-8 whatever its coding cookie says.
//
// CPython has one interpreter per process: it is started on first use (isolated config: no
// environment variables, no site import, no signal handlers) and lives until the process
// exits. Parsing holds Python's global lock, so parses are serialised; everything else (the
// rules, conversion) runs on any thread without it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "btcheck/codebt/ast.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::codebt {

// Rule id of a syntax error in the code under check (a finding, exit 1).
inline constexpr std::string_view kSyntaxErrorRule = "CB001";

struct ParseLimits {
  std::size_t max_bytes = 4u << 20;  // larger code is a finding, not parsed
  int max_depth = 400;               // AST nesting converted (Python itself stops near 100-200)
};

struct ParseResult {
  std::optional<Module> module;            // present when the code parsed
  std::optional<Diagnostic> syntax_error;  // present when it did not (rule CB001)
};

// Parses `code` (the contents of `file_name`, used in locations). Never throws for bad code;
// throws std::runtime_error only when the interpreter itself cannot start.
ParseResult parse_python(std::string_view code, const std::string& file_name,
                         const ParseLimits& limits = {});

// Starts the interpreter now (otherwise the first parse does), so that start-up is not
// counted in the first parse (benchmarks) and failures surface early.
void start_python();

}  // namespace btcheck::codebt
