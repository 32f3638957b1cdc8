#include "plan/search.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <unordered_set>

#include <fmt/format.h>

namespace btcheck::plan {

StateRegistry::StateRegistry(int words) : words_(words), table_(1024, -1) {}

uint64_t StateRegistry::hash(const uint64_t* state) const {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < words_; ++i) {
    h ^= state[i] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
  }
  return h;
}

bool StateRegistry::equal(int id, const uint64_t* state) const {
  return std::equal(state, state + words_, get(id));
}

void StateRegistry::grow() {
  std::vector<int32_t> bigger(table_.size() * 2, -1);
  const std::size_t mask = bigger.size() - 1;
  for (int32_t id : table_) {
    if (id < 0) continue;
    std::size_t slot = hash(get(id)) & mask;
    while (bigger[slot] >= 0)
      slot = (slot + 1) & mask;
    bigger[slot] = id;
  }
  table_ = std::move(bigger);
}

std::pair<int, bool> StateRegistry::insert(const uint64_t* state) {
  if ((count_ + 1) * 10 > table_.size() * 7) grow();
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = hash(state) & mask;
  while (table_[slot] >= 0) {
    if (equal(table_[slot], state)) return {table_[slot], false};
    slot = (slot + 1) & mask;
  }
  const int id = static_cast<int>(count_++);
  table_[slot] = id;
  pool_.insert(pool_.end(), state, state + words_);
  return {id, true};
}

SuccessorGenerator::SuccessorGenerator(const PlanningTask& task)
    : task_(task), by_atom_(static_cast<std::size_t>(task.atom_count())) {
  const auto& ops = task.operators();
  for (std::size_t o = 0; o < ops.size(); ++o) {
    if (ops[o].pre.positive.empty()) {
      always_.push_back(static_cast<int>(o));
    } else {
      by_atom_[ops[o].pre.positive.front()].push_back(static_cast<int>(o));
    }
  }
}

void SuccessorGenerator::applicable(const uint64_t* state, std::vector<int>& out) const {
  out.clear();
  const auto& ops = task_.operators();
  for (int o : always_)
    if (task_.applicable(ops[o], state)) out.push_back(o);
  for (int w = 0; w < task_.words(); ++w) {
    for (uint64_t bits = state[w]; bits != 0; bits &= bits - 1) {
      const AtomId atom = w * 64 + __builtin_ctzll(bits);
      if (atom >= task_.atom_count()) break;
      for (int o : by_atom_[atom])
        if (task_.applicable(ops[o], state)) out.push_back(o);
    }
  }
  // Operator order (the domain's actions, then their bindings) makes the search deterministic.
  std::sort(out.begin(), out.end());
}

Search::Search(const PlanningTask& task, const SearchLimits& limits, SearchStatistics& statistics)
    : task_(task),
      limits_(limits),
      statistics_(statistics),
      registry_(task.words()),
      successors_(task),
      heuristic_(task) {}

bool Search::out_of_limits(SearchOutcome& outcome) {
  statistics_.stored_states = registry_.size();
  if (limits_.max_states > 0 && registry_.size() > limits_.max_states) {
    outcome.status = PlanStatus::state_limit;
    outcome.reason = fmt::format(
        "the state limit of {} was reached after expanding {} states (--max-states); the "
        "problem may still be solvable",
        limits_.max_states, statistics_.expanded);
    return true;
  }
  if (limits_.deadline > 0 && (statistics_.expanded & 63) == 0 &&
      seconds_now() > limits_.deadline) {
    outcome.status = PlanStatus::time_limit;
    outcome.reason = fmt::format(
        "the time limit was reached after expanding {} states (--max-seconds); the problem may "
        "still be solvable",
        statistics_.expanded);
    return true;
  }
  return false;
}

void Search::remember(int state, int parent, int op) {
  if (static_cast<std::size_t>(state) >= parent_.size()) {
    parent_.resize(static_cast<std::size_t>(state) + 1, -1);
    via_.resize(static_cast<std::size_t>(state) + 1, -1);
  }
  parent_[state] = parent;
  via_[state] = op;
}

std::vector<int> Search::path_to(int state) const {
  std::vector<int> plan;
  for (int s = state; s >= 0 && via_[s] >= 0; s = parent_[s])
    plan.push_back(via_[s]);
  std::reverse(plan.begin(), plan.end());
  return plan;
}

std::vector<uint64_t> Search::copy_of(int state) const {
  const uint64_t* words = registry_.get(state);
  return std::vector<uint64_t>(words, words + task_.words());
}

