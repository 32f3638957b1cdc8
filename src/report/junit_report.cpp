// The `junit` renderer. Decision: one testcase per rule checked (not per tree), so a CI
// dashboard shows the same test names on every run and its history says "BT012 started failing
// in file X"; a file with no findings still shows all its rules passing.
#include <map>
#include <set>

#include <tinyxml2.h>

#include <fmt/format.h>

#include "btcheck/report/diagnostics_report.hpp"

namespace btcheck::report {
namespace {

struct RuleFindings {
  std::vector<const Diagnostic*> failures;
  std::vector<const Diagnostic*> below;  // under --fail-on: reported, not failing
};

std::string finding_line(const Diagnostic& d) {
  std::string where;
  if (d.begin.known())
    where = d.begin.column > 0 ? fmt::format("{}:{}: ", d.begin.line, d.begin.column)
                               : fmt::format("{}: ", d.begin.line);
  return where + std::string(to_string(d.severity)) + ": " + d.message +
         (d.help.empty() ? "" : " (help: " + d.help + ")");
}

}  // namespace

std::string render_junit(const std::vector<Diagnostic>& findings,
                         const std::vector<std::string>& files, const std::vector<RuleInfo>& rules,
                         const JunitOptions& options) {
  std::map<std::string, std::string> rule_names;  // id -> testcase name
  for (const RuleInfo& r : rules)
    rule_names.emplace(r.id,
                       r.short_description.empty() ? r.id : r.id + ": " + r.short_description);
  std::vector<std::string> suite_order = files;
  std::set<std::string> known_files(files.begin(), files.end());
  const std::vector<Diagnostic> sorted = sorted_findings(findings);
  std::map<std::string, std::map<std::string, RuleFindings>> by_file;
  for (const Diagnostic& d : sorted) {
    if (known_files.insert(d.begin.file).second) suite_order.push_back(d.begin.file);
    rule_names.emplace(d.rule_id, d.rule_id);
    RuleFindings& slot = by_file[d.begin.file][d.rule_id];
    (d.severity >= options.fail_on ? slot.failures : slot.below).push_back(&d);
  }

  tinyxml2::XMLPrinter printer;
  printer.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
  std::size_t total_tests = 0, total_failures = 0;
  for (const std::string& file : suite_order) {
    total_tests += rule_names.size();
    for (const auto& [id, slot] : by_file[file])
      if (!slot.failures.empty()) ++total_failures;
  }
  printer.OpenElement("testsuites");
  printer.PushAttribute("name", options.suites_name.c_str());
  printer.PushAttribute("tests", static_cast<int64_t>(total_tests));
  printer.PushAttribute("failures", static_cast<int64_t>(total_failures));
  printer.PushAttribute("errors", 0);
  for (const std::string& file : suite_order) {
    const auto& rules_found = by_file[file];
    std::size_t failures = 0;
    for (const auto& [id, slot] : rules_found)
      if (!slot.failures.empty()) ++failures;
    printer.OpenElement("testsuite");
    printer.PushAttribute("name", file.c_str());
    printer.PushAttribute("tests", static_cast<int64_t>(rule_names.size()));
    printer.PushAttribute("failures", static_cast<int64_t>(failures));
    printer.PushAttribute("errors", 0);
    printer.PushAttribute("skipped", 0);
    for (const auto& [id, name] : rule_names) {
      printer.OpenElement("testcase");
      printer.PushAttribute("classname", file.c_str());
      printer.PushAttribute("name", name.c_str());
      if (const auto it = rules_found.find(id); it != rules_found.end()) {
        for (const Diagnostic* d : it->second.failures) {
          printer.OpenElement("failure");
          printer.PushAttribute("message", d->message.c_str());
          printer.PushAttribute("type", std::string(to_string(d->severity)).c_str());
          printer.PushText(finding_line(*d).c_str());
          printer.CloseElement();
        }
        if (!it->second.below.empty()) {
          std::string text;
          for (const Diagnostic* d : it->second.below)
            text += finding_line(*d) + "\n";
          printer.OpenElement("system-out");
          printer.PushText(text.c_str());
          printer.CloseElement();
        }
      }
      printer.CloseElement();
    }
    printer.CloseElement();
  }
  printer.CloseElement();
  return printer.CStr();
}

}  // namespace btcheck::report
