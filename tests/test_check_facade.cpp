// The pipeline facade: run_check() reads, lints or converts, compiles and simulates a candidate
// the same way for every caller, and render() prints it as `btcheck simulate` does.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/check/check.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck {
namespace {

const std::string kKitchen = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/sim/kitchen/";

domain::DomainAndTask kitchen() {
  return domain::load_domain_and_task(kKitchen + "domain.pddl", kKitchen + "task.pddl");
}

TEST(CheckFacade, TreeFileIsSimulated) {
  const domain::DomainAndTask task = kitchen();
  const check::CheckResult bad =
      check::run_check(task, {}, check::Candidate::tree_file(kKitchen + "bad_logic.xml"));
  ASSERT_TRUE(bad.simulated());
  EXPECT_EQ(bad.simulation->result.verdict, sim::Verdict::bad_logic);
  EXPECT_EQ(bad.simulation->result.initial_states, 1u);
  EXPECT_TRUE(bad.findings.empty());  // lint_trees is off by default
  const check::CheckResult good =
      check::run_check(task, {}, check::Candidate::tree_file(kKitchen + "good.xml"));
  ASSERT_TRUE(good.simulated());
  EXPECT_EQ(good.simulation->result.verdict, sim::Verdict::good);
}

TEST(CheckFacade, ScenarioAddsInitialStates) {
  const domain::DomainAndTask task = kitchen();
  check::Scenario scenario;
  scenario.vary.push_back(domain::parse_ground_atom("(door-open)", {"test", 0, 0}));
  const check::CheckResult bad =
      check::run_check(task, scenario, check::Candidate::tree_file(kKitchen + "bad_logic.xml"));
  ASSERT_TRUE(bad.simulated());
  EXPECT_EQ(bad.simulation->result.initial_states, 2u);
  EXPECT_EQ(bad.simulation->result.counts[static_cast<int>(sim::Verdict::good)], 1u);
  EXPECT_EQ(bad.simulation->result.counts[static_cast<int>(sim::Verdict::bad_logic)], 1u);
}

TEST(CheckFacade, TreeTextWithLintGivesTheVerifiersFindings) {
  const domain::DomainAndTask task = kitchen();
  check::CheckOptions options;
  options.lint_trees = true;
  const std::string xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "  <BehaviorTree ID=\"Main\">\n"
      "    <Sequence>\n"
      "      <go from=\"hall\" to=\"kitchen\"/>\n"
      "    </Sequence>\n"
      "  </BehaviorTree>\n"
      "</root>\n";
  const check::CheckResult r =
      check::run_check(task, {}, check::Candidate::tree_text(xml, "inline.xml"), options);
  ASSERT_TRUE(r.simulated());
  EXPECT_EQ(r.answer, AnswerKind::tree_xml);
  EXPECT_EQ(r.sources.count("inline.xml"), 1u);
  for (const Diagnostic& d : r.findings)
    EXPECT_EQ(d.begin.file, "inline.xml") << d.rule_id;
}

TEST(CheckFacade, CodeThatBreaksTheRulesIsNotSimulated) {
  const domain::DomainAndTask task = kitchen();
  const std::string code =
      "def main():\n"
      "    if door_open():\n"
      "        return True\n"
      "    elif go(\"hall\", \"kitchen\"):\n"
      "        return True\n"
      "    else:\n"
      "        return False\n";
  const check::CheckResult r = check::run_check(
      task, {}, check::Candidate::code({{"plan.py", code}}, AnswerKind::python_code));
  EXPECT_FALSE(r.simulated());
  ASSERT_FALSE(r.findings.empty());
  bool elif_found = false;
  for (const Diagnostic& d : r.findings)
    if (d.rule_id == "CB010") {
      elif_found = true;
      EXPECT_EQ(d.begin.file, "plan.py");
      EXPECT_EQ(d.begin.line, 4);
    }
  EXPECT_TRUE(elif_found);

  const std::string json = check::render(r, check::OutputFormat::json, {});
  const nlohmann::json parsed = nlohmann::json::parse(json);
  EXPECT_EQ(parsed["simulated"], false);
  EXPECT_FALSE(parsed["findings"].empty());
  const std::string feedback = check::render(r, check::OutputFormat::feedback, {});
  EXPECT_NE(feedback.find("Your code has"), std::string::npos) << feedback;
  EXPECT_NE(feedback.find(std::string("Answer format: ") +
                          std::string(answer_format(AnswerKind::python_code).format)),
            std::string::npos)
      << feedback;
}

TEST(CheckFacade, ConvertedCodeIsSimulated) {
  const domain::DomainAndTask task = kitchen();
  const std::string code =
      "def main():\n"
      "    if go(\"hall\", \"kitchen\"):\n"
      "        return True\n"
      "    else:\n"
      "        return False\n";
  const check::CheckResult r = check::run_check(
      task, {}, check::Candidate::code({{"plan.py", code}}, AnswerKind::python_code));
  ASSERT_TRUE(r.simulated()) << (r.findings.empty() ? "" : r.findings.front().message);
  EXPECT_EQ(r.simulation->result.verdict, sim::Verdict::bad_logic);
  const std::string feedback = check::render(r, check::OutputFormat::feedback, {});
  EXPECT_NE(
      feedback.find("then " + std::string(answer_format(AnswerKind::python_code).format) + ".\n"),
      std::string::npos)
      << feedback;
}

TEST(AnswerFormat, KindOfAFile) {
  EXPECT_EQ(answer_kind_of_file("a/tree.XML"), AnswerKind::tree_xml);
  EXPECT_EQ(answer_kind_of_file("plan.py"), AnswerKind::python_code);
  EXPECT_EQ(answer_kind_of_file("answer.json"), AnswerKind::json_code);
  EXPECT_EQ(answer_kind_of_file("dir.xml/answer"), AnswerKind::json_code);
}

}  // namespace
}  // namespace btcheck
