// Renderers for lists of findings (Diagnostics): a compiler-style text for a terminal, a
// ruff-shaped JSON array, SARIF 2.1.0 for GitHub code scanning, and GitHub Actions workflow
// commands. All are deterministic: findings are sorted by file, line, column and rule id (then
// message and end, so ties are stable too), and the same input gives the same bytes.
//
// Spans: `Diagnostic::end` (and `TextEdit::end`) is the position just after the last character
// of the span, as in ruff's `end_location` and SARIF's `endColumn`. An unknown end means the
// span is the single character at `begin`. Columns count characters (code points).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::report {

// File name (as in SourceLocation::file) -> that file's text.
using SourceMap = std::map<std::string, std::string, std::less<>>;

// The findings in report order: file, line, column, rule id, message, end line, end column.
std::vector<Diagnostic> sorted_findings(const std::vector<Diagnostic>& findings);

// One block per finding:
//   file:line:col: error[ID]: message
//   <the source line, when the file is in `sources`>
//   <caret line: tabs copied from the source so it aligns, `^` then `~` under the span>
//     help: ...
// then "N errors, M warnings" (", K notes" appended when there are notes).
std::string render_text(const std::vector<Diagnostic>& findings, const SourceMap& sources);

// An array shaped like ruff's `--output-format json`: code, message, severity, filename,
// location {row, column}, end_location, fix (null or {message, edits}), help, url (null).
// Rows and columns are 1-based; 0 means unknown. Ends to an unknown position equal the begin.
nlohmann::ordered_json diagnostics_json(const std::vector<Diagnostic>& findings);
std::string render_json(const std::vector<Diagnostic>& findings);  // 2-space indent + '\n'

// SARIF 2.1.0 log with one run. `rules` describe known rules; the driver lists, sorted by id,
// the given rules and every rule id a finding uses (an unknown id gets an entry whose
// descriptions are the id). URIs are relative to `base_dir` (forward slashes, uriBaseId
// %SRCROOT%); a file outside `base_dir` keeps its path without a uriBaseId.
nlohmann::ordered_json diagnostics_sarif(const std::vector<Diagnostic>& findings,
                                         const std::vector<RuleInfo>& rules,
                                         std::string_view tool_version, std::string_view base_dir);
std::string render_sarif(const std::vector<Diagnostic>& findings,
                         const std::vector<RuleInfo>& rules, std::string_view tool_version,
                         std::string_view base_dir);

// GitHub Actions workflow commands, one line per finding:
//   ::error file=F,line=L,col=C,endLine=L2,endColumn=C2,title=ID::message
// (`warning` / `notice` for the other severities; unknown properties are left out).
std::string render_github(const std::vector<Diagnostic>& findings);

// GitHub's escaping for workflow-command data (% \r \n) and properties (also : and ,).
std::string github_escape_data(std::string_view text);
std::string github_escape_property(std::string_view text);

// Feedback for an LLM's next attempt (shared by the tree verifier and the Code-BT linter).
struct FeedbackOptions {
  std::string subject;        // what was checked, e.g. "Your behaviour tree" or "Your code"
  std::string answer_format;  // restated at the end: what the next answer must look like
};
// A compact numbered block written for an LLM, ready to paste into the next prompt: each
// problem with its line, what is wrong and how to fix it (help, and fix text when known),
// then the answer format. Empty findings: a one-line "no problems found".
//   Your behaviour tree has 2 problems (1 error, 1 warning):
//   1. line 12, error BT010: unknown node type `SequenceStar`
//      at: <SequenceStar name="x">
//      how to fix: ...
//      fix: replace it with `SequenceWithMemory`
//   ...
//   Answer format: ...
// File names are shown only when the findings span several files. Deterministic, no carets;
// quoted source lines are trimmed and cut at 120 characters.
std::string render_feedback(const std::vector<Diagnostic>& findings, const SourceMap& sources,
                            const FeedbackOptions& options);

// JUnit XML (the schema Jenkins, GitLab and GitHub test reporters read): one <testsuite> per
// file in `files` (and per other file a finding names), one <testcase> per rule of `rules`
// (and per other rule id a finding uses), named "ID: short description". A testcase fails
// (<failure>, one per finding, "line:col: message") when its rule has a finding at or above
// `fail_on` in that file; findings below it go to the testcase's <system-out>.
struct JunitOptions {
  std::string suites_name = "btcheck lint";
  Severity fail_on = Severity::error;
};
std::string render_junit(const std::vector<Diagnostic>& findings,
                         const std::vector<std::string>& files, const std::vector<RuleInfo>& rules,
                         const JunitOptions& options);

// 0 when no finding has a severity at or above `fail_on`, else 1.
int exit_code_for(const std::vector<Diagnostic>& findings, Severity fail_on);

}  // namespace btcheck::report
