// Node kinds: the manifest of everything a tree can be built from. Each kind is declared once,
// beside its semantics, in its family's file (controls.cpp, decorators.cpp, leaves.cpp): what
// it is (category, child counts, ports with their value types, the BehaviorTree.CPP formats
// and names that have it, its doc line, the traits the verifier reasons with) and, when the
// simulator implements it, its behaviour as three resumable functions, so the engine can stop
// in the middle of a tick (to split an unknown atom or let the environment choose) and
// continue from a copy. The simulator, the verifier, the code writer, `btcheck api --nodes`
// and the table in docs/bt-semantics.md all read it; adding a kind touches no engine code.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::sim {

// BehaviorTree.CPP's NodeStatus.
enum class Status : uint8_t { idle = 0, running = 1, success = 2, failure = 3, skipped = 4 };
std::string_view to_string(Status status);

// BehaviorTree.CPP's NodeType (a subtree is a decorator for the engine: it ticks its tree).
enum class NodeCategory : uint8_t { control, decorator, action, condition, subtree };
std::string_view to_string(NodeCategory category);  // "control", ...
inline bool is_leaf(NodeCategory category) {
  return category == NodeCategory::action || category == NodeCategory::condition;
}

// What a kind's tick/resume function asks the engine to do next.
struct Step {
  // abort: BehaviorTree.CPP would throw from tickOnce here (e.g. IfThenElse with a SKIPPED
  // condition); the run ends as bad_logic with the reason the node reported.
  enum class Kind : uint8_t { finish, tick_child, split, choose, abort };
  Kind kind = Kind::finish;
  Status status = Status::idle;  // finish
  int32_t value = 0;             // tick_child: child position; split: variable; choose: options

  static constexpr Step finish(Status s) { return {Kind::finish, s, 0}; }
  static constexpr Step tick_child(int32_t position) {
    return {Kind::tick_child, Status::idle, position};
  }
  static constexpr Step split(int32_t variable) { return {Kind::split, Status::idle, variable}; }
  static constexpr Step choose(int32_t options) { return {Kind::choose, Status::idle, options}; }
  static constexpr Step abort() { return {Kind::abort, Status::idle, 0}; }
};

class NodeContext;       // engine.hpp: what a running node can see and do
class ConfigureContext;  // compiled_tree.hpp: what a node can see while its tree is compiled

// The value a port takes, as BehaviorTree.CPP's convertFromString reads its text.
enum class PortType : uint8_t {
  integer,           // std::from_chars of an integer: "3", "-1"
  unsigned_integer,  // the same, not negative (milliseconds)
  boolean,           // true/false (any case), 1/0
  number,            // a double
  status,            // a NodeStatus name: SUCCESS, FAILURE, RUNNING, SKIPPED, IDLE
  text,              // anything (strings, scripts, enum names)
  key,               // a blackboard entry's name (braces optional)
};
// Whether `text` converts to `type` the way BT.CPP's convertFromString would.
bool converts_to(std::string_view text, PortType type);
std::string_view to_string(PortType type);  // "integer", "blackboard key", ...

enum class PortDirection : uint8_t { input, output, inout };

struct PortSpec {
  std::string name;
  PortType type = PortType::text;
  PortDirection direction = PortDirection::input;
  bool required = false;
  std::string default_value;  // used when the port is not written (empty: none)
  std::string description;
  // The node writes the port: a literal there is an entry's name only for `key` ports.
  bool writes() const { return direction != PortDirection::input; }
};

// What a node returns whatever the world does, as the verifier's outcome analysis (BT020)
// reads it.
enum class ResultRule : uint8_t {
  varies,          // depends on the world, the blackboard or children in ways not followed
  always_success,  // a leaf: always; a decorator: once it has its child
  always_failure,
  inverts_child,  // Inverter
  sequence,       // fails when a child always fails, succeeds when all always succeed
  fallback,       // the other way round
};

struct NodeTraits {
  ResultRule result = ResultRule::varies;
  // Re-ticks its children from the first on every tick and halts the others when one is
  // RUNNING (ReactiveSequence, ReactiveFallback): BT019 warns of two asynchronous children.
  bool reactive = false;
  // Resumes at the child it stopped at, also after a halt (SequenceWithMemory).
  bool memory = false;
  // Returns RUNNING of its own accord, with no RUNNING child (a timer, a yield, a success
  // turned into RUNNING): BT019 counts a child with it, or one below, as asynchronous.
  bool may_return_running = false;
  // BT.CPP's controls and decorators call setStatus(RUNNING) when ticked; since SKIPPED is
  // never stored, a node that then returns SKIPPED stays RUNNING. The engine reproduces that
  // for kinds with this flag (set after tick() has read the previous status).
  bool marks_running_on_tick = false;
};

