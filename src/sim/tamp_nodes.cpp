// Node kinds of the TAMP paper's Task Level behaviour ("Automatic generation of behavior trees
// for the execution of robotic manipulation tasks", Sec. IV-A), which `btcheck generate --style
// tamp` writes: ReplanTasks, the recovery that updates the initial state with the perceived one
// and plans again at task and motion level. It is no BehaviorTree.CPP built-in: the robot's
// executor registers it. The simulator does not replan yet (issue 10 item 3; docs/generate.md),
// so here it returns FAILURE, naming that reason: a run that needs task-level replanning fails.
#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

Step replan_tasks_tick(NodeContext& ctx) {
  ctx.report(
      "`ReplanTasks`: the state differs from the one the plan was computed from, and the "
      "simulator does not replan (docs/generate.md)");
  return Step::finish(Status::failure);
}

Step replan_tasks_resume(NodeContext&, Status) {
  return Step::finish(Status::failure);
}

}  // namespace

void register_tamp_nodes(NodeKindRegistry& registry) {
  NodeKind replan;
  replan.name = "ReplanTasks";
  replan.category = NodeCategory::action;
  replan.description =
      "the TAMP paper's task-level recovery (plans again from the perceived state); not "
      "simulated yet: returns FAILURE";
  replan.formats.v3 = false;
  // varies: the executor's ReplanTasks succeeds when it finds a plan.
  replan.tick = replan_tasks_tick;
  replan.resume = replan_tasks_resume;
  registry.add(std::move(replan));
}

}  // namespace btcheck::sim
