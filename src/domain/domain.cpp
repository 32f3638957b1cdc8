// The domain model's lookups. The validator is in validate.cpp, the format-dispatching loader
// in load.cpp.

#include <algorithm>
#include <string>
#include <unordered_set>
#include <vector>

#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

const Predicate* Domain::find_predicate(const std::string& name) const {
  for (const auto& p : predicates) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Condition* Domain::find_condition(const std::string& name) const {
  for (const auto& c : conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const Action* Domain::find_action(const std::string& name) const {
  for (const auto& a : actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const Query* Domain::find_query(const std::string& name) const {
  for (const auto& q : queries) {
    if (q.name == name) return &q;
  }
  return nullptr;
}

const CustomNode* Domain::find_node(std::string_view name) const {
  for (const auto& n : nodes) {
    if (n.name == name) return &n;
  }
  return nullptr;
}

const NodePort* CustomNode::find_port(std::string_view port_name) const {
  for (const auto& p : ports) {
    if (p.name == port_name) return &p;
  }
  return nullptr;
}

const TypeDecl* Domain::find_type(const std::string& name) const {
  for (const auto& t : types) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

bool Predicate::trait_holds_for(const std::string& type, const Domain& domain) const {
  for (const auto& t : true_for_types)
    if (domain.is_subtype(type, t)) return true;
  return false;
}

bool Domain::is_subtype(const std::string& type, const std::string& ancestor) const {
  if (type == ancestor || ancestor == "object") return true;
  // A chain longer than the number of types has gone round a cycle (validate reports those);
  // stop there instead of looping.
  std::string current = type;
  for (std::size_t steps = 0; steps <= types.size(); ++steps) {
    const TypeDecl* decl = find_type(current);
    if (decl == nullptr || decl->parent.empty()) return false;
    if (decl->parent == ancestor) return true;
    current = decl->parent;
  }
  return false;
}

std::vector<std::string> Domain::api_names() const {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  auto add = [&](const std::string& name) {
    if (seen.insert(name).second) out.push_back(name);
  };
  for (const auto& c : conditions)
    add(c.name);
  for (const auto& a : actions)
    add(a.name);
  if (predicates_are_conditions) {
    for (const auto& p : predicates)
      add(p.name);
  }
  return out;
}

std::string to_string(const GroundAtom& atom) {
  std::string out = "(" + atom.predicate;
  for (const auto& arg : atom.args)
    out += " " + arg;
  return out + ")";
}

std::string to_string(const ActionCall& call) {
  std::string out = "(" + call.action;
  for (const auto& arg : call.args)
    out += (arg.kind == Term::Kind::variable ? " ?" : " ") + arg.name;
  return out + ")";
}

std::string annotation_help(const std::string& library, std::size_t names) {
  const std::string task = library.empty() ? "the BeSimulator task" : "`" + library + "`";
  return task + " gives only names and descriptions; give " + (names == 1 ? "it" : "them") +
         " a formula or effects in an annotation file (a JSON domain whose \"annotates\" names " +
         task + ", docs/besim-import.md) and pass that file as --domain";
}

}  // namespace btcheck::domain
