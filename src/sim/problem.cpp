#include "btcheck/sim/problem.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

namespace btcheck::sim {

using domain::Formula;

std::string Variable::describe(const GroundProblem& problem) const {
  if (!group) return problem.atom_text(atoms.front());
  std::string out = "one of {";
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    if (i) out += ", ";
    out += problem.atom_text(atoms[i]);
  }
  return out + "}";
}

GroundProblem::GroundProblem(const domain::Domain& domain, const domain::Task& task)
    : domain_(&domain), task_(&task) {
  auto add_object = [&](const domain::ObjectDecl& object) {
    if (object_index_.count(object.name)) return;  // validate() reports real duplicates
    object_index_.emplace(object.name, static_cast<int>(object_names_.size()));
    object_names_.push_back(object.name);
    object_types_.push_back(object.type.empty() ? "object" : object.type);
  };
  for (const auto& constant : domain.constants)
    add_object(constant);
  for (const auto& object : task.objects)
    add_object(object);
  for (std::size_t i = 0; i < domain.predicates.size(); ++i)
    predicate_index_.emplace(domain.predicates[i].name, static_cast<int>(i));

  for (const auto& atom : task.init) {
    const AtomId id = intern_atom(atom, atom.where);
    if (std::find(initially_true_.begin(), initially_true_.end(), id) == initially_true_.end())
      initially_true_.push_back(id);
  }
  for (const auto& atom : task.unknown)
    add_unknown(atom);
  for (const auto& group : task.one_of)
    add_one_of(group);
  goal_ = ground_formula(task.goal, {});

  // Exogenous events are grounded over every binding of their parameters up front: the
  // environment may fire any of them at any boundary, whatever the tree names.
  for (std::size_t e = 0; e < domain.events.size(); ++e) {
    const auto& event = domain.events[e];
    std::vector<std::vector<int>> choices;
    for (const auto& param : event.params)
      choices.push_back(objects_of_type(param.type));
    std::size_t combinations = 1;
    for (const auto& c : choices)
      combinations *= std::max<std::size_t>(c.size(), 1);
    if (combinations > kMaxGroundings)
      throw InputError(event.where, fmt::format("event `{}` has {} groundings, more than the "
                                                "limit of {}",
                                                event.name, combinations, kMaxGroundings));
    for_each_combination(choices, [&](const std::vector<int>& args) {
      Binding binding;
      std::vector<std::string> names;
      for (std::size_t i = 0; i < args.size(); ++i) {
        binding.emplace_back(event.params[i].name, args[i]);
        names.push_back(object_names_[args[i]]);
      }
      GroundEvent ground;
      ground.event = static_cast<int>(e);
      ground.label = fmt::format("{}({})", event.name, fmt::join(names, ", "));
      ground.guard = ground_formula(event.guard, binding);
      ground.effects = ground_effects(event.effects, binding);
      ground.max_occurrences = event.max_occurrences;
      events_.push_back(std::move(ground));
    });
  }
}

int GroundProblem::find_object(const std::string& name) const {
  auto it = object_index_.find(name);
  return it == object_index_.end() ? -1 : it->second;
}

std::vector<int> GroundProblem::objects_of_type(const std::string& type) const {
  std::vector<int> out;
  for (int i = 0; i < object_count(); ++i)
    if (domain_->is_subtype(object_types_[i], type.empty() ? "object" : type)) out.push_back(i);
  return out;
}

int GroundProblem::predicate_index(const std::string& name, const SourceLocation& where) const {
  auto it = predicate_index_.find(name);
  if (it != predicate_index_.end()) return it->second;
  std::vector<std::string> names;
  for (const auto& p : domain_->predicates)
    names.push_back(p.name);
  throw InputError(where, fmt::format("unknown predicate `{}`{}", name, did_you_mean(name, names)));
}

namespace {
std::string atom_key(int predicate, const std::vector<int>& args) {
  std::string key(reinterpret_cast<const char*>(&predicate), sizeof predicate);
  key.append(reinterpret_cast<const char*>(args.data()), args.size() * sizeof(int));
  return key;
}
}  // namespace

