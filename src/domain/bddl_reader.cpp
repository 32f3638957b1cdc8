// Reader for BEHAVIOR-1K activity definitions (BDDL problems) and the JSON overlays that add
// uncertainty to them. docs/bddl-import.md is the mapping and the reasons behind it.
//
// The file is read in two steps. The parser (over the lexer it shares with the PDDL reader,
// src/domain/sexpr.hpp, which bounds depth and size and refuses NUL bytes) keeps the goal as a
// small BDDL syntax tree, because turning it into a Formula needs the whole object list (a
// goal's `?pool.n.01_1` is an object only if `:objects` declares it, and `forpairs` counts the
// objects of its types), and BDDL does not require `:objects` to come first. The second step
// extends the domain, converts the goal and validates everything with the domain checker,
// which names unknown predicates, objects and types with a did-you-mean.

#include "btcheck/domain/bddl.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "domain/formula_grammar.hpp"
#include "domain/sexpr.hpp"

namespace btcheck::domain {

namespace {

using namespace sexpr;

// `forn` (exactly N) and `forpairs` (both directions) repeat their formula; nested ones
// multiply. This many repeated nodes is far beyond any real activity (the largest of BEHAVIOR-1K
// repeats a few hundred) and far below what makes the simulator's grounding slow.
constexpr std::size_t kMaxRepeatedNodes = 1'000'000;

// One node of a BDDL goal as written, before its terms are resolved.
struct GoalNode {
  enum class Kind {
    atom,
    conjunction,
    disjunction,
    negation,
    implication,
    forall,
    exists,
    forn,
    forpairs,
    fornpairs
  };
  Kind kind = Kind::atom;
  std::string keyword;  // as written, for messages
  std::string predicate;
  std::vector<Term> args;            // `?x` terms are variables until resolved
  std::vector<Parameter> variables;  // one for forall/exists/forn, two for the pair forms
  int count = 0;                     // forn, fornpairs
  std::vector<GoalNode> children;
  SourceLocation where;
};

struct InitLiteral {
  GroundAtom atom;
  SourceLocation where;
};

struct Activity {
  std::string name;
  SourceLocation where;
  std::string domain_name;
  SourceLocation domain_where;
  std::vector<ObjectDecl> objects;
  std::vector<GroundAtom> init;
  std::vector<GroundAtom> negated;  // `(not atom)` in `:init`
  std::optional<GoalNode> goal;
  // Undeclared second arguments of `inroom`, with where they were first written.
  std::vector<std::pair<std::string, SourceLocation>> rooms;
  std::vector<Predicate> declared_from_use;  // with BddlOptions::declare_missing_predicates
};

std::string backticked(std::string_view name) {
  Token t;
  t.kind = Token::Kind::symbol;
  t.text = name;
  return show(t);
}

class BddlParser : public FormulaParser {
 public:
  BddlParser(std::string_view text, const SourceLocation& start, const Domain& base,
             const BddlOptions& options)
      : FormulaParser(text, start), base_(base), options_(options) {}

  Activity read();

 private:
  void objects(Activity& a);
  void init(Activity& a);
  GroundAtom ground_atom(const Token& open, const Token& head, Activity& a);
  GoalNode goal(Activity& a);
  Parameter variable(std::string_view construct);
  int count(std::string_view construct);
  void use_predicate(const std::string& name, std::size_t arity, const SourceLocation& where,
                     Activity& a);

