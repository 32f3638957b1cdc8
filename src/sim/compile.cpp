#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <variant>

#include <fmt/format.h>

#include "btcheck/domain/domain.hpp"
#include "btcheck/sim/compiled_tree.hpp"

namespace btcheck::sim {

int64_t ConfigureContext::integer_port(const std::string& name) {
  const std::string* text = port(name);
  if (!text) fail(node().where, fmt::format("`{}` needs port `{}`", kind().name, name));
  if (const std::string key = blackboard_key(*text); !key.empty())
    fail(port_location(name),
         fmt::format("port `{}` of `{}` reads the blackboard entry `{}`: BehaviorTree.CPP reads "
                     "it when the node starts, but the simulator fixes `{}` when it compiles the "
                     "tree and cannot take it from the blackboard; write the number, e.g. "
                     "{}=\"3\"",
                     name, kind().name, key, name, name));
  int64_t value = 0;
  const char* begin = text->data();
  const char* end = begin + text->size();
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end)
    fail(port_location(name),
         fmt::format("port `{}` of `{}` must be an integer, got `{}`", name, kind().name, *text));
  return value;
}

bool ConfigureContext::boolean_port(const std::string& name) {
  const std::string* text = port(name);
  if (!text) fail(node().where, fmt::format("`{}` needs port `{}`", kind().name, name));
  const std::optional<bool> value = tree::parse_btcpp_bool(*text);
  if (!value)
    fail(port_location(name), fmt::format("port `{}` of `{}` must be true or false, got `{}`", name,
                                          kind().name, *text));
  return *value;
}

Status ConfigureContext::status_port(const std::string& name) {
  const std::string* text = port(name);
  if (!text) fail(node().where, fmt::format("`{}` needs port `{}`", kind().name, name));
  for (const Status s : {Status::success, Status::failure, Status::running, Status::skipped})
    if (*text == to_string(s)) return s;
  fail(port_location(name), fmt::format("port `{}` of `{}` must be SUCCESS, FAILURE, RUNNING or "
                                        "SKIPPED, got `{}`",
                                        name, kind().name, *text));
  return Status::failure;  // not reached: fail() throws
}

int32_t ConfigureContext::ticks_of_ms(int64_t ms) const {
  const int64_t period = std::max(1, tick_period_ms());
  const int64_t ticks = (ms + period - 1) / period;
  return static_cast<int32_t>(std::min<int64_t>(ticks, 1 << 30));
}

int32_t ConfigureContext::duration_port_ticks(const std::string& name) {
  const int64_t ms = integer_port(name);
  if (ms < 0) fail(port_location(name), fmt::format("`{}` must not be negative", name));
  return ms == 0 ? 0 : ticks_of_ms(ms);
}

std::string ConfigureContext::blackboard_key(const std::string& text) {
  if (text.size() >= 2 && text.front() == '{' && text.back() == '}') {
    std::string key = text.substr(1, text.size() - 2);
    return key;
  }
  return {};
}

namespace {

using domain::Domain;

// A blackboard scope: the main tree's, or one per SubTree instance.
struct Scope {
  std::string name;
  Scope* parent = nullptr;
  bool autoremap = false;
  std::unordered_map<std::string, int32_t> slots;
};

// Ports every node may carry that the simulator ignores.
bool ignored_port(const std::string& name) {
  return name == "_description" || name == "_uid" || name == "_fullpath";
}

// The pre/post-condition attributes, in the order of ScriptedSlots (script_nodes.cpp).
constexpr const char* kScriptingAttributes[] = {"_failureIf", "_successIf", "_skipIf",   "_while",
                                                "_onSuccess", "_onFailure", "_onHalted", "_post"};

bool scripting_attribute(const std::string& name) {
  if (name.size() < 5 || name[0] != '_') return false;  // most ports: no comparison at all
  for (const char* a : kScriptingAttributes)
    if (name == a) return true;
  return false;
}

bool has_scripting_attribute(const tree::Node& node) {
  for (const auto& port : node.ports)
    if (scripting_attribute(port.name)) return true;
  return false;
}

// Another attribute starting with `_` (BT.CPP refuses it at load time, like any unknown port).
void refuse_reserved_attribute(const tree::Node& node, const std::string& type,
                               const tree::Port& port) {
  if (port.name.empty() || port.name[0] != '_') return;
  throw InputError(port.where.known() ? port.where : node.where,
                   fmt::format("`{}`: `{}` is not an attribute of BehaviorTree.CPP (its "
                               "pre/post-condition attributes are {})",
                               type, port.name, fmt::join(kScriptingAttributes, ", ")));
}

// A task's JSON number as the application would set it: an int64 when the text is an
// integer, else a double.
ScriptValue number_value(const std::string& text) {
  int64_t i = 0;
  const char* end = text.data() + text.size();
  if (auto [ptr, ec] = std::from_chars(text.data(), end, i); ec == std::errc() && ptr == end)
    return ScriptValue::of_integer(i);
  return ScriptValue::of_real(std::strtod(text.c_str(), nullptr));
}

class Compiler {
 public:
  Compiler(const tree::TreeDocument& document, GroundProblem& problem,
           const NodeKindRegistry& registry, const CompileOptions& options)
      : document_(document), problem_(problem), registry_(registry), options_(options) {
    out_.problem = &problem;
    out_.values = std::make_shared<ValueTable>(&problem);
    out_.tick_period_ms = options.tick_period_ms;
    out_.replan = options.replan;
  }

