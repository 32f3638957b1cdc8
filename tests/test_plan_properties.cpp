// Properties of the planner on random small problems (blocksworld towers, gripper, logistics):
// every plan found validates, A*'s cost is at most the greedy search's, and the two agree on
// whether a plan exists, and A* finds the same cost with LM-cut as with h_max.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/plan/plan_file.hpp"
#include "btcheck/plan/planner.hpp"
#include "btcheck/plan/validate.hpp"
#include "plan_instances.hpp"

namespace btcheck::plan {
namespace {

const domain::Domain& parsed_domain(const std::string& file) {
  // Parsed once per domain; the tests only read them.
  static const domain::Domain blocks = domain::parse_domain_pddl(
      testing::ipc_fixture("blocksworld-domain.pddl"), "blocksworld-domain.pddl");
  static const domain::Domain gripper =
      domain::parse_domain_pddl(testing::ipc_fixture("gripper-domain.pddl"), "gripper-domain.pddl");
  static const domain::Domain logistics = domain::parse_domain_pddl(
      testing::ipc_fixture("logistics-domain.pddl"), "logistics-domain.pddl");
  return file == "blocks" ? blocks : file == "gripper" ? gripper : logistics;
}

bool validates(const domain::Domain& d, const domain::Task& t, const PlanResult& result) {
  const PlanCheck check = validate_plan(d, t, read_plan(format_plan_ipc(result), "found.plan"));
  return check.valid && check.steps == result.steps.size();
}

void check_problem(const domain::Domain& d, const std::string& text) {
  const domain::Task t = domain::parse_task_pddl(text, "random.pddl", d);
  PlanOptions fast_options;
  fast_options.max_seconds = 20;
  PlanOptions optimal_options = fast_options;
  optimal_options.search = SearchKind::optimal;
  const PlanResult fast = find_plan(d, t, fast_options);
  const PlanResult optimal = find_plan(d, t, optimal_options);
  RC_ASSERT(fast.status != PlanStatus::time_limit && optimal.status != PlanStatus::time_limit);
  RC_ASSERT(fast.status != PlanStatus::state_limit && optimal.status != PlanStatus::state_limit);
  RC_ASSERT(fast.status == optimal.status);
  if (fast.status != PlanStatus::solved) return;
  RC_ASSERT(validates(d, t, fast));
  RC_ASSERT(validates(d, t, optimal));
  RC_ASSERT(optimal.cost <= fast.cost);
  // LM-cut and h_max are both admissible: A* finds the same optimal cost with either.
  PlanOptions hmax_options = optimal_options;
  hmax_options.optimal_heuristic = OptimalHeuristic::hmax;
  const PlanResult hmax = find_plan(d, t, hmax_options);
  RC_ASSERT(hmax.status == PlanStatus::solved);
  RC_ASSERT(hmax.cost == optimal.cost);
}

RC_GTEST_PROP(PlanProperty, BlocksworldPlansValidateAndAStarIsNoWorse, (uint32_t seed)) {
  const int blocks = 1 + static_cast<int>(seed % 5);
  check_problem(parsed_domain("blocks"), testing::blocksworld_problem(blocks, seed));
}

RC_GTEST_PROP(PlanProperty, GripperPlansValidateAndAStarIsNoWorse, (uint32_t seed)) {
  check_problem(parsed_domain("gripper"), testing::gripper_problem(1 + static_cast<int>(seed % 4)));
}

RC_GTEST_PROP(PlanProperty, LogisticsPlansValidateAndAStarIsNoWorse, (uint32_t seed)) {
  // Sometimes no airplane: packages bound for another city make the problem unsolvable.
  const int airplanes = static_cast<int>(seed % 2);
  check_problem(parsed_domain("logistics"),
                testing::logistics_problem(2, 2, airplanes, 1 + static_cast<int>(seed % 2), seed));
}

}  // namespace
}  // namespace btcheck::plan
