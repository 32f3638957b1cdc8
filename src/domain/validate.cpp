// The validator every reader's output goes through: names, arities, types, scopes and the
// rules of the formula language, each error an InputError at the declaration with a
// did-you-mean. Readers call validate(); nothing here reads files.

#include <algorithm>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "domain/text.hpp"

namespace btcheck::domain {

namespace {

// Names end up in PDDL-syntax text (messages, traces, the CLI's --vary), so they must read
// back as one symbol.
bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c <= ' ' || c == '(' || c == ')' || c == ';' || c == 0x7F) return false;
  }
  return true;
}

// Words that parse_formula_text / parse_effect_text read as connectives, so a predicate of
// that name could never be written in a formula.
bool is_formula_keyword(const std::string& name) {
  static const std::vector<std::string> keywords = {
      "and", "or", "not", "imply", "forall", "exists", "at-most", "at-least", "when", "="};
  return std::find(keywords.begin(), keywords.end(), lower_ascii(name)) != keywords.end();
}

const char* kind_name(Formula::Kind kind) {
  switch (kind) {
    case Formula::Kind::forall:
      return "forall";
    case Formula::Kind::exists:
      return "exists";
    case Formula::Kind::at_most:
      return "at-most";
    case Formula::Kind::at_least:
      return "at-least";
    case Formula::Kind::negation:
      return "not";
    case Formula::Kind::implication:
      return "imply";
    default:
      return "formula";
  }
}

class DomainValidator {
 public:
  explicit DomainValidator(const Domain& d) : d_(d) {
    for (const auto& t : d.types)
      types_.emplace(t.name, &t);
    for (const auto& p : d.predicates)
      predicates_.emplace(p.name, &p);
    objects_.reserve(d.constants.size());
    for (const auto& c : d.constants)
      objects_.emplace(c.name, c.type);
    number_types();
  }

  void domain();
  void task(const Task& t);

 private:
  struct Bound {
    std::string name;
    std::string type;
  };
  using Scope = std::vector<Bound>;

  [[noreturn]] void fail(SourceLocation where, const std::string& message,
                         std::string help = {}) const {
    if (where.file.empty()) where.file = file_;
    throw InputError(std::move(where), message, std::move(help));
  }

  static const SourceLocation& at(const SourceLocation& primary, const SourceLocation& fallback) {
    return primary.known() ? primary : fallback;
  }

  void name(const std::string& n, const std::string& what, const SourceLocation& where) const {
    if (!valid_name(n)) {
      fail(where, "invalid " + what + " name " + quoted(n) +
                      ": names must be non-empty and cannot contain spaces, parentheses or `;`");
    }
  }

  // Detects a repeated name; `seen` maps names to where they were first declared.
  void unique(std::unordered_map<std::string, SourceLocation>& seen, const std::string& n,
              const std::string& what, const SourceLocation& where) const {
    auto [it, fresh] = seen.emplace(n, where);
    if (!fresh) {
      fail(where, "duplicate " + what + " " + quoted(n) +
                      (it->second.known() ? "; first declared at " + to_string(it->second) : ""));
    }
  }

  std::vector<std::string> type_names() const {
    std::vector<std::string> out{"object"};
    for (const auto& t : d_.types)
      out.push_back(t.name);
    return out;
  }

  void known_type(const std::string& type, const SourceLocation& where) const {
    if (type == "object" || types_.count(type) != 0) return;
    if (type.rfind("(either", 0) == 0) {
      fail(where,
           "`either` types are only read in PDDL files; declare a common supertype "
           "instead");
    }
    fail(where, "unknown type " + quoted(type) + did_you_mean(type, type_names()));
  }

  // Like Domain::is_subtype, but in constant time for the types of the forest numbering (a
  // hostile 100,000-deep hierarchy must not make every argument check walk it); types on a
  // cycle are not numbered and take the bounded walk.
  bool is_sub(const std::string& type, const std::string& ancestor) const {
    if (type == ancestor || ancestor == "object") return true;
    const auto t = interval_.find(type), a = interval_.find(ancestor);
    if (t != interval_.end() && a != interval_.end()) {
      return a->second.first <= t->second.first && t->second.first < a->second.second;
    }
    const std::string* current = &type;
    for (std::size_t steps = 0; steps <= types_.size(); ++steps) {
      auto it = types_.find(*current);
      if (it == types_.end() || it->second->parent.empty()) return false;
      if (it->second->parent == ancestor) return true;
      current = &it->second->parent;
    }
    return false;
  }

