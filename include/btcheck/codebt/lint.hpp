// Linting Code-BT input end to end: a raw .py file or an LLM response (JSON holding the code,
// see response.hpp) is read, parsed by Python's parser, checked with the earlier rounds as
// context, and converted to a tree. Findings point into the files as the user has them (a
// position in code inside a JSON string maps to the JSON file's line and column).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/python.hpp"
#include "btcheck/codebt/response.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::codebt {

struct CodeFile {
  std::string path;  // as given; used in findings
  std::string text;
};

// Reads a file as bytes with the shared capped reader (read_input_file: a pipe or a device is
// read up to the cap, one that falls silent is refused); a missing or unreadable file, a
// directory or a file over the cap is an InputError (exit 2). The cap is the one responses share
// with the other JSON inputs; raw code has its own, smaller limit (ParseLimits::max_bytes), which
// is a finding.
CodeFile read_code_file(const std::string& path, std::size_t max_bytes = kDefaultMaxInputBytes);

// Phase 1's answer, read from its own file.
struct SelectionAnswer {
  CodeFile file;  // for reports that quote it
  ApiSelection selection;
};

// Reads phase 1's answer. Its format errors make it unusable (InputError, like an earlier
// round's), as does an answer without a selection.
SelectionAnswer read_selection_answer(const std::string& path, const domain::Domain& domain);
// The same for an answer already in memory (a generation loop's).
SelectionAnswer selection_answer_of(CodeFile file, const domain::Domain& domain);

// CB109 for a generation loop's round that was asked for the function `name` and defines only
// `defined`.
Diagnostic subtask_not_defined(const std::string& file, const std::string& name,
                               const std::vector<std::string>& defined);

struct CodeLintOptions {
  ProgramOptions program;
  ParseLimits limits;
  // The code under check may call only the conditions and actions phase 1 selected (CB025),
  // and should call each (CB026). Unset: the selection the code answer itself carries, if any.
  std::optional<SelectionAnswer> selection;
};

struct CodeLintResult {
  std::vector<Diagnostic> findings;  // format, syntax and rule findings of every round
  std::vector<std::pair<std::string, std::string>> sources;  // file -> text, for reports
  std::optional<tree::TreeDocument> tree;  // when the assembled program has no error
  std::vector<std::string> function_names;
  // The answer under check is phase 1's: a selection and no code (nothing to convert).
  std::optional<ApiSelection> selection_answer;
};

// `rounds`: the earlier rounds (context) first, the code under check last. A context round
// that cannot be read as code (format or syntax error) is an InputError: it was accepted
// before, so it is unusable input rather than a finding of this round.
CodeLintResult lint_code(const std::vector<CodeFile>& rounds, const domain::Domain& domain,
                         const CodeLintOptions& options = {});

// A session file lists earlier rounds: {"rounds": ["round1.py", "round2.json"]} (paths
// relative to the session file), optionally {"domain": "domain.json"}. Throws InputError.
struct Session {
  std::vector<std::string> rounds;
  std::string domain;  // "" when not given
};
Session load_session(const std::string& path);

}  // namespace btcheck::codebt
