// The formula and effect grammar in PDDL syntax, shared by every reader that reads formulas:
// the PDDL reader (preconditions, goals), the BDDL reader (its connectives and terms), and the
// JSON reader (formula and effect strings, through parse_formula_text / parse_effect_text).
// A layer below the readers: none of them calls another. Private to src/domain.
//
// Formulas: (and ..) (or ..) (not ..) (imply a b) (= ?a ?b) (forall (?x - t) f) (exists ..)
// and the counting extension (at-most K (?x - t ...) f) / (at-most K f1 f2 ...) / at-least.
// Effects: (and ..) (not atom) atom (when f e) (forall (?x - t) e).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "domain/sexpr.hpp"

namespace btcheck::domain::sexpr {

// Where one effect's literals go: the forall variables and `when` conditions around them, and
// the index of the Effect group collecting them (created on the first literal).
struct EffectScope {
  std::vector<Parameter> forall;
  std::vector<Formula> conditions;
  SourceLocation where;
  std::ptrdiff_t group = -1;
};

// The connectives every formula language here shares, with the same arity rules and messages.
enum class Connective { conjunction, disjunction, negation, implication };

class FormulaParser : public SexprParser {
 public:
  using SexprParser::SexprParser;

  Formula formula();
  std::vector<Effect> effects();
  GroundAtom ground_atom(std::string_view context);
  Term term();

  // Reads the rest of `(and ..)`, `(or ..)`, `(not f)` or `(imply f g)` after the keyword
  // `kw` (lower case), each child with `child`; nullopt (nothing read) for other keywords.
  template <typename Node, typename Child>
  std::optional<Connective> connective(std::string_view kw, std::vector<Node>& children,
                                       Child&& child) {
    if (kw == "and" || kw == "or") {
      while (!at_rparen())
        children.push_back(child());
      lex_.next();
      return kw == "and" ? Connective::conjunction : Connective::disjunction;
    }
    if (kw == "not") {
      children.push_back(child());
      close("`not` takes exactly one formula");
      return Connective::negation;
    }
    if (kw == "imply") {
      children.push_back(child());
      children.push_back(child());
      close("`imply` takes exactly two formulas");
      return Connective::implication;
    }
    return std::nullopt;
  }

  // A non-negative integer token of `construct` (`what` names it: "the bound of `at-most`").
  int non_negative_integer(const Token& t, const std::string& what);

 private:
  int bound(const Token& head);
  Formula formula_after(const Token& open);
  void counted(Formula& f, const std::string& kw);
  void effect(EffectScope& scope, std::vector<Effect>& groups);
  AtomTemplate atom_template(const Token& open, const Token& head);
};

Formula::Kind formula_kind(Connective c);

}  // namespace btcheck::domain::sexpr
