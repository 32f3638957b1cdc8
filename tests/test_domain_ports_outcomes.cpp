// The domain format's free ports (`ports`: node ports that are not task objects) and guarded
// failure outcomes (`when`), which Nav2's trees need (docs/domain-format.md, docs/nav2.md):
// what the JSON reader accepts and refuses, what the compiler lets a tree write, and what the
// simulator's verdicts become.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::sim {
namespace {

// `drive` runs 2 ticks; it fails at its end with `lost` when (blocked) holds then. The event
// `block` may make (blocked) true once, between two ticks.
std::string domain_text(const std::string& drive_extra = "") {
  return R"j({"domain": "d", "predicates": [{"name": "blocked"}, {"name": "arrived"},
      {"name": "may-block"}],
    "conditions": [{"name": "IsBlocked", "formula": "(blocked)",
                    "ports": [{"name": "error_code"}]}],
    "actions": [{"name": "Drive", "duration": 2, "effect": "(arrived)",
                 "ports": [{"name": "path", "description": "the path it follows"},
                           {"name": "error_code_id", "direction": "output"}])j" +
         drive_extra + R"j(,
                 "failure_outcomes": [{"name": "lost", "when": "(blocked)"}]}],
    "events": [{"name": "block", "guard": "(may-block)", "effect": "(blocked)"}]})j";
}

std::string task_text(const std::string& init) {
  return R"j({"task": "t", "init": [)j" + init + R"j(], "goal": "(arrived)"})j";
}

Verdict verdict_of(const std::string& tree_xml, const std::string& init) {
  const domain::Domain d = domain::parse_domain_json(domain_text(), "d.json");
  const domain::Task t = domain::parse_task_json(task_text(init), "t.json", d);
  GroundProblem problem(d, t);
  const tree::TreeDocument doc = tree::parse_tree_string(tree_xml, "tree.xml");
  return simulate_tree(doc, problem).result.verdict;
}

const std::string kDrive =
    R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
         <Drive path="{path}" error_code_id="{code}"/>
       </BehaviorTree></root>)";

TEST(DomainFreePorts, AreReadWithTheirDirection) {
  const domain::Domain d = domain::parse_domain_json(domain_text(), "d.json");
  ASSERT_EQ(d.actions.size(), 1u);
  ASSERT_EQ(d.actions[0].ports.size(), 2u);
  EXPECT_EQ(d.actions[0].ports[0].name, "path");
  EXPECT_EQ(d.actions[0].ports[0].direction, "input");
  EXPECT_EQ(d.actions[0].ports[1].direction, "output");
  EXPECT_EQ(d.conditions[0].ports[0].name, "error_code");
  EXPECT_TRUE(d.actions[0].params.empty());
}

TEST(DomainFreePorts, TakeAnyValueInATreeAndChangeNothing) {
  EXPECT_EQ(verdict_of(kDrive, ""), Verdict::good);
  EXPECT_EQ(verdict_of(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><Drive path="anything at all" error_code_id="7"/>
      <Inverter><IsBlocked error_code="{code}"/></Inverter></Sequence>
      </BehaviorTree></root>)",
                       ""),
            Verdict::good);
}

TEST(DomainFreePorts, AnUndeclaredPortIsStillALoadError) {
  try {
    verdict_of(R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><Drive paht="{p}"/>
      </BehaviorTree></root>)",
               "");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("`Drive` has no parameter `paht`; did you mean `path`?"),
              std::string::npos)
        << e.message();
  }
}

TEST(DomainFreePorts, ABadDirectionADuplicateAndAPortNamedLikeAParameterAreRefused) {
  const auto message = [](const std::string& extra) {
    try {
      domain::parse_domain_json(domain_text(extra), "d.json");
    } catch (const InputError& e) {
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"(, "params": [{"name": "path"}])"), "port `path` is also a parameter");
  const std::string bad_direction = domain_text();
  std::string text = bad_direction;
  text.replace(text.find(R"("direction": "output")"), 21, R"("direction": "out")");
  try {
    domain::parse_domain_json(text, "d.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "a port's `direction` is `input`, `output` or `inout`, got `out`");
  }
  std::string twice = bad_direction;
  const std::string code_port = R"({"name": "error_code_id")";
  twice.replace(twice.find(code_port), code_port.size(), R"({"name": "path")");
  try {
    domain::parse_domain_json(twice, "d.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "port `path` is declared twice");
  }
}

TEST(FailureOutcomeWhen, IsNoChoiceWhileItsFormulaIsFalse) {
  // Without the event nothing makes (blocked) true: the outcome is never choosable.
  EXPECT_EQ(verdict_of(kDrive, ""), Verdict::good);
}

TEST(FailureOutcomeWhen, LetsTheEnvironmentFailARunningActionAfterAFault) {
  // The fault may arrive while Drive runs: then it fails at its end.
  EXPECT_EQ(verdict_of(kDrive, R"j("(may-block)")j"), Verdict::bad_logic);
  // Already blocked before the start: the outcome is choosable from the start.
  EXPECT_EQ(verdict_of(kDrive, R"j("(blocked)")j"), Verdict::bad_logic);
}

TEST(FailureOutcomeWhen, IsValidatedLikeAnyFormula) {
  std::string text = domain_text();
  text.replace(text.find(R"j("when": "(blocked)")j"), 19, R"j("when": "(blokced)")j");
  EXPECT_THROW(domain::parse_domain_json(text, "d.json"), InputError);
}

}  // namespace
}  // namespace btcheck::sim
