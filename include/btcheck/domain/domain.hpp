// The domain model: "API effect annotations" — what each condition of a robot API library tests,
// what each action needs and changes — and the tasks (objects, initial state, uncertainty, goal)
// that trees are simulated against. Readers fill it (json.hpp, pddl.hpp, bddl.hpp, besim.hpp,
// each from text), load.hpp reads files and picks the reader, validate() checks what they
// read, and the simulator grounds it. Everything here is plain data with source locations.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::domain {

struct TypeDecl {
  std::string name;
  std::string parent;  // empty: a root type ("object" is the implicit root)
  SourceLocation where;
};

struct Parameter {
  std::string name;  // without PDDL's leading '?'
  std::string type;  // "object" when untyped
  SourceLocation where;
};

// A port of a condition or action that is not a task object: a free string or number (Nav2's
// `planner_id`, `error_code_id`), read or written by the real node. The simulator accepts it
// on the tree's node whatever its value, and it does not change the world (docs/nav2.md).
struct FreePort {
  std::string name;
  std::string direction;  // "input", "output" or "inout"
  std::string description;
  SourceLocation where;
  // An output port's values (JSON `writes`): what the action writes into the `{key}` the tree
  // gives the port when it succeeds. One value is written as is; with several, the
  // environment chooses (a detector that may find the cup or the mug). Literals: a value that
  // names a task object is that object for the calls that read the entry. Empty: not written.
  std::vector<std::string> writes;
  SourceLocation writes_at;
};

struct ObjectDecl {
  std::string name;
  std::string type;  // "object" when untyped
  SourceLocation where;
};

struct Predicate {
  std::string name;
  std::vector<Parameter> params;
  std::string description;
  SourceLocation where;
  // Not empty: a *type trait*, a unary predicate that holds exactly for the objects of these
  // types (or their subtypes) and never changes — `openable` for cabinets and fridges. Types
  // form a tree, so an oven cannot be both an `openable` and a `heat_source` type; traits say
  // such things. The types need not be declared: a BDDL activity declares its synsets itself.
  // No effect may change a trait and a task may not set one.
  std::vector<std::string> true_for_types;
  // A motion-level fact (a planned grasp or pose that still fits): the generator assumes it
  // true in the state it plans from, checks it at action level and leaves it to the actions'
  // recoveries (docs/generate.md). JSON `"geometric": true`.
  bool geometric = false;

  bool is_trait() const { return !true_for_types.empty(); }
  // Whether the trait holds for an object of `type` (false for predicates that are no trait).
  bool trait_holds_for(const std::string& type, const struct Domain& domain) const;
};

// A term inside a formula or effect: a variable (an API parameter, a quantified or forall
// variable) or a constant (an object name).
struct Term {
  enum class Kind { variable, constant };
  Kind kind = Kind::constant;
  std::string name;  // variables without '?'
  SourceLocation where;

  static Term variable(std::string n, SourceLocation w = {}) {
    return {Kind::variable, std::move(n), std::move(w)};
  }
  static Term constant(std::string n, SourceLocation w = {}) {
    return {Kind::constant, std::move(n), std::move(w)};
  }
};

// A first-order formula over the finite object set.
//   atom:     predicate(args)
//   equal:    args[0] == args[1]
//   not/and/or/imply: over children (imply has exactly two)
//   forall/exists: over `variables` (typed), body = children[0]
//   at_most / at_least: the number of bindings of `variables` that satisfy children[0]
//            is <= / >= `bound` (capacity limits such as "two grippers hold at most two things")
struct Formula {
  enum class Kind {
    truth,
    falsity,
    atom,
    equal,
    negation,
    conjunction,
    disjunction,
    implication,
    forall,
    exists,
    at_most,
    at_least
  };
  Kind kind = Kind::truth;
  std::string predicate;             // atom
  std::vector<Term> args;            // atom, equal
  std::vector<Formula> children;     // connectives and quantifier bodies
  std::vector<Parameter> variables;  // quantifiers and counting
  int bound = 0;                     // at_most, at_least
  SourceLocation where;

  static Formula truth() { return {}; }
  bool is_truth() const { return kind == Kind::truth; }
};

struct AtomTemplate {
  std::string predicate;
  std::vector<Term> args;
  SourceLocation where;
};

// One effect: `forall variables: when condition: add / delete`. An unconditional effect has
// condition truth and no variables. All conditions of an action's effects are evaluated in the
// state before the action (PDDL semantics); deletes are applied before adds.
struct Effect {
  std::vector<Parameter> forall;  // variables quantified over the effect
  Formula condition;              // truth when unconditional
  std::vector<AtomTemplate> add;
  std::vector<AtomTemplate> del;
  SourceLocation where;
};