  CompiledTree run() {
    const tree::BehaviorTree* main = main_tree();
    refuse_oversized_expansion(*main);
    Scope root_scope{main->id, nullptr, false, {}};
    scopes_.push_back(&root_scope);
    const domain::Task& task = problem_.task();
    for (const auto& [key, value] : task.blackboard) {
      const int32_t slot = slot_in(root_scope, key);
      out_.blackboard_init[slot] = task.blackboard_numbers.count(key)
                                       ? out_.values->intern(number_value(value), &value)
                                       : intern_value(value);
    }
    tree_stack_.push_back(main->id);
    out_.root =
        compile_node(main->root, -1, main->id + "/" + main->root.type, main->id, root_scope, 1);
    refuse_unannotated();
    out_.entry_watchers.resize(out_.blackboard_names.size());
    return std::move(out_);
  }

  // Blackboard lookup as BT.CPP does it: `@key` is the root blackboard's entry; otherwise the
  // scope's own entry or alias, else (with _autoremap, for keys not starting with `_`) the
  // parent's entry of the same name, else a new entry of this scope.
  int32_t slot_in(Scope& scope, const std::string& key, bool declared = true) {
    if (!key.empty() && key[0] == '@') return slot_in(*scopes_.front(), key.substr(1), declared);
    auto it = scope.slots.find(key);
    if (it != scope.slots.end()) {
      if (declared) out_.blackboard_declared[it->second] = 1;
      return it->second;
    }
    int32_t slot;
    if (scope.autoremap && scope.parent && !(!key.empty() && key[0] == '_')) {
      slot = slot_in(*scope.parent, key, declared);
    } else {
      slot = new_slot(scope.name + ":" + key, -1);
      out_.blackboard_declared[slot] = declared ? 1 : 0;
    }
    scope.slots.emplace(key, slot);
    return slot;
  }

  int32_t new_slot(std::string name, int32_t init) {
    const auto slot = static_cast<int32_t>(out_.blackboard_names.size());
    out_.blackboard_names.push_back(std::move(name));
    out_.blackboard_init.push_back(init);
    out_.blackboard_declared.push_back(1);
    return slot;
  }

  int32_t intern_value(const std::string& literal) { return out_.values->intern_text(literal); }

 private:
  const tree::BehaviorTree* main_tree() {
    std::vector<std::string> ids;
    for (const auto& t : document_.trees)
      ids.push_back(t.id);
    if (document_.trees.empty()) throw InputError(document_.where, "the file has no BehaviorTree");
    if (document_.main_tree.empty()) {
      if (document_.trees.size() == 1) return &document_.trees.front();
      throw InputError(
          document_.where,
          fmt::format("no main tree: set main_tree_to_execute to one of {}", fmt::join(ids, ", ")));
    }
    const tree::BehaviorTree* main = document_.find_tree(document_.main_tree);
    if (!main)
      throw InputError(document_.where,
                       fmt::format("main_tree_to_execute names `{}`, which is not a tree{}",
                                   document_.main_tree, did_you_mean(document_.main_tree, ids)));
    return main;
  }

  // Counted before anything is built (the same count lint's BT032 makes), so that a SubTree
  // chain whose expansion is exponential is refused at once, not after a million nodes.
  void refuse_oversized_expansion(const tree::BehaviorTree& main) const {
    const tree::ExpandedSize size = tree::expanded_size(document_, main);
    const auto count = [](std::uint64_t n) {
      return n >= tree::ExpandedSize::kSaturated ? std::string("over 2^62") : std::to_string(n);
    };
    if (size.nodes > options_.max_nodes)
      throw InputError(main.where, fmt::format("the tree has more than {} nodes once its "
                                               "SubTrees are expanded ({})",
                                               options_.max_nodes, count(size.nodes)));
    if (size.depth > static_cast<std::uint64_t>(options_.max_depth))
      throw InputError(main.where, fmt::format("the tree is deeper than {} levels once its "
                                               "SubTrees are expanded ({})",
                                               options_.max_depth, count(size.depth)));
  }

  int32_t new_node(const NodeKind* kind, int32_t parent, NodeInfo info) {
    if (out_.nodes.size() >= options_.max_nodes)
      throw InputError(info.where, fmt::format("the tree has more than {} nodes once its "
                                               "SubTrees are expanded",
                                               options_.max_nodes));
    const int32_t index = static_cast<int32_t>(out_.nodes.size());
    CompiledNode node;
    node.kind = kind;
    node.parent = parent;
    out_.nodes.push_back(node);
    out_.info.push_back(std::move(info));
    return index;
  }

  void finish_children(int32_t index, const std::vector<int32_t>& children) {
    out_.nodes[index].children_begin = static_cast<int32_t>(out_.child_nodes.size());
    out_.nodes[index].child_count = static_cast<int32_t>(children.size());
    out_.child_nodes.insert(out_.child_nodes.end(), children.begin(), children.end());
  }

