// BT018: a blackboard entry read before anything writes it, over the main tree's tick order.
//
// The first tick visits nodes in pre-order (children left to right, a decorator before its
// child), and so does every later pass up to a RUNNING node; so a read whose key is written only
// by nodes after it in pre-order finds no value the first time it runs, on every path. A key no
// node writes at all is taken to come from the application (Nav2's {goal}) and not reported;
// nor is a key the task's blackboard sets. Nodes whose port directions are unknown (custom
// nodes without a model, SubTrees) are counted as writing every {key} they name, never as
// reading: the check reports only what it knows. A SubTree with _autoremap may write anything,
// so nothing after it is reported.
#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "btcheck/tree/tree.hpp"
#include "verify/lint_context.hpp"

namespace btcheck::verify::detail {
namespace {

struct Access {
  std::string key;
  bool write = false;
  const tree::Node* node = nullptr;
  const tree::Port* port = nullptr;
};

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// The entries a BT.CPP script assigns: "key := value" and "key = value" statements.
std::vector<std::string> script_assignments(std::string_view code) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= code.size()) {
    std::size_t end = code.find(';', start);
    if (end == std::string_view::npos) end = code.size();
    const std::string_view statement = code.substr(start, end - start);
    const std::size_t eq = statement.find('=');
    if (eq != std::string_view::npos && eq + 1 < statement.size() && statement[eq + 1] != '=' &&
        (eq == 0 || (statement[eq - 1] != '!' && statement[eq - 1] != '<' &&
                     statement[eq - 1] != '>' && statement[eq - 1] != '='))) {
      std::string name = trimmed(statement.substr(0, eq));
      if (!name.empty() && name.back() == ':') name = trimmed(name.substr(0, name.size() - 1));
      if (!name.empty()) out.push_back(name);
    }
    start = end + 1;
  }
  return out;
}

class Flow {
 public:
  explicit Flow(const TreeLintContext& c) : c_(c) {}

  // Appends the node's accesses in tick order; false once anything may have been written.
  bool collect(const tree::Node& node) {
    if (!node_accesses(node)) return false;
    for (const tree::Node& child : node.children)
      if (!collect(child)) return false;
    return true;
  }

  std::vector<Access> accesses;

 private:
  void add(const tree::Node& node, const tree::Port& port, std::string key, bool write) {
    accesses.push_back({std::move(key), write, &node, &port});
  }

  bool node_accesses(const tree::Node& node) {
    if (node.category == tree::CategoryTag::subtree) {
      for (const tree::Port& port : node.ports) {
        if (port.name == "_autoremap" && tree::parse_btcpp_bool(port.value) == true) return false;
        std::string key = blackboard_key_of(port.value);
        if (key == "=") key = port.name;
        if (!key.empty()) add(node, port, key, true);
      }
      return true;
    }
    const ResolvedNode r = c_.resolve(node);
    for (const tree::Port& port : node.ports) {
      const std::string key = blackboard_key_of(port.value);
      if (r.builtin) {
        const sim::PortSpec* spec = r.builtin->find_port(port.name);
        if (!spec) continue;
        if (node.type == "SetBlackboard" && port.name == "output_key") {
          if (key.empty()) add(node, port, port.value, true);  // the literal is the key's name
          continue;
        }
        if (node.type == "Script" && port.name == "code") {
          for (std::string& assigned : script_assignments(port.value))
            add(node, port, std::move(assigned), true);
          continue;
        }
        if (!key.empty() && spec->type != sim::PortType::key) add(node, port, key, spec->writes());
      } else if (r.model) {
        const tree::PortModel* spec = nullptr;
        for (const tree::PortModel& p : r.model->ports)
          if (p.name == port.name) spec = &p;
        if (!spec) continue;
        if (!key.empty()) {
          add(node, port, key, spec->direction != "input");
        } else if (c_.v3() && spec->direction != "input" && !port.value.empty()) {
          add(node, port, port.value, true);  // format 3: a literal output names the entry
        }
      } else if (!key.empty()) {
        add(node, port, key, true);  // direction unknown (domain APIs read their arguments,
                                     // but the simulator checks those)
      }
    }
    return true;
  }

