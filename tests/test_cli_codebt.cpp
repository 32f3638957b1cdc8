// `btcheck lint` / `simulate` / `convert` on Code-BT code: exit codes (0 clean, 1 findings,
// 2 unusable input), exact text and JSON output, multi-round context, responses.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace {

using btcheck::testing::CliRun;
using btcheck::testing::run_cli;
using btcheck::testing::slurp;

const std::string kDomain = "fixtures/codebt/serve/domain.json";
const std::string kTask = "fixtures/codebt/serve/task.json";
const std::string kSessions = "fixtures/codebt/sessions/";

TEST(CliCodeBt, CleanCodeExitsZero) {
  const CliRun run = run_cli({"lint", "fixtures/codebt/serve/serve.py", "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "0 errors, 0 warnings\n");
}

TEST(CliCodeBt, FindingsExitOneWithExactText) {
  const CliRun run =
      run_cli({"lint", "fixtures/codebt/rules/CB013_unknown_call.py", "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "fixtures/codebt/rules/CB013_unknown_call.py:4:8: error[CB013]: `goto` is neither an "
            "API of the library nor a function defined before; did you mean `go_to`?\n"
            "    if goto(\"table\"):\n"
            "       ^~~~\n"
            "  help: call `go_to`\n"
            "fixtures/codebt/rules/CB013_unknown_call.py:5:12: error[CB013]: `robot.grasp` is not "
            "a function of the library\n"
            "        if robot.grasp(\"cup\"):\n"
            "           ^~~~~~~~~~~\n"
            "  help: call the API as `grasp(...)`\n"
            "2 errors, 0 warnings\n");
}

TEST(CliCodeBt, SyntaxErrorIsAFindingNotUnusableInput) {
  const CliRun run = run_cli(
      {"lint", "fixtures/codebt/rules/CB001_syntax.py", "--domain", kDomain, "--format", "json"});
  EXPECT_EQ(run.exit_code, 1);
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["code"], "CB001");
  EXPECT_EQ(json[0]["message"], "expected ':'");
  EXPECT_EQ(json[0]["location"]["row"], 4);
  EXPECT_EQ(json[0]["location"]["column"], 20);
}

TEST(CliCodeBt, JsonFindingsCarryFixes) {
  const CliRun run = run_cli({"lint", "fixtures/codebt/rules/CB009_missing_else_at_end.py",
                              "--domain", kDomain, "--format", "json"});
  EXPECT_EQ(run.exit_code, 1);
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["code"], "CB009");
  EXPECT_EQ(json[0]["fix"]["message"], "add `else: return False`");
  EXPECT_EQ(json[0]["fix"]["edits"][0]["content"], "\n    else:\n        return False");
  EXPECT_EQ(json[0]["fix"]["edits"][0]["location"]["row"], 5);
  EXPECT_EQ(json[0]["fix"]["edits"][0]["location"]["column"], 20);
}

TEST(CliCodeBt, FailOnWarning) {
  const std::vector<std::string> args{"lint", "fixtures/codebt/rules/CB022_docstring.py",
                                      "--domain", kDomain};
  EXPECT_EQ(run_cli(args).exit_code, 0);
  std::vector<std::string> strict = args;
  strict.insert(strict.end(), {"--fail-on", "warning"});
  EXPECT_EQ(run_cli(strict).exit_code, 1);
}

TEST(CliCodeBt, UnusableInputExitsTwo) {
  CliRun missing = run_cli({"lint", "fixtures/codebt/nope.py", "--domain", kDomain});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err,
            "fixtures/codebt/nope.py: error: cannot open `fixtures/codebt/nope.py`: "
            "no such file\n");
  CliRun no_domain = run_cli({"lint", "fixtures/codebt/serve/serve.py"});
  EXPECT_EQ(no_domain.exit_code, 2);
  EXPECT_EQ(no_domain.err,
            "fixtures/codebt/serve/serve.py: error: Code-BT code is checked against an API "
            "library: give --domain\n  help: e.g. --domain domain.json (a PDDL domain works "
            "too)\n");
  CliRun bad_main =
      run_cli({"lint", "fixtures/codebt/serve/serve.py", "--domain", kDomain, "--main", "serve"});
  EXPECT_EQ(bad_main.exit_code, 2);
  EXPECT_EQ(bad_main.err,
            "--main: error: no function `serve` in the program; did you mean `serve_cup`?\n");
}

