// Repair hints (issue 10, item 8): the planner's shortest sequence of domain actions that makes
// one action's precondition hold from a given state, for a simulation counterexample whose
// failing node is that action. Bounded and deterministic: A* (optimal, so the sequence is a
// shortest one) under a state limit; no hint when the limit is reached, when the precondition
// cannot be made to hold, or when it already holds. docs/repair-hints.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/plan/planner.hpp"

namespace btcheck::plan {

struct RepairOptions {
  std::size_t max_states = 20000;  // states the search stores; the bound that decides
  // No time limit by default: the state bound decides, so a hint never depends on the load.
  double max_seconds = 0;
};

// The steps that make the precondition of `action` (an index into Domain::actions) applied to
// `args` (object names) hold from the state where exactly `state` is true; nullopt when there is
// no such sequence within the limits or the precondition already holds. `task` gives the
// objects. Actions marked primitive are not used (as in every plan).
std::optional<std::vector<PlanStep>> plan_precondition(const domain::Domain& domain,
                                                       const domain::Task& task, int action,
                                                       const std::vector<std::string>& args,
                                                       const std::vector<domain::GroundAtom>& state,
                                                       const RepairOptions& options = {});

// "open(fridge.n.01_1)": a step as a behaviour tree's node label writes the call.
std::string call_label(const domain::Domain& domain, const PlanStep& step);

}  // namespace btcheck::plan