AtomId GroundProblem::intern_atom(int predicate, const std::vector<int>& args) {
  auto [it, inserted] = atom_index_.try_emplace(atom_key(predicate, args), atom_count());
  if (inserted) {
    if (atom_predicate_.size() >= kMaxAtoms)
      throw InputError({domain_->source_file, 0, 0},
                       fmt::format("grounding needs more than {} atoms", kMaxAtoms));
    atom_predicate_.push_back(predicate);
    atom_args_.push_back(args);
  }
  return it->second;
}

AtomId GroundProblem::find_atom(const domain::GroundAtom& atom) const {
  auto p = predicate_index_.find(atom.predicate);
  if (p == predicate_index_.end()) return -1;
  std::vector<int> args;
  for (const auto& name : atom.args) {
    int id = find_object(name);
    if (id < 0) return -1;
    args.push_back(id);
  }
  auto it = atom_index_.find(atom_key(p->second, args));
  return it == atom_index_.end() ? -1 : it->second;
}

AtomId GroundProblem::intern_atom(const domain::GroundAtom& atom, const SourceLocation& where) {
  const int predicate = predicate_index(atom.predicate, where);
  const auto& decl = domain_->predicates[predicate];
  if (decl.params.size() != atom.args.size())
    throw InputError(
        where, fmt::format("`{}` takes {} argument{}, got {}", atom.predicate, decl.params.size(),
                           decl.params.size() == 1 ? "" : "s", atom.args.size()));
  std::vector<int> args;
  for (const auto& name : atom.args) {
    int id = find_object(name);
    if (id < 0)
      throw InputError(
          where, fmt::format("unknown object `{}`{}", name, did_you_mean(name, object_names_)));
    args.push_back(id);
  }
  return intern_atom(predicate, args);
}

std::string GroundProblem::atom_text(AtomId atom) const {
  return atom_text(atom_predicate_[atom], atom_args_[atom]);
}

std::string GroundProblem::atom_text(int predicate, const std::vector<int>& args) const {
  std::string out = "(" + domain_->predicates[predicate].name;
  for (int arg : args)
    out += " " + object_names_[arg];
  return out + ")";
}

std::vector<std::string> GroundProblem::achievers(AtomId atom, bool make_true) const {
  const std::string& name = domain_->predicates[atom_predicate_[atom]].name;
  const std::vector<int>& objects = atom_args_[atom];
  // The type of variable `var` in an effect of `action`: a forall variable or a parameter.
  auto variable_type = [](const domain::Action& action, const domain::Effect& effect,
                          const std::string& var) -> const std::string* {
    for (const auto& v : effect.forall)
      if (v.name == var) return &v.type;
    for (const auto& p : action.params)
      if (p.name == var) return &p.type;
    return nullptr;
  };
  auto matches = [&](const domain::Action& action, const domain::Effect& effect,
                     const domain::AtomTemplate& templ) {
    if (templ.predicate != name || templ.args.size() != objects.size()) return false;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const domain::Term& term = templ.args[i];
      if (term.kind == domain::Term::Kind::constant) {
        if (term.name != object_names_[objects[i]]) return false;
      } else if (const std::string* type = variable_type(action, effect, term.name)) {
        if (!domain_->is_subtype(object_types_[objects[i]], type->empty() ? "object" : *type))
          return false;
      }
    }
    return true;
  };
  std::vector<std::string> out;
  for (const auto& action : domain_->actions) {
    bool found = false;
    for (const auto& effect : action.effects)
      for (const auto& templ : make_true ? effect.add : effect.del)
        found = found || matches(action, effect, templ);
    if (found) out.push_back(action.name);
  }
  return out;
}