  void number_types();
  void types();
  void parameter_names(const std::vector<Parameter>& params, const std::string& owner,
                       const SourceLocation& owner_where) const;
  void parameters(const std::vector<Parameter>& params, const std::string& owner,
                  const SourceLocation& owner_where);
  void custom_nodes(const std::unordered_map<std::string, SourceLocation>& conditions,
                    const std::unordered_map<std::string, SourceLocation>& actions) const;
  void queries(const std::unordered_map<std::string, SourceLocation>& conditions,
               const std::unordered_map<std::string, SourceLocation>& actions,
               const std::unordered_map<std::string, SourceLocation>& predicates) const;
  void answer_type(const Query& q, const std::string& argument, const std::string& type) const;
  void query_answers_exist(const Task& t) const;
  void bind(Scope& scope, const std::vector<Parameter>& vars, const SourceLocation& fallback) const;
  std::string term(const Term& t, const Scope& scope, const SourceLocation& fallback) const;
  void call(const ActionCall& c, const Action& caller, const Scope& scope) const;
  void atom(const std::string& predicate, const std::vector<Term>& args,
            const SourceLocation& where, const Scope& scope) const;
  void formula(const Formula& f, Scope& scope, const SourceLocation& fallback) const;
  void counting(const Formula& f, Scope& scope, const SourceLocation& where) const;
  void effects(const std::vector<Effect>& effects, Scope& scope,
               const SourceLocation& fallback) const;
  // Fails when `predicate` is a type trait, which `consequence` may not touch.
  void not_a_trait(const std::string& predicate, const SourceLocation& where,
                   const std::string& consequence) const;
  void ground(const GroundAtom& a, const SourceLocation& fallback) const;

  const Domain& d_;
  std::string file_ = d_.source_file;
  std::unordered_map<std::string, const TypeDecl*> types_;
  std::unordered_map<std::string, const Predicate*> predicates_;
  std::unordered_map<std::string, std::string> objects_;  // constants (and task objects): type
  // Pre-order entry and exit numbers of each type in the forest of parent links: `a` is an
  // ancestor of `t` exactly when t's entry number lies in a's range.
  std::unordered_map<std::string, std::pair<int, int>> interval_;
};

void DomainValidator::number_types() {
  std::unordered_map<std::string, std::vector<const TypeDecl*>> children;
  std::vector<const TypeDecl*> roots;
  for (const auto& [name, t] : types_) {
    if (t->parent.empty() || t->parent == "object" || types_.count(t->parent) == 0) {
      roots.push_back(t);
    } else {
      children[t->parent].push_back(t);
    }
  }
  // Iterative depth-first numbering (no recursion on a deep hierarchy). Types on a cycle are
  // unreachable from the roots and stay unnumbered.
  int counter = 0;
  std::vector<std::pair<const TypeDecl*, std::size_t>> stack;
  for (const TypeDecl* root : roots) {
    stack.emplace_back(root, 0);
    interval_[root->name].first = counter++;
    while (!stack.empty()) {
      auto& [t, next] = stack.back();
      const auto& kids = children[t->name];
      if (next < kids.size()) {
        const TypeDecl* kid = kids[next++];
        interval_[kid->name].first = counter++;
        stack.emplace_back(kid, 0);
      } else {
        interval_[t->name].second = counter;
        stack.pop_back();
      }
    }
  }
}

