#include "btcheck/plan/planner.hpp"

#include <optional>

#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "btcheck/plan/task.hpp"
#include "plan/search.hpp"

namespace btcheck::plan {

const char* status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::solved:
      return "solved";
    case PlanStatus::unsolvable:
      return "unsolvable";
    case PlanStatus::time_limit:
      return "time limit";
    case PlanStatus::state_limit:
      return "state limit";
  }
  return "unsolvable";
}

namespace {

// Proofs that need no search: a goal that is false in every state, or goal atoms that the
// delete relaxation never reaches. True when `result` is settled.
bool unsolvable_without_search(const PlanningTask& task, PlanResult& result) {
  if (task.goal_literals().impossible) {
    result.reason = "the goal is false in every state (it contradicts itself or the types)";
    return true;
  }
  if (task.unreachable_goal_atoms().empty() && !task.undeletable_goal_atoms().empty()) {
    for (AtomId atom : task.undeletable_goal_atoms())
      result.unreachable_goals.push_back("(not " + task.atom_text(atom) + ")");
    std::vector<std::string> atoms;
    for (AtomId atom : task.undeletable_goal_atoms())
      atoms.push_back(task.atom_text(atom));
    const std::size_t n = atoms.size();
    result.reason = fmt::format(
        "the goal needs {} false, but {} true initially and no action that can ever apply "
        "deletes {}",
        fmt::join(atoms, ", "), n == 1 ? "it is" : "they are", n == 1 ? "it" : "them");
    return true;
  }
  if (task.unreachable_goal_atoms().empty()) return false;
  for (AtomId atom : task.unreachable_goal_atoms())
    result.unreachable_goals.push_back(task.atom_text(atom));
  const std::size_t n = result.unreachable_goals.size();
  result.reason = fmt::format(
      "the goal atom{} {} {} unreachable: no sequence of actions makes {} true, even ignoring "
      "every delete (relaxed reachability)",
      n == 1 ? "" : "s", fmt::join(result.unreachable_goals, ", "), n == 1 ? "is" : "are",
      n == 1 ? "it" : "them");
  return true;
}

// The states a plan passes through, the initial one first.
std::vector<State> states_along(const PlanningTask& task, const std::vector<int>& plan) {
  std::vector<State> states{task.initial_state()};
  for (int op : plan) {
    State next(states.back().size());
    task.apply(task.operators()[op], states.back().data(), next.data());
    states.push_back(std::move(next));
  }
  return states;
}

// Cuts every stretch of the plan that comes back to a state it has already been in.
std::vector<int> without_loops(const PlanningTask& task, const std::vector<int>& plan) {
  const std::vector<State> states = states_along(task, plan);
  std::map<State, std::size_t> last;
  for (std::size_t i = 0; i < states.size(); ++i)
    last[states[i]] = i;
  std::vector<int> out;
  for (std::size_t i = 0; i < plan.size();) {
    const std::size_t again = last[states[i]];
    if (again > i) {
      i = again;
      continue;
    }
    out.push_back(plan[i]);
    ++i;
  }
  return out;
}

// Nakhost & Mueller's greedy action elimination: drop one step, and with it every later step
// that is no longer applicable; keep the shorter plan when it still reaches the goal.
std::vector<int> without_needless_steps(const PlanningTask& task, std::vector<int> plan) {
  constexpr std::size_t kLongest = 5000;  // quadratic: longer plans are left as they are
  if (plan.size() > kLongest) return plan;
  State state, next;
  for (std::size_t removed = 0; removed < plan.size();) {
    state = task.initial_state();
    next.resize(state.size());
    std::vector<int> kept(plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(removed));
    for (int op : kept) {
      task.apply(task.operators()[op], state.data(), next.data());
      state.swap(next);
    }
    for (std::size_t i = removed + 1; i < plan.size(); ++i) {
      const Operator& op = task.operators()[plan[i]];
      if (!task.applicable(op, state.data())) continue;
      task.apply(op, state.data(), next.data());
      state.swap(next);
      kept.push_back(plan[i]);
    }
    if (task.is_goal(state.data())) {
      plan = std::move(kept);
    } else {
      ++removed;
    }
  }
  return plan;
}

void fill_plan(const PlanningTask& task, const std::vector<int>& plan, PlanResult& result) {
  for (int index : plan) {
    const Operator& op = task.operators()[index];
    PlanStep step;
    step.action = op.action;
    for (int arg : op.args)
      step.args.push_back(task.problem().object_name(arg));
    step.text = op.name;
    result.steps.push_back(std::move(step));
  }
  result.cost = static_cast<int>(result.steps.size());
}

}  // namespace

PlanResult find_plan(const domain::Domain& domain, const domain::Task& task,
                     const PlanOptions& options) {
  const double start = seconds_now();
  GroundingLimits grounding;
  grounding.deadline_seconds = options.max_seconds;
  if (options.initial_state) grounding.initial_state = &*options.initial_state;
  std::optional<PlanningTask> grounded;
  try {
    grounded.emplace(domain, task, grounding);
  } catch (const GroundingTimeLimit& limit) {
    PlanResult out;
    out.status = PlanStatus::time_limit;
    out.reason = limit.reason;
    out.statistics.grounding_seconds = seconds_now() - start;
    return out;
  }
  const PlanningTask& planning = *grounded;
  PlanResult result;
  result.notes = planning.notes();
  SearchStatistics& stats = result.statistics;
  stats.atoms = static_cast<std::size_t>(planning.atom_count());
  stats.grounded_actions = planning.grounded_operators();
  stats.ground_actions = planning.operators().size();
  stats.grounding_seconds = seconds_now() - start;
  if (unsolvable_without_search(planning, result)) {
    stats.algorithm = "relaxed reachability";
    return result;
  }
  SearchLimits limits;
  limits.deadline = options.max_seconds > 0 ? start + options.max_seconds : 0;
  limits.max_states = options.max_states;
  limits.landmark_cut = options.optimal_heuristic == OptimalHeuristic::lmcut;
  Search search(planning, limits, stats);
  const double search_start = seconds_now();
  SearchOutcome outcome;
  if (options.search == SearchKind::optimal) {
    outcome = search.astar();
  } else {
    bool stuck = false;
    outcome = search.enforced_hill_climbing(stuck);
    if (stuck) {
      const std::string first = stats.algorithm;
      outcome = search.greedy_best_first();
      stats.algorithm = first + ", then " + stats.algorithm;
    }
  }
  stats.search_seconds = seconds_now() - search_start;
  result.status = outcome.status;
  result.reason = outcome.reason;
  if (outcome.status == PlanStatus::solved) {
    // A* plans are optimal already; greedy ones often wander.
    if (options.search == SearchKind::fast)
      outcome.plan = without_needless_steps(planning, without_loops(planning, outcome.plan));
    fill_plan(planning, outcome.plan, result);
  }
  return result;
}

}  // namespace btcheck::plan
