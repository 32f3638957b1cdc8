// The manifest's registry, its value types and its markdown table (node_kind.hpp). The kinds
// themselves are declared in controls.cpp, decorators.cpp and leaves.cpp.
#include "btcheck/sim/node_kind.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>

#include <fmt/format.h>

#include "btcheck/tree/tree.hpp"

namespace btcheck::sim {

std::string_view to_string(NodeCategory category) {
  switch (category) {
    case NodeCategory::control:
      return "control";
    case NodeCategory::decorator:
      return "decorator";
    case NodeCategory::action:
      return "action";
    case NodeCategory::condition:
      return "condition";
    case NodeCategory::subtree:
      return "subtree";
  }
  return "node";
}

namespace {

template <typename Value>
bool is_whole(std::string_view text) {
  Value value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

bool converts_to(std::string_view text, PortType type) {
  switch (type) {
    case PortType::integer:
      return is_whole<std::int64_t>(text);
    case PortType::unsigned_integer:
      return is_whole<std::uint64_t>(text);
    case PortType::number:
      return is_whole<double>(text);
    case PortType::boolean:
      return tree::parse_btcpp_bool(text).has_value();
    case PortType::status:
      for (std::string_view s : {"SUCCESS", "FAILURE", "RUNNING", "SKIPPED", "IDLE"})
        if (text == s) return true;
      return false;
    case PortType::text:
    case PortType::key:
      return true;
  }
  return true;
}

std::string_view to_string(PortType type) {
  switch (type) {
    case PortType::integer:
      return "integer";
    case PortType::unsigned_integer:
      return "non-negative integer";
    case PortType::boolean:
      return "boolean (true/false)";
    case PortType::number:
      return "number";
    case PortType::status:
      return "node status (SUCCESS, FAILURE, RUNNING, SKIPPED)";
    case PortType::text:
      return "string";
    case PortType::key:
      return "blackboard key";
  }
  return "value";
}

const PortSpec* NodeKind::find_port(std::string_view port) const {
  for (const PortSpec& spec : ports)
    if (spec.name == port) return &spec;
  return nullptr;
}

NodeKindRegistry NodeKindRegistry::builtin() {
  return builtin_node_kinds();
}

const NodeKindRegistry& builtin_node_kinds() {
  static const NodeKindRegistry registry = [] {
    NodeKindRegistry r;
    register_control_nodes(r);
    register_decorator_nodes(r);
    register_leaf_nodes(r);
    register_script_nodes(r);
    register_tamp_nodes(r);
    register_nav2_nodes(r);
    register_entry_updated_nodes(r);
    return r;
  }();
  return registry;
}

void NodeKindRegistry::add(NodeKind kind) {
  auto shared = std::make_shared<const NodeKind>(std::move(kind));
  auto [it, added] = kinds_.try_emplace(shared->name, shared);
  if (!added) {
    std::replace(ordered_.begin(), ordered_.end(), it->second, shared);
    it->second = shared;
    return;
  }
  ordered_.push_back(std::move(shared));
}

const NodeKind* NodeKindRegistry::find(std::string_view name) const {
  auto it = kinds_.find(name);
  return it == kinds_.end() ? nullptr : it->second.get();
}

const NodeKind* NodeKindRegistry::find_in_format(std::string_view name, bool v3_file) const {
  const NodeKind* kind = find(name);
  if (!kind || name.starts_with('@') || !kind->in_format(v3_file)) return nullptr;
  return kind;
}

const NodeKind* NodeKindRegistry::find_simulated(std::string_view name) const {
  const NodeKind* kind = find(name);
  return kind && kind->simulated() ? kind : nullptr;
}

std::vector<std::string> NodeKindRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, kind] : kinds_)
    if (name[0] != '@' && kind->simulated()) out.push_back(name);
  return out;
}

namespace {

std::string children_cell(const NodeKind& kind) {
  if (kind.category == NodeCategory::subtree) return "0 (the tree it names)";
  if (kind.max_children < 0) return fmt::format("{}+", kind.min_children);
  if (kind.min_children == kind.max_children) return std::to_string(kind.min_children);
  return fmt::format("{}–{}", kind.min_children, kind.max_children);
}

std::string port_cell(const PortSpec& port) {
  std::string cell = fmt::format("`{}`", port.name);
  if (port.direction == PortDirection::output) cell += " (out)";
  if (port.direction == PortDirection::inout) cell += " (in/out)";
  cell += fmt::format(": {}", to_string(port.type));
  if (port.required) cell += ", required";
  if (!port.default_value.empty()) cell += fmt::format(", default `{}`", port.default_value);
  return cell;
}

std::string formats_cell(const NodeKind& kind) {
  std::vector<std::string> formats;
  if (kind.formats.v3) {
    std::string v3 = "3";
    for (const V3Name& name : kind.formats.v3_names)
      v3 += fmt::format(" ({} `{}`)", name.written ? "as" : "also", name.name);
    formats.push_back(std::move(v3));
  }
  if (kind.formats.v4) formats.emplace_back("4");
  return fmt::format("{}", fmt::join(formats, ", "));
}

std::string traits_cell(const NodeKind& kind) {
  std::vector<std::string_view> traits;
  if (kind.traits.reactive) traits.push_back("reactive");
  if (kind.traits.memory) traits.push_back("memory");
  if (kind.traits.may_return_running) traits.push_back("may return RUNNING");
  switch (kind.traits.result) {
    case ResultRule::always_success:
      traits.push_back("always SUCCESS");
      break;
    case ResultRule::always_failure:
      traits.push_back("always FAILURE");
      break;
    case ResultRule::inverts_child:
      traits.push_back("inverts");
      break;
    case ResultRule::sequence:
      traits.push_back("sequence");
      break;
    case ResultRule::fallback:
      traits.push_back("fallback");
      break;
    case ResultRule::varies:
      break;
  }
  return traits.empty() ? std::string("—") : fmt::format("{}", fmt::join(traits, ", "));
}

}  // namespace

std::string node_kinds_markdown(const NodeKindRegistry& registry) {
  std::string out =
      "| Node | Category | Children | Ports | Formats | Traits | Simulated | What it does |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const auto& kind : registry.kinds()) {
    if (kind->name.starts_with('@')) continue;
    std::vector<std::string> ports;
    for (const PortSpec& port : kind->ports)
      ports.push_back(port_cell(port));
    if (ports.empty()) ports.emplace_back("—");
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} |\n", kind->name,
                       to_string(kind->category), children_cell(*kind), fmt::join(ports, "; "),
                       formats_cell(*kind), traits_cell(*kind), kind->simulated() ? "yes" : "no",
                       kind->description);
  }
  return out;
}

}  // namespace btcheck::sim