  const TreeLintContext& c_;
};

// `{@key}` is the root blackboard's `key` (BT.CPP 4): declared when `key` is.
bool is_declared(const std::set<std::string>& declared, const std::string& key) {
  return declared.count(key) != 0 || (key.starts_with('@') && declared.count(key.substr(1)) != 0);
}

// BT038: an entry read that no node writes and the application is not known to set. With
// entries declared (--blackboard, the task) the application's are known, so it is an error;
// without, the application may set any entry, so only a likely typo (a did-you-mean over the
// entries written) is reported, as a warning.
void report_never_written(TreeLintContext& context, const Access& a,
                          const std::set<std::string>& declared,
                          const std::set<std::string>& written_anywhere) {
  std::vector<std::string> known(declared.begin(), declared.end());
  known.insert(known.end(), written_anywhere.begin(), written_anywhere.end());
  for (std::string& name : known)
    name = "{" + name + "}";
  // The node models' known entries: the ones their ports default to (`default="{goal}"`).
  for (const auto* models : {&context.options().models, &context.document().models})
    for (const tree::NodeModel& model : *models)
      for (const tree::PortModel& port : model.ports)
        if (!blackboard_key_of(port.default_value).empty()) known.push_back(port.default_value);
  // Without declared entries only a one-off typo of an entry written is worth a finding.
  const std::optional<std::string> typo = one_off_name("{" + a.key + "}", known);
  if (declared.empty() && !typo) return;
  const std::string hint =
      typo ? "; did you mean " + ticked(*typo) + "?" : did_you_mean("{" + a.key + "}", known);
  const SourceLocation where = a.port->where.known() ? a.port->where : a.node->where;
  context.add(rules::never_written, declared.empty() ? Severity::warning : Severity::error, where,
              fmt::format("{} reads the blackboard entry {}, which nothing writes: no node of the "
                          "tree, and {}{}",
                          ticked(a.node->type), ticked("{" + a.key + "}"),
                          declared.empty() ? "no entry is declared as set by the application"
                                           : "it is not among the entries the application sets",
                          hint),
              declared.empty()
                  ? "correct the name, or declare the entries the application sets (--blackboard)"
                  : "correct the name, or add it to the entries the application sets "
                    "(--blackboard, `blackboard` in btcheck.toml, the task's blackboard)");
}

// Where an entry is created untyped when BehaviorTree.CPP 4.10 loads the tree: a `{key}` port
// of type AnyTypeAllowed (SetBlackboard's `value`; a node model's port of type
// `BT::AnyTypeAllowed`, as BT.CPP exports `InputPort("x")`; a model port without `type` says
// nothing). createNodeFromXML makes the entry with that port's TypeInfo, which has no
// converter.
struct UntypedEntry {
  const tree::Node* node = nullptr;
  const tree::Port* port = nullptr;
};

void collect_untyped(const TreeLintContext& c, const tree::Node& node,
                     std::map<std::string, UntypedEntry>& out) {
  if (node.category != tree::CategoryTag::subtree) {
    const ResolvedNode r = c.resolve(node);
    for (const tree::Port& port : node.ports) {
      const std::string key = blackboard_key_of(port.value);
      if (key.empty() || key == "=") continue;
      bool untyped = false;
      if (r.builtin) {
        untyped = node.type == "SetBlackboard" && port.name == "value";
      } else if (r.model) {
        for (const tree::PortModel& p : r.model->ports)
          if (p.name == port.name)
            untyped = p.type == "BT::AnyTypeAllowed" || p.type == "AnyTypeAllowed";
      }
      if (untyped) out.emplace(key, UntypedEntry{&node, &port});
    }
  }
  for (const tree::Node& child : node.children)
    collect_untyped(c, child, out);
}

