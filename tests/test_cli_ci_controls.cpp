// `btcheck lint`'s CI controls (docs/ci.md): --select/--ignore, inline suppression, the
// configuration file, --exclude and model files in a glob, a repeatable --model,
// --fail-on-verdict, spans that agree between JSON and SARIF, SARIF fixes and --fix.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using btcheck::testing::run_cli;
using btcheck::testing::slurp;

// A fresh folder under the test temporary directory (absolute, so the working directory of
// the CLI, the source directory, does not matter).
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("btcheck_ci_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// "BT019@3 BT014@4 ..." of a JSON report, in its order.
std::string codes_and_lines(const std::string& json_report) {
  std::string out;
  for (const auto& d : nlohmann::json::parse(json_report)) {
    if (!out.empty()) out += ' ';
    out += d.at("code").get<std::string>() + "@" +
           std::to_string(d.at("location").at("row").get<int>());
  }
  return out;
}

const std::string kNav2 = "../shared/fixtures/external/nav2";

TEST(CliCiControls, SelectAndIgnoreTakeCodesAndPrefixes) {
  const std::vector<std::string> files = {"fixtures/verify/BT019_bad.xml",
                                          "fixtures/verify/BT014_bad.xml",
                                          "fixtures/verify/BT003_bad.xml", "--no-config"};
  auto lint = [&](std::vector<std::string> options) {
    std::vector<std::string> args = {"lint", "--format", "json"};
    args.insert(args.end(), files.begin(), files.end());
    args.insert(args.end(), options.begin(), options.end());
    return run_cli(args);
  };
  const auto all = lint({});
  EXPECT_EQ(codes_and_lines(all.out), "BT003@3 BT014@5 BT019@3") << all.out;
  const auto prefix = lint({"--select", "BT01"});
  EXPECT_EQ(codes_and_lines(prefix.out), "BT014@5 BT019@3");
  EXPECT_EQ(prefix.exit_code, 0);  // warnings only
  // The longest selector wins: BT019 is ignored although BT01 is selected, and the other way.
  EXPECT_EQ(codes_and_lines(lint({"--select", "BT01", "--ignore", "BT019"}).out), "BT014@5");
  EXPECT_EQ(codes_and_lines(lint({"--ignore", "BT", "--select", "BT019"}).out), "BT019@3");
  EXPECT_EQ(codes_and_lines(lint({"--select", "BT003,BT014"}).out), "BT003@3 BT014@5");
  EXPECT_EQ(codes_and_lines(lint({"--ignore", "ALL"}).out), "");
  // A selector that is malformed or matches no rule is a mistake of the CI job: exit 2.
  const auto lower = lint({"--select", "bt019"});
  EXPECT_EQ(lower.exit_code, 2);
  EXPECT_EQ(lower.err,
            "--select: error: `bt019` is not a rule code or prefix; did you mean `BT019`, "
            "`BT009` or `BT010`?\n  help: give codes or prefixes such as BT018, BT0 or CB, "
            "separated by commas\n");
  const auto unknown = lint({"--ignore", "BT999"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err.rfind("--ignore: error: `BT999` matches no rule", 0), 0u) << unknown.err;
}

TEST(CliCiControls, InlineSuppressionCoversTheNextNodeOrItsOwnLine) {
  const fs::path dir = fresh_folder("suppress");
  write(dir / "t.xml", R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <!-- btcheck: ignore BT005 -->
      <Script code="x := 1"
              other="1"/>
      <ReactiveSequence> <!-- btcheck: ignore BT019, BT036 -->
        <Sleep msec="10"/>
        <Sleep msec="20"/>
      </ReactiveSequence>
      <Script code="y := 1" more="2"/>
      <inverter><AlwaysSuccess/></inverter> <!-- btcheck: ignore BT0 -->
    </Sequence>
  </BehaviorTree>
</root>
)");
  const std::string code =
      "# btcheck: ignore-file[CB022]\n"
      "def main():\n"
      "    if robot_at('kitchen'):  # btcheck: ignore[CB009]\n"
      "        # btcheck: ignore[CB005]\n"
      "        return pick('cup')\n"
      "    return go_to('nowhere')\n";
  write(dir / "code.py", code);
  std::string plain = code;  // the same code without the comments
  for (std::size_t at; (at = plain.find("# btcheck")) != std::string::npos;)
    plain.erase(at, plain.find('\n', at) - at);
  write(dir / "plain.py", plain);
  const auto tree = run_cli({"lint", (dir / "t.xml").string(), "--format", "json", "--no-config"});
  EXPECT_EQ(codes_and_lines(tree.out), "BT005@11") << tree.out;  // only the uncovered one
  auto lint_code = [&](const std::string& file) {
    return codes_and_lines(
        run_cli({"lint", (dir / file).string(), "--domain", "fixtures/verify/rooms.pddl",
                 "--format", "json", "--no-config"})
            .out);
  };
  EXPECT_EQ(lint_code("plain.py"), "CB022@2 CB009@3 CB013@3 CB005@5");
  EXPECT_EQ(lint_code("code.py"), "CB013@3");
}

TEST(CliCiControls, ConfigurationIsFoundUpwardFromTheLintedFile) {
  const fs::path dir = fresh_folder("config");
  write(dir / "trees" / "a" / "t.xml", slurp("fixtures/verify/BT019_bad.xml"));
  write(dir / "trees" / "a" / "u.xml", slurp("fixtures/verify/BT014_bad.xml"));
  const std::string t = (dir / "trees" / "a" / "t.xml").string();
  // Nothing configured: BT019 is a warning, exit 0.
  EXPECT_EQ(run_cli({"lint", t}).exit_code, 0);
  write(dir / "btcheck.toml", "fail-on = \"warning\"\n");
  EXPECT_EQ(run_cli({"lint", t}).exit_code, 1);
  EXPECT_EQ(run_cli({"lint", t, "--no-config"}).exit_code, 0);
  EXPECT_EQ(run_cli({"lint", t, "--fail-on", "error"}).exit_code, 0);  // the command line wins
  // A nearer pyproject.toml with [tool.btcheck] wins; one without the table is skipped.
  write(dir / "trees" / "a" / "pyproject.toml", "[tool.black]\nline-length = 100\n");
  EXPECT_EQ(run_cli({"lint", t}).exit_code, 1);
  write(dir / "trees" / "pyproject.toml",
        "[tool.btcheck]\nignore = [\"BT019\"]\nfail-on = \"warning\"\n"
        "exclude = [\"a/u.xml\"]\n");
  const auto ignored =
      run_cli({"lint", (dir / "trees" / "a" / "*.xml").string(), "--format", "json"});
  EXPECT_EQ(ignored.exit_code, 0) << ignored.out << ignored.err;
  EXPECT_EQ(ignored.out, "[]\n");  // BT019 ignored, u.xml (BT014) excluded from the glob
  // Mistakes in the file are exit 2 with its place.
  write(dir / "trees" / "pyproject.toml", "[tool.btcheck]\nignore = [\"BT019\"]\nfial-on = 1\n");
  const auto typo = run_cli({"lint", t});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_EQ(
      typo.err,
      (dir / "trees" / "pyproject.toml").string() +
          ":3: error: unknown setting `fial-on`; did you mean `fail-on`? "
          "(settings: select, ignore, exclude, model, fail-on, fail-on-verdict, blackboard)\n");
  write(dir / "trees" / "pyproject.toml", "[tool.btcheck]\nselect = [\"BT019\"\n");
  const auto broken = run_cli({"lint", t});
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("pyproject.toml:3: error: not valid TOML: Unclosed array"),
            std::string::npos)
      << broken.err;
  write(dir / "trees" / "pyproject.toml", "[tool.btcheck]\nselect = \"XX\"\n");
  EXPECT_EQ(run_cli({"lint", t}).exit_code, 2);  // matches no rule
  EXPECT_EQ(run_cli({"lint", t, "--config", (dir / "btcheck.toml").string()}).exit_code, 1);
}

TEST(CliCiControls, ModelFilesInAGlobAreModelsAndExcludeLeavesFilesOut) {
  const auto run = run_cli({"lint", kNav2 + "/**/*.xml", "--format", "json", "--no-config"});
  const std::string model = kNav2 + "/nav2_behavior_tree/nav2_tree_nodes.xml";
  std::vector<std::string> unknown;
  for (const auto& d : nlohmann::json::parse(run.out)) {
    EXPECT_NE(d.at("filename"), model) << "the model file is no tree: " << run.out;
    EXPECT_NE(d.at("code"), "BT009") << run.out;
    if (d.at("code") == "BT002") unknown.push_back(d.at("message"));
  }
  // Every Nav2 node is known from the model; the one unknown type is the docking example's typo.
  EXPECT_EQ(unknown, std::vector<std::string>{"unknown node type `inverter`; did you mean "
                                              "`Inverter`?"});
  const auto excluded =
      run_cli({"lint", kNav2 + "/**/*.xml", "--exclude", "**/nav2_bt_navigator/**", "--exclude",
               "application_*.xml", "--format", "json", "--no-config"});
  EXPECT_EQ(excluded.exit_code, 2);  // only the model file is left
  EXPECT_EQ(excluded.err.rfind("../shared/fixtures/external/nav2/**/*.xml: error: nothing to "
                               "lint: every file given holds only node models",
                               0),
            0u)
      << excluded.err;
  // A file named as such is never excluded.
  const std::string follow = kNav2 + "/nav2_bt_navigator/behavior_trees/follow_point.xml";
  EXPECT_EQ(run_cli({"lint", follow, "--exclude", "**", "-m", model, "--no-config"}).exit_code, 0);
}

TEST(CliCiControls, ModelIsRepeatable) {
  const fs::path dir = fresh_folder("models");
  write(dir / "a.xml", R"(<root BTCPP_format="4"><TreeNodesModel><Action ID="Grab">
    <input_port name="what"/></Action></TreeNodesModel></root>)");
  write(dir / "b.xml", R"(<root BTCPP_format="4"><TreeNodesModel><Action ID="Drop"/>
    </TreeNodesModel></root>)");
  write(dir / "t.xml", R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>
    <Grab what="cup"/><Drop/><Grap/></Sequence></BehaviorTree></root>)");
  const auto run =
      run_cli({"lint", (dir / "t.xml").string(), "-m", (dir / "a.xml").string(), "--model",
               (dir / "b.xml").string(), "--format", "json", "--no-config"});
  EXPECT_EQ(codes_and_lines(run.out), "BT002@2") << run.out;
  EXPECT_NE(run.out.find("unknown node type `Grap`; did you mean `Grab`?"), std::string::npos)
      << run.out;
}

TEST(CliCiControls, FailOnVerdictGatesOnTheSimulatedVerdict) {
  const std::vector<std::string> task = {"--domain", "fixtures/verify/rooms.pddl", "--task",
                                         "fixtures/verify/rooms_task.pddl", "--no-config"};
  auto lint = [&](const std::string& file, std::vector<std::string> extra) {
    std::vector<std::string> args = {"lint", file};
    args.insert(args.end(), task.begin(), task.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args).exit_code;
  };
  EXPECT_EQ(lint("fixtures/verify/BT031_bad.xml", {}), 0);  // the verdict is a warning
  EXPECT_EQ(lint("fixtures/verify/BT031_bad.xml", {"--fail-on-verdict"}), 1);
  // A good verdict passes (the door is open in this task).
  const fs::path dir = fresh_folder("verdict");
  write(dir / "open.pddl",
        "(define (problem open) (:domain rooms) (:objects kitchen hall - room cup - item)\n"
        "  (:init (door-open)) (:goal (at kitchen)))\n");
  write(dir / "go.xml", R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <go to="kitchen"/></BehaviorTree></root>)");
  EXPECT_EQ(run_cli({"lint", (dir / "go.xml").string(), "--domain", "fixtures/verify/rooms.pddl",
                     "--task", (dir / "open.pddl").string(), "--fail-on-verdict", "--no-config"})
                .exit_code,
            0);
  const auto no_task =
      run_cli({"lint", "fixtures/verify/BT031_bad.xml", "--fail-on-verdict", "--no-config"});
  EXPECT_EQ(no_task.exit_code, 2);
  EXPECT_EQ(no_task.err,
            "--fail-on-verdict: error: --fail-on-verdict needs --task\n  help: the verdict is "
            "the simulator's, over the task's initial states\n");
}

TEST(CliCiControls, JsonAndSarifSpansAgreeAndSarifCarriesTheFixes) {
  const std::string file = "fixtures/verify/BT036_bad.xml";
  const auto json = nlohmann::json::parse(
      run_cli({"lint", file, "fixtures/verify/BT005_bad.xml", "--format", "json"}).out);
  const auto sarif = nlohmann::json::parse(
      run_cli({"lint", file, "fixtures/verify/BT005_bad.xml", "--format", "sarif"}).out);
  const auto& results = sarif.at("runs").at(0).at("results");
  ASSERT_EQ(json.size(), results.size());
  ASSERT_EQ(json.size(), 3u);
  for (std::size_t i = 0; i < json.size(); ++i) {
    const auto& region = results[i].at("locations").at(0).at("physicalLocation").at("region");
    EXPECT_EQ(json[i].at("location").at("row"), region.at("startLine"));
    EXPECT_EQ(json[i].at("location").at("column"), region.at("startColumn"));
    EXPECT_EQ(json[i].at("end_location").at("row"), region.at("endLine"));
    EXPECT_EQ(json[i].at("end_location").at("column"), region.at("endColumn"));
    // Every finding with a fix has it in SARIF, edit for edit.
    if (json[i].at("fix").is_null()) {
      EXPECT_FALSE(results[i].contains("fixes"));
      continue;
    }
    const auto& edits = json[i].at("fix").at("edits");
    const auto& change = results[i].at("fixes").at(0).at("artifactChanges").at(0);
    EXPECT_EQ(change.at("artifactLocation").at("uri"), file);
    ASSERT_EQ(change.at("replacements").size(), edits.size());
    for (std::size_t e = 0; e < edits.size(); ++e) {
      const auto& replacement = change.at("replacements")[e];
      EXPECT_EQ(replacement.at("insertedContent").at("text"), edits[e].at("content"));
      EXPECT_EQ(replacement.at("deletedRegion").at("startColumn"),
                edits[e].at("location").at("column"));
      EXPECT_EQ(replacement.at("deletedRegion").at("endColumn"),
                edits[e].at("end_location").at("column"));
    }
  }
  EXPECT_EQ(results[0].at("ruleId"), "BT005");
  EXPECT_EQ(results[1].at("fixes").at(0).at("description").at("text"),
            "write <AlwaysSuccess/> in the compact form");
}

TEST(CliCiControls, FixWritesTheSafeFixesAndNeverAFileItCouldNotRead) {
  const fs::path dir = fresh_folder("fix");
  write(dir / "t.xml", slurp("fixtures/verify/BT036_bad.xml"));
  write(dir / "typo.xml", R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <inverter>
      <AlwaysSuccess/>
    </inverter>
  </BehaviorTree>
</root>
)");
  const std::string malformed = slurp("fixtures/verify/BT001_bad.xml");
  write(dir / "bad.xml", malformed);
  const auto run = run_cli({"lint", (dir / "*.xml").string(), "--fix", "--no-config"});
  EXPECT_EQ(run.exit_code, 1);  // bad.xml is still malformed
  EXPECT_EQ(slurp(dir / "bad.xml"), malformed);
  EXPECT_EQ(slurp(dir / "typo.xml"), R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Inverter>
      <AlwaysSuccess/>
    </Inverter>
  </BehaviorTree>
</root>
)");
  const std::string fixed = slurp(dir / "t.xml");
  EXPECT_NE(fixed.find("      <AlwaysSuccess/>\n      <AlwaysSuccess></AlwaysSuccess>\n"),
            std::string::npos)
      << fixed;
  // The report is of the files as fixed: only the malformed file's finding is left.
  EXPECT_EQ(run.out.find("BT036"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("BT002"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("error[BT001]"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("t.xml: 2 fixes made"), std::string::npos) << run.err;
  // One-off typos of a port, a SubTree's tree and the main tree get fixes too; a name with no
  // single close match (`Retry`) does not.
  const std::string typos = R"(<root BTCPP_format="4" main_tree_to_execute="Mian">
  <BehaviorTree ID="Main">
    <Sequence>
      <Sleep msek="10"/>
      <SubTree ID="Commn"/>
      <Retry num_attempts="2"><AlwaysSuccess/></Retry>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Common">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
)";
  write(dir / "ids.xml", typos);
  const auto ids = run_cli({"lint", (dir / "ids.xml").string(), "--fix", "--no-config"});
  EXPECT_EQ(ids.exit_code, 1);
  EXPECT_NE(ids.err.find("ids.xml: 3 fixes made"), std::string::npos) << ids.err;
  std::string expected = typos;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"\"Mian\"", "\"Main\""}, {"msek", "msec"}, {"\"Commn\"", "\"Common\""}})
    expected.replace(expected.find(from), from.size(), to);
  EXPECT_EQ(slurp(dir / "ids.xml"), expected);
  // Code too, round after round: the fix of CB005 uncovers CB016, whose fix quotes the object.
  write(dir / "c.py",
        "def main():\n    \"\"\"Go.\"\"\"\n    if door_open():\n"
        "        return go(kitchen)\n    else:\n        return False\n");
  const auto code = run_cli({"lint", (dir / "c.py").string(), "--domain",
                             "fixtures/verify/rooms.pddl", "--fix", "--no-config"});
  EXPECT_EQ(code.exit_code, 0) << code.out;
  EXPECT_EQ(slurp(dir / "c.py"),
            "def main():\n    \"\"\"Go.\"\"\"\n    if door_open():\n        if go(\"kitchen\"):\n"
            "            return True\n        else:\n            return False\n    else:\n"
            "        return False\n");
  // A second run has nothing left to fix and changes nothing.
  const auto again = run_cli({"lint", (dir / "t.xml").string(), "--fix", "--no-config"});
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.err, "");
  EXPECT_EQ(slurp(dir / "t.xml"), fixed);
}

}  // namespace

