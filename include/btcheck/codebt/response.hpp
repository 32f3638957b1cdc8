// LLM responses for the Code-BT linter: the code an answer holds, and the format problems of
// the answer itself (rules CB100-CB199, docs/codebt-response.md), located in the response file.
//
// A response is a raw `.py` file or a JSON object: `{"code": "def f():\n    ..."}`, optionally
// with `function` and `explanation`, or phase 1's API selection `{"conditions": [...],
// "actions": [...]}` (with or without `code`). Findings on the code itself (CB0xx) are made
// on `ExtractedCode::code` and mapped into the file with `map_to_file`.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/codebt/program.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/rule.hpp"
#include "btcheck/domain/domain.hpp"

namespace btcheck::codebt {

struct ExtractedCode {
  std::string file;
  // True when `code` came from a JSON string (map_to_file goes through its escapes); false
  // for a raw .py file or a fenced Python block, whose positions are the file's.
  bool is_json = false;
  // The Python source ("" when none could be extracted). A markdown fence inside `code`
  // (```python ... ```) is blanked out, line breaks kept, so positions still map exactly.
  std::string code;
  std::optional<ApiSelection> selection;
  std::string function;  // the `function` field, if any: the name the code should define
  SourceLocation function_where;
  std::vector<Diagnostic> findings;  // format problems (CB1xx), located in the response file

  // Maps a position in `code` (line, column from 1; columns in characters) to the response
  // file's line:col, through JSON string escapes (\n, \", \uXXXX, surrogate pairs), so that
  // rule findings on the code point into the file. For a raw .py file it is the identity.
  SourceLocation map_to_file(int code_line, int code_column) const;

  // Where the code starts in the file: the first character of the `code` string (after its
  // quote), or 1:1 for a raw file.
  SourceLocation code_start;

 private:
  friend ExtractedCode extract_code(std::string_view, const std::string&, const domain::Domain*);
  // Set for JSON responses: decoded position -> file position, through the string's escapes.
  std::function<SourceLocation(int, int)> map_;
};

// Reads a response file's text: `.py` is raw code; anything else is a JSON response, also when
// it is wrapped in a markdown code fence (```json ... ```) or prose (the fence or prose is
// removed with a warning, CB107). `domain`, when given, checks the selection's names. Never
// throws for a bad response: its problems are findings.
ExtractedCode extract_code(std::string_view text, const std::string& file_name,
                           const domain::Domain* domain);

// CB110, for a check that plans (the pipeline facade): with only the actions of `selection`
// the goal cannot be reached, and a plan over the whole library also uses `missing` (domain
// names, in plan order).
Diagnostic selection_cannot_reach_goal(const ApiSelection& selection, const std::string& file,
                                       const std::vector<std::string>& missing);
bool is_selection_task_finding(const Diagnostic& finding);  // CB110

// Every CB1xx rule, registered by code, and what reports list of them (SARIF, docs/rules.md).
const RuleCatalogue& response_rule_catalogue();
const std::vector<RuleInfo>& response_rules();

}  // namespace btcheck::codebt