  std::vector<std::string> candidate_types() const {
    std::vector<std::string> names = registry_.names();
    for (const auto& n : problem_.domain().api_names())
      names.push_back(n);
    names.push_back("SubTree");
    return names;
  }

  int32_t compile_node(const tree::Node& node, int32_t parent, const std::string& path,
                       const std::string& tree_id, Scope& scope, int depth) {
    if (depth > options_.max_depth)
      throw InputError(node.where, fmt::format("the tree is deeper than {} levels once its "
                                               "SubTrees are expanded",
                                               options_.max_depth));
    // The engine's stack also holds the @scripted decorators above the node.
    out_.max_depth = std::max(out_.max_depth, depth + wrappers_above_);
    if (has_scripting_attribute(node) && !wrapping_)
      return compile_scripted(node, parent, path, tree_id, scope, depth);
    wrapping_ = false;
    if (node.type == "SubTree" || node.category == tree::CategoryTag::subtree)
      return compile_subtree(node, parent, path, tree_id, scope, depth);
    if (const domain::CustomNode* custom = problem_.domain().find_node(node.type))
      return compile_node(expand_custom_node(node, *custom), parent, path, tree_id, scope, depth);

    NodeInfo info;
    info.type = node.type;
    info.label = node.name.empty() ? node.type : node.name;
    info.path = path;
    info.tree_id = tree_id;
    info.where = node.where;
    info.code_where = node.code_where;

    // `@` kinds are the compiler's own: the domain leaves (bound below) and the controls a
    // caller builds into a tree (`@plan_variants`), which no XML element can name.
    if (const NodeKind* kind = registry_.find_simulated(node.type);
        kind && (node.type[0] != '@' || kind->category == NodeCategory::control)) {
      check_child_count(node, *kind);
      const int32_t index = new_node(kind, parent, info);
      configure(node, *kind, index, scope);
      std::vector<int32_t> children;
      for (std::size_t i = 0; i < node.children.size(); ++i) {
        const tree::Node& c = node.children[i];
        children.push_back(compile_node(c, index, fmt::format("{}/{}[{}]", path, c.type, i),
                                        tree_id, scope, depth + 1));
      }
      finish_children(index, children);
      return index;
    }
    return compile_api_call(node, parent, std::move(info), scope);
  }

  // The built-in kinds a domain's node stands for (domain::CustomNode), as nodes of their own:
  // the first stage in the node's place, each next one its only child, the last with the
  // node's children. Every stage keeps the node's location and is labelled by its name; the
  // node's pre/post attributes (`_skipIf`, ...) go to the first stage.
  const tree::Node& expand_custom_node(const tree::Node& node, const domain::CustomNode& custom) {
    for (const auto& port : node.ports) {
      if (port.name.starts_with('_') || custom.find_port(port.name)) continue;
      std::vector<std::string> names;
      for (const auto& p : custom.ports)
        names.push_back(p.name);
      throw InputError(port.where.known() ? port.where : node.where,
                       fmt::format("`{}` has no port `{}`{}", custom.name, port.name,
                                   did_you_mean(port.name, names)),
                       fmt::format("`{}` is declared at {}", custom.name, to_string(custom.where)));
    }
    const auto value_of = [&](const std::string& value) -> std::optional<std::string> {
      if (value.size() < 2 || value[0] != '$') return value;
      const std::string own = value.substr(1);
      if (const tree::Port* p = node.find_port(own)) return p->value;
      if (const domain::NodePort* p = custom.find_port(own); p && p->has_default)
        return p->default_value;
      return std::nullopt;  // the stage's own default applies
    };
    tree::Node inner;
    for (std::size_t i = custom.stages.size(); i-- > 0;) {
      const domain::NodeStage& stage = custom.stages[i];
      tree::Node stage_node;
      stage_node.tag = stage_node.type = stage.kind;
      const std::string& shown = node.name.empty() ? custom.name : node.name;
      stage_node.name = i == 0 ? shown : fmt::format("{} ({})", shown, stage.kind);
      stage_node.where = node.where;
      stage_node.code_where = node.code_where;
      for (const auto& [port, value] : stage.ports)
        if (auto v = value_of(value)) stage_node.ports.push_back({port, *v, node.where});
      if (i + 1 == custom.stages.size())
        stage_node.children = node.children;
      else
        stage_node.children.push_back(std::move(inner));
      if (i == 0)
        for (const auto& port : node.ports)
          if (port.name.starts_with('_')) stage_node.ports.push_back(port);
      inner = std::move(stage_node);
    }
    expanded_.push_back(std::move(inner));
    return expanded_.back();
  }

