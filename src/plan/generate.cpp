// Plan -> behaviour tree: the tamp, sequence and ppa styles (docs/generate.md).
#include "btcheck/plan/generate.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "btcheck/plan/task.hpp"
#include "btcheck/tree/tree.hpp"
#include "plan/formula_text.hpp"

namespace btcheck::plan {

using domain::Action;
using domain::ActionCall;
using domain::Domain;
using domain::Formula;
using domain::GroundAtom;
using domain::Task;
using domain::Term;
using tree::Node;

namespace {

// ---------------------------------------------------------------------------------------------
// Tree nodes

Node element(const std::string& type, std::vector<tree::Port> ports = {},
             std::vector<Node> children = {}) {
  Node n;
  n.tag = type;
  n.type = type;
  n.ports = std::move(ports);
  n.children = std::move(children);
  return n;
}

// One node for `children`: the only child itself, else a `control` over them.
Node group(const std::string& control, std::vector<Node> children) {
  if (children.size() == 1) return std::move(children.front());
  return element(control, {}, std::move(children));
}

Node subtree(const std::string& id, std::vector<tree::Port> ports = {}, std::string name = {}) {
  Node n = element("SubTree", std::move(ports));
  n.category = tree::CategoryTag::subtree;
  n.subtree_id = id;
  n.name = std::move(name);
  return n;
}

// How a formula's free variables are written in ports: `{param}` inside an Action Level
// behaviour (the subtree's own ports), an object's name elsewhere.
using PortValues = std::map<std::string, std::string>;

std::string port_value(const Term& t, const PortValues& values) {
  if (t.kind == Term::Kind::constant) return t.name;
  const auto it = values.find(t.name);
  return it != values.end() ? it->second : "{" + t.name + "}";
}

// ---------------------------------------------------------------------------------------------
// Formulas as condition trees

// Matches a condition's formula `c` (free variables: the condition's parameters) against `f`,
// binding each parameter to a term of `f`; quantified variables must correspond one to one.
class ConditionMatcher {
 public:
  explicit ConditionMatcher(const domain::Condition& condition) {
    for (const auto& p : condition.params)
      params_.insert(p.name);
  }

  std::optional<std::map<std::string, Term>> match(const Formula& c, const Formula& f) {
    binding_.clear();
    renames_.clear();
    if (!same(c, f)) return std::nullopt;
    return binding_;
  }

 private:
  bool same_term(const Term& c, const Term& f) {
    if (c.kind == Term::Kind::constant) return f.kind == Term::Kind::constant && f.name == c.name;
    for (auto it = renames_.rbegin(); it != renames_.rend(); ++it) {
      if (it->first == c.name) return f.kind == Term::Kind::variable && f.name == it->second;
    }
    if (f.kind == Term::Kind::variable) {
      for (const auto& [cv, fv] : renames_)
        if (fv == f.name) return false;  // a parameter cannot stand for a quantified variable
    }
    if (params_.count(c.name) == 0) return false;
    const auto [it, fresh] = binding_.emplace(c.name, f);
    return fresh || (it->second.kind == f.kind && it->second.name == f.name);
  }

  bool same(const Formula& c, const Formula& f) {
    if (c.kind != f.kind || c.predicate != f.predicate || c.bound != f.bound ||
        c.args.size() != f.args.size() || c.children.size() != f.children.size() ||
        c.variables.size() != f.variables.size())
      return false;
    for (std::size_t i = 0; i < c.args.size(); ++i)
      if (!same_term(c.args[i], f.args[i])) return false;
    for (std::size_t i = 0; i < c.variables.size(); ++i) {
      if (c.variables[i].type != f.variables[i].type) return false;
      renames_.emplace_back(c.variables[i].name, f.variables[i].name);
    }
    bool ok = true;
    for (std::size_t i = 0; i < c.children.size() && ok; ++i)
      ok = same(c.children[i], f.children[i]);
    renames_.resize(renames_.size() - c.variables.size());
    return ok;
  }

  std::set<std::string> params_;
  std::map<std::string, Term> binding_;
  std::vector<std::pair<std::string, std::string>> renames_;
};

bool is_constant(const Node& n, bool value) {
  return n.children.empty() && n.type == (value ? "AlwaysSuccess" : "AlwaysFailure");
}

// Sequence (all) or Fallback (any) over `parts`, folding the constants that expanding
// quantifiers and static atoms produce: a Sequence drops AlwaysSuccess and is AlwaysFailure
// with one, a Fallback the other way round.
Node fold(bool all, std::vector<Node> parts) {
  std::vector<Node> kept;
  for (auto& p : parts) {
    if (is_constant(p, !all)) return element(all ? "AlwaysFailure" : "AlwaysSuccess");
    if (!is_constant(p, all)) kept.push_back(std::move(p));
  }
  if (kept.empty()) return element(all ? "AlwaysSuccess" : "AlwaysFailure");
  return group(all ? "Sequence" : "Fallback", std::move(kept));
}

Node negated(Node n) {
  if (is_constant(n, true)) return element("AlwaysFailure");
  if (is_constant(n, false)) return element("AlwaysSuccess");
  return element("Inverter", {}, {std::move(n)});
}

// Most instances a quantifier is expanded into, over the objects of its variables' types.
constexpr std::size_t kMaxQuantifierInstances = 4096;

class ConditionTrees {
 public:
  ConditionTrees(const Domain& domain, const sim::GroundProblem& problem)
      : changing_(changing_predicates(domain)), domain_(domain), problem_(problem) {}