void DomainValidator::types() {
  std::unordered_map<std::string, SourceLocation> seen;
  for (const auto& t : d_.types) {
    name(t.name, "type", t.where);
    if (t.name == "object" && !t.parent.empty() && t.parent != "object") {
      fail(t.where, "the built-in type `object` cannot have a parent type");
    }
    unique(seen, t.name, "type", t.where);
  }
  for (const auto& t : d_.types) {
    if (!t.parent.empty()) known_type(t.parent, t.where);
  }
  // Parent links form a forest unless some chain comes back to itself. Colouring (0 new,
  // 1 on the current chain, 2 finished) finds a cycle in one pass over all types.
  std::unordered_map<std::string, int> colour;
  for (const auto& start : d_.types) {
    if (colour[start.name] != 0) continue;
    std::vector<const TypeDecl*> chain;
    const TypeDecl* t = &start;
    while (t != nullptr && colour[t->name] == 0) {
      colour[t->name] = 1;
      chain.push_back(t);
      auto parent = t->parent.empty() ? types_.end() : types_.find(t->parent);
      t = parent == types_.end() ? nullptr : parent->second;
    }
    if (t != nullptr && colour[t->name] == 1) {
      std::string path;
      std::size_t shown = 0;
      auto first = std::find(chain.begin(), chain.end(), t);
      for (auto it = first; it != chain.end(); ++it, ++shown) {
        if (shown == 10) {
          path += " -> ...";
          break;
        }
        path += (path.empty() ? "" : " -> ") + (*it)->name;
      }
      fail(t->where,
           "type " + quoted(t->name) + " is its own ancestor: " + path + " -> " + t->name);
    }
    for (const TypeDecl* done : chain)
      colour[done->name] = 2;
  }
}

void DomainValidator::parameter_names(const std::vector<Parameter>& params,
                                      const std::string& owner,
                                      const SourceLocation& owner_where) const {
  std::unordered_map<std::string, SourceLocation> seen;
  for (const auto& p : params) {
    const SourceLocation& where = at(p.where, owner_where);
    if (!p.name.empty() && p.name[0] == '?') {
      fail(where, "invalid parameter name " + quoted(p.name) + " of " + quoted(owner) +
                      ": write it without the leading `?`");
    }
    name(p.name, "parameter", where);
    if (!seen.emplace(p.name, where).second) {
      fail(where, "duplicate parameter " + quoted_var(p.name) + " of " + quoted(owner));
    }
  }
}

void DomainValidator::parameters(const std::vector<Parameter>& params, const std::string& owner,
                                 const SourceLocation& owner_where) {
  parameter_names(params, owner, owner_where);
  for (const auto& p : params)
    known_type(p.type, at(p.where, owner_where));
}

// A query's call stands where an object is expected (`go_to(locate("table"))`), so its name
// must differ from every other name a call can mean, and what it names must be an object of
// the type it returns. Its parameters are the strings the code writes, not objects.
void DomainValidator::queries(
    const std::unordered_map<std::string, SourceLocation>& conditions,
    const std::unordered_map<std::string, SourceLocation>& actions,
    const std::unordered_map<std::string, SourceLocation>& predicates) const {
  std::unordered_map<std::string, SourceLocation> seen;
  for (const auto& q : d_.queries) {
    name(q.name, "query", q.where);
    unique(seen, q.name, "query", q.where);
    const char* other = conditions.count(q.name) != 0   ? "condition"
                        : actions.count(q.name) != 0    ? "action"
                        : predicates.count(q.name) != 0 ? "predicate"
                                                        : nullptr;
    if (other != nullptr) {
      fail(q.where, quoted(q.name) + " is both a query and " + (other[0] == 'a' ? "an " : "a ") +
                        other + "; API names must be unique");
    }
    if (q.params.empty()) {
      fail(q.where, "query " + quoted(q.name) +
                        " has no parameter: its first argument selects the object it names");
    }
    parameter_names(q.params, q.name, q.where);
    for (const auto& p : q.params) {
      if (p.type != "string") {
        fail(at(p.where, q.where), "parameter " + quoted(p.name) + " of query " + quoted(q.name) +
                                       " has type " + quoted(p.type) +
                                       ": a query's parameters are strings (leave the type out "
                                       "or write \"string\")");
      }
    }
    known_type(q.returns, q.where);
    for (const auto& [argument, object] : q.answers) {
      name(object, "object", q.where);
      // Answers may name task objects, which only validate(task, domain) knows.
      if (auto it = objects_.find(object); it != objects_.end())
        answer_type(q, argument, it->second);
    }
  }
}

