#include "btcheck/plan/task.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <unordered_set>

#include <fmt/format.h>

namespace btcheck::plan {

using domain::Formula;
using sim::FormulaNode;

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

// A check on a binding that needs only the action's parameters and the initial state: a static
// atom or an (in)equality among the precondition's top-level conjuncts, tested as soon as the
// last parameter it mentions is bound.
struct StaticCheck {
  const Formula* formula = nullptr;  // the atom or equality
  bool negated = false;
  std::vector<int> slots;  // per argument: parameter index, or -1 - object id for a constant
  int ready_at = -1;       // the last parameter index it needs
};

std::string atom_key(int predicate, const std::vector<int>& args) {
  std::string key(reinterpret_cast<const char*>(&predicate), sizeof predicate);
  key.append(reinterpret_cast<const char*>(args.data()), args.size() * sizeof(int));
  return key;
}

void conjuncts(const Formula& f, std::vector<std::pair<const Formula*, bool>>& out) {
  if (f.kind == Formula::Kind::conjunction) {
    for (const auto& child : f.children)
      conjuncts(child, out);
  } else if (f.kind == Formula::Kind::negation && !f.children.empty()) {
    out.emplace_back(&f.children.front(), true);
  } else {
    out.emplace_back(&f, false);
  }
}

void sort_unique(std::vector<AtomId>& atoms) {
  std::sort(atoms.begin(), atoms.end());
  atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
}

}  // namespace

PlanningTask::PlanningTask(const domain::Domain& domain, const domain::Task& task,
                           const GroundingLimits& limits)
    : domain_(&domain), task_(&task), started_(seconds_now()) {
  refuse_unplannable(limits.initial_state != nullptr);
  problem_ = std::make_unique<sim::GroundProblem>(domain, task);
  initial_atoms_ = limits.initial_state != nullptr ? limits.initial_state : &task.init;
  std::vector<AtomId> initially_true = problem_->initially_true();
  if (limits.initial_state != nullptr) {
    initially_true.clear();
    for (const auto& atom : *limits.initial_state)
      initially_true.push_back(problem_->intern_atom(atom, atom.where));
  }
  goal_ = problem_->goal();
  ground_all(limits);
  grounded_ = operators_.size();
  atom_count_ = problem_->atom_count();
  words_ = std::max(1, (atom_count_ + 63) / 64);
  initial_.assign(static_cast<std::size_t>(words_), 0);
  for (AtomId atom : initially_true)
    set_atom(initial_.data(), atom);
  goal_literals_ = literals_of(goal_);
  prune_unreachable();
}

// Classical planning needs a known initial state and actions whose effects are known.
void PlanningTask::refuse_unplannable(bool state_given) const {
  const domain::Task& t = *task_;
  if (!t.unknown.empty() && !state_given) {
    throw InputError(t.unknown.front().where,
                     "the planner needs a known initial state, but " +
                         domain::to_string(t.unknown.front()) + " is unknown",
                     "give the atom a value in the initial state (`:init`), or plan for each "
                     "value with one task per value");
  }
  if (!t.one_of.empty() && !t.one_of.front().empty() && !state_given) {
    throw InputError(t.one_of.front().front().where,
                     "the planner needs a known initial state, but the task has a one-of group",
                     "choose the group's true atom in the initial state");
  }
  for (const auto& action : domain_->actions) {
    if (!action.annotated) {
      throw InputError(action.where,
                       "action `" + action.name +
                           "` has no semantics (a BeSimulator task); the planner "
                           "needs its precondition and effects",
                       domain::annotation_help(domain_->name, 1));
    }
  }
}

void PlanningTask::ground_all(const GroundingLimits& limits) {
  static_predicate_.assign(domain_->predicates.size(), true);
  for (const auto& action : domain_->actions) {
    for (const auto& effect : action.effects) {
      for (const auto* atoms : {&effect.add, &effect.del}) {
        for (const auto& a : *atoms) {
          for (std::size_t p = 0; p < domain_->predicates.size(); ++p)
            if (domain_->predicates[p].name == a.predicate) static_predicate_[p] = false;
        }
      }
    }
  }
  for (std::size_t a = 0; a < domain_->actions.size(); ++a) {
    if (domain_->actions[a].primitive) continue;  // run only inside other actions' behaviours
    if (!domain_->actions[a].failure_outcomes.empty()) {
      notes_.push_back("the plan assumes that `" + domain_->actions[a].name +
                       "` succeeds; its failure outcomes are not planned for");
    }
    ground_action(static_cast<int>(a), limits);
  }
  if (!domain_->events.empty()) {
    notes_.push_back(
        "the domain's exogenous events are not planned for (the plan assumes "
        "that none happens)");
  }
}

