// `btcheck plan`: the IPC and JSON outputs, exit codes (0 solved, 1 unsolvable or a limit, 2
// unusable input), and `--validate` with one fixture per kind of failure, messages exact with
// file:line:col.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_test_support.hpp"

namespace btcheck::testing {
namespace {

const std::string kIpc = "fixtures/pddl/ipc/";
const std::string kPlans = "fixtures/plan/";

CliRun plan(const std::string& domain, const std::string& task,
            const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"plan", "--domain", kIpc + domain, "--task", kIpc + task};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

CliRun validate_blocks(const std::string& plan_file) {
  return plan("blocksworld-domain.pddl", "blocksworld-4-0.pddl",
              {"--validate", kPlans + plan_file});
}

TEST(CliPlan, PrintsTheIpcPlanThenItsCost) {
  const CliRun run = plan("blocksworld-domain.pddl", "blocksworld-4-0.pddl", {"--optimal"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out,
            "(pick-up B)\n(stack B A)\n(pick-up C)\n(stack C B)\n(pick-up D)\n(stack D C)\n"
            "; cost 6\n");
  EXPECT_EQ(run.err, "");
}

TEST(CliPlan, JsonOutput) {
  const CliRun run = plan("gripper-domain.pddl", "gripper-4.pddl", {"--optimal", "-f", "json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"status\": \"solved\""), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"cost\": 11"), std::string::npos);
  EXPECT_NE(run.out.find("\"algorithm\": \"A* (LM-cut)\""), std::string::npos);
}

TEST(CliPlan, UnsolvableExitsOneAndNamesTheGoalAtoms) {
  const CliRun run = plan("blocksworld-domain.pddl", "blocksworld-unsolvable.pddl");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "; unsolvable: the goal atoms (on A B), (on B A) are unreachable: no sequence of "
            "actions makes them true, even ignoring every delete (relaxed reachability)\n");
}

TEST(CliPlan, ALimitExitsOneAndSaysWhich) {
  const CliRun run =
      plan("logistics-domain.pddl", "logistics-4-0.pddl", {"--optimal", "--max-states", "40"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out.rfind("; no plan: the state limit of 40 was reached after expanding ", 0), 0u)
      << run.out;
}

TEST(CliPlan, UnusableInputExitsTwo) {
  const CliRun run = run_cli({"plan", "--domain", "fixtures/json/kitchen.domain.json", "--task",
                              "fixtures/json/fetch_cup.task.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("fixtures/json/fetch_cup.task.json:10:16: error: the planner needs a "
                          "known initial state, but (door-open) is unknown\n",
                          0),
            0u)
      << run.err;
}

TEST(CliPlanValidate, ValidIpcPlanAndFfOutput) {
  const CliRun ipc = validate_blocks("blocks-4-0.plan");
  EXPECT_EQ(ipc.exit_code, 0) << ipc.err;
  EXPECT_EQ(ipc.out,
            "fixtures/plan/blocks-4-0.plan: valid plan: 6 steps, cost 6; the goal holds after "
            "the last step\n");
  const CliRun ff = validate_blocks("blocks-4-0.ff.txt");
  EXPECT_EQ(ff.exit_code, 0) << ff.err;
  EXPECT_EQ(ff.out,
            "fixtures/plan/blocks-4-0.ff.txt: valid plan: 6 steps, cost 6; the goal holds after "
            "the last step\n");
}

TEST(CliPlanValidate, FirstFailingPreconditionWithTheLiteralAndItsAchievers) {
  const CliRun run = validate_blocks("blocks-precondition-fails.plan");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "fixtures/plan/blocks-precondition-fails.plan:3:1: error: step 3 `(stack C B)`: the "
            "precondition `(holding C)` does not hold "
            "(fixtures/pddl/ipc/blocksworld-domain.pddl:22:24)\n"
            "  help: `(holding C)` is added by (pick-up C), (unstack C D), (unstack C B), "
            "(unstack C A), (unstack C C); (pick-up C) is applicable there: insert it before "
            "step 3\n");
}

TEST(CliPlanValidate, GoalNotReached) {
  const CliRun run = validate_blocks("blocks-goal-not-reached.plan");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "fixtures/pddl/ipc/blocksworld-4-0.pddl:7:13: error: the goal `(on D C)` does not "
            "hold after step 4, the plan's last\n"
            "  help: `(on D C)` is added by (stack D C); none is applicable there, so more steps "
            "must come before the end of the plan\n");
}

