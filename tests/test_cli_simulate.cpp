// Runs the built `btcheck simulate` (BTCHECK_BINARY) from the source directory, so that file
// names in its messages are the relative paths given here, and checks exit codes (0 good, 1 not
// good, 2 unusable input), the exact error messages of every error path, the JSON report's
// shape, and that the output is the same bytes from run to run and for any thread count.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using btcheck::testing::CliRun;
using btcheck::testing::run_cli;
using btcheck::testing::slurp;

const std::string kDoorDomain = "fixtures/sim/door/domain.json";
const std::string kDoorTask = "fixtures/sim/door/task.json";
const std::string kShelfDomain = "fixtures/sim/shelf/domain.pddl";

std::vector<std::string> simulate(const std::string& tree, const std::string& domain,
                                  const std::string& task,
                                  std::initializer_list<std::string> more = {}) {
  std::vector<std::string> args{"simulate", tree, "--domain", domain, "--task", task};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// An unusable input: exit code 2, nothing on stdout, exactly `message` on stderr.
void expect_input_error(const std::vector<std::string>& args, const std::string& message) {
  const CliRun run = run_cli(args);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, message);
}

// ------------------------------------------------------------------------------------------
// Exit codes

TEST(CliSimulate, GoodTreeExitsZero) {
  const CliRun run = run_cli(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out.rfind("fixtures/sim/door/jam_handled.xml: good in all 2 initial states\n"
                          "  good 2 · bad_logic 0 · unreachable 0 · stuck 0\n",
                          0),
            0u)
      << run.out;
}

// The headline counts the states of the verdict it names, not every failing state.
TEST(CliSimulate, TheHeadlineCountsTheStatesOfItsVerdict) {
  const CliRun run =
      run_cli(simulate("fixtures/sim/lamp/toggle_blind.xml", "fixtures/sim/lamp/domain.pddl",
                       "fixtures/sim/lamp/task_unplugged.pddl"));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.out.rfind("fixtures/sim/lamp/toggle_blind.xml: bad_logic in 2 of 4 initial "
                          "states\n  good 1 · bad_logic 2 · unreachable 1 · stuck 0\n",
                          0),
            0u)
      << run.out;
}

TEST(CliSimulate, KitchenExampleIsGood) {
  const CliRun run =
      run_cli(simulate("fixtures/sim/kitchen/good.xml", "fixtures/sim/kitchen/domain.pddl",
                       "fixtures/sim/kitchen/task.pddl"));
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST(CliSimulate, BadLogicExitsOne) {
  const CliRun run =
      run_cli(simulate("fixtures/sim/door/jam_unhandled.xml", kDoorDomain, kDoorTask));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("bad_logic in 1 of 2 initial states"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("environment: tick 1: `open_door()` fails with outcome `jammed`"),
            std::string::npos)
      << run.out;
}

TEST(CliSimulate, UnreachableAndStuckExitOne) {
  EXPECT_EQ(run_cli(simulate("fixtures/sim/door/open_only.xml", kDoorDomain, kDoorTask)).exit_code,
            1);
  EXPECT_EQ(run_cli(simulate("fixtures/sim/wait/long_sleep.xml", "fixtures/sim/wait/domain.json",
                             "fixtures/sim/wait/task_signalled.json", {"--max-ticks", "100"}))
                .exit_code,
            1);
  EXPECT_EQ(run_cli(simulate("fixtures/sim/wait/long_sleep.xml", "fixtures/sim/wait/domain.json",
                             "fixtures/sim/wait/task_signalled.json"))
                .exit_code,
            0);
}

TEST(CliSimulate, VaryAndOneofOnTheCommandLine) {
  const CliRun vary =
      run_cli(simulate("fixtures/sim/door/jam_unhandled.xml", kDoorDomain,
                       "fixtures/sim/door/task_closed.json", {"--vary", "(door-open)"}));
  EXPECT_EQ(vary.exit_code, 1) << vary.err;
  EXPECT_NE(vary.out.find("bad_logic in 1 of 2 initial states"), std::string::npos) << vary.out;
  const CliRun oneof = run_cli(simulate("fixtures/sim/shelf/search_all.xml", kShelfDomain,
                                        "fixtures/sim/shelf/task_nowhere.pddl",
                                        {"--oneof", "(at cup a) (at cup b) (at cup c)"}));
  EXPECT_EQ(oneof.exit_code, 0) << oneof.err;
  EXPECT_NE(oneof.out.find("good in all 3 initial states"), std::string::npos) << oneof.out;
}

TEST(CliSimulate, CommandLineMistakeExitsTwo) {
  EXPECT_EQ(
      run_cli(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask, {"--bogus"}))
          .exit_code,
      2);
  EXPECT_EQ(run_cli({"simulate", "fixtures/sim/door/jam_handled.xml"}).exit_code, 2);
  EXPECT_EQ(run_cli(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask,
                             {"--format", "yaml"}))
                .exit_code,
            2);
}

