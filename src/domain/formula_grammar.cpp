#include "domain/formula_grammar.hpp"

#include <charconv>
#include <system_error>

namespace btcheck::domain {
namespace sexpr {

Formula::Kind formula_kind(Connective c) {
  switch (c) {
    case Connective::conjunction:
      return Formula::Kind::conjunction;
    case Connective::disjunction:
      return Formula::Kind::disjunction;
    case Connective::negation:
      return Formula::Kind::negation;
    case Connective::implication:
      return Formula::Kind::implication;
  }
  return Formula::Kind::conjunction;
}

int FormulaParser::non_negative_integer(const Token& t, const std::string& what) {
  int value = 0;
  const char* first = t.text.data();
  const char* last = first + t.text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) fail(t, what + " is too large");
  if (ec != std::errc() || end != last || value < 0)
    fail(t, what + " must be a non-negative integer, found " + show(t));
  return value;
}

Term FormulaParser::term() {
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

int FormulaParser::bound(const Token& head) {
  const std::string what = "the bound of `" + lower_ascii(head.text) + "`";
  return non_negative_integer(expect_symbol(what + " (an integer)"), what);
}

Formula FormulaParser::formula() {
  const Token open = lex_.next();
  if (!open.is(Token::Kind::lparen)) unexpected(open, "`(` to start a formula");
  return formula_after(open);
}

// What `at-most K` / `at-least K` count, after the bound: `(?x - t ...) f`, the bindings of the
// variables that satisfy f, or `f1 f2 ...`, the formulas that hold (docs/domain-format.md).
// A variable list starts with a variable or is empty; anything else after `(` is a formula.
void FormulaParser::counted(Formula& f, const std::string& kw) {
  const Token open =
      expect_lparen("`(` to start the variable list or the first formula of `" + kw + "`");
  const Token& first = lex_.peek();
  if (first.is(Token::Kind::rparen) || (first.is(Token::Kind::symbol) && first.text[0] == '?')) {
    f.variables = parameters("the variables of `" + kw + "`", true);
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

Formula FormulaParser::formula_after(const Token& open) {
  Formula f;
  f.where = lex_.location(open);
  const Token head = lex_.next();
  if (head.is(Token::Kind::rparen)) return f;  // `()`: PDDL's empty precondition, true
  if (!head.is(Token::Kind::symbol)) {
    unexpected(head, "a predicate name or a connective such as `and` after `(`");
  }
  const std::string kw = lower_ascii(head.text);
  if (const auto c = connective(kw, f.children, [&] { return formula(); })) {
    f.kind = formula_kind(*c);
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
    f.variables = parameters("the variables of `" + kw + "`", true);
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

AtomTemplate FormulaParser::atom_template(const Token& open, const Token& head) {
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
void FormulaParser::effect(EffectScope& scope, std::vector<Effect>& groups) {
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
    for (auto& p : parameters("the variables of `forall`", true))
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

std::vector<Effect> FormulaParser::effects() {
  std::vector<Effect> groups;
  EffectScope top;
  top.where = lex_.location(lex_.peek());
  effect(top, groups);
  return groups;
}

GroundAtom FormulaParser::ground_atom(std::string_view context) {
  const Token open = expect_lparen("`(` to start an atom in " + std::string(context));
  const Token head = expect_symbol("a predicate name");
  return ground_atom_after(open, head);
}

}  // namespace sexpr

Formula parse_formula_text(std::string_view text, const SourceLocation& start) {
  sexpr::check_input_size(text, start, "PDDL");
  sexpr::FormulaParser parser(text, start);
  Formula f = parser.formula();
  parser.expect_end("the formula");
  return f;
}

std::vector<Effect> parse_effect_text(std::string_view text, const SourceLocation& start) {
  sexpr::check_input_size(text, start, "PDDL");
  sexpr::FormulaParser parser(text, start);
  std::vector<Effect> effects = parser.effects();
  parser.expect_end("the effect");
  return effects;
}

GroundAtom parse_ground_atom(const std::string& text, const SourceLocation& where) {
  const Formula f = parse_formula_text(text, where);
  const SourceLocation& at = f.where.known() ? f.where : where;
  if (f.kind != Formula::Kind::atom) {
    throw InputError(at, "expected a ground atom such as `(door-open)` or `(at robot kitchen)`");
  }
  GroundAtom atom{f.predicate, {}, at};
  for (const auto& t : f.args) {
    if (t.kind == Term::Kind::variable) {
      throw InputError(t.where.known() ? t.where : at,
                       "a ground atom cannot contain the variable `?" + t.name + "`");
    }
    atom.args.push_back(t.name);
  }
  return atom;
}

std::vector<GroundAtom> parse_ground_atom_list(const std::string& text,
                                               const SourceLocation& where) {
  // Split at the top-level parentheses, then read each atom on its own.
  std::vector<GroundAtom> out;
  int depth = 0;
  std::string current;
  for (char ch : text) {
    if (ch == '(') ++depth;
    if (depth > 0) current += ch;
    if (ch == ')' && --depth == 0) {
      out.push_back(parse_ground_atom(current, where));
      current.clear();
    }
    if (depth < 0) break;
  }
  if (depth != 0 || out.empty())
    throw InputError(where, "cannot read `" + text +
                                "` as a list of atoms such as \"(at cup table) (at cup shelf)\"");
  return out;
}

}  // namespace btcheck::domain
