// A tree compiled for the engine: nodes in a flat array (pre-order, children by index), their
// constant parameters, the memory layout of a run's configuration, blackboard slots with
// scopes resolved, and API calls bound to ground actions and conditions.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "btcheck/sim/node_kind.hpp"
#include "btcheck/sim/options.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/script.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::sim {

// A leaf whose tick, while no trace is being explained, depends on the world alone: SUCCESS or
// FAILURE by a test (one literal, or a formula), and on SUCCESS an action's unconditional
// effects. A kind declares it from configure() (ConfigureContext::set_immediate) when its
// tick() computes exactly that; the engine and the controls of the Sequence family then
// evaluate the leaf in their own loop, without calling its functions or pushing it on the
// stack. While the test's atoms are unknown, or the leaf is RUNNING, or a trace asks for
// failure reasons, the kind's tick() runs as usual. Declaring nothing is always correct.
struct ImmediateLeaf {
  AtomId atom = -1;                // the test is this atom (negated: its negation), or else
  bool negated = false;            // ... the formula below
  FormulaId formula = kNoFormula;  // kNoFormula: true
  Status if_true = Status::success;
  Status if_false = Status::failure;
  int32_t action = -1;  // a ground action whose effects (all unconditional) apply when true
};

struct CompiledNode {
  const NodeKind* kind = nullptr;
  bool immediate = false;      // `test` applies
  int32_t children_begin = 0;  // into CompiledTree::child_nodes
  int32_t child_count = 0;
  int32_t slots_begin = 0;  // into the configuration's slot region
  int32_t slot_count = 0;
  int32_t params_begin = 0;  // into CompiledTree::params
  int32_t param_count = 0;
  int32_t parent = -1;
  ImmediateLeaf test;
};

// What reports say about a node.
struct NodeInfo {
  std::string type;   // "Sequence", "pick"
  std::string label;  // "pick(cup, table)" for API calls, else the name attribute or the type
  std::string path;   // "Main/Sequence/Fallback[2]/pick"
  std::string tree_id;
  SourceLocation where;
  SourceLocation code_where;  // tree::Node::code_where: its place in a JSON answer's code
  bool is_action = false;
  bool is_condition = false;
  int ground = -1;  // ground action / condition id (static binding), else -1
};

// Where a node is, as reports name it: "plan.py:4:12", or for code inside a JSON answer "line 4
// of the code (answer.json:1:1790)".
std::string place_of(const NodeInfo& info);

// An API call whose arguments come from the blackboard: resolved when ticked.
struct DynamicCall {
  bool is_action = false;
  int api = -1;                     // index into Domain::actions / conditions / predicates
  bool predicate = false;           // a PDDL predicate used as a condition
  std::vector<int32_t> arg_slot;    // blackboard slot per parameter, -1 for a constant
  std::vector<int32_t> arg_object;  // constant object per parameter
  std::vector<std::string> param_types;
  std::map<std::vector<int>, int> ground;  // object ids -> ground action / condition
};

// What an action writes into the blackboard when it succeeds (domain::FreePort::writes): per
// written port, the entry's slot and the value ids the environment chooses among.
struct OutputWrite {
  int32_t slot = -1;
  std::vector<int32_t> values;
};

// Blackboard slot values below 0 hold no value (SetBlackboard, leaves.cpp): never written
// since the tree was loaded; a literal written while the entry was untyped (it stores nothing);
// removed by UnsetBlackboard (the entry no longer exists).
constexpr int32_t kEntryNeverWritten = -1;
constexpr int32_t kEntryEmptiedByUntypedWrite = -2;
constexpr int32_t kEntryRemoved = -3;
// The memory slot of a node watching an entry (SkipUnlessUpdated, ...) once the entry was
// written since the node last looked (entry_updated_nodes.cpp; Engine::note_written).
constexpr int32_t kEntryUpdated = 2;

// A script of the tree (a Script's code, a pre/post-condition attribute): parsed, with the
// blackboard slot of each name it uses (Script::names()).
struct CompiledScript {
  Script program;
  std::vector<int32_t> slots;
  std::string text;
};

struct CompiledTree {
  std::vector<CompiledNode> nodes;
  std::vector<int32_t> child_nodes;
  std::vector<int32_t> params;
  std::vector<NodeInfo> info;
  int32_t root = 0;
  int32_t slot_count = 0;
  std::vector<int32_t> timer_slots;  // slots that the simulated clock counts down
  int32_t max_depth = 1;

  // Blackboard: slot names ("Main:target", "Fetch#1:item") and initial values.
  std::vector<std::string> blackboard_names;
  std::vector<int32_t> blackboard_init;  // value id, -1 when unset
  // Whether the entry exists before anything writes it (BT.CPP creates the entries that ports
  // and SubTree remappings name when it loads the tree, and the application's): a script's
  // `=` on an entry that does not exist is an error, `:=` creates it.
  std::vector<uint8_t> blackboard_declared;
  // Value table: every typed value a blackboard slot holds (the literals of the tree and the
  // task, and what scripts compute while a run ticks); with its object id or -1.
  std::shared_ptr<ValueTable> values;
  std::vector<DynamicCall> dynamic_calls;
  std::vector<std::vector<OutputWrite>> output_writes;  // per action node that writes
  // Per blackboard slot: the memory slots (absolute) of the nodes that watch the entry.
  std::vector<std::vector<int32_t>> entry_watchers;
  std::vector<CompiledScript> scripts;