  // A tree that succeeds exactly when `f` holds: a condition of the domain whose formula is
  // `f`, else And -> Sequence, Or -> Fallback, Not -> Inverter over the parts.
  Node tree(const Formula& f, const PortValues& values) const {
    for (const auto& c : domain_.conditions) {
      auto bound = ConditionMatcher(c).match(c.formula, f);
      if (!bound) continue;
      std::vector<tree::Port> ports;
      for (const auto& p : c.params)
        ports.push_back({p.name, port_value(bound->at(p.name), values), {}});
      return element(c.name, std::move(ports));
    }
    if (f.kind == Formula::Kind::atom && domain_.predicates_are_conditions) {
      if (const auto* p = domain_.find_predicate(f.predicate)) {
        std::vector<tree::Port> ports;
        for (std::size_t i = 0; i < p->params.size() && i < f.args.size(); ++i)
          ports.push_back({p->params[i].name, port_value(f.args[i], values), {}});
        return element(p->name, std::move(ports));
      }
    }
    switch (f.kind) {
      case Formula::Kind::forall:
      case Formula::Kind::exists:
      case Formula::Kind::at_least:
      case Formula::Kind::at_most:
        return quantified(f, values);
      case Formula::Kind::implication:
        return fold(false,
                    {negated(tree(f.children.at(0), values)), tree(f.children.at(1), values)});
      case Formula::Kind::falsity:
        return element("AlwaysFailure");
      case Formula::Kind::equal:
        if (f.args.size() == 2 && f.args[0].kind == Term::Kind::constant &&
            f.args[1].kind == Term::Kind::constant)
          return element(f.args[0].name == f.args[1].name ? "AlwaysSuccess" : "AlwaysFailure");
        break;
      case Formula::Kind::atom:
        if (auto value = static_value(f))
          return element(*value ? "AlwaysSuccess" : "AlwaysFailure");
        break;
      default:
        break;
    }
    std::vector<Node> parts;
    for (const auto& child : f.children)
      parts.push_back(tree(child, values));
    switch (f.kind) {
      case Formula::Kind::truth:
        return element("AlwaysSuccess");
      case Formula::Kind::conjunction:
        return fold(true, std::move(parts));
      case Formula::Kind::disjunction:
        return fold(false, std::move(parts));
      case Formula::Kind::negation:
        return negated(std::move(parts.front()));
      default:
        break;
    }
    throw InputError(f.where,
                     fmt::format("no condition of domain `{}` tests `{}`, which the generated "
                                 "tree must check",
                                 domain_.name, formula_text(f, {}, problem_)),
                     "declare a condition with this formula in the domain");
  }

 private:
  // A ground atom of a predicate that no action or event changes (a type trait, `inroom`), as
  // its value in the initial state; nullopt for any other atom.
  std::optional<bool> static_value(const Formula& f) const {
    const domain::Predicate* p = domain_.find_predicate(f.predicate);
    if (p == nullptr || changing_.count(f.predicate) != 0) return std::nullopt;
    GroundAtom atom{f.predicate, {}, {}};
    for (const auto& t : f.args) {
      if (t.kind != Term::Kind::constant) return std::nullopt;
      atom.args.push_back(t.name);
    }
    if (p->is_trait()) {
      if (atom.args.size() != 1) return std::nullopt;
      const int object = problem_.find_object(atom.args.front());
      return object >= 0 && p->trait_holds_for(problem_.object_type(object), domain_);
    }
    const auto& init = problem_.task().init;
    return std::find(init.begin(), init.end(), atom) != init.end();
  }

