// The searches over a PlanningTask: enforced hill-climbing, lazy greedy best-first search and
// A*, sharing a state registry (duplicate detection by a hash of the packed bits) and the
// limits. Private to src/plan.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "btcheck/plan/planner.hpp"
#include "btcheck/plan/task.hpp"
#include "plan/heuristic.hpp"

namespace btcheck::plan {

// Every distinct state once, in a pool of words; ids count up from 0.
class StateRegistry {
 public:
  explicit StateRegistry(int words);
  // The state's id, and whether it was new.
  std::pair<int, bool> insert(const uint64_t* state);
  const uint64_t* get(int id) const {
    return pool_.data() + static_cast<std::size_t>(id) * static_cast<std::size_t>(words_);
  }
  std::size_t size() const { return count_; }

 private:
  uint64_t hash(const uint64_t* state) const;
  bool equal(int id, const uint64_t* state) const;
  void grow();

  int words_;
  std::vector<uint64_t> pool_;
  std::vector<int32_t> table_;  // -1: empty
  std::size_t count_ = 0;
};

// The applicable operators of a state: each operator is filed under one of its positive
// preconditions, so only operators whose filed atom holds are tested.
class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const PlanningTask& task);
  void applicable(const uint64_t* state, std::vector<int>& out) const;

 private:
  const PlanningTask& task_;
  std::vector<std::vector<int>> by_atom_;
  std::vector<int> always_;
};

struct SearchLimits {
  double deadline = 0;  // seconds_now() value; 0: none
  std::size_t max_states = 0;
  bool landmark_cut = true;  // A*: LM-cut where admissible, else h_max
};

struct SearchOutcome {
  PlanStatus status = PlanStatus::unsolvable;
  std::vector<int> plan;  // operator indices
  std::string reason;
};

class Search {
 public:
  Search(const PlanningTask& task, const SearchLimits& limits, SearchStatistics& statistics);

  // FF's enforced hill-climbing; `failed` (no plan, no proof) when it gets stuck.
  SearchOutcome enforced_hill_climbing(bool& failed);
  SearchOutcome greedy_best_first();
  SearchOutcome astar();

 private:
  bool out_of_limits(SearchOutcome& outcome);
  std::vector<int> path_to(int state) const;
  void remember(int state, int parent, int op);
  std::vector<uint64_t> copy_of(int state) const;

  const PlanningTask& task_;
  SearchLimits limits_;
  SearchStatistics& statistics_;
  StateRegistry registry_;
  SuccessorGenerator successors_;
  RelaxedHeuristic heuristic_;
  std::vector<int> parent_, via_;  // per state: the parent state and operator of its path
};

}  // namespace btcheck::plan
