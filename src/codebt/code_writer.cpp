// Tree -> Code-BT code (code_writer.hpp; decisions in docs/codebt-tree-to-code.md).
//
// The trees to write are those the main tree reaches through SubTrees, ordered by an iterative
// depth-first search (a 30,000-long SubTree chain must not exhaust the stack), callees first.
// Each is then rendered by a recursion over its nodes, whose depth the tree reader bounds.
#include "btcheck/codebt/code_writer.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/sim/node_kind.hpp"

namespace btcheck::codebt {

std::string python_string_literal(std::string_view value) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char c : value) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '\\':
        out += "\\\\";
        break;
      case '"':
        out += "\\\"";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (u < 0x20 || u == 0x7F) {
          out += "\\x";
          out += kHex[u >> 4];
          out += kHex[u & 0xF];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

namespace {

enum class Shape { sequence, fallback, call };

std::string quoted(const std::string& name) {
  return "`" + name + "`";
}

bool is_identifier(const std::string& name) {
  return !name.empty() && python_identifier(name) == name;
}

bool is_blackboard_reference(const std::string& value) {
  return value.size() >= 2 && value.front() == '{' && value.back() == '}';
}

class CodeWriter {
 public:
  CodeWriter(const tree::TreeDocument& document, const domain::Domain* domain,
             const CodeWriterOptions& options)
      : doc_(document), domain_(domain), options_(options), kinds_(sim::builtin_node_kinds()) {}

  std::string write() {
    const tree::BehaviorTree* main = main_tree();
    if (domain_ != nullptr) {
      for (const ApiFunction& f : api_functions(*domain_))
        taken_.insert(python_identifier(f.name));
    }
    const std::vector<const tree::BehaviorTree*> trees = trees_in_order(*main);
    for (const tree::BehaviorTree* t : trees) {
      const std::string name = python_identifier(t->id);
      if (taken_.count(name) != 0) {
        fail(t->where, "tree ID " + quoted(t->id) + " becomes the function name " + quoted(name) +
                           ", which is already an API or another tree's function");
      }
      taken_.insert(name);
      function_of_.emplace(t->id, name);
    }
    for (const tree::BehaviorTree* t : trees) {
      helper_count_ = 0;
      write_function(function_of_.at(t->id), "Behavior tree " + t->id + ".", t->root,
                     function_of_.at(t->id));
    }
    return out_;
  }

 private:
  [[noreturn]] static void fail(const SourceLocation& where, const std::string& message) {
    throw InputError(where, message);
  }

  const tree::BehaviorTree* main_tree() const {
    if (doc_.trees.empty()) fail(doc_.where, "the document has no <BehaviorTree>");
    const std::string& id = !options_.main_tree.empty() ? options_.main_tree : doc_.main_tree;
    if (id.empty()) return &doc_.trees.back();
    if (const tree::BehaviorTree* t = doc_.find_tree(id)) return t;
    fail(doc_.where,
         "no tree " + quoted(id) + " to write as the main function" + did_you_mean(id, tree_ids()));
  }

  std::vector<std::string> tree_ids() const {
    std::vector<std::string> ids;
    for (const auto& t : doc_.trees)
      ids.push_back(t.id);
    return ids;
  }

  // The SubTree nodes under `node`, in document order (recursion bounded by the tree depth).
  static void collect_subtrees(const tree::Node& node, std::vector<const tree::Node*>& out) {
    if (node.category == tree::CategoryTag::subtree) out.push_back(&node);
    for (const auto& child : node.children)
      collect_subtrees(child, out);
  }

  // Post-order of the trees reachable from `main`: every tree after the trees it calls.
  std::vector<const tree::BehaviorTree*> trees_in_order(const tree::BehaviorTree& main) const {
    struct Frame {
      const tree::BehaviorTree* tree;
      std::vector<const tree::Node*> calls;
      std::size_t next = 0;
    };
    std::vector<const tree::BehaviorTree*> order;
    std::set<const tree::BehaviorTree*> done, open;
    std::vector<Frame> stack;
    const auto push = [&](const tree::BehaviorTree* t) {
      Frame frame{t, {}, 0};
      collect_subtrees(t->root, frame.calls);
      open.insert(t);
      stack.push_back(std::move(frame));
    };
    push(&main);
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.next == top.calls.size()) {
        open.erase(top.tree);
        done.insert(top.tree);
        order.push_back(top.tree);
        stack.pop_back();
        continue;
      }
      const tree::Node& call = *top.calls[top.next++];
      const tree::BehaviorTree* callee = doc_.find_tree(call.subtree_id);
      if (callee == nullptr) {
        fail(call.where, "SubTree " + quoted(call.subtree_id) + " refers to no <BehaviorTree>" +
                             did_you_mean(call.subtree_id, tree_ids()));
      }
      if (open.count(callee) != 0) {
        std::string chain;
        bool on = false;
        for (const Frame& f : stack) {
          on = on || f.tree == callee;
          if (on) chain += f.tree->id + " -> ";
        }
        fail(call.where, "SubTree recursion: " + chain + callee->id +
                             " (a Code-BT function can only call functions defined before it)");
      }
      if (done.count(callee) == 0) push(callee);
    }
    return order;
  }

  // Writes `def name():` for `root`; helpers it needs are written first.
  void write_function(const std::string& name, const std::string& docstring, const tree::Node& root,
                      const std::string& tree_function) {
    std::string body;
    const bool builtin_constant = root.category == tree::CategoryTag::none &&
                                  root.children.empty() &&
                                  (root.type == "AlwaysSuccess" || root.type == "AlwaysFailure");
    if (builtin_constant)
      // A tree that is only AlwaysSuccess / AlwaysFailure: what a function of a lone
      // `return True` / `return False` converts to.
      line(body, 1, root.type == "AlwaysSuccess" ? "return True" : "return False");
    else
      block(root, 1, tree_function, body);
    out_ += out_.empty() ? "" : "\n\n";
    out_ += "def " + name + "():\n";
    out_ += "    \"\"\"" + docstring_text(docstring) + "\"\"\"\n";
    out_ += body;
  }

  static std::string docstring_text(const std::string& text) {
    std::string out;
    for (const char c : text) {
      if (c == '\\' || c == '"') out += '\\';
      if (c == '\n' || c == '\r') {
        out += ' ';
        continue;
      }
      out += c;
    }
    return out;
  }

  static void line(std::string& out, int indent, std::string_view text) {
    out.append(static_cast<std::size_t>(indent) * 4, ' ');
    out += text;
    out += '\n';
  }

  Shape shape(const tree::Node& node) const {
    using tree::CategoryTag;
    if (node.category == CategoryTag::subtree) return Shape::call;
    const bool composite_tag =
        node.category == CategoryTag::none || node.category == CategoryTag::control;
    if (composite_tag && (node.type == "Sequence" || node.type == "Fallback")) {
      if (node.children.empty())
        fail(node.where, quoted(node.type) + " has no children: it needs at least one");
      return node.type == "Sequence" ? Shape::sequence : Shape::fallback;
    }
    const bool leaf_tag = node.category == CategoryTag::action ||
                          node.category == CategoryTag::condition ||
                          node.category == CategoryTag::none;
    const bool is_api = domain_ != nullptr && api_kind(node).has_value();
    if (leaf_tag && node.children.empty() && (is_api || kinds_.find(node.type) == nullptr))
      return Shape::call;
    fail(node.where, "node " + quoted(node.type) +
                         " cannot be written as Code-BT code: only Sequence, Fallback, SubTree, "
                         "conditions and actions can");
  }

  // The node's children with nested composites of its own kind flattened into it (as the code
  // -> tree converter flattens them) and one-child composites replaced by their child.
  std::vector<const tree::Node*> flat_children(const tree::Node& node, Shape kind) const {
    std::vector<const tree::Node*> out;
    for (const auto& child : node.children) {
      const tree::Node* c = collapse(child);
      if (shape(*c) == kind) {
        for (const tree::Node* grandchild : flat_children(*c, kind))
          out.push_back(grandchild);
      } else {
        out.push_back(c);
      }
    }
    return out;
  }

  // A one-child Sequence or Fallback is its child.
  const tree::Node* collapse(const tree::Node& node) const {
    const tree::Node* n = &node;
    while (shape(*n) != Shape::call && n->children.size() == 1)
      n = &n->children.front();
    return n;
  }

  // Statements that return the node's result, at `indent`.
  void block(const tree::Node& node, int indent, const std::string& tree_function,
             std::string& out) {
    const tree::Node* n = collapse(node);
    const Shape kind = shape(*n);
    if (kind == Shape::call) {
      line(out, indent, "if " + call(*n) + ":");
      line(out, indent + 1, "return True");
      line(out, indent, "else:");
      line(out, indent + 1, "return False");
      return;
    }
    const std::vector<const tree::Node*> children = flat_children(*n, kind);
    chain(children, 0, kind, indent, tree_function, out);
  }

  // children[first..] of a Sequence or Fallback, as nested ifs.
  void chain(const std::vector<const tree::Node*>& children, std::size_t first, Shape kind,
             int indent, const std::string& tree_function, std::string& out) {
    if (first + 1 == children.size()) {
      block(*children[first], indent, tree_function, out);
      return;
    }
    if (indent > options_.max_indent) {
      // The rest would nest deeper than Python allows: it becomes a function of its own.
      const std::string helper = extract_rest(children, first, kind, tree_function);
      line(out, indent, "if " + helper + "():");
      line(out, indent + 1, "return True");
      line(out, indent, "else:");
      line(out, indent + 1, "return False");
      return;
    }
    const tree::Node& child = *children[first];
    const std::string test =
        shape(child) == Shape::call ? call(child) : extract(child, tree_function) + "()";
    if (kind == Shape::sequence) {
      line(out, indent, "if " + test + ":");
      chain(children, first + 1, kind, indent + 1, tree_function, out);
      line(out, indent, "else:");
      line(out, indent + 1, "return False");
    } else if (is_action(child)) {
      // `if not action():` would run the rest when the action fails, which the linter warns
      // about (CB017: `not` tests conditions); the symmetric form says the same thing.
      line(out, indent, "if " + test + ":");
      line(out, indent + 1, "return True");
      line(out, indent, "else:");
      chain(children, first + 1, kind, indent + 1, tree_function, out);
    } else {
      line(out, indent, "if not " + test + ":");
      chain(children, first + 1, kind, indent + 1, tree_function, out);
      line(out, indent, "else:");
      line(out, indent + 1, "return True");
    }
  }

  // An action call (by the domain's kind, or without a domain by the node's category).
  bool is_action(const tree::Node& node) const {
    if (node.category == tree::CategoryTag::subtree || shape(node) != Shape::call) return false;
    if (domain_ == nullptr) return node.category == tree::CategoryTag::action;
    return api_kind(node) == ApiKind::action;
  }

  std::string helper_name(const std::string& tree_function) {
    std::string name;
    do {
      name = tree_function + "_" + std::to_string(++helper_count_);
    } while (taken_.count(name) != 0);
    taken_.insert(name);
    return name;
  }

  // A composite child in a non-last position: its own function, called where it stood.
  std::string extract(const tree::Node& node, const std::string& tree_function) {
    const std::string name = helper_name(tree_function);
    write_function(name, "Part of " + tree_function + ": a " + node.type + " used as a step.", node,
                   tree_function);
    return name;
  }

  std::string extract_rest(const std::vector<const tree::Node*>& children, std::size_t first,
                           Shape kind, const std::string& tree_function) {
    const std::string name = helper_name(tree_function);
    std::string body;
    chain(children, first, kind, 1, tree_function, body);
    out_ += out_.empty() ? "" : "\n\n";
    out_ += "def " + name + "():\n";
    out_ += "    \"\"\"Part of " + docstring_text(tree_function) + ": the rest of a long " +
            (kind == Shape::sequence ? "Sequence" : "Fallback") + ".\"\"\"\n";
    out_ += body;
    return name;
  }

  // With a domain: the API's kind for a leaf (nullopt when it is no condition or action).
  std::optional<ApiKind> api_kind(const tree::Node& node) const {
    const bool condition =
        domain_->find_condition(node.type) != nullptr ||
        (domain_->predicates_are_conditions && domain_->find_predicate(node.type) != nullptr);
    const bool action = domain_->find_action(node.type) != nullptr;
    if (node.category == tree::CategoryTag::condition)
      return condition ? std::optional(ApiKind::condition) : std::nullopt;
    if (node.category == tree::CategoryTag::action)
      return action ? std::optional(ApiKind::action) : std::nullopt;
    if (action) return ApiKind::action;
    if (condition) return ApiKind::condition;
    return std::nullopt;
  }

  bool is_condition_name(const std::string& name) const {
    return domain_->find_condition(name) != nullptr ||
           (domain_->predicates_are_conditions && domain_->find_predicate(name) != nullptr);
  }

  const std::vector<domain::Parameter>& api_params(const tree::Node& node, ApiKind kind) const {
    if (kind == ApiKind::action) return domain_->find_action(node.type)->params;
    if (const auto* c = domain_->find_condition(node.type)) return c->params;
    return domain_->find_predicate(node.type)->params;
  }

  void check_port(const tree::Node& node, const tree::Port& port) const {
    const SourceLocation& where = port.where.known() ? port.where : node.where;
    if (!port.name.empty() && port.name[0] == '_') {
      fail(where, "port " + quoted(port.name) + " of " + quoted(node.type) +
                      " cannot be written as Code-BT code (pre/post conditions and remapping "
                      "have no counterpart)");
    }
    if (is_blackboard_reference(port.value)) {
      fail(where, "port " + quoted(port.name) + " of " + quoted(node.type) +
                      " reads the blackboard entry " + quoted(port.value) +
                      "; Code-BT arguments are literals");
    }
  }

  // The call expression for a leaf or SubTree.
  std::string call(const tree::Node& node) const {
    if (node.category == tree::CategoryTag::subtree) {
      if (!node.ports.empty()) {
        const tree::Port& port = node.ports.front();
        fail(port.where.known() ? port.where : node.where,
             "SubTree " + quoted(node.subtree_id) + " has the port " + quoted(port.name) +
                 ": remapping has no counterpart in Code-BT code (a function takes no "
                 "arguments)");
      }
      return function_of_.at(node.subtree_id) + "()";
    }
    for (const auto& port : node.ports)
      check_port(node, port);
    std::string args;
    const auto add = [&](std::string text) {
      if (!args.empty()) args += ", ";
      args += text;
    };
    if (domain_ == nullptr) {
      for (const auto& port : node.ports) {
        if (!is_identifier(port.name)) {
          fail(port.where.known() ? port.where : node.where,
               "port " + quoted(port.name) + " of " + quoted(node.type) +
                   " is not a Python argument name (give a domain to write arguments by "
                   "position)");
        }
        add(port.name + "=" + python_string_literal(port.value));
      }
      return python_identifier(node.type) + "(" + args + ")";
    }
    const std::optional<ApiKind> kind = api_kind(node);
    if (!kind) fail(node.where, unknown_api_message(node));
    const std::vector<domain::Parameter>& params = api_params(node, *kind);
    std::vector<std::string> names;
    for (const auto& p : params)
      names.push_back(p.name);
    for (const auto& port : node.ports) {
      if (std::find(names.begin(), names.end(), port.name) == names.end()) {
        fail(port.where.known() ? port.where : node.where,
             "port " + quoted(port.name) + " is not a parameter of " + quoted(node.type) +
                 did_you_mean(port.name, names));
      }
    }
    for (const auto& p : params) {
      const tree::Port* port = node.find_port(p.name);
      if (port == nullptr) {
        fail(node.where, quoted(node.type) + " has no port " + quoted(p.name) +
                             ", its parameter of type " + quoted(p.type));
      }
      add(python_string_literal(port->value));
    }
    return python_identifier(node.type) + "(" + args + ")";
  }

  std::string unknown_api_message(const tree::Node& node) const {
    const bool is_action = domain_->find_action(node.type) != nullptr;
    if (node.category == tree::CategoryTag::condition && is_action) {
      return quoted(node.type) + " is an action of domain " + quoted(domain_->name) +
             ", but the tree has it as a <Condition>";
    }
    if (node.category == tree::CategoryTag::action && is_condition_name(node.type)) {
      return quoted(node.type) + " is a condition of domain " + quoted(domain_->name) +
             ", but the tree has it as an <Action>";
    }
    const char* as = node.category == tree::CategoryTag::condition ? "a condition"
                     : node.category == tree::CategoryTag::action  ? "an action"
                                                                   : "a condition or action";
    return quoted(node.type) + " is not " + as + " of domain " + quoted(domain_->name) +
           did_you_mean(node.type, domain_->api_names());
  }

  const tree::TreeDocument& doc_;
  const domain::Domain* domain_;
  const CodeWriterOptions& options_;
  const sim::NodeKindRegistry& kinds_;  // a leaf that is a built-in kind is not an API call
  std::set<std::string> taken_;         // function names and the APIs' Python names
  std::map<std::string, std::string> function_of_;  // tree ID -> function name
  int helper_count_ = 0;
  std::string out_;
};

}  // namespace

std::string write_code(const tree::TreeDocument& document, const domain::Domain* domain,
                       const CodeWriterOptions& options) {
  return CodeWriter(document, domain, options).write();
}

}  // namespace btcheck::codebt