  // A quantifier no condition tests, expanded over the objects of its variables' types: forall
  // a Sequence, exists a Fallback, at-least N a Parallel that succeeds when N instances do, at-most
  // N the same over the negated instances (at least k - N of the k instances fail).
  Node quantified(const Formula& f, const PortValues& values) const {
    std::vector<std::vector<int>> domains;
    std::size_t count = 1;
    for (const auto& v : f.variables) {
      domains.push_back(problem_.objects_of_type(v.type));
      count *= domains.back().size();
      if (count > kMaxQuantifierInstances)
        throw InputError(f.where,
                         fmt::format("`{}` would be expanded into more than {} instances, over "
                                     "the objects of its variables' types",
                                     formula_text(f, {}, problem_), kMaxQuantifierInstances),
                         "declare a condition with this formula in the domain");
    }
    const bool negate = f.kind == Formula::Kind::at_most;
    std::vector<Node> instances;
    for (std::size_t n = 0; n < count; ++n) {
      std::map<std::string, std::string> binding;
      for (std::size_t i = 0, rest = n; i < domains.size(); ++i) {
        binding[f.variables[i].name] = problem_.object_name(domains[i][rest % domains[i].size()]);
        rest /= domains[i].size();
      }
      Formula body = substitute(f.children.at(0), binding);
      located(body, f.where);
      Node instance = tree(body, values);
      instances.push_back(negate ? negated(std::move(instance)) : std::move(instance));
    }
    if (f.kind == Formula::Kind::forall) return fold(true, std::move(instances));
    if (f.kind == Formula::Kind::exists) return fold(false, std::move(instances));
    // at_least N of the instances (at_most N: at least k - N of the negated ones).
    const long k = static_cast<long>(instances.size());
    const long need = negate ? k - f.bound : f.bound;
    std::vector<Node> open;
    long certain = 0;
    for (auto& i : instances) {
      if (is_constant(i, true))
        ++certain;
      else if (!is_constant(i, false))
        open.push_back(std::move(i));
    }
    const long still = need - certain;
    if (still <= 0) return element("AlwaysSuccess");
    if (still > static_cast<long>(open.size())) return element("AlwaysFailure");
    if (still == static_cast<long>(open.size())) return fold(true, std::move(open));
    if (still == 1) return fold(false, std::move(open));
    const long failures = static_cast<long>(open.size()) - still + 1;
    return element("Parallel",
                   {{"success_count", std::to_string(still), {}},
                    {"failure_count", std::to_string(failures), {}}},
                   std::move(open));
  }

  // Parts of a formula without a place of their own in the quantifier's file are at `where`, the
  // quantifier's.
  static void located(Formula& f, const SourceLocation& where) {
    if (!f.where.known() || f.where.file != where.file) f.where = where;
    for (auto& c : f.children)
      located(c, f.where);
  }

  std::set<std::string> changing_;
  const Domain& domain_;
  const sim::GroundProblem& problem_;
};

Formula atom_formula(const std::string& predicate, std::vector<Term> args) {
  Formula f;
  f.kind = Formula::Kind::atom;
  f.predicate = predicate;
  f.args = std::move(args);
  return f;
}

Formula conjunction(std::vector<Formula> parts) {
  Formula f;
  f.kind = Formula::Kind::conjunction;
  f.children = std::move(parts);
  return f;
}

// ---------------------------------------------------------------------------------------------
// What each step of the plan supplies to the steps after it

// The causal links of a plan replayed from `initial`: an atom is *needed* before step j (or
// the goal, j = n) when it holds there and clearing it would make step j's precondition (or
// the goal) false; its supplier is the step that last made it true, or the initial state.
struct CausalLinks {
  std::vector<std::set<AtomId>> supplied;  // per step: atoms it supplies to later steps
  std::set<AtomId> from_initial;           // atoms the initial state supplies
  // Atoms false from the start until a step or the goal needs them false (a door that must be
  // closed for `open` to apply): the initial state's check tests them negated.
  std::set<AtomId> false_from_initial;
  // per consumer (step j, or n for the goal): (atom, supplier step or -1 for the initial state)
  std::vector<std::vector<std::pair<AtomId, int>>> consumed;
};

class PlanReplay {
 public:
  PlanReplay(const Domain& domain, const Task& task, const std::vector<GroundAtom>& initial,
             const std::vector<PlanStep>& plan)
      : limits_{.initial_state = &initial}, task_(domain, task, limits_) {
    auto& problem = task_.problem();
    for (const auto& step : plan) {
      std::vector<int> args;
      for (const auto& a : step.args)
        args.push_back(problem.find_object(a));
      ops_.push_back(task_.make_operator(step.action, args));
    }
    const int words = task_.current_words();
    State s = task_.initial_state();
    s.resize(static_cast<std::size_t>(words), 0);
    states_.push_back(s);
    for (const auto& op : ops_) {
      State next(static_cast<std::size_t>(words), 0);
      task_.apply(op, states_.back().data(), next.data());
      states_.push_back(std::move(next));
    }
  }

  const sim::GroundProblem& problem() const { return task_.problem(); }
  PlanningTask& task() { return task_; }
  const std::vector<Operator>& operators() const { return ops_; }
  const State& state_before(std::size_t step) const { return states_[step]; }