TEST(CliCodeBt, EarlierRoundsAreContext) {
  // Round 2 calls fetch_cup from round 1: clean with the context, CB013 without it.
  const std::string round2 = kSessions + "serve/round2.py";
  CliRun alone = run_cli({"lint", round2, "--domain", kDomain});
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_NE(alone.out.find("error[CB013]: `fetch_cup` is neither an API"), std::string::npos)
      << alone.out;
  CliRun with_context =
      run_cli({"lint", round2, "--domain", kDomain, "--context", kSessions + "serve/round1.py"});
  EXPECT_EQ(with_context.exit_code, 0) << with_context.out;
  CliRun with_session = run_cli({"lint", round2, "--session", kSessions + "serve/session.json"});
  EXPECT_EQ(with_session.exit_code, 0) << with_session.out << with_session.err;
  EXPECT_EQ(with_session.out, with_context.out);
}

TEST(CliCodeBt, BrokenEarlierRoundIsUnusableInput) {
  CliRun run = run_cli({"lint", kSessions + "serve/round2.py", "--domain", kDomain, "--context",
                        "fixtures/codebt/rules/CB001_syntax.py"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "fixtures/codebt/rules/CB001_syntax.py:4:20: error: earlier round "
            "`fixtures/codebt/rules/CB001_syntax.py` cannot be used: expected ':'\n"
            "  help: context files are rounds accepted before; fix or drop this one\n");
}

TEST(CliCodeBt, RuleFindingsInAResponsePointIntoTheJson) {
  CliRun run = run_cli(
      {"lint", kSessions + "serve/round2_response.json", "--domain", kDomain, "--format", "json"});
  EXPECT_EQ(run.exit_code, 1);
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json.size(), 1u);
  EXPECT_EQ(json[0]["code"], "CB013");
  EXPECT_EQ(json[0]["filename"], kSessions + "serve/round2_response.json");
  // `fetch_cup()` is on the code's line 3, inside the JSON string on the file's line 2.
  EXPECT_EQ(json[0]["location"]["row"], 2);
  EXPECT_EQ(json[0]["location"]["column"], 82);
}

TEST(CliCodeBt, SimulateCodeNamesCodeLines) {
  CliRun good = run_cli({"simulate", "fixtures/codebt/serve/serve.py", "--domain", kDomain,
                         "--task", kTask, "--no-coverage"});
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_EQ(good.out,
            "fixtures/codebt/serve/serve.py: good in its one initial state\n"
            "  good 1 · bad_logic 0 · unreachable 0 · stuck 0\n");
  CliRun bad = run_cli({"simulate", kSessions + "wrong_place.py", "--domain", kDomain, "--task",
                        kTask, "--format", "feedback"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(
      bad.out,
      "The simulation of fixtures/codebt/sessions/wrong_place.py found problems: bad_logic "
      "in 1 of 1 initial state (good 0 · bad_logic 1 · unreachable 0 · stuck 0).\n"
      "1. bad_logic, line 4: `grasp(\"cup\")` at fixtures/codebt/sessions/wrong_place.py:4:12 "
      "failed: precondition does not hold: `(on cup guest)` is false and `(robot-at "
      "table)` is false (`go_to` can make it true) and `(robot-at kitchen)` is false "
      "(`go_to` can make it true)\n"
      "   Hint: run `go_to(\"table\")` before `grasp(\"cup\")`: that makes its precondition "
      "hold there.\n"
      "Never reached in any initial state: line 5 `hand_over(\"cup\")`.\n"
      "Fix each problem so that the goal holds in every initial state, then reply with "
      "the corrected code only: Python functions written with nested if / if not ... else, "
      "calling only the given APIs and functions defined before, each path ending in "
      "return True or return False.\n");
}

TEST(CliCodeBt, SimulateRefusesCodeThatBreaksRules) {
  CliRun run = run_cli(
      {"simulate", "fixtures/codebt/rules/CB010_elif.py", "--domain", kDomain, "--task", kTask});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("error[CB010]: `elif` is not allowed"), std::string::npos) << run.out;
  EXPECT_EQ(run.err, "btcheck: error: not simulated: the code has errors (see above)\n");
}

// A loop that asked for JSON gets JSON also when the code was not simulated.
TEST(CliCodeBt, SimulateAsJsonStaysJsonWhenTheCodeBreaksRules) {
  CliRun run = run_cli({"simulate", "fixtures/codebt/rules/CB010_elif.py", "--domain", kDomain,
                        "--task", kTask, "--format", "json"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "");
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["simulated"], false);
  ASSERT_TRUE(out["findings"].is_array());
  ASSERT_FALSE(out["findings"].empty());
  EXPECT_EQ(out["findings"][0]["code"], "CB010");
  EXPECT_EQ(out["findings"][0]["filename"], "fixtures/codebt/rules/CB010_elif.py");
}

}  // namespace