// ------------------------------------------------------------------------------------------
// Error messages, exactly

TEST(CliSimulate, MalformedXml) {
  expect_input_error(simulate("fixtures/sim/errors/malformed.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/malformed.xml:5:5: error: malformed XML: mismatched "
                     "element: `</Fallback>` closes `<Sequence>` (line 3)\n");
}

TEST(CliSimulate, UnknownNodeTypeWithDidYouMean) {
  expect_input_error(simulate("fixtures/sim/errors/unknown_node.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/unknown_node.xml:3:5: error: unknown node type "
                     "`Sequnce`: neither a built-in node nor an API of the domain; did you mean "
                     "`Sequence`?\n");
}

TEST(CliSimulate, UnknownApiWithDidYouMean) {
  expect_input_error(simulate("fixtures/sim/errors/unknown_api.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/unknown_api.xml:4:7: error: unknown node type "
                     "`open_dor`: neither a built-in node nor an API of the domain; did you mean "
                     "`open_door`?\n");
}

TEST(CliSimulate, WrongParameterOfAnApi) {
  expect_input_error(simulate("fixtures/sim/errors/wrong_port.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/wrong_port.xml:3:28: error: `pass_door` has no "
                     "parameter `too`; did you mean `to`? (parameters: from, to)\n");
}

TEST(CliSimulate, MissingParameterOfAnApi) {
  expect_input_error(simulate("fixtures/sim/errors/missing_port.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/missing_port.xml:3:5: error: `pass_door` needs port "
                     "`to` (parameter ?to - room)\n");
}

TEST(CliSimulate, WrongPortOfABuiltInNode) {
  expect_input_error(simulate("fixtures/sim/errors/builtin_port.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/builtin_port.xml:3:27: error: `RetryUntilSuccessful` "
                     "has no port `num_attempt`; did you mean `num_attempts`?\n");
}

TEST(CliSimulate, ObjectOfTheWrongType) {
  expect_input_error(simulate("fixtures/sim/errors/wrong_type.xml", kShelfDomain,
                              "fixtures/sim/shelf/task_ab.pddl"),
                     "fixtures/sim/errors/wrong_type.xml:3:11: error: `pick`: parameter `i` "
                     "takes a `item`, but `a` is a `place`\n");
}

TEST(CliSimulate, UnknownObjectWithDidYouMean) {
  expect_input_error(simulate("fixtures/sim/errors/unknown_object.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/errors/unknown_object.xml:3:28: error: `pass_door`: `kitchn` "
                     "is not an object of the task; did you mean `kitchen`?\n");
}

TEST(CliSimulate, BadJsonDomainFile) {
  expect_input_error(simulate("fixtures/sim/door/jam_handled.xml",
                              "fixtures/sim/errors/bad_domain.json", kDoorTask),
                     "fixtures/sim/errors/bad_domain.json:4:3: error: unknown key `acions` in a "
                     "domain file; did you mean `actions`?\n"
                     "  help: allowed keys: domain, description, types, constants, predicates, "
                     "conditions, actions, events, queries, nodes, "
                     "predicates_are_conditions, annotates\n");
}

TEST(CliSimulate, BadPddlDomainFile) {
  expect_input_error(simulate("fixtures/sim/door/jam_handled.xml",
                              "fixtures/sim/errors/bad_domain.pddl", kDoorTask),
                     "fixtures/sim/errors/bad_domain.pddl:6:24: error: unknown predicate "
                     "`door-opn`; did you mean `door-open`?\n");
}

TEST(CliSimulate, BadTaskFile) {
  expect_input_error(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain,
                              "fixtures/sim/errors/bad_task.json"),
                     "fixtures/sim/errors/bad_task.json:5:13: error: unknown object `hal` in "
                     "(robot-in hal); did you mean `hall`?\n");
}

TEST(CliSimulate, VaryWithAnUnknownPredicate) {
  expect_input_error(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask,
                              {"--vary", "(door-opn)"}),
                     "--vary: error: unknown predicate `door-opn`; did you mean `door-open`?\n");
}

TEST(CliSimulate, OneofErrors) {
  expect_input_error(
      simulate("fixtures/sim/shelf/search_all.xml", kShelfDomain,
               "fixtures/sim/shelf/task_oneof.pddl", {"--oneof", "(at cup a) (at cup b)"}),
      "--oneof: error: atom (at cup a) is already uncertain (one of {(at cup a), (at cup b), "
      "(at cup c)})\n");
  expect_input_error(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask,
                              {"--oneof", "(door-open)"}),
                     "--oneof: error: a one-of group needs at least two atoms\n");
  expect_input_error(
      simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask,
               {"--oneof", "door-open"}),
      "--oneof: error: cannot read `door-open` as a list of atoms such as \"(at cup table) "
      "(at cup shelf)\"\n");
}

TEST(CliSimulate, MaxStatesExceeded) {
  std::vector<std::string> args =
      simulate("fixtures/sim/errors/forty.xml", kShelfDomain, "fixtures/sim/errors/forty.pddl",
               {"--max-states", "1000"});
  for (int i = 1; i <= 40; ++i) {
    args.push_back("--vary");
    args.push_back("(robot-at p" + std::to_string(i) + ")");
  }
  expect_input_error(args,
                     "fixtures/sim/errors/forty.pddl: error: the task has 1099511627776 initial "
                     "states (40 uncertain facts), more than --max-states 1000\n");
}

TEST(CliSimulate, MissingTreeFile) {
  expect_input_error(simulate("fixtures/sim/door/no_such_tree.xml", kDoorDomain, kDoorTask),
                     "fixtures/sim/door/no_such_tree.xml: error: cannot open "
                     "`fixtures/sim/door/no_such_tree.xml`: No such file or directory\n");
}

TEST(CliSimulate, MissingDomainAndTaskFiles) {
  const CliRun domain = run_cli(simulate("fixtures/sim/door/jam_handled.xml",
                                         "fixtures/sim/door/no_such_domain.json", kDoorTask));
  EXPECT_EQ(domain.exit_code, 2);
  EXPECT_EQ(domain.out, "");
  EXPECT_EQ(domain.err.rfind("fixtures/sim/door/no_such_domain.json: error: cannot open "
                             "`fixtures/sim/door/no_such_domain.json`: ",
                             0),
            0u)
      << domain.err;
  const CliRun task = run_cli(simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain,
                                       "fixtures/sim/door/no_such_task.json"));
  EXPECT_EQ(task.exit_code, 2);
  EXPECT_EQ(task.out, "");
  EXPECT_EQ(task.err.rfind("fixtures/sim/door/no_such_task.json: error: cannot open "
                           "`fixtures/sim/door/no_such_task.json`: ",
                           0),
            0u)
      << task.err;
}

// ------------------------------------------------------------------------------------------
// The JSON report

TEST(CliSimulate, JsonReportShape) {
  const CliRun run = run_cli(simulate("fixtures/sim/door/jam_unhandled.xml", kDoorDomain, kDoorTask,
                                      {"--format", "json"}));
  ASSERT_EQ(run.exit_code, 1) << run.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(run.out)) << run.out;
  EXPECT_EQ(j.at("tree"), "fixtures/sim/door/jam_unhandled.xml");
  EXPECT_EQ(j.at("verdict"), "bad_logic");
  EXPECT_EQ(j.at("initial_states"), 2);
  EXPECT_EQ(j.at("counts"),
            (nlohmann::json{{"good", 1}, {"bad_logic", 1}, {"unreachable", 0}, {"stuck", 0}}));
  EXPECT_EQ(j.at("uncertain"), (nlohmann::json{"(door-open)"}));
  ASSERT_TRUE(j.at("counterexamples").is_array());
  ASSERT_EQ(j.at("counterexamples").size(), 1u);
  const nlohmann::json& cx = j.at("counterexamples").at(0);
  EXPECT_EQ(cx.at("verdict"), "bad_logic");
  EXPECT_EQ(cx.at("reason"),
            "`open_door()` at fixtures/sim/door/jam_unhandled.xml:6:9 failed: the environment "
            "chose outcome `jammed`");
  EXPECT_EQ(cx.at("initial_state"), (nlohmann::json{{"(door-open)", false}}));
  EXPECT_EQ(cx.at("choices"),
            (nlohmann::json{"tick 1: `open_door()` fails with outcome `jammed`"}));
  EXPECT_EQ(cx.at("failing_node").at("label"), "open_door()");
  EXPECT_EQ(cx.at("failing_node").at("line"), 6);
  EXPECT_EQ(cx.at("failing_node").at("column"), 9);
  const nlohmann::json& trace = cx.at("trace");
  ASSERT_TRUE(trace.is_array());
  ASSERT_FALSE(trace.empty());
  for (const auto& e : trace)
    EXPECT_EQ(e.at("tick"), 1);
  bool outcome = false, failed = false;
  for (const auto& e : trace) {
    if (e.contains("outcome") && e.at("outcome") == "jammed") outcome = true;
    if (e.value("label", "") == "open_door()" && e.value("status", "") == "FAILURE") failed = true;
  }
  EXPECT_TRUE(outcome) << trace.dump(2);
  EXPECT_TRUE(failed) << trace.dump(2);
  EXPECT_EQ(trace.back().at("label"), "Sequence");
  EXPECT_EQ(trace.back().at("status"), "FAILURE");
  ASSERT_TRUE(j.at("coverage").is_array());
  EXPECT_FALSE(j.at("coverage").empty());
  EXPECT_FALSE(j.contains("stats"));
}

TEST(CliSimulate, JsonReportOfSeveralVerdicts) {
  const CliRun run =
      run_cli(simulate("fixtures/sim/wait/keep_running.xml", "fixtures/sim/wait/domain.json",
                       "fixtures/sim/wait/task.json", {"--format", "json", "--no-coverage"}));
  ASSERT_EQ(run.exit_code, 1) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("verdict"), "bad_logic");
  ASSERT_EQ(j.at("counterexamples").size(), 2u);  // worst first
  EXPECT_EQ(j.at("counterexamples").at(0).at("verdict"), "bad_logic");
  EXPECT_EQ(j.at("counterexamples").at(1).at("verdict"), "stuck");
  EXPECT_NE(j.at("counterexamples")
                .at(1)
                .at("reason")
                .get<std::string>()
                .find("repeats itself without progress"),
            std::string::npos);
  EXPECT_FALSE(j.at("counterexamples").at(1).at("trace").empty());
  EXPECT_FALSE(j.contains("coverage"));
}

