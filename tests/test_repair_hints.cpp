// Repair hints (issue 10, item 8): a bad_logic counterexample whose failing node is an action
// with an unmet precondition gets the planner's shortest sequence of domain actions that makes
// the precondition hold from the state where it failed, in simulate's text, JSON and feedback.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/check/check.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/plan/repair.hpp"
#include "cli_test_support.hpp"

namespace btcheck {
namespace {

const std::string kActivities = std::string(BTCHECK_SOURCE_DIR) + "/domains/household/activities/";
const std::string kHousehold = std::string(BTCHECK_SOURCE_DIR) + "/domains/household/domain.json";

struct Checked {
  domain::DomainAndTask task;
  check::CheckResult result;
};

Checked check_mutant(const std::string& activity, const std::string& tree,
                     const check::CheckOptions& options = {}) {
  Checked out{domain::load_domain_and_task(kHousehold, kActivities + activity + "/task.json"), {}};
  out.result = check::run_check(
      out.task, {}, check::Candidate::tree_file(kActivities + activity + "/" + tree), options);
  return out;
}

const sim::Counterexample& bad_logic(const check::CheckResult& r) {
  EXPECT_TRUE(r.simulated());
  EXPECT_EQ(r.simulation->result.counterexamples.at(0).verdict, sim::Verdict::bad_logic);
  return r.simulation->result.counterexamples.at(0);
}

TEST(RepairHints, OneStepInTextJsonAndFeedback) {
  const Checked c = check_mutant("bringing_in_mail", "bad_logic_close_before_grasp.xml");
  EXPECT_EQ(bad_logic(c.result).repair, std::vector<std::string>{"open(mailbox.n.01_1)"});
  const std::string text = check::render(c.result, check::OutputFormat::text, {});
  EXPECT_NE(text.find("\n  hint: run `open(mailbox.n.01_1)` before `grasp(mail.n.04_1)`: the "
                      "shortest sequence of domain actions that makes its precondition hold "
                      "from the state where it failed\n"),
            std::string::npos)
      << text;
  const auto json = nlohmann::json::parse(check::render(c.result, check::OutputFormat::json, {}));
  EXPECT_EQ(json["counterexamples"][0]["repair"],
            nlohmann::json::parse(R"j({"run": ["open(mailbox.n.01_1)"],
                                      "before": "grasp(mail.n.04_1)",
                                      "hint": "run `open(mailbox.n.01_1)` before `grasp(mail.n.04_1)`"})j"));
  const std::string feedback = check::render(c.result, check::OutputFormat::feedback, {});
  EXPECT_NE(feedback.find("   initial state: (open mailbox.n.01_1)=false\n"
                          "   Hint: run `open(mailbox.n.01_1)` before `grasp(mail.n.04_1)`: that "
                          "makes its precondition hold there.\n"),
            std::string::npos)
      << feedback;
}

TEST(RepairHints, SeveralStepsFromTheStateWhereItFailed) {
  // The hot dog is in the pan, the pan still in the sink: the robot must fetch the pan to the
  // oven (it is near the oven when cook fails, so the first step goes back to the pan).
  const Checked c = check_mutant("cook_hot_dogs", "partial_pan_left_in_sink.xml");
  EXPECT_EQ(bad_logic(c.result).repair,
            (std::vector<std::string>{"navigate_to(frying_pan.n.01_1)", "grasp(frying_pan.n.01_1)",
                                      "navigate_to(oven.n.01_1)",
                                      "place_on_top(frying_pan.n.01_1, oven.n.01_1)"}));
  const Checked wine = check_mutant("pour_a_glass_of_wine", "bad_logic_fill_before_grasp.xml");
  EXPECT_EQ(
      bad_logic(wine.result).repair,
      (std::vector<std::string>{"navigate_to(countertop.n.01_1)", "grasp(wineglass.n.01_1)"}));
  const std::string text = check::render(wine.result, check::OutputFormat::text, {});
  EXPECT_NE(text.find("  hint: run `navigate_to(countertop.n.01_1)`, `grasp(wineglass.n.01_1)` "
                      "before `fill(wineglass.n.01_1, wine_bottle.n.01_1)`: "),
            std::string::npos)
      << text;
}

TEST(RepairHints, NoHintWhenTheActionWouldChangeNothing) {
  // open(mailbox) on an open mailbox: the fix is a guard, not `close` first.
  const Checked c = check_mutant("bringing_in_mail", "partial_no_open_guard.xml");
  EXPECT_TRUE(bad_logic(c.result).repair.empty());
  const auto json = nlohmann::json::parse(check::render(c.result, check::OutputFormat::json, {}));
  EXPECT_TRUE(json["counterexamples"][0]["repair"].is_null());
  EXPECT_EQ(check::render(c.result, check::OutputFormat::text, {}).find("hint:"),
            std::string::npos);
}

TEST(RepairHints, NoHintWhenNothingCanMakeThePreconditionHold) {
  // A dustpan is no cleaning tool: `clean`'s precondition is false whatever the robot does.
  const Checked c = check_mutant("sweeping_floors", "bad_logic_sweeps_with_dustpan.xml");
  EXPECT_NE(bad_logic(c.result).reason.find("precondition does not hold: `(or)` is false"),
            std::string::npos);
  EXPECT_TRUE(bad_logic(c.result).repair.empty());
}

TEST(RepairHints, BoundedAndOptional) {
  check::CheckOptions tight;
  tight.repair.max_states = 2;  // the two-step hint needs more states than that
  EXPECT_TRUE(
      bad_logic(
          check_mutant("pour_a_glass_of_wine", "bad_logic_fill_before_grasp.xml", tight).result)
          .repair.empty());
  check::CheckOptions off;
  off.repair_hints = false;
  EXPECT_TRUE(
      bad_logic(check_mutant("bringing_in_mail", "bad_logic_close_before_grasp.xml", off).result)
          .repair.empty());
}

TEST(RepairHints, SimulateNoHintsLeavesThemOut) {
  const std::string a = "domains/household/activities/bringing_in_mail/";
  const std::vector<std::string> args{"simulate",     a + "bad_logic_close_before_grasp.xml",
                                      "--domain",     "domains/household/domain.json",
                                      "--task",       a + "task.json",
                                      "--no-coverage"};
  const auto with = testing::run_cli(args);
  EXPECT_EQ(with.exit_code, 1);
  EXPECT_NE(with.out.find("\n  hint: run `open(mailbox.n.01_1)` before `grasp(mail.n.04_1)`: "),
            std::string::npos)
      << with.out;
  auto without_args = args;
  without_args.push_back("--no-hints");
  const auto without = testing::run_cli(without_args);
  EXPECT_EQ(without.exit_code, 1);
  EXPECT_EQ(without.out.find("hint:"), std::string::npos) << without.out;
  EXPECT_NE(without.out.find("reason: `grasp(mail.n.04_1)`"), std::string::npos) << without.out;
}

TEST(RepairHints, PlanPreconditionGivesNothingWhenItAlreadyHolds) {
  const auto task =
      domain::load_domain_and_task(kHousehold, kActivities + "bringing_in_mail/task.json");
  int open = -1;
  for (std::size_t i = 0; i < task.domain.actions.size(); ++i)
    if (task.domain.actions[i].name == "open") open = static_cast<int>(i);
  ASSERT_GE(open, 0);
  // open(mailbox) needs the robot near the closed mailbox.
  const std::vector<domain::GroundAtom> far{{"inside", {"mail.n.04_1", "mailbox.n.01_1"}, {}}};
  const auto steps = plan::plan_precondition(task.domain, task.task, open, {"mailbox.n.01_1"}, far);
  ASSERT_TRUE(steps.has_value());
  ASSERT_EQ(steps->size(), 1u);
  EXPECT_EQ(plan::call_label(task.domain, steps->front()), "navigate_to(mailbox.n.01_1)");
  const std::vector<domain::GroundAtom> near{{"near", {"mailbox.n.01_1"}, {}}};
  EXPECT_FALSE(
      plan::plan_precondition(task.domain, task.task, open, {"mailbox.n.01_1"}, near).has_value());
}

}  // namespace
}  // namespace btcheck
