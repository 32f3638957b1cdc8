// Checks over the document as a whole: BT009-BT011 (main tree, duplicate IDs), BT012-BT014
// (SubTree references, recursion, unused trees; Boost.Graph over trees), BT016 (include cycles;
// Boost.Graph over files), BT021 (BTCPP_format), BT032 (the expanded tree's size).
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

#include "btcheck/sim/compiled_tree.hpp"
#include "verify/lint_context.hpp"
#include "verify/xml_edits.hpp"

namespace btcheck::verify::detail {
namespace {

struct EdgeSite {
  SourceLocation where;  // the SubTree node or the <include> element
};
using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, EdgeSite>;
using Vertex = Graph::vertex_descriptor;
using Edge = Graph::edge_descriptor;

// One cycle through `start` inside its strongly connected component (a shortest one, by a
// breadth-first search), as the edges taken.
std::vector<Edge> cycle_through(const Graph& g, Vertex start, const std::vector<int>& component) {
  const int comp = component[start];
  std::vector<std::optional<Edge>> reached_by(boost::num_vertices(g));
  std::vector<Vertex> queue{start};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Vertex v = queue[head];
    for (auto [it, end] = boost::out_edges(v, g); it != end; ++it) {
      const Vertex w = boost::target(*it, g);
      if (component[w] != comp) continue;
      if (w == start) {
        std::vector<Edge> path{*it};
        for (Vertex u = v; u != start; u = boost::source(*reached_by[u], g))
          path.push_back(*reached_by[u]);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (reached_by[w] || w == start) continue;
      reached_by[w] = *it;
      queue.push_back(w);
    }
  }
  return {};
}

// Every cycle's strongly connected component, one cycle each (the component's first vertex).
std::vector<std::vector<Edge>> cycles_of(const Graph& g) {
  std::vector<int> component(boost::num_vertices(g));
  const int count = boost::strong_components(g, component.data());
  std::vector<std::vector<Edge>> out;
  std::vector<bool> done(static_cast<std::size_t>(count), false);
  for (Vertex v = 0; v < boost::num_vertices(g); ++v) {
    if (done[static_cast<std::size_t>(component[v])]) continue;
    std::vector<Edge> cycle = cycle_through(g, v, component);
    if (cycle.empty()) continue;  // a component of one vertex without a self-loop
    done[static_cast<std::size_t>(component[v])] = true;
    out.push_back(std::move(cycle));
  }
  return out;
}

void collect_subtrees(const tree::Node& node, std::vector<const tree::Node*>& out) {
  if (node.category == tree::CategoryTag::subtree) out.push_back(&node);
  for (const tree::Node& child : node.children)
    collect_subtrees(child, out);
}

void check_main_tree(TreeLintContext& c) {
  const tree::TreeDocument& doc = c.document();
  std::vector<std::string> ids;
  for (const auto& t : doc.trees)
    ids.push_back(t.id);
  if (doc.trees.empty()) {
    c.add(rules::no_main_tree, doc.where, "the file has no <BehaviorTree>",
          "add <BehaviorTree ID=\"Main\"> with the tree's root node inside <root>");
    return;
  }
  if (doc.main_tree.empty()) {
    // A warning: BT.CPP's createTree("ID") runs such a file when the program names the tree
    // (its examples do); only createTreeFromFile needs main_tree_to_execute.
    c.add(rules::no_main_tree, Severity::warning, doc.where,
          fmt::format("no main tree: the file has {} trees ({}) and no main_tree_to_execute",
                      doc.trees.size(), fmt::join(ids, ", ")),
          fmt::format("add main_tree_to_execute=\"{}\" (or the tree to run) to <root>",
                      doc.trees.front().id));
    return;
  }
  if (!doc.find_tree(doc.main_tree)) {
    Diagnostic& d = c.add(rules::unknown_main_tree,
                          doc.main_tree_attribute.known() ? doc.main_tree_attribute : doc.where,
                          fmt::format("main_tree_to_execute names {}, which is not a tree{}",
                                      ticked(doc.main_tree), did_you_mean(doc.main_tree, ids)),
                          fmt::format("the trees are: {}", fmt::join(ids, ", ")));
    const std::optional<std::string> tree = one_off_name(doc.main_tree, ids);
    if (tree && doc.main_tree_attribute.known())
      d.fix = attribute_value_fix(doc, doc.main_tree_attribute, *tree);
  }
}

void check_duplicates(TreeLintContext& c) {
  std::map<std::string, const tree::BehaviorTree*> first;
  for (const tree::BehaviorTree& t : c.document().trees) {
    // BT.CPP 4.10's VerifyXML: "The attribute [ID] of tag <BehaviorTree> must not use the name
    // of a registered Node".
    const tree::NodeModel* model = c.find_model(t.id);  // a SubTree's model is no node type
    if (sim::builtin_node_kinds().find_in_format(t.id, c.v3()) ||
        (model && model->category != "SubTree"))
      c.add(rules::tree_id_is_node_type, t.where,
            fmt::format("the tree ID {} is the name of a node type; BehaviorTree.CPP 4.10 "
                        "refuses to load the file",
                        ticked(t.id)),
            "rename the tree (and the <SubTree ID> and main_tree_to_execute that name it)");
    const auto [it, added] = first.emplace(t.id, &t);
    if (added) continue;
    c.add(rules::duplicate_tree_id, t.where,
          fmt::format("duplicate BehaviorTree ID {} (also at {}); BehaviorTree.CPP silently "
                      "keeps the last one",
                      ticked(t.id), to_string(it->second->where)),
          "rename one of the trees");
  }
}

std::string count_text(std::uint64_t n) {
  return n >= tree::ExpandedSize::kSaturated ? "more than 2^62" : std::to_string(n);
}

// BT032: the simulator's limits on the expanded tree (sim::CompileOptions), so that lint says
// what simulate would refuse, and says it as fast.
void check_expansion(TreeLintContext& c, const tree::BehaviorTree& main) {
  const tree::ExpandedSize size = tree::expanded_size(c.document(), main);
  const sim::CompileOptions limits;
  const std::string help =
      "every <SubTree> is a copy of its tree, so a tree used twice by a tree used twice ... "
      "doubles at every level; repeat work with <Repeat> or <RetryUntilSuccessful>, or flatten "
      "the SubTree chain";
  if (size.nodes > limits.max_nodes)
    c.add(rules::expansion_too_large, main.where,
          fmt::format("main tree {} has {} nodes once its SubTrees are expanded, more than the "
                      "{} btcheck simulates (BehaviorTree.CPP would build every copy)",
                      ticked(main.id), count_text(size.nodes), limits.max_nodes),
          help);
  else if (size.depth > static_cast<std::uint64_t>(limits.max_depth))
    c.add(rules::expansion_too_large, main.where,
          fmt::format("main tree {} is {} levels deep once its SubTrees are expanded, more than "
                      "the {} btcheck simulates",
                      ticked(main.id), count_text(size.depth), limits.max_depth),
          help);
}

void check_subtree_graph(TreeLintContext& c) {
  const tree::TreeDocument& doc = c.document();
  std::vector<std::string> ids;
  std::map<std::string, Vertex> vertex_of;
  for (const tree::BehaviorTree& t : doc.trees)
    if (vertex_of.emplace(t.id, static_cast<Vertex>(ids.size())).second) ids.push_back(t.id);
  Graph g(ids.size());
  for (const std::string& id : ids) {
    const tree::BehaviorTree* t = doc.find_tree(id);  // the one BT.CPP keeps
    std::vector<const tree::Node*> subtrees;
    collect_subtrees(t->root, subtrees);
    for (const tree::Node* s : subtrees) {
      if (s->subtree_id.empty()) continue;  // reported by the reader
      const auto target = vertex_of.find(s->subtree_id);
      if (target == vertex_of.end()) {
        Diagnostic& d = c.add(rules::unknown_subtree, s->where,
                              fmt::format("SubTree {} names no BehaviorTree{}",
                                          ticked(s->subtree_id), did_you_mean(s->subtree_id, ids)),
                              fmt::format("the trees are: {}", fmt::join(ids, ", ")));
        if (const std::optional<std::string> tree = one_off_name(s->subtree_id, ids))
          d.fix = element_id_fix(c.document(), *s, *tree);
        continue;
      }
      boost::add_edge(vertex_of.at(id), target->second, EdgeSite{s->where}, g);
    }
  }
  for (const std::vector<Edge>& cycle : cycles_of(g)) {
    const Vertex start = boost::source(cycle.front(), g);
    std::string path = ticked(ids[start]);
    for (const Edge& e : cycle)
      path += fmt::format(" -> {} (SubTree at line {})", ticked(ids[boost::target(e, g)]),
                          g[e].where.line);
    c.add(rules::subtree_recursion, g[cycle.front()].where, "recursion among subtrees: " + path,
          "a tree cannot contain itself; repeat with <Repeat> or <RetryUntilSuccessful> instead");
  }
  const auto main = vertex_of.find(doc.main_tree);
  if (main != vertex_of.end() && cycles_of(g).empty())
    check_expansion(c, *doc.find_tree(doc.main_tree));
  // Unused: trees of the linted file that the main tree does not reach.
  if (main == vertex_of.end() || doc.files.empty()) return;
  std::vector<bool> reached(ids.size(), false);
  std::vector<Vertex> stack{main->second};
  reached[main->second] = true;
  while (!stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    for (auto [it, end] = boost::adjacent_vertices(v, g); it != end; ++it)
      if (!reached[*it]) {
        reached[*it] = true;
        stack.push_back(*it);
      }
  }
  for (const tree::BehaviorTree& t : doc.trees)
    if (!reached[vertex_of.at(t.id)] && t.where.file == doc.files.front())
      c.add(rules::unused_tree, t.where,
            fmt::format("tree {} is never used: the main tree {} does not reach it", ticked(t.id),
                        ticked(doc.main_tree)),
            fmt::format("remove it, or run it with <SubTree ID=\"{}\"/>", t.id));
}

void check_include_cycles(TreeLintContext& c) {
  const tree::TreeDocument& doc = c.document();
  std::vector<std::string> files;
  std::map<std::string, Vertex> vertex_of;
  auto vertex = [&](const std::string& f) {
    const auto [it, added] = vertex_of.emplace(f, static_cast<Vertex>(files.size()));
    if (added) files.push_back(f);
    return it->second;
  };
  std::vector<std::pair<Vertex, Vertex>> edges;
  for (const tree::IncludeEdge& e : doc.includes)
    edges.emplace_back(vertex(e.from), vertex(e.to));
  Graph g(files.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
    boost::add_edge(edges[i].first, edges[i].second, EdgeSite{doc.includes[i].where}, g);
  for (const std::vector<Edge>& cycle : cycles_of(g)) {
    std::string path = ticked(files[boost::source(cycle.front(), g)]);
    for (const Edge& e : cycle)
      path += fmt::format(" -> {} (line {})", ticked(files[boost::target(e, g)]), g[e].where.line);
    c.add(rules::include_cycle, g[cycle.back()].where, "include cycle: " + path,
          "remove one <include> of the cycle; BehaviorTree.CPP crashes on it");
  }
}

}  // namespace

void check_tree_graph(TreeLintContext& context) {
  const tree::TreeDocument& doc = context.document();
  if (doc.dialect != tree::Dialect::besimulator && doc.format_attribute.empty())
    context.add(rules::missing_format, doc.where,
                "<root> has no BTCPP_format attribute: btcheck reads the file as format 3, "
                "BehaviorTree.CPP 4 as format 4",
                "add BTCPP_format=\"4\" (after renaming format-3 nodes) or BTCPP_format=\"3\"");
  check_main_tree(context);
  check_duplicates(context);
  check_subtree_graph(context);
  check_include_cycles(context);
}

}  // namespace btcheck::verify::detail
