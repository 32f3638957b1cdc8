// Code-BT's generation loop: the library with scripted generators (functions), and
// `btcheck loop` with a scripted generator process. Each test fixes the rounds exactly: their
// steps, attempts, stages, verdicts, and what the next prompt carries.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/check/loop.hpp"
#include "btcheck/domain/load.hpp"
#include "cli_test_support.hpp"

namespace btcheck::check {
namespace {

const std::string kServe = BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/";
const std::string kLoop = BTCHECK_SOURCE_DIR "/fixtures/loop/";

const domain::DomainAndTask& serve() {
  static const domain::DomainAndTask t =
      domain::load_domain_and_task(kServe + "domain.json", kServe + "task.json");
  return t;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Answers from `dir`/<step>_<attempt>.json, or the latest attempt there is for the step: the
// same rule as fixtures/loop/scripted_generator.sh.
Generator scripted(const std::string& dir) {
  return [dir](const LoopRound& round) {
    for (int n = round.attempt; n > 0; --n) {
      const std::string text =
          read(kLoop + dir + "/" + round.step + "_" + std::to_string(n) + ".json");
      if (!text.empty()) return text;
    }
    throw InputError({dir, 0, 0}, "no answer for step " + round.step);
  };
}

// "step attempt stage verdict accepted" per round.
std::vector<std::string> rounds_of(const LoopResult& result) {
  std::vector<std::string> out;
  for (const LoopRound& r : result.rounds)
    out.push_back(r.step + " " + std::to_string(r.attempt) + " " + r.stage + " " + r.verdict +
                  (r.accepted ? " accepted" : " sent back"));
  return out;
}

TEST(Loop, AGeneratorThatFixesOneFindingPerRoundPasses) {
  LoopOptions options;
  options.subtasks = {"fetch_cup"};
  const LoopResult result = run_loop(serve(), scripted("fixes_one_per_round"), options);
  EXPECT_EQ(rounds_of(result), (std::vector<std::string>{
                                   "selection 1 selection lint_error sent back",
                                   "selection 2 selection selected accepted",
                                   "fetch_cup 1 rules lint_error sent back",
                                   "fetch_cup 2 rules clean accepted",
                                   "main 1 simulate bad_logic sent back",
                                   "main 2 simulate good accepted",
                               }));
  EXPECT_TRUE(result.passed);
  EXPECT_EQ(result.verdict, "good");
  EXPECT_EQ(result.outcome, "passed");
  // What each retry carries: the previous answer and its feedback.
  EXPECT_EQ(result.rounds[0].findings.at(0).rule_id, "CB110");
  const std::string& retry = result.rounds[1].prompt;
  EXPECT_NE(retry.find("## Your previous answer\n\n{\"conditions\": [\"is_holding\"], "
                       "\"actions\": [\"go_to\", \"grasp\"]}\n\n## Feedback\n\nYour selection has "
                       "1 problem (1 error):\n1. line 1, error CB110:"),
            std::string::npos)
      << retry;
  EXPECT_EQ(result.rounds[2].findings.at(0).rule_id, "CB010");
  // The main step's prompt lists the selected APIs only and the subtask written before.
  const std::string& main_prompt = result.rounds[4].prompt;
  EXPECT_NE(main_prompt.find("earlier rounds: `fetch_cup`."), std::string::npos);
  EXPECT_EQ(main_prompt.find("def is_at("), std::string::npos);
  EXPECT_NE(result.rounds[5].prompt.find("failed: precondition does not hold: `(robot-at guest)` "
                                         "is false (`go_to` can make it true)"),
            std::string::npos);

  const nlohmann::ordered_json summary = loop_summary_json(result);
  EXPECT_EQ(summary["rounds_to_pass"], 6);
  EXPECT_EQ(summary["steps"].dump(),
            "[{\"step\":\"selection\",\"rounds\":2,\"passed\":true},"
            "{\"step\":\"fetch_cup\",\"rounds\":2,\"passed\":true},"
            "{\"step\":\"main\",\"rounds\":2,\"passed\":true}]");
}

TEST(Loop, AGeneratorThatNeverFixesStopsAfterItsRounds) {
  const LoopResult result = run_loop(serve(), scripted("never_fixes"));
  EXPECT_EQ(rounds_of(result), (std::vector<std::string>{
                                   "selection 1 selection selected accepted",
                                   "main 1 rules lint_error sent back",
                                   "main 2 rules lint_error sent back",
                                   "main 3 rules lint_error sent back",
                               }));
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.outcome, "the main task did not pass in 3 rounds");
  EXPECT_TRUE(loop_summary_json(result)["rounds_to_pass"].is_null());
}

TEST(Loop, RoundsIsTheBudgetOfEachStep) {
  LoopOptions options;
  options.rounds = 1;
  const LoopResult result = run_loop(serve(), scripted("fixes_one_per_round"), options);
  EXPECT_EQ(rounds_of(result),
            (std::vector<std::string>{"selection 1 selection lint_error sent back"}));
  EXPECT_EQ(result.outcome, "phase 1 (the API selection) did not pass in 1 rounds");
}

// Code in phase 1 is not a selection, and a subtask round must define the function asked for.
TEST(Loop, EachStepAsksForItsOwnKindOfAnswer) {
  const std::string fetch = read(kLoop + "fixes_one_per_round/fetch_cup_2.json");
  const std::string selection = read(kLoop + "fixes_one_per_round/selection_2.json");
  LoopOptions options;
  options.rounds = 2;
  options.subtasks = {"carry_cup"};
  const LoopResult result = run_loop(
      serve(),
      [&](const LoopRound& round) {
        if (round.step == "selection") return round.attempt == 1 ? fetch : selection;
        return fetch;
      },
      options);
  ASSERT_EQ(result.rounds.size(), 4u);
  EXPECT_FALSE(result.rounds[0].accepted);
  EXPECT_EQ(result.rounds[0].feedback.rfind("Phase 1 asks for an API selection, not code.\n", 0),
            0u);
  EXPECT_EQ(result.rounds[2].findings.at(0).rule_id, "CB109");
  EXPECT_EQ(result.rounds[2].findings.at(0).message,
            "this round asks for the function `carry_cup`, but the code defines no such function");
  EXPECT_EQ(result.outcome, "subtask `carry_cup` did not pass in 2 rounds");
}

// The process generator: the same loop from the command line, its log one record per round.
TEST(LoopCli, ScriptedGeneratorProcessAndLog) {
  const std::string log = ::testing::TempDir() + "loop_log.jsonl";
  const testing::CliRun run = testing::run_cli(
      {"loop", "-d", "fixtures/codebt/serve/domain.json", "-t", "fixtures/codebt/serve/task.json",
       "--generator", "fixtures/loop/scripted_generator.sh fixtures/loop/fixes_one_per_round",
       "--subtask", "fetch_cup", "--log", log, "--no-time"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out,
            "round  1  selection  selection     attempt 1  selection  lint_error   sent back "
            "(CB110)\n"
            "round  2  selection  selection     attempt 2  selection  selected     accepted\n"
            "round  3  code       fetch_cup     attempt 1  rules      lint_error   sent back "
            "(CB010)\n"
            "round  4  code       fetch_cup     attempt 2  rules      clean        accepted\n"
            "round  5  code       main          attempt 1  simulate   bad_logic    sent back\n"
            "round  6  code       main          attempt 2  simulate   good         accepted\n"
            "passed in 6 rounds: the code simulates good\n");
  std::istringstream lines(read(log));
  std::string line;
  int records = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json record = nlohmann::json::parse(line);
    if (record.contains("summary")) {  // the last line: the outcome
      EXPECT_EQ(records, 6);
      EXPECT_EQ(record["summary"]["rounds_to_pass"], 6);
      EXPECT_EQ(record["summary"]["passed"], true);
      continue;
    }
    EXPECT_EQ(record["round"], ++records);
    EXPECT_FALSE(record.contains("seconds"));
    EXPECT_TRUE(record["prompt"].is_string());
  }
  EXPECT_EQ(records, 6);
}

TEST(LoopCli, AFailingGeneratorIsUnusable) {
  const testing::CliRun run =
      testing::run_cli({"loop", "-d", "fixtures/codebt/serve/domain.json", "-t",
                        "fixtures/codebt/serve/task.json", "--generator", "exit 7"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("the generator `exit 7` exited with status 7 (round 1, selection step "
                         "`selection`)"),
            std::string::npos)
      << run.err;
  const testing::CliRun slow = testing::run_cli(
      {"loop", "-d", "fixtures/codebt/serve/domain.json", "-t", "fixtures/codebt/serve/task.json",
       "--generator", "sleep 5", "--generator-timeout", "0.2"});
  EXPECT_EQ(slow.exit_code, 2);
  EXPECT_NE(slow.err.find("gave no answer within 0.2 s"), std::string::npos) << slow.err;
  const testing::CliRun flood = testing::run_cli(
      {"loop", "-d", "fixtures/codebt/serve/domain.json", "-t", "fixtures/codebt/serve/task.json",
       "--generator", "yes", "--max-answer-bytes", "1000"});
  EXPECT_EQ(flood.exit_code, 2);
  EXPECT_NE(flood.err.find("wrote more than 1000 bytes"), std::string::npos) << flood.err;
}

}  // namespace
}  // namespace btcheck::check
