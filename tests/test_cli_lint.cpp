// `btcheck lint` end to end: exit codes, --fail-on, globs (quoted too), -o, and the SARIF fields
// GitHub code scanning needs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

using btcheck::testing::run_cli;

TEST(CliLint, ExitCodesFollowFailOn) {
  EXPECT_EQ(run_cli({"lint", "fixtures/verify/BT003_good.xml"}).exit_code, 0);
  const auto bad = run_cli({"lint", "fixtures/verify/BT003_bad.xml"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.out.rfind("fixtures/verify/BT003_bad.xml:3:5: error[BT003]: `Inverter` is a "
                          "decorator and takes exactly 1 child, has 2\n",
                          0),
            0u)
      << bad.out;
  // A warning only: clean at the default --fail-on error, a finding at --fail-on warning.
  EXPECT_EQ(run_cli({"lint", "fixtures/verify/BT014_bad.xml"}).exit_code, 0);
  EXPECT_EQ(run_cli({"lint", "fixtures/verify/BT014_bad.xml", "--fail-on", "warning"}).exit_code,
            1);
}

TEST(CliLint, MalformedXmlIsAFindingMissingFileIsUnusable) {
  const auto malformed = run_cli({"lint", "fixtures/verify/BT001_bad.xml", "--format", "github"});
  EXPECT_EQ(malformed.exit_code, 1);
  EXPECT_NE(malformed.out.find("::error file=fixtures/verify/BT001_bad.xml,line=5,col=5,"
                               "title=BT001::malformed XML: mismatched element"),
            std::string::npos)
      << malformed.out;
  const auto missing = run_cli({"lint", "fixtures/verify/nope.xml"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err,
            "fixtures/verify/nope.xml: error: cannot open `fixtures/verify/nope.xml`: "
            "no such file\n");
  EXPECT_EQ(run_cli({"lint", "fixtures/verify/BT003_good.xml", "--format", "yaml"}).exit_code, 2);
  EXPECT_EQ(run_cli({"lint", "fixtures/verify/BT024_bad.xml", "--domain", "fixtures/nope.pddl"})
                .exit_code,
            2);
}

TEST(CliLint, QuotedGlobsAreExpandedAndUnmatchedGlobsAreUnusable) {
  const auto run = run_cli({"lint", "fixtures/verify/BT00[12]_*.xml", "--format", "junit"});
  EXPECT_EQ(run.exit_code, 1);
  for (const char* file : {"BT001_bad.xml", "BT001_good.xml", "BT002_bad.xml", "BT002_good.xml"})
    EXPECT_NE(run.out.find(std::string("<testsuite name=\"fixtures/verify/") + file),
              std::string::npos)
        << file;
  const auto recursive = run_cli({"lint", "fixtures/verify/**/cycle_*.xml", "--format", "json"});
  EXPECT_EQ(recursive.exit_code, 1);  // each file of the cycle sees it
  EXPECT_EQ(run_cli({"lint", "fixtures/verify/*.nothing"}).exit_code, 2);
}

TEST(CliLint, TaskChecksAndOutputFile) {
  const std::string out_file = ::testing::TempDir() + "btcheck_lint_out.txt";
  const auto run = run_cli(
      {"lint", "fixtures/verify/BT027_bad.xml", "--domain", "fixtures/verify/rooms.pddl", "--task",
       "fixtures/verify/rooms_task.pddl", "--format", "feedback", "-o", out_file});
  EXPECT_EQ(run.exit_code, 0);  // warnings only
  EXPECT_EQ(run.out, "");
  const std::string text = btcheck::testing::slurp(out_file);
  EXPECT_NE(text.find("line 5, warning BT027: `unlock()` is never ticked in any initial state of "
                      "the task"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("line 4, warning BT028: condition `(power)` returned FAILURE in every run"),
            std::string::npos)
      << text;
}

TEST(CliLint, SarifHasTheFieldsCodeScanningNeeds) {
  const auto run = run_cli({"lint", "fixtures/verify/BT005_bad.xml", "--format", "sarif"});
  EXPECT_EQ(run.exit_code, 1);
  const auto log = nlohmann::json::parse(run.out);
  EXPECT_EQ(log.at("version"), "2.1.0");
  EXPECT_EQ(log.at("$schema"), "https://json.schemastore.org/sarif-2.1.0.json");
  const auto& sarif_run = log.at("runs").at(0);
  EXPECT_EQ(sarif_run.at("tool").at("driver").at("name"), "btcheck");
  std::set<std::string> rule_ids;
  for (const auto& rule : sarif_run.at("tool").at("driver").at("rules")) {
    rule_ids.insert(rule.at("id").get<std::string>());
    EXPECT_FALSE(rule.at("shortDescription").at("text").get<std::string>().empty());
    EXPECT_FALSE(rule.at("fullDescription").at("text").get<std::string>().empty());
    EXPECT_FALSE(rule.at("help").at("text").get<std::string>().empty());
  }
  for (int i = 1; i <= 31; ++i) {
    const std::string id = (i < 10 ? "BT00" : "BT0") + std::to_string(i);
    EXPECT_EQ(rule_ids.count(id), 1u) << id;
  }
  const auto& results = sarif_run.at("results");
  ASSERT_EQ(results.size(), 1u);
  const auto& result = results.at(0);
  EXPECT_EQ(result.at("ruleId"), "BT005");
  EXPECT_EQ(result.at("level"), "error");
  EXPECT_EQ(result.at("message").at("text").get<std::string>().rfind(
                "`Parallel` has no port `success_threshold`: that is the format-3 name of "
                "`success_count`",
                0),
            0u);
  const auto& physical = result.at("locations").at(0).at("physicalLocation");
  EXPECT_EQ(physical.at("artifactLocation").at("uri"), "fixtures/verify/BT005_bad.xml");
  EXPECT_EQ(physical.at("artifactLocation").at("uriBaseId"), "%SRCROOT%");
  const auto& region = physical.at("region");
  EXPECT_EQ(region.at("startLine"), 3);
  EXPECT_EQ(region.at("startColumn"), 15);
  EXPECT_EQ(region.at("endLine"), 3);
  EXPECT_EQ(region.at("endColumn"), 16);
}
