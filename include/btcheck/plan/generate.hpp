// Plan -> behaviour tree (issue 10, docs/generate.md). Three styles:
//   - tamp: the structure of "Automatic generation of behavior trees for the execution of
//     robotic manipulation tasks" (Sec. IV, Figs. 3-6): a main tree holding the Task Level
//     behaviour (fixed ID; the same file for every problem), the Execute ActionPlan subtree of
//     indexed actions, and one Action Level behaviour per action type in the general shape of
//     Fig. 3 (pre-condition or recovery, then post-condition or behaviour), each in its own file;
//   - sequence: the plan as one Sequence, the baseline written by hand;
//   - ppa: post-condition, pre-conditions, action, backward chained, one subtree per step.
// Formulas become trees of the domain's conditions (a condition whose formula is the formula,
// else Sequence / Fallback / Inverter over its parts).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/plan/planner.hpp"

namespace btcheck::plan {

enum class TreeStyle { tamp, sequence, ppa };

// The fixed IDs and file names of the tamp style (the lint profile `tamp` checks them).
inline constexpr const char* kMainTreeId = "MainTree";
inline constexpr const char* kTaskLevelId = "TaskLevelBehavior";
inline constexpr const char* kExecuteActionPlanId = "ExecuteActionPlan";
inline constexpr const char* kInitialStateId = "InitialStateHolds";
inline constexpr const char* kGoalId = "GoalHolds";
inline constexpr const char* kReplanTasks = "ReplanTasks";
inline constexpr const char* kActionLevelSuffix = "_behavior";  // "pick_behavior"
inline constexpr const char* kTaskLevelFile = "task_level.xml";
inline constexpr const char* kExecuteActionPlanFile = "execute_action_plan.xml";

// The state a plan is computed from, as the paper's TAMP manager perceives it before planning:
// the task's known atoms, the first atom of each one-of group (what the plan expects), and its
// unknown atoms of geometric predicates as true (the motion planner's nominal poses); other
// unknown atoms are false (closed world). Sorted.
std::vector<domain::GroundAtom> nominal_initial_state(const domain::Domain& domain,
                                                      const domain::Task& task);

// The predicates that some action (any outcome) or exogenous event adds or deletes; the others
// are static: a tree can know their atoms from the task (type traits, `inroom`).
std::set<std::string> changing_predicates(const domain::Domain& domain);

struct GeneratedFile {
  std::string name;  // relative to the output folder: "task_level.xml", "pick_behavior.xml"
  std::string text;
};

struct GeneratedTrees {
  std::vector<GeneratedFile> files;  // tamp: task level first; the others: one file
  std::vector<std::string> notes;    // decisions the user should know of
};

// Writes the tree of `style` for `plan`, a valid plan of `task` from `initial` (usually
// nominal_initial_state). InputError when a formula needs a condition the domain lacks.
GeneratedTrees generate_trees(const domain::Domain& domain, const domain::Task& task,
                              const std::vector<domain::GroundAtom>& initial,
                              const std::vector<PlanStep>& plan, TreeStyle style);

}  // namespace btcheck::plan