void DomainValidator::answer_type(const Query& q, const std::string& argument,
                                  const std::string& type) const {
  const std::string& object = q.answers.at(argument);
  if (!is_sub(type, q.returns)) {
    fail(q.where, "query " + quoted(q.name) + " answers " + quoted(argument) + " with " +
                      quoted(object) + " of type " + quoted(type) + ", but it returns " +
                      quoted(q.returns));
  }
}

// Adds quantified or forall variables to `scope`. Shadowing is refused: a grounding binds
// names, and two variables of one name in nested scopes are a mistake more often than not.
void DomainValidator::bind(Scope& scope, const std::vector<Parameter>& vars,
                           const SourceLocation& fallback) const {
  for (const auto& v : vars) {
    const SourceLocation& where = at(v.where, fallback);
    if (!v.name.empty() && v.name[0] == '?') {
      fail(where, "invalid variable name " + quoted(v.name) + ": write it without the leading `?`");
    }
    name(v.name, "variable", where);
    for (const auto& b : scope) {
      if (b.name == v.name) fail(where, "variable " + quoted_var(v.name) + " is already bound");
    }
    known_type(v.type, where);
    scope.push_back({v.name, v.type});
  }
}

std::string DomainValidator::term(const Term& t, const Scope& scope,
                                  const SourceLocation& fallback) const {
  const SourceLocation& where = at(t.where, fallback);
  if (t.kind == Term::Kind::variable) {
    for (auto it = scope.rbegin(); it != scope.rend(); ++it) {
      if (it->name == t.name) return it->type;
    }
    std::vector<std::string> names;
    for (const auto& b : scope)
      names.push_back("?" + b.name);
    fail(where, "unbound variable " + quoted_var(t.name) + did_you_mean("?" + t.name, names));
  }
  auto it = objects_.find(t.name);
  if (it == objects_.end()) {
    std::vector<std::string> names;
    for (const auto& [n, type] : objects_)
      names.push_back(n);
    std::sort(names.begin(), names.end());  // deterministic suggestions
    fail(where, "unknown object " + quoted(t.name) + did_you_mean(t.name, names));
  }
  return it->second;
}

void DomainValidator::atom(const std::string& predicate, const std::vector<Term>& args,
                           const SourceLocation& where, const Scope& scope) const {
  auto it = predicates_.find(predicate);
  if (it == predicates_.end()) {
    std::vector<std::string> names;
    for (const auto& p : d_.predicates)
      names.push_back(p.name);
    fail(where, "unknown predicate " + quoted(predicate) + did_you_mean(predicate, names));
  }
  const Predicate& p = *it->second;
  if (args.size() != p.params.size()) {
    fail(where, quoted(predicate) + " takes " + arguments(p.params.size()) + ", but " +
                    std::to_string(args.size()) + (args.size() == 1 ? " is" : " are") + " given");
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string type = term(args[i], scope, where);
    const std::string& wanted = p.params[i].type;
    // A constant has one definite type, so it must fit. A variable only has to overlap the
    // parameter's type (`?o - object` may be used where a `block` is wanted: bindings that
    // are not blocks just make the atom false); disjoint types are a mistake.
    const bool fits = args[i].kind == Term::Kind::constant
                          ? is_sub(type, wanted)
                          : is_sub(type, wanted) || is_sub(wanted, type);
    if (!fits) {
      const std::string shown =
          args[i].kind == Term::Kind::variable ? quoted_var(args[i].name) : quoted(args[i].name);
      fail(at(args[i].where, where), "argument " + std::to_string(i + 1) + " of " +
                                         quoted(predicate) + " must be of type " + quoted(wanted) +
                                         ", but " + shown + " is of type " + quoted(type));
    }
  }
}

