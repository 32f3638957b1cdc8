// A PDDL reader for the STRIPS/ADL subset btcheck simulates (typing, negative preconditions,
// equality, disjunction, quantifiers, conditional effects) plus the counting extension
// `(at-most K (?x - t) f)` / `(at-least K ...)` (also over a list of formulas,
// `(at-most K f1 f2 ...)`), and the conformant-planning `:init` forms
// `(unknown atom)` and `(oneof atom ...)`.
//
// Case: PDDL is case-insensitive, but the project rule is "IDs and names compare exactly as
// written", because trees name API calls and objects exactly and a silent case fold would make
// `Door` and `door` the same object in one file and different ones in another. So keywords
// (`define`, `:action`, `and`, `forall`, requirement names, ...) are matched in any case, while
// names of types, predicates, actions, objects and variables are kept and compared as written.
// The one exception is the built-in root type `object`, which is recognised in any case.
//
// Hostile input: the reader is a recursive-descent parser over a streaming lexer. The lexer
// counts open parentheses and refuses more than kMaxDepth, so every recursive function below is
// bounded by that depth (each one consumes a `(` before it recurses). Files are capped at
// kMaxInputBytes. Every error is an InputError at file:line:col (columns in code points).

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "domain/sexpr.hpp"

namespace btcheck::domain {

namespace {

using namespace sexpr;  // the lexer and grammar helpers this reader shares with BDDL's

// Where one effect's literals go: the forall variables and `when` conditions around them, and
// the index of the Effect group collecting them (created on the first literal).
struct EffectScope {
  std::vector<Parameter> forall;
  std::vector<Formula> conditions;
  SourceLocation where;
  std::ptrdiff_t group = -1;
};

const std::vector<std::string>& supported_requirements() {
  static const std::vector<std::string> names = {":strips",
                                                 ":typing",
                                                 ":negative-preconditions",
                                                 ":equality",
                                                 ":conditional-effects",
                                                 ":adl",
                                                 ":disjunctive-preconditions",
                                                 ":quantified-preconditions",
                                                 ":universal-preconditions",
                                                 ":existential-preconditions"};
  return names;
}

const std::vector<std::string>& unsupported_requirements() {
  static const std::vector<std::string> names = {":durative-actions",
                                                 ":duration-inequalities",
                                                 ":continuous-effects",
                                                 ":timed-initial-literals",
                                                 ":fluents",
                                                 ":numeric-fluents",
                                                 ":object-fluents",
                                                 ":derived-predicates",
                                                 ":preferences",
                                                 ":constraints",
                                                 ":action-costs"};
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  for (const auto& n : names) {
    if (n == name) return true;
  }
  return false;
}

class Parser : public SexprParser {
 public:
  using SexprParser::SexprParser;

  Domain domain(const std::string& file_name);
  Task task(const std::string& file_name, const Domain& domain);
  Formula formula();
  std::vector<Effect> effects();