  CausalLinks links() const {
    const std::size_t n = ops_.size();
    CausalLinks out;
    out.supplied.resize(n);
    out.consumed.resize(n + 1);
    // The step that last made each atom true (-1: true from the start).
    std::vector<int> risen(static_cast<std::size_t>(task_.problem().atom_count()), -1);
    std::vector<bool> ever_true(risen.size(), false);
    for (std::size_t j = 0; j <= n; ++j) {
      const State& s = states_[j];
      if (j > 0) {
        for (std::size_t w = 0; w < s.size(); ++w) {
          for (uint64_t bits = s[w] & ~states_[j - 1][w]; bits != 0; bits &= bits - 1) {
            const auto atom = static_cast<std::size_t>(w * 64 + std::countr_zero(bits));
            if (atom < risen.size()) risen[atom] = static_cast<int>(j - 1);
          }
        }
      }
      for (std::size_t a = 0; a < ever_true.size(); ++a)
        if (holds(s.data(), static_cast<AtomId>(a))) ever_true[a] = true;
      // Only an atom the precondition (or goal) mentions can be needed by it.
      for (AtomId a : atoms_of(j < n ? ops_[j].precondition : task_.goal())) {
        if (!holds(s.data(), a)) {
          if (ever_true[static_cast<std::size_t>(a)]) continue;  // a step made it false
          State raised = s;
          set_atom(raised.data(), a);
          if (j < n ? !task_.applicable(ops_[j], raised.data()) : !task_.is_goal(raised.data()))
            out.false_from_initial.insert(a);
          continue;
        }
        State cleared = s;
        clear_atom(cleared.data(), a);
        const bool breaks =
            j < n ? !task_.applicable(ops_[j], cleared.data()) : !task_.is_goal(cleared.data());
        if (!breaks) continue;
        const int supplier = risen[static_cast<std::size_t>(a)];
        out.consumed[j].emplace_back(a, supplier);
        if (supplier < 0)
          out.from_initial.insert(a);
        else
          out.supplied[static_cast<std::size_t>(supplier)].insert(a);
      }
    }
    return out;
  }

 private:
  // The atoms a ground formula mentions, in increasing order.
  std::vector<AtomId> atoms_of(FormulaId formula) const {
    std::set<AtomId> out;
    if (formula != sim::kNoFormula) {
      const auto& nodes = task_.problem().formula_nodes();
      const auto first = static_cast<std::size_t>(formula);
      for (std::size_t i = first; i < first + static_cast<std::size_t>(nodes[first].size); ++i)
        if (nodes[i].op == sim::FormulaNode::Op::atom) out.insert(nodes[i].arg);
    }
    return {out.begin(), out.end()};
  }

  GroundingLimits limits_;
  PlanningTask task_;
  std::vector<Operator> ops_;
  std::vector<State> states_;
};

// The unconditional add effects of `action` (templates over its parameters), in order.
std::vector<const domain::AtomTemplate*> plain_adds(const Action& action) {
  std::vector<const domain::AtomTemplate*> out;
  for (const auto& e : action.effects) {
    if (!e.forall.empty() || !e.condition.is_truth()) continue;
    for (const auto& a : e.add)
      out.push_back(&a);
  }
  return out;
}

GroundAtom ground(const domain::AtomTemplate& t, const Action& action,
                  const std::vector<std::string>& args) {
  GroundAtom g{t.predicate, {}, {}};
  for (const auto& term : t.args) {
    std::string value = term.name;
    if (term.kind == Term::Kind::variable) {
      for (std::size_t i = 0; i < action.params.size(); ++i)
        if (action.params[i].name == term.name) value = args.at(i);
    }
    g.args.push_back(value);
  }
  return g;
}

// A file name for a tree ID that a domain named: letters, digits, `_`, `-` and `.` kept, any
// other byte `_`, and no leading `.`, so that a hostile action name such as `../x` cannot
// write outside the output folder.
std::string file_stem(const std::string& id) {
  std::string out;
  for (char c : id) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    out += keep ? c : '_';
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

// XML comments may not hold `--` (nor end in `-`): names from the domain and task are spaced.
std::string comment_text(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at))
    text.insert(at + 1, " ");
  if (!text.empty() && text.back() == '-') text += ' ';
  return text;
}

std::string btcpp_xml(const tree::TreeDocument& document, const std::vector<std::string>& includes,
                      const std::string& comment, bool main_file) {
  std::string xml = tree::write_tree_xml(document, tree::Dialect::btcpp_v4);
  const std::size_t root_end = xml.find('>', xml.find("<root")) + 1;
  std::string head = xml.substr(0, root_end);
  if (!main_file) {
    const std::size_t attribute = head.find(" main_tree_to_execute=");
    if (attribute != std::string::npos) {
      const std::size_t end = head.find('"', head.find('"', attribute) + 1) + 1;
      head.erase(attribute, end - attribute);
    }
  }
  std::string inserted = "\n  <!-- " + comment_text(comment) + " -->";
  for (const auto& path : includes)
    inserted += "\n  <include path=\"" + path + "\"/>";
  return head + inserted + xml.substr(root_end);
}

tree::BehaviorTree behavior_tree(std::string id, Node root) {
  tree::BehaviorTree t;
  t.id = std::move(id);
  t.root = std::move(root);
  return t;
}

class Generator {
 public:
  Generator(const Domain& domain, const Task& task, const std::vector<GroundAtom>& initial,
            const std::vector<PlanStep>& plan)
      : domain_(domain),
        task_(task),
        plan_(plan),
        replay_(domain, task, initial, plan),
        conditions_(domain, replay_.problem()),
        links_(replay_.links()) {}