// An alternative result the environment may choose instead of the action's success: the
// action returns FAILURE and these effects apply.
struct FailureOutcome {
  std::string name;
  std::string description;
  std::vector<Effect> effects;
  SourceLocation where;
  // The environment can choose the outcome only when this holds as the action finishes
  // (truth: always): a fault that arrived while the action ran (docs/domain-format.md).
  Formula when = Formula::truth();
};

struct Condition {
  std::string name;
  std::string description;
  std::vector<Parameter> params;
  Formula formula;
  SourceLocation where;
  // False for a name known only from a library without semantics (a BeSimulator task,
  // docs/besim-import.md): its `formula` is then meaningless, and the simulator refuses it.
  bool annotated = true;
  std::vector<FreePort> ports = {};  // ports that are not task objects
  // A skeleton entry `btcheck init` wrote (JSON `"draft": true`): it simulates, but says
  // nothing yet about the real node; `api` lists it and `lint --domain` warns (BT041).
  bool draft = false;
};

// A call of an action inside another action's recovery or decomposition, e.g.
// `(detect_pose ?drink)`: the callee's arguments are the caller's parameters or constants.
struct ActionCall {
  std::string action;
  std::vector<Term> args;
  SourceLocation where;
};

struct Action {
  std::string name;
  std::string description;
  std::vector<Parameter> params;
  Formula precondition;  // truth when none
  std::vector<Effect> effects;
  int duration_ticks = 0;  // ticks the action returns RUNNING before it finishes
  std::vector<FailureOutcome> failure_outcomes;
  SourceLocation where;
  // False when nothing says what the action needs and changes (see Condition::annotated).
  bool annotated = true;
  // What a generated behaviour tree runs when the precondition does not hold (the TAMP
  // paper's `ReplanMotion` for Pick): alternatives tried in order, each a sequence of calls.
  std::vector<std::vector<ActionCall>> recovery;
  // The primitive actions that carry the action out, in order (the paper's Pick: move the arm
  // to the grasp, close the gripper, move the arm home); empty: the action itself.
  std::vector<ActionCall> decomposition;
  // Run only inside a recovery or decomposition: the planner does not use it.
  bool primitive = false;
  std::vector<FreePort> ports = {};  // ports that are not task objects
  bool draft = false;                // see Condition::draft
};

// A control or decorator node of the application that a domain declares (JSON `nodes`): it
// behaves as a chain of built-in kinds, outermost first, each a decorator except the last,
// which is a control or decorator and takes the node's children. A chain of one is an alias
// (`PipelineSequence` under another name). Each stage's port values are literals, or `$port`
// for the declared node's own port as the tree writes it (docs/domain-format.md "node"). The
// simulator checks the kinds against its manifest, since this module does not know it.
struct NodeStage {
  std::string kind;
  std::vector<std::pair<std::string, std::string>> ports;  // the kind's port, its value
  SourceLocation where;
};
struct NodePort {
  std::string name;
  std::string default_value;
  bool has_default = false;
  std::string description;
  SourceLocation where;
};
struct CustomNode {
  std::string name;
  std::string description;
  std::vector<NodePort> ports;
  std::vector<NodeStage> stages;
  SourceLocation where;
  bool draft = false;  // see Condition::draft

  const NodePort* find_port(std::string_view port_name) const;
};

// Something the environment may do between two ticks when its guard holds, at most
// `max_occurrences` times in a run (per grounding).
struct ExogenousEvent {
  std::string name;
  std::string description;
  std::vector<Parameter> params;
  Formula guard;
  std::vector<Effect> effects;
  int max_occurrences = 1;
  SourceLocation where;
};

// A query API (Code-BT): a function whose call names an object, used only as an argument of a
// condition or action call, e.g. `go_to(locate("table"))`. It does not act on the world: the
// converter replaces the call by the object it names. Its parameters are strings (what the
// LLM writes); `answers` maps the first argument to the object it names, and an argument not
// listed there names the object of that name. The object must have type `returns`.
struct Query {
  std::string name;
  std::string description;
  std::vector<Parameter> params;
  std::string returns = "object";
  std::map<std::string, std::string> answers;
  SourceLocation where;
};

