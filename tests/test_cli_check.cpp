// `btcheck check`: one JSON document per answer, whatever the stage it stopped at, and exit
// codes that tell the stages apart (0 good, 1 simulated but not good, 2 unusable, 3 errors).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace btcheck {
namespace {

using testing::CliRun;
using testing::run_cli;

const std::string kServeDomain = "fixtures/codebt/serve/domain.json";
const std::string kServeTask = "fixtures/codebt/serve/task.json";

nlohmann::json checked(const std::string& answer, const std::string& domain,
                       const std::string& task, int expected_exit) {
  const CliRun run = run_cli({"check", answer, "--domain", domain, "--task", task});
  EXPECT_EQ(run.exit_code, expected_exit) << answer << "\n" << run.err;
  EXPECT_EQ(run.err, "") << answer;
  return nlohmann::json::parse(run.out);
}

TEST(CliCheck, AGoodAnswerIsSimulated) {
  const nlohmann::json out = checked("fixtures/codebt/serve/serve.py", kServeDomain, kServeTask, 0);
  EXPECT_EQ(out["stage"], "simulate");
  EXPECT_EQ(out["verdict"], "good");
  EXPECT_EQ(out["simulation"]["verdict"], "good");
  EXPECT_TRUE(out["findings"].is_array());
  EXPECT_TRUE(out["feedback"].is_string());
}

TEST(CliCheck, ABadLogicAnswerHasItsCounterexampleAndFeedback) {
  const nlohmann::json out =
      checked("fixtures/codebt/sessions/wrong_place.py", kServeDomain, kServeTask, 1);
  EXPECT_EQ(out["stage"], "simulate");
  EXPECT_EQ(out["verdict"], "bad_logic");
  ASSERT_EQ(out["simulation"]["counterexamples"].size(), 1u);
  const std::string feedback = out["feedback"];
  EXPECT_NE(feedback.find("1. bad_logic, line 4: `grasp(\"cup\")`"), std::string::npos) << feedback;
}

TEST(CliCheck, RuleErrorsStopBeforeTheSimulation) {
  const nlohmann::json out =
      checked("fixtures/codebt/rules/CB010_elif.py", kServeDomain, kServeTask, 3);
  EXPECT_EQ(out["stage"], "rules");
  EXPECT_EQ(out["verdict"], "lint_error");
  EXPECT_TRUE(out["simulation"].is_null());
  EXPECT_EQ(out["findings"][0]["code"], "CB010");
  const std::string feedback = out["feedback"];
  EXPECT_EQ(feedback.rfind("Your code has ", 0), 0u) << feedback;
}

TEST(CliCheck, SyntaxAndFormatStages) {
  const std::string domain = "fixtures/codebt/api/house.domain.json";
  const std::string task = "fixtures/codebt/api/house.task.json";
  EXPECT_EQ(checked("fixtures/codebt/rules/CB001_syntax.py", domain, task, 3)["stage"], "syntax");
  // Not valid JSON: the answer's format, before any Python.
  EXPECT_EQ(checked("fixtures/codebt/responses/syntax_error.json", domain, task, 3)["stage"],
            "format");
  EXPECT_EQ(checked("fixtures/codebt/responses/missing_code.json", domain, task, 3)["stage"],
            "format");
}

TEST(CliCheck, AMalformedTreeIsAFormatFindingNotUnusableInput) {
  const nlohmann::json out =
      checked("fixtures/verify/BT001_bad.xml", "fixtures/sim/kitchen/domain.pddl",
              "fixtures/sim/kitchen/task.pddl", 3);
  EXPECT_EQ(out["stage"], "format");
  EXPECT_EQ(out["findings"][0]["code"], "BT001");
}

TEST(CliCheck, AMissingDomainIsUnusable) {
  const CliRun run = run_cli(
      {"check", "fixtures/codebt/serve/serve.py", "--domain", "nope.json", "--task", kServeTask});
  EXPECT_EQ(run.exit_code, 2);
}

// Phase 2 is held to phase 1's selection: a call outside it is an error at the call, in code
// coordinates, and selected APIs left unused are warnings at their names in phase 1's file.
TEST(CliCheck, CodeMayCallOnlyTheSelectedApis) {
  const CliRun run =
      run_cli({"check", "fixtures/codebt/selection/calls_unselected.json", "--domain", kServeDomain,
               "--task", kServeTask, "--selection", "fixtures/codebt/selection/phase1.json"});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["stage"], "rules");
  ASSERT_EQ(out["findings"].size(), 3u);
  const nlohmann::json& call = out["findings"][0];
  EXPECT_EQ(call["code"], "CB025");
  EXPECT_EQ(call["message"], "`hand_over` is not among the APIs selected for this subtask");
  EXPECT_EQ(call["help"],
            "use the selected actions (`go_to`, `grasp`), or select `hand_over` "
            "in phase 1");
  EXPECT_EQ(call["code_row"], 4);
  EXPECT_EQ(call["code_column"], 12);
  for (int i : {1, 2})
    EXPECT_EQ(out["findings"][i]["code"], "CB026");
  EXPECT_EQ(out["findings"][1]["filename"], "fixtures/codebt/selection/phase1.json");
  EXPECT_EQ(out["findings"][1]["location"]["row"], 1);
  EXPECT_EQ(out["findings"][2]["message"],
            "`grasp` was selected for this subtask but the code never calls it");
  EXPECT_EQ(out["findings"][2]["location"]["row"], 2);
  const std::string feedback = out["feedback"];
  EXPECT_NE(feedback.find("   at: \"actions\": [\"go_to\", \"grasp\"]}"), std::string::npos)
      << feedback;
}

