// The built-in node types of BehaviorTree.CPP 4.10 and 3.8 as the verifier sees them: category,
// child counts, ports with their types. Facts from docs/bt-semantics.md (sections 2-5), which
// cites the BT.CPP sources. Private to src/verify.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace btcheck::verify::detail {

enum class NodeClass { control, decorator, action, condition, subtree };

enum class ValueType {
  integer,  // std::from_chars of an int: "3", "-1"
  unsigned_integer,
  boolean,  // true/false (any case), 1/0
  number,   // a double
  status,   // a NodeStatus name: SUCCESS, FAILURE, RUNNING, SKIPPED, IDLE
  text,     // anything (strings, scripts, enum names)
  key,      // a blackboard key name (braces optional)
};

struct BuiltinPort {
  std::string_view name;
  ValueType type = ValueType::text;
  bool required = false;
  bool output = false;  // the node writes it: a literal there is a key name only for `key` ports
};

struct BuiltinNode {
  std::string_view name;  // the format-4 name (format-3 files are read with it too)
  NodeClass node_class = NodeClass::action;
  int min_children = 0;
  int max_children = 0;  // -1: unbounded
  std::vector<BuiltinPort> ports;
  bool in_v3 = true;
  bool in_v4 = true;
};

const std::vector<BuiltinNode>& builtin_nodes();
const BuiltinNode* find_builtin(std::string_view name, bool v3_file);

// Attributes BT.CPP 4 accepts on every node (scripting pre/post conditions, Groot metadata).
bool is_reserved_attribute(std::string_view name);

// "SequenceStar" in a format-4 file and the like: the other format's name and what to write
// instead (empty when `type` is no such name).
struct OtherFormatName {
  std::string_view written;
  std::string_view instead;  // empty: the other format has no equivalent
  std::string_view why;
};
const OtherFormatName* other_format_name(std::string_view type, bool v3_file);

// Whether `text` converts to `type` the way BT.CPP's convertFromString would.
bool converts_to(std::string_view text, ValueType type);
std::string_view to_string(ValueType type);

}  // namespace btcheck::verify::detail