namespace {

TEST(CliCodeBt, ConvertCodeToTreeAndBack) {
  CliRun xml = run_cli({"convert", "fixtures/codebt/serve/serve.py", "--domain", kDomain});
  EXPECT_EQ(xml.exit_code, 0) << xml.err;
  EXPECT_EQ(xml.err, "");
  EXPECT_NE(xml.out.find("<root BTCPP_format=\"4\" main_tree_to_execute=\"serve_cup\">"),
            std::string::npos)
      << xml.out;
  EXPECT_NE(xml.out.find("<SubTree ID=\"fetch_cup\"/>"), std::string::npos);
  CliRun v3 = run_cli({"convert", "fixtures/codebt/serve/serve.py", "--domain", kDomain,
                       "--dialect", "v3", "--main", "fetch_cup"});
  EXPECT_EQ(v3.exit_code, 0) << v3.err;
  EXPECT_NE(v3.out.find("<root main_tree_to_execute=\"fetch_cup\">"), std::string::npos) << v3.out;

  CliRun code = run_cli({"convert", "fixtures/sim/kitchen/good.xml", "--to", "python", "--domain",
                         "fixtures/sim/kitchen/domain.pddl"});
  EXPECT_EQ(code.exit_code, 0) << code.err;
  EXPECT_NE(code.out.find("    if not door_open():\n"), std::string::npos) << code.out;
  EXPECT_NE(code.out.find("        if go(\"hall\", \"kitchen\"):\n"), std::string::npos)
      << code.out;
}

TEST(CliCodeBt, ConvertRefusesCodeWithErrorsAndTreesItCannotWrite) {
  CliRun bad = run_cli({"convert", "fixtures/codebt/rules/CB010_elif.py", "--domain", kDomain});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.out, "");
  EXPECT_NE(bad.err.find("error[CB010]"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("btcheck: error: not converted: the code has errors (see above)\n"),
            std::string::npos);

  CliRun wrong_to =
      run_cli({"convert", "fixtures/codebt/serve/serve.py", "--domain", kDomain, "--to", "python"});
  EXPECT_EQ(wrong_to.exit_code, 2);
  EXPECT_EQ(wrong_to.err, "--to: error: Code-BT code converts to a tree: use --to xml\n");

  CliRun decorator = run_cli({"convert", "fixtures/sim/deep/repeat_3000.xml", "--to", "python"});
  EXPECT_EQ(decorator.exit_code, 2);
  EXPECT_EQ(decorator.err,
            "fixtures/sim/deep/repeat_3000.xml:5:5: error: node `Repeat` cannot be written as "
            "Code-BT code: only Sequence, Fallback, SubTree, conditions and actions can\n");
}

}  // namespace

namespace {

// Code inside a one-line JSON answer: findings keep the file position (1:109) and say where in
// the code they are, quoting the code line rather than the JSON line.
TEST(CliCodeBt, FindingsInAJsonAnswerPointIntoTheCode) {
  const std::vector<std::string> base{"lint", "fixtures/codebt/responses/two_elifs.json",
                                      "--domain", "fixtures/codebt/api/house.domain.json"};
  const CliRun text = run_cli(base);
  EXPECT_EQ(text.exit_code, 1) << text.err;
  EXPECT_NE(text.out.find("fixtures/codebt/responses/two_elifs.json:1:180: error[CB010]: `elif` "
                          "is not allowed in Code-BT code\n"
                          "  --> line 6, column 5 of the code, in `fetch_cup`\n"
                          "    elif grasp(\"cup1\", locate(\"the shelf\")):\n"
                          "    ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n"),
            std::string::npos)
      << text.out;

  std::vector<std::string> feedback_args = base;
  feedback_args.insert(feedback_args.end(), {"--format", "feedback"});
  const CliRun feedback = run_cli(feedback_args);
  EXPECT_NE(feedback.out.find("2. line 4 of the code (in `fetch_cup`), error CB010: `elif` is not "
                              "allowed in Code-BT code\n"
                              "   at: elif grasp(\"cup1\", locate(\"the table\")):\n"),
            std::string::npos)
      << feedback.out;
  EXPECT_NE(feedback.out.find("Answer format: answer with one JSON object only"),
            std::string::npos);

  std::vector<std::string> json_args = base;
  json_args.insert(json_args.end(), {"--format", "json"});
  const nlohmann::json findings = nlohmann::json::parse(run_cli(json_args).out);
  ASSERT_EQ(findings.size(), 3u);
  EXPECT_EQ(findings[2]["code"], "CB010");
  EXPECT_EQ(findings[2]["location"]["row"], 1);
  EXPECT_EQ(findings[2]["location"]["column"], 180);
  EXPECT_EQ(findings[2]["code_row"], 6);
  EXPECT_EQ(findings[2]["code_column"], 5);
  EXPECT_EQ(findings[2]["code_function"], "fetch_cup");

  std::vector<std::string> sarif_args = base;
  sarif_args.insert(sarif_args.end(), {"--format", "sarif"});
  const nlohmann::json sarif = nlohmann::json::parse(run_cli(sarif_args).out);
  const nlohmann::json& result = sarif["runs"][0]["results"][2];
  EXPECT_EQ(result["locations"][0]["physicalLocation"]["region"]["startColumn"], 180);
  EXPECT_EQ(result["properties"]["codeRow"], 6);
  EXPECT_EQ(result["properties"]["codeFunction"], "fetch_cup");
}

// A raw .py file has no second position: its findings are where they are.
TEST(CliCodeBt, FindingsInAPythonFileHaveNoCodePosition) {
  const CliRun json = run_cli(
      {"lint", "fixtures/codebt/rules/CB010_elif.py", "--domain", kDomain, "--format", "json"});
  const nlohmann::json findings = nlohmann::json::parse(json.out);
  ASSERT_FALSE(findings.empty());
  for (const auto& finding : findings)
    EXPECT_FALSE(finding.contains("code_row")) << finding.dump();
}

}  // namespace

