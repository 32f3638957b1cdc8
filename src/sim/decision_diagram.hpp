// Results of an exploration as a decision diagram: inner nodes test an enumeration variable
// (one child per value), leaves are verdicts. Nodes are hash-consed, so initial states that
// behave alike share structure; no path tests a variable twice, which makes counting exact:
// a path's weight is the number of initial states that agree with it.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/sim/simulate.hpp"

namespace btcheck::sim {

class DecisionDiagram {
 public:
  using Id = int32_t;  // 0..3: the verdict leaves

  explicit DecisionDiagram(std::size_t max_nodes) : max_nodes_(max_nodes) {}

  static Id leaf(Verdict v) { return static_cast<Id>(v); }
  static bool is_leaf(Id id) { return id < kVerdictCount; }
  static Verdict verdict(Id id) { return static_cast<Verdict>(id); }

  Id make(int32_t variable, const std::vector<Id>& children) {
    return make(variable, children.data(), children.size());
  }
  // The same from an array; finding an existing node allocates nothing.
  Id make(int32_t variable, const Id* children, std::size_t count);
  // Per initial state, the worse of the two.
  Id worst(Id a, Id b);
  // The diagram under variable == value.
  Id restrict(Id id, int32_t variable, int32_t value);
  // Brings a node of another diagram into this one.
  Id import(const DecisionDiagram& other, Id id, std::unordered_map<Id, Id>& memo);

  int32_t variable(Id id) const { return nodes_[id - kVerdictCount].variable; }
  const std::vector<Id>& children(Id id) const { return nodes_[id - kVerdictCount].children; }
  std::size_t size() const { return nodes_.size(); }

  // Initial states per verdict; `domain_sizes[v]` is variable v's number of values.
  std::array<uint64_t, kVerdictCount> count(Id root, const std::vector<int>& domain_sizes,
                                            uint64_t total) const;
  // The first path (values in ascending order) to a leaf of `v`: (variable, value) pairs.
  bool first_path(Id root, Verdict v, std::vector<std::pair<int32_t, int32_t>>& path) const;

 private:
  struct Node {
    int32_t variable;
    std::vector<Id> children;
  };
  // A node to look up, without a copy of its children.
  struct NodeView {
    int32_t variable;
    const Id* children;
    std::size_t count;
  };
  static NodeView view(const Node& n) { return {n.variable, n.children.data(), n.children.size()}; }
  struct NodeHash {
    using is_transparent = void;
    std::size_t operator()(const NodeView& n) const;
    std::size_t operator()(const Node& n) const { return (*this)(view(n)); }
  };
  struct NodeEq {
    using is_transparent = void;
    static bool same(const NodeView& a, const NodeView& b) {
      return a.variable == b.variable && a.count == b.count &&
             std::equal(a.children, a.children + a.count, b.children);
    }
    bool operator()(const Node& a, const Node& b) const { return same(view(a), view(b)); }
    bool operator()(const NodeView& a, const Node& b) const { return same(a, view(b)); }
    bool operator()(const Node& a, const NodeView& b) const { return same(view(a), b); }
  };

  std::size_t max_nodes_;
  std::vector<Node> nodes_;
  std::unordered_map<Node, Id, NodeHash, NodeEq> unique_;
  std::unordered_map<uint64_t, Id> worst_cache_;
  std::unordered_map<uint64_t, Id> restrict_cache_;
};

}  // namespace btcheck::sim
