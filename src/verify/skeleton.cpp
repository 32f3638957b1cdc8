// domain_skeleton: see skeleton.hpp. Node types are taken from the models first (they have
// ports with directions and descriptions), then from the trees (ports as written there).
#include "btcheck/verify/skeleton.hpp"

#include <cctype>
#include <map>
#include <set>

#include <fmt/format.h>

#include "btcheck/sim/node_kind.hpp"

namespace btcheck::verify {
namespace {

using Json = nlohmann::ordered_json;

// "IsBatteryLow" -> "is-battery-low": the predicate a draft condition tests.
std::string predicate_name(const std::string& id) {
  std::string out;
  for (std::size_t i = 0; i < id.size(); ++i) {
    const auto c = static_cast<unsigned char>(id[i]);
    if (std::isupper(c)) {
      const bool after_lower = i > 0 && std::islower(static_cast<unsigned char>(id[i - 1]));
      const bool before_lower = i + 1 < id.size() &&
                                std::islower(static_cast<unsigned char>(id[i + 1])) && i > 0 &&
                                std::isupper(static_cast<unsigned char>(id[i - 1]));
      if ((after_lower || before_lower) && !out.empty() && out.back() != '-') out += '-';
      out += static_cast<char>(std::tolower(c));
    } else if (std::isalnum(c)) {
      out += static_cast<char>(c);
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && out.back() == '-')
    out.pop_back();
  return out.empty() ? "holds" : out;
}

// A node type as the skeleton sees it: category and ports, from a model or from a tree.
struct SeenNode {
  std::string category;  // "Action", "Condition", "Control", "Decorator"
  std::vector<tree::PortModel> ports;
  std::string source;  // where it was found, for the description
  bool guessed = false;
};

Json ports_json(const std::vector<tree::PortModel>& ports, bool with_direction) {
  Json out = Json::array();
  for (const tree::PortModel& p : ports) {
    Json port;
    port["name"] = p.name;
    if (with_direction && !p.direction.empty() && p.direction != "input")
      port["direction"] = p.direction;
    if (!with_direction && p.has_default) port["default"] = p.default_value;
    std::string description = p.description;
    if (!p.type.empty())
      description += fmt::format("{}(model type {})", description.empty() ? "" : " ", p.type);
    if (with_direction && p.has_default)
      description +=
          fmt::format("{}(default `{}`)", description.empty() ? "" : " ", p.default_value);
    if (!description.empty()) port["description"] = description;
    out.push_back(std::move(port));
  }
  return out;
}

class SkeletonWriter {
 public:
  explicit SkeletonWriter(const SkeletonInput& input) : input_(input) {}

  Skeleton run() {
    for (const tree::NodeModel& model : input_.models)
      add(model.id, SeenNode{model.category, model.ports, to_string(model.where), false});
    for (const tree::TreeDocument& document : input_.trees) {
      for (const tree::NodeModel& model : document.models)
        add(model.id, SeenNode{model.category, model.ports, to_string(model.where), false});
      for (const tree::BehaviorTree& t : document.trees)
        visit(t.root);
    }
    return write();
  }

 private:
  void add(const std::string& id, SeenNode node) {
    if (id.empty() || node.category == "SubTree") return;
    if (sim::builtin_node_kinds().find(id)) return;  // BT.CPP's and Nav2's own kinds
    if (seen_.emplace(id, std::move(node)).second) order_.push_back(id);
  }

  void visit(const tree::Node& node) {
    if (node.category != tree::CategoryTag::subtree && node.type != "SubTree" &&
        !seen_.count(node.type)) {
      SeenNode seen;
      seen.source = to_string(node.where);
      switch (node.category) {
        case tree::CategoryTag::condition:
          seen.category = "Condition";
          break;
        case tree::CategoryTag::control:
          seen.category = "Control";
          break;
        case tree::CategoryTag::decorator:
          seen.category = "Decorator";
          break;
        case tree::CategoryTag::action:
          seen.category = "Action";
          break;
        default:
          seen.category = node.children.empty()       ? "Action"
                          : node.children.size() == 1 ? "Decorator"
                                                      : "Control";
          seen.guessed = node.children.empty();
      }
      for (const tree::Port& port : node.ports) {
        if (port.name.starts_with('_')) continue;  // pre/post attributes are no ports
        tree::PortModel p;
        p.name = port.name;
        p.direction = "input";
        p.description = fmt::format("written `{}` in the tree", port.value);
        seen.ports.push_back(std::move(p));
      }
      add(node.type, std::move(seen));
    }
    for (const tree::Node& child : node.children)
      visit(child);
  }

  Skeleton write() {
    Skeleton out;
    Json predicates = Json::array(), conditions = Json::array(), actions = Json::array(),
         nodes = Json::array();
    std::set<std::string> predicate_names;
    for (const std::string& id : order_) {
      const SeenNode& node = seen_.at(id);
      Json entry;
      entry["name"] = id;
      if (node.category == "Condition") {
        std::string predicate = predicate_name(id);
        for (int n = 2; !predicate_names.insert(predicate).second; ++n)
          predicate = fmt::format("{}-{}", predicate_name(id), n);
        predicates.push_back(Json{{"name", predicate},
                                  {"description", fmt::format("What `{}` tests (draft).", id)}});
        entry["description"] = fmt::format("From {}. Draft: tests `({})`.", node.source, predicate);
        if (!node.ports.empty()) entry["ports"] = ports_json(node.ports, true);
        entry["formula"] = fmt::format("({})", predicate);
        entry["draft"] = true;
        conditions.push_back(std::move(entry));
        ++out.conditions;
      } else if (node.category == "Action") {
        entry["description"] = fmt::format(
            "From {}. Draft: needs nothing, changes nothing, always succeeds.", node.source);
        if (!node.ports.empty()) entry["ports"] = ports_json(node.ports, true);
        entry["draft"] = true;
        actions.push_back(std::move(entry));
        if (node.guessed) out.guessed_actions.push_back(id);
        ++out.actions;
      } else {
        const bool control = node.category == "Control";
        entry["description"] =
            fmt::format("From {}. Draft: behaves as {}.", node.source,
                        control ? "a Sequence" : "its child (a RetryUntilSuccessful of 1 attempt)");
        if (!node.ports.empty()) entry["ports"] = ports_json(node.ports, false);
        if (control)
          entry["as"] = "Sequence";
        else
          entry["as"] = Json::array(
              {Json{{"kind", "RetryUntilSuccessful"}, {"ports", Json{{"num_attempts", "1"}}}}});
        entry["draft"] = true;
        nodes.push_back(std::move(entry));
        ++out.nodes;
      }
    }
    Json& d = out.domain;
    d["domain"] = input_.domain_name;
    std::string from;
    for (const std::string& f : input_.model_files)
      from += (from.empty() ? "" : ", ") + f;
    d["description"] = fmt::format(
        "Skeleton written by `btcheck init`{}{}. Every entry is a draft: fill in what each node "
        "needs, changes and tests, then remove its `draft` key (docs/domain-format.md).",
        from.empty() ? "" : " from ", from);
    d["predicates"] = std::move(predicates);
    d["conditions"] = std::move(conditions);
    d["actions"] = std::move(actions);
    if (!nodes.empty()) d["nodes"] = std::move(nodes);
    return out;
  }

  const SkeletonInput& input_;
  std::map<std::string, SeenNode> seen_;
  std::vector<std::string> order_;
};

}  // namespace

Skeleton domain_skeleton(const SkeletonInput& input) {
  return SkeletonWriter(input).run();
}

}  // namespace btcheck::verify
