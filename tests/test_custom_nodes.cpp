// A domain's own control and decorator nodes (domain::CustomNode, docs/domain-format.md "node"):
// how they simulate (tick by tick, as the built-in kinds they stand for), what is refused and
// where, what lint knows of them, and the skeleton `btcheck init` writes (BT042 on drafts).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/runner.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/skeleton.hpp"
#include "btcheck/verify/verify.hpp"
#include "cli_test_support.hpp"

namespace btcheck {
namespace {

using sim::Status;
using Statuses = std::vector<Status>;
using testing::run_cli;

const std::string kDir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/custom_nodes/";

std::string door_domain_with(const std::string& nodes) {
  return R"j({"domain": "door", "predicates": [{"name": "door-open"}, {"name": "inside"}],
    "actions": [{"name": "push_door", "effect": "(door-open)",
                 "failure_outcomes": [{"name": "stuck"}]},
                {"name": "enter", "precondition": "(door-open)", "effect": "(inside)"}],
    "nodes": )j" +
         nodes + "}";
}

// The fixture domain, task and a tree, compiled; the runner ticks it.
struct Compiled {
  explicit Compiled(const std::string& tree_xml,
                    const std::string& domain_file = kDir + "door.domain.json")
      : loaded(domain::load_domain_and_task(domain_file, kDir + "enter.task.json")),
        problem(loaded.domain, loaded.task),
        document(tree::parse_tree_string(tree_xml, "tree.xml")),
        compiled(sim::compile_tree(document, problem, registry)) {}
  domain::DomainAndTask loaded;
  sim::GroundProblem problem;
  tree::TreeDocument document;
  sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  sim::CompiledTree compiled;
};

std::string main_tree(const std::string& body) {
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + body +
         "</BehaviorTree></root>";
}

TEST(CustomNodes, ADecoratorChainTicksAsItsStagesWithTheNodesPortValue) {
  Compiled c(main_tree(R"(<Sequence><KeepTrying tries="3"><push_door/></KeepTrying><enter/>
                          </Sequence>)"));
  sim::TickRunner runner(c.compiled);
  runner.script_choices({1, 1, 0});  // stuck, stuck, then the door opens
  EXPECT_EQ(runner.tick_once(), Status::success);
  EXPECT_EQ(runner.returned_by(runner.find_node("push_door()")),
            (Statuses{Status::failure, Status::failure, Status::success}));
  // The Retry returns RUNNING after each failed attempt and tickOnce re-ticks at once
  // (docs/bt-semantics.md), so ForceSuccess passes RUNNING up twice.
  EXPECT_EQ(runner.returned_by(runner.find_node("KeepTrying")),
            (Statuses{Status::running, Status::running, Status::success}));
  EXPECT_EQ(runner.returned_by(runner.find_node("KeepTrying (RetryUntilSuccessful)")),
            (Statuses{Status::running, Status::running, Status::success}));
  EXPECT_TRUE(runner.holds("(inside)"));
}

TEST(CustomNodes, AnUnwrittenPortTakesTheDeclaredDefault) {
  // tries defaults to 2: two failures exhaust the Retry, ForceSuccess hides it, enter fails.
  Compiled c(main_tree(R"(<Sequence><KeepTrying><push_door/></KeepTrying><enter/></Sequence>)"));
  sim::TickRunner runner(c.compiled);
  runner.script_choices({1, 1});
  EXPECT_EQ(runner.tick_once(), Status::failure);
  EXPECT_EQ(runner.returned_by(runner.find_node("push_door()")),
            (Statuses{Status::failure, Status::failure}));
  EXPECT_EQ(runner.returned_by(runner.find_node("KeepTrying")),
            (Statuses{Status::running, Status::success}));
  EXPECT_EQ(runner.returned_by(runner.find_node("enter()")), (Statuses{Status::failure}));
}

TEST(CustomNodes, VerdictsAreTheBuiltInKindsVerdicts) {
  // Every environment choice: with 3 tries the door can stick 3 times, so bad_logic in the one
  // initial state; the same tree written with the built-in kinds has the same counts.
  const auto verdict_of = [](const std::string& body) {
    Compiled c(main_tree(body));
    const sim::SimulationResult r = sim::simulate(c.compiled);
    return std::make_pair(r.verdict, r.counts);
  };
  const auto custom =
      verdict_of(R"(<Pipeline><KeepTrying tries="3"><push_door/></KeepTrying><enter/></Pipeline>)");
  const auto builtin = verdict_of(R"(<PipelineSequence><ForceSuccess>
      <RetryUntilSuccessful num_attempts="3"><push_door/></RetryUntilSuccessful></ForceSuccess>
      <enter/></PipelineSequence>)");
  EXPECT_EQ(custom.first, sim::Verdict::bad_logic);
  EXPECT_EQ(custom, builtin);
}

TEST(CustomNodes, APortTheNodeDoesNotDeclareIsRefusedAtThePort) {
  try {
    Compiled c(main_tree("<KeepTrying trie=\"3\"><push_door/></KeepTrying>"));
    FAIL() << "compiled";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.message(), "`KeepTrying` has no port `trie`; did you mean `tries`?");
  }
}

// What a domain's `nodes` may not say, and where each is reported.
struct BadNode {
  std::string nodes;
  std::string message;
  int line;
};

class CustomNodeDeclarations : public ::testing::TestWithParam<BadNode> {};

TEST_P(CustomNodeDeclarations, AreRefusedAtTheDeclaration) {
  const BadNode& bad = GetParam();
  try {
    const domain::Domain d = domain::parse_domain_json(door_domain_with(bad.nodes), "d.json");
    sim::check_custom_nodes(d, sim::builtin_node_kinds());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), bad.message);
    EXPECT_EQ(e.where().line, bad.line);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Each, CustomNodeDeclarations,
    ::testing::Values(
        BadNode{R"([{"name": "Loop", "as": "RetryUntilSucessful"}])",
                "`RetryUntilSucessful` in node `Loop` is not a control or decorator the simulator "
                "implements; did you mean `RetryUntilSuccessful`?",
                5},
        BadNode{R"([{"name": "Two", "as": ["Sequence", "Inverter"]}])",
                "`Sequence` in node `Two` is a control: every kind but the last must be a "
                "decorator, which takes the next one as its child",
                5},
        BadNode{R"([{"name": "Sequence", "as": "Fallback"}])",
                "node `Sequence` is a built-in control node; a domain declares only the "
                "application's own nodes",
                5},
        BadNode{R"([{"name": "Retry", "as": {"kind": "RetryUntilSuccessful",
                    "ports": {"attempts": "2"}}}])",
                "`RetryUntilSuccessful` has no port `attempts` (in node `Retry`); did you mean "
                "`num_attempts`?",
                5},
        BadNode{R"([{"name": "Retry", "ports": [{"name": "n"}],
                    "as": {"kind": "RetryUntilSuccessful", "ports": {"num_attempts": "$m"}}}])",
                "`$m` in `RetryUntilSuccessful`'s port `num_attempts` names no port of `Retry`; "
                "did you mean `n`?",
                6},
        BadNode{R"([{"name": "enter", "as": "Sequence"}])",
                "`enter` is both a node and an API call of the domain; a tree's `<enter>` could "
                "mean either",
                5},
        BadNode{R"([{"name": "Empty", "as": []}])",
                "`as` needs at least one kind, such as \"Sequence\"", 5}));