TEST(CliPlanValidate, UnknownActionWrongArityUnknownObject) {
  EXPECT_EQ(validate_blocks("blocks-unknown-action.plan").out,
            "fixtures/plan/blocks-unknown-action.plan:2:1: error: step 2 `(stak b a)`: unknown "
            "action `stak`; did you mean `stack`?\n");
  EXPECT_EQ(validate_blocks("blocks-wrong-arity.plan").out,
            "fixtures/plan/blocks-wrong-arity.plan:2:4: error: step 2 `(stack b)`: `stack` takes "
            "2 arguments, but 1 is given\n");
  const CliRun object = validate_blocks("blocks-unknown-object.plan");
  EXPECT_EQ(object.exit_code, 1);
  EXPECT_EQ(object.out.rfind("fixtures/plan/blocks-unknown-object.plan:2:10: error: step 2 "
                             "`(stack b e)`: unknown object `e`",
                             0),
            0u)
      << object.out;
}

TEST(CliPlanValidate, WrongTypeAndEitherTypes) {
  const std::vector<std::string> zeno = {"--domain", kIpc + "zenotravel-domain.pddl", "--task",
                                         kIpc + "zenotravel-2.pddl"};
  std::vector<std::string> args = {"plan", "--validate", kPlans + "zenotravel-wrong-type.plan"};
  args.insert(args.end(), zeno.begin(), zeno.end());
  EXPECT_EQ(run_cli(args).out,
            "fixtures/plan/zenotravel-wrong-type.plan:1:8: error: step 1 `(board City1 Plane1 "
            "City0)`: argument 1 of `board` must be of type `person`, but `City1` is of type "
            "`city`\n");
  args[2] = kPlans + "zenotravel-either.plan";
  EXPECT_EQ(run_cli(args).out,
            "fixtures/plan/zenotravel-either.plan:1:1: error: step 1 `(check-in City0 City0)`: "
            "the precondition `(either-person-aircraft City0)` does not hold "
            "(fixtures/pddl/ipc/zenotravel-domain.pddl:33:18)\n"
            "  help: `either-person-aircraft` never changes: true for the objects of the type "
            "(either person aircraft)\n");
}

TEST(CliPlanValidate, JsonAndAGivenInitialState) {
  // fetch_cup's initial state is uncertain: --initial-state names the one to replay from.
  const std::string plan_file =
      (fs::temp_directory_path() / ("btcheck_plan_json_" + std::to_string(::getpid()) + ".plan"))
          .string();
  std::ofstream(plan_file) << "(pick cup shelf)\n";
  const std::vector<std::string> common = {"plan",
                                           "--domain",
                                           "fixtures/json/kitchen.domain.json",
                                           "--task",
                                           "fixtures/json/fetch_cup.task.json",
                                           "--validate",
                                           plan_file,
                                           "--format",
                                           "json",
                                           "--initial-state"};
  std::vector<std::string> good = common;
  good.push_back("(at cup shelf) (hand-empty)");
  const CliRun valid = run_cli(good);
  EXPECT_EQ(valid.exit_code, 0) << valid.out << valid.err;
  EXPECT_NE(valid.out.find("\"valid\": true"), std::string::npos) << valid.out;
  std::vector<std::string> bad = common;
  bad.push_back("(at cup table) (hand-empty)");
  const CliRun invalid = run_cli(bad);
  EXPECT_EQ(invalid.exit_code, 1);
  EXPECT_NE(invalid.out.find("\"message\": \"step 1 `(pick cup shelf)`: the precondition "
                             "`(at cup shelf)` does not hold"),
            std::string::npos)
      << invalid.out;
  fs::remove(plan_file);
}

TEST(CliPlanValidate, TextThatIsNoPlanIsUnusable) {
  const CliRun run = validate_blocks("blocks-not-a-plan.plan");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "fixtures/plan/blocks-not-a-plan.plan:2:1: error: expected a plan step such as "
            "`(pick cube a)`, found `stack b a`\n");
}

TEST(CliPlanValidate, ThePlannersOwnOutputValidates) {
  for (const char* search : {"--optimal", "--max-seconds=10"}) {
    const CliRun planned = plan("logistics-domain.pddl", "logistics-4-0.pddl", {search});
    ASSERT_EQ(planned.exit_code, 0) << planned.err;
    const fs::path file =
        fs::temp_directory_path() / ("btcheck_plan_" + std::to_string(::getpid()) + ".plan");
    std::ofstream(file) << planned.out;
    const CliRun checked =
        plan("logistics-domain.pddl", "logistics-4-0.pddl", {"--validate", file.string()});
    EXPECT_EQ(checked.exit_code, 0) << checked.out;
    fs::remove(file);
  }
}

}  // namespace
}  // namespace btcheck::testing
