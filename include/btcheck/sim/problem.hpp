// A grounded planning problem: the atoms a simulation can touch, packed as bits; the initial
// state with its uncertain parts as enumeration variables; compiled formulas and effects.
// Grounding is lazy: only atoms that the task, the goal and the grounded API calls of a tree
// mention are created, so a domain with many objects does not cost 2^|atoms|.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "btcheck/domain/domain.hpp"

namespace btcheck::sim {

using AtomId = int32_t;
using FormulaId = int32_t;  // index of a formula's root in GroundProblem::formula_nodes
constexpr FormulaId kNoFormula = -1;

// Kleene three-valued truth, for evaluating formulas over partly unknown initial states.
enum class Truth : uint8_t { false_, true_, unknown };

// One node of a compiled ground formula, stored in prefix order in a flat array: a node's
// children follow it; `size` is the number of array entries of the whole subtree.
struct FormulaNode {
  enum class Op : uint8_t {
    truth,
    falsity,
    atom,
    negation,
    conjunction,
    disjunction,
    at_most,
    at_least
  };
  Op op = Op::truth;
  int32_t arg = 0;       // atom id (atom), bound (at_most / at_least)
  int32_t size = 1;      // entries in this subtree, itself included
  int32_t children = 0;  // number of direct children
};

struct GroundEffect {
  FormulaId condition = kNoFormula;  // kNoFormula: unconditional
  std::vector<AtomId> add;
  std::vector<AtomId> del;
};

// One 64-bit word of the state bits that an effect list changes: the atoms it deletes and the
// atoms it adds there (an atom in both ends true: deletes apply first).
struct WordEdit {
  int32_t word = 0;
  uint64_t del = 0;
  uint64_t add = 0;
};

// The edits of a list of unconditional effects, one per word it touches, in word order.
std::vector<WordEdit> word_edits(const std::vector<GroundEffect>& effects);

struct GroundOutcome {
  std::string name;
  std::vector<GroundEffect> effects;
  FormulaId when = -1;  // -1: always possible
};

// An action applied to concrete objects, e.g. pick(cup, table).
struct GroundAction {
  int action = -1;  // index into Domain::actions
  std::vector<int> args;
  std::string label;  // "pick(cup, table)"
  FormulaId precondition = kNoFormula;
  std::vector<GroundEffect> effects;
  int duration_ticks = 0;
  std::vector<GroundOutcome> failure_outcomes;
  // When no effect has a condition: the effects as word edits (the engine applies them with
  // one mask per word instead of one atom at a time).
  bool unconditional = false;
  std::vector<WordEdit> edits;
};

// A condition applied to concrete objects (or a PDDL predicate used as a condition).
struct GroundCondition {
  std::string label;  // "is_holding(cup)" / "(holding cup)"
  FormulaId formula = kNoFormula;
};

struct GroundEvent {
  int event = -1;  // index into Domain::events
  std::string label;
  FormulaId guard = kNoFormula;
  std::vector<GroundEffect> effects;
  int max_occurrences = 1;
};

// An enumeration variable: a free atom (values false, true) or a one-of group (value i: the
// group's i-th atom is true and the others false).
struct Variable {
  bool group = false;
  std::vector<AtomId> atoms;
  int domain_size() const { return group ? static_cast<int>(atoms.size()) : 2; }
  std::string describe(const class GroundProblem& problem) const;
};

// Calls fn(values) once for each way of picking one value from every list (the first list
// varies fastest): grounding over the objects of each parameter's type. No call when a list is
// empty; one call with no values when there are no lists.
template <typename Fn>
void for_each_combination(const std::vector<std::vector<int>>& choices, Fn&& fn) {
  for (const auto& c : choices)
    if (c.empty()) return;
  std::vector<std::size_t> cursor(choices.size(), 0);
  std::vector<int> values(choices.size());
  for (;;) {
    for (std::size_t i = 0; i < choices.size(); ++i)
      values[i] = choices[i][cursor[i]];
    fn(static_cast<const std::vector<int>&>(values));
    std::size_t i = 0;
    for (; i < cursor.size(); ++i) {
      if (++cursor[i] < choices[i].size()) break;
      cursor[i] = 0;
    }
    if (i == cursor.size()) return;
  }
}

class GroundProblem {
 public:
  // Grounds the task's atoms and goal. API calls are grounded on demand by the tree compiler.
  GroundProblem(const domain::Domain& domain, const domain::Task& task);

  const domain::Domain& domain() const { return *domain_; }
  const domain::Task& task() const { return *task_; }

