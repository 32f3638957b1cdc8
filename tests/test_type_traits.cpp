// Type traits: unary predicates with `true_for_types`, which hold exactly for the objects of
// those types (or subtypes), never change, and are compiled to constants by the simulator.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"
#include "input_error_text.hpp"

namespace btcheck::domain {
namespace {

using testing::input_error_text;

// A fridge and a cabinet are openable; the fridge type derives from `appliance`, and the trait
// names the parent type, so subtypes count. A box is not openable.
std::string domain_text(const std::string& extra_predicate = "",
                        const std::string& extra_action = "") {
  return R"J({"domain": "d",
  "types": [{"name": "appliance"}, {"name": "fridge", "parent": "appliance"},
            {"name": "cabinet"}, {"name": "box"}],
  "predicates": [
    {"name": "open", "params": [{"name": "x"}]},
    {"name": "openable", "params": [{"name": "x"}], "true_for_types": ["appliance", "cabinet"]})J" +
         extra_predicate + R"J(],
  "conditions": [{"name": "can_open", "params": [{"name": "x"}], "formula": "(openable ?x)"}],
  "actions": [{"name": "open_it", "params": [{"name": "x"}],
               "precondition": "(and (openable ?x) (not (open ?x)))", "effect": "(open ?x)"})J" +
         extra_action + R"J(]})J";
}

constexpr const char* kTask = R"J({"task": "t", "objects": [
  {"name": "fridge1", "type": "fridge"}, {"name": "cabinet1", "type": "cabinet"},
  {"name": "box1", "type": "box"}], "goal": "(open fridge1)"})J";

TEST(TypeTraits, TheJsonReaderKeepsTheTypesAndHoldsForSubtypes) {
  const Domain d = parse_domain_json(domain_text(), "d.json");
  const Predicate* openable = d.find_predicate("openable");
  ASSERT_NE(openable, nullptr);
  EXPECT_EQ(openable->true_for_types, (std::vector<std::string>{"appliance", "cabinet"}));
  EXPECT_TRUE(openable->is_trait());
  EXPECT_TRUE(openable->trait_holds_for("fridge", d));
  EXPECT_TRUE(openable->trait_holds_for("cabinet", d));
  EXPECT_FALSE(openable->trait_holds_for("box", d));
  // A type the domain does not declare (a task may, as BDDL activities do) matches by name.
  EXPECT_FALSE(openable->trait_holds_for("drawer", d));
  EXPECT_FALSE(d.find_predicate("open")->is_trait());
}

TEST(TypeTraits, AnEffectOnATraitIsRefusedAtTheAtom) {
  const std::string text = domain_text("", R"J(, {"name": "break_it", "params": [{"name": "x"}],
               "effect": "(not (openable ?x))"})J");
  EXPECT_EQ(input_error_text([&] { parse_domain_json(text, "d.json"); }),
            "d.json:10:32: `openable` is a type trait (`true_for_types`): it holds by the "
            "object's type alone, so an effect cannot change it");
}

TEST(TypeTraits, ATaskCannotSetATrait) {
  const Domain d = parse_domain_json(domain_text(), "d.json");
  const std::string task =
      R"J({"task": "t", "objects": [{"name": "box1", "type": "box"}], "init": ["(openable box1)"]})J";
  EXPECT_EQ(input_error_text([&] { parse_task_json(task, "t.json", d); }),
            "t.json:1:71: `openable` is a type trait (`true_for_types`): it holds by the "
            "object's type alone, so a task cannot set it");
}

TEST(TypeTraits, ATraitTakesOneParameterAndNamesAtLeastOneType) {
  EXPECT_EQ(input_error_text([&] {
              parse_domain_json(
                  domain_text(R"J(, {"name": "pair", "params": [{"name": "a"}, {"name": "b"}],
                       "true_for_types": ["box"]})J"),
                  "d.json");
            }),
            "d.json:7:42: a predicate with `true_for_types` (a type trait) takes exactly one "
            "parameter");
  EXPECT_EQ(input_error_text([&] {
              parse_domain_json(domain_text(R"J(, {"name": "none", "true_for_types": []})J"),
                                "d.json");
            }),
            "d.json:6:133: `true_for_types` must name at least one type");
}

// The simulator reads traits as constants: opening the box fails its precondition, opening
// the fridge succeeds, and the trait atoms are no state bits (nothing to enumerate).
TEST(TypeTraits, TheSimulatorEvaluatesTraitsByType) {
  const Domain d = parse_domain_json(domain_text(), "d.json");
  const Task t = parse_task_json(kTask, "t.json", d);
  const sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  auto verdict_of = [&](const std::string& body) {
    const tree::TreeDocument doc = tree::parse_tree_string(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">" + body + "</BehaviorTree></root>",
        "m.xml");
    sim::GroundProblem fresh(d, t);
    return sim::simulate(sim::compile_tree(doc, fresh, registry), {}).verdict;
  };
  EXPECT_EQ(verdict_of(R"J(<Sequence><Condition ID="can_open" x="fridge1"/>
                         <Action ID="open_it" x="fridge1"/></Sequence>)J"),
            sim::Verdict::good);
  EXPECT_EQ(verdict_of(R"J(<Condition ID="can_open" x="box1"/>)J"), sim::Verdict::bad_logic);
  EXPECT_EQ(verdict_of(R"J(<Action ID="open_it" x="box1"/>)J"), sim::Verdict::bad_logic);
  EXPECT_EQ(verdict_of(R"J(<Sequence><Action ID="open_it" x="cabinet1"/>
                         <Action ID="open_it" x="fridge1"/></Sequence>)J"),
            sim::Verdict::good);
}

// PDDL domains with the binding rule use predicates as conditions; a trait used so is a
// constant too.
TEST(TypeTraits, ATraitUsedAsAConditionIsAConstant) {
  Domain d = parse_domain_json(domain_text(), "d.json");
  d.predicates_are_conditions = true;
  d.conditions.clear();
  const Task t = parse_task_json(kTask, "t.json", d);
  const sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  auto verdict_of = [&](const std::string& object) {
    const tree::TreeDocument doc = tree::parse_tree_string(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence><Condition ID=\"openable\" "
        "x=\"" +
            object +
            "\"/><Action ID=\"open_it\" x=\"fridge1\"/></Sequence>"
            "</BehaviorTree></root>",
        "m.xml");
    sim::GroundProblem problem(d, t);
    return sim::simulate(sim::compile_tree(doc, problem, registry), {}).verdict;
  };
  EXPECT_EQ(verdict_of("cabinet1"), sim::Verdict::good);
  EXPECT_EQ(verdict_of("box1"), sim::Verdict::bad_logic);
}

}  // namespace
}  // namespace btcheck::domain
