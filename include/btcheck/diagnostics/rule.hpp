// Rules as types: each rule of a catalogue is one `Rule` object with a stable code, and every
// finding is made from it, so a check cannot misspell an id or drift from the documented
// severity. A catalogue registers its rules by code; SARIF, JUnit and the docs check read it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck {

// The page every rule is documented on, under the heading `#### <code> — <name> (<severity>`.
inline constexpr std::string_view kRulesPage = "docs/rules.md";

struct Rule {
  std::string_view code;     // "BT012": the id in every report; never reused for another check
  std::string_view name;     // what it reports, in a few words: the docs heading, SARIF's
                             // shortDescription
  std::string_view summary;  // what it checks and why: SARIF's fullDescription
  // How to fix a finding, in general (SARIF's help). Empty: each finding's help says how, and
  // SARIF's help points at the docs entry instead.
  std::string_view fix;
  Severity severity = Severity::error;  // the default; a check may report a case differently
  std::string_view docs = kRulesPage;   // where the rule is documented

  // A finding of this rule at `where` with the default severity; the check words the message
  // and the finding's help (they name what it found) and may add a Fix.
  Diagnostic finding(SourceLocation where, std::string message, std::string help = {}) const;
  // Same, for a case the rule reports at another severity than its default (BT009's ambiguous
  // main tree is a warning, BT031's good verdict a note).
  Diagnostic finding(Severity case_severity, SourceLocation where, std::string message,
                     std::string help = {}) const;

  // What reports list about the rule (SARIF's rules array).
  RuleInfo info() const;
};

// The rules of one checker, registered by code.
class RuleCatalogue {
 public:
  // Sorts by code. Throws std::logic_error when two rules share a code (a programming error
  // that the test suite catches at start).
  explicit RuleCatalogue(std::vector<const Rule*> rules);

  const Rule* find(std::string_view code) const;  // nullptr when the code is not registered
  const std::vector<const Rule*>& rules() const { return rules_; }
  const std::vector<RuleInfo>& infos() const { return infos_; }  // in code order

 private:
  std::vector<const Rule*> rules_;
  std::vector<RuleInfo> infos_;
};

}  // namespace btcheck