namespace {

// The properties SARIF 2.1.0 requires (sarif-schema-2.1.0.json: `required`, `minItems`,
// `minimum`) of every object btcheck's log holds, checked over a run with fixes.
void expect_region(const nlohmann::json& region) {
  ASSERT_TRUE(region.is_object());
  EXPECT_GE(region.at("startLine").get<int>(), 1);
  for (const char* key : {"startColumn", "endLine", "endColumn"})
    if (region.contains(key)) {
      EXPECT_GE(region.at(key).get<int>(), 1) << key;
    }
  if (region.contains("endLine")) {
    EXPECT_GE(region.at("endLine"), region.at("startLine"));
  }
}

void expect_artifact_location(const nlohmann::json& location) {
  EXPECT_TRUE(location.at("uri").is_string());
  if (location.contains("uriBaseId")) {
    EXPECT_TRUE(location.at("uriBaseId").is_string());
  }
}

TEST(CliCiControls, SarifWithFixesHasEveryPropertySarif210Requires) {
  const auto run =
      run_cli({"lint", "fixtures/verify/BT036_bad.xml", "fixtures/verify/BT002_bad.xml",
               "fixtures/verify/BT005_bad.xml", "--format", "sarif", "--no-config"});
  const auto log = nlohmann::json::parse(run.out);
  EXPECT_EQ(log.at("version"), "2.1.0");
  ASSERT_GE(log.at("runs").size(), 1u);
  int fixes = 0;
  for (const auto& sarif_run : log.at("runs")) {
    const auto& driver = sarif_run.at("tool").at("driver");
    EXPECT_TRUE(driver.at("name").is_string());
    for (const auto& rule : driver.at("rules"))
      EXPECT_TRUE(rule.at("id").is_string());
    for (const auto& result : sarif_run.at("results")) {
      EXPECT_TRUE(result.at("message").at("text").is_string());
      for (const auto& location : result.at("locations")) {
        const auto& physical = location.at("physicalLocation");
        expect_artifact_location(physical.at("artifactLocation"));
        if (physical.contains("region")) expect_region(physical.at("region"));
      }
      if (!result.contains("fixes")) continue;
      for (const auto& fix : result.at("fixes")) {
        ++fixes;
        EXPECT_TRUE(fix.at("description").at("text").is_string());
        ASSERT_GE(fix.at("artifactChanges").size(), 1u);
        for (const auto& change : fix.at("artifactChanges")) {
          expect_artifact_location(change.at("artifactLocation"));
          ASSERT_GE(change.at("replacements").size(), 1u);
          for (const auto& replacement : change.at("replacements")) {
            expect_region(replacement.at("deletedRegion"));
            EXPECT_TRUE(replacement.at("insertedContent").at("text").is_string());
          }
        }
      }
    }
  }
  EXPECT_EQ(fixes, 3);  // BT036's two findings, BT002's SequenceStar -> SequenceWithMemory
}

}  // namespace