  GeneratedTrees sequence() const {
    std::vector<Node> steps;
    for (const auto& step : plan_)
      steps.push_back(step_call(step));
    if (steps.empty()) steps.push_back(element("AlwaysSuccess"));
    tree::TreeDocument doc;
    doc.main_tree = kMainTreeId;
    doc.trees.push_back(behavior_tree(kMainTreeId, element("Sequence", {}, std::move(steps))));
    GeneratedTrees out;
    out.files.push_back({"sequence.xml", btcpp_xml(doc, {}, header("sequence"), true)});
    return out;
  }

  GeneratedTrees tamp() const {
    GeneratedTrees out;
    out.files.push_back({kTaskLevelFile, task_level_file()});
    std::vector<int> types;  // action types in the order of first use
    for (const auto& step : plan_)
      if (std::find(types.begin(), types.end(), step.action) == types.end())
        types.push_back(step.action);
    std::vector<std::string> includes;
    for (int type : types) {
      std::string name =
          file_stem(domain_.actions[static_cast<std::size_t>(type)].name + kActionLevelSuffix);
      // Names that differ only in characters a file name cannot keep get a number.
      for (int n = 2; std::find(includes.begin(), includes.end(), name + ".xml") != includes.end();
           ++n)
        name =
            file_stem(domain_.actions[static_cast<std::size_t>(type)].name + kActionLevelSuffix) +
            "_" + std::to_string(n);
      includes.push_back(name + ".xml");
    }

    tree::TreeDocument plan_doc;
    std::vector<Node> indexed;
    for (std::size_t i = 0; i < plan_.size(); ++i) {
      const Action& a = domain_.actions[static_cast<std::size_t>(plan_[i].action)];
      std::vector<tree::Port> ports;
      for (std::size_t p = 0; p < a.params.size(); ++p)
        ports.push_back({a.params[p].name, plan_[i].args[p], {}});
      indexed.push_back(subtree(a.name + kActionLevelSuffix, std::move(ports),
                                fmt::format("{}_{}", a.name, i + 1)));
    }
    if (indexed.empty()) indexed.push_back(element("AlwaysSuccess"));
    plan_doc.trees.push_back(
        behavior_tree(kExecuteActionPlanId, element("Sequence", {}, std::move(indexed))));
    plan_doc.trees.push_back(behavior_tree(kInitialStateId, initial_state_check()));
    plan_doc.trees.push_back(behavior_tree(kGoalId, conditions_.tree(task_.goal, {})));
    out.files.push_back(
        {kExecuteActionPlanFile, btcpp_xml(plan_doc, includes,
                                           header("tamp") + "; Execute ActionPlan and the task's "
                                                            "initial-state and goal checks",
                                           false)});
    for (std::size_t t = 0; t < types.size(); ++t) {
      tree::TreeDocument doc;
      doc.trees.push_back(action_level(types[t], out.notes));
      out.files.push_back(
          {includes[t], btcpp_xml(doc, {},
                                  "Action Level behavior of `" +
                                      domain_.actions[static_cast<std::size_t>(types[t])].name +
                                      "` (written by btcheck generate, style tamp)",
                                  false)});
    }
    out.notes.push_back(
        "`ReplanTasks` runs when the state differs from the one the plan was computed from; "
        "`btcheck simulate` plans again from the simulated state there (docs/simulation.md)");
    return out;
  }

  GeneratedTrees ppa() const {
    tree::TreeDocument doc;
    doc.main_tree = kMainTreeId;
    // The goal's parts, each checked and, when false, achieved by the step that supplies it.
    const std::size_t n = plan_.size();
    std::vector<Node> goal_parts;
    for (const auto& [first, part, suppliers] : in_plan_order(conjuncts(task_.goal), n, false))
      goal_parts.push_back(achieve(part, suppliers));
    if (goal_parts.empty()) goal_parts.push_back(element("AlwaysSuccess"));
    doc.trees.push_back(behavior_tree(kMainTreeId, group("Sequence", std::move(goal_parts))));
    std::sort(step_trees_.begin(), step_trees_.end(),
              [](const auto& a, const auto& b) { return step_of(a.id) < step_of(b.id); });
    for (auto& t : step_trees_)
      doc.trees.push_back(std::move(t));
    GeneratedTrees out;
    out.files.push_back({"ppa.xml", btcpp_xml(doc, {}, header("ppa"), true)});
    return out;
  }

 private:
  static int step_of(const std::string& id) { return std::stoi(id.substr(id.rfind('_') + 1)); }

  std::string header(const std::string& style) const {
    std::string plan;
    for (const auto& step : plan_)
      plan += (plan.empty() ? "" : " ") + step.text;
    return fmt::format(
        "written by btcheck generate, style {}, for task `{}` of domain `{}`; plan: {}", style,
        task_.name, domain_.name, plan.empty() ? "(empty)" : plan);
  }

  Node call(const ActionCall& c, const PortValues& values) const {
    const Action* callee = domain_.find_action(c.action);
    std::vector<tree::Port> ports;
    for (std::size_t i = 0; i < callee->params.size(); ++i)
      ports.push_back({callee->params[i].name, port_value(c.args[i], values), {}});
    return element(callee->name, std::move(ports));
  }

