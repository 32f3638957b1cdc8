// The small, format-independent parts of the tree model.
#include "btcheck/tree/tree.hpp"

#include <algorithm>

namespace btcheck::tree {

std::string_view to_string(Dialect dialect) {
  switch (dialect) {
    case Dialect::btcpp_v4:
      return "btcpp_v4";
    case Dialect::btcpp_v3:
      return "btcpp_v3";
    case Dialect::besimulator:
      return "besimulator";
  }
  return "btcpp_v4";
}

const Port* Node::find_port(std::string_view port_name) const {
  for (const Port& port : ports)
    if (port.name == port_name) return &port;
  return nullptr;
}

// Duplicate IDs are kept by the reader (a verifier reports them). Like BehaviorTree.CPP 4.10,
// whose parser stores trees in a map and lets a later <BehaviorTree> overwrite an earlier one,
// the last tree with the ID is the one found, so that btcheck runs what BT.CPP would run.
const BehaviorTree* TreeDocument::find_tree(const std::string& id) const {
  for (auto it = trees.rbegin(); it != trees.rend(); ++it)
    if (it->id == id) return &*it;
  return nullptr;
}

namespace {

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return a >= ExpandedSize::kSaturated - b ? ExpandedSize::kSaturated : a + b;
}

class Expander {
 public:
  explicit Expander(const TreeDocument& document) : document_(document) {}

  ExpandedSize of(const BehaviorTree& tree) {
    if (const auto it = done_.find(&tree); it != done_.end()) return it->second;
    done_[&tree] = {};  // while it is being counted: a cycle back to it adds nothing
    const ExpandedSize size = of(tree.root);
    done_[&tree] = size;
    return size;
  }

 private:
  // Recursion follows the tree's own nesting, which the reader bounds (ReadOptions::max_depth),
  // and SubTree chains, each tree once.
  ExpandedSize of(const Node& node) {
    ExpandedSize size{1, 1};
    if (node.category == CategoryTag::subtree) {
      if (const BehaviorTree* target = document_.find_tree(node.subtree_id)) {
        const ExpandedSize inner = of(*target);
        size = {saturating_add(1, inner.nodes), saturating_add(1, inner.depth)};
      }
      return size;
    }
    for (const Node& child : node.children) {
      const ExpandedSize inner = of(child);
      size.nodes = saturating_add(size.nodes, inner.nodes);
      size.depth = std::max(size.depth, saturating_add(1, inner.depth));
    }
    return size;
  }

  const TreeDocument& document_;
  std::map<const BehaviorTree*, ExpandedSize> done_;
};

}  // namespace

ExpandedSize expanded_size(const TreeDocument& document, const BehaviorTree& tree) {
  return Expander(document).of(tree);
}

std::optional<bool> parse_btcpp_bool(std::string_view text) {
  for (std::string_view yes : {"true", "True", "TRUE", "1"})
    if (text == yes) return true;
  for (std::string_view no : {"false", "False", "FALSE", "0"})
    if (text == no) return false;
  return std::nullopt;
}

}  // namespace btcheck::tree
