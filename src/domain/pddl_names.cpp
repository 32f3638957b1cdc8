#include "domain/pddl_names.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "domain/text.hpp"

namespace btcheck::domain {

namespace {

constexpr std::string_view kEitherPrefix = "(either";

bool is_either(const std::string& type) {
  return type.compare(0, kEitherPrefix.size(), kEitherPrefix) == 0;
}

// One kind of declaration (types, predicates, objects, ...): the lower-case name to the
// declared spelling and its place.
class Declarations {
 public:
  explicit Declarations(std::string kind) : kind_(std::move(kind)) {}

  // A second spelling of a declared name is a duplicate; the same spelling twice is left to
  // the validator, which reports exact duplicates.
  void declare(const std::string& name, const SourceLocation& where) {
    auto [it, fresh] = names_.try_emplace(lower_ascii(name), name, where);
    if (fresh || it->second.first == name) return;
    throw InputError(
        where,
        kind_ + " " + quoted(name) + " is already declared as " + quoted(it->second.first) +
            (it->second.second.known() ? " at " + to_string(it->second.second) : std::string()) +
            "; PDDL names are case-insensitive");
  }

  // The declared spelling of `name`, or `name` itself when nothing declares it (the validator
  // then reports it with a did-you-mean).
  void resolve(std::string& name) const {
    auto it = names_.find(lower_ascii(name));
    if (it != names_.end()) name = it->second.first;
  }

  bool declared(const std::string& name) const { return names_.count(lower_ascii(name)) != 0; }

  std::vector<std::string> spellings() const {
    std::vector<std::string> out;
    for (const auto& [lower, declared] : names_)
      out.push_back(declared.first);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::string kind_;
  std::unordered_map<std::string, std::pair<std::string, SourceLocation>> names_;
};

// Variables in scope, innermost last: lower-case name to the spelling of their binding.
using Scope = std::vector<std::pair<std::string, std::string>>;

void resolve_variable(std::string& name, const Scope& scope) {
  const std::string lower = lower_ascii(name);
  for (auto it = scope.rbegin(); it != scope.rend(); ++it) {
    if (it->first == lower) {
      name = it->second;
      return;
    }
  }
}

class NameResolver {
 public:
  // `domain` is changed only by resolve_domain (traits for `either`); the task pass reads it.
  NameResolver(const Domain& domain, Domain* editable)
      : domain_(domain),
        editable_(editable),
        types_("type"),
        predicates_("predicate"),
        objects_("object") {
    for (const auto& t : domain.types)
      types_.declare(t.name, t.where);
    for (const auto& p : domain.predicates)
      predicates_.declare(p.name, p.where);
    for (const auto& c : domain.constants)
      objects_.declare(c.name, c.where);
  }

  void resolve_domain(Domain& d);
  void resolve_task(Task& t);

 private:
  void type(std::string& name) const {
    if (lower_ascii(name) == "object") {
      name = "object";
      return;
    }
    types_.resolve(name);
  }
  // A plain type, resolved; an `either` type there is refused (objects and constants).
  void single_type(std::string& name, const SourceLocation& where, const std::string& what) const;
  std::vector<std::string> either_members(const std::string& text,
                                          const SourceLocation& where) const;
  std::string common_supertype(const std::vector<std::string>& members) const;
  std::string either_trait(const std::vector<std::string>& members, const std::string& supertype,
                           const SourceLocation& where);
  // Resolves the variables' types and binds them in `scope`; returns the trait atoms that
  // `either` types add (empty without them).
  std::vector<Formula> variables(std::vector<Parameter>& vars, Scope& scope);
  void term(Term& t, const Scope& scope) const;
  void formula(Formula& f, Scope& scope);
  void effects(std::vector<Effect>& effects, Scope& scope);
  void ground(GroundAtom& atom) const;