  // Fallback(pre-condition, recovery alternatives...), each alternative a Sequence of calls.
  template <typename Call>
  static Node recovered(Node pre, const Action& action, Call&& make_call) {
    std::vector<Node> fallback{std::move(pre)};
    for (const auto& alternative : action.recovery) {
      std::vector<Node> calls;
      for (const auto& c : alternative)
        calls.push_back(make_call(c));
      fallback.push_back(group("Sequence", std::move(calls)));
    }
    return element("Fallback", {}, std::move(fallback));
  }

  static ActionCall substitute_call(ActionCall c,
                                    const std::map<std::string, std::string>& values) {
    for (auto& t : c.args) {
      if (t.kind != Term::Kind::variable) continue;
      if (const auto it = values.find(t.name); it != values.end())
        t = Term::constant(it->second, t.where);
    }
    return c;
  }

  Node step_call(const PlanStep& step) const {
    const Action& a = domain_.actions[static_cast<std::size_t>(step.action)];
    std::vector<tree::Port> ports;
    for (std::size_t i = 0; i < a.params.size(); ++i)
      ports.push_back({a.params[i].name, step.args[i], {}});
    return element(a.name, std::move(ports));
  }

  std::string task_level_file() const {
    tree::TreeDocument doc;
    doc.main_tree = kMainTreeId;
    doc.trees.push_back(behavior_tree(kMainTreeId, subtree(kTaskLevelId)));
    Node pre = element("Fallback", {}, {subtree(kInitialStateId), element(kReplanTasks)});
    Node post = element("Fallback", {}, {subtree(kGoalId), subtree(kExecuteActionPlanId)});
    doc.trees.push_back(
        behavior_tree(kTaskLevelId, element("Sequence", {}, {std::move(pre), std::move(post)})));
    return btcpp_xml(doc, {kExecuteActionPlanFile},
                     "Task Level behavior (written by btcheck generate, style tamp): the same for "
                     "every problem",
                     true);
  }

  // The atoms of the initial state the plan relies on, true and false, leaving out geometric
  // ones (the Action Level behaviours check those).
  Node initial_state_check() const {
    std::vector<std::string> texts;
    std::map<std::string, AtomId> by_text;
    for (AtomId a : links_.from_initial) {
      const int predicate = replay_.problem().atom_predicate(a);
      if (domain_.predicates[static_cast<std::size_t>(predicate)].geometric) continue;
      by_text.emplace(replay_.problem().atom_text(a), a);
    }
    std::map<std::string, AtomId> false_by_text;
    for (AtomId a : links_.false_from_initial) {
      const int predicate = replay_.problem().atom_predicate(a);
      if (domain_.predicates[static_cast<std::size_t>(predicate)].geometric) continue;
      false_by_text.emplace(replay_.problem().atom_text(a), a);
    }
    std::vector<Formula> parts;
    for (const auto& [text, atom] : by_text) {
      parts.push_back(atom_formula_of(atom));
      parts.back().where = task_.where;  // refused: at the task
    }
    for (const auto& [text, atom] : false_by_text) {
      Formula negated;
      negated.kind = Formula::Kind::negation;
      negated.children.push_back(atom_formula_of(atom));
      negated.where = negated.children.back().where = task_.where;
      parts.push_back(std::move(negated));
    }
    if (parts.empty()) return element("AlwaysSuccess");
    return conditions_.tree(conjunction(std::move(parts)), {});
  }

  Formula atom_formula_of(AtomId atom) const {
    const auto& problem = replay_.problem();
    const std::string text = problem.atom_text(atom);  // "(at cube a)"
    std::vector<std::string> words;
    std::string word;
    for (char c : text.substr(1, text.size() - 2)) {
      if (c == ' ') {
        words.push_back(word);
        word.clear();
      } else {
        word += c;
      }
    }
    words.push_back(word);
    std::vector<Term> args;
    for (std::size_t i = 1; i < words.size(); ++i)
      args.push_back(Term::constant(words[i]));
    return atom_formula(
        domain_.predicates[static_cast<std::size_t>(problem.atom_predicate(atom))].name,
        std::move(args));
  }

  // The post-condition of an action type: its unconditional add effects that some occurrence
  // in the plan supplies to a later step or the goal (all of them when none does).
  std::vector<const domain::AtomTemplate*> post_conditions(int type) const {
    const Action& action = domain_.actions[static_cast<std::size_t>(type)];
    const auto adds = plain_adds(action);
    std::vector<const domain::AtomTemplate*> out;
    for (const auto* add : adds) {
      bool needed = false;
      for (std::size_t i = 0; i < plan_.size() && !needed; ++i) {
        if (plan_[i].action != type) continue;
        const AtomId atom = replay_.problem().find_atom(ground(*add, action, plan_[i].args));
        needed = atom >= 0 && links_.supplied[i].count(atom) != 0;
      }
      if (needed) out.push_back(add);
    }
    return out.empty() ? adds : out;
  }

