// The configuration of `btcheck lint` in a file (docs/ci.md): `btcheck.toml`, or the table
// `[tool.btcheck]` of a `pyproject.toml`, found in the linted file's folder or the nearest one
// above it; or the file `--config` names. Read with cpptoml (Debian's libcpptoml-dev).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace btcheck::cli {

struct LintConfig {
  std::string file;  // where it was read from (for messages), "" when there is none
  std::vector<std::string> select, ignore;
  std::vector<std::string> exclude;     // globs, made relative to the working directory
  std::vector<std::string> models;      // paths, made relative to the working directory
  std::vector<std::string> blackboard;  // entries the application sets (--blackboard)
  std::optional<std::string> fail_on;
  std::optional<bool> fail_on_verdict;
};

// The nearest btcheck.toml, or pyproject.toml with a [tool.btcheck] table, in `start` (a folder)
// or above it; nullopt when there is none. A btcheck.toml wins over a pyproject.toml in the same
// folder.
std::optional<std::string> find_lint_config(const std::string& start);

// Reads a configuration file; throws InputError (file:line: message) for TOML errors, unknown
// keys (with a did-you-mean) and values of the wrong type.
LintConfig read_lint_config(const std::string& path);

}  // namespace btcheck::cli
