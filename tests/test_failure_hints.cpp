// The hint in a failure reason ("`(at box shelf)` is false (`shelve` can make it true)") names
// only actions whose effect can produce that very atom: constants must match and variable
// types must admit the atom's objects.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::sim {
namespace {

constexpr const char* kDomain = R"P((define (domain hints)
  (:requirements :strips :typing)
  (:types box ball place)
  (:constants table shelf - place)
  (:predicates (at ?o - object ?p - place) (kicked ?o - object) (lifted ?o - object))
  (:action put_on_table :parameters (?o - object) :effect (at ?o table))
  (:action shelve_box :parameters (?b - box) :effect (at ?b shelf))
  (:action drop_anywhere :parameters (?o - object ?p - place) :effect (at ?o ?p))
  (:action kick :parameters (?o - object)
    :precondition (or (= ?o shelf) (at ?o table)) :effect (kicked ?o))
  (:action lift :parameters (?o - object)
    :precondition (or (not (= ?o ?o)) (at ?o table) (and (at ?o table)))
    :effect (lifted ?o))))P";

constexpr const char* kTask = R"P((define (problem p) (:domain hints)
  (:objects crate - box football - ball) (:init) (:goal (and))))P";

std::string reason_of_failing(const std::string& atom_condition) {
  const domain::Domain d = domain::parse_domain_pddl(kDomain, "hints.pddl");
  const domain::Task t = domain::parse_task_pddl(kTask, "p.pddl", d);
  const tree::TreeDocument doc =
      tree::parse_tree_string("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">" + atom_condition +
                                  "</BehaviorTree></root>",
                              "m.xml");
  GroundProblem problem(d, t);
  const SimulationResult result =
      simulate(compile_tree(doc, problem, NodeKindRegistry::builtin()), {});
  if (result.counterexamples.empty()) return "no counterexample";
  return result.counterexamples.front().reason;
}

TEST(FailureHints, AConstantInTheEffectMustBeTheAtomsObject) {
  EXPECT_EQ(reason_of_failing(R"(<Condition ID="at" o="crate" p="table"/>)"),
            "`(at crate table)` at m.xml:1:45 failed: `(at crate table)` is false "
            "(`put_on_table`, `drop_anywhere` can make it true)");
  EXPECT_EQ(reason_of_failing(R"(<Condition ID="at" o="crate" p="shelf"/>)"),
            "`(at crate shelf)` at m.xml:1:45 failed: `(at crate shelf)` is false "
            "(`shelve_box`, `drop_anywhere` can make it true)");
}

TEST(FailureHints, AVariableMustAdmitTheAtomsObject) {
  // shelve_box only takes boxes: it cannot put the football on the shelf.
  EXPECT_EQ(reason_of_failing(R"(<Condition ID="at" o="football" p="shelf"/>)"),
            "`(at football shelf)` at m.xml:1:45 failed: `(at football shelf)` is false "
            "(`drop_anywhere` can make it true)");
}

// Constants in a formula (an `=` test, a type trait) are facts of the task, not something a tree
// can change: a reason does not list them.
TEST(FailureHints, AReasonLeavesOutConstants) {
  EXPECT_EQ(reason_of_failing(R"(<Action ID="kick" o="football"/>)"),
            "`kick(football)` at m.xml:1:45 failed: precondition does not hold: `(at football "
            "table)` is false (`put_on_table`, `drop_anywhere` can make it true)");
}

// An unreachable goal names every conjunct still to do, not only the first (nested
// conjunctions and quantifiers too), each with what can make it true.
TEST(FailureHints, AnUnreachableGoalNamesEveryUnmetAtom) {
  const domain::Domain d = domain::parse_domain_pddl(kDomain, "hints.pddl");
  const domain::Task t = domain::parse_task_pddl(
      "(define (problem p) (:domain hints) (:objects crate - box football - ball)\n"
      "  (:init (at crate table)) (:goal (and (at crate table)\n"
      "  (forall (?o - box) (kicked ?o)) (kicked football) (at football shelf))))",
      "p.pddl", d);
  const tree::TreeDocument doc = tree::parse_tree_string(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>",
      "m.xml");
  GroundProblem problem(d, t);
  const SimulationResult result =
      simulate(compile_tree(doc, problem, NodeKindRegistry::builtin()), {});
  ASSERT_EQ(result.verdict, Verdict::unreachable);
  EXPECT_EQ(result.counterexamples.at(0).reason,
            "the root returned SUCCESS but the goal does not hold: `(kicked crate)` is false "
            "(`kick` can make it true) and `(kicked football)` is false (`kick` can make it "
            "true) and `(at football shelf)` is false (`drop_anywhere` can make it true)");
}

// A failed disjunction says what the reader can change, once: not its constant parts (what
// `(not (= ?o ?o))` became), not the same literal twice.
TEST(FailureHints, NoConstantPartsAndNoRepeatedLiterals) {
  EXPECT_EQ(reason_of_failing(R"(<Action ID="lift" o="crate"/>)"),
            "`lift(crate)` at m.xml:1:45 failed: precondition does not hold: `(at crate table)` "
            "is false (`put_on_table`, `drop_anywhere` can make it true)");
}

}  // namespace
}  // namespace btcheck::sim