namespace {

// Simulating code from a one-line JSON answer: counterexamples and coverage name the code's
// lines, with the file position beside them.
TEST(CliCodeBt, SimulatingAJsonAnswerNamesCodeLines) {
  const std::vector<std::string> base{
      "simulate", "fixtures/codebt/responses/serve_wrong_place.json", "--domain", kDomain, "--task",
      kTask};
  std::vector<std::string> feedback_args = base;
  feedback_args.insert(feedback_args.end(), {"--format", "feedback"});
  const CliRun feedback = run_cli(feedback_args);
  EXPECT_EQ(feedback.exit_code, 1) << feedback.err;
  EXPECT_NE(feedback.out.find("1. bad_logic, line 3 of the code: `grasp(\"cup\")` at line 3 of the "
                              "code (fixtures/codebt/responses/serve_wrong_place.json:1:106) "
                              "failed: precondition does not hold"),
            std::string::npos)
      << feedback.out;
  EXPECT_NE(feedback.out.find("Never reached in any initial state: line 4 of the code "
                              "`hand_over(\"cup\")`."),
            std::string::npos)
      << feedback.out;

  std::vector<std::string> json_args = base;
  json_args.insert(json_args.end(), {"--format", "json"});
  const nlohmann::json out = nlohmann::json::parse(run_cli(json_args).out);
  bool grasp_found = false;
  for (const auto& node : out["coverage"])
    if (node["label"] == "grasp(\"cup\")") {
      grasp_found = true;
      EXPECT_EQ(node["line"], 1);
      EXPECT_EQ(node["code_row"], 3);
      EXPECT_EQ(node["code_column"], 8);
    }
  EXPECT_TRUE(grasp_found) << out.dump();
}

}  // namespace

namespace {

// A run that fails shows the linter's warnings too: here the helper that goes to the table is
// never called, which is the fix.
TEST(CliCodeBt, SimulateShowsTheWarningsThatExplainAFailure) {
  const CliRun run = run_cli({"simulate", "fixtures/codebt/sessions/forgot_helper.py", "--domain",
                              kDomain, "--task", kTask, "--format", "feedback"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.out.find("Never reached in any initial state: line 12 `hand_over(\"cup\")`.\n"
                         "Besides, your code has 1 problem (1 warning):\n"
                         "1. line 1, warning CB024: function `go_to_table` is never called (the "
                         "main tree is `serve_cup`)\n"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.rfind("Fix each problem so that the goal holds"),
            run.out.find("Fix each problem so that the goal holds"));
  const std::string last_line = run.out.substr(run.out.rfind('\n', run.out.size() - 2) + 1);
  EXPECT_EQ(last_line.rfind("Fix each problem", 0), 0u) << last_line;

  const CliRun text = run_cli({"simulate", "fixtures/codebt/sessions/forgot_helper.py", "--domain",
                               kDomain, "--task", kTask});
  EXPECT_NE(text.out.find("the code's warnings (often the fix):\n"
                          "fixtures/codebt/sessions/forgot_helper.py:1:5: warning[CB024]"),
            std::string::npos)
      << text.out;
}

}  // namespace
