// Counting over a list of formulas, `(at-most K f1 f2 ...)` / `(at-least K f1 f2 ...)`
// (docs/domain-format.md): both readers, validate()'s checks, the simulator's evaluation over
// unknown atoms, and the failure reason that describes it.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"
#include "input_error_text.hpp"

namespace btcheck::domain {
namespace {

using btcheck::testing::input_error_text;

std::string at(const SourceLocation& where) {
  return to_string(where);
}

TEST(CountingFormulas, ThePddlReaderReadsAListOfFormulas) {
  const Formula f = parse_formula_text("(at-most 2 (holding-cup)\n  (not (free)) (holding-bowl))",
                                       SourceLocation{"d.pddl", 3, 10});
  EXPECT_EQ(f.kind, Formula::Kind::at_most);
  EXPECT_EQ(f.bound, 2);
  EXPECT_TRUE(f.variables.empty());
  ASSERT_EQ(f.children.size(), 3u);
  EXPECT_EQ(f.children[0].predicate, "holding-cup");
  EXPECT_EQ(at(f.children[0].where), "d.pddl:3:21");
  EXPECT_EQ(f.children[1].kind, Formula::Kind::negation);
  EXPECT_EQ(at(f.children[1].where), "d.pddl:4:3");
  EXPECT_EQ(f.children[2].predicate, "holding-bowl");
  // The object form is read as before: a variable list (or `()`), then one formula.
  const Formula g = parse_formula_text("(at-least 1 (?x - cup) (holding ?x))", {"d.pddl", 1, 1});
  EXPECT_EQ(g.kind, Formula::Kind::at_least);
  ASSERT_EQ(g.variables.size(), 1u);
  ASSERT_EQ(g.children.size(), 1u);
  EXPECT_EQ(g.children[0].predicate, "holding");
}

TEST(CountingFormulas, ParseErrors) {
  auto error = [](const std::string& text) {
    return input_error_text([&] { parse_formula_text(text, SourceLocation{"f", 1, 1}); });
  };
  // A variable list written without `?` reads as an atom: say what was meant.
  EXPECT_EQ(error("(at-most 1 (x - cup) (holding ?x))"),
            "f:1:15: `-` cannot be an object name; to count over variables, write them with `?`: "
            "`(at-most K (?x - type) formula)`");
  EXPECT_EQ(error("(at-least 1 (?x) (p ?x) (q ?x))"),
            "f:1:25: `at-least` takes a variable list and exactly one formula; found `(` instead "
            "of `)`");
  EXPECT_EQ(error("(at-most 1 cup)"),
            "f:1:12: expected `(` to start the variable list or the first formula of `at-most`, "
            "found `cup`");
  EXPECT_EQ(error("(at-most 1 (p) (q)"), "f:1:1: unbalanced parentheses: this `(` is never closed");
}

// A domain with three 0-ary atoms and the list form in conditions, as the JSON format writes it.
std::string json_domain(const std::string& formula) {
  return R"j({"domain": "hands", "predicates": [{"name": "holding-cup"}, {"name": "holding-plate"},)j"
         R"j( {"name": "holding-bowl"}],)j"
         "\n"
         R"j( "conditions": [{"name": "hand_free", "formula": ")j" +
         formula + R"j("}]})j";
}

TEST(CountingFormulas, TheJsonReaderAndValidation) {
  const Domain d = parse_domain_json(
      json_domain("(at-most 2 (holding-cup) (holding-plate) (holding-bowl))"), "h.json");
  ASSERT_EQ(d.conditions.size(), 1u);
  const Formula& f = d.conditions[0].formula;
  EXPECT_EQ(f.kind, Formula::Kind::at_most);
  ASSERT_EQ(f.children.size(), 3u);
  EXPECT_EQ(at(f.children[2].where), "h.json:2:92");

  auto error = [](const std::string& formula) {
    return input_error_text([&] { parse_domain_json(json_domain(formula), "h.json"); });
  };
  // A bound that decides the count without looking at it is a mistake.
  EXPECT_EQ(error("(at-most 2 (holding-cup) (holding-plate))"),
            "h.json:2:51: `at-most 2` over 2 formulas always holds; the bound must be less than "
            "the number of formulas");
  EXPECT_EQ(error("(at-least 3 (holding-cup) (holding-plate))"),
            "h.json:2:51: `at-least 3` over 2 formulas never holds; the bound must be between 1 "
            "and the number of formulas");
  EXPECT_EQ(error("(at-least 0 (holding-cup) (holding-plate))"),
            "h.json:2:51: `at-least 0` over 2 formulas always holds; the bound must be between 1 "
            "and the number of formulas");
  // Each formula is checked as any formula is.
  EXPECT_EQ(error("(at-most 1 (holding-cup) (holding-plat))"),
            "h.json:2:76: unknown predicate `holding-plat`; did you mean `holding-plate`, "
            "`holding-bowl` or `holding-cup`?");
  // The PDDL reader shares the grammar, so a PDDL domain says the same.
  EXPECT_EQ(input_error_text([] {
              parse_domain_pddl(
                  "(define (domain h) (:predicates (a) (b))\n"
                  "  (:action put :precondition (at-most 2 (a) (b)) :effect (a)))",
                  "h.pddl");
            }),
            "h.pddl:2:30: `at-most 2` over 2 formulas always holds; the bound must be less than "
            "the number of formulas");
}

}  // namespace
}  // namespace btcheck::domain