int GroundProblem::resolve_term(const domain::Term& term, const Binding& binding) const {
  if (term.kind == domain::Term::Kind::variable) {
    for (auto it = binding.rbegin(); it != binding.rend(); ++it)
      if (it->first == term.name) return it->second;
    throw InputError(term.where, fmt::format("variable `?{}` is not bound", term.name));
  }
  const int id = find_object(term.name);
  if (id < 0)
    throw InputError(term.where, fmt::format("unknown object `{}`{}", term.name,
                                             did_you_mean(term.name, object_names_)));
  return id;
}

bool GroundProblem::trait_holds(const domain::Predicate& trait,
                                const std::vector<int>& args) const {
  return trait.trait_holds_for(object_type(args.at(0)), *domain_);
}

FormulaId GroundProblem::ground_formula(const Formula& formula, const Binding& binding) {
  const FormulaId root = static_cast<FormulaId>(formula_nodes_.size());
  Binding scratch = binding;
  emit_formula(formula, scratch);
  return root;
}

// Emits `formula` in prefix order. Quantifiers expand over the finite object set; constant
// sub-results are kept as truth/falsity nodes (evaluation short-circuits over them cheaply).
void GroundProblem::emit_formula(const Formula& formula, Binding& binding) {
  if (formula_nodes_.size() >= kMaxFormulaNodes)
    throw InputError(formula.where,
                     fmt::format("grounded formulas exceed {} nodes", kMaxFormulaNodes));
  const std::size_t self = formula_nodes_.size();
  formula_nodes_.push_back({});
  auto finish = [&](FormulaNode::Op op, int32_t arg, int32_t children) {
    formula_nodes_[self].op = op;
    formula_nodes_[self].arg = arg;
    formula_nodes_[self].children = children;
    formula_nodes_[self].size = static_cast<int32_t>(formula_nodes_.size() - self);
  };
  using K = Formula::Kind;
  using Op = FormulaNode::Op;
  switch (formula.kind) {
    case K::truth:
      return finish(Op::truth, 0, 0);
    case K::falsity:
      return finish(Op::falsity, 0, 0);
    case K::atom: {
      const int predicate = predicate_index(formula.predicate, formula.where);
      std::vector<int> args;
      for (const auto& term : formula.args)
        args.push_back(resolve_term(term, binding));
      // A type trait is fixed by the object's type: a constant, not a state bit.
      if (const auto& decl = domain_->predicates[predicate]; decl.is_trait())
        return finish(trait_holds(decl, args) ? Op::truth : Op::falsity, 0, 0);
      return finish(Op::atom, intern_atom(predicate, args), 0);
    }
    case K::equal: {
      const bool same =
          resolve_term(formula.args.at(0), binding) == resolve_term(formula.args.at(1), binding);
      return finish(same ? Op::truth : Op::falsity, 0, 0);
    }
    case K::negation:
      emit_formula(formula.children.at(0), binding);
      return finish(Op::negation, 0, 1);
    case K::conjunction:
    case K::disjunction:
      for (const auto& child : formula.children)
        emit_formula(child, binding);
      return finish(formula.kind == K::conjunction ? Op::conjunction : Op::disjunction, 0,
                    static_cast<int32_t>(formula.children.size()));
    case K::implication: {
      // (imply a b) == (or (not a) b)
      const std::size_t negation = formula_nodes_.size();
      formula_nodes_.push_back({});
      emit_formula(formula.children.at(0), binding);
      formula_nodes_[negation] = {Op::negation, 0,
                                  static_cast<int32_t>(formula_nodes_.size() - negation), 1};
      emit_formula(formula.children.at(1), binding);
      return finish(Op::disjunction, 0, 2);
    }
    case K::forall:
    case K::exists:
    case K::at_most:
    case K::at_least: {
      // One child per binding of the quantified variables and formula: a quantifier and the
      // object form of counting have one formula; the list form of counting has no variables
      // (one empty binding) and counts each of its formulas.
      std::vector<std::vector<int>> choices;
      for (const auto& v : formula.variables)
        choices.push_back(objects_of_type(v.type));
      int32_t count = 0;
      for_each_combination(choices, [&](const std::vector<int>& values) {
        const std::size_t mark = binding.size();
        for (std::size_t i = 0; i < values.size(); ++i)
          binding.emplace_back(formula.variables[i].name, values[i]);
        for (const Formula& child : formula.children) {
          emit_formula(child, binding);
          ++count;
        }
        binding.resize(mark);
      });
      switch (formula.kind) {
        case K::forall:
          return finish(Op::conjunction, 0, count);
        case K::exists:
          return finish(Op::disjunction, 0, count);
        case K::at_most:
          return finish(Op::at_most, formula.bound, count);
        default:
          return finish(Op::at_least, formula.bound, count);
      }
    }
  }
}