  // A node with pre/post-condition attributes is compiled as the hidden decorator
  // `@scripted` (script_nodes.cpp) whose child is the node itself: the decorator does what
  // TreeNode::executeTick does around tick() (docs/bt-semantics.md 1.1-1.3).
  int32_t compile_scripted(const tree::Node& node, int32_t parent, const std::string& path,
                           const std::string& tree_id, Scope& scope, int depth) {
    const NodeKind* kind = registry_.find_simulated("@scripted");
    NodeInfo info;
    info.type = "@scripted";
    info.label =
        fmt::format("pre/post-conditions of {}", node.name.empty() ? node.type : node.name);
    info.path = path;
    info.tree_id = tree_id;
    info.where = node.where;
    info.code_where = node.code_where;
    const int32_t index = new_node(kind, parent, info);
    std::vector<int32_t> params;
    for (const char* name : kScriptingAttributes) {
      const tree::Port* port = node.find_port(name);
      params.push_back(port ? compile_script(port->value,
                                             port->where.known() ? port->where : node.where,
                                             fmt::format("`{}` of `{}`", name, node.type), scope)
                            : -1);
    }
    out_.nodes[index].params_begin = static_cast<int32_t>(out_.params.size());
    out_.nodes[index].param_count = static_cast<int32_t>(params.size());
    out_.params.insert(out_.params.end(), params.begin(), params.end());
    // The node keeps its depth (the limit counts the file's levels, as lint's BT032 does).
    wrapping_ = true;
    ++wrappers_above_;
    const int32_t child = compile_node(node, index, path, tree_id, scope, depth);
    --wrappers_above_;
    finish_children(index, {child});
    return index;
  }

 public:
  // Parses a script and binds its names to blackboard slots of `scope`; a syntax error is an
  // InputError at `where` (BT.CPP refuses the tree when it loads it).
  int32_t compile_script(const std::string& text, const SourceLocation& where,
                         const std::string& what, Scope& scope) {
    auto parsed = Script::parse(text);
    if (auto* error = std::get_if<ScriptSyntaxError>(&parsed))
      throw InputError(
          where, fmt::format("{}: the script `{}` does not parse: {}", what, text, error->message));
    CompiledScript compiled;
    compiled.program = std::move(std::get<Script>(parsed));
    compiled.text = text;
    for (const std::string& name : compiled.program.names())
      compiled.slots.push_back(slot_in(scope, name, false));
    out_.scripts.push_back(std::move(compiled));
    return static_cast<int32_t>(out_.scripts.size() - 1);
  }

 private:
  void check_child_count(const tree::Node& node, const NodeKind& kind) {
    const int n = static_cast<int>(node.children.size());
    if (is_leaf(kind.category) && n > 0)
      throw InputError(node.where,
                       fmt::format("`{}` is a leaf and takes no children, has {}", kind.name, n));
    if (kind.category == NodeCategory::decorator && n != 1)
      throw InputError(node.where, fmt::format("`{}` is a decorator and needs exactly 1 child, "
                                               "has {}",
                                               kind.name, n));
    if (n < kind.min_children)
      throw InputError(node.where,
                       fmt::format("`{}` needs at least {} child{}, has {}", kind.name,
                                   kind.min_children, kind.min_children == 1 ? "" : "ren", n));
    if (kind.max_children >= 0 && n > kind.max_children)
      throw InputError(node.where,
                       fmt::format("`{}` takes at most {} child{}, has {}", kind.name,
                                   kind.max_children, kind.max_children == 1 ? "" : "ren", n));
  }

  class Configurator final : public ConfigureContext {
   public:
    Configurator(Compiler& c, const tree::Node& node, const NodeKind& kind, int32_t index,
                 Scope& scope, BoundCall call = {})
        : c_(c), node_(node), kind_(kind), index_(index), scope_(scope), call_(call) {}
    const tree::Node& node() const override { return node_; }
    const NodeKind& kind() const override { return kind_; }
    int child_count() const override { return static_cast<int>(node_.children.size()); }
    const std::string* port(const std::string& name) const override {
      if (const tree::Port* p = node_.find_port(name)) return &p->value;
      for (const auto& spec : kind_.ports)
        if (spec.name == name && !spec.required && !spec.default_value.empty())
          return &spec.default_value;
      return nullptr;
    }
    SourceLocation port_location(const std::string& name) const override {
      if (const tree::Port* p = node_.find_port(name); p && p->where.known()) return p->where;
      return node_.where;
    }
    int tick_period_ms() const override { return c_.options_.tick_period_ms; }
    const CompileOptions& options() const override { return c_.options_; }
    const GroundProblem& problem() const override { return c_.problem_; }
    BoundCall bound_call() const override { return call_; }
    int32_t blackboard_slot(const std::string& key, bool declared) override {
      return c_.slot_in(scope_, key, declared);
    }
    int32_t value_id(const std::string& literal) override { return c_.intern_value(literal); }
    int32_t typed_value_id(const ScriptValue& value) override {
      return c_.out_.values->intern(value);
    }
    int32_t script(const std::string& port_name) override {
      const std::string* text = port(port_name);
      if (!text) fail(node_.where, fmt::format("`{}` needs port `{}`", kind_.name, port_name));
      if (!blackboard_key(*text).empty())
        fail(port_location(port_name),
             fmt::format("port `{}` of `{}` takes the script from the blackboard entry `{}`, "
                         "which the simulator does not support; write the script itself",
                         port_name, kind_.name, blackboard_key(*text)));
      return c_.compile_script(*text, port_location(port_name),
                               fmt::format("port `{}` of `{}`", port_name, kind_.name), scope_);
    }
    void set_params(std::vector<int32_t> params) override {
      CompiledNode& n = c_.out_.nodes[index_];
      n.params_begin = static_cast<int32_t>(c_.out_.params.size());
      n.param_count = static_cast<int32_t>(params.size());
      c_.out_.params.insert(c_.out_.params.end(), params.begin(), params.end());
    }
    void declare_slots(int32_t count, std::vector<int32_t> timers) override {
      CompiledNode& n = c_.out_.nodes[index_];
      n.slots_begin = c_.out_.slot_count;
      n.slot_count = count;
      for (int32_t t : timers)
        c_.out_.timer_slots.push_back(n.slots_begin + t);
      c_.out_.slot_count += count;
    }
    void watch_entry(int32_t entry, int32_t own_slot) override {
      auto& watchers = c_.out_.entry_watchers;
      if (watchers.size() <= static_cast<std::size_t>(entry))
        watchers.resize(static_cast<std::size_t>(entry) + 1);
      watchers[static_cast<std::size_t>(entry)].push_back(c_.out_.nodes[index_].slots_begin +
                                                          own_slot);
    }
    bool entry_initially_set(int32_t entry) const override {
      return c_.out_.blackboard_init[static_cast<std::size_t>(entry)] >= 0;
    }
    void set_immediate(const ImmediateLeaf& leaf) override {
      CompiledNode& n = c_.out_.nodes[index_];
      if (!is_leaf(kind_.category) || !node_.children.empty())
        throw std::logic_error("ConfigureContext::set_immediate: " + kind_.name + " is no leaf");
      n.immediate = true;
      n.test = leaf;
      // The engine tests one literal, or nothing, without evaluating a formula.
      const auto& f = c_.problem_.formula_nodes();
      ImmediateLeaf& t = n.test;
      if (t.atom >= 0 || t.formula == kNoFormula) return;
      if (f[t.formula].op == FormulaNode::Op::truth) {
        t.formula = kNoFormula;
      } else if (f[t.formula].op == FormulaNode::Op::atom) {
        t.atom = f[t.formula].arg;
      } else if (f[t.formula].op == FormulaNode::Op::negation &&
                 f[t.formula + 1].op == FormulaNode::Op::atom) {
        t.atom = f[t.formula + 1].arg;
        t.negated = !t.negated;
      }
    }
    [[noreturn]] void fail(const SourceLocation& where, const std::string& message) override {
      throw InputError(where, message);
    }

