#include "btcheck/report/findings_formats.hpp"

#include <array>

namespace btcheck::report {
namespace {

std::string as_text(const FindingsRun& run) {
  return render_text(*run.findings, *run.sources);
}
std::string as_json(const FindingsRun& run) {
  return render_json(*run.findings);
}
std::string as_sarif(const FindingsRun& run) {
  return render_sarif(*run.findings, *run.rules, run.tool_version, run.base_dir);
}
std::string as_github(const FindingsRun& run) {
  return render_github(*run.findings);
}
std::string as_feedback(const FindingsRun& run) {
  return render_feedback(*run.findings, *run.sources, run.feedback);
}
std::string as_junit(const FindingsRun& run) {
  JunitOptions options;
  options.fail_on = run.fail_on;
  return render_junit(*run.findings, *run.files, *run.rules, options);
}

constexpr std::array<FindingsFormat, 6> kFormats{{
    {"text", "file:line:col: severity[ID]: message, the line quoted, help and fix", as_text},
    {"json", "an array of findings (ruff's JSON shape)", as_json},
    {"sarif", "SARIF 2.1.0, for code-scanning upload", as_sarif},
    {"github", "GitHub Actions workflow commands (annotations)", as_github},
    {"feedback", "a numbered block for an LLM's next prompt, the answer format last", as_feedback},
    {"junit", "JUnit XML, one testcase per rule and file", as_junit},
}};

}  // namespace

std::span<const FindingsFormat> findings_formats() {
  return kFormats;
}

const FindingsFormat* find_findings_format(std::string_view name) {
  for (const FindingsFormat& format : kFormats)
    if (format.name == name) return &format;
  return nullptr;
}

}  // namespace btcheck::report
