// The grounded planning task the planner searches and the validator replays: every ground
// action that relaxed reachability admits, with exact preconditions and effects (compiled by
// sim::GroundProblem) and the literals a delete relaxation uses, over states of packed bits.
//
// Grounding enumerates each action's parameters over the objects of their types, binding them
// one at a time and cutting a binding as soon as a *static* precondition (an atom of a
// predicate no action changes, or an (in)equality) fails; relaxed reachability from the
// initial state then drops the actions that can never apply, and atoms that no reachable
// action adds and the initial state lacks are known false for ever.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/sim/problem.hpp"

namespace btcheck::plan {

using sim::AtomId;
using sim::FormulaId;

// A state: one bit per atom, 64 to a word.
using State = std::vector<uint64_t>;

inline bool holds(const uint64_t* state, AtomId atom) {
  return (state[atom >> 6] >> (atom & 63)) & 1u;
}
inline void set_atom(uint64_t* state, AtomId atom) {
  state[atom >> 6] |= uint64_t{1} << (atom & 63);
}
inline void clear_atom(uint64_t* state, AtomId atom) {
  state[atom >> 6] &= ~(uint64_t{1} << (atom & 63));
}

// The literals a formula needs in every state where it holds, read off its conjunctions:
// `exact` when the formula is exactly their conjunction (no disjunction, counting, ...).
struct Literals {
  std::vector<AtomId> positive;
  std::vector<AtomId> negative;
  bool exact = true;
  bool impossible = false;  // a conjunct is false whatever the state
};

struct OperatorEffect {
  FormulaId condition = sim::kNoFormula;  // unconditional when kNoFormula
  Literals condition_literals;
  std::vector<AtomId> add;
  std::vector<AtomId> del;
};

// A ground action of the search.
struct Operator {
  int action = -1;        // index into Domain::actions
  std::vector<int> args;  // object ids (sim::GroundProblem)
  std::string name;       // "(pick cube a)", as IPC plans write it
  FormulaId precondition = sim::kNoFormula;
  Literals pre;
  std::vector<OperatorEffect> effects;
};

// Thrown when grounding passes GroundingLimits::deadline_seconds: a limit reached, which
// find_plan reports as PlanStatus::time_limit (exit 1), not unusable input.
struct GroundingTimeLimit {
  std::string reason;
};

struct GroundingLimits {
  std::size_t max_operators = std::size_t{1} << 21;
  std::size_t max_bindings = std::size_t{1} << 28;  // per action, cut ones included
  double deadline_seconds = 0;  // seconds since `start` at which grounding stops; 0: none
  // Not null: the atoms true in the state to plan from, instead of the task's initial state
  // (which may then be uncertain): planning again from a state reached in simulation.
  const std::vector<domain::GroundAtom>* initial_state = nullptr;
};

class PlanningTask {
 public:
  // Grounds `task`; InputError when the planner cannot plan over something (uncertain initial
  // atoms, actions without semantics) or grounding exceeds its limits.
  PlanningTask(const domain::Domain& domain, const domain::Task& task,
               const GroundingLimits& limits = {});

  const domain::Domain& domain() const { return *domain_; }
  const domain::Task& task() const { return *task_; }
  sim::GroundProblem& problem() { return *problem_; }
  const sim::GroundProblem& problem() const { return *problem_; }

  int atom_count() const { return atom_count_; }
  int words() const { return words_; }
  const State& initial_state() const { return initial_; }
  const std::vector<Operator>& operators() const { return operators_; }
  const Literals& goal_literals() const { return goal_literals_; }
  FormulaId goal() const { return goal_; }
  // Notes for the user: what the plan assumes (failure outcomes, events ignored).
  const std::vector<std::string>& notes() const { return notes_; }
  // Goal atoms that relaxed reachability shows can never become true (empty: none found).
  const std::vector<AtomId>& unreachable_goal_atoms() const { return unreachable_goals_; }
  // Atoms the goal needs false that are true initially and that no ground action left after
  // pruning deletes, so they stay true (empty: none found).
  const std::vector<AtomId>& undeletable_goal_atoms() const { return undeletable_goals_; }
  // Ground actions that grounding produced before reachability pruning.
  std::size_t grounded_operators() const { return grounded_; }

  bool evaluate(FormulaId formula, const uint64_t* state) const;
  bool applicable(const Operator& op, const uint64_t* state) const;
  // `out` = the successor of `state` (conditions evaluated before the action; deletes, then
  // adds).
  void apply(const Operator& op, const uint64_t* state, uint64_t* out) const;
  bool is_goal(const uint64_t* state) const { return evaluate(goal_, state); }

  std::string atom_text(AtomId atom) const { return problem_->atom_text(atom); }
  Literals literals_of(FormulaId formula) const;
  // The operator of `action` on `args` (object ids), ground now if grounding or pruning left it
  // out (a plan being validated may name it). Grounding may create atoms: states must then
  // have current_words() words.
  Operator make_operator(int action, const std::vector<int>& args);
  int current_words() const { return std::max(1, (problem_->atom_count() + 63) / 64); }

 private:
  void refuse_unplannable(bool state_given) const;
  void ground_all(const GroundingLimits& limits);
  void ground_action(int action, const GroundingLimits& limits);
  void add_operator(int action, const std::vector<int>& args);
  bool fire_effect(const OperatorEffect& effect, const uint64_t* state) const;
  void prune_unreachable();
  bool evaluate_node(int node, const uint64_t* state) const;

  const domain::Domain* domain_;
  const domain::Task* task_;
  std::unique_ptr<sim::GroundProblem> problem_;
  std::vector<bool> static_predicate_;
  const std::vector<domain::GroundAtom>* initial_atoms_ = nullptr;  // what is true initially
  std::vector<Operator> operators_;
  std::size_t grounded_ = 0;
  int atom_count_ = 0;
  int words_ = 0;
  State initial_;
  FormulaId goal_ = sim::kNoFormula;
  Literals goal_literals_;
  std::vector<AtomId> unreachable_goals_;
  std::vector<AtomId> undeletable_goals_;
  std::vector<std::string> notes_;
  double started_ = 0;
};

// Seconds on a steady clock (the limits' time base).
double seconds_now();

}  // namespace btcheck::plan