 private:
  void requirements();
  void types(Domain& d);
  void predicates(Domain& d);
  void action(Domain& d);
  Term term();
  int bound(const Token& head);
  Formula formula_after(const Token& open);
  void counted(Formula& f, const std::string& kw);
  void effect(EffectScope& scope, std::vector<Effect>& groups);
  AtomTemplate atom_template(const Token& open, const Token& head);
  GroundAtom ground_atom(std::string_view context);
  void init(Task& t, const Domain& d);
};

void Parser::requirements() {
  while (true) {
    const Token t = lex_.next();
    if (t.is(Token::Kind::rparen)) return;
    if (!t.is(Token::Kind::symbol)) unexpected(t, "a requirement such as `:strips`, or `)`");
    const std::string kw = lower_ascii(t.text);
    if (contains(supported_requirements(), kw)) continue;
    if (contains(unsupported_requirements(), kw)) {
      fail(t, "requirement " + show(t) +
                  " is not supported; btcheck reads PDDL without time, numbers, derived "
                  "predicates, preferences or constraints");
    }
    std::vector<std::string> all = supported_requirements();
    all.insert(all.end(), unsupported_requirements().begin(), unsupported_requirements().end());
    fail(t, "unknown requirement " + show(t) + did_you_mean(kw, all));
  }
}

void Parser::types(Domain& d) {
  for (auto& t : typed_list(false, "`:types`")) {
    if (lower_ascii(t.name) == "object") {
      // Declaring the implicit root is redundant; giving it a parent would make a cycle.
      if (t.type != "object") {
        throw InputError(t.where, "the built-in type `object` cannot have a parent type");
      }
      continue;
    }
    // A root type's parent is "" whether it was written `t` or `t - object` (domain.hpp).
    d.types.push_back({std::move(t.name), t.type == "object" ? std::string() : std::move(t.type),
                       std::move(t.where)});
  }
}

void Parser::predicates(Domain& d) {
  while (true) {
    const Token t = lex_.next();
    if (t.is(Token::Kind::rparen)) return;
    if (!t.is(Token::Kind::lparen)) unexpected(t, "`(` to start a predicate such as `(on ?x ?y)`");
    const Token name = expect_symbol("a predicate name");
    if (name.text[0] == '?')
      fail(name, "expected a predicate name, found the variable " + show(name));
    Predicate p;
    p.name = std::string(name.text);
    p.where = lex_.location(name);
    p.params = parameters("the parameters of `" + p.name + "`");
    d.predicates.push_back(std::move(p));
  }
}

void Parser::action(Domain& d) {
  const Token name = expect_symbol("the action's name");
  Action a;
  a.name = std::string(name.text);
  a.where = lex_.location(name);
  std::map<std::string, SourceLocation> seen;
  static const std::vector<std::string> keys = {":parameters", ":precondition", ":effect"};
  while (true) {
    const Token t = lex_.next();
    if (t.is(Token::Kind::rparen)) break;
    if (!t.is(Token::Kind::symbol) || t.text[0] != ':') {
      unexpected(t,
                 "a keyword such as `:parameters`, `:precondition` or `:effect`, or `)` to "
                 "end action `" +
                     a.name + "`");
    }
    const std::string kw = lower_ascii(t.text);
    if (kw == ":duration" || kw == ":condition") {
      fail(t, show(t) + " belongs to durative actions, which are not supported");
    }
    if (!contains(keys, kw)) {
      fail(t,
           "unknown keyword " + show(t) + " in action `" + a.name + "`" + did_you_mean(kw, keys));
    }
    if (auto [it, fresh] = seen.emplace(kw, lex_.location(t)); !fresh) {
      fail(t, "duplicate " + show(t) + " in action `" + a.name + "`; the first is at " +
                  to_string(it->second));
    }
    if (kw == ":parameters") {
      expect_lparen("`(` to start the parameter list of `" + a.name + "`");
      a.params = parameters("the parameters of `" + a.name + "`");
    } else if (kw == ":precondition") {
      a.precondition = formula();
    } else {
      a.effects = effects();
    }
  }
  d.actions.push_back(std::move(a));
}

Domain Parser::domain(const std::string& file_name) {
  Domain d;
  d.source_file = file_name;
  d.predicates_are_conditions = true;  // PDDL's binding rule: a predicate tests its atom
  d.name = header("domain", "problem").second;
  static const std::vector<std::string> sections = {":requirements", ":types", ":constants",
                                                    ":predicates", ":action"};
  std::map<std::string, SourceLocation> seen;
  while (true) {
    const Token t = lex_.next();
    if (t.is(Token::Kind::rparen)) break;
    if (!t.is(Token::Kind::lparen)) {
      unexpected(t, "`(` to start a section such as `(:predicates ...)`, or `)` to end the domain");
    }
    const Token key = expect_symbol("a section keyword such as `:predicates`");
    const std::string kw = lower_ascii(key.text);
    if (kw == ":functions") {
      fail(key, "`:functions` (numeric fluents) are not supported");
    } else if (kw == ":derived") {
      fail(key, "`:derived` predicates are not supported");
    } else if (kw == ":durative-action") {
      fail(key, "durative actions are not supported");
    } else if (kw == ":constraints") {
      fail(key, "`:constraints` are not supported");
    } else if (!contains(sections, kw)) {
      fail(key, "unknown domain section " + show(key) + did_you_mean(kw, sections));
    }
    if (kw != ":action") {
      if (auto [it, fresh] = seen.emplace(kw, lex_.location(key)); !fresh) {
        fail(key, "duplicate " + show(key) + " section; the first is at " + to_string(it->second));
      }
    }
    if (kw == ":requirements") {
      requirements();
    } else if (kw == ":types") {
      types(d);
    } else if (kw == ":constants") {
      for (auto& c : typed_list(false, "`:constants`")) {
        d.constants.push_back({std::move(c.name), std::move(c.type), std::move(c.where)});
      }
    } else if (kw == ":predicates") {
      predicates(d);
    } else {
      action(d);
    }
  }
  expect_end("the end of the domain");
  return d;
}

Term Parser::term() {
  const Token t = lex_.next();
  if (t.is(Token::Kind::lparen)) {
    fail(t,
         "expected a term (a `?variable` or an object name), found `(`; function terms are "
         "not supported");
  }
  if (!t.is(Token::Kind::symbol)) unexpected(t, "a term or `)`");
  if (t.text[0] == '?') {
    if (t.text.size() == 1) fail(t, "a variable needs a name after `?`");
    return Term::variable(std::string(t.text.substr(1)), lex_.location(t));
  }
  return Term::constant(std::string(t.text), lex_.location(t));
}

int Parser::bound(const Token& head) {
  const std::string what = "`" + lower_ascii(head.text) + "`";
  const Token t = expect_symbol("the bound of " + what + " (an integer)");
  int value = 0;
  const char* first = t.text.data();
  const char* last = first + t.text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) fail(t, "the bound of " + what + " is too large");
  if (ec != std::errc() || end != last) {
    fail(t, "the bound of " + what + " must be an integer, found " + show(t));
  }
  if (value < 0) fail(t, "the bound of " + what + " must not be negative, found " + show(t));
  return value;
}

Formula Parser::formula() {
  const Token open = lex_.next();
  if (!open.is(Token::Kind::lparen)) unexpected(open, "`(` to start a formula");
  return formula_after(open);
}

// What `at-most K` / `at-least K` count, after the bound: `(?x - t ...) f`, the bindings of the
// variables that satisfy f, or `f1 f2 ...`, the formulas that hold (docs/domain-format.md).
// A variable list starts with a variable or is empty; anything else after `(` is a formula.
void Parser::counted(Formula& f, const std::string& kw) {
  const Token open =
      expect_lparen("`(` to start the variable list or the first formula of `" + kw + "`");
  const Token& first = lex_.peek();
  if (first.is(Token::Kind::rparen) || (first.is(Token::Kind::symbol) && first.text[0] == '?')) {
    f.variables = parameters("the variables of `" + kw + "`");
    f.children.push_back(formula());
    close("`" + kw + "` takes a variable list and exactly one formula");
    return;
  }
  f.children.push_back(formula_after(open));
  // `(x - t)` is an atom here: say what was probably meant.
  for (const Term& t : f.children.front().args)
    if (t.kind == Term::Kind::constant && t.name == "-")
      throw InputError(t.where,
                       "`-` cannot be an object name; to count over variables, write "
                       "them with `?`: `(" +
                           kw + " K (?x - type) formula)`");
  while (!at_rparen())
    f.children.push_back(formula());
  lex_.next();
}

Formula Parser::formula_after(const Token& open) {
  Formula f;
  f.where = lex_.location(open);
  const Token head = lex_.next();
  if (head.is(Token::Kind::rparen)) return f;  // `()`: PDDL's empty precondition, true
  if (!head.is(Token::Kind::symbol)) {
    unexpected(head, "a predicate name or a connective such as `and` after `(`");
  }
  const std::string kw = lower_ascii(head.text);
  if (kw == "and" || kw == "or") {
    f.kind = kw == "and" ? Formula::Kind::conjunction : Formula::Kind::disjunction;
    while (!at_rparen())
      f.children.push_back(formula());
    lex_.next();
  } else if (kw == "not") {
    f.kind = Formula::Kind::negation;
    f.children.push_back(formula());
    close("`not` takes exactly one formula");
  } else if (kw == "imply") {
    f.kind = Formula::Kind::implication;
    f.children.push_back(formula());
    f.children.push_back(formula());
    close("`imply` takes exactly two formulas");
  } else if (kw == "=") {
    f.kind = Formula::Kind::equal;
    while (!at_rparen())
      f.args.push_back(term());
    lex_.next();
    if (f.args.size() != 2) {
      fail(head, "`=` takes exactly two terms, but " + std::to_string(f.args.size()) +
                     (f.args.size() == 1 ? " is" : " are") + " given");
    }
  } else if (kw == "forall" || kw == "exists") {
    f.kind = kw == "forall" ? Formula::Kind::forall : Formula::Kind::exists;
    expect_lparen("`(` to start the variable list of `" + kw + "`");
    f.variables = parameters("the variables of `" + kw + "`");
    f.children.push_back(formula());
    close("`" + kw + "` takes a variable list and exactly one formula");
  } else if (kw == "at-most" || kw == "at-least") {
    f.kind = kw == "at-most" ? Formula::Kind::at_most : Formula::Kind::at_least;
    f.bound = bound(head);
    counted(f, kw);
  } else if (kw == "<" || kw == ">" || kw == "<=" || kw == ">=") {
    fail(head, "numeric comparisons (" + show(head) + ") are not supported");
  } else if (kw == "when") {
    fail(head, "`when` is an effect and cannot appear in a formula");
  } else if (kw == "preference") {
    fail(head, "preferences are not supported");
  } else if (head.text[0] == '?') {
    fail(head, "expected a predicate name, found the variable " + show(head));
  } else {
    f.kind = Formula::Kind::atom;
    f.predicate = std::string(head.text);
    while (!at_rparen())
      f.args.push_back(term());
    lex_.next();
  }
  return f;
}

AtomTemplate Parser::atom_template(const Token& open, const Token& head) {
  AtomTemplate a;
  a.predicate = std::string(head.text);
  a.where = lex_.location(open);
  while (!at_rparen())
    a.args.push_back(term());
  lex_.next();
  return a;
}

// Adds the literals of one effect expression to `groups`, flattening `and`, and nesting of
// `when` (conditions are conjoined) and `forall` (variables are appended), so that each Effect
// is one (forall, condition) group as domain.hpp describes.
void Parser::effect(EffectScope& scope, std::vector<Effect>& groups) {
  const Token open = lex_.next();
  if (!open.is(Token::Kind::lparen)) unexpected(open, "`(` to start an effect");
  const Token head = lex_.next();
  if (head.is(Token::Kind::rparen)) return;  // `()`: no effect
  if (!head.is(Token::Kind::symbol)) {
    unexpected(head, "an atom, `and`, `not`, `when` or `forall` after `(`");
  }
  const std::string kw = lower_ascii(head.text);
  auto group = [&]() -> Effect& {
    if (scope.group < 0) {
      Effect e;
      e.forall = scope.forall;
      if (scope.conditions.size() == 1) {
        e.condition = scope.conditions.front();
      } else if (scope.conditions.size() > 1) {
        e.condition.kind = Formula::Kind::conjunction;
        e.condition.where = scope.conditions.front().where;
        e.condition.children = scope.conditions;
      }
      e.where = scope.where;
      groups.push_back(std::move(e));
      scope.group = static_cast<std::ptrdiff_t>(groups.size()) - 1;
    }
    return groups[static_cast<std::size_t>(scope.group)];
  };
  if (kw == "and") {
    while (!at_rparen())
      effect(scope, groups);
    lex_.next();
  } else if (kw == "not") {
    const Token inner = expect_lparen("`(` to start the atom that `not` deletes");
    const Token pred = expect_symbol("a predicate name");
    const std::string inner_kw = lower_ascii(pred.text);
    if (inner_kw == "=") fail(pred, "equality cannot be an effect");
    if (inner_kw == "and" || inner_kw == "or" || inner_kw == "not" || inner_kw == "when" ||
        inner_kw == "forall" || inner_kw == "exists" || pred.text[0] == '?') {
      fail(pred, "`not` in an effect takes one atom, found " + show(pred));
    }
    AtomTemplate a = atom_template(inner, pred);
    close("`not` in an effect takes exactly one atom");
    group().del.push_back(std::move(a));
  } else if (kw == "when") {
    EffectScope inner{scope.forall, scope.conditions, lex_.location(open), -1};
    inner.conditions.push_back(formula());
    effect(inner, groups);
    close("`when` takes exactly one condition and one effect");
  } else if (kw == "forall") {
    expect_lparen("`(` to start the variable list of `forall`");
    EffectScope inner{scope.forall, scope.conditions, lex_.location(open), -1};
    for (auto& p : parameters("the variables of `forall`"))
      inner.forall.push_back(std::move(p));
    effect(inner, groups);
    close("`forall` takes a variable list and exactly one effect");
  } else if (kw == "increase" || kw == "decrease" || kw == "assign" || kw == "scale-up" ||
             kw == "scale-down") {
    fail(head, "numeric effects (" + show(head) + ") are not supported");
  } else if (kw == "or" || kw == "exists" || kw == "imply" || kw == "=" || kw == "at-most" ||
             kw == "at-least") {
    fail(head, show(head) +
                   " cannot appear in an effect; effects are atoms, `not`, `and`, `when` and "
                   "`forall`");
  } else if (head.text[0] == '?') {
    fail(head, "expected a predicate name, found the variable " + show(head));
  } else {
    AtomTemplate a = atom_template(open, head);
    group().add.push_back(std::move(a));
  }
}

std::vector<Effect> Parser::effects() {
  std::vector<Effect> groups;
  EffectScope top;
  top.where = lex_.location(lex_.peek());
  effect(top, groups);
  return groups;
}

GroundAtom Parser::ground_atom(std::string_view context) {
  const Token open = expect_lparen("`(` to start an atom in " + std::string(context));
  const Token head = expect_symbol("a predicate name");
  return ground_atom_after(open, head);
}

void Parser::init(Task& task, const Domain& d) {
  while (true) {
    const Token open = lex_.next();
    if (open.is(Token::Kind::rparen)) return;
    if (!open.is(Token::Kind::lparen)) unexpected(open, "`(` to start an initial atom, or `)`");
    const Token head = expect_symbol("a predicate name");
    const std::string kw = lower_ascii(head.text);
    if (kw == "not") {
      // Closed world: a negative initial literal only says what is false anyway.
      ground_atom("`not`");
      close("`not` in `:init` takes exactly one atom");
    } else if (kw == "=") {
      fail(head, "numeric fluents (`=` in `:init`) are not supported");
    } else if (kw == "unknown" && d.find_predicate(std::string(head.text)) == nullptr) {
      task.unknown.push_back(ground_atom("`unknown`"));
      close("`unknown` takes exactly one atom");
    } else if (kw == "oneof" && d.find_predicate(std::string(head.text)) == nullptr) {
      std::vector<GroundAtom> group;
      while (!at_rparen())
        group.push_back(ground_atom("`oneof`"));
      lex_.next();
      if (group.empty()) fail(head, "empty `oneof` group");
      task.one_of.push_back(std::move(group));
    } else {
      task.init.push_back(ground_atom_after(open, head));
    }
  }
}

Task Parser::task(const std::string& file_name, const Domain& d) {
  Task t;
  t.source_file = file_name;
  std::tie(t.where, t.name) = header("problem", "domain");
  static const std::vector<std::string> sections = {":domain", ":requirements", ":objects", ":init",
                                                    ":goal"};
  std::map<std::string, SourceLocation> seen;
  auto refuse = [&](const Token& key, const std::string& kw) {
    if (kw == ":metric") fail(key, "`:metric` is not supported (btcheck has no numbers or costs)");
    if (kw == ":constraints") fail(key, "`:constraints` are not supported");
  };
  while (const auto section = problem_section(sections, seen, "", refuse)) {
    const std::string& kw = *section;
    if (kw == ":domain") {
      const Token name = expect_symbol("the domain's name");
      if (name.text != d.name) {
        fail(name, "problem `" + t.name + "` is for domain `" + std::string(name.text) +
                       "`, but the domain given is `" + d.name + "`");
      }
      close("`:domain` takes one name");
    } else if (kw == ":requirements") {
      requirements();
    } else if (kw == ":objects") {
      for (auto& o : typed_list(false, "`:objects`")) {
        t.objects.push_back({std::move(o.name), std::move(o.type), std::move(o.where)});
      }
    } else if (kw == ":init") {
      init(t, d);
    } else {
      t.goal = formula();
      close("`:goal` takes exactly one formula");
    }
  }
  expect_end("the end of the problem");
  if (seen.count(":goal") == 0) throw InputError(t.where, "the problem has no `:goal`");
  return t;
}

}  // namespace