void PlanningTask::ground_action(int index, const GroundingLimits& limits) {
  const domain::Action& action = domain_->actions[index];
  const std::size_t n = action.params.size();
  std::vector<std::vector<int>> choices;
  for (const auto& param : action.params)
    choices.push_back(problem_->objects_of_type(param.type));

  std::unordered_set<std::string> initially_true;
  for (const auto& atom : *initial_atoms_) {
    std::vector<int> args;
    for (const auto& name : atom.args)
      args.push_back(problem_->find_object(name));
    for (std::size_t p = 0; p < domain_->predicates.size(); ++p)
      if (domain_->predicates[p].name == atom.predicate)
        initially_true.insert(atom_key(static_cast<int>(p), args));
  }

  std::vector<StaticCheck> checks;
  std::vector<std::pair<const Formula*, bool>> parts;
  conjuncts(action.precondition, parts);
  for (const auto& [f, negated] : parts) {
    if (f->kind != Formula::Kind::atom && f->kind != Formula::Kind::equal) continue;
    StaticCheck check{f, negated, {}, -1};
    bool usable = true;
    if (f->kind == Formula::Kind::atom) {
      const auto* decl = domain_->find_predicate(f->predicate);
      const auto p = decl == nullptr ? domain_->predicates.size()
                                     : static_cast<std::size_t>(decl - domain_->predicates.data());
      usable = p < domain_->predicates.size() && static_predicate_[p] && !decl->is_trait();
    }
    for (const auto& term : f->args) {
      if (term.kind == domain::Term::Kind::constant) {
        const int object = problem_->find_object(term.name);
        usable = usable && object >= 0;
        check.slots.push_back(-1 - object);
        continue;
      }
      auto it = std::find_if(action.params.begin(), action.params.end(),
                             [&](const domain::Parameter& p) { return p.name == term.name; });
      if (it == action.params.end()) usable = false;
      const int slot = static_cast<int>(it - action.params.begin());
      check.slots.push_back(slot);
      check.ready_at = std::max(check.ready_at, slot);
    }
    if (usable) checks.push_back(std::move(check));
  }

  auto passes = [&](const StaticCheck& check, const std::vector<int>& args) {
    std::vector<int> objects;
    for (int slot : check.slots)
      objects.push_back(slot >= 0 ? args[slot] : -1 - slot);
    bool truth;
    if (check.formula->kind == Formula::Kind::equal) {
      truth = objects.size() == 2 && objects[0] == objects[1];
    } else {
      const int p = static_cast<int>(domain_->find_predicate(check.formula->predicate) -
                                     domain_->predicates.data());
      truth = initially_true.count(atom_key(p, objects)) != 0;
    }
    return truth != check.negated;
  };

  std::vector<int> args(n, -1);
  std::size_t visited = 0;
  std::function<void(std::size_t)> bind = [&](std::size_t i) {
    if (i == n) {
      if (operators_.size() >= limits.max_operators) {
        throw InputError(action.where,
                         fmt::format("grounding needs more than {} ground actions (at `{}`); "
                                     "btcheck's planner stops there",
                                     limits.max_operators, action.name));
      }
      add_operator(index, args);
      return;
    }
    for (int object : choices[i]) {
      // Bindings cut by static preconditions cost time but make no action: they are bounded
      // too, so that no limit setting lets grounding run for ever.
      if (++visited > limits.max_bindings) {
        throw InputError(action.where,
                         fmt::format("grounding `{}` tries more than {} bindings of its "
                                     "parameters; btcheck's planner stops there",
                                     action.name, limits.max_bindings));
      }
      if (visited % 4096 == 0 && limits.deadline_seconds > 0 &&
          seconds_now() - started_ > limits.deadline_seconds) {
        throw GroundingTimeLimit{
            fmt::format("the time limit was reached while grounding `{}` (--max-seconds {})",
                        action.name, limits.deadline_seconds)};
      }
      args[i] = object;
      bool ok = true;
      for (const auto& check : checks)
        if (check.ready_at == static_cast<int>(i) && !passes(check, args)) ok = false;
      if (ok) bind(i + 1);
    }
    args[i] = -1;
  };
  // Checks on constants alone (ready_at -1) decide the action once.
  for (const auto& check : checks)
    if (check.ready_at < 0 && !passes(check, args)) return;
  bind(0);
}