// Without --selection, a code answer that carries its own selection is held to it; an unused
// API is only a warning, so the answer is still simulated and the warning joins the feedback.
TEST(CliCheck, AnAnswersOwnSelectionApplies) {
  const nlohmann::json out =
      checked("fixtures/codebt/selection/own_selection.json", kServeDomain, kServeTask, 1);
  EXPECT_EQ(out["stage"], "simulate");
  ASSERT_EQ(out["findings"].size(), 1u);
  EXPECT_EQ(out["findings"][0]["code"], "CB026");
  EXPECT_EQ(out["findings"][0]["message"],
            "`is_at` was selected for this subtask but the code never calls it");
  const std::string feedback = out["feedback"];
  EXPECT_NE(feedback.find("`is_at` was selected"), std::string::npos) << feedback;
}

TEST(CliCheck, FunctionMustNameADefinedFunction) {
  const nlohmann::json out =
      checked("fixtures/codebt/selection/wrong_function.json", kServeDomain, kServeTask, 3);
  EXPECT_EQ(out["stage"], "format");
  ASSERT_EQ(out["findings"].size(), 1u);
  EXPECT_EQ(out["findings"][0]["code"], "CB109");
  EXPECT_EQ(out["findings"][0]["message"],
            "`function` is `fetch_cups`, but the code defines no such function; did you mean "
            "`fetch_cup`?");
  EXPECT_EQ(out["findings"][0]["location"]["column"], 15);
}

// Phase 1's answer is checked against the task: its actions must be able to reach the goal.
TEST(CliCheck, ASelectionAnswerIsPlannedAgainstTheTask) {
  const nlohmann::json lacking =
      checked("fixtures/codebt/selection/phase1.json", kServeDomain, kServeTask, 3);
  EXPECT_EQ(lacking["stage"], "selection");
  EXPECT_EQ(lacking["verdict"], "lint_error");
  ASSERT_EQ(lacking["findings"].size(), 1u);
  EXPECT_EQ(lacking["findings"][0]["code"], "CB110");
  EXPECT_EQ(lacking["findings"][0]["message"],
            "with only the selected actions the task's goal cannot be reached; a plan also needs "
            "`hand_over`");
  EXPECT_EQ(lacking["findings"][0]["location"]["row"], 2);
  const std::string feedback = lacking["feedback"];
  EXPECT_EQ(feedback.rfind("Your selection has 1 problem (1 error):\n", 0), 0u) << feedback;
  EXPECT_NE(feedback.find("Answer format: answer with one JSON object only: {\"conditions\""),
            std::string::npos)
      << feedback;

  const nlohmann::json complete =
      checked("fixtures/codebt/selection/phase1_complete.json", kServeDomain, kServeTask, 0);
  EXPECT_EQ(complete["stage"], "selection");
  EXPECT_EQ(complete["verdict"], "selected");
  EXPECT_TRUE(complete["findings"].empty());
  EXPECT_TRUE(complete["simulation"].is_null());
}

// Phase 1's answer was accepted before: one that breaks its format is unusable input.
TEST(CliCheck, ABrokenSelectionFileIsUnusable) {
  const CliRun run = run_cli({"check", "fixtures/codebt/selection/own_selection.json", "--domain",
                              kServeDomain, "--task", kServeTask, "--selection",
                              "fixtures/codebt/responses/selection_errors.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("fixtures/codebt/responses/selection_errors.json:2:18: error: the API "
                          "selection",
                          0),
            0u)
      << run.err;
}

// Every answer fixture gives one JSON document with a stage, whatever it holds.
TEST(CliCheck, EveryCodeFixtureGivesOneJsonDocument) {
  const std::string domain = "fixtures/codebt/api/house.domain.json";
  const std::string task = "fixtures/codebt/api/house.task.json";
  int checked_files = 0;
  // Every answer under fixtures/codebt: code, responses, selections (its domain, task, session
  // and API fixture files are not answers).
  const std::filesystem::path root = std::filesystem::path(BTCHECK_SOURCE_DIR) / "fixtures/codebt";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string file = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".py" && ext != ".json")) continue;
    if (file.find("domain") != std::string::npos || file.find("task") != std::string::npos ||
        file.find("session") != std::string::npos || file == "only_go_to.json")
      continue;
    const std::string name =
        "fixtures/codebt/" + std::filesystem::relative(entry.path(), root).generic_string();
    const CliRun run = run_cli({"check", name, "--domain", domain, "--task", task});
    SCOPED_TRACE(name);
    if (run.exit_code == 2) continue;  // a fixture naming APIs of another domain
    const nlohmann::json out = nlohmann::json::parse(run.out);
    EXPECT_TRUE(out["stage"].is_string());
    EXPECT_TRUE(out["feedback"].is_string());
    EXPECT_EQ(out["verdict"] == "lint_error", run.exit_code == 3);
    EXPECT_EQ(out["verdict"] == "selected", out["stage"] == "selection" && run.exit_code == 0);
    ++checked_files;
  }
  EXPECT_GT(checked_files, 40);
}

}  // namespace
}  // namespace btcheck