   private:
    Compiler& c_;
    const tree::Node& node_;
    const NodeKind& kind_;
    int32_t index_;
    Scope& scope_;
    BoundCall call_;
  };

  void configure(const tree::Node& node, const NodeKind& kind, int32_t index, Scope& scope) {
    std::vector<std::string> port_names;
    for (const auto& spec : kind.ports)
      port_names.push_back(spec.name);
    for (const auto& port : node.ports) {
      if (ignored_port(port.name) || scripting_attribute(port.name)) continue;
      if (std::find(port_names.begin(), port_names.end(), port.name) != port_names.end()) continue;
      refuse_reserved_attribute(node, kind.name, port);
      throw InputError(port.where.known() ? port.where : node.where,
                       fmt::format("`{}` has no port `{}`{}", kind.name, port.name,
                                   did_you_mean(port.name, port_names)));
    }
    for (const auto& spec : kind.ports)
      if (spec.required && !node.find_port(spec.name))
        throw InputError(node.where, fmt::format("`{}` needs port `{}` ({})", kind.name, spec.name,
                                                 spec.description));
    Configurator ctx(*this, node, kind, index, scope);
    if (kind.configure) kind.configure(ctx);
  }

  int32_t compile_subtree(const tree::Node& node, int32_t parent, const std::string& path,
                          const std::string& tree_id, Scope& scope, int depth) {
    std::vector<std::string> ids;
    for (const auto& t : document_.trees)
      ids.push_back(t.id);
    const std::string& id = node.subtree_id;
    const tree::BehaviorTree* target = document_.find_tree(id);
    if (!target)
      throw InputError(node.where, fmt::format("SubTree `{}` names no BehaviorTree{}", id,
                                               did_you_mean(id, ids)));
    if (std::find(tree_stack_.begin(), tree_stack_.end(), id) != tree_stack_.end()) {
      std::string cycle;
      for (const auto& t : tree_stack_)
        cycle += t + " -> ";
      throw InputError(node.where, fmt::format("SubTree recursion: {}{}", cycle, id));
    }
    const NodeKind* kind = registry_.find_simulated("SubTree");
    NodeInfo info;
    info.type = "SubTree";
    info.label = "SubTree " + id;
    info.path = path;
    info.tree_id = tree_id;
    info.where = node.where;
    info.code_where = node.code_where;
    const int32_t index = new_node(kind, parent, info);

    auto scope_owner = std::make_unique<Scope>();
    Scope& child_scope = *scope_owner;
    child_scope.name = fmt::format("{}#{}", id, ++subtree_instances_);
    child_scope.parent = &scope;
    owned_scopes_.push_back(std::move(scope_owner));
    for (const auto& port : node.ports) {
      if (port.name == "_autoremap") {
        const std::optional<bool> autoremap = tree::parse_btcpp_bool(port.value);
        if (!autoremap)
          throw InputError(port.where.known() ? port.where : node.where,
                           fmt::format("`_autoremap` must be true or false, got `{}`", port.value));
        child_scope.autoremap = *autoremap;
        continue;
      }
      if (ignored_port(port.name) || scripting_attribute(port.name)) continue;
      const std::string key = ConfigureContext::blackboard_key(port.value);
      if (key == "=") {
        child_scope.slots[port.name] = slot_in(scope, port.name);
      } else if (!key.empty()) {
        child_scope.slots[port.name] = slot_in(scope, key);
      } else {
        // A literal: the subtree's own entry starts with this value.
        child_scope.slots[port.name] =
            new_slot(child_scope.name + ":" + port.name, intern_value(port.value));
      }
    }
    tree_stack_.push_back(id);
    const int32_t child = compile_node(target->root, index, fmt::format("{}/{}", path, id), id,
                                       child_scope, depth + 1);
    tree_stack_.pop_back();
    finish_children(index, {child});
    return index;
  }