Operator PlanningTask::make_operator(int action, const std::vector<int>& args) {
  const int index = problem_->ground_action(action, args);
  const sim::GroundAction& ground = problem_->actions()[index];
  Operator op;
  op.action = action;
  op.args = args;
  op.name = "(" + domain_->actions[action].name;
  for (int arg : args)
    op.name += " " + problem_->object_name(arg);
  op.name += ")";
  op.precondition = ground.precondition;
  op.pre = literals_of(ground.precondition);
  for (const auto& effect : ground.effects) {
    OperatorEffect e;
    e.condition = effect.condition;
    if (effect.condition != sim::kNoFormula) e.condition_literals = literals_of(effect.condition);
    if (e.condition_literals.impossible) continue;
    e.add = effect.add;
    e.del = effect.del;
    op.effects.push_back(std::move(e));
  }
  return op;
}

void PlanningTask::add_operator(int action, const std::vector<int>& args) {
  Operator op = make_operator(action, args);
  if (!op.pre.impossible) operators_.push_back(std::move(op));
}

Literals PlanningTask::literals_of(FormulaId formula) const {
  Literals out;
  if (formula == sim::kNoFormula) return out;
  const auto& nodes = problem_->formula_nodes();
  std::function<void(int)> collect = [&](int node) {
    const FormulaNode& n = nodes[node];
    switch (n.op) {
      case FormulaNode::Op::truth:
        return;
      case FormulaNode::Op::falsity:
        out.impossible = true;
        return;
      case FormulaNode::Op::atom:
        out.positive.push_back(n.arg);
        return;
      case FormulaNode::Op::negation: {
        const FormulaNode& child = nodes[node + 1];
        if (child.op == FormulaNode::Op::atom) {
          out.negative.push_back(child.arg);
        } else if (child.op == FormulaNode::Op::truth) {
          out.impossible = true;
        } else if (child.op != FormulaNode::Op::falsity) {
          out.exact = false;
        }
        return;
      }
      case FormulaNode::Op::conjunction: {
        int child = node + 1;
        for (int k = 0; k < n.children; ++k) {
          collect(child);
          child += nodes[child].size;
        }
        return;
      }
      default:
        out.exact = false;
        return;
    }
  };
  collect(formula);
  sort_unique(out.positive);
  sort_unique(out.negative);
  for (AtomId atom : out.positive)
    if (std::binary_search(out.negative.begin(), out.negative.end(), atom)) out.impossible = true;
  return out;
}

bool PlanningTask::evaluate_node(int node, const uint64_t* state) const {
  const auto& nodes = problem_->formula_nodes();
  const FormulaNode& n = nodes[node];
  switch (n.op) {
    case FormulaNode::Op::truth:
      return true;
    case FormulaNode::Op::falsity:
      return false;
    case FormulaNode::Op::atom:
      return holds(state, n.arg);
    case FormulaNode::Op::negation:
      return !evaluate_node(node + 1, state);
    case FormulaNode::Op::conjunction:
    case FormulaNode::Op::disjunction: {
      const bool conjunction = n.op == FormulaNode::Op::conjunction;
      int child = node + 1;
      for (int k = 0; k < n.children; ++k) {
        if (evaluate_node(child, state) != conjunction) return !conjunction;
        child += nodes[child].size;
      }
      return conjunction;
    }
    case FormulaNode::Op::at_most:
    case FormulaNode::Op::at_least: {
      int count = 0;
      int child = node + 1;
      for (int k = 0; k < n.children; ++k) {
        count += evaluate_node(child, state) ? 1 : 0;
        child += nodes[child].size;
      }
      return n.op == FormulaNode::Op::at_most ? count <= n.arg : count >= n.arg;
    }
  }
  return false;
}

bool PlanningTask::evaluate(FormulaId formula, const uint64_t* state) const {
  return formula == sim::kNoFormula || evaluate_node(formula, state);
}

namespace {
bool literals_hold(const Literals& literals, const uint64_t* state) {
  for (AtomId atom : literals.positive)
    if (!holds(state, atom)) return false;
  for (AtomId atom : literals.negative)
    if (holds(state, atom)) return false;
  return true;
}
}  // namespace

bool PlanningTask::applicable(const Operator& op, const uint64_t* state) const {
  if (op.pre.impossible) return false;
  if (!literals_hold(op.pre, state)) return false;
  return op.pre.exact || evaluate(op.precondition, state);
}