  const Domain& base_;
  const BddlOptions& options_;
  std::unordered_map<std::string, SourceLocation> first_use_;
};

Activity BddlParser::read() {
  Activity a;
  std::tie(a.where, a.name) = header("problem", "domain");
  static const std::vector<std::string> sections = {":domain", ":requirements", ":objects", ":init",
                                                    ":goal"};
  std::map<std::string, SourceLocation> seen;
  while (const auto section =
             problem_section(sections, seen, "BDDL ", [](const Token&, const std::string&) {})) {
    const std::string& kw = *section;
    if (kw == ":domain") {
      const Token name = expect_symbol("the domain's name");
      a.domain_name = std::string(name.text);
      a.domain_where = lex_.location(name);
      close("`:domain` takes one name");
    } else if (kw == ":requirements") {
      while (!at_rparen())
        expect_symbol("a requirement such as `:strips`, or `)`");
      lex_.next();
    } else if (kw == ":objects") {
      objects(a);
    } else if (kw == ":init") {
      init(a);
    } else {
      a.goal = goal(a);
      close("`:goal` takes exactly one formula");
    }
  }
  expect_end("the end of the problem");
  if (!a.goal) throw InputError(a.where, "the BDDL problem has no `:goal`");
  return a;
}

void BddlParser::objects(Activity& a) {
  for (auto& o : typed_list(false, "`:objects`"))
    a.objects.push_back({std::move(o.name), std::move(o.type), std::move(o.where)});
}

void BddlParser::use_predicate(const std::string& name, std::size_t arity,
                               const SourceLocation& where, Activity& a) {
  if (!options_.declare_missing_predicates || base_.find_predicate(name) != nullptr) return;
  auto [it, fresh] = first_use_.emplace(name, where);
  if (fresh) {
    Predicate p;
    p.name = name;
    p.where = where;
    for (std::size_t i = 0; i < arity; ++i)
      p.params.push_back({"obj" + std::to_string(i + 1), "object", where});
    a.declared_from_use.push_back(std::move(p));
    return;
  }
  for (const auto& p : a.declared_from_use) {
    if (p.name == name && p.params.size() != arity) {
      throw InputError(where, backticked(name) + " is used with " + arguments(arity) +
                                  " here, but with " + arguments(p.params.size()) + " at " +
                                  to_string(it->second) + ", its first use");
    }
  }
}

GroundAtom BddlParser::ground_atom(const Token& open, const Token& head, Activity& a) {
  // A room is not declared in `:objects`: `(inroom floor.n.01_1 kitchen)` names it.
  const bool inroom = head.text == "inroom";
  GroundAtom atom = ground_atom_after(open, head, [&](const Token& t, std::size_t index) {
    if (inroom && index == 1) a.rooms.emplace_back(std::string(t.text), lex_.location(t));
  });
  use_predicate(atom.predicate, atom.args.size(), atom.where, a);
  return atom;
}

void BddlParser::init(Activity& a) {
  while (true) {
    const Token open = lex_.next();
    if (open.is(Token::Kind::rparen)) return;
    if (!open.is(Token::Kind::lparen)) unexpected(open, "`(` to start an initial atom, or `)`");
    const Token head = expect_symbol("a predicate name or `not`");
    if (lower_ascii(head.text) == "not") {
      const Token inner = expect_lparen("`(` to start the atom that `not` negates");
      const Token pred = expect_symbol("a predicate name");
      a.negated.push_back(ground_atom(inner, pred, a));
      a.negated.back().where = lex_.location(open);
      close("`not` in `:init` takes exactly one atom");
    } else {
      a.init.push_back(ground_atom(open, head, a));
    }
  }
}

// `(?x - type)`: BDDL's quantifiers bind exactly one typed variable.
Parameter BddlParser::variable(std::string_view construct) {
  const Token open = expect_lparen("`(?x - type)` after `" + std::string(construct) + "`");
  auto vars = typed_list(true, "the variable of `" + std::string(construct) + "`");
  if (vars.size() != 1) {
    throw InputError(lex_.location(open), "`" + std::string(construct) +
                                              "` binds exactly one typed variable, written "
                                              "`(?x - type)`");
  }
  return {std::move(vars[0].name), std::move(vars[0].type), std::move(vars[0].where)};
}

// `(N)`: the count of `forn` and `fornpairs`.
int BddlParser::count(std::string_view construct) {
  const std::string what = "the count of `" + std::string(construct) + "`";
  expect_lparen("`(N)`, " + what);
  const int value = non_negative_integer(expect_symbol(what + " (an integer)"), what);
  close("`(N)` holds one integer");
  return value;
}

GoalNode BddlParser::goal(Activity& a) {
  const Token open = lex_.next();
  if (!open.is(Token::Kind::lparen)) unexpected(open, "`(` to start a formula");
  const Token head = expect_symbol("a predicate name or a connective such as `and` after `(`");
  GoalNode n;
  n.where = lex_.location(open);
  n.keyword = std::string(head.text);
  const std::string kw = lower_ascii(head.text);
  using K = GoalNode::Kind;
  if (const auto c = connective(kw, n.children, [&] { return goal(a); })) {
    n.kind = c == Connective::conjunction   ? K::conjunction
             : c == Connective::disjunction ? K::disjunction
             : c == Connective::negation    ? K::negation
                                            : K::implication;
  } else if (kw == "forall" || kw == "exists" || kw == "forn") {
    n.kind = kw == "forall" ? K::forall : kw == "exists" ? K::exists : K::forn;
    if (n.kind == K::forn) n.count = count(kw);
    n.variables.push_back(variable(kw));
    n.children.push_back(goal(a));
    close("`" + kw + "` takes a variable and exactly one formula");
  } else if (kw == "forpairs" || kw == "fornpairs") {
    n.kind = kw == "forpairs" ? K::forpairs : K::fornpairs;
    if (n.kind == K::fornpairs) n.count = count(kw);
    n.variables.push_back(variable(kw));
    n.variables.push_back(variable(kw));
    n.children.push_back(goal(a));
    close("`" + kw + "` takes two variables and exactly one formula");
  } else if (head.text[0] == '?') {
    fail(head, "expected a predicate name, found the variable " + show(head));
  } else {
    n.kind = K::atom;
    n.predicate = n.keyword;
    while (!at_rparen())
      n.args.push_back(term());
    lex_.next();
    use_predicate(n.predicate, n.args.size(), n.where, a);
  }
  return n;
}

std::size_t node_count(const Formula& f) {
  std::size_t n = 1;
  for (const auto& c : f.children)
    n += node_count(c);
  return n;
}

// Turns the goal's syntax tree into a Formula over the extended domain: resolves `?name` terms
// (a bound variable, else the object of that name) and expands BDDL's counting quantifiers.
class GoalConverter {
 public:
  GoalConverter(const Domain& domain, const Task& task) : domain_(domain), task_(task) {
    for (const auto& c : domain.constants)
      objects_.emplace(c.name, c.type);
    for (const auto& o : task.objects)
      objects_.emplace(o.name, o.type);
  }

