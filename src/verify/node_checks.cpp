// Checks of each node against what its type is: BT002 (unknown type), BT003 (children), BT004-
// BT006 and BT017 (ports), BT007 (Parallel thresholds), BT008 (category tag), BT019 (Reactive
// controls), BT020 (dead children), BT022 (depth), BT024-BT026 (domain APIs and objects).
#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <variant>

#include <fmt/format.h>

#include "btcheck/sim/script.hpp"
#include "btcheck/tree/btcpp_names.hpp"
#include "verify/lint_context.hpp"
#include "verify/xml_edits.hpp"

namespace btcheck::verify::detail {
namespace {

using sim::NodeCategory;
using sim::NodeKind;
using sim::PortSpec;
using sim::PortType;
using sim::ResultRule;
using tree::CategoryTag;
using tree::Node;

constexpr int kMaxSubtreeFollow = 64;  // how deep outcome analyses follow SubTree nodes

std::string_view class_name(NodeCategory c) {
  return sim::to_string(c);
}

std::optional<NodeCategory> class_of_tag(CategoryTag tag) {
  switch (tag) {
    case CategoryTag::action:
      return NodeCategory::action;
    case CategoryTag::condition:
      return NodeCategory::condition;
    case CategoryTag::control:
      return NodeCategory::control;
    case CategoryTag::decorator:
      return NodeCategory::decorator;
    case CategoryTag::subtree:
      return NodeCategory::subtree;
    case CategoryTag::none:
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<NodeCategory> class_of_model(const tree::NodeModel& model) {
  if (model.category == "Action") return NodeCategory::action;
  if (model.category == "Condition") return NodeCategory::condition;
  if (model.category == "Control") return NodeCategory::control;
  if (model.category == "Decorator") return NodeCategory::decorator;
  if (model.category == "SubTree") return NodeCategory::subtree;
  return std::nullopt;
}

std::optional<NodeCategory> class_of(const ResolvedNode& r) {
  if (r.builtin) return r.builtin->category;
  if (r.action) return NodeCategory::action;
  if (r.condition || r.predicate) return NodeCategory::condition;
  if (r.model) return class_of_model(*r.model);
  return std::nullopt;
}

// The value type of a <TreeNodesModel> port type name, for conversion checks.
PortType value_type_of_model(std::string_view type) {
  for (std::string_view prefix : {"std::", "chrono::"})
    if (type.starts_with(prefix)) type.remove_prefix(prefix.size());
  if (type.starts_with("chrono::")) type.remove_prefix(8);
  static const std::set<std::string_view> integers{"int",     "long",    "short",   "int8_t",
                                                   "int16_t", "int32_t", "int64_t", "int8",
                                                   "int16",   "int32",   "int64",   "milliseconds"};
  static const std::set<std::string_view> naturals{
      "unsigned", "unsigned int", "unsigned long", "size_t", "uint8_t", "uint16_t",      "uint32_t",
      "uint64_t", "uint8",        "uint16",        "uint32", "uint64",  "unsigned short"};
  if (integers.count(type) != 0) return PortType::integer;
  if (naturals.count(type) != 0) return PortType::unsigned_integer;
  if (type == "double" || type == "float") return PortType::number;
  if (type == "bool") return PortType::boolean;
  if (type == "NodeStatus" || type == "BT::NodeStatus") return PortType::status;
  return PortType::text;
}

std::string with_article(std::string_view noun) {
  const bool vowel =
      !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
  return std::string(vowel ? "an " : "a ") + std::string(noun);
}

bool is_literal(const tree::Port& port) {
  return blackboard_key_of(port.value).empty();
}

// A value BT.CPP evaluates as a script or a blackboard pointer, not converted literally.
bool is_indirect(std::string_view value) {
  return value.find('{') != std::string_view::npos || value.find("${") != std::string_view::npos;
}

SourceLocation port_location(const Node& node, const tree::Port& port) {
  return port.where.known() ? port.where : node.where;
}

enum class Outcome { varies, always_success, always_failure };

bool has_script_conditions(const Node& node) {
  for (const auto& port : node.ports)
    if (port.name == "_skipIf" || port.name == "_successIf" || port.name == "_failureIf" ||
        port.name == "_while")
      return true;
  return false;
}

// Attributes BT.CPP 4 accepts on every node (scripting pre/post conditions, Groot metadata).
bool is_reserved_attribute(std::string_view name) {
  static constexpr std::array<std::string_view, 11> reserved{
      "_skipIf",   "_successIf", "_failureIf",   "_while", "_onSuccess", "_onFailure",
      "_onHalted", "_post",      "_description", "_uid",   "_fullpath"};
  return std::find(reserved.begin(), reserved.end(), name) != reserved.end();
}

// "SequenceStar" in a format-4 file and the like: the other format's name of a kind, or a
// kind format 4 dropped, and what to write instead.
struct OtherFormatName {
  std::string_view instead;
  std::string_view why;
  bool same_kind = false;  // a name of the same kind (a safe fix), not a kind's replacement
};

std::optional<OtherFormatName> other_format_name(std::string_view type, bool v3_file) {
  // A BT.CPP 2 name that no format of the manifest has.
  if (type == "FallbackStar")
    return OtherFormatName{"Fallback", "`FallbackStar` was removed in BT.CPP 3"};
  if (v3_file) return std::nullopt;
  for (const auto& kind : sim::builtin_node_kinds().kinds()) {
    for (const sim::V3Name& v3 : kind->formats.v3_names)
      if (v3.name == type) return OtherFormatName{kind->name, v3.why_not_v4, true};
    if (kind->name == type && !kind->formats.v4 && !kind->formats.v4_instead.empty())
      return OtherFormatName{kind->formats.v4_instead, kind->formats.why_not_v4};
  }
  return std::nullopt;
}

bool is_sequence_like(const NodeKind& kind) {
  return kind.traits.result == ResultRule::sequence;
}
bool is_fallback_like(const NodeKind& kind) {
  return kind.traits.result == ResultRule::fallback;
}

class NodeChecks {
 public:
  explicit NodeChecks(TreeLintContext& context) : c_(context) {}

  void run() {
    for (const tree::BehaviorTree& tree : c_.document().trees) {
      depth_reported_ = false;
      visit(tree.root, 1, tree);
    }
  }

 private:
  void visit(const Node& node, int depth, const tree::BehaviorTree& tree) {
    if (depth > c_.options().max_depth && !depth_reported_) {
      depth_reported_ = true;
      c_.add(rules::tree_too_deep, node.where,
             fmt::format("tree {} is nested deeper than {} levels here", ticked(tree.id),
                         c_.options().max_depth),
             "move a part of it into its own <BehaviorTree> and use <SubTree ID=\"...\"/>");
    }
    if (!node.type.empty()) check(node);
    for (const Node& child : node.children)
      visit(child, depth + 1, tree);
  }

  // BT041: every script of the node parses (format 4: format 3 has no scripts).
  void check_scripts(const Node& node) {
    if (c_.v3()) return;
    for (const tree::Port& port : node.ports) {
      const bool code =
          ((node.type == "Script" || node.type == "ScriptCondition") && port.name == "code") ||
          (node.type == "Precondition" && port.name == "if");
      if (!code && !(is_reserved_attribute(port.name) && port.name != "_description" &&
                     port.name != "_uid" && port.name != "_fullpath"))
        continue;
      if (code && !blackboard_key_of(port.value).empty()) continue;  // read when ticked
      const auto parsed = sim::Script::parse(port.value);
      const auto* error = std::get_if<sim::ScriptSyntaxError>(&parsed);
      if (!error) continue;
      c_.add(rules::script_does_not_parse, port_location(node, port),
             fmt::format("the script {} of {} does not parse: {}", ticked(port.value),
                         code ? fmt::format("port {} of {}", ticked(port.name), ticked(node.type))
                              : fmt::format("{} of {}", ticked(port.name), ticked(node.type)),
                         error->message),
             "BehaviorTree.CPP refuses the tree when it loads it; strings are written in single "
             "quotes ('text'), and statements are separated by `;`");
    }
  }

  void check(const Node& node) {
    check_scripts(node);
    if (const std::optional<OtherFormatName> other = other_format_name(node.type, c_.v3())) {
      Diagnostic& d = c_.add(
          rules::unknown_node_type, node.where,
          fmt::format("{} is not a node type of BehaviorTree.CPP {}: {}", ticked(node.type),
                      c_.v3() ? "format 3" : "format 4", other->why),
          fmt::format("write {} instead (in the start and the end tag)", ticked(other->instead)));
      if (other->same_kind) d.fix = rename_fix(node, std::string(other->instead));
      return;
    }
    const ResolvedNode r = c_.resolve(node);
    const bool is_leaf_api = r.action || r.condition || r.predicate;
    if (!r.builtin && !is_leaf_api && !r.model) {
      check_unknown(node);
      return;
    }
    if (c_.options().domain && !r.builtin && !is_leaf_api && r.model) {
      const auto cls = class_of_model(*r.model);
      if (cls == NodeCategory::action || cls == NodeCategory::condition) {
        c_.add(rules::unknown_api, node.where,
               fmt::format("{} is declared in the node model but is not an API of the domain{}",
                           ticked(node.type), did_you_mean(node.type, api_names())),
               "a leaf must be a condition or action of the domain (--domain)");
        return;
      }
    }
    check_category(node, r);
    check_children(node, r);
    check_draft(node, r);
    if (r.builtin)
      check_builtin_ports(node, *r.builtin);
    else if (is_leaf_api)
      check_api_ports(node, r);
    else if (r.model)
      check_model_ports(node, *r.model);
    if (r.builtin) {
      if (node.type == "Parallel") check_parallel(node);
      if (r.builtin->traits.reactive) check_reactive(node);
      if (node.type == "ReactiveSequence" && !c_.v3()) check_reactive_sequence_loads(node);
      check_dead_children(node, *r.builtin);
    }
  }

  std::vector<std::string> api_names() const {
    return c_.options().domain ? c_.options().domain->api_names() : std::vector<std::string>{};
  }

  // A type nothing declares. Without a model or domain a custom node is normal; only names
  // that are close to a built-in (a control or decorator, which has children) are reported.
  void check_unknown(const Node& node) {
    const bool leaf = node.children.empty();
    const auto tagged = class_of_tag(node.category);
    const bool leaf_tag = tagged == NodeCategory::action || tagged == NodeCategory::condition;
    if (c_.options().domain && (leaf_tag || (leaf && !tagged))) {
      c_.add(rules::unknown_api, node.where,
             fmt::format("unknown API {}: neither a built-in node nor a condition or action of "
                         "the domain{}",
                         ticked(node.type), did_you_mean(node.type, api_names())),
             "a leaf must be a condition or action of the domain (--domain)");
      return;
    }
    const std::string hint = did_you_mean(node.type, c_.known_types());
    bool report = c_.has_models() || c_.options().domain != nullptr;
    if (!report) {
      std::vector<std::string> builtins;
      for (const auto& kind : sim::builtin_node_kinds().kinds())
        if (!kind->name.starts_with('@') && kind->in_format(c_.v3()))
          builtins.push_back(kind->name);
      const auto close = closest_names(node.type, builtins, 1);
      report = !close.empty() && (!leaf || lowered_equal(close.front(), node.type));
    }
    if (report) {
      Diagnostic& d =
          c_.add(rules::unknown_node_type, node.where,
                 fmt::format("unknown node type {}{}", ticked(node.type), hint),
                 c_.has_models() ? "declare it in <TreeNodesModel> or use a built-in node"
                                 : "BehaviorTree.CPP node names are case-sensitive");
      if (const std::optional<std::string> name = one_off_name(node.type, c_.known_types()))
        d.fix = rename_fix(node, *name);
      return;
    }
    // An unchecked custom node: its explicit category still fixes its child count.
    if (tagged) check_child_count(node, *tagged, nullptr);
  }

  void check_category(const Node& node, const ResolvedNode& r) {
    const auto tagged = class_of_tag(node.category);
    const auto real = class_of(r);
    if (!tagged || !real || *tagged == NodeCategory::subtree || *tagged == *real) return;
    c_.add(rules::category_tag_mismatch, node.where,
           fmt::format("<{} ID=\"{}\"> names a{} {}, not a{} {}", node.tag, node.type,
                       *real == NodeCategory::action ? "n" : "", class_name(*real),
                       *tagged == NodeCategory::action ? "n" : "", class_name(*tagged)),
           fmt::format("write <{}/> (the compact form) or the tag of its category", node.type));
  }

  void check_children(const Node& node, const ResolvedNode& r) {
    if (r.builtin) {
      check_child_count(node, r.builtin->category, r.builtin);
    } else if (const auto cls = class_of(r)) {
      check_child_count(node, *cls, nullptr,
                        r.action || r.condition || r.predicate ? nullptr : r.model);
    }
  }

  // The counts a built-in's declaration gives, or a node model's `children` (btcheck's
  // extension), or those of the category.
  void check_child_count(const Node& node, NodeCategory cls, const NodeKind* builtin,
                         const tree::NodeModel* model = nullptr) {
    int low = 0, high = 0;
    if (builtin) {
      low = builtin->min_children;
      high = builtin->max_children;
    } else if (model && model->min_children >= 0) {
      low = model->min_children;
      high = model->max_children;
    } else if (cls == NodeCategory::control) {
      low = 1;
      high = -1;
    } else if (cls == NodeCategory::decorator) {
      low = high = 1;
    }
    const int n = static_cast<int>(node.children.size());
    if (n >= low && (high < 0 || n <= high)) return;
    std::string wants;
    if (low == high)
      wants = fmt::format("exactly {} {}", low, low == 1 ? "child" : "children");
    else if (high < 0)
      wants = fmt::format("at least {} {}", low, low == 1 ? "child" : "children");
    else
      wants = fmt::format("{} to {} children", low, high);
    std::string help = "add or remove children";
    if (cls == NodeCategory::decorator && n > 1)
      help = "wrap the children in a <Sequence> (or another control node)";
    else if (cls == NodeCategory::action || cls == NodeCategory::condition)
      help = "a leaf has no children; move them under a control node";
    else if (cls == NodeCategory::subtree)
      help = "<SubTree> takes no children: the tree it names is its content";
    c_.add(rules::wrong_child_count, node.where,
           fmt::format("{} is a{} {} and takes {}, has {}", ticked(node.type),
                       cls == NodeCategory::action ? "n" : "", class_name(cls), wants, n),
           help);
  }

  void check_unknown_port(const Node& node, const tree::Port& port,
                          const std::vector<std::string>& names, const Rule& rule) {
    Diagnostic& d = c_.add(rule, port_location(node, port),
                           fmt::format("{} has no port {}{}", ticked(node.type), ticked(port.name),
                                       names.empty() ? std::string(" (it has no ports)")
                                                     : did_you_mean(port.name, names)),
                           names.empty() ? "remove the attribute"
                                         : fmt::format("its ports: {}", fmt::join(names, ", ")));
    const std::optional<std::string> name = one_off_name(port.name, names);
    if (name && port.where.known() && !node.find_port(*name))
      d.fix = rename_attribute_fix(c_.document(), port.where, *name);
  }

  void check_value(const Node& node, const tree::Port& port, PortType type, bool output,
                   bool key_port) {
    if (!is_literal(port)) return;
    // Format 3 took a literal output value as the entry's name; format 4 needs {key}.
    if (output && !key_port && !c_.v3()) {
      c_.add(rules::literal_output_port, port_location(node, port),
             fmt::format("output port {} of {} is given the literal {}; an output must name a "
                         "blackboard entry",
                         ticked(port.name), ticked(node.type), ticked(port.value)),
             fmt::format("write {}=\"{{{}}}\" to store the output in the entry {}", port.name,
                         port.value.empty() ? port.name : port.value,
                         ticked(port.value.empty() ? port.name : port.value)));
      return;
    }
    if (output || is_indirect(port.value) || sim::converts_to(port.value, type)) return;
    c_.add(rules::port_value_not_convertible, port_location(node, port),
           fmt::format("port {} of {} takes {}; {} does not convert", ticked(port.name),
                       ticked(node.type), with_article(sim::to_string(type)),
                       port.value.empty() ? std::string("an empty value") : ticked(port.value)),
           "write a value of that type, or a blackboard entry {key}");
  }

  void check_builtin_ports(const Node& node, const NodeKind& builtin) {
    if (builtin.category == NodeCategory::subtree) {
      const tree::Port* remap = node.find_port("_autoremap");
      if (remap) check_value(node, *remap, PortType::boolean, false, false);
      if (!remap || tree::parse_btcpp_bool(remap->value) != true) check_subtree_model(node);
      return;
    }
    std::vector<std::string> names;
    for (const auto& p : builtin.ports)
      names.emplace_back(p.name);
    for (const tree::Port& port : node.ports) {
      if (is_reserved_attribute(port.name)) continue;
      const PortSpec* spec = builtin.find_port(port.name);
      if (!spec) {
        const std::string_view renamed = tree::detail::v4_parallel_port_of_v3(port.name);
        if (node.type == "Parallel" && renamed != port.name) {
          c_.add(rules::unknown_port, port_location(node, port),
                 fmt::format("`Parallel` has no port {}: that is the format-3 name of {}",
                             ticked(port.name), ticked(renamed)),
                 fmt::format("write {}=\"{}\"", renamed, port.value));
          continue;
        }
        check_unknown_port(node, port, names, rules::unknown_port);
        continue;
      }
      check_value(node, port, spec->type, spec->writes(), spec->type == PortType::key);
    }
    for (const PortSpec& spec : builtin.ports)
      if (spec.required && !node.find_port(std::string(spec.name)))
        c_.add(rules::missing_required_port, node.where,
               fmt::format("{} needs the port {} ({})", ticked(node.type), ticked(spec.name),
                           sim::to_string(spec.type)),
               fmt::format("add {}=\"...\"", spec.name));
  }

  // BT.CPP 4.10 refuses a <SubTree> that does not remap a port its <SubTree> model in
  // <TreeNodesModel> declares without a default ("defining a mandatory port ... but you are
  // not remapping it"), unless _autoremap is on.
  void check_subtree_model(const Node& node) {
    const tree::NodeModel* model = c_.find_model(node.subtree_id);
    if (!model || model->category != "SubTree") return;
    for (const tree::PortModel& port : model->ports)
      if (!port.has_default && !node.find_port(port.name))
        c_.add(rules::missing_required_port, node.where,
               fmt::format("SubTree {} does not remap {}, which its model ({}) declares without "
                           "a default; BehaviorTree.CPP 4.10 refuses to load the tree",
                           ticked(node.subtree_id), ticked(port.name), to_string(model->where)),
               fmt::format("add {}=\"{{{}}}\" (or a value), or _autoremap=\"true\"", port.name,
                           port.name));
  }

  // BT042: the node's domain entry is a skeleton `btcheck init` wrote (`"draft": true`).
  void check_draft(const Node& node, const ResolvedNode& r) {
    const domain::Domain* d = c_.options().domain;
    if (d == nullptr || r.builtin) return;
    const domain::CustomNode* custom = d->find_node(node.type);
    const bool draft = (r.action && r.action->draft) || (r.condition && r.condition->draft) ||
                       (custom && custom->draft);
    if (!draft) return;
    const SourceLocation& entry = r.action      ? r.action->where
                                  : r.condition ? r.condition->where
                                                : custom->where;
    const char* missing = r.action      ? "its precondition, effect and failure outcomes"
                          : r.condition ? "the formula it tests"
                                        : "the built-in kinds it behaves as";
    c_.add(rules::draft_annotation, node.where,
           fmt::format("{} is a draft in the domain ({}): {} are not filled in yet, so the "
                       "simulation says nothing about what the real node does",
                       ticked(node.type), to_string(entry), missing),
           "fill them in, then remove `\"draft\": true` from the entry");
  }

  void check_model_ports(const Node& node, const tree::NodeModel& model) {
    std::vector<std::string> names;
    for (const auto& p : model.ports)
      names.push_back(p.name);
    for (const tree::Port& port : node.ports) {
      if (is_reserved_attribute(port.name)) continue;
      const auto spec = std::find_if(model.ports.begin(), model.ports.end(),
                                     [&](const tree::PortModel& p) { return p.name == port.name; });
      if (spec == model.ports.end()) {
        check_unknown_port(node, port, names, rules::unknown_port);
        continue;
      }
      check_value(node, port, value_type_of_model(spec->type), spec->direction == "output", false);
    }
    // BT004 for a modelled node only for ports its model marks `required="true"` (btcheck's
    // extension): an input port without a default is often optional (Nav2's server_name).
    for (const tree::PortModel& spec : model.ports)
      if (spec.required && !node.find_port(spec.name))
        c_.add(rules::missing_required_port, node.where,
               fmt::format("{} needs the port {} (required by its model, {})", ticked(node.type),
                           ticked(spec.name), to_string(model.where)),
               fmt::format("add {}=\"...\"", spec.name));
  }

  void check_api_ports(const Node& node, const ResolvedNode& r) {
    const std::vector<domain::Parameter>& params = r.action      ? r.action->params
                                                   : r.condition ? r.condition->params
                                                                 : r.predicate->params;
    std::vector<std::string> names;
    for (const auto& p : params)
      names.push_back(p.name);
    // Free ports (domain-format.md: strings and numbers that are no task objects) are accepted
    // as written, like the simulator does.
    const std::vector<domain::FreePort>* free = r.action      ? &r.action->ports
                                                : r.condition ? &r.condition->ports
                                                              : nullptr;
    if (free != nullptr)
      for (const domain::FreePort& p : *free)
        names.push_back(p.name);
    for (const tree::Port& port : node.ports) {
      if (is_reserved_attribute(port.name)) continue;
      if (std::find(names.begin(), names.end(), port.name) == names.end())
        check_unknown_port(node, port, names, rules::wrong_api_parameters);
    }
    for (const domain::Parameter& param : params) {
      const tree::Port* port = node.find_port(param.name);
      if (!port) {
        c_.add(rules::wrong_api_parameters, node.where,
               fmt::format("{} needs the parameter {} (a {})", ticked(node.type),
                           ticked(param.name), param.type),
               fmt::format("add {}=\"...\" naming an object, or a blackboard entry {{key}}",
                           param.name));
        continue;
      }
      if (c_.options().task && is_literal(*port)) check_object(node, *port, param);
    }
  }

  void check_object(const Node& node, const tree::Port& port, const domain::Parameter& param) {
    const domain::Domain& domain = *c_.options().domain;
    const domain::Task& task = *c_.options().task;
    std::vector<std::string> names;
    const domain::ObjectDecl* object = nullptr;
    for (const auto* list : {&task.objects, &domain.constants})
      for (const domain::ObjectDecl& o : *list) {
        names.push_back(o.name);
        if (o.name == port.value) object = &o;
      }
    if (!object) {
      c_.add(rules::wrong_object, port_location(node, port),
             fmt::format("{}: {} is not an object of the task{}", ticked(node.type),
                         ticked(port.value), did_you_mean(port.value, names)),
             fmt::format("parameter {} takes a {}", ticked(param.name), param.type));
      return;
    }
    if (!domain.is_subtype(object->type, param.type))
      c_.add(rules::wrong_object, port_location(node, port),
             fmt::format("{}: parameter {} takes a {}, but {} is a {}", ticked(node.type),
                         ticked(param.name), param.type, ticked(port.value), object->type),
             "pass an object of the parameter's type");
  }

  void check_parallel(const Node& node) {
    const int n = static_cast<int>(node.children.size());
    for (const char* name : {"success_count", "failure_count"}) {
      const tree::Port* port = node.find_port(name);
      if (!port || !sim::converts_to(port->value, PortType::integer)) continue;
      const long long t = std::stoll(port->value);
      const long long needed = t < 0 ? n + 1 + t : t;
      if (needed <= n && needed >= 0) continue;
      c_.add(rules::parallel_threshold_too_large, port_location(node, *port),
             fmt::format("Parallel {} is {}, but it has {} {}: it can never {}", name, port->value,
                         n, n == 1 ? "child" : "children",
                         std::string_view(name) == "success_count" ? "succeed" : "fail"),
             fmt::format("use a value from 1 to {}, or -1 for all children", n));
    }
  }

  // May the node return RUNNING? Known actions (and Sleep, Delay ...) may; conditions and
  // nodes of unknown category are assumed not to.
  bool may_run(const Node& node, int follow) const {
    if (follow > kMaxSubtreeFollow) return false;
    if (node.category == CategoryTag::subtree) {
      const tree::BehaviorTree* target = c_.document().find_tree(node.subtree_id);
      return target && may_run(target->root, follow + 1);
    }
    const ResolvedNode r = c_.resolve(node);
    if (r.builtin) {
      if (r.builtin->traits.may_return_running) return true;
    } else if (r.action) {
      return r.action->duration_ticks > 0;
    } else if (r.condition || r.predicate) {
      return false;
    } else if (r.model || node.category == CategoryTag::action ||
               node.category == CategoryTag::condition) {
      // A node model does not say whether an action is asynchronous (Nav2's TruncatePathLocal
      // is synchronous, its ComputePathToPose is not): assume it is not, to report only what
      // is known.
      return false;
    }
    return std::any_of(node.children.begin(), node.children.end(),
                       [&](const Node& child) { return may_run(child, follow); });
  }

  void check_reactive(const Node& node) {
    std::vector<const Node*> running;
    for (const Node& child : node.children)
      if (may_run(child, 0)) running.push_back(&child);
    if (running.size() < 2) return;
    std::vector<std::string> lines;
    for (const Node* child : running)
      lines.push_back(fmt::format("{} (line {})", ticked(child->type), child->where.line));
    c_.add(rules::several_async_reactive_children, node.where,
           fmt::format("{} has {} children that can return RUNNING: {}; each tick halts the "
                       "others",
                       ticked(node.type), running.size(), fmt::join(lines, ", ")),
           "keep one asynchronous child (the last) and move the others into a <Sequence>");
  }

  // What BehaviorTree.CPP 4.10's VerifyXML refuses under a ReactiveSequence: a child in the
  // explicit form (it looks `Action` up as a node type: "Unknown node type: Action"), BT036,
  // and a second AsyncSequence child ("A ReactiveSequence cannot have more than one async
  // child"), BT037. docs/bt-semantics.md section 2.4.
  void check_reactive_sequence_loads(const Node& node) {
    const Node* first_async = nullptr;
    for (const Node& child : node.children) {
      if (child.category != CategoryTag::none && child.category != CategoryTag::subtree) {
        Diagnostic& d =
            c_.add(rules::explicit_child_of_reactive_sequence, child.where,
                   fmt::format("BehaviorTree.CPP 4.10 will not load this file: a child of a "
                               "ReactiveSequence in the explicit form <{} ID=\"{}\"> is refused "
                               "(\"Unknown node type: {}\")",
                               child.tag, child.type, child.tag),
                   fmt::format("write it in the compact form <{}/>", child.type));
        d.fix = compact_form_fix(child);
      }
      if (child.type != "AsyncSequence") continue;
      if (!first_async) {
        first_async = &child;
        continue;
      }
      c_.add(rules::several_async_sequences, child.where,
             fmt::format("a ReactiveSequence cannot have more than one async child: this "
                         "AsyncSequence is its second (the first is at line {}); "
                         "BehaviorTree.CPP 4.10 refuses to load the tree",
                         first_async->where.line),
             "make all but one of them a plain <Sequence>, or move them under a <Sequence>");
    }
  }

  // <Action ID="a" x="1"/> -> <a x="1"/> (and the end tag); none when the text is not certain.
  std::optional<Fix> compact_form_fix(const Node& node) const {
    const auto text = c_.document().texts.find(node.where.file);
    if (text == c_.document().texts.end()) return std::nullopt;
    const std::optional<ElementText> element = element_at(text->second, node.where);
    if (!element || !element->id) return std::nullopt;
    Fix fix{fmt::format("write <{}/> in the compact form", node.type), {}};
    const std::string& file = node.where.file;
    fix.edits.push_back(edit_of(text->second, file, element->name, node.type));
    fix.edits.push_back(edit_of(text->second, file, *element->id, ""));
    if (element->end_tag)
      fix.edits.push_back(edit_of(text->second, file, *element->end_tag, node.type));
    return fix;
  }

  // A compact-form element renamed to `name` (its start and end tag); none when uncertain.
  std::optional<Fix> rename_fix(const Node& node, const std::string& name) const {
    if (node.tag != node.type) return std::nullopt;
    const auto text = c_.document().texts.find(node.where.file);
    if (text == c_.document().texts.end()) return std::nullopt;
    const std::optional<ElementText> element = element_at(text->second, node.where);
    if (!element) return std::nullopt;
    Fix fix{fmt::format("rename `{}` to `{}`", node.type, name), {}};
    fix.edits.push_back(edit_of(text->second, node.where.file, element->name, name));
    if (element->end_tag)
      fix.edits.push_back(edit_of(text->second, node.where.file, *element->end_tag, name));
    return fix;
  }

  Outcome outcome(const Node& node, int follow) const {
    if (follow > kMaxSubtreeFollow || has_script_conditions(node)) return Outcome::varies;
    if (node.category == CategoryTag::subtree) {
      const tree::BehaviorTree* target = c_.document().find_tree(node.subtree_id);
      if (!target) return Outcome::varies;
      // Once per tree: following every SubTree node anew is exponential in a diamond chain.
      if (const auto it = tree_outcomes_.find(target); it != tree_outcomes_.end())
        return it->second;
      tree_outcomes_[target] = Outcome::varies;  // what recursion (BT013) sees
      const Outcome o = outcome(target->root, follow + 1);
      tree_outcomes_[target] = o;
      return o;
    }
    const ResolvedNode r = c_.resolve(node);
    if (!r.builtin) return Outcome::varies;
    const ResultRule rule = r.builtin->traits.result;
    // A leaf's fixed result holds whatever is written under it; a decorator's needs its child.
    const bool leaf = sim::is_leaf(r.builtin->category);
    if (leaf && rule == ResultRule::always_success) return Outcome::always_success;
    if (leaf && rule == ResultRule::always_failure) return Outcome::always_failure;
    if (node.children.empty()) return Outcome::varies;
    if (rule == ResultRule::always_success) return Outcome::always_success;
    if (rule == ResultRule::always_failure) return Outcome::always_failure;
    if (rule == ResultRule::inverts_child) {
      const Outcome o = outcome(node.children.front(), follow);
      return o == Outcome::always_success   ? Outcome::always_failure
             : o == Outcome::always_failure ? Outcome::always_success
                                            : Outcome::varies;
    }
    const bool sequence = is_sequence_like(*r.builtin), fallback = is_fallback_like(*r.builtin);
    if (!sequence && !fallback) return Outcome::varies;
    // A sequence fails if any child always fails and succeeds if all always succeed; a fallback
    // the other way round.
    const Outcome decisive = sequence ? Outcome::always_failure : Outcome::always_success;
    bool all_other = true;
    for (const Node& child : node.children) {
      const Outcome o = outcome(child, follow);
      if (o == decisive) return decisive;
      if (o == Outcome::varies) all_other = false;
    }
    return all_other ? (sequence ? Outcome::always_success : Outcome::always_failure)
                     : Outcome::varies;
  }

  void check_dead_children(const Node& node, const NodeKind& kind) {
    const std::string_view t = node.type;
    if (t == "IfThenElse" && node.children.size() >= 2) {
      const Outcome o = outcome(node.children[0], 0);
      const std::size_t dead = o == Outcome::always_success   ? 2
                               : o == Outcome::always_failure ? 1
                                                              : 0;
      if (dead > 0 && dead < node.children.size())
        c_.add(rules::dead_children, node.children[dead].where,
               fmt::format("this {} branch of IfThenElse is never ticked: the condition {} "
                           "always {}",
                           dead == 1 ? "then" : "else", ticked(node.children[0].type),
                           o == Outcome::always_success ? "succeeds" : "fails"),
               "remove the dead branch, or use a real condition");
      return;
    }
    const bool sequence = is_sequence_like(kind), fallback = is_fallback_like(kind);
    if (!sequence && !fallback) return;
    const Outcome ends = sequence ? Outcome::always_failure : Outcome::always_success;
    for (std::size_t i = 0; i + 1 < node.children.size(); ++i) {
      if (outcome(node.children[i], 0) != ends) continue;
      const std::size_t dead = node.children.size() - i - 1;
      c_.add(rules::dead_children, node.children[i + 1].where,
             fmt::format("{} {} of {} after {} (line {}) {} never ticked: {} always {}", dead,
                         dead == 1 ? "child" : "children", ticked(node.type),
                         ticked(node.children[i].type), node.children[i].where.line,
                         dead == 1 ? "is" : "are", ticked(node.children[i].type),
                         ends == Outcome::always_success ? "succeeds" : "fails"),
             "remove the dead children, or the node that ends the " +
                 std::string(sequence ? "sequence" : "fallback"));
      return;
    }
  }

  TreeLintContext& c_;
  mutable std::map<const tree::BehaviorTree*, Outcome> tree_outcomes_;
  bool depth_reported_ = false;
};

}  // namespace

void check_nodes(TreeLintContext& context) {
  NodeChecks(context).run();
}

}  // namespace btcheck::verify::detail
