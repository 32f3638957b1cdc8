#include "btcheck/plan/repair.hpp"

#include <map>

#include "plan/formula_text.hpp"

namespace btcheck::plan {

std::optional<std::vector<PlanStep>> plan_precondition(const domain::Domain& domain,
                                                       const domain::Task& task, int action,
                                                       const std::vector<std::string>& args,
                                                       const std::vector<domain::GroundAtom>& state,
                                                       const RepairOptions& options) {
  const domain::Action& a = domain.actions.at(static_cast<std::size_t>(action));
  if (a.precondition.is_truth() || args.size() != a.params.size()) return std::nullopt;
  std::map<std::string, std::string> values;
  for (std::size_t i = 0; i < args.size(); ++i)
    values[a.params[i].name] = args[i];
  domain::Task sub = task;
  sub.goal = substitute(a.precondition, values);
  sub.unknown.clear();
  sub.one_of.clear();
  PlanOptions plan_options;
  plan_options.search = SearchKind::optimal;
  plan_options.max_states = options.max_states;
  plan_options.max_seconds = options.max_seconds;
  plan_options.initial_state = state;
  PlanResult result;
  try {
    result = find_plan(domain, sub, plan_options);
  } catch (const InputError&) {
    return std::nullopt;  // grounding beyond its limits: no hint rather than an error
  }
  if (result.status != PlanStatus::solved || result.steps.empty()) return std::nullopt;
  return result.steps;
}

std::string call_label(const domain::Domain& domain, const PlanStep& step) {
  std::string out = domain.actions.at(static_cast<std::size_t>(step.action)).name + "(";
  for (std::size_t i = 0; i < step.args.size(); ++i)
    out += (i ? ", " : "") + step.args[i];
  return out + ")";
}

}  // namespace btcheck::plan