TEST(CustomNodes, LintKnowsThemWithTheDomainAndChecksTheirPortsAndChildren) {
  verify::VerifyOptions options;
  const domain::Domain d = domain::load_domain(kDir + "door.domain.json");
  options.domain = &d;
  const verify::TreeLint clean = verify::lint_tree_file(kDir + "keep_trying.xml", options);
  EXPECT_TRUE(clean.findings.empty());
  const verify::TreeLint bad = verify::lint_tree_text(
      main_tree("<KeepTrying tris=\"1\"><push_door/><enter/></KeepTrying>"), "bad.xml", options);
  std::vector<std::string> rules;
  for (const Diagnostic& f : bad.findings)
    rules.push_back(f.rule_id);
  std::sort(rules.begin(), rules.end());
  EXPECT_EQ(rules, (std::vector<std::string>{"BT003", "BT005"}));
}

TEST(CustomNodes, TheSimulateCommandRunsTheFixture) {
  const auto run = run_cli({"simulate", "fixtures/custom_nodes/keep_trying.xml", "--domain",
                            "fixtures/custom_nodes/door.domain.json", "--task",
                            "fixtures/custom_nodes/enter.task.json"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.out.find("bad_logic in 1 of 1 initial state"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("`push_door()` fails with outcome `stuck`"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// btcheck init

TEST(DomainSkeleton, WritesEveryNodeThatIsNotBuiltInAsADraft) {
  verify::SkeletonInput input;
  input.domain_name = "app";
  input.models = verify::load_node_models(kDir + "app_nodes.xml");
  input.trees.push_back(tree::parse_tree_string(
      main_tree("<TryInOrder><IsDocked/><Beep volume=\"3\"/><DockRobot/></TryInOrder>"), "t.xml"));
  const verify::Skeleton s = verify::domain_skeleton(input);
  EXPECT_EQ(s.actions, 2);  // DockRobot, Beep
  EXPECT_EQ(s.conditions, 1);
  EXPECT_EQ(s.nodes, 2);  // TryInOrder, LogTime; PipelineSequence is Nav2's, built in
  EXPECT_EQ(s.guessed_actions, std::vector<std::string>{"Beep"});
  const auto& d = s.domain;
  EXPECT_EQ(d["predicates"][0]["name"], "is-docked");
  EXPECT_EQ(d["conditions"][0]["formula"], "(is-docked)");
  EXPECT_EQ(d["actions"][0]["name"], "DockRobot");
  EXPECT_EQ(d["actions"][0]["ports"][1]["direction"], "output");
  EXPECT_EQ(d["actions"][0]["ports"][0]["description"], "Which dock (model type std::string)");
  EXPECT_EQ(d["actions"][1]["name"], "Beep");
  EXPECT_EQ(d["nodes"][0]["name"], "TryInOrder");
  EXPECT_EQ(d["nodes"][0]["as"], "Sequence");
  EXPECT_EQ(d["nodes"][1]["ports"][0]["default"], "/time");
  for (const auto* key : {"conditions", "actions", "nodes"})
    for (const auto& entry : d[key])
      EXPECT_EQ(entry["draft"], true) << entry.dump();

  // It loads, lints with a BT042 warning per draft node and nothing else, and simulates.
  const domain::Domain loaded = domain::parse_domain_json(d.dump(1), "app.json");
  sim::check_custom_nodes(loaded, sim::builtin_node_kinds());
  verify::VerifyOptions options;
  options.domain = &loaded;
  const verify::TreeLint lint = verify::lint_tree_text(
      main_tree("<TryInOrder><IsDocked/><LogTime><DockRobot dock_id=\"a\"/></LogTime>"
                "</TryInOrder>"),
      "t.xml", options);
  std::vector<std::string> rules;
  for (const Diagnostic& f : lint.findings)
    rules.push_back(f.rule_id + "@" + std::to_string(f.begin.line) + ":" +
                    std::to_string(f.begin.column));
  EXPECT_EQ(rules,
            (std::vector<std::string>{"BT042@1:76", "BT042@1:88", "BT042@1:99", "BT042@1:108"}));
}

TEST(DomainSkeleton, TheInitCommandWritesAFileAndNeverReplacesOneUnasked) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("btcheck_init_" + std::to_string(::getpid()));
  std::filesystem::remove(out);
  const auto first =
      run_cli({"init", "--model", "fixtures/custom_nodes/app_nodes.xml", "-o", out.string()});
  EXPECT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.err,
            "btcheck init: 1 action, 1 condition, 2 nodes written as drafts; fill them in and "
            "remove each `\"draft\": true`\n");
  const std::string written = testing::slurp(out);
  EXPECT_NE(written.find("\"name\": \"DockRobot\""), std::string::npos);
  const auto again =
      run_cli({"init", "--model", "fixtures/custom_nodes/app_nodes.xml", "-o", out.string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("the output exists"), std::string::npos) << again.err;
  EXPECT_EQ(testing::slurp(out), written);
  const auto forced = run_cli({"init", "--model", "fixtures/custom_nodes/app_nodes.xml", "-o",
                               out.string(), "--force", "--name", "dock"});
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(testing::slurp(out).find("\"domain\": \"dock\""), std::string::npos);
  const auto over_input = run_cli({"init", "--model", "fixtures/custom_nodes/app_nodes.xml", "-o",
                                   "fixtures/custom_nodes/app_nodes.xml", "--force"});
  EXPECT_EQ(over_input.exit_code, 2);
  // Commands that load the domain name its drafts on stderr.
  const auto sim = run_cli({"api", out.string()});
  EXPECT_NE(sim.err.find("note: 4 entries are drafts that `btcheck init` wrote"), std::string::npos)
      << sim.err;
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace btcheck