namespace {
std::string exhausted(std::size_t states) {
  return fmt::format(
      "the search explored all the states reachable from the initial state ({} state{}, pruning "
      "only those from which the relaxed problem cannot reach the goal) and none satisfies the "
      "goal",
      states, states == 1 ? "" : "s");
}
}  // namespace

// Hoffmann & Nebel's enforced hill-climbing: from the current state, breadth-first search over
// helpful actions for a state with a strictly better h_FF (or a goal state), commit to the path
// there, and repeat. Incomplete: a plateau without exit ends it (`failed`).
SearchOutcome Search::enforced_hill_climbing(bool& failed) {
  statistics_.algorithm = "enforced hill-climbing (h_FF, helpful actions)";
  failed = false;
  registry_ = StateRegistry(task_.words());
  SearchOutcome outcome;
  std::vector<uint64_t> current = task_.initial_state();
  std::vector<int> helpful;
  int h = heuristic_.evaluate(current.data(), HeuristicKind::ff, &helpful);
  ++statistics_.evaluated;
  if (h >= RelaxedHeuristic::kInfinite) {
    outcome.reason = "the relaxed problem cannot reach the goal from the initial state";
    return outcome;
  }
  struct Node {
    int state;
    int parent;
    int op;
    std::vector<int> helpful;
  };
  std::vector<uint64_t> next(static_cast<std::size_t>(task_.words()));
  while (!task_.is_goal(current.data())) {
    std::vector<Node> layer;  // the breadth-first search, in order
    std::unordered_set<int> seen;
    const int start = registry_.insert(current.data()).first;
    seen.insert(start);
    layer.push_back({start, -1, -1, helpful});
    bool improved = false;
    for (std::size_t i = 0; i < layer.size() && !improved; ++i) {
      if (out_of_limits(outcome)) return outcome;
      ++statistics_.expanded;
      const std::vector<uint64_t> state = copy_of(layer[i].state);
      const std::vector<int> node_helpful = layer[i].helpful;
      for (int op : node_helpful) {
        if (!task_.applicable(task_.operators()[op], state.data())) continue;
        task_.apply(task_.operators()[op], state.data(), next.data());
        ++statistics_.generated;
        const int id = registry_.insert(next.data()).first;
        if (!seen.insert(id).second) continue;
        std::vector<int> next_helpful;
        const int next_h = heuristic_.evaluate(next.data(), HeuristicKind::ff, &next_helpful);
        ++statistics_.evaluated;
        if (next_h >= RelaxedHeuristic::kInfinite) continue;
        layer.push_back({id, static_cast<int>(i), op, std::move(next_helpful)});
        if (next_h < h || task_.is_goal(next.data())) {
          std::vector<int> steps;
          for (int n = static_cast<int>(layer.size()) - 1; layer[n].parent >= 0;
               n = layer[n].parent)
            steps.push_back(layer[n].op);
          outcome.plan.insert(outcome.plan.end(), steps.rbegin(), steps.rend());
          current = next;
          h = next_h;
          helpful = layer.back().helpful;
          improved = true;
          break;
        }
      }
    }
    if (!improved) {
      failed = true;
      outcome.reason = "enforced hill-climbing found no better state";
      return outcome;
    }
  }
  outcome.status = PlanStatus::solved;
  return outcome;
}