  // The conjuncts of `f` (flattened) that conditions can test, as one tree; those that none can
  // are left out and named in `left_out`. Rethrows when `f` is no conjunction.
  Node testable_part(const Formula& f, std::vector<std::string>& left_out) const {
    try {
      return conditions_.tree(f, {});
    } catch (const InputError&) {
      if (f.kind != Formula::Kind::conjunction) throw;
    }
    std::vector<Node> parts;
    for (const auto& c : f.children) {
      try {
        parts.push_back(testable_part(c, left_out));
      } catch (const InputError&) {
        left_out.push_back(formula_text(c, {}, replay_.problem()));
      }
    }
    return fold(true, std::move(parts));
  }

  tree::BehaviorTree action_level(int type, std::vector<std::string>& notes) const {
    const Action& action = domain_.actions[static_cast<std::size_t>(type)];
    std::vector<Node> steps;
    if (!action.precondition.is_truth()) {
      std::vector<std::string> left_out;
      Node pre = testable_part(action.precondition, left_out);
      if (!left_out.empty()) {
        std::string list;
        for (const auto& l : left_out)
          list += (list.empty() ? "`" : ", `") + l + "`";
        notes.push_back(fmt::format(
            "the pre-condition check of `{}` leaves out {}, which no condition of the domain "
            "tests (the action itself still requires it when it runs)",
            action.name, list));
      }
      if (action.recovery.empty()) {
        steps.push_back(std::move(pre));
      } else {
        steps.push_back(
            recovered(std::move(pre), action, [&](const ActionCall& c) { return call(c, {}); }));
      }
    }
    std::vector<Formula> post;
    for (const auto* add : post_conditions(type))
      post.push_back(atom_formula(add->predicate, add->args));
    Node behaviour;
    if (action.decomposition.empty()) {
      std::vector<tree::Port> ports;
      for (const auto& p : action.params)
        ports.push_back({p.name, "{" + p.name + "}", {}});
      behaviour = element(action.name, std::move(ports));
    } else {
      std::vector<Node> calls;
      for (const auto& c : action.decomposition)
        calls.push_back(call(c, {}));
      behaviour = group("Sequence", std::move(calls));
    }
    if (post.empty()) {
      steps.push_back(std::move(behaviour));
    } else {
      steps.push_back(
          element("Fallback", {},
                  {conditions_.tree(conjunction(std::move(post)), {}), std::move(behaviour)}));
    }
    return behavior_tree(action.name + kActionLevelSuffix, group("Sequence", std::move(steps)));
  }

  static std::vector<Formula> conjuncts(const Formula& f) {
    if (f.kind == Formula::Kind::conjunction) return f.children;
    if (f.is_truth()) return {};
    return {f};
  }

  // The steps that supply an atom `part` needs at consumer `j`: clearing the atom before `j`
  // makes `part` false. In plan order.
  std::vector<int> suppliers_of(const Formula& part, std::size_t j) const {
    std::set<int> out;
    auto& task = replay_.task();
    const FormulaId ground = task.problem().ground_formula(part, {});
    for (const auto& [atom, supplier] : links_.consumed[j]) {
      if (supplier < 0) continue;
      State cleared = replay_.state_before(j);
      cleared.resize(static_cast<std::size_t>(task.current_words()), 0);
      clear_atom(cleared.data(), atom);
      if (!task.evaluate(ground, cleared.data())) out.insert(supplier);
    }
    return {out.begin(), out.end()};
  }

