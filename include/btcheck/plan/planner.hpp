// btcheck's classical planner over the domain model (PDDL and JSON domains alike), after the
// published algorithms of FF (Hoffmann & Nebel 2001) and Fast Downward (Helmert 2006):
//   - fast (the default): FF's enforced hill-climbing with helpful actions and h_FF, then, if
//     it gets stuck, a complete greedy best-first search with h_FF, lazy evaluation and the
//     helpful actions in a second, alternating open list;
//   - optimal: A* with LM-cut or h_max (admissible), so the plan has the fewest steps.
// Both prune with relaxed reachability before searching, detect duplicate states by a hash of
// their packed bits, and stop at a time or state limit. A problem whose goal the delete
// relaxation cannot reach is proven unsolvable without search, naming the goal atoms.
// docs/planning.md describes the algorithms, options, limits and messages.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"

namespace btcheck::plan {

enum class SearchKind { fast, optimal };
// The admissible heuristic of A*: LM-cut (Helmert & Domshlak 2009), or h_max. LM-cut falls back
// to h_max on domains with conditional effects, where it could overestimate.
enum class OptimalHeuristic { lmcut, hmax };

struct PlanOptions {
  SearchKind search = SearchKind::fast;
  OptimalHeuristic optimal_heuristic = OptimalHeuristic::lmcut;
  double max_seconds = 60;           // 0: no time limit
  std::size_t max_states = 2000000;  // states stored by the search; 0: no limit
  // Set: plan from the state where exactly these atoms are true instead of the task's initial
  // state, which may then be uncertain (replanning from a state reached in simulation).
  std::optional<std::vector<domain::GroundAtom>> initial_state;
};

enum class PlanStatus { solved, unsolvable, time_limit, state_limit };

struct PlanStep {
  int action = -1;                // index into Domain::actions
  std::vector<std::string> args;  // object names
  std::string text;               // "(pick cube a)"
};

struct SearchStatistics {
  std::string algorithm;  // "enforced hill-climbing (h_FF, helpful actions)", ...
  std::size_t expanded = 0;
  std::size_t generated = 0;
  std::size_t evaluated = 0;
  std::size_t stored_states = 0;
  std::size_t ground_actions = 0;    // after relaxed reachability pruning
  std::size_t grounded_actions = 0;  // before it
  std::size_t atoms = 0;
  double grounding_seconds = 0;
  double search_seconds = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::unsolvable;
  std::vector<PlanStep> steps;  // solved: the plan
  int cost = 0;                 // solved: its number of steps (every action costs 1)
  // Not solved: why, as one sentence ("the goal atoms (on a b) are unreachable ...").
  std::string reason;
  std::vector<std::string> unreachable_goals;  // "(on a b)" when relaxed reachability proves it
  std::vector<std::string> notes;              // what the plan assumes (failure outcomes, ...)
  SearchStatistics statistics;
};

// Plans for `task`. InputError when a construct cannot be planned over (uncertain initial
// state, actions without semantics) or grounding exceeds its limits.
PlanResult find_plan(const domain::Domain& domain, const domain::Task& task,
                     const PlanOptions& options = {});

const char* status_name(PlanStatus status);  // "solved", "unsolvable", "time limit", ...

}  // namespace btcheck::plan