  int32_t compile_api_call(const tree::Node& node, int32_t parent, NodeInfo info, Scope& scope) {
    const Domain& domain = problem_.domain();
    const std::vector<domain::Parameter>* params = nullptr;
    const std::vector<domain::FreePort>* free_ports = nullptr;
    bool is_action = false, is_predicate = false;
    int api = -1;
    for (std::size_t i = 0; i < domain.actions.size() && api < 0; ++i)
      if (domain.actions[i].name == node.type) {
        api = static_cast<int>(i);
        is_action = true;
        params = &domain.actions[i].params;
        free_ports = &domain.actions[i].ports;
      }
    for (std::size_t i = 0; i < domain.conditions.size() && api < 0; ++i)
      if (domain.conditions[i].name == node.type) {
        api = static_cast<int>(i);
        params = &domain.conditions[i].params;
        free_ports = &domain.conditions[i].ports;
      }
    if (api < 0 && domain.predicates_are_conditions)
      for (std::size_t i = 0; i < domain.predicates.size() && api < 0; ++i)
        if (domain.predicates[i].name == node.type) {
          api = static_cast<int>(i);
          is_predicate = true;
          params = &domain.predicates[i].params;
        }
    if (api < 0) {
      if (node.type.empty()) throw InputError(node.where, fmt::format("<{}> has no ID", node.tag));
      std::string what = "unknown node type";
      for (const auto& model : document_.models)
        if (model.id == node.type)
          what = "node type declared in TreeNodesModel but not in the domain";
      throw InputError(node.where,
                       fmt::format("{} `{}`: neither a built-in node nor an API of "
                                   "the domain{}",
                                   what, node.type, did_you_mean(node.type, candidate_types())));
    }
    if (!node.children.empty())
      throw InputError(node.where,
                       fmt::format("`{}` is an {} and takes no children, has {}", node.type,
                                   is_action ? "action" : "condition", node.children.size()));
    info.is_action = is_action;
    info.is_condition = !is_action;
    if (!is_predicate) note_annotation(node, api, is_action);

    // Bind ports to parameters by name.
    std::vector<std::string> param_names;
    for (const auto& p : *params)
      param_names.push_back(p.name);
    // Free ports (strings, numbers, the ids a node writes) take any value and change nothing.
    const auto is_free = [&](const std::string& name) {
      return free_ports && std::any_of(free_ports->begin(), free_ports->end(),
                                       [&](const domain::FreePort& p) { return p.name == name; });
    };
    if (free_ports)
      for (const auto& p : *free_ports)
        param_names.push_back(p.name);
    for (const auto& port : node.ports) {
      if (ignored_port(port.name) || is_free(port.name) || scripting_attribute(port.name)) continue;
      if (std::find(param_names.begin(), param_names.end(), port.name) != param_names.end())
        continue;
      refuse_reserved_attribute(node, node.type, port);
      throw InputError(
          port.where.known() ? port.where : node.where,
          fmt::format("`{}` has no parameter `{}`{}", node.type, port.name,
                      param_names.empty()
                          ? std::string(" (it takes none)")
                          : did_you_mean(port.name, param_names) +
                                fmt::format(" (parameters: {})", fmt::join(param_names, ", "))));
    }
    DynamicCall call;
    call.is_action = is_action;
    call.api = api;
    call.predicate = is_predicate;
    bool dynamic = false;
    std::vector<int> args;
    for (const auto& param : *params) {
      const tree::Port* port = node.find_port(param.name);
      if (!port)
        throw InputError(node.where, fmt::format("`{}` needs port `{}` (parameter ?{} - {})",
                                                 node.type, param.name, param.name, param.type));
      const SourceLocation where = port->where.known() ? port->where : node.where;
      call.param_types.push_back(param.type);
      const std::string key = ConfigureContext::blackboard_key(port->value);
      if (!key.empty()) {
        dynamic = true;
        call.arg_slot.push_back(slot_in(scope, key));
        call.arg_object.push_back(-1);
        args.push_back(-1);
        continue;
      }
      const int object = problem_.find_object(port->value);
      if (object < 0)
        throw InputError(
            where, fmt::format("`{}`: `{}` is not an object of the task{}", node.type, port->value,
                               did_you_mean(port->value, problem_.object_names())));
      if (!domain.is_subtype(problem_.object_type(object), param.type))
        throw InputError(
            where, fmt::format("`{}`: parameter `{}` takes a `{}`, but `{}` is a `{}`", node.type,
                               param.name, param.type, port->value, problem_.object_type(object)));
      call.arg_slot.push_back(-1);
      call.arg_object.push_back(object);
      args.push_back(object);
    }
    auto ground = [&](const std::vector<int>& a) {
      if (is_action) return problem_.ground_action(api, a);
      if (is_predicate) return problem_.ground_predicate_condition(api, a);
      return problem_.ground_condition(api, a);
    };
    const NodeKind* kind = registry_.find_simulated(is_action ? "@action" : "@condition");
    ConfigureContext::BoundCall bound;
    if (!dynamic) {
      const int g = ground(args);
      info.ground = g;
      info.label = is_action ? problem_.actions()[g].label : problem_.conditions()[g].label;
      bound.ground = g;
    } else {
      // Ground every combination of objects the blackboard arguments could name.
      std::vector<std::vector<int>> choices;
      std::size_t combinations = 1;
      for (std::size_t i = 0; i < params->size(); ++i) {
        choices.push_back(call.arg_slot[i] < 0 ? std::vector<int>{args[i]}
                                               : problem_.objects_of_type((*params)[i].type));
        combinations *= std::max<std::size_t>(1, choices.back().size());
        if (combinations > GroundProblem::kMaxGroundings)
          throw InputError(node.where, fmt::format("`{}` with blackboard arguments has more than "
                                                   "{} groundings",
                                                   node.type, GroundProblem::kMaxGroundings));
      }
      for_each_combination(choices,
                           [&](const std::vector<int>& a) { call.ground.emplace(a, ground(a)); });
      std::vector<std::string> shown;
      for (std::size_t i = 0; i < params->size(); ++i)
        shown.push_back(call.arg_slot[i] < 0 ? problem_.object_name(args[i])
                                             : node.find_port((*params)[i].name)->value);
      info.label = fmt::format("{}({})", node.type, fmt::join(shown, ", "));
      bound.dynamic_call = static_cast<int32_t>(out_.dynamic_calls.size());
      out_.dynamic_calls.push_back(std::move(call));
    }
    if (!node.code_text.empty()) info.label = node.code_text;  // as the code wrote the call
    if (is_action) bound.output_writes = output_writes_of(node, *free_ports, scope);
    const int32_t index = new_node(kind, parent, std::move(info));
    // The leaf's parameters and memory are the kind's to lay out (leaves.cpp).
    Configurator ctx(*this, node, *kind, index, scope, bound);
    kind->configure(ctx);
    finish_children(index, {});
    return index;
  }

