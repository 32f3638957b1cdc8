// The `feedback` renderer: findings as a short numbered list an LLM can act on in its next
// answer. It says what is wrong, where (by line, since the model sees its own text), and how to
// fix it; it repeats the expected answer format last, because models follow the most recent
// instruction best. No caret art: a model reads the quoted line, not columns.
#include <set>

#include <fmt/format.h>

#include "btcheck/report/diagnostics_report.hpp"
#include "report/source_lines.hpp"

namespace btcheck::report {
namespace {

constexpr std::size_t kMaxQuoteCharacters = 120;

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

// The first `max_characters` code points of `s`, with "..." when something was cut.
std::string cut(const std::string& s, std::size_t max_characters) {
  std::size_t characters = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;
    if (characters++ == max_characters) return s.substr(0, i) + "...";
  }
  return s;
}

std::string counted(std::size_t n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

std::string where_text(const Diagnostic& d, bool with_file) {
  std::string out;
  if (with_file && !d.begin.file.empty()) out = d.begin.file + ", ";
  if (d.in_code) {
    // The model wrote the code, not the JSON around it: its line in the code.
    out += fmt::format("line {} of the code", d.in_code->line);
    if (!d.in_code->function.empty()) out += fmt::format(" (in `{}`)", d.in_code->function);
  } else if (d.begin.known())
    out += fmt::format("line {}", d.begin.line);
  else
    out += with_file ? "whole file" : "the whole input";
  return out;
}

// The fix in one line: its message, and the text to write when that is one line the message
// does not already quote (an edit that spans lines, as moving a return under `else:`, is
// described by its message alone).
std::string fix_text(const Fix& fix) {
  std::string out = fix.message;
  if (fix.edits.size() == 1 && !fix.edits.front().replacement.empty() &&
      fix.edits.front().replacement.find('\n') == std::string::npos &&
      out.find(fix.edits.front().replacement) == std::string::npos) {
    if (!out.empty()) out += ": ";
    out += "write `" + cut(fix.edits.front().replacement, kMaxQuoteCharacters) + "`";
  }
  return out;
}

}  // namespace

std::string render_feedback(const std::vector<Diagnostic>& findings, const SourceMap& sources,
                            const FeedbackOptions& options) {
  const std::string subject = options.subject.empty() ? "The input" : options.subject;
  if (findings.empty()) return subject + ": no problems found.\n";

  const std::vector<Diagnostic> sorted = sorted_findings(findings);
  std::set<std::string> files;
  std::size_t errors = 0, warnings = 0, notes = 0;
  for (const Diagnostic& d : sorted) {
    files.insert(d.begin.file);
    (d.severity == Severity::error ? errors : d.severity == Severity::warning ? warnings : notes)++;
  }
  std::vector<std::string> tally;
  if (errors > 0) tally.push_back(counted(errors, "error"));
  if (warnings > 0) tally.push_back(counted(warnings, "warning"));
  if (notes > 0) tally.push_back(counted(notes, "note"));
  std::string out = fmt::format("{} has {} ({}):\n", subject, counted(sorted.size(), "problem"),
                                fmt::join(tally, ", "));
  const bool with_file = files.size() > 1;
  int number = 0;
  detail::SourceLines lines(sources);
  for (const Diagnostic& d : sorted) {
    out += fmt::format("{}. {}, {} {}: {}\n", ++number, where_text(d, with_file),
                       to_string(d.severity), d.rule_id, d.message);
    const auto code_line =
        d.in_code ? lines.line(d.in_code->source, d.in_code->line) : std::nullopt;
    if (code_line) {
      const std::string quote = trimmed(*code_line);
      if (!quote.empty()) out += "   at: " + cut(quote, kMaxQuoteCharacters) + "\n";
    } else if (d.begin.known()) {
      if (const auto line = lines.line(d.begin.file, d.begin.line)) {
        const std::string quote = trimmed(*line);
        if (!quote.empty()) out += "   at: " + cut(quote, kMaxQuoteCharacters) + "\n";
      }
    }
    if (!d.help.empty()) out += "   how to fix: " + d.help + "\n";
    if (d.fix) {
      const std::string text = fix_text(*d.fix);
      if (!text.empty()) out += "   fix: " + text + "\n";
    }
  }
  if (!options.answer_format.empty()) out += "Answer format: " + options.answer_format + "\n";
  return out;
}

}  // namespace btcheck::report