// A format-3 name of a kind, and what the verifier says when a format-4 file writes it.
struct V3Name {
  std::string name;        // "SequenceStar"
  std::string why_not_v4;  // "`SequenceStar` is the format-3 name"
  bool written = true;     // the name the format-3 writer uses (false: only read)
};

// Which BehaviorTree.CPP formats (XML `BTCPP_format`, library 3.8 / 4.10) register the kind.
struct Formats {
  bool v3 = true;
  bool v4 = true;
  std::vector<V3Name> v3_names;  // format-3 names that differ from the kind's name
  // A format-3 kind that format 4 dropped: what to write instead, and why.
  std::string v4_instead;
  std::string why_not_v4;
};

struct NodeKind {
  std::string name;  // the format-4 name (format-3 files are read with it too)
  NodeCategory category = NodeCategory::action;
  std::vector<PortSpec> ports;
  int min_children = 0;
  int max_children = 0;  // -1: unbounded
  std::string description;
  Formats formats;
  NodeTraits traits;  // next to the behaviour: the engine reads both on every tick

  // The behaviour, for the kinds the simulator implements (tick is null for the others).
  // Compile time: reads ports, declares memory, writes the node's constant parameters.
  void (*configure)(ConfigureContext&) = nullptr;
  // Tick: the parent ticks this node. Resume: the child this node asked for returned.
  Step (*tick)(NodeContext&) = nullptr;
  Step (*resume)(NodeContext&, Status child_status) = nullptr;
  // Halt: reset memory and halt running children (the engine then sets the status to IDLE).
  void (*halt)(NodeContext&) = nullptr;
  // For a kind that stops with Step::choose: what option `option` of the environment means
  // ("`pick(cup)` fails with outcome `slip`"), for counterexample traces.
  std::string (*describe_choice)(NodeContext&, int32_t option) = nullptr;

  // Sets the four functions of a simulated kind at once.
  void set_behaviour(void (*configure_fn)(ConfigureContext&), Step (*tick_fn)(NodeContext&),
                     Step (*resume_fn)(NodeContext&, Status), void (*halt_fn)(NodeContext&)) {
    configure = configure_fn;
    tick = tick_fn;
    resume = resume_fn;
    halt = halt_fn;
  }

  bool simulated() const { return tick != nullptr; }
  bool in_format(bool v3_file) const { return v3_file ? formats.v3 : formats.v4; }
  const PortSpec* find_port(std::string_view port) const;
};

class NodeKindRegistry {
 public:
  // The built-in kinds of BehaviorTree.CPP 4.10 and 3.8 (those the simulator does not
  // implement have no behaviour), plus the two domain leaves ("@action", "@condition") the
  // compiler binds API calls to.
  static NodeKindRegistry builtin();

  void add(NodeKind kind);  // replaces a kind of the same name
  // Any kind of the manifest, or a kind of BT.CPP format 3 / 4 (domain leaves excluded).
  const NodeKind* find(std::string_view name) const;
  const NodeKind* find_in_format(std::string_view name, bool v3_file) const;
  // A kind the simulator implements, or nullptr.
  const NodeKind* find_simulated(std::string_view name) const;
  std::vector<std::string> names() const;  // public names of simulated kinds
  // Every kind in the order the families declare them (domain leaves included).
  const std::vector<std::shared_ptr<const NodeKind>>& kinds() const { return ordered_; }

 private:
  std::map<std::string, std::shared_ptr<const NodeKind>, std::less<>> kinds_;
  std::vector<std::shared_ptr<const NodeKind>> ordered_;
};

// The kinds of the built-in families (one file each), built once; the compiled nodes of every
// tree point into it.
const NodeKindRegistry& builtin_node_kinds();

// Registration functions of the built-in families.
void register_control_nodes(NodeKindRegistry& registry);
void register_decorator_nodes(NodeKindRegistry& registry);
void register_leaf_nodes(NodeKindRegistry& registry);
// BehaviorTree.CPP's scripting: Script, ScriptCondition, Precondition, and the hidden decorator
// `@scripted` that runs a node's pre/post-condition attributes (script_nodes.cpp).
void register_script_nodes(NodeKindRegistry& registry);
// The TAMP paper's task-level node, ReplanTasks (tamp_nodes.cpp; docs/generate.md).
void register_tamp_nodes(NodeKindRegistry& registry);
// Nav2's control and decorator nodes and its PathExpiringTimer (nav2_nodes.cpp; docs/nav2.md).
void register_nav2_nodes(NodeKindRegistry& registry);
// SkipUnlessUpdated, WaitValueUpdate, WasEntryUpdated (entry_updated_nodes.cpp).
void register_entry_updated_nodes(NodeKindRegistry& registry);

// The manifest as the markdown table of docs/bt-semantics.md (and `btcheck api --nodes`):
// one row per public kind, in declaration order.
std::string node_kinds_markdown(const NodeKindRegistry& registry);

}  // namespace btcheck::sim
