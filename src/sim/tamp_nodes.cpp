// Node kinds of the TAMP paper's Task Level behaviour ("Automatic generation of behavior trees
// for the execution of robotic manipulation tasks", Sec. IV-A), which `btcheck generate --style
// tamp` writes: ReplanTasks, the recovery that updates the initial state with the perceived one
// and plans again. It is no BehaviorTree.CPP built-in: the robot's executor registers it. Here
// it looks the current state up in the replanning table (sim::ReplanTable, filled by the layer
// that can plan, check::run_check) and selects the plan's subtrees, which `@plan_variants` nodes
// run in place of the Execute ActionPlan subtree and the initial-state check (docs/simulation.md,
// "Replanning"). The selection is a blackboard entry, so it is part of the configuration.
#include <string>

#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

// The root blackboard's entry that holds the selected plan ("0": the tree's own).
constexpr const char* kPlanEntry = "@__replanned_plan";

// params: [0] the entry's slot, [1 + k] the value id of variant k.
void plan_params(ConfigureContext& ctx, int32_t variants) {
  std::vector<int32_t> params{ctx.blackboard_slot(kPlanEntry)};
  for (int32_t k = 0; k < variants; ++k)
    params.push_back(ctx.value_id(std::to_string(k)));
  ctx.set_params(std::move(params));
}

void replan_tasks_configure(ConfigureContext& ctx) {
  const ReplanTable* table = ctx.options().replan.get();
  if (table != nullptr) plan_params(ctx, table->variants);
}

Step replan_tasks_tick(NodeContext& ctx) {
  Engine& e = ctx.engine();
  const ReplanTable* table = e.tree().replan.get();
  if (table == nullptr) {
    ctx.report(
        "`ReplanTasks`: the state differs from the one the plan was computed from, and this "
        "simulation does not replan (docs/simulation.md)");
    return Step::finish(Status::failure);
  }
  // The planner reads the whole state: every atom still unknown is decided first.
  const int atoms = e.problem().atom_count();
  std::vector<uint64_t> key(static_cast<std::size_t>((atoms + 63) / 64), 0);
  for (AtomId a = 0; a < atoms; ++a) {
    if (!e.known(a)) {
      const int variable = e.problem().variable_of_atom(a);
      if (variable >= 0) return Step::split(variable);
      continue;
    }
    if (e.value(a)) key[static_cast<std::size_t>(a >> 6)] |= uint64_t{1} << (a & 63);
  }
  const auto it = table->plans.find(key);
  if (it == table->plans.end()) {
    {
      const std::lock_guard<std::mutex> lock(table->mutex);
      table->requested.insert(key);
    }
    ctx.report("`ReplanTasks`: this state has not been planned for yet");
    return Step::finish(Status::failure);
  }
  if (it->second.variant < 0) {
    ctx.report(
        fmt::format("`ReplanTasks`: no plan from the perceived state: {}", it->second.reason));
    return Step::finish(Status::failure);
  }
  const int32_t* p = ctx.params();
  e.blackboard()[p[0]] = p[1 + it->second.variant];
  return Step::finish(Status::success);
}

Step replan_tasks_resume(NodeContext&, Status) {
  return Step::finish(Status::failure);
}

void plan_variants_configure(ConfigureContext& ctx) {
  plan_params(ctx, ctx.child_count());
}

// The child of the selected plan; the tree's own (0) until ReplanTasks selects another.
int32_t selected_variant(NodeContext& ctx) {
  const int32_t* p = ctx.params();
  const int32_t value = ctx.engine().blackboard()[p[0]];
  for (int32_t k = 0; k < ctx.child_count(); ++k)
    if (p[1 + k] == value) return k;
  return 0;
}

Step plan_variants_tick(NodeContext& ctx) {
  const int32_t selected = selected_variant(ctx);
  for (int32_t k = 0; k < ctx.child_count(); ++k)
    if (k != selected) ctx.halt_child(k);
  return Step::tick_child(selected);
}

Step plan_variants_resume(NodeContext&, Status child_status) {
  return Step::finish(child_status);
}

void plan_variants_halt(NodeContext& ctx) {
  ctx.halt_children();
}

}  // namespace

void register_tamp_nodes(NodeKindRegistry& registry) {
  NodeKind replan;
  replan.name = "ReplanTasks";
  replan.category = NodeCategory::action;
  replan.description =
      "the TAMP paper's task-level recovery: plans again from the perceived state and runs the "
      "new plan's Execute ActionPlan; FAILURE when no plan exists";
  replan.formats.v3 = false;
  // varies: it succeeds when a plan exists.
  replan.set_behaviour(replan_tasks_configure, replan_tasks_tick, replan_tasks_resume, nullptr);
  registry.add(std::move(replan));

  // Built by check::run_check around the plan-dependent subtrees of a tamp tree; not public.
  NodeKind variants;
  variants.name = "@plan_variants";
  variants.category = NodeCategory::control;
  variants.min_children = 1;
  variants.max_children = -1;
  variants.description = "runs the subtree of the plan ReplanTasks selected";
  variants.formats.v3 = false;
  variants.set_behaviour(plan_variants_configure, plan_variants_tick, plan_variants_resume,
                         plan_variants_halt);
  registry.add(std::move(variants));
}

}  // namespace btcheck::sim
