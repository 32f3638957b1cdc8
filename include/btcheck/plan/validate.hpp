// Plan validation as VAL does it: replay the plan from the initial state with the domain's
// exact semantics and report the first step that cannot be taken (an unknown action or
// object, a wrong number or type of arguments, or a precondition that does not hold, named
// down to the literal), or, after the last step, the goal literals that do not hold. Each
// problem carries repair advice: the actions that achieve the missing literal, those
// applicable at that point first.
#pragma once

#include <string>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/plan/plan_file.hpp"

namespace btcheck::plan {

struct PlanCheck {
  bool valid = false;
  std::size_t steps = 0;
  // Errors, each at its place: the step in the plan file, or the goal literal in the task.
  std::vector<Diagnostic> problems;
  std::vector<std::string> notes;  // what the replay assumes (failure outcomes, events)
};

// InputError when the task cannot be planned over (see find_plan). `initial_state` (not null):
// replay from the state where exactly these atoms hold (PlanOptions::initial_state).
PlanCheck validate_plan(const domain::Domain& domain, const domain::Task& task,
                        const std::vector<WrittenStep>& plan,
                        const std::vector<domain::GroundAtom>* initial_state = nullptr);

}  // namespace btcheck::plan