  // Objects (task objects and domain constants).
  int object_count() const { return static_cast<int>(object_names_.size()); }
  const std::string& object_name(int id) const { return object_names_[id]; }
  const std::string& object_type(int id) const { return object_types_[id]; }
  int find_object(const std::string& name) const;  // -1 when absent
  std::vector<std::string> object_names() const { return object_names_; }
  std::vector<int> objects_of_type(const std::string& type) const;

  // Atoms.
  AtomId intern_atom(int predicate, const std::vector<int>& args);
  AtomId find_atom(const domain::GroundAtom& atom) const;  // -1 when never created
  AtomId intern_atom(const domain::GroundAtom& atom, const SourceLocation& where);
  int atom_count() const { return static_cast<int>(atom_predicate_.size()); }
  std::string atom_text(AtomId atom) const;  // "(at cup table)"
  std::string atom_text(int predicate, const std::vector<int>& args) const;
  int atom_predicate(AtomId atom) const { return atom_predicate_[atom]; }
  // Names of the domain's actions with an effect that can make `atom` true (adds it) or false
  // (deletes it), for hints in failure reasons: the effect's predicate matches, its constant
  // arguments are the atom's objects, and its variables' types admit them. (Preconditions
  // and `when` conditions are not looked at: a hint, not a plan.)
  std::vector<std::string> achievers(AtomId atom, bool make_true) const;

  // Formulas and effects, grounded with a binding of variable names to object ids.
  using Binding = std::vector<std::pair<std::string, int>>;
  FormulaId ground_formula(const domain::Formula& formula, const Binding& binding);
  std::vector<GroundEffect> ground_effects(const std::vector<domain::Effect>& effects,
                                           const Binding& binding);
  const std::vector<FormulaNode>& formula_nodes() const { return formula_nodes_; }

  // API calls; returns an index into actions()/conditions(), creating it on first use.
  int ground_action(int action, const std::vector<int>& args);
  int ground_condition(int condition, const std::vector<int>& args);
  int ground_predicate_condition(int predicate, const std::vector<int>& args);
  const std::vector<GroundAction>& actions() const { return actions_; }
  const std::vector<GroundCondition>& conditions() const { return conditions_; }
  const std::vector<GroundEvent>& events() const { return events_; }

  // Initial state and its uncertainty.
  const std::vector<AtomId>& initially_true() const { return initially_true_; }
  const std::vector<Variable>& variables() const { return variables_; }
  int variable_of_atom(AtomId atom) const {
    return atom < static_cast<AtomId>(atom_variable_.size()) ? atom_variable_[atom] : -1;
  }
  FormulaId goal() const { return goal_; }
  // Product of the variables' domain sizes, saturated at UINT64_MAX.
  uint64_t initial_state_count() const;

  // Adds an unknown atom / a one-of group (the CLI's --vary / --oneof) before compilation.
  void add_unknown(const domain::GroundAtom& atom);
  void add_one_of(const std::vector<domain::GroundAtom>& atoms);

  // Grounding limits, so that hostile domains fail with a message instead of exhausting memory.
  static constexpr std::size_t kMaxAtoms = 1u << 22;
  static constexpr std::size_t kMaxFormulaNodes = 1u << 24;
  static constexpr std::size_t kMaxGroundings = 1u << 20;

 private:
  int predicate_index(const std::string& name, const SourceLocation& where) const;
  void emit_formula(const domain::Formula& formula, Binding& binding);
  bool trait_holds(const domain::Predicate& trait, const std::vector<int>& args) const;
  void add_variable(Variable variable, const SourceLocation& where);
  int resolve_term(const domain::Term& term, const Binding& binding) const;

  const domain::Domain* domain_;
  const domain::Task* task_;
  std::vector<std::string> object_names_;
  std::vector<std::string> object_types_;
  std::unordered_map<std::string, int> object_index_;
  std::unordered_map<std::string, int> predicate_index_;

  std::vector<int> atom_predicate_;
  std::vector<std::vector<int>> atom_args_;
  std::unordered_map<std::string, AtomId> atom_index_;  // key: predicate id + args, packed

  std::vector<FormulaNode> formula_nodes_;
  std::vector<GroundAction> actions_;
  std::vector<GroundCondition> conditions_;
  std::vector<GroundEvent> events_;
  std::unordered_map<std::string, int> action_index_, condition_index_;

  std::vector<AtomId> initially_true_;
  std::vector<Variable> variables_;
  std::vector<int> atom_variable_;
  FormulaId goal_ = kNoFormula;
};

}  // namespace btcheck::sim
