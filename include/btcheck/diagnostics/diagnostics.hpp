// Diagnostics shared by every btcheck module: source locations, findings, and the error that
// means "this input cannot be used" (the CLI maps it to exit code 2).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace btcheck {

// A place in a user's file. Lines and columns count from 1; 0 means "not known".
// Columns count Unicode code points (characters), not bytes.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return line > 0; }
};

// "file:line:col" (parts that are unknown are left out).
std::string to_string(const SourceLocation& where);

enum class Severity { note, warning, error };
std::string_view to_string(Severity severity);

// Replace the text from `begin` up to (not including) `end` with `replacement`. An unknown
// `end` means an insertion at `begin`.
struct TextEdit {
  SourceLocation begin;
  SourceLocation end;
  std::string replacement;
};

// A machine-applicable fix: what it does, and the edits that make it.
struct Fix {
  std::string message;
  std::vector<TextEdit> edits;
};

// What a rule checks, for reports that list rules (SARIF).
struct RuleInfo {
  std::string id;
  std::string short_description;
  std::string full_description;
  std::string help_uri_or_text;  // an http(s) URL, or help text
  Severity default_severity = Severity::error;
};

// Where a finding is inside code that came embedded in another file — the `code` string of a
// JSON answer, with its escapes — as the model wrote the code: an LLM cannot act on "line 1,
// column 1790" of a one-line JSON answer, but it can on "line 4 of the code". Lines and columns
// count from 1 (columns in code points), 0 when not known.
struct CodePosition {
  std::string source;  // the decoded code's key in a report's sources (code_source_name())
  int line = 0;
  int column = 0;
  int end_line = 0;
  int end_column = 0;
  std::string function;  // the function it is in, when there is one
};

// The key under which the decoded code of `file` (a JSON answer) is kept among the sources a
// report quotes from: "answer.json#code".
std::string code_source_name(std::string_view file);

// One finding of a check, with the span it points at and how to fix it.
struct Diagnostic {
  std::string rule_id;
  Severity severity = Severity::error;
  std::string message;
  SourceLocation begin;
  SourceLocation end;  // may be unknown; then the span is the single position `begin`
  std::string help;
  std::optional<Fix> fix;
  std::optional<CodePosition> in_code;  // set when `begin` is in a file that embeds the code
};

// Thrown by readers and compilers when the input is unusable. The CLI prints
// "file:line:col: error: message" and exits with 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message, std::string help = {});

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::string& help() const { return help_; }

 private:
  SourceLocation where_;
  std::string message_;
  std::string help_;
};

// Up to `max_suggestions` names from `candidates` that are close to `name` (edit distance,
// case-insensitive match first), best first. Empty when nothing is close enough.
std::vector<std::string> closest_names(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_suggestions = 3);

// "; did you mean `x`?" / "; did you mean `x` or `y`?" or "" when nothing is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

// Line and column (1-based, column in code points) of byte `offset` in `text`.
SourceLocation location_of_offset(std::string_view text, std::size_t offset, std::string file);

}  // namespace btcheck
