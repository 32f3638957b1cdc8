#include "plan/heuristic.hpp"

#include <algorithm>
#include <functional>

namespace btcheck::plan {

RelaxedHeuristic::RelaxedHeuristic(const PlanningTask& task) : task_(task) {
  const std::size_t atoms = static_cast<std::size_t>(task.atom_count());
  rules_needing_.resize(atoms);
  const auto& ops = task.operators();
  for (std::size_t o = 0; o < ops.size(); ++o) {
    const Operator& op = ops[o];
    std::vector<AtomId> unconditional;
    for (const auto& effect : op.effects) {
      if (effect.add.empty()) continue;
      if (effect.condition == sim::kNoFormula) {
        unconditional.insert(unconditional.end(), effect.add.begin(), effect.add.end());
        continue;
      }
      std::vector<AtomId> pre = op.pre.positive;
      pre.insert(pre.end(), effect.condition_literals.positive.begin(),
                 effect.condition_literals.positive.end());
      add_rule(static_cast<int>(o), std::move(pre), effect.add);
    }
    if (!unconditional.empty()) add_rule(static_cast<int>(o), op.pre.positive, unconditional);
  }
  goals_ = task.goal_literals().positive;
  goal_impossible_ = task.goal_literals().impossible;
  cost_.resize(atoms);
  supporter_.resize(atoms);
  atom_mark_.assign(atoms, 0);
  goal_mark_.assign(atoms, 0);
  done_mark_.assign(atoms, 0);
  missing_.resize(rules_.size());
  rule_cost_.resize(rules_.size());
  op_mark_.assign(ops.size(), 0);
  weight_.assign(rules_.size(), 1);
  rules_adding_.resize(atoms);
  for (std::size_t r = 0; r < rules_.size(); ++r)
    for (int i = 0; i < rules_[r].add_count; ++i)
      rules_adding_[add_atoms_[rules_[r].first_add + i]].push_back(static_cast<int>(r));
  std::vector<int> rules_of_op(ops.size(), 0);
  for (const Rule& r : rules_)
    if (++rules_of_op[r.op] > 1) landmark_cut_admissible_ = false;
  helpful_mark_.assign(ops.size(), 0);
}

void RelaxedHeuristic::add_rule(int op, std::vector<AtomId> pre, const std::vector<AtomId>& add) {
  std::sort(pre.begin(), pre.end());
  pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
  Rule rule;
  rule.op = op;
  rule.first_pre = static_cast<int>(pre_atoms_.size());
  rule.pre_count = static_cast<int>(pre.size());
  rule.first_add = static_cast<int>(add_atoms_.size());
  rule.add_count = static_cast<int>(add.size());
  const int id = static_cast<int>(rules_.size());
  for (AtomId atom : pre) {
    pre_atoms_.push_back(atom);
    rules_needing_[atom].push_back(id);
  }
  add_atoms_.insert(add_atoms_.end(), add.begin(), add.end());
  if (pre.empty()) rules_without_pre_.push_back(id);
  rules_.push_back(rule);
}

void RelaxedHeuristic::push(int cost, AtomId atom) {
  const std::size_t bucket = static_cast<std::size_t>(std::min(cost, kLargestBucket));
  if (bucket >= buckets_.size()) buckets_.resize(bucket + 1);
  buckets_[bucket].push_back(atom);
}

void RelaxedHeuristic::reach(int rule, int base_cost) {
  const Rule& r = rules_[rule];
  const int cost = std::min(base_cost + weight_[rule], kInfinite);
  for (int i = 0; i < r.add_count; ++i) {
    const AtomId atom = add_atoms_[r.first_add + i];
    if (cost < cost_[atom]) {
      cost_[atom] = cost;
      supporter_[atom] = rule;
      push(cost, atom);
    }
  }
}

// The generalised Dijkstra of h_max (`max`) or h_add: cost_ of every atom (up to the goals'
// when `stop_at_goals`), and the cheapest supporter of each.
void RelaxedHeuristic::explore(const uint64_t* state, bool max, bool stop_at_goals) {
  std::fill(cost_.begin(), cost_.end(), kInfinite);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  std::fill(rule_cost_.begin(), rule_cost_.end(), 0);
  for (std::size_t r = 0; r < rules_.size(); ++r)
    missing_[r] = rules_[r].pre_count;
  for (auto& bucket : buckets_)
    bucket.clear();
  for (AtomId atom = 0; atom < task_.atom_count(); ++atom) {
    if (holds(state, atom)) {
      cost_[atom] = 0;
      push(0, atom);
    }
  }
  for (int rule : rules_without_pre_)
    reach(rule, 0);

  ++stamp_;
  std::size_t goals_left = stop_at_goals ? goals_.size() : SIZE_MAX;
  for (AtomId goal : goals_)
    goal_mark_[goal] = stamp_;
  for (std::size_t bucket = 0; bucket < buckets_.size() && goals_left > 0; ++bucket) {
    // Indexing, not iterators: a rule of weight 0 (LM-cut) or saturated costs add to this
    // bucket while it is read.
    for (std::size_t i = 0; i < buckets_[bucket].size() && goals_left > 0; ++i) {
      const AtomId atom = buckets_[bucket][i];
      const int cost = cost_[atom];
      // Skip an atom reached more cheaply since it was filed here, or taken already.
      if (static_cast<std::size_t>(std::min(cost, kLargestBucket)) != bucket) continue;
      if (done_mark_[atom] == stamp_) continue;
      done_mark_[atom] = stamp_;
      if (goal_mark_[atom] == stamp_ && stop_at_goals) --goals_left;
      for (int rule : rules_needing_[atom]) {
        rule_cost_[rule] =
            max ? std::max(rule_cost_[rule], cost) : std::min(rule_cost_[rule] + cost, kInfinite);
        if (--missing_[rule] == 0) reach(rule, rule_cost_[rule]);
      }
    }
  }
}

int RelaxedHeuristic::evaluate(const uint64_t* state, HeuristicKind kind,
                               std::vector<int>* helpful) {
  if (helpful != nullptr) helpful->clear();
  if (goal_impossible_) return kInfinite;
  if (kind == HeuristicKind::lmcut) return landmark_cut(state);
  explore(state, kind == HeuristicKind::max, true);
  int total = 0;
  for (AtomId goal : goals_) {
    if (cost_[goal] >= kInfinite) return kInfinite;
    total = kind == HeuristicKind::max ? std::max(total, cost_[goal])
                                       : std::min(total + cost_[goal], kInfinite);
  }
  if (kind != HeuristicKind::ff) return total;
  return relaxed_plan(helpful);
}

// Walks back from the goals through each atom's cheapest supporter (h_add's best supporters):
// the operators met form a relaxed plan, whose size is h_FF; those whose relaxed preconditions
// hold already are the helpful actions.
int RelaxedHeuristic::relaxed_plan(std::vector<int>* helpful) {
  ++stamp_;
  std::vector<AtomId> open(goals_.begin(), goals_.end());
  int actions = 0;
  while (!open.empty()) {
    const AtomId atom = open.back();
    open.pop_back();
    if (atom_mark_[atom] == stamp_ || cost_[atom] == 0) continue;
    atom_mark_[atom] = stamp_;
    const int rule = supporter_[atom];
    if (rule < 0) continue;
    const Rule& r = rules_[rule];
    if (op_mark_[r.op] != stamp_) {
      op_mark_[r.op] = stamp_;
      ++actions;
    }
    bool applicable = true;
    for (int i = 0; i < r.pre_count; ++i) {
      const AtomId pre = pre_atoms_[r.first_pre + i];
      if (cost_[pre] > 0) applicable = false;
      open.push_back(pre);
    }
    if (applicable && helpful != nullptr && helpful_mark_[r.op] != stamp_) {
      helpful_mark_[r.op] = stamp_;
      helpful->push_back(r.op);
    }
  }
  if (helpful != nullptr) std::sort(helpful->begin(), helpful->end());
  return actions;
}

}  // namespace btcheck::plan