  int tick_period_ms = 100;
  const GroundProblem* problem = nullptr;
  std::shared_ptr<const ReplanTable> replan;  // CompileOptions::replan
};

// Compiles the main tree of `document` (SubTrees expanded, each instance with its own memory)
// against the problem's domain. Unknown node types, unknown APIs, missing or unknown ports and
// objects of the wrong type are InputErrors at the node's location, with a did-you-mean.
CompiledTree compile_tree(const tree::TreeDocument& document, GroundProblem& problem,
                          const NodeKindRegistry& registry, const CompileOptions& options = {});

// Throws InputError at the declaration when a condition, action or (with predicates usable as
// conditions) predicate of `domain` is named like a node kind of `registry`, ignoring case
// (PDDL names are case-insensitive): a leaf <Sequence/> or <sequence/> would silently mean
// one of the two. compile_tree checks it; lint and convert call it for domains alone.
void check_api_names_against_node_kinds(const domain::Domain& domain,
                                        const NodeKindRegistry& registry);

// Throws InputError at the declaration when a control or decorator node that `domain`
// declares (domain::CustomNode) is named like a built-in kind, or its stages name kinds the
// simulator does not implement, put a control or leaf where a decorator must be, or set ports
// the kinds do not have. compile_tree checks it; lint calls it for domains alone.
void check_custom_nodes(const domain::Domain& domain, const NodeKindRegistry& registry);

// What a node kind's configure() sees while its node is compiled.
class ConfigureContext {
 public:
  virtual ~ConfigureContext() = default;
  virtual const tree::Node& node() const = 0;
  virtual const NodeKind& kind() const = 0;
  virtual int child_count() const = 0;
  // The port's text as written, or its default from the kind's PortSpec, or nullptr.
  virtual const std::string* port(const std::string& name) const = 0;
  virtual SourceLocation port_location(const std::string& name) const = 0;
  virtual int tick_period_ms() const = 0;
  virtual const CompileOptions& options() const = 0;
  virtual const GroundProblem& problem() const = 0;
  // A domain leaf (@action, @condition): the ground action or condition it calls, or (with
  // blackboard arguments) its index in CompiledTree::dynamic_calls; both -1 for other kinds.
  struct BoundCall {
    int32_t ground = -1;
    int32_t dynamic_call = -1;
    int32_t output_writes = -1;  // index into CompiledTree::output_writes, or -1
  };
  virtual BoundCall bound_call() const = 0;
  // Blackboard slot of `key` in this node's scope (created on first use). A slot a script
  // names (`declared` false) exists only once something writes it.
  virtual int32_t blackboard_slot(const std::string& key, bool declared = true) = 0;
  virtual int32_t value_id(const std::string& literal) = 0;
  virtual int32_t typed_value_id(const ScriptValue& value) = 0;
  // Parses the script in port `name` (an InputError at the port when it does not parse) and
  // returns its index in CompiledTree::scripts.
  virtual int32_t script(const std::string& name) = 0;
  virtual void set_params(std::vector<int32_t> params) = 0;
  // Declares `count` memory slots; the ones listed in `timers` are counted down by the clock.
  virtual void declare_slots(int32_t count, std::vector<int32_t> timers = {}) = 0;
  // Memory slot `own_slot` of this node (declared before) becomes kEntryUpdated whenever the
  // blackboard entry `entry` is written (Engine::note_written).
  virtual void watch_entry(int32_t entry, int32_t own_slot) = 0;
  // Whether the run starts with the entry set (the task's blackboard, a SubTree's literal
  // remapping): BT.CPP's Blackboard::set gave it a sequence id above 0.
  virtual bool entry_initially_set(int32_t entry) const = 0;
  // Declares this leaf immediate (see ImmediateLeaf): only for a kind whose tick() returns
  // exactly what the test says whenever it is decided and no trace is explained.
  virtual void set_immediate(const ImmediateLeaf& leaf) = 0;
  [[noreturn]] virtual void fail(const SourceLocation& where, const std::string& message) = 0;

  // Helpers over port(): parse with BehaviorTree.CPP's conversions, failing with a message.
  int64_t integer_port(const std::string& name);
  bool boolean_port(const std::string& name);
  // A NodeStatus port (Precondition's `else`, the Loop nodes' `if_empty`): SUCCESS, FAILURE,
  // RUNNING or SKIPPED.
  Status status_port(const std::string& name);
  // Milliseconds to ticks of the simulated clock, rounded up.
  int32_t ticks_of_ms(int64_t ms) const;
  // A non-negative milliseconds port (Sleep's msec, Timeout's msec, Delay's delay_msec) as
  // ticks of the simulated clock; 0 stays 0.
  int32_t duration_port_ticks(const std::string& name);
  // If the port is a blackboard reference "{key}", the key; else empty.
  static std::string blackboard_key(const std::string& text);
};

}  // namespace btcheck::sim
