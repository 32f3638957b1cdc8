// Task-level replanning in simulation (issue 10 item 3; docs/simulation.md, "Replanning"): the
// layer that sees both the planner and the simulator gives the TAMP paper's `ReplanTasks` its
// meaning. The simulator asks for the states it needs plans from (sim::ReplanTable); this plans
// from each, generates the plan's Execute ActionPlan and initial-state check (btcheck generate's
// tamp style) and builds them into the tree beside the original ones, then simulates again, until
// every state `ReplanTasks` meets has been planned for.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::check {

// A tree in the tamp style: it has the Task Level behaviour's fixed ID (what TP001 checks).
bool is_tamp_style(const tree::TreeDocument& document);
// A tree whose `ReplanTasks` can replan: the Execute ActionPlan tree and a `ReplanTasks` node.
bool can_replan(const tree::TreeDocument& document);

struct ReplanOptions {
  std::size_t max_plans = 256;             // states planned from; more is an InputError
  std::size_t max_search_states = 200000;  // per plan (no time limit: deterministic)
};

// What replanning has planned so far: the table and the generated plans' trees (variant k is
// variants[k - 1]), kept across simulations of one tree (its perturbations) so that each state is
// planned from once.
struct ReplanState {
  std::shared_ptr<sim::ReplanTable> table = std::make_shared<sim::ReplanTable>();
  std::vector<std::vector<tree::BehaviorTree>> variants;
  std::map<std::string, int32_t> variant_of_text;  // the generated files' text -> variant
};

sim::TreeSimulation simulate_replanning(ReplanState& state, const domain::DomainAndTask& task,
                                        const tree::TreeDocument& document,
                                        sim::GroundProblem& problem,
                                        sim::CompileOptions compile_options,
                                        const sim::SimulationOptions& options,
                                        const ReplanOptions& replan = {});

}  // namespace btcheck::check
