#include "decision_diagram.hpp"

#include <algorithm>
#include <functional>

#include <fmt/format.h>

namespace btcheck::sim {

std::size_t DecisionDiagram::NodeHash::operator()(const NodeView& n) const {
  uint64_t h = static_cast<uint64_t>(n.variable) * 0x9E3779B97F4A7C15ull;
  for (std::size_t i = 0; i < n.count; ++i)
    h = (h ^ static_cast<uint64_t>(n.children[i])) * 0xC4CEB9FE1A85EC53ull + 0x7F4A7C15;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

DecisionDiagram::Id DecisionDiagram::make(int32_t variable, const Id* children, std::size_t count) {
  if (std::all_of(children, children + count, [&](Id c) { return c == children[0]; }))
    return children[0];
  auto it = unique_.find(NodeView{variable, children, count});
  if (it != unique_.end()) return it->second;
  Node node{variable, std::vector<Id>(children, children + count)};
  if (nodes_.size() >= max_nodes_)
    throw InputError({}, fmt::format("the exploration needs more than {} decision nodes; raise "
                                     "the limit or reduce the uncertainty",
                                     max_nodes_));
  const Id id = static_cast<Id>(nodes_.size() + kVerdictCount);
  nodes_.push_back(node);
  unique_.emplace(std::move(node), id);
  return id;
}

DecisionDiagram::Id DecisionDiagram::restrict(Id id, int32_t variable, int32_t value) {
  if (is_leaf(id)) return id;
  const uint64_t key = (static_cast<uint64_t>(id) << 32) ^ (static_cast<uint64_t>(variable) << 8) ^
                       static_cast<uint64_t>(value);
  if (auto it = restrict_cache_.find(key); it != restrict_cache_.end()) return it->second;
  Id result;
  if (this->variable(id) == variable) {
    result = children(id)[value];  // no path tests a variable twice
  } else {
    std::vector<Id> kids = children(id);
    for (Id& k : kids)
      k = restrict(k, variable, value);
    result = make(this->variable(id), kids);
  }
  restrict_cache_.emplace(key, result);
  return result;
}

DecisionDiagram::Id DecisionDiagram::worst(Id a, Id b) {
  if (a == b) return a;
  if (is_leaf(a) && is_leaf(b)) return std::max(a, b);
  if (a == leaf(Verdict::bad_logic) || b == leaf(Verdict::bad_logic))
    return leaf(Verdict::bad_logic);
  if (a == leaf(Verdict::good)) return b;
  if (b == leaf(Verdict::good)) return a;
  if (a > b) std::swap(a, b);
  const uint64_t key = (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
  if (auto it = worst_cache_.find(key); it != worst_cache_.end()) return it->second;
  const Id split = is_leaf(a) ? b : a;
  const int32_t var = variable(split);
  const std::size_t arity = children(split).size();
  std::vector<Id> kids(arity);
  for (std::size_t i = 0; i < arity; ++i)
    kids[i] =
        worst(restrict(a, var, static_cast<int32_t>(i)), restrict(b, var, static_cast<int32_t>(i)));
  const Id result = make(var, kids);
  worst_cache_.emplace(key, result);
  return result;
}

DecisionDiagram::Id DecisionDiagram::import(const DecisionDiagram& other, Id id,
                                            std::unordered_map<Id, Id>& memo) {
  if (is_leaf(id)) return id;
  if (auto it = memo.find(id); it != memo.end()) return it->second;
  std::vector<Id> kids = other.children(id);
  for (Id& k : kids)
    k = import(other, k, memo);
  const Id result = make(other.variable(id), kids);
  memo.emplace(id, result);
  return result;
}

std::array<uint64_t, kVerdictCount> DecisionDiagram::count(Id root,
                                                           const std::vector<int>& domain_sizes,
                                                           uint64_t total) const {
  // Top-down: a node's weight is the number of initial states whose path passes through it.
  // Children are created before their parents, so ids in descending order are a topological
  // order from the root.
  std::array<uint64_t, kVerdictCount> counts{};
  if (is_leaf(root)) {
    counts[root] = total;
    return counts;
  }
  std::unordered_map<Id, uint64_t> weight;
  weight[root] = total;
  std::vector<Id> order;
  std::vector<Id> stack{root};
  std::unordered_map<Id, bool> seen;
  while (!stack.empty()) {
    const Id id = stack.back();
    stack.pop_back();
    if (is_leaf(id) || seen[id]) continue;
    seen[id] = true;
    order.push_back(id);
    for (Id c : children(id))
      stack.push_back(c);
  }
  std::sort(order.begin(), order.end(), std::greater<>());
  for (Id id : order) {
    const uint64_t w = weight[id];
    const uint64_t share = w / static_cast<uint64_t>(domain_sizes[variable(id)]);
    for (Id c : children(id)) {
      if (is_leaf(c))
        counts[c] += share;
      else
        weight[c] += share;
    }
  }
  return counts;
}

bool DecisionDiagram::first_path(Id root, Verdict v,
                                 std::vector<std::pair<int32_t, int32_t>>& path) const {
  // Depth first, values in ascending order; subdiagrams known to lack `v` are not entered
  // again (the diagram is a DAG: without this the search could take exponential time).
  std::unordered_map<Id, bool> lacks;
  std::function<bool(Id)> search = [&](Id id) {
    if (is_leaf(id)) return id == leaf(v);
    if (auto it = lacks.find(id); it != lacks.end()) return false;
    const auto& kids = children(id);
    for (std::size_t i = 0; i < kids.size(); ++i) {
      path.emplace_back(variable(id), static_cast<int32_t>(i));
      if (search(kids[i])) return true;
      path.pop_back();
    }
    lacks.emplace(id, true);
    return false;
  };
  return search(root);
}

}  // namespace btcheck::sim