namespace {

// The JSON report holds exactly one finding, BT038 at `severity` with `message`.
void expect_one_bt038(const std::string& json_report, const std::string& severity,
                      const std::string& message) {
  const auto findings = nlohmann::json::parse(json_report);
  ASSERT_EQ(findings.size(), 1u) << json_report;
  EXPECT_EQ(findings[0].at("code"), "BT038");
  EXPECT_EQ(findings[0].at("severity"), severity);
  EXPECT_EQ(findings[0].at("message"), message);
}

const std::string kNav2Entries =
    "goal,goals,path,route_path,tracking_feedback,selected_planner,selected_controller";

TEST(CliBlackboardChecks, StockNav2IsCleanOnceTheApplicationsEntriesAreDeclared) {
  const std::string trees = kNav2 + "/nav2_bt_navigator/**/*.xml";
  const std::string model = kNav2 + "/nav2_behavior_tree/nav2_tree_nodes.xml";
  // Without declarations BT018 warns on the intended pattern ({path} read before it is computed).
  const auto undeclared =
      run_cli({"lint", trees, "-m", model, "--fail-on", "warning", "--no-config"});
  EXPECT_EQ(undeclared.exit_code, 1);
  EXPECT_NE(undeclared.out.find("warning[BT018]"), std::string::npos);
  const auto declared = run_cli({"lint", trees, "-m", model, "--fail-on", "warning", "--blackboard",
                                 kNav2Entries, "--no-config"});
  EXPECT_EQ(declared.exit_code, 0) << declared.out;
  EXPECT_EQ(declared.out, "0 errors, 0 warnings\n");
}

TEST(CliBlackboardChecks, ATypoOfAnEntryIsAnErrorWithDidYouMeanOnceEntriesAreDeclared) {
  const fs::path dir = fresh_folder("typo");
  std::string tree =
      slurp(kNav2 + "/nav2_bt_navigator/behavior_trees/navigate_w_replanning_time.xml");
  const std::size_t at = tree.find("goal=\"{goal}\"");
  ASSERT_NE(at, std::string::npos);
  tree.replace(at, 13, "goal=\"{goa1}\"");
  write(dir / "t.xml", tree);
  const std::string model = kNav2 + "/nav2_behavior_tree/nav2_tree_nodes.xml";
  const auto run = run_cli({"lint", (dir / "t.xml").string(), "-m", model, "--blackboard",
                            kNav2Entries, "--format", "json", "--no-config"});
  EXPECT_EQ(run.exit_code, 1);
  expect_one_bt038(run.out, "error",
                   "`ComputePathToPose` reads the blackboard entry `{goa1}`, which nothing "
                   "writes: no node of the tree, and it is not among the entries the application "
                   "sets; did you mean `{goal}`?");
  // The same entries from the configuration file.
  write(dir / "btcheck.toml", "blackboard = [\"goal\", \"path\"]\nmodel = [\"" +
                                  fs::absolute(model).lexically_normal().string() + "\"]\n");
  const auto configured = run_cli({"lint", (dir / "t.xml").string(), "--format", "json"});
  EXPECT_NE(configured.out.find("did you mean `{goal}`?"), std::string::npos) << configured.out;
}

TEST(CliBlackboardChecks, ModelsGiveRequiredPortsAndChildCounts) {
  const fs::path dir = fresh_folder("model_counts");
  write(dir / "nodes.xml", R"(<root BTCPP_format="4"><TreeNodesModel>
  <Control ID="RecoveryNode" children="2"><input_port name="number_of_retries" default="1"/>
  </Control>
  <Action ID="Spin"><input_port name="spin_dist" required="true"/><input_port name="server_name"/>
  </Action>
</TreeNodesModel></root>)");
  write(dir / "t.xml", R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
  <RecoveryNode>
    <Spin spin_dist="1.57"/>
    <Spin/>
    <Spin spin_dist="3"/>
  </RecoveryNode></BehaviorTree></root>)");
  const auto run = run_cli({"lint", (dir / "t.xml").string(), "-m", (dir / "nodes.xml").string(),
                            "--format", "json", "--no-config"});
  EXPECT_EQ(codes_and_lines(run.out), "BT003@2 BT004@4") << run.out;
  const auto findings = nlohmann::json::parse(run.out);
  EXPECT_EQ(findings[0].at("message"),
            "`RecoveryNode` is a control and takes exactly 2 children, has 3");
  EXPECT_EQ(findings[1].at("message"),
            "`Spin` needs the port `spin_dist` (required by its model, " +
                (dir / "nodes.xml").string() + ":4:3)");
  // A `children` that is no count makes the model file unusable: exit 2 with its place.
  write(dir / "bad.xml", R"(<root BTCPP_format="4"><TreeNodesModel>
  <Control ID="Bad" children="3..1"/></TreeNodesModel></root>)");
  const auto bad =
      run_cli({"lint", (dir / "t.xml").string(), "-m", (dir / "bad.xml").string(), "--no-config"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, (dir / "bad.xml").string() +
                         ":2:21: error: `children` of node model `Bad` must be a count (\"2\"), "
                         "a range (\"1..3\") or a lower bound (\"2..\"), got `3..1`\n");
}

}  // namespace

namespace {

// Two more of 4.10's load-time refusals (docs/rules.md, the table's rows 7 and 25).
TEST(CliLoadTimeChecks, ASecondTreeNodesModelAndAnUnremappedMandatorySubTreePort) {
  const fs::path dir = fresh_folder("load_time");
  write(dir / "t.xml", R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <TreeNodesModel>
    <SubTree ID="Go"><input_port name="target"/><input_port name="speed" default="1"/></SubTree>
  </TreeNodesModel>
  <TreeNodesModel/>
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Go"/>
      <SubTree ID="Go" target="{t}"/>
      <SubTree ID="Go" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Go">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
)");
  const auto run = run_cli({"lint", (dir / "t.xml").string(), "--format", "json", "--no-config"});
  EXPECT_EQ(codes_and_lines(run.out), "BT023@5 BT004@8") << run.out;
  const auto findings = nlohmann::json::parse(run.out);
  EXPECT_EQ(findings[0].at("message"),
            "a second <TreeNodesModel> (the first is at line 2): BehaviorTree.CPP 4.10 supports "
            "only one in a file");
  EXPECT_EQ(findings[1].at("message"),
            "SubTree `Go` does not remap `target`, which its model (" + (dir / "t.xml").string() +
                ":3:5) declares without a default; BehaviorTree.CPP 4.10 refuses to load the tree");
}

}  // namespace

namespace {

// Without declared entries, a one-off typo of an entry a node model defaults a port to is
// reported (a warning), with the did-you-mean; an unrelated unwritten entry is not.
TEST(CliBlackboardChecks, ATypoOfAModelsKnownEntryIsAWarningWithoutDeclarations) {
  const fs::path dir = fresh_folder("model_entries");
  write(dir / "t.xml", R"(<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="Go"><input_port name="goal" default="{goal}"/></Action>
  </TreeNodesModel>
  <BehaviorTree ID="Main">
    <Sequence>
      <Go goal="{goa1}"/>
      <Go goal="{target}"/>
    </Sequence>
  </BehaviorTree>
</root>
)");
  const auto run = run_cli({"lint", (dir / "t.xml").string(), "--format", "json", "--no-config"});
  EXPECT_EQ(run.exit_code, 0);
  expect_one_bt038(run.out, "warning",
                   "`Go` reads the blackboard entry `{goa1}`, which nothing writes: no node of the "
                   "tree, and no entry is declared as set by the application; did you mean "
                   "`{goal}`?");
}

}  // namespace

namespace {

// BT040 is about entries nothing typed; one the application sets has its value's type.
TEST(CliLoadTimeChecks, ALiteralIntoAnUntypedEntryUnlessTheApplicationSetsIt) {
  const std::string bad = "fixtures/verify/BT040_bad.xml";
  EXPECT_EQ(codes_and_lines(run_cli({"lint", bad, "--format", "json", "--no-config"}).out),
            "BT040@7");
  EXPECT_EQ(
      run_cli({"lint", bad, "--format", "json", "--no-config", "--blackboard", "message"}).out,
      "[]\n");
}

}  // namespace

namespace {

// The entries the application sets, declared in a node model file (<BlackboardEntry>), which
// may hold nothing else.
TEST(CliBlackboardChecks, ANodeModelFileCanDeclareTheApplicationsEntries) {
  const fs::path dir = fresh_folder("model_declares");
  write(dir / "entries.xml", R"(<root BTCPP_format="4"><TreeNodesModel>
  <BlackboardEntry name="goal"/><BlackboardEntry name="path"/>
</TreeNodesModel></root>)");
  const std::string trees = kNav2 + "/nav2_bt_navigator/behavior_trees/navigate_w_replanning_*.xml";
  const std::string model = kNav2 + "/nav2_behavior_tree/nav2_tree_nodes.xml";
  const auto run = run_cli({"lint", trees, "-m", model, "-m", (dir / "entries.xml").string(),
                            "--fail-on", "warning", "--no-config"});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  // In a glob, the declaring file is recognised as a model file too.
  write(dir / "t.xml", R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Sleep msec="{delai}"/></BehaviorTree></root>)");
  write(dir / "nodes.xml", R"(<root BTCPP_format="4"><TreeNodesModel>
  <BlackboardEntry name="delay"/></TreeNodesModel></root>)");
  const auto glob = run_cli({"lint", (dir / "*.xml").string(), "--exclude", "entries.xml",
                             "--format", "json", "--no-config"});
  EXPECT_EQ(codes_and_lines(glob.out), "BT038@2") << glob.out;
  EXPECT_NE(glob.out.find("did you mean `{delay}`?"), std::string::npos) << glob.out;
  write(dir / "bad.xml", R"(<root BTCPP_format="4"><TreeNodesModel>
  <BlackboardEntry/></TreeNodesModel></root>)");
  const auto bad =
      run_cli({"lint", (dir / "t.xml").string(), "-m", (dir / "bad.xml").string(), "--no-config"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, (dir / "bad.xml").string() +
                         ":2:3: error: <BlackboardEntry> needs a `name` attribute\n  help: declare "
                         "an entry the application sets: <BlackboardEntry name=\"goal\"/>\n");
}

}  // namespace