std::vector<GroundEffect> GroundProblem::ground_effects(const std::vector<domain::Effect>& effects,
                                                        const Binding& binding) {
  std::vector<GroundEffect> out;
  for (const auto& effect : effects) {
    std::vector<std::vector<int>> choices;
    for (const auto& v : effect.forall)
      choices.push_back(objects_of_type(v.type));
    for_each_combination(choices, [&](const std::vector<int>& values) {
      Binding local = binding;
      for (std::size_t i = 0; i < values.size(); ++i)
        local.emplace_back(effect.forall[i].name, values[i]);
      GroundEffect ground;
      if (!effect.condition.is_truth()) ground.condition = ground_formula(effect.condition, local);
      auto atoms = [&](const std::vector<domain::AtomTemplate>& templates) {
        std::vector<AtomId> ids;
        for (const auto& t : templates) {
          std::vector<int> args;
          for (const auto& term : t.args)
            args.push_back(resolve_term(term, local));
          ids.push_back(intern_atom(predicate_index(t.predicate, t.where), args));
        }
        return ids;
      };
      ground.add = atoms(effect.add);
      ground.del = atoms(effect.del);
      out.push_back(std::move(ground));
      if (out.size() > kMaxGroundings)
        throw InputError(effect.where, "effect groundings exceed the limit");
    });
  }
  return out;
}

namespace {
std::string call_label(const std::string& name, const std::vector<int>& args,
                       const GroundProblem& problem) {
  std::string out = name + "(";
  for (std::size_t i = 0; i < args.size(); ++i)
    out += (i ? ", " : "") + problem.object_name(args[i]);
  return out + ")";
}
GroundProblem::Binding bind(const std::vector<domain::Parameter>& params,
                            const std::vector<int>& args) {
  GroundProblem::Binding binding;
  for (std::size_t i = 0; i < params.size(); ++i)
    binding.emplace_back(params[i].name, args[i]);
  return binding;
}
}  // namespace

std::vector<WordEdit> word_edits(const std::vector<GroundEffect>& effects) {
  std::map<int32_t, WordEdit> by_word;
  auto mark = [&](AtomId a, uint64_t WordEdit::*field) {
    WordEdit& edit = by_word[a >> 6];
    edit.word = a >> 6;
    edit.*field |= uint64_t{1} << (a & 63);
  };
  for (const auto& effect : effects) {
    for (AtomId a : effect.del)
      mark(a, &WordEdit::del);
    for (AtomId a : effect.add)
      mark(a, &WordEdit::add);
  }
  std::vector<WordEdit> out;
  for (const auto& [word, edit] : by_word)
    out.push_back(edit);
  return out;
}

int GroundProblem::ground_action(int action, const std::vector<int>& args) {
  const std::string key = atom_key(action, args);
  auto it = action_index_.find(key);
  if (it != action_index_.end()) return it->second;
  const auto& decl = domain_->actions[action];
  const Binding binding = bind(decl.params, args);
  GroundAction ground;
  ground.action = action;
  ground.args = args;
  ground.label = call_label(decl.name, args, *this);
  ground.precondition = ground_formula(decl.precondition, binding);
  ground.effects = ground_effects(decl.effects, binding);
  ground.duration_ticks = decl.duration_ticks;
  for (const auto& outcome : decl.failure_outcomes)
    ground.failure_outcomes.push_back(
        {outcome.name, ground_effects(outcome.effects, binding),
         outcome.when.is_truth() ? FormulaId{-1} : ground_formula(outcome.when, binding)});
  ground.unconditional =
      std::all_of(ground.effects.begin(), ground.effects.end(),
                  [](const GroundEffect& e) { return e.condition == kNoFormula; });
  if (ground.unconditional) ground.edits = word_edits(ground.effects);
  actions_.push_back(std::move(ground));
  return action_index_[key] = static_cast<int>(actions_.size() - 1);
}