Domain parse_domain_pddl(const std::string& text, const std::string& file_name) {
  const SourceLocation start{file_name, 1, 1};
  check_input_size(text, start, "PDDL");
  Parser parser(without_bom(text), start);
  Domain d = parser.domain(file_name);
  validate(d);
  return d;
}

Domain load_domain_pddl(const std::string& path) {
  return parse_domain_pddl(read_capped(path, "PDDL"), path);
}

Task parse_task_pddl(const std::string& text, const std::string& file_name, const Domain& domain) {
  const SourceLocation start{file_name, 1, 1};
  check_input_size(text, start, "PDDL");
  Parser parser(without_bom(text), start);
  Task t = parser.task(file_name, domain);
  validate(t, domain);
  return t;
}

Task load_task_pddl(const std::string& path, const Domain& domain) {
  return parse_task_pddl(read_capped(path, "PDDL"), path, domain);
}

Formula parse_formula_text(std::string_view text, const SourceLocation& start) {
  check_input_size(text, start, "PDDL");
  Parser parser(text, start);
  Formula f = parser.formula();
  parser.expect_end("the formula");
  return f;
}

std::vector<Effect> parse_effect_text(std::string_view text, const SourceLocation& start) {
  check_input_size(text, start, "PDDL");
  Parser parser(text, start);
  std::vector<Effect> effects = parser.effects();
  parser.expect_end("the effect");
  return effects;
}

}  // namespace btcheck::domain