  // The output ports of an action that declare `writes` and that the tree gives a `{key}` (a
  // literal there is BT038's business, and writes nothing in BehaviorTree.CPP either).
  static constexpr std::size_t kMaxWriteCombinations = 4096;
  int32_t output_writes_of(const tree::Node& node, const std::vector<domain::FreePort>& ports,
                           Scope& scope) {
    std::vector<OutputWrite> writes;
    for (const domain::FreePort& port : ports) {
      if (port.writes.empty()) continue;
      const tree::Port* written = node.find_port(port.name);
      if (!written) continue;
      const std::string key = ConfigureContext::blackboard_key(written->value);
      if (key.empty()) continue;
      OutputWrite write;
      write.slot = slot_in(scope, key);
      for (const std::string& value : port.writes)
        write.values.push_back(intern_value(value));
      writes.push_back(std::move(write));
    }
    if (writes.empty()) return -1;
    std::size_t combinations = 1;
    for (const OutputWrite& w : writes) {
      combinations *= w.values.size();
      if (combinations > kMaxWriteCombinations)
        throw InputError(node.where,
                         fmt::format("`{}` writes more than {} combinations of values into its "
                                     "output ports; the environment would choose among all",
                                     node.type, kMaxWriteCombinations));
    }
    out_.output_writes.push_back(std::move(writes));
    return static_cast<int32_t>(out_.output_writes.size() - 1);
  }

  // An API known only by name and description (a BeSimulator task's node) has nothing to
  // simulate: its condition would test nothing, its action change nothing. Such uses are
  // collected over the whole tree so that one refusal names them all; APIs the tree does not
  // use may stay unannotated.
  struct UnannotatedUse {
    std::string name;
    bool is_action = false;
    SourceLocation node;     // its first use in the tree
    SourceLocation library;  // its entry in the library
  };

  void note_annotation(const tree::Node& node, int api, bool is_action) {
    const Domain& domain = problem_.domain();
    const bool annotated =
        is_action ? domain.actions[api].annotated : domain.conditions[api].annotated;
    if (annotated) return;
    for (const auto& use : unannotated_)
      if (use.name == node.type && use.is_action == is_action) return;
    unannotated_.push_back({node.type, is_action, node.where,
                            is_action ? domain.actions[api].where : domain.conditions[api].where});
  }

