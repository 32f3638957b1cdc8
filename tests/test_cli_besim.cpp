// The CLI on BeSimulator tasks (docs/besim-import.md), run as tests/test_cli_simulate.cpp runs
// it: `btcheck api` on a task file (exact output), `btcheck lint` finding an unknown node with a
// did-you-mean, `btcheck convert` both ways, the simulator's refusal of unannotated APIs, and
// verdicts with annotation files.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using btcheck::testing::CliRun;
using btcheck::testing::run_cli;
using btcheck::testing::slurp;

const std::string kWater = "fixtures/besim/water_plant/";
const std::string kMail = "fixtures/besim/deliver_mail/";

TEST(CliBesim, ApiPrintsTheTaskAsPythonStubs) {
  const CliRun run = run_cli({"api", kMail + "besim_task.json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, slurp(fs::path(BTCHECK_SOURCE_DIR) / kMail / "api.expected.py"));
}

TEST(CliBesim, LintFindsAnUnknownNodeWithADidYouMean) {
  const CliRun run =
      run_cli({"lint", kWater + "bad_unknown_node.xml", "--domain", kWater + "besim_task.json"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(
      run.out,
      "fixtures/besim/water_plant/bad_unknown_node.xml:13:9: error[BT024]: unknown API "
      "`can_is_full?`: neither a built-in node nor a condition or action of the domain; "
      "did you mean `Can_is_full?`?\n"
      "        <Condition class=\"can_is_full?\" instance_name=\"can_is_full?\"></Condition>\n"
      "        ^\n"
      "  help: a leaf must be a condition or action of the domain (--domain)\n"
      "1 error, 0 warnings\n");
  const CliRun good =
      run_cli({"lint", kWater + "good.xml", "--domain", kWater + "besim_task.json"});
  EXPECT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_EQ(good.out, "0 errors, 0 warnings\n");
}

TEST(CliBesim, ConvertsBothWaysOverTheTaskNames) {
  const fs::path code =
      fs::temp_directory_path() / ("btcheck_besim_" + std::to_string(::getpid()) + ".py");
  const CliRun to_code = run_cli({"convert", kMail + "good.xml", "--domain",
                                  kMail + "besim_task.json", "--output", code.string()});
  ASSERT_EQ(to_code.exit_code, 0) << to_code.err;
  const std::string text = slurp(code);
  // `?` is not a Python identifier character: the Python name ends in `_`.
  EXPECT_NE(text.find("    if not IsNearMailbox_():\n        if Move_to_mailbox():\n"),
            std::string::npos)
      << text;
  const CliRun to_tree = run_cli({"convert", code.string(), "--domain", kMail + "besim_task.json"});
  EXPECT_EQ(to_tree.exit_code, 0) << to_tree.err;
  EXPECT_NE(to_tree.out.find("<Condition ID=\"IsNearMailbox?\"/>"), std::string::npos)
      << to_tree.out;
  // The code simulates like the tree once the names are annotated.
  const CliRun simulated = run_cli({"simulate", code.string(), "--domain",
                                    kMail + "annotation.json", "--task", kMail + "task.json"});
  EXPECT_EQ(simulated.exit_code, 0) << simulated.out << simulated.err;
  std::error_code ec;
  fs::remove(code, ec);
}

TEST(CliBesim, SimulateRefusesUnannotatedApis) {
  const CliRun run =
      run_cli({"simulate", kWater + "good.xml", "--domain", kWater + "besim_task.json", "--task",
               kWater + "names_only_task.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "fixtures/besim/water_plant/good.xml:3:9: error: cannot simulate: 11 APIs of the "
            "tree have no effect annotation: `Can_in_gripper?` (condition), `IsNearCan?` "
            "(condition), `move_to_can` (action), `pick_up_can` (action), `Can_is_full?` "
            "(condition), `IsNearSink?` (condition), `move_to_sink` (action), `fill_can` "
            "(action), and 3 more\n"
            "  help: `fixtures/besim/water_plant/besim_task.json` gives only names and "
            "descriptions; give them a formula or effects in an annotation file (a JSON domain "
            "whose \"annotates\" names `fixtures/besim/water_plant/besim_task.json`, "
            "docs/besim-import.md) and pass that file as --domain\n");
}

TEST(CliBesim, SimulateWithAnnotations) {
  const CliRun good = run_cli({"simulate", kWater + "good.xml", "--domain",
                               kWater + "annotation.json", "--task", kWater + "task.json"});
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_EQ(good.out.rfind("fixtures/besim/water_plant/good.xml: good in all 6 initial states\n"
                           "  good 6 · bad_logic 0 · unreachable 0 · stuck 0\n",
                           0),
            0u)
      << good.out;
  const CliRun bad = run_cli({"simulate", kMail + "bad_no_open.xml", "--domain",
                              kMail + "annotation.json", "--task", kMail + "task.json"});
  EXPECT_EQ(bad.exit_code, 1) << bad.err;
  EXPECT_EQ(bad.out.rfind("fixtures/besim/deliver_mail/bad_no_open.xml: bad_logic in 3 of 6 "
                          "initial states\n"
                          "  good 3 · bad_logic 3 · unreachable 0 · stuck 0\n",
                          0),
            0u)
      << bad.out;
  const CliRun unknown = run_cli({"simulate", kWater + "bad_unknown_node.xml", "--domain",
                                  kWater + "annotation.json", "--task", kWater + "task.json"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err,
            "fixtures/besim/water_plant/bad_unknown_node.xml:13:9: error: unknown node type "
            "`can_is_full?`: neither a built-in node nor an API of the domain; did you mean "
            "`Can_is_full?`?\n");
}

// --- BeSimulator's published format: one annotation across a task's three variants --------

const std::string kPool = "fixtures/besim/clean_pool/";

CliRun simulate_variant(const std::string& variant) {
  return run_cli({"simulate", kPool + variant + "/tree.xml", "--domain", kPool + "annotation.json",
                  "--annotates", kPool + variant + "/des.json", "--task", kPool + "task.json",
                  "--no-coverage"});
}

TEST(CliBesim, OneAnnotationSimulatesEveryVariant) {
  const CliRun good = simulate_variant("good");
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_EQ(good.err, "");
  EXPECT_EQ(good.out.rfind("fixtures/besim/clean_pool/good/tree.xml: good in all 3 initial "
                           "states\n",
                           0),
            0u)
      << good.out;
  // The variant's des file has an unknown key: a warning on stderr, and the verdict as usual.
  const CliRun bad = simulate_variant("badlogic");
  EXPECT_EQ(bad.exit_code, 1) << bad.err;
  EXPECT_EQ(bad.err,
            "fixtures/besim/clean_pool/badlogic/des.json:7:98: warning[BT034]: unknown key "
            "`precondition_name` in action `pick_up_brush`; did you mean `precondition`?\n"
            "  help: BeSimulator reads only the keys it knows and btcheck ignores this one too; "
            "allowed keys: description, precondition\n");
  EXPECT_EQ(bad.out.rfind("fixtures/besim/clean_pool/badlogic/tree.xml: bad_logic in 3 of 3 "
                          "initial states\n",
                          0),
            0u)
      << bad.out;
  const CliRun unreachable = simulate_variant("unreachable");
  EXPECT_EQ(unreachable.exit_code, 1) << unreachable.err;
  EXPECT_EQ(unreachable.err, "");  // the notes on unused annotations are for lint
  EXPECT_NE(unreachable.out.find(
                "  reason: the root returned SUCCESS but the goal does not hold: `(pool-clean)` "
                "is false and `(holding-brush)` is true and `(holding-detergent)` is true\n"),
            std::string::npos)
      << unreachable.out;
}

TEST(CliBesim, LintReportsTheTaskFileWarningsAndUnusedAnnotations) {
  const CliRun run =
      run_cli({"lint", kPool + "unreachable/tree.xml", "--domain", kPool + "annotation.json",
               "--annotates", kPool + "unreachable/des.json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const std::string help =
      "  help: one annotation may serve every variant of a task, so it may annotate names this "
      "one lacks; its ";
  EXPECT_EQ(run.out,
            "fixtures/besim/clean_pool/annotation.json:27:14: note[BT035]: the annotation of "
            "`IsfaucetOpen?` is not used: it is not a condition of BeSimulator task "
            "`fixtures/besim/clean_pool/unreachable/des.json`\n"
            "    {\"name\": \"IsfaucetOpen?\", \"formula\": \"(faucet-open)\"}\n"
            "             ^\n" +
                help +
                "conditions: Brush_in_gripper?, Detergent_in_gripper?, IsNearBrush?, "
                "IsNearDetergent?, IsNearPool?\n"
                "fixtures/besim/clean_pool/annotation.json:47:14: note[BT035]: the annotation of "
                "`Place_brush_detergent_to_floor` is not used: it is not an action of "
                "BeSimulator task `fixtures/besim/clean_pool/unreachable/des.json`\n"
                "    {\"name\": \"Place_brush_detergent_to_floor\",\n"
                "             ^\n" +
                help +
                "actions: move_to_brush, pick_up_brush, move_to_detergent, pick_up_detergent, "
                "move_to_pool, ApplyDetergent, ScrubPoolWithBrush\n"
                "fixtures/besim/clean_pool/annotation.json:50:14: note[BT035]: the annotation of "
                "`TurnOnFaucetandRinsePool` is not used: it is not an action of BeSimulator task "
                "`fixtures/besim/clean_pool/unreachable/des.json`\n"
                "    {\"name\": \"TurnOnFaucetandRinsePool\",\n"
                "             ^\n" +
                help +
                "actions: move_to_brush, pick_up_brush, move_to_detergent, pick_up_detergent, "
                "move_to_pool, ApplyDetergent, ScrubPoolWithBrush\n"
                "0 errors, 0 warnings, 3 notes\n");
  // The published attribute style lints clean against the task file alone.
  const CliRun good =
      run_cli({"lint", kPool + "good/tree.xml", "--domain", kPool + "good/des.json"});
  EXPECT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_EQ(good.out, "0 errors, 0 warnings\n");
}

TEST(CliBesim, ApiPrintsTheStubsAndWarnsOnStderr) {
  const CliRun run = run_cli({"api", kPool + "badlogic/des.json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("def pick_up_brush() -> bool:"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("precondition_name"), std::string::npos) << run.out;
  EXPECT_EQ(run.err.rfind("fixtures/besim/clean_pool/badlogic/des.json:7:98: warning[BT034]: ", 0),
            0u)
      << run.err;
}

TEST(CliBesim, AnnotatesNeedsAnAnnotationFile) {
  const CliRun run =
      run_cli({"simulate", kPool + "good/tree.xml", "--domain", kPool + "good/des.json",
               "--annotates", kPool + "good/des.json", "--task", kPool + "task.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "--annotates: error: `--annotates` applies to an annotation file, and "
            "`fixtures/besim/clean_pool/good/des.json` is none: it is a BeSimulator task itself\n"
            "  help: an annotation file is a JSON domain whose \"annotates\" names a BeSimulator "
            "task (docs/besim-import.md); pass it as --domain\n");
}

}  // namespace