// BT040: SetBlackboard writing a literal into an entry created untyped stores nothing in 4.10
// (TypeInfo::parseString has no converter) and still returns SUCCESS; the next literal write to
// it throws.
void check_untyped_literal_writes(TreeLintContext& c, const tree::Node& root,
                                  const std::set<std::string>& declared) {
  std::map<std::string, UntypedEntry> untyped;
  collect_untyped(c, root, untyped);
  // An entry the application sets (the task's blackboard, --blackboard) has its value's type.
  for (const std::string& key : declared)
    untyped.erase(key);
  if (untyped.empty()) return;
  auto visit = [&](const auto& self, const tree::Node& node) -> void {
    if (node.type == "SetBlackboard" && node.category != tree::CategoryTag::subtree) {
      const tree::Port* key = node.find_port("output_key");
      const tree::Port* value = node.find_port("value");
      if (key && value && blackboard_key_of(key->value).empty() &&
          blackboard_key_of(value->value).empty())
        if (const auto it = untyped.find(key->value); it != untyped.end())
          c.add(rules::literal_into_untyped_entry, value->where.known() ? value->where : node.where,
                fmt::format("BehaviorTree.CPP 4.10 stores nothing here: the entry {} is created "
                            "untyped when the tree loads (port {} of {}, line {}), and a literal "
                            "cannot be converted to it; SetBlackboard still returns SUCCESS, and "
                            "the next literal write to the entry throws",
                            ticked("{" + key->value + "}"), ticked(it->second.port->name),
                            ticked(it->second.node->type), it->second.node->where.line),
                "give that port a type (in the node's registration and its model), or write "
                "the entry from a typed port");
    }
    for (const tree::Node& child : node.children)
      self(self, child);
  };
  visit(visit, root);
}

}  // namespace

void check_blackboard_flow(TreeLintContext& context) {
  const tree::TreeDocument& doc = context.document();
  const tree::BehaviorTree* main = doc.main_tree.empty() ? nullptr : doc.find_tree(doc.main_tree);
  if (!main) return;
  Flow flow(context);
  flow.collect(main->root);
  std::set<std::string> written_anywhere;
  for (const Access& a : flow.accesses)
    if (a.write) written_anywhere.insert(a.key);
  // What the application sets before the first tick: --blackboard and the task's blackboard.
  std::set<std::string> declared(context.options().blackboard.begin(),
                                 context.options().blackboard.end());
  declared.insert(doc.blackboard_entries.begin(), doc.blackboard_entries.end());
  if (const domain::Task* task = context.options().task)
    for (const auto& [key, value] : task->blackboard)
      declared.insert(key);
  check_untyped_literal_writes(context, main->root, declared);
  std::set<std::string> written = declared, reported;
  for (const Access& a : flow.accesses) {
    if (a.write) {
      written.insert(a.key);
      continue;
    }
    if (written.count(a.key) != 0 || is_declared(declared, a.key)) continue;
    if (written_anywhere.count(a.key) == 0) {
      if (reported.insert(a.key).second)
        report_never_written(context, a, declared, written_anywhere);
      continue;
    }
    // A node that reads and writes the same entry updates it in place (Nav2's RemovePassedGoals
    // on {goals}): the entry comes from outside the tree.
    const bool updates_in_place =
        std::any_of(flow.accesses.begin(), flow.accesses.end(),
                    [&](const Access& w) { return w.write && w.node == a.node && w.key == a.key; });
    if (updates_in_place) continue;
    if (!reported.insert(a.key).second) continue;
    const tree::Node* writer = nullptr;
    for (const Access& w : flow.accesses)
      if (w.write && w.key == a.key) {
        writer = w.node;
        break;
      }
    context.add(rules::read_before_write, a.port->where.known() ? a.port->where : a.node->where,
                fmt::format("{} reads the blackboard entry {} before anything writes it (the "
                            "first writer, {}, runs later, at line {})",
                            ticked(a.node->type), ticked("{" + a.key + "}"), ticked(writer->type),
                            writer->where.line),
                "write the entry first, or move the reader after the writer");
  }
}

}  // namespace btcheck::verify::detail
