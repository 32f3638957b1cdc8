// Helpers shared by the Code-BT tests: parse and check code against a fixture domain.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/python.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/diagnostics_report.hpp"

namespace btcheck::codebt::testing {

inline const domain::Domain& serve_domain() {
  static const domain::Domain domain =
      domain::load_domain(BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/domain.json");
  return domain;
}

inline const domain::Task& serve_task() {
  static const domain::Task task =
      domain::load_task(BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/task.json", serve_domain());
  return task;
}

// The outcome of linting one or more code texts (earlier rounds first).
struct Checked {
  std::vector<Diagnostic> findings;
  std::optional<tree::TreeDocument> tree;

  // "CB009@3" for each finding, in report order: rule id and line.
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const auto& f : report::sorted_findings(findings))
      out.push_back(f.rule_id + "@" + std::to_string(f.begin.line));
    return out;
  }
};

inline Checked check_code(const std::vector<std::string>& codes, ProgramOptions options = {},
                          const domain::Domain& domain = serve_domain()) {
  std::vector<Module> modules;
  modules.reserve(codes.size());
  Checked out;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    ParseResult parsed = parse_python(codes[i], "round" + std::to_string(i + 1) + ".py");
    if (parsed.syntax_error) {
      out.findings.push_back(*parsed.syntax_error);
      return out;
    }
    modules.push_back(std::move(*parsed.module));
  }
  std::vector<ProgramUnit> units;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    ProgramUnit unit;
    unit.file = modules[i].file;
    unit.module = &modules[i];
    unit.code = &codes[i];
    unit.under_check = i + 1 == codes.size();
    units.push_back(std::move(unit));
  }
  ProgramResult result = check_program(units, domain, options);
  out.findings = std::move(result.findings);
  out.tree = std::move(result.tree);
  return out;
}

inline Checked check_code(const std::string& code, ProgramOptions options = {}) {
  return check_code(std::vector<std::string>{code}, std::move(options));
}

}  // namespace btcheck::codebt::testing