  Formula convert(const GoalNode& n) {
    std::vector<std::string> scope;
    return convert(n, scope);
  }

 private:
  Formula convert(const GoalNode& n, std::vector<std::string>& scope);
  Term term(const Term& t, const std::vector<std::string>& scope) const;
  Formula pairs(const GoalNode& n, std::vector<std::string>& scope);
  void repeat(const GoalNode& n, const Formula& body, std::size_t copies);

  // Objects (task objects and domain constants) of `type` or a subtype, in declaration order.
  std::vector<std::string> objects_of(const std::string& type) const {
    std::vector<std::string> out;
    for (const auto& c : domain_.constants)
      if (domain_.is_subtype(c.type, type)) out.push_back(c.name);
    for (const auto& o : task_.objects)
      if (domain_.is_subtype(o.type, type)) out.push_back(o.name);
    return out;
  }

  const Domain& domain_;
  const Task& task_;
  std::unordered_map<std::string, std::string> objects_;
  std::size_t repeated_ = 0;
};

Term GoalConverter::term(const Term& t, const std::vector<std::string>& scope) const {
  if (t.kind == Term::Kind::constant) return t;
  if (std::find(scope.begin(), scope.end(), t.name) != scope.end()) return t;
  // BDDL writes the goal's ground objects with a leading `?` too.
  if (objects_.count(t.name) != 0) return Term::constant(t.name, t.where);
  std::vector<std::string> names;
  for (const auto& v : scope)
    names.push_back("?" + v);
  for (const auto& [name, type] : objects_)
    names.push_back("?" + name);
  std::sort(names.begin(), names.end());
  throw InputError(t.where, backticked("?" + t.name) +
                                " is neither a variable bound here nor an object of the activity" +
                                did_you_mean("?" + t.name, names));
}

void GoalConverter::repeat(const GoalNode& n, const Formula& body, std::size_t copies) {
  repeated_ += node_count(body) * copies;
  if (repeated_ > kMaxRepeatedNodes) {
    throw InputError(n.where, "`" + n.keyword + "` repeats its formula, and the goal grows past " +
                                  std::to_string(kMaxRepeatedNodes) +
                                  " repeated nodes; btcheck refuses such nesting of counting "
                                  "quantifiers");
  }
}

Formula GoalConverter::convert(const GoalNode& n, std::vector<std::string>& scope) {
  using K = GoalNode::Kind;
  Formula f;
  f.where = n.where;
  switch (n.kind) {
    case K::atom:
      f.kind = Formula::Kind::atom;
      f.predicate = n.predicate;
      for (const auto& t : n.args)
        f.args.push_back(term(t, scope));
      return f;
    case K::conjunction:
    case K::disjunction:
    case K::negation:
    case K::implication:
      f.kind = n.kind == K::conjunction   ? Formula::Kind::conjunction
               : n.kind == K::disjunction ? Formula::Kind::disjunction
               : n.kind == K::negation    ? Formula::Kind::negation
                                          : Formula::Kind::implication;
      for (const auto& c : n.children)
        f.children.push_back(convert(c, scope));
      return f;
    case K::forall:
    case K::exists:
    case K::forn: {
      scope.push_back(n.variables[0].name);
      Formula body = convert(n.children[0], scope);
      scope.pop_back();
      if (n.kind != K::forn) {
        f.kind = n.kind == K::forall ? Formula::Kind::forall : Formula::Kind::exists;
        f.variables = n.variables;
        f.children.push_back(std::move(body));
        return f;
      }
      // BDDL's forn holds when exactly N bindings satisfy the formula (NQuantifier.evaluate
      // in bddl/condition_evaluation.py compares the sum with `==`).
      repeat(n, body, 1);
      Formula at_least{Formula::Kind::at_least, {}, {}, {body}, n.variables, n.count, n.where};
      Formula at_most{
          Formula::Kind::at_most, {}, {}, {std::move(body)}, n.variables, n.count, n.where};
      f.kind = Formula::Kind::conjunction;
      f.children = {std::move(at_least), std::move(at_most)};
      return f;
    }
    case K::forpairs:
    case K::fornpairs:
      return pairs(n, scope);
  }
  return f;
}

// BDDL's ForPairs/ForNPairs (bddl/condition_evaluation.py) evaluate a matrix of the formula
// over the objects of the first type (rows) and of the second (columns, the row's own object
// left out) and hold when at least L rows and at least L columns have a true entry, where L is
// the count of fornpairs, and for forpairs the smaller of the number of rows and the number of
// columns of the first row. That is what is encoded here:
//   (and (at-least L (?a - A) (exists (?b - B) (and (not (= ?a ?b)) f)))
//        (at-least L (?b - B) (exists (?a - A) (and (not (= ?a ?b)) f))))
// with the inequality only when A and B can share an object.
Formula GoalConverter::pairs(const GoalNode& n, std::vector<std::string>& scope) {
  const Parameter& first = n.variables[0];
  const Parameter& second = n.variables[1];
  if (first.name == second.name) {
    throw InputError(second.where, "`" + n.keyword + "` binds " + backticked("?" + first.name) +
                                       " twice; its two variables need different names");
  }
  scope.push_back(first.name);
  scope.push_back(second.name);
  Formula body = convert(n.children[0], scope);
  scope.resize(scope.size() - 2);

  int bound = n.count;
  if (n.kind == GoalNode::Kind::forpairs) {
    const std::vector<std::string> rows = objects_of(first.type);
    const std::vector<std::string> all_columns = objects_of(second.type);
    const std::size_t columns =
        rows.empty() ? 0
                     : all_columns.size() - static_cast<std::size_t>(std::count(
                                                all_columns.begin(), all_columns.end(), rows[0]));
    bound = static_cast<int>(std::min(rows.size(), columns));
  }
  const bool may_share =
      domain_.is_subtype(first.type, second.type) || domain_.is_subtype(second.type, first.type);
  if (may_share) {
    Formula equal{Formula::Kind::equal,
                  {},
                  {Term::variable(first.name, n.where), Term::variable(second.name, n.where)},
                  {},
                  {},
                  0,
                  n.where};
    Formula differ{Formula::Kind::negation, {}, {}, {std::move(equal)}, {}, 0, n.where};
    Formula both{
        Formula::Kind::conjunction, {}, {}, {std::move(differ), std::move(body)}, {}, 0, n.where};
    body = std::move(both);
  }
  repeat(n, body, 1);
  auto side = [&](const Parameter& counted, const Parameter& other, Formula inner) {
    Formula exists{Formula::Kind::exists, {}, {}, {std::move(inner)}, {other}, 0, n.where};
    return Formula{Formula::Kind::at_least, {}, {}, {std::move(exists)}, {counted}, bound, n.where};
  };
  Formula rows = side(first, second, body);
  Formula columns = side(second, first, std::move(body));
  Formula f{
      Formula::Kind::conjunction, {}, {}, {std::move(rows), std::move(columns)}, {}, 0, n.where};
  return f;
}

// Adds to `base` what the activity declares: its object types and the type `room`.
Domain extended_domain(const Domain& base, const Activity& a) {
  Domain d = base;
  std::unordered_set<std::string> known;
  for (const auto& t : d.types)
    known.insert(t.name);
  for (const auto& o : a.objects) {
    if (o.type != "object" && known.insert(o.type).second) d.types.push_back({o.type, "", o.where});
  }
  if (known.insert("room").second) d.types.push_back({"room", "", a.where});
  for (const auto& p : a.declared_from_use)
    d.predicates.push_back(p);
  return d;
}

BddlTask build(const Activity& a, const std::string& file_name, const Domain& base) {
  BddlTask out;
  out.bddl_domain = a.domain_name;
  out.bddl_domain_where = a.domain_where;
  out.domain = extended_domain(base, a);
  validate(out.domain);

  Task& t = out.task;
  t.name = a.name;
  t.where = a.where;
  t.source_file = file_name;
  t.objects = a.objects;
  std::unordered_set<std::string> names;
  for (const auto& c : base.constants)
    names.insert(c.name);
  for (const auto& o : a.objects)
    names.insert(o.name);
  for (const auto& [room, where] : a.rooms) {
    if (names.insert(room).second) t.objects.push_back({room, "room", where});
  }
  t.init = a.init;
  t.goal = GoalConverter(out.domain, t).convert(*a.goal);

  // Closed world: a negated initial atom says what is false anyway. It must still name known
  // things, and must not contradict a positive atom.
  Task negated = t;
  negated.init = a.negated;
  negated.goal = Formula::truth();
  validate(negated, out.domain);
  std::map<GroundAtom, const GroundAtom*> positive;
  for (const auto& atom : a.init)
    positive.emplace(atom, &atom);
  for (const auto& atom : a.negated) {
    if (auto it = positive.find(atom); it != positive.end()) {
      throw InputError(atom.where, "`(not " + to_string(atom) + ")` contradicts " +
                                       to_string(atom) + " at " + to_string(it->second->where));
    }
  }
  validate(t, out.domain);
  return out;
}

}  // namespace

BddlTask parse_bddl_task(std::string_view text, const std::string& file_name, const Domain& base,
                         const BddlOptions& options) {
  const SourceLocation start{file_name, 1, 1};
  check_input_size(text, start, "BDDL");
  BddlParser parser(without_bom(text), start, base, options);
  const Activity activity = parser.read();
  return build(activity, file_name, base);
}

}  // namespace btcheck::domain