  const Domain& domain_;
  Domain* editable_;
  Declarations types_, predicates_, objects_;
};

void NameResolver::single_type(std::string& name, const SourceLocation& where,
                               const std::string& what) const {
  if (is_either(name)) {
    throw InputError(where, "`either` types are not supported for " + what +
                                "; declare a common supertype instead");
  }
  type(name);
}

std::vector<std::string> NameResolver::either_members(const std::string& text,
                                                      const SourceLocation& where) const {
  std::vector<std::string> members;
  // "(either t1 t2 ...)": the names between the prefix and the closing parenthesis.
  const std::string list =
      text.substr(kEitherPrefix.size(), text.size() - kEitherPrefix.size() - 1);
  std::size_t pos = 0;
  while (pos < list.size()) {
    const std::size_t end = std::min(list.find(' ', pos), list.size());
    std::string member = list.substr(pos, end - pos);
    pos = end + 1;
    if (member.empty()) continue;
    type(member);
    if (member != "object" && !types_.declared(member)) {
      std::vector<std::string> known = types_.spellings();
      known.insert(known.begin(), "object");
      throw InputError(
          where, "unknown type " + quoted(member) + " in `either`" + did_you_mean(member, known));
    }
    if (std::find(members.begin(), members.end(), member) == members.end())
      members.push_back(member);
  }
  return members;
}

// The closest type that every member derives from ("object" when they share no other).
std::string NameResolver::common_supertype(const std::vector<std::string>& members) const {
  std::vector<std::string> chain;  // the first member and its ancestors, nearest first
  std::string current = members.front();
  for (std::size_t steps = 0; steps <= domain_.types.size() && current != "object"; ++steps) {
    chain.push_back(current);
    const TypeDecl* decl = domain_.find_type(current);
    if (decl == nullptr || decl->parent.empty()) break;
    current = decl->parent;
  }
  for (const std::string& candidate : chain) {
    const bool common = std::all_of(members.begin(), members.end(), [&](const std::string& m) {
      return domain_.is_subtype(m, candidate);
    });
    if (common) return candidate;
  }
  return "object";
}

// The trait predicate `either-t1-t2` true for the members' objects, created once per set.
std::string NameResolver::either_trait(const std::vector<std::string>& members,
                                       const std::string& supertype, const SourceLocation& where) {
  std::string name = "either";
  std::string shown = "(either";
  for (const auto& m : members) {
    name += "-" + m;
    shown += " " + m;
  }
  shown += ")";
  if (const Predicate* existing = editable_->find_predicate(name)) {
    if (existing->true_for_types == members) return name;
    throw InputError(where, "the type " + shown + " needs the predicate " + quoted(name) +
                                ", which the domain already declares at " +
                                to_string(existing->where));
  }
  Predicate trait;
  trait.name = name;
  trait.params.push_back({"x", supertype, where});
  trait.description = "true for the objects of the type " + shown;
  trait.where = where;
  trait.true_for_types = members;
  editable_->predicates.push_back(std::move(trait));
  return name;
}

std::vector<Formula> NameResolver::variables(std::vector<Parameter>& vars, Scope& scope) {
  std::vector<Formula> traits;
  for (auto& v : vars) {
    scope.emplace_back(lower_ascii(v.name), v.name);
    if (!is_either(v.type)) {
      type(v.type);
      continue;
    }
    const std::vector<std::string> members = either_members(v.type, v.where);
    v.type = common_supertype(members);
    if (members.size() == 1) continue;
    if (editable_ == nullptr) {
      throw InputError(v.where,
                       "`either` types are not supported in a problem; declare a common "
                       "supertype instead");
    }
    Formula atom;
    atom.kind = Formula::Kind::atom;
    atom.predicate = either_trait(members, v.type, v.where);
    atom.args.push_back(Term::variable(v.name, v.where));
    atom.where = v.where;
    traits.push_back(std::move(atom));
  }
  return traits;
}

void NameResolver::term(Term& t, const Scope& scope) const {
  if (t.kind == Term::Kind::variable) {
    resolve_variable(t.name, scope);
  } else {
    objects_.resolve(t.name);
  }
}

Formula conjoined(std::vector<Formula> parts, const SourceLocation& where) {
  if (parts.size() == 1) return std::move(parts.front());
  Formula f;
  f.kind = Formula::Kind::conjunction;
  f.children = std::move(parts);
  f.where = where;
  return f;
}

void NameResolver::formula(Formula& f, Scope& scope) {
  using K = Formula::Kind;
  if (f.kind == K::atom) predicates_.resolve(f.predicate);
  for (auto& t : f.args)
    term(t, scope);
  const std::size_t depth = scope.size();
  std::vector<Formula> traits = variables(f.variables, scope);
  for (auto& child : f.children)
    formula(child, scope);
  scope.resize(depth);
  if (traits.empty() || f.children.empty()) return;
  // Only the members' objects are bindings: a forall's body needs to hold for them, the
  // other quantifiers count or look for them only.
  Formula& body = f.children.front();
  if (f.kind == K::forall) {
    Formula implication;
    implication.kind = K::implication;
    implication.where = body.where;
    implication.children.push_back(conjoined(std::move(traits), body.where));
    implication.children.push_back(std::move(body));
    body = std::move(implication);
  } else {
    traits.push_back(std::move(body));
    body = conjoined(std::move(traits), f.where);
  }
}

void NameResolver::effects(std::vector<Effect>& effects, Scope& scope) {
  for (auto& e : effects) {
    const std::size_t depth = scope.size();
    std::vector<Formula> traits = variables(e.forall, scope);
    formula(e.condition, scope);
    for (auto* atoms : {&e.add, &e.del}) {
      for (auto& a : *atoms) {
        predicates_.resolve(a.predicate);
        for (auto& t : a.args)
          term(t, scope);
      }
    }
    scope.resize(depth);
    if (traits.empty()) continue;
    if (!e.condition.is_truth()) traits.push_back(std::move(e.condition));
    e.condition = conjoined(std::move(traits), e.where);
  }
}

void NameResolver::resolve_domain(Domain& d) {
  for (auto& t : d.types) {
    if (!t.parent.empty()) single_type(t.parent, t.where, "a parent type");
  }
  for (auto& c : d.constants)
    single_type(c.type, c.where, "constants");
  for (auto& p : d.predicates) {
    for (auto& param : p.params) {
      // A predicate's parameter types only check arguments: the supertype admits them all.
      if (is_either(param.type)) {
        param.type = common_supertype(either_members(param.type, param.where));
      } else {
        type(param.type);
      }
    }
  }
  Declarations actions("action");
  for (auto& a : d.actions) {
    actions.declare(a.name, a.where);
    Scope scope;
    std::vector<Formula> traits = variables(a.params, scope);
    formula(a.precondition, scope);
    effects(a.effects, scope);
    if (traits.empty()) continue;
    if (!a.precondition.is_truth()) traits.push_back(std::move(a.precondition));
    a.precondition = conjoined(std::move(traits), a.where);
  }
}

void NameResolver::ground(GroundAtom& atom) const {
  predicates_.resolve(atom.predicate);
  for (auto& arg : atom.args)
    objects_.resolve(arg);
}

void NameResolver::resolve_task(Task& t) {
  for (auto& o : t.objects) {
    single_type(o.type, o.where, "objects");
    objects_.declare(o.name, o.where);
  }
  for (auto& a : t.init)
    ground(a);
  for (auto& a : t.unknown)
    ground(a);
  for (auto& group : t.one_of)
    for (auto& a : group)
      ground(a);
  Scope scope;
  formula(t.goal, scope);
}

}  // namespace

void resolve_domain_names(Domain& domain) {
  // The resolver reads the declarations as they were before it adds `either` traits.
  const Domain declared = domain;
  NameResolver resolver(declared, &domain);
  resolver.resolve_domain(domain);
}

void resolve_task_names(Task& task, const Domain& domain) {
  NameResolver resolver(domain, nullptr);
  resolver.resolve_task(task);
}

}  // namespace btcheck::domain
