// A PDDL reader for the STRIPS/ADL subset btcheck simulates (typing, negative preconditions,
// equality, disjunction, quantifiers, conditional effects) plus the counting extension
// `(at-most K (?x - t) f)` / `(at-least K ...)` (also over a list of formulas,
// `(at-most K f1 f2 ...)`), and the conformant-planning `:init` forms
// `(unknown atom)` and `(oneof atom ...)`.
//
// Case: PDDL is case-insensitive, and the IPC's own files mix cases (`CLEAR` for a predicate
// declared `clear`). Keywords (`define`, `:action`, `and`, requirement names, ...) are matched in
// any case; names of types, predicates, actions, objects and variables are read as written and
// then resolved to their declaration's spelling (pddl_names.hpp), so the model and every message
// keep that spelling and the rest of btcheck compares names exactly. `either` types are resolved
// there too.
//
// Hostile input: the reader is a recursive-descent parser over a streaming lexer. The lexer
// counts open parentheses and refuses more than kMaxDepth, so every recursive function below is
// bounded by that depth (each one consumes a `(` before it recurses). Files are capped at
// kMaxInputBytes. Every error is an InputError at file:line:col (columns in code points).

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "domain/formula_grammar.hpp"
#include "domain/pddl_names.hpp"
#include "domain/sexpr.hpp"

namespace btcheck::domain {

namespace {

using namespace sexpr;  // the lexer and grammar helpers this reader shares with BDDL's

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

// Whether `d` declares a predicate named `lower` in any case (PDDL names are case-insensitive).
bool declares_predicate(const Domain& d, const std::string& lower) {
  for (const auto& p : d.predicates)
    if (lower_ascii(p.name) == lower) return true;
  return false;
}

class Parser : public FormulaParser {
 public:
  using FormulaParser::FormulaParser;

  Domain domain(const std::string& file_name);
  Task task(const std::string& file_name, const Domain& domain);

 private:
  void requirements();
  void types(Domain& d);
  void predicates(Domain& d);
  void action(Domain& d);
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
    p.params = parameters("the parameters of `" + p.name + "`", true);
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
      a.params = parameters("the parameters of `" + a.name + "`", true);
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
    } else if (kw == "unknown" && !declares_predicate(d, kw)) {
      task.unknown.push_back(ground_atom("`unknown`"));
      close("`unknown` takes exactly one atom");
    } else if (kw == "oneof" && !declares_predicate(d, kw)) {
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
      if (lower_ascii(name.text) != lower_ascii(d.name)) {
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
  resolve_domain_names(d);
  validate(d);
  return d;
}

Task parse_task_pddl(const std::string& text, const std::string& file_name, const Domain& domain) {
  const SourceLocation start{file_name, 1, 1};
  check_input_size(text, start, "PDDL");
  Parser parser(without_bom(text), start);
  Task t = parser.task(file_name, domain);
  resolve_task_names(t, domain);
  validate(t, domain);
  return t;
}

}  // namespace btcheck::domain