int GroundProblem::ground_condition(int condition, const std::vector<int>& args) {
  const std::string key = "c" + atom_key(condition, args);
  auto it = condition_index_.find(key);
  if (it != condition_index_.end()) return it->second;
  const auto& decl = domain_->conditions[condition];
  GroundCondition ground;
  ground.label = call_label(decl.name, args, *this);
  ground.formula = ground_formula(decl.formula, bind(decl.params, args));
  conditions_.push_back(std::move(ground));
  return condition_index_[key] = static_cast<int>(conditions_.size() - 1);
}

int GroundProblem::ground_predicate_condition(int predicate, const std::vector<int>& args) {
  const std::string key = "p" + atom_key(predicate, args);
  auto it = condition_index_.find(key);
  if (it != condition_index_.end()) return it->second;
  GroundCondition ground;
  ground.label = atom_text(predicate, args);
  ground.formula = static_cast<FormulaId>(formula_nodes_.size());
  // A type trait is a constant, not a state bit: it gets no atom.
  const auto& decl = domain_->predicates[predicate];
  if (decl.is_trait()) {
    const auto op = trait_holds(decl, args) ? FormulaNode::Op::truth : FormulaNode::Op::falsity;
    formula_nodes_.push_back({op, 0, 1, 0});
  } else {
    formula_nodes_.push_back({FormulaNode::Op::atom, intern_atom(predicate, args), 1, 0});
  }
  conditions_.push_back(std::move(ground));
  return condition_index_[key] = static_cast<int>(conditions_.size() - 1);
}

void GroundProblem::add_variable(Variable variable, const SourceLocation& where) {
  for (AtomId atom : variable.atoms) {
    if (atom_variable_.size() <= static_cast<std::size_t>(atom))
      atom_variable_.resize(atom + 1, -1);
    if (atom_variable_[atom] >= 0)
      throw InputError(where, fmt::format("atom {} is already uncertain ({})", atom_text(atom),
                                          variables_[atom_variable_[atom]].describe(*this)));
    atom_variable_[atom] = static_cast<int>(variables_.size());
    // An uncertain atom's value comes from the enumeration, not from :init.
    initially_true_.erase(std::remove(initially_true_.begin(), initially_true_.end(), atom),
                          initially_true_.end());
  }
  variables_.push_back(std::move(variable));
}

void GroundProblem::add_unknown(const domain::GroundAtom& atom) {
  add_variable({false, {intern_atom(atom, atom.where)}}, atom.where);
}

void GroundProblem::add_one_of(const std::vector<domain::GroundAtom>& atoms) {
  Variable group{true, {}};
  SourceLocation where = atoms.empty() ? SourceLocation{} : atoms.front().where;
  if (atoms.size() < 2) throw InputError(where, "a one-of group needs at least two atoms");
  for (const auto& atom : atoms) {
    const AtomId id = intern_atom(atom, atom.where);
    if (std::find(group.atoms.begin(), group.atoms.end(), id) != group.atoms.end())
      throw InputError(atom.where,
                       fmt::format("atom {} appears twice in a one-of group", atom_text(id)));
    group.atoms.push_back(id);
  }
  add_variable(std::move(group), where);
}

uint64_t GroundProblem::initial_state_count() const {
  uint64_t count = 1;
  for (const auto& v : variables_) {
    const uint64_t size = static_cast<uint64_t>(v.domain_size());
    if (count > std::numeric_limits<uint64_t>::max() / size)
      return std::numeric_limits<uint64_t>::max();
    count *= size;
  }
  return count;
}

}  // namespace btcheck::sim
