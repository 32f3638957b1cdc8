// Delete-relaxation heuristics over a PlanningTask (Bonet & Geffner's h_max and h_add, and
// Hoffmann & Nebel's FF heuristic h_FF with its helpful actions, as Fast Downward computes
// them): a generalised Dijkstra over relaxed rules, one per operator (its unconditional adds)
// and one per conditional effect (the operator's and the effect's positive literals as
// preconditions). Negative literals and non-conjunctive parts of formulas are dropped, which
// only relaxes further: h_max stays admissible and an infinite value still proves a dead end.
// Private to src/plan.
#pragma once

#include <climits>
#include <vector>

#include "btcheck/plan/task.hpp"

namespace btcheck::plan {

enum class HeuristicKind { max, add, ff, lmcut };

class RelaxedHeuristic {
 public:
  static constexpr int kInfinite = INT_MAX / 4;
  // Costs above this share its bucket (h_add sums can grow large; their order then matters
  // little).
  static constexpr int kLargestBucket = 1 << 20;

  explicit RelaxedHeuristic(const PlanningTask& task);

  // The heuristic value of `state` (kInfinite: a goal atom is relaxed-unreachable). For h_FF,
  // `helpful` (when given) receives the operators of the relaxed plan applicable in `state`
  // in the relaxation, sorted.
  int evaluate(const uint64_t* state, HeuristicKind kind, std::vector<int>* helpful = nullptr);

  // LM-cut is admissible when each operator is one relaxed rule: with conditional effects an
  // operator's rules could fall in several cuts and be counted more than once.
  bool landmark_cut_admissible() const { return landmark_cut_admissible_; }

 private:
  struct Rule {
    int op = -1;
    int first_pre = 0, pre_count = 0;
    int first_add = 0, add_count = 0;
  };
  void add_rule(int op, std::vector<AtomId> pre, const std::vector<AtomId>& add);
  void explore(const uint64_t* state, bool max, bool stop_at_goals);
  void reach(int rule, int base_cost);
  int landmark_cut(const uint64_t* state);
  int relaxed_plan(std::vector<int>* helpful);

  const PlanningTask& task_;
  std::vector<Rule> rules_;
  std::vector<AtomId> pre_atoms_, add_atoms_;
  std::vector<std::vector<int>> rules_needing_;
  std::vector<int> rules_without_pre_;
  std::vector<AtomId> goals_;
  bool goal_impossible_ = false;
  bool landmark_cut_admissible_ = true;
  std::vector<std::vector<int>> rules_adding_;
  std::vector<int> weight_;  // each rule's cost: 1, lowered by LM-cut's rounds

  // Scratch of one evaluation, kept to avoid allocating per state.
  std::vector<int> cost_, supporter_, missing_, rule_cost_;
  // Dial's bucket queue: every cost is a whole number of steps, and a rule's atoms cost more
  // than the atom that triggered it, so the buckets are taken in increasing order.
  std::vector<std::vector<AtomId>> buckets_;
  void push(int cost, AtomId atom);
  std::vector<unsigned> atom_mark_, goal_mark_, done_mark_, op_mark_, helpful_mark_;
  unsigned stamp_ = 0;
};

}  // namespace btcheck::plan