struct Domain {
  std::string name;
  std::string description;
  std::vector<TypeDecl> types;
  std::vector<ObjectDecl> constants;
  std::vector<Predicate> predicates;
  std::vector<Condition> conditions;
  std::vector<Action> actions;
  std::vector<ExogenousEvent> events;
  std::vector<Query> queries;
  std::vector<CustomNode> nodes;
  std::string source_file;
  std::vector<std::string> also_read;  // other files it was built from (an annotated BeSim task)
  // PDDL: every predicate is also usable as a condition testing that atom (the binding rule).
  bool predicates_are_conditions = false;
  // What the reading found that leaves the domain usable, located in its files: keys of a
  // BeSimulator task that its format does not have (BT034 warnings), annotations that the
  // task does not use (BT035 notes). `btcheck lint` reports them as findings, the other
  // commands print the warnings on stderr (docs/besim-import.md).
  std::vector<Diagnostic> notices;

  const Predicate* find_predicate(const std::string& name) const;
  const Condition* find_condition(const std::string& name) const;
  const Action* find_action(const std::string& name) const;
  const Query* find_query(const std::string& name) const;
  const CustomNode* find_node(std::string_view name) const;
  const TypeDecl* find_type(const std::string& name) const;
  // True when `type` is `ancestor` or derives from it ("object" is everyone's ancestor).
  bool is_subtype(const std::string& type, const std::string& ancestor) const;
  std::vector<std::string> api_names() const;  // conditions, actions (and predicates if PDDL)
};

// A ground atom as written in a task: predicate and object names.
struct GroundAtom {
  std::string predicate;
  std::vector<std::string> args;
  SourceLocation where;

  bool operator==(const GroundAtom& o) const { return predicate == o.predicate && args == o.args; }
  bool operator<(const GroundAtom& o) const {
    return predicate != o.predicate ? predicate < o.predicate : args < o.args;
  }
};

// "(detect_pose ?drink)": a call as the domain writes it.
std::string to_string(const ActionCall& call);

// "(pred a b)" — PDDL syntax, used in messages, traces and the CLI's --vary.
std::string to_string(const GroundAtom& atom);

struct Task {
  std::string name;
  std::string description;
  std::vector<ObjectDecl> objects;
  std::vector<GroundAtom> init;                 // true initially (closed world: others false)
  std::vector<GroundAtom> unknown;              // free: both values enumerated
  std::vector<std::vector<GroundAtom>> one_of;  // exactly one atom of each group is true
  // Atoms `btcheck simulate --perturb` flips during a run (docs/domain-format.md, Tasks).
  std::vector<GroundAtom> perturbable;
  Formula goal;
  std::map<std::string, std::string> blackboard;  // initial blackboard values of the main tree
  // The entries of `blackboard` written as JSON numbers: the application set a number (a
  // script computes with it), not a string.
  std::set<std::string> blackboard_numbers;
  std::string source_file;
  std::vector<std::string> also_read;  // other files it was built from (an overlay's BDDL file)
  SourceLocation where;
};

// Checks names, arities and types of everything in `domain` (and `task`), throwing InputError
// with the location and a did-you-mean on the first problem found.
void validate(const Domain& domain);
void validate(const Task& task, const Domain& domain);

// A domain together with one task of it: tasks that extend their domain (a BEHAVIOR-1K
// activity declares its objects' types) come with the domain they extend (load.hpp).
struct DomainAndTask {
  Domain domain;
  Task task;
};

// PDDL-syntax fragments, shared by the PDDL and JSON readers; `start` is the location of
// text[0] (the JSON reader passes the position of the string's first character).
// Formulas: (and ..) (or ..) (not ..) (imply a b) (= ?a ?b) (forall (?x - t) f) (exists ..)
// and the counting extension (at-most K (?x - t ...) f) / (at-least K (...) f).
// Effects: (and ..) (not atom) atom (when f e) (forall (?x - t) e).
Formula parse_formula_text(std::string_view text, const SourceLocation& start);
std::vector<Effect> parse_effect_text(std::string_view text, const SourceLocation& start);

// Parses a list of ground atoms in PDDL syntax, e.g. "(at cup a) (at cup b)" (the CLI's
// --oneof); an empty or unbalanced list is an InputError at `where`.
std::vector<GroundAtom> parse_ground_atom_list(const std::string& text,
                                               const SourceLocation& where);

// Parses one ground atom in PDDL syntax, e.g. "(door-open)" or "(at robot kitchen)".
GroundAtom parse_ground_atom(const std::string& text, const SourceLocation& where);

// The help of the simulator's refusal of `names` unannotated APIs of BeSimulator task
// `library`: an annotation file gives them their semantics (docs/besim-import.md).
std::string annotation_help(const std::string& library, std::size_t names);

}  // namespace btcheck::domain