void DomainValidator::formula(const Formula& f, Scope& scope,
                              const SourceLocation& fallback) const {
  const SourceLocation& where = at(f.where, fallback);
  auto children = [&](std::size_t wanted) {
    if (f.children.size() != wanted) {
      fail(where, std::string("`") + kind_name(f.kind) + "` takes exactly " +
                      (wanted == 1 ? "one formula" : "two formulas") + ", but " +
                      std::to_string(f.children.size()) + " are given");
    }
  };
  switch (f.kind) {
    case Formula::Kind::truth:
    case Formula::Kind::falsity:
      return;
    case Formula::Kind::atom:
      atom(f.predicate, f.args, where, scope);
      return;
    case Formula::Kind::equal:
      if (f.args.size() != 2) {
        fail(where, "`=` takes exactly two terms, but " + std::to_string(f.args.size()) +
                        (f.args.size() == 1 ? " is" : " are") + " given");
      }
      for (const auto& t : f.args)
        term(t, scope, where);
      return;
    case Formula::Kind::negation:
      children(1);
      formula(f.children[0], scope, where);
      return;
    case Formula::Kind::implication:
      children(2);
      for (const auto& c : f.children)
        formula(c, scope, where);
      return;
    case Formula::Kind::conjunction:
    case Formula::Kind::disjunction:
      for (const auto& c : f.children)
        formula(c, scope, where);
      return;
    case Formula::Kind::at_most:
    case Formula::Kind::at_least:
      counting(f, scope, where);
      return;
    case Formula::Kind::forall:
    case Formula::Kind::exists: {
      children(1);
      const std::size_t depth = scope.size();
      bind(scope, f.variables, where);
      formula(f.children[0], scope, where);
      scope.resize(depth);
      return;
    }
  }
}

// `(at-most K (?x - t) f)` counts the bindings that satisfy one formula; without variables,
// `(at-most K f1 f2 ...)` counts the formulas that hold. Over a list the count ranges over
// 0..n, so a bound that decides it without looking (at-most n or more, at-least 0 or more
// than n) is refused as a mistake.
void DomainValidator::counting(const Formula& f, Scope& scope, const SourceLocation& where) const {
  const std::string head =
      std::string("`") + kind_name(f.kind) + " " + std::to_string(f.bound) + "`";
  if (f.bound < 0)
    fail(where, "negative bound " + std::to_string(f.bound) + " in `" + kind_name(f.kind) + "`");
  const std::size_t n = f.children.size();
  if (!f.variables.empty() && n != 1) {
    fail(where, std::string("`") + kind_name(f.kind) + "` over variables takes exactly one " +
                    "formula, but " + std::to_string(n) + " are given");
  }
  if (f.variables.empty()) {
    if (n == 0) fail(where, head + " needs formulas to count");
    const bool at_most = f.kind == Formula::Kind::at_most;
    if (at_most ? static_cast<std::size_t>(f.bound) >= n
                : f.bound == 0 || static_cast<std::size_t>(f.bound) > n) {
      fail(where, head + " over " + std::to_string(n) + (n == 1 ? " formula" : " formulas") +
                      (at_most || f.bound == 0 ? " always holds" : " never holds") +
                      "; the bound must be " +
                      (at_most ? "less than the number of formulas"
                               : "between 1 and the number of formulas"));
    }
  }
  const std::size_t depth = scope.size();
  bind(scope, f.variables, where);
  for (const auto& c : f.children)
    formula(c, scope, where);
  scope.resize(depth);
}

void DomainValidator::not_a_trait(const std::string& predicate, const SourceLocation& where,
                                  const std::string& consequence) const {
  auto it = predicates_.find(predicate);
  if (it == predicates_.end() || !it->second->is_trait()) return;
  fail(where, quoted(predicate) + " is a type trait (`true_for_types`): it holds by the object's " +
                  "type alone, so " + consequence);
}

void DomainValidator::effects(const std::vector<Effect>& effects, Scope& scope,
                              const SourceLocation& fallback) const {
  for (const auto& e : effects) {
    const SourceLocation& where = at(e.where, fallback);
    const std::size_t depth = scope.size();
    bind(scope, e.forall, where);
    formula(e.condition, scope, where);
    for (const auto* changes : {&e.del, &e.add}) {
      for (const auto& a : *changes) {
        atom(a.predicate, a.args, at(a.where, where), scope);
        not_a_trait(a.predicate, at(a.where, where), "an effect cannot change it");
      }
    }
    scope.resize(depth);
  }
}