bool PlanningTask::fire_effect(const OperatorEffect& effect, const uint64_t* state) const {
  if (effect.condition == sim::kNoFormula) return true;
  if (!literals_hold(effect.condition_literals, state)) return false;
  return effect.condition_literals.exact || evaluate(effect.condition, state);
}

void PlanningTask::apply(const Operator& op, const uint64_t* state, uint64_t* out) const {
  const int words = current_words();
  std::copy(state, state + words, out);
  // Every condition is read in `state`, which is not changed, so deletes of all firing effects
  // go first and adds win over them (PDDL's semantics).
  for (const auto& effect : op.effects)
    if (!effect.del.empty() && fire_effect(effect, state))
      for (AtomId atom : effect.del)
        clear_atom(out, atom);
  for (const auto& effect : op.effects)
    if (!effect.add.empty() && fire_effect(effect, state))
      for (AtomId atom : effect.add)
        set_atom(out, atom);
}

// Relaxed reachability (deletes, negative literals and non-conjunctive parts ignored): an
// operator that never becomes applicable in the relaxation never applies, and a goal atom the
// relaxation never reaches is never reached.
void PlanningTask::prune_unreachable() {
  std::vector<char> reached(static_cast<std::size_t>(atom_count_), 0);
  std::vector<char> processed(static_cast<std::size_t>(atom_count_), 0);
  std::vector<AtomId> queue;
  for (AtomId atom = 0; atom < atom_count_; ++atom) {
    if (holds(initial_.data(), atom)) {
      reached[atom] = 1;
      queue.push_back(atom);
    }
  }
  // Each (operator, effect) pair is a relaxed rule; -1 stands for the operator itself.
  struct Rule {
    int op;
    int effect;
    int missing;
  };
  std::vector<Rule> rules;
  std::vector<std::vector<int>> waiting(static_cast<std::size_t>(atom_count_));
  std::vector<char> op_fired(operators_.size(), 0);
  std::vector<int> ready;
  auto add_rule = [&](int op, int effect, const std::vector<AtomId>& needs) {
    // Atoms already processed no longer announce themselves: only the others are awaited.
    const int id = static_cast<int>(rules.size());
    int missing = 0;
    for (AtomId atom : needs) {
      if (processed[atom]) continue;
      waiting[atom].push_back(id);
      ++missing;
    }
    rules.push_back({op, effect, missing});
    if (missing == 0) ready.push_back(id);
  };
  for (std::size_t o = 0; o < operators_.size(); ++o) {
    add_rule(static_cast<int>(o), -1, operators_[o].pre.positive);
  }
  auto fire = [&](int id) {
    const Rule rule = rules[id];  // a copy: add_rule grows `rules`
    const Operator& op = operators_[rule.op];
    if (rule.effect < 0) {
      op_fired[rule.op] = 1;
      for (std::size_t e = 0; e < op.effects.size(); ++e)
        add_rule(rule.op, static_cast<int>(e), op.effects[e].condition_literals.positive);
      return;
    }
    for (AtomId atom : op.effects[rule.effect].add) {
      if (!reached[atom]) {
        reached[atom] = 1;
        queue.push_back(atom);
      }
    }
  };
  std::size_t head = 0;
  while (true) {
    while (!ready.empty()) {
      const int id = ready.back();
      ready.pop_back();
      fire(id);
    }
    if (head == queue.size()) break;
    const AtomId atom = queue[head++];
    processed[atom] = 1;
    for (int id : waiting[atom])
      if (--rules[id].missing == 0) ready.push_back(id);
  }
  std::vector<Operator> kept;
  for (std::size_t o = 0; o < operators_.size(); ++o)
    if (op_fired[o]) kept.push_back(std::move(operators_[o]));
  operators_ = std::move(kept);
  for (AtomId atom : goal_literals_.positive)
    if (!reached[atom]) unreachable_goals_.push_back(atom);
  std::vector<char> deleted(static_cast<std::size_t>(atom_count_), 0);
  for (const Operator& op : operators_)
    for (const OperatorEffect& e : op.effects)
      for (AtomId atom : e.del)
        deleted[static_cast<std::size_t>(atom)] = 1;
  for (AtomId atom : goal_literals_.negative)
    if (holds(initial_.data(), atom) && !deleted[static_cast<std::size_t>(atom)])
      undeletable_goals_.push_back(atom);
}

}  // namespace btcheck::plan