// Greedy best-first search with lazy evaluation (Fast Downward's): a successor enters the open
// lists with its parent's h_FF and is evaluated when taken out; the helpful actions' successors
// go in a second list too, and the search takes from the two in turn. Complete on a finite
// state space.
SearchOutcome Search::greedy_best_first() {
  statistics_.algorithm = "greedy best-first search (h_FF, lazy, helpful actions preferred)";
  registry_ = StateRegistry(task_.words());
  parent_.clear();
  via_.clear();
  struct Entry {
    int h;
    uint64_t order;
    int parent;
    int op;
    bool operator>(const Entry& o) const { return h != o.h ? h > o.h : order > o.order; }
  };
  using Open = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  Open regular, preferred;
  uint64_t order = 0;
  regular.push({0, order++, -1, -1});
  bool take_preferred = true;
  std::vector<uint64_t> state(static_cast<std::size_t>(task_.words()));
  std::vector<int> helpful, applicable;
  std::vector<char> is_helpful(task_.operators().size(), 0);
  SearchOutcome outcome;
  // The open lists hold (state, operator) pairs, many per stored state: bounded too.
  const std::size_t max_entries =
      limits_.max_states > 0 ? limits_.max_states * 64 : std::size_t{1} << 30;
  while (!regular.empty() || !preferred.empty()) {
    if (out_of_limits(outcome)) return outcome;
    if (regular.size() + preferred.size() > max_entries) {
      outcome.status = PlanStatus::state_limit;
      outcome.reason = fmt::format(
          "the open lists grew past {} entries after expanding {} states (--max-states bounds "
          "them); the problem may still be solvable",
          max_entries, statistics_.expanded);
      return outcome;
    }
    Open& from = (take_preferred && !preferred.empty()) || regular.empty() ? preferred : regular;
    take_preferred = !take_preferred;
    const Entry entry = from.top();
    from.pop();
    if (entry.parent < 0) {
      state = task_.initial_state();
    } else {
      const std::vector<uint64_t> parent = copy_of(entry.parent);
      task_.apply(task_.operators()[entry.op], parent.data(), state.data());
    }
    const auto [id, fresh] = registry_.insert(state.data());
    if (!fresh) continue;
    remember(id, entry.parent, entry.op);
    if (task_.is_goal(state.data())) {
      outcome.status = PlanStatus::solved;
      outcome.plan = path_to(id);
      return outcome;
    }
    const int h = heuristic_.evaluate(state.data(), HeuristicKind::ff, &helpful);
    ++statistics_.evaluated;
    if (h >= RelaxedHeuristic::kInfinite) continue;
    ++statistics_.expanded;
    successors_.applicable(state.data(), applicable);
    for (int op : helpful)
      is_helpful[op] = 1;
    for (int op : applicable) {
      ++statistics_.generated;
      regular.push({h, order++, id, op});
      if (is_helpful[op]) preferred.push({h, order++, id, op});
    }
    for (int op : helpful)
      is_helpful[op] = 0;
  }
  statistics_.stored_states = registry_.size();
  outcome.reason = exhausted(registry_.size());
  return outcome;
}

// A* with LM-cut, or h_max where conditional effects make LM-cut overcount: both never
// overestimate, so the first goal state taken out of the open list has a cheapest plan. A
// state reached again more cheaply is reopened (LM-cut is not consistent).
SearchOutcome Search::astar() {
  const HeuristicKind kind = limits_.landmark_cut && heuristic_.landmark_cut_admissible()
                                 ? HeuristicKind::lmcut
                                 : HeuristicKind::max;
  statistics_.algorithm = kind == HeuristicKind::lmcut ? "A* (LM-cut)" : "A* (h_max)";
  registry_ = StateRegistry(task_.words());
  parent_.clear();
  via_.clear();
  struct Entry {
    int f;
    int h;
    uint64_t order;
    int state;
    int g;
    bool operator>(const Entry& o) const {
      if (f != o.f) return f > o.f;
      if (h != o.h) return h > o.h;
      return order > o.order;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<int> g, h_of;
  SearchOutcome outcome;
  const int start = registry_.insert(task_.initial_state().data()).first;
  const int h0 = heuristic_.evaluate(task_.initial_state().data(), kind);
  ++statistics_.evaluated;
  if (h0 >= RelaxedHeuristic::kInfinite) {
    outcome.reason = "the relaxed problem cannot reach the goal from the initial state";
    return outcome;
  }
  remember(start, -1, -1);
  g.push_back(0);
  h_of.push_back(h0);
  uint64_t order = 0;
  open.push({h0, h0, order++, start, 0});
  std::vector<uint64_t> next(static_cast<std::size_t>(task_.words()));
  std::vector<int> applicable;
  while (!open.empty()) {
    if (out_of_limits(outcome)) return outcome;
    const Entry entry = open.top();
    open.pop();
    if (entry.g != g[entry.state]) continue;  // reached more cheaply since
    const std::vector<uint64_t> state = copy_of(entry.state);
    if (task_.is_goal(state.data())) {
      outcome.status = PlanStatus::solved;
      outcome.plan = path_to(entry.state);
      return outcome;
    }
    ++statistics_.expanded;
    successors_.applicable(state.data(), applicable);
    for (int op : applicable) {
      task_.apply(task_.operators()[op], state.data(), next.data());
      ++statistics_.generated;
      const auto [id, fresh] = registry_.insert(next.data());
      const int cost = entry.g + 1;
      if (fresh) {
        g.push_back(cost);
        h_of.push_back(heuristic_.evaluate(next.data(), kind));
        ++statistics_.evaluated;
      } else if (cost >= g[id]) {
        continue;
      }
      g[id] = cost;
      remember(id, entry.state, op);
      if (h_of[id] >= RelaxedHeuristic::kInfinite) continue;
      open.push({cost + h_of[id], h_of[id], order++, id, cost});
    }
  }
  statistics_.stored_states = registry_.size();
  outcome.reason = exhausted(registry_.size());
  return outcome;
}

}  // namespace btcheck::plan