TEST(CliSimulate, GoodJsonReportHasNoCounterexamples) {
  const CliRun run = run_cli(
      simulate("fixtures/sim/door/jam_handled.xml", kDoorDomain, kDoorTask, {"--format", "json"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("verdict"), "good");
  EXPECT_EQ(j.at("counts").at("good"), 2);
  EXPECT_TRUE(j.at("counterexamples").empty());
}

// ------------------------------------------------------------------------------------------
// Determinism

// Cases with splits, environment choices, events and several verdicts.
// Where two outputs first differ, with a little of each from there.
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t at = 0;
  while (at < a.size() && at < b.size() && a[at] == b[at])
    ++at;
  const std::size_t from = at < 80 ? 0 : at - 80;
  return "outputs differ at byte " + std::to_string(at) + ":\n<<<" + a.substr(from, 200) +
         "\n===\n" + b.substr(from, 200) + "\n>>>";
}

const std::vector<std::vector<std::string>>& determinism_cases() {
  static const std::vector<std::vector<std::string>> cases{
      simulate("fixtures/sim/door/event_retry.xml", "fixtures/sim/door/domain_twice.json",
               kDoorTask),
      simulate("fixtures/sim/door/jam_unhandled.xml", kDoorDomain, kDoorTask),
      simulate("fixtures/sim/lamp/toggle_blind.xml", "fixtures/sim/lamp/domain.pddl",
               "fixtures/sim/lamp/task_unplugged.pddl"),
      simulate("fixtures/sim/wait/keep_running.xml", "fixtures/sim/wait/domain.json",
               "fixtures/sim/wait/task.json"),
      simulate("fixtures/sim/shelf/search_two.xml", kShelfDomain,
               "fixtures/sim/shelf/task_oneof.pddl"),
  };
  return cases;
}

TEST(CliSimulate, TwoRunsGiveIdenticalBytes) {
  for (auto args : determinism_cases()) {
    for (const char* format : {"json", "text"}) {
      std::vector<std::string> a = args;
      a.insert(a.end(), {"--format", format, "--trace"});
      SCOPED_TRACE(a[1] + " " + format);
      const CliRun first = run_cli(a);
      const CliRun second = run_cli(a);
      EXPECT_EQ(first.exit_code, 1) << first.err;
      EXPECT_EQ(first.exit_code, second.exit_code);
      EXPECT_EQ(first.out, second.out);
      EXPECT_EQ(first.err, second.err);
    }
  }
}

TEST(CliSimulate, ThreadCountDoesNotChangeTheBytes) {
  std::vector<std::vector<std::string>> cases = determinism_cases();
  // The cases above fork a few times only: the threads' frontier takes every fork before a
  // worker starts. This one forks 12,011 times, so the workers explore most of it.
  cases.push_back(simulate("fixtures/sim/deep/repeat_3000.xml", "fixtures/sim/deep/domain.json",
                           "fixtures/sim/deep/task.json"));
  for (auto args : cases) {
    args.insert(args.end(), {"--format", "json"});
    for (bool coverage : {false, true}) {
      std::vector<std::string> base = args;
      if (!coverage) base.push_back("--no-coverage");
      SCOPED_TRACE(args[1] + (coverage ? " with coverage" : " without coverage"));
      std::vector<std::string> one = base, two = base, many = base;
      one.insert(one.end(), {"--threads", "1"});
      // Small trees would finish before threads start: take the parallel path at once.
      two.insert(two.end(), {"--threads", "2", "--parallel-after-forks", "0"});
      many.insert(many.end(), {"--threads", "8", "--parallel-after-forks", "0"});
      const CliRun r1 = run_cli(one);
      const CliRun r2 = run_cli(two);
      const CliRun r8 = run_cli(many);
      EXPECT_EQ(r1.exit_code, 1) << r1.err;
      EXPECT_EQ(r1.exit_code, r2.exit_code);
      EXPECT_EQ(r1.exit_code, r8.exit_code);
      // Not EXPECT_EQ on the outputs: gtest's diff of two megabyte strings needs gigabytes.
      EXPECT_TRUE(r1.out == r2.out) << first_difference(r1.out, r2.out);
      EXPECT_TRUE(r1.out == r8.out) << first_difference(r1.out, r8.out);
    }
  }
}

}  // namespace