void DomainValidator::domain() {
  types();

  std::unordered_map<std::string, SourceLocation> constants;
  for (const auto& c : d_.constants) {
    name(c.name, "constant", c.where);
    if (c.name[0] == '?') fail(c.where, "invalid constant name " + quoted(c.name));
    unique(constants, c.name, "constant", c.where);
    known_type(c.type, c.where);
  }

  std::unordered_map<std::string, SourceLocation> predicates;
  for (const auto& p : d_.predicates) {
    name(p.name, "predicate", p.where);
    if (is_formula_keyword(p.name)) {
      fail(p.where, quoted(p.name) + " cannot be a predicate name: it is a formula keyword");
    }
    unique(predicates, p.name, "predicate", p.where);
    parameters(p.params, p.name, p.where);
  }

  std::unordered_map<std::string, SourceLocation> conditions;
  for (const auto& c : d_.conditions) {
    name(c.name, "condition", c.where);
    unique(conditions, c.name, "condition", c.where);
    parameters(c.params, c.name, c.where);
    Scope scope;
    for (const auto& p : c.params)
      scope.push_back({p.name, p.type});
    formula(c.formula, scope, c.where);
  }

  std::unordered_map<std::string, SourceLocation> actions;
  for (const auto& a : d_.actions) {
    name(a.name, "action", a.where);
    unique(actions, a.name, "action", a.where);
    if (auto it = conditions.find(a.name); it != conditions.end()) {
      fail(a.where, quoted(a.name) +
                        " is both a condition and an action; API names must be "
                        "unique");
    }
    parameters(a.params, a.name, a.where);
    if (a.duration_ticks < 0) {
      fail(a.where, "negative duration " + std::to_string(a.duration_ticks) + " of action " +
                        quoted(a.name));
    }
    Scope scope;
    for (const auto& p : a.params)
      scope.push_back({p.name, p.type});
    formula(a.precondition, scope, a.where);
    effects(a.effects, scope, a.where);
    std::unordered_map<std::string, SourceLocation> outcomes;
    for (const auto& o : a.failure_outcomes) {
      name(o.name, "failure outcome", at(o.where, a.where));
      unique(outcomes, o.name, "failure outcome", at(o.where, a.where));
      effects(o.effects, scope, at(o.where, a.where));
      formula(o.when, scope, at(o.where, a.where));
    }
  }

  for (const auto& a : d_.actions) {
    Scope scope;
    for (const auto& p : a.params)
      scope.push_back({p.name, p.type});
    for (const auto& alternative : a.recovery) {
      for (const auto& c : alternative)
        call(c, a, scope);
    }
    for (const auto& c : a.decomposition)
      call(c, a, scope);
  }

  // With the PDDL binding rule a predicate is a condition too, so it must not clash with a
  // declared condition, nor with an action: a compact leaf `<open/>` (or a Code-BT call
  // `open()`) would silently mean one of them.
  if (d_.predicates_are_conditions) {
    for (const auto& p : d_.predicates) {
      if (conditions.count(p.name) != 0) {
        fail(p.where, quoted(p.name) +
                          " is both a predicate and a condition; with predicates "
                          "usable as conditions, their names must differ");
      }
      if (const auto action = actions.find(p.name); action != actions.end()) {
        fail(action->second,
             quoted(p.name) + " is both an action and a predicate (declared at " +
                 to_string(p.where) + "); with predicates usable as conditions, a leaf " +
                 quoted("<" + p.name + "/>") + " could mean either",
             "rename the action or the predicate, e.g. the action to `do-" + p.name + "`");
      }
    }
  }

  std::unordered_map<std::string, SourceLocation> events;
  for (const auto& e : d_.events) {
    name(e.name, "event", e.where);
    unique(events, e.name, "event", e.where);
    parameters(e.params, e.name, e.where);
    if (e.max_occurrences < 0) {
      fail(e.where, "negative max_occurrences " + std::to_string(e.max_occurrences) + " of event " +
                        quoted(e.name));
    }
    Scope scope;
    for (const auto& p : e.params)
      scope.push_back({p.name, p.type});
    formula(e.guard, scope, e.where);
    effects(e.effects, scope, e.where);
  }

  queries(conditions, actions, predicates);
  custom_nodes(conditions, actions);
}