  // The conjuncts `parts` needed at consumer `j` with their suppliers, in the order their
  // first supplier comes in the plan (what is achieved first is checked and chained in
  // first); with `drop_unsupplied`, those no step supplies are left out.
  std::vector<std::tuple<int, Formula, std::vector<int>>> in_plan_order(
      const std::vector<Formula>& parts, std::size_t j, bool drop_unsupplied) const {
    std::vector<std::tuple<int, Formula, std::vector<int>>> out;
    for (const auto& part : parts) {
      std::vector<int> suppliers = suppliers_of(part, j);
      if (suppliers.empty() && drop_unsupplied) continue;
      out.emplace_back(suppliers.empty() ? -1 : suppliers.front(), part, std::move(suppliers));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    return out;
  }

  // Checks `part` (ground) and, when it is false, runs the subtrees of the steps supplying it.
  // A step is chained in where backward chaining first meets it, and its subtree is written
  // then; where it is met again, `part` is only checked. So every subtree is used once and the
  // tree stays linear in the plan.
  Node achieve(const Formula& part, const std::vector<int>& suppliers) const {
    Node check = conditions_.tree(part, {});
    std::vector<Node> steps;
    for (int supplier : suppliers) {
      if (!chained_.insert(supplier).second) continue;
      steps.push_back(subtree(step_id(supplier)));
      step_trees_.push_back(ppa_step(static_cast<std::size_t>(supplier)));
    }
    if (steps.empty()) return check;
    return element("Fallback", {}, {std::move(check), group("Sequence", std::move(steps))});
  }

  std::string step_id(int step) const {
    return fmt::format("{}_{}", domain_.actions[static_cast<std::size_t>(plan_[step].action)].name,
                       step + 1);
  }

  tree::BehaviorTree ppa_step(std::size_t step) const {
    const Action& action = domain_.actions[static_cast<std::size_t>(plan_[step].action)];
    std::map<std::string, std::string> values;
    for (std::size_t i = 0; i < action.params.size(); ++i)
      values[action.params[i].name] = plan_[step].args[i];
    std::vector<Node> sequence;
    // What no step supplies is checked on its own only when no recovery follows to make it
    // hold (the recovery's Fallback checks the whole pre-condition).
    for (const auto& [first, part, suppliers] : in_plan_order(
             conjuncts(substitute(action.precondition, values)), step, !action.recovery.empty()))
      sequence.push_back(achieve(part, suppliers));
    // The domain's recovery, when the pre-conditions still fail (a stale grasp pose).
    if (!action.recovery.empty())
      sequence.push_back(
          recovered(conditions_.tree(substitute(action.precondition, values), {}), action,
                    [&](const ActionCall& c) { return call(substitute_call(c, values), {}); }));
    sequence.push_back(step_call(plan_[step]));
    std::vector<Formula> post;
    std::map<std::string, AtomId> supplied;
    for (AtomId a : links_.supplied[step])
      supplied.emplace(replay_.problem().atom_text(a), a);
    for (const auto& [text, atom] : supplied)
      post.push_back(atom_formula_of(atom));
    Node body = group("Sequence", std::move(sequence));
    if (post.empty()) return behavior_tree(step_id(static_cast<int>(step)), std::move(body));
    return behavior_tree(
        step_id(static_cast<int>(step)),
        element("Fallback", {},
                {conditions_.tree(conjunction(std::move(post)), {}), std::move(body)}));
  }

  const Domain& domain_;
  const Task& task_;
  const std::vector<PlanStep>& plan_;
  mutable PlanReplay replay_;
  ConditionTrees conditions_;
  CausalLinks links_;
  mutable std::set<int> chained_;                       // ppa: steps already chained in
  mutable std::vector<tree::BehaviorTree> step_trees_;  // ppa: their subtrees
};

}  // namespace

std::set<std::string> changing_predicates(const Domain& domain) {
  std::set<std::string> out;
  const auto take = [&](const std::vector<domain::Effect>& effects) {
    for (const auto& e : effects) {
      for (const auto& a : e.add)
        out.insert(a.predicate);
      for (const auto& a : e.del)
        out.insert(a.predicate);
    }
  };
  for (const auto& a : domain.actions) {
    take(a.effects);
    for (const auto& o : a.failure_outcomes)
      take(o.effects);
  }
  for (const auto& e : domain.events)
    take(e.effects);
  return out;
}

std::vector<GroundAtom> nominal_initial_state(const Domain& domain, const Task& task) {
  std::set<GroundAtom> atoms(task.init.begin(), task.init.end());
  for (const auto& group : task.one_of)
    if (!group.empty()) atoms.insert(group.front());
  for (const auto& atom : task.unknown) {
    const auto* p = domain.find_predicate(atom.predicate);
    if (p != nullptr && p->geometric) atoms.insert(atom);
  }
  return {atoms.begin(), atoms.end()};
}

GeneratedTrees generate_trees(const Domain& domain, const Task& task,
                              const std::vector<GroundAtom>& initial,
                              const std::vector<PlanStep>& plan, TreeStyle style) {
  // BehaviorTree.CPP refuses a <BehaviorTree ID> that names a registered node, and the
  // domain's APIs are the nodes a robot registers.
  const std::vector<std::string> apis = domain.api_names();
  const auto refuse_clash = [&](const std::string& id, const SourceLocation& where) {
    if (std::find(apis.begin(), apis.end(), id) != apis.end()) {
      throw InputError(where,
                       fmt::format("the generated tree `{}` would have the name of an API of the "
                                   "domain, which BehaviorTree.CPP refuses as a tree ID",
                                   id),
                       "rename the API");
    }
  };
  const SourceLocation at_domain =
      domain.actions.empty() ? SourceLocation{domain.source_file, 0, 0} : domain.actions[0].where;
  refuse_clash(kMainTreeId, at_domain);
  if (style == TreeStyle::tamp) {
    for (const char* id : {kTaskLevelId, kExecuteActionPlanId, kInitialStateId, kGoalId})
      refuse_clash(id, at_domain);
  }
  for (std::size_t i = 0; i < plan.size() && style != TreeStyle::sequence; ++i) {
    const Action& a = domain.actions.at(static_cast<std::size_t>(plan[i].action));
    refuse_clash(
        style == TreeStyle::ppa ? fmt::format("{}_{}", a.name, i + 1) : a.name + kActionLevelSuffix,
        a.where);
  }
  Generator generator(domain, task, initial, plan);
  switch (style) {
    case TreeStyle::tamp:
      return generator.tamp();
    case TreeStyle::sequence:
      return generator.sequence();
    case TreeStyle::ppa:
      return generator.ppa();
  }
  return {};
}

}  // namespace btcheck::plan
