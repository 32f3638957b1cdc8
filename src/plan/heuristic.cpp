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

void RelaxedHeuristic::reach(int rule, int base_cost, HeuristicKind) {
  const Rule& r = rules_[rule];
  const int cost = std::min(base_cost + 1, kInfinite);
  for (int i = 0; i < r.add_count; ++i) {
    const AtomId atom = add_atoms_[r.first_add + i];
    if (cost < cost_[atom]) {
      cost_[atom] = cost;
      supporter_[atom] = rule;
      push(cost, atom);
    }
  }
}

int RelaxedHeuristic::evaluate(const uint64_t* state, HeuristicKind kind,
                               std::vector<int>* helpful) {
  if (helpful != nullptr) helpful->clear();
  if (goal_impossible_) return kInfinite;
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
    reach(rule, 0, kind);

  ++stamp_;
  std::size_t goals_left = goals_.size();
  for (AtomId goal : goals_)
    goal_mark_[goal] = stamp_;
  for (std::size_t bucket = 0; bucket < buckets_.size() && goals_left > 0; ++bucket) {
    // Indexing, not iterators: when costs saturate, a rule fired here adds to this bucket.
    for (std::size_t i = 0; i < buckets_[bucket].size() && goals_left > 0; ++i) {
      const AtomId atom = buckets_[bucket][i];
      const int cost = cost_[atom];
      // Skip an atom reached more cheaply since it was filed here, or taken already.
      if (static_cast<std::size_t>(std::min(cost, kLargestBucket)) != bucket) continue;
      if (done_mark_[atom] == stamp_) continue;
      done_mark_[atom] = stamp_;
      if (goal_mark_[atom] == stamp_) --goals_left;
      for (int rule : rules_needing_[atom]) {
        rule_cost_[rule] = kind == HeuristicKind::max
                               ? std::max(rule_cost_[rule], cost)
                               : std::min(rule_cost_[rule] + cost, kInfinite);
        if (--missing_[rule] == 0) reach(rule, rule_cost_[rule], kind);
      }
    }
  }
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