// The application's control and decorator nodes: names distinct from the API's, and every
// `$port` a declared port. Their kinds are checked by the simulator against its manifest.
void DomainValidator::custom_nodes(
    const std::unordered_map<std::string, SourceLocation>& conditions,
    const std::unordered_map<std::string, SourceLocation>& actions) const {
  std::unordered_map<std::string, SourceLocation> seen;
  for (const auto& n : d_.nodes) {
    name(n.name, "node", n.where);
    unique(seen, n.name, "node", n.where);
    if (conditions.count(n.name) != 0 || actions.count(n.name) != 0)
      fail(n.where, quoted(n.name) + " is both a node and an API call of the domain; a tree's `<" +
                        n.name + ">` could mean either");
    std::vector<std::string> declared;
    for (const auto& p : n.ports)
      declared.push_back(p.name);
    for (const auto& stage : n.stages) {
      for (const auto& [port, value] : stage.ports) {
        if (value.size() < 2 || value[0] != '$') continue;
        const std::string used = value.substr(1);
        if (n.find_port(used) == nullptr)
          fail(at(stage.where, n.where),
               "`" + value + "` in `" + stage.kind + "`'s port `" + port + "` names no port of `" +
                   n.name + "`" + did_you_mean(used, declared),
               "declare it in the node's `ports`, or write a literal value");
      }
    }
  }
}

// A call in the recovery or decomposition of `caller`: an action of the domain other than the
// caller, with one argument per parameter, each a parameter of the caller or a constant whose
// type fits.
void DomainValidator::call(const ActionCall& c, const Action& caller, const Scope& scope) const {
  const Action* callee = d_.find_action(c.action);
  if (callee == nullptr) {
    std::vector<std::string> names;
    for (const auto& a : d_.actions)
      names.push_back(a.name);
    fail(at(c.where, caller.where), "unknown action " + quoted(c.action) + " in " +
                                        quoted(to_string(c)) + did_you_mean(c.action, names));
  }
  if (callee == &caller) {
    fail(at(c.where, caller.where), quoted(caller.name) + " cannot call itself in its recovery " +
                                        "or decomposition: " + quoted(to_string(c)));
  }
  if (c.args.size() != callee->params.size()) {
    fail(at(c.where, caller.where), quoted(to_string(c)) + ": " + quoted(callee->name) + " takes " +
                                        arguments(callee->params.size()) + ", but " +
                                        std::to_string(c.args.size()) +
                                        (c.args.size() == 1 ? " is" : " are") + " given");
  }
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const std::string type = term(c.args[i], scope, at(c.where, caller.where));
    const std::string& wanted = callee->params[i].type;
    if (!is_sub(type, wanted)) {
      fail(at(c.where, caller.where), quoted(to_string(c)) + ": argument " + std::to_string(i + 1) +
                                          " of " + quoted(callee->name) + " must be of type " +
                                          quoted(wanted) + ", but " + quoted(c.args[i].name) +
                                          " is of type " + quoted(type));
    }
  }
}

void DomainValidator::query_answers_exist(const Task& t) const {
  for (const auto& q : d_.queries) {
    for (const auto& [argument, object] : q.answers) {
      auto it = objects_.find(object);
      if (it == objects_.end()) {
        std::vector<std::string> names;
        for (const auto& [n, type] : objects_)
          names.push_back(n);
        std::sort(names.begin(), names.end());
        fail(q.where, "query " + quoted(q.name) + " answers " + quoted(argument) + " with " +
                          quoted(object) + ", which is neither an object of task " +
                          quoted(t.name) + " nor a constant" + did_you_mean(object, names));
      }
      answer_type(q, argument, it->second);
    }
  }
}