namespace btcheck::sim {
namespace {

// Simulates `tree` (a BT.CPP 4 tree's body) over the hands domain with `condition` as the
// formula of `hand_free` and the three holding atoms unknown initially.
SimulationResult simulate_hands(const std::string& condition, const std::string& tree) {
  const domain::Domain d = domain::parse_domain_json(
      R"j({"domain": "hands", "predicates": [{"name": "holding-cup"}, {"name": "holding-plate"},)j"
      R"j( {"name": "holding-bowl"}], "conditions": [{"name": "hand_free", "formula": ")j" +
          condition + R"j("}]})j",
      "hands.json");
  const domain::Task t = domain::parse_task_json(
      R"j({"task": "t", "unknown": ["(holding-cup)", "(holding-plate)", "(holding-bowl)"]})j",
      "t.json", d);
  const tree::TreeDocument doc = tree::parse_tree_string(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">" + tree + "</BehaviorTree></root>",
      "m.xml");
  GroundProblem problem(d, t);
  SimulationOptions options;
  options.threads = 1;
  return simulate(compile_tree(doc, problem, NodeKindRegistry::builtin()), options);
}

uint64_t count(const SimulationResult& r, Verdict v) {
  return r.counts[static_cast<int>(v)];
}

TEST(CountingFormulas, TheSimulatorCountsOverUnknownAtomsExactly) {
  // Fails only when all three are held: 1 of the 8 initial states.
  const auto two = simulate_hands("(at-most 2 (holding-cup) (holding-plate) (holding-bowl))",
                                  "<Condition ID=\"hand_free\"/>");
  EXPECT_EQ(two.initial_states, 8u);
  EXPECT_EQ(count(two, Verdict::good), 7u);
  EXPECT_EQ(count(two, Verdict::bad_logic), 1u);
  ASSERT_EQ(two.counterexamples.size(), 1u);
  EXPECT_EQ(two.counterexamples[0].reason,
            "`hand_free()` at m.xml:1:45 failed: `(at-most 2 (holding-cup) (holding-plate) "
            "(holding-bowl))` is false: 3 of its 3 cases hold (at most 2 may): `(holding-cup)`, "
            "`(holding-plate)`, `(holding-bowl)`");
  // At least two held: 4 of 8 (three pairs and all three).
  const auto least = simulate_hands("(at-least 2 (holding-cup) (holding-plate) (holding-bowl))",
                                    "<Condition ID=\"hand_free\"/>");
  EXPECT_EQ(count(least, Verdict::good), 4u);
  EXPECT_EQ(count(least, Verdict::bad_logic), 4u);
  EXPECT_EQ(least.counterexamples.at(0).reason,
            "`hand_free()` at m.xml:1:45 failed: `(at-least 2 (holding-cup) (holding-plate) "
            "(holding-bowl))` is false: 0 of its 3 cases hold (at least 2 must)");
  // Cases that depend on each other: Kleene counting alone says unknown for `p` and `(not p)`,
  // the split on the atom decides it. Exactly one holds, always.
  const auto exactly = simulate_hands("(at-most 1 (holding-cup) (not (holding-cup)))",
                                      "<Condition ID=\"hand_free\"/>");
  EXPECT_EQ(count(exactly, Verdict::good), 8u);
  const auto never = simulate_hands("(at-least 2 (holding-cup) (not (holding-cup)))",
                                    "<Condition ID=\"hand_free\"/>");
  EXPECT_EQ(count(never, Verdict::bad_logic), 8u);
}

}  // namespace
}  // namespace btcheck::sim
