#include "btcheck/diagnostics/rule.hpp"

#include <algorithm>
#include <stdexcept>

namespace btcheck {

Diagnostic Rule::finding(SourceLocation where, std::string message, std::string help) const {
  return finding(severity, std::move(where), std::move(message), std::move(help));
}

Diagnostic Rule::finding(Severity case_severity, SourceLocation where, std::string message,
                         std::string help) const {
  Diagnostic d;
  d.rule_id = std::string(code);
  d.severity = case_severity;
  d.message = std::move(message);
  d.begin = std::move(where);
  d.help = std::move(help);
  return d;
}

RuleInfo Rule::info() const {
  std::string help = fix.empty() ? std::string(summary) + " See " + std::string(docs) + ", rule " +
                                       std::string(code) + "."
                                 : std::string(fix);
  return RuleInfo{std::string(code), std::string(name), std::string(summary), std::move(help),
                  severity};
}

RuleCatalogue::RuleCatalogue(std::vector<const Rule*> rules) : rules_(std::move(rules)) {
  std::sort(rules_.begin(), rules_.end(),
            [](const Rule* a, const Rule* b) { return a->code < b->code; });
  const auto twice =
      std::adjacent_find(rules_.begin(), rules_.end(),
                         [](const Rule* a, const Rule* b) { return a->code == b->code; });
  if (twice != rules_.end())
    throw std::logic_error("rule code " + std::string((*twice)->code) + " registered twice");
  for (const Rule* rule : rules_)
    infos_.push_back(rule->info());
}

const Rule* RuleCatalogue::find(std::string_view code) const {
  const auto it =
      std::lower_bound(rules_.begin(), rules_.end(), code,
                       [](const Rule* rule, std::string_view c) { return rule->code < c; });
  return it != rules_.end() && (*it)->code == code ? *it : nullptr;
}

}  // namespace btcheck