  void refuse_unannotated() const {
    if (unannotated_.empty()) return;
    constexpr std::size_t kShown = 8;
    std::vector<std::string> shown;
    for (std::size_t i = 0; i < unannotated_.size() && i < kShown; ++i)
      shown.push_back(fmt::format("`{}` ({})", unannotated_[i].name,
                                  unannotated_[i].is_action ? "action" : "condition"));
    if (unannotated_.size() > kShown)
      shown.push_back(fmt::format("and {} more", unannotated_.size() - kShown));
    const std::size_t n = unannotated_.size();
    throw InputError(unannotated_.front().node,
                     fmt::format("cannot simulate: {} {} no effect annotation: {}", n,
                                 n == 1 ? "API of the tree has" : "APIs of the tree have",
                                 fmt::join(shown, ", ")),
                     domain::annotation_help(unannotated_.front().library.file, n));
  }

  const tree::TreeDocument& document_;
  GroundProblem& problem_;
  const NodeKindRegistry& registry_;
  const CompileOptions& options_;
  CompiledTree out_;
  std::vector<UnannotatedUse> unannotated_;
  std::vector<Scope*> scopes_;
  std::vector<std::unique_ptr<Scope>> owned_scopes_;
  std::vector<std::string> tree_stack_;
  std::deque<tree::Node> expanded_;  // custom nodes' stages (stable addresses)
  std::unordered_map<std::string, int32_t> value_index_;
  int subtree_instances_ = 0;
  bool wrapping_ = false;   // compile_node is called for the node that @scripted wraps
  int wrappers_above_ = 0;  // @scripted decorators on the path to the node being compiled
};

}  // namespace

namespace {

std::string lowered(std::string_view name) {
  std::string out(name);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

}  // namespace

void check_api_names_against_node_kinds(const domain::Domain& domain,
                                        const NodeKindRegistry& registry) {
  std::map<std::string, std::string> kind_of_lowered;
  for (const std::string& name : registry.names())
    kind_of_lowered.emplace(lowered(name), name);
  const auto check = [&](const std::string& name, const char* what, const SourceLocation& where) {
    const auto kind = kind_of_lowered.find(lowered(name));
    if (kind == kind_of_lowered.end()) return;
    throw InputError(
        where,
        fmt::format("{} `{}` is named like the node type `{}`{}: a leaf <{}/> "
                    "would be that node, not the {}",
                    what, name, kind->second,
                    name == kind->second ? "" : " (names are compared ignoring case)", name, what),
        fmt::format("rename the {}, e.g. to `{}_api`", what, name));
  };
  for (const auto& c : domain.conditions)
    check(c.name, "condition", c.where);
  for (const auto& a : domain.actions)
    check(a.name, "action", a.where);
  if (domain.predicates_are_conditions)
    for (const auto& p : domain.predicates)
      check(p.name, "predicate", p.where);
}

void check_custom_nodes(const domain::Domain& domain, const NodeKindRegistry& registry) {
  for (const auto& custom : domain.nodes) {
    if (const NodeKind* builtin = registry.find(custom.name))
      throw InputError(custom.where,
                       fmt::format("node `{}` is a built-in {} node; a domain declares only the "
                                   "application's own nodes",
                                   custom.name, to_string(builtin->category)),
                       "remove the declaration, or give the node another name");
    for (std::size_t i = 0; i < custom.stages.size(); ++i) {
      const domain::NodeStage& stage = custom.stages[i];
      const SourceLocation& where = stage.where.known() ? stage.where : custom.where;
      const NodeKind* kind = registry.find_simulated(stage.kind);
      if (kind == nullptr || stage.kind.starts_with('@') ||
          kind->category == NodeCategory::subtree) {
        std::vector<std::string> names;
        for (const auto& k : registry.kinds())
          if (k->simulated() && !is_leaf(k->category) && k->category != NodeCategory::subtree)
            names.push_back(k->name);
        throw InputError(where,
                         fmt::format("`{}` in node `{}` is not a control or decorator the "
                                     "simulator implements{}",
                                     stage.kind, custom.name, did_you_mean(stage.kind, names)),
                         "`btcheck api --nodes` lists them");
      }
      const bool last = i + 1 == custom.stages.size();
      if (is_leaf(kind->category) || (!last && kind->category != NodeCategory::decorator))
        throw InputError(
            where,
            fmt::format("`{}` in node `{}` is a {}: {}", stage.kind, custom.name,
                        to_string(kind->category),
                        last ? "a node's last kind must be a control or decorator, which takes "
                               "the node's children"
                             : "every kind but the last must be a decorator, which takes the "
                               "next one as its child"));
      for (const auto& [port, value] : stage.ports) {
        if (kind->find_port(port)) continue;
        std::vector<std::string> names;
        for (const auto& p : kind->ports)
          names.push_back(p.name);
        throw InputError(where, fmt::format("`{}` has no port `{}` (in node `{}`){}", stage.kind,
                                            port, custom.name, did_you_mean(port, names)));
      }
    }
  }
}

CompiledTree compile_tree(const tree::TreeDocument& document, GroundProblem& problem,
                          const NodeKindRegistry& registry, const CompileOptions& options) {
  check_api_names_against_node_kinds(problem.domain(), registry);
  check_custom_nodes(problem.domain(), registry);
  Compiler compiler(document, problem, registry, options);
  return compiler.run();
}

std::string place_of(const NodeInfo& info) {
  if (!info.code_where.known()) return to_string(info.where);
  return fmt::format("line {} of the code ({})", info.code_where.line, to_string(info.where));
}

}  // namespace btcheck::sim