namespace btcheck::plan {

// Helmert & Domshlak's LM-cut: repeatedly compute h_max with the current rule costs, take the
// cut between the states' atoms and the goal zone of the justification graph (each rule's
// costliest precondition to its adds; the zone is what reaches the goal through rules of cost
// 0), add the cut's cheapest cost to h and subtract it from every rule in the cut.
int RelaxedHeuristic::landmark_cut(const uint64_t* state) {
  std::fill(weight_.begin(), weight_.end(), 1);
  int h = 0;
  std::vector<int> choice(rules_.size(), -1);  // each rule's costliest precondition
  std::vector<char> in_zone(cost_.size()), before_cut(cost_.size());
  std::vector<AtomId> stack;
  std::vector<int> cut;
  for (std::size_t round = 0; round <= rules_.size() + 1; ++round) {
    explore(state, true, false);
    AtomId deepest_goal = -1;
    for (AtomId goal : goals_) {
      if (cost_[goal] >= kInfinite) return kInfinite;
      if (deepest_goal < 0 || cost_[goal] > cost_[deepest_goal]) deepest_goal = goal;
    }
    if (deepest_goal < 0 || cost_[deepest_goal] == 0) return h;
    for (std::size_t r = 0; r < rules_.size(); ++r) {
      const Rule& rule = rules_[r];
      choice[r] = -1;
      for (int i = 0; i < rule.pre_count; ++i) {
        const AtomId pre = pre_atoms_[rule.first_pre + i];
        if (choice[r] < 0 || cost_[pre] > cost_[choice[r]]) choice[r] = pre;
      }
    }
    // The goal zone: backwards from the deepest goal through rules of cost 0.
    std::fill(in_zone.begin(), in_zone.end(), 0);
    in_zone[deepest_goal] = 1;
    stack.assign(1, deepest_goal);
    while (!stack.empty()) {
      const AtomId atom = stack.back();
      stack.pop_back();
      for (int r : rules_adding_[atom]) {
        if (weight_[r] != 0 || choice[r] < 0 || cost_[choice[r]] >= kInfinite) continue;
        if (!in_zone[choice[r]]) {
          in_zone[choice[r]] = 1;
          stack.push_back(choice[r]);
        }
      }
    }
    // What the state's atoms reach without entering the zone; the rules from there into the
    // zone are the cut.
    std::fill(before_cut.begin(), before_cut.end(), 0);
    stack.clear();
    for (AtomId atom = 0; atom < task_.atom_count(); ++atom) {
      if (holds(state, atom) && !in_zone[atom]) {
        before_cut[atom] = 1;
        stack.push_back(atom);
      }
    }
    cut.clear();
    auto follow = [&](int r) {
      const Rule& rule = rules_[r];
      bool enters = false;
      for (int i = 0; i < rule.add_count; ++i) {
        const AtomId add = add_atoms_[rule.first_add + i];
        if (in_zone[add]) {
          enters = true;
        } else if (!before_cut[add]) {
          before_cut[add] = 1;
          stack.push_back(add);
        }
      }
      if (enters) cut.push_back(r);
    };
    for (int r : rules_without_pre_)
      follow(r);
    while (!stack.empty()) {
      const AtomId atom = stack.back();
      stack.pop_back();
      for (int r : rules_needing_[atom])
        if (choice[r] == atom) follow(r);
    }
    std::sort(cut.begin(), cut.end());
    cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
    int cheapest = kInfinite;
    for (int r : cut)
      cheapest = std::min(cheapest, weight_[r]);
    if (cut.empty() || cheapest <= 0) return std::max(h, cost_[deepest_goal]);  // not expected
    h += cheapest;
    for (int r : cut)
      weight_[r] -= cheapest;
  }
  return h;
}

}  // namespace btcheck::plan
