// The output formats of a lint run, declared once: `btcheck lint --format` takes its choices
// and their help from this list, and docs/ci.md is checked against it. Adding a format is one
// entry here and its renderer.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/report/diagnostics_report.hpp"

namespace btcheck::report {

// Everything a format may need to know about the run, besides the findings.
struct FindingsRun {
  const std::vector<Diagnostic>* findings = nullptr;
  const SourceMap* sources = nullptr;               // texts the findings quote
  const std::vector<std::string>* files = nullptr;  // the files checked, as given
  const std::vector<RuleInfo>* rules = nullptr;     // every rule of the run's catalogues
  std::string_view tool_version;
  std::string_view base_dir;  // SARIF's %SRCROOT%
  Severity fail_on = Severity::error;
  FeedbackOptions feedback;  // the answer the feedback asks for
};

struct FindingsFormat {
  std::string_view name;     // the --format value
  std::string_view summary;  // one line for --help and the docs
  std::string (*render)(const FindingsRun& run);
};

std::span<const FindingsFormat> findings_formats();
const FindingsFormat* find_findings_format(std::string_view name);  // nullptr when unknown

}  // namespace btcheck::report