void DomainValidator::ground(const GroundAtom& a, const SourceLocation& fallback) const {
  const SourceLocation& where = at(a.where, fallback);
  auto it = predicates_.find(a.predicate);
  if (it == predicates_.end()) {
    std::vector<std::string> names;
    for (const auto& p : d_.predicates)
      names.push_back(p.name);
    fail(where, "unknown predicate " + quoted(a.predicate) + did_you_mean(a.predicate, names));
  }
  const Predicate& p = *it->second;
  not_a_trait(p.name, where, "a task cannot set it");
  if (a.args.size() != p.params.size()) {
    fail(where, quoted(a.predicate) + " takes " + arguments(p.params.size()) + ", but " +
                    std::to_string(a.args.size()) + (a.args.size() == 1 ? " is" : " are") +
                    " given");
  }
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    auto obj = objects_.find(a.args[i]);
    if (obj == objects_.end()) {
      std::vector<std::string> names;
      for (const auto& [n, type] : objects_)
        names.push_back(n);
      std::sort(names.begin(), names.end());
      fail(where, "unknown object " + quoted(a.args[i]) + " in " + shortened(to_string(a)) +
                      did_you_mean(a.args[i], names));
    }
    if (!is_sub(obj->second, p.params[i].type)) {
      fail(where, "argument " + std::to_string(i + 1) + " of " + quoted(a.predicate) +
                      " must be of type " + quoted(p.params[i].type) + ", but " +
                      quoted(a.args[i]) + " is of type " + quoted(obj->second));
    }
  }
}

void DomainValidator::task(const Task& t) {
  if (!t.source_file.empty()) file_ = t.source_file;
  std::unordered_map<std::string, SourceLocation> constants;
  for (const auto& c : d_.constants)
    constants.emplace(c.name, c.where);
  std::unordered_map<std::string, SourceLocation> objects;
  objects.reserve(t.objects.size());
  objects_.reserve(objects_.size() + t.objects.size());
  for (const auto& o : t.objects) {
    const SourceLocation& where = at(o.where, t.where);
    name(o.name, "object", where);
    if (o.name[0] == '?') fail(where, "invalid object name " + quoted(o.name));
    if (constants.count(o.name) != 0) {
      fail(where, "object " + quoted(o.name) + " is already a constant of the domain");
    }
    unique(objects, o.name, "object", where);
    known_type(o.type, where);
    objects_.emplace(o.name, o.type);
  }

  // Sets of pointers into the task: big tasks have millions of atoms, not worth copying.
  auto less = [](const GroundAtom* a, const GroundAtom* b) { return *a < *b; };
  std::set<const GroundAtom*, decltype(less)> init(less), unknown(less);
  for (const auto& a : t.init) {
    ground(a, t.where);
    init.insert(&a);
  }
  for (const auto& a : t.unknown) {
    ground(a, t.where);
    if (init.count(&a) != 0) {
      fail(at(a.where, t.where), "atom " + quoted(to_string(a)) + " is both in init and unknown");
    }
    unknown.insert(&a);
  }
  std::set<const GroundAtom*, decltype(less)> perturbable(less);
  for (const auto& a : t.perturbable) {
    ground(a, t.where);
    if (!perturbable.insert(&a).second)
      fail(at(a.where, t.where),
           "atom " + quoted(to_string(a)) + " is listed twice in perturbable");
  }
  std::map<const GroundAtom*, std::size_t, decltype(less)> group_of(less);
  for (std::size_t g = 0; g < t.one_of.size(); ++g) {
    if (t.one_of[g].empty()) fail(t.where, "one-of group " + std::to_string(g + 1) + " is empty");
    for (const auto& a : t.one_of[g]) {
      const SourceLocation& where = at(a.where, t.where);
      ground(a, t.where);
      auto shown = [&] { return quoted(to_string(a)); };
      if (unknown.count(&a) != 0) {
        fail(where, "atom " + shown() + " is both unknown and in a one-of group");
      }
      if (init.count(&a) != 0) {
        fail(where, "atom " + shown() +
                        " is both in init and in a one-of group (the group decides "
                        "its value)");
      }
      auto [it, fresh] = group_of.emplace(&a, g);
      if (!fresh) {
        fail(where, it->second == g ? "atom " + shown() + " appears twice in one one-of group"
                                    : "atom " + shown() + " is in two one-of groups");
      }
    }
  }

  Scope scope;
  formula(t.goal, scope, t.where);
  query_answers_exist(t);
}

}  // namespace

void validate(const Domain& domain) {
  DomainValidator(domain).domain();
}

void validate(const Task& task, const Domain& domain) {
  DomainValidator(domain).task(task);
}

}  // namespace btcheck::domain
