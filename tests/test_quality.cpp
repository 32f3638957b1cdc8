// The quality score, dimension by dimension: each test moves one dimension with a small tree
// and checks its exact score and the words that explain it (docs/quality-score.md).
#include <gtest/gtest.h>

#include <string>

#include "btcheck/check/check.hpp"
#include "btcheck/check/quality.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::check {
namespace {

const domain::DomainAndTask& load(const std::string& folder) {
  static std::map<std::string, domain::DomainAndTask> loaded;
  auto it = loaded.find(folder);
  if (it == loaded.end()) {
    const std::string dir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/" + folder + "/";
    it =
        loaded.emplace(folder, domain::load_domain_and_task(dir + "domain.json", dir + "task.json"))
            .first;
  }
  return it->second;
}

// The dimension `key` of the quality score of `body` (the main tree's root) on `folder`'s task.
QualityDimension dimension(const std::string& folder, const std::string& body,
                           const std::string& key, double* total = nullptr) {
  const std::string xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n" + body + "</root>\n";
  CheckOptions options;
  options.quality = true;
  const CheckResult result =
      run_check(load(folder), {}, Candidate::tree_text(xml, "t.xml"), options);
  EXPECT_TRUE(result.quality.has_value());
  if (!result.quality) return {};
  if (total != nullptr) *total = result.quality->total;
  for (const QualityDimension& d : result.quality->dimensions)
    if (d.key == key) return d;
  ADD_FAILURE() << "no dimension " << key;
  return {};
}

std::string main_tree(const std::string& root) {
  return "<BehaviorTree ID=\"Main\">\n" + root + "</BehaviorTree>\n";
}

const std::string kServeGood = main_tree(
    "<Sequence><go_to target=\"table\"/><grasp obj=\"cup\"/><go_to target=\"guest\"/>"
    "<hand_over obj=\"cup\"/></Sequence>");

TEST(Quality, LogicIsTheShareOfGoodInitialStates) {
  double total = 0;
  const QualityDimension good = dimension("codebt/serve", kServeGood, "logic", &total);
  EXPECT_EQ(good.name, "logic and task completion");
  EXPECT_EQ(good.score, 20.0);
  EXPECT_EQ(good.why, "good in 1 of 1 initial states");
  EXPECT_EQ(total, 100.0);
  const QualityDimension half =
      dimension("sim/door",
                main_tree("<Sequence><Fallback><door_is_open/><open_door/></Fallback>"
                          "<pass_door from=\"hall\" to=\"kitchen\"/></Sequence>"),
                "logic");
  EXPECT_EQ(half.score, 10.0);
  EXPECT_EQ(half.why, "good in 1 of 2 initial states (bad_logic 1)");
}

TEST(Quality, StructureLosesForDepthAndRedundantNesting) {
  // go_to at depth 10 under nine Sequences: -8 for four levels beyond 6 (2 each), -8 for eight
  // Sequences nested directly in a Sequence.
  std::string deep = "<go_to target=\"table\"/>";
  for (int i = 0; i < 8; ++i)
    deep = "<Sequence>" + deep + "</Sequence>";
  const QualityDimension d = dimension(
      "codebt/serve",
      main_tree("<Sequence>" + deep +
                "<grasp obj=\"cup\"/><go_to target=\"guest\"/><hand_over obj=\"cup\"/></Sequence>"),
      "structure");
  EXPECT_EQ(d.score, 20.0 - 8 - 8);
  EXPECT_EQ(d.why,
            "depth 10, at most 4 children per node (-8 for the depth beyond 6, -8 for 8 control "
            "nodes nested in one of their own kind)");
  EXPECT_EQ(dimension("codebt/serve", kServeGood, "structure").why,
            "depth 2, at most 4 children per node, no redundant nesting");
}

TEST(Quality, EfficiencyComparesTheNominalRunWithTheShortestPlan) {
  const QualityDimension detour =
      dimension("codebt/serve",
                main_tree("<Sequence><go_to target=\"kitchen\"/><go_to target=\"table\"/>"
                          "<grasp obj=\"cup\"/><go_to target=\"kitchen\"/><go_to target=\"guest\"/>"
                          "<hand_over obj=\"cup\"/></Sequence>"),
                "efficiency");
  EXPECT_EQ(detour.score, 13.3);  // 20 * 4 / 6
  EXPECT_EQ(detour.why,
            "6 actions executed from the nominal initial state, the shortest plan has 4");
  EXPECT_EQ(dimension("codebt/serve", kServeGood, "efficiency").score, 20.0);
  const QualityDimension failing = dimension(
      "codebt/serve", main_tree("<Sequence><grasp obj=\"cup\"/></Sequence>"), "efficiency");
  EXPECT_EQ(failing.score, 0.0);
  EXPECT_EQ(failing.why, "the run from the nominal initial state does not succeed");
}

TEST(Quality, RobustnessIsTheShareOfFailuresHandled) {
  const std::string unhandled = main_tree(
      "<Sequence><Fallback><door_is_open/><open_door/></Fallback>"
      "<pass_door from=\"hall\" to=\"kitchen\"/></Sequence>");
  const QualityDimension none = dimension("sim/door", unhandled, "robustness");
  EXPECT_EQ(none.score, 0.0);
  EXPECT_EQ(none.why,
            "0 of 1 actions that can fail have their failure handled (a Fallback alternative, a "
            "retry, an if-then-else)");
  const QualityDimension kicked =
      dimension("sim/door",
                main_tree("<Sequence><Fallback><door_is_open/><open_door/><kick_door/></Fallback>"
                          "<pass_door from=\"hall\" to=\"kitchen\"/></Sequence>"),
                "robustness");
  EXPECT_EQ(kicked.score, 20.0);
  const QualityDimension retried = dimension(
      "sim/door",
      main_tree("<Sequence><Fallback><door_is_open/><RetryUntilSuccessful num_attempts=\"3\">"
                "<open_door/></RetryUntilSuccessful></Fallback>"
                "<pass_door from=\"hall\" to=\"kitchen\"/></Sequence>"),
      "robustness");
  EXPECT_EQ(retried.score, 20.0);
  EXPECT_EQ(dimension("codebt/serve", kServeGood, "robustness").why,
            "no action in the tree has a failure outcome in this domain");
}

TEST(Quality, MaintainabilityWantsSubtreesAndNoRepeats) {
  // 17 nodes in one tree: half the modularity points; a 4-node Sequence written twice: -2.
  const std::string twice =
      "<Sequence><is_at place=\"table\"/><go_to target=\"table\"/><go_to target=\"table\"/>"
      "</Sequence>";
  const QualityDimension flat = dimension(
      "codebt/serve",
      main_tree("<Sequence>" + twice + twice +
                "<grasp obj=\"cup\"/><go_to target=\"guest\"/><hand_over obj=\"cup\"/>"
                "<is_holding obj=\"cup\"/><is_at place=\"guest\"/><is_at place=\"guest\"/>"
                "<is_at place=\"guest\"/><is_at place=\"guest\"/></Sequence>"),
      "maintainability");
  EXPECT_EQ(flat.score, 5.0 + 8.0);
  EXPECT_EQ(flat.why,
            "17 nodes in 1 tree (about one per 15 nodes is 2), 1 structure of 4+ nodes written "
            "more than once instead of as a SubTree");
  const QualityDimension small = dimension("codebt/serve", kServeGood, "maintainability");
  EXPECT_EQ(small.score, 20.0);
  EXPECT_EQ(small.why,
            "5 nodes in 1 tree (small enough to read as one), no structure written "
            "twice");
}

}  // namespace
}  // namespace btcheck::check
