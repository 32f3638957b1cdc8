// The verifier on trees nobody here wrote (../shared/fixtures/external, read in place): Nav2's
// navigator trees with its node model and BehaviorTree.CPP's example and include-test trees
// give no error; all 594 BTGenBot outputs are linted without a crash, the 16 that are not
// well-formed XML get BT001 with a line, and the count of findings per rule is pinned
// (docs/btgenbot-findings.md explains the table).
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "btcheck/verify/verify.hpp"
#include "shared_fixtures.hpp"

namespace fs = std::filesystem;
namespace verify = btcheck::verify;
using btcheck::Severity;

namespace {

const fs::path kExternal = fs::path(BTCHECK_SOURCE_DIR) / ".." / "shared" / "fixtures" / "external";

std::string errors_of(const verify::TreeLint& lint) {
  std::string out;
  for (const auto& d : lint.findings)
    if (d.severity == Severity::error)
      out += d.rule_id + " " + btcheck::to_string(d.begin) + " " + d.message + "\n";
  return out;
}

std::vector<fs::path> xml_files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".xml") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The external fixtures live beside the project (../shared), not in it: a clone elsewhere
// skips these tests rather than failing them, as the reader's external tests do.
class VerifyExternal : public ::testing::Test {
 protected:
  void SetUp() override { BTCHECK_REQUIRE_SHARED(); }
};

}  // namespace

TEST_F(VerifyExternal, Nav2NavigatorTreesHaveNoErrorWithTheirNodeModel) {
  verify::VerifyOptions options;
  options.models = verify::load_node_models(
      (kExternal / "nav2/nav2_behavior_tree/nav2_tree_nodes.xml").string());
  EXPECT_EQ(options.models.size(), 81u);
  const auto trees = xml_files_under(kExternal / "nav2/nav2_bt_navigator/behavior_trees");
  ASSERT_EQ(trees.size(), 15u);
  for (const fs::path& tree : trees)
    EXPECT_EQ(errors_of(verify::lint_tree_file(tree.string(), options)), "") << tree;
}

TEST_F(VerifyExternal, Nav2DockingExampleUsesALowercaseInverter) {
  // A true finding: BehaviorTree.CPP registers `Inverter`, not `inverter`.
  verify::VerifyOptions options;
  options.models = verify::load_node_models(
      (kExternal / "nav2/nav2_behavior_tree/nav2_tree_nodes.xml").string());
  const auto lint = verify::lint_tree_file(
      (kExternal / "nav2/nav2_docking/opennav_docking_bt/behavior_trees/application_example.xml")
          .string(),
      options);
  const std::string errors = errors_of(lint);
  EXPECT_NE(errors.find("BT002"), std::string::npos) << errors;
  EXPECT_NE(errors.find(":22:13 unknown node type `inverter`; did you mean `Inverter`?"),
            std::string::npos)
      << errors;
}

TEST_F(VerifyExternal, BehaviorTreeCppExamplesAndIncludeTestsHaveNoError) {
  std::vector<fs::path> trees = xml_files_under(kExternal / "behaviortree_cpp/examples");
  for (const fs::path& t : xml_files_under(kExternal / "behaviortree_cpp/tests/trees"))
    trees.push_back(t);
  ASSERT_EQ(trees.size(), 14u);
  // BT.CPP's include tests include `../` files: their folder is allowed explicitly.
  verify::VerifyOptions options;
  options.include_roots = {(kExternal / "behaviortree_cpp/tests/trees").string()};
  for (const fs::path& tree : trees)
    EXPECT_EQ(errors_of(verify::lint_tree_file(tree.string(), options)), "") << tree;
}

TEST_F(VerifyExternal, BehaviorTreeCppFuzzingCorpusFindingsArePinned) {
  // The fuzzing corpus is deliberately broken input; these are its true findings.
  std::map<std::string, int> per_rule;
  for (const fs::path& tree : xml_files_under(kExternal / "behaviortree_cpp/fuzzing"))
    for (const auto& d : verify::lint_tree_file(tree.string()).findings)
      ++per_rule[d.rule_id];
  const std::map<std::string, int> expected{{"BT003", 2}, {"BT004", 2}, {"BT005", 2}, {"BT012", 1}};
  EXPECT_EQ(per_rule, expected);
}

TEST_F(VerifyExternal, AllBtGenBotOutputsLintWithPinnedCountsPerRule) {
  const fs::path dataset = kExternal / "btgenbot/dataset/bt_dataset.json";
  std::ifstream in(dataset);
  const nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 594u);
  std::map<std::string, int> findings_per_rule;
  std::map<std::string, std::set<std::size_t>> trees_per_rule;
  std::set<std::size_t> with_errors;
  for (std::size_t i = 0; i < records.size(); ++i) {
    // A name in the dataset's folder: includes of files the dataset does not have stay missing.
    const std::string name = (dataset.parent_path() / ("output_" + std::to_string(i) + ".xml"))
                                 .lexically_normal()
                                 .string();
    const auto lint = verify::lint_tree_text(records[i].at("output").get<std::string>(), name);
    for (const auto& d : lint.findings) {
      ++findings_per_rule[d.rule_id];
      trees_per_rule[d.rule_id].insert(i);
      if (d.severity == Severity::error) with_errors.insert(i);
      if (d.rule_id == "BT001") {
        EXPECT_GT(d.begin.line, 0) << name << ": " << d.message;
      }
    }
  }
  std::map<std::string, std::pair<int, std::size_t>> counts;
  for (const auto& [rule, n] : findings_per_rule)
    counts[rule] = {n, trees_per_rule[rule].size()};
  // rule -> (findings, trees with it)
  const std::map<std::string, std::pair<int, std::size_t>> expected{
      {"BT001", {34, 16}},
      {"BT002", {125, 50}},
      {"BT003", {18, 7}},
      {"BT004", {10, 10}},
      {"BT005", {84, 26}},
      {"BT006", {13, 6}},
      {"BT009", {2, 2}},
      {"BT010", {2, 2}},
      {"BT012", {4, 3}},
      {"BT014", {114, 38}},
      {"BT015", {20, 8}},
      {"BT018", {82, 26}},
      {"BT019", {1, 1}},  // RecoveryNode is a known kind now: two RUNNING children
      {"BT020", {8, 7}},
      {"BT021", {590, 590}},
      {"BT023", {2, 2}},
      // output_394: tree `Monitoring` and a node model `Monitoring`, which 4.10 refuses.
      {"BT039", {1, 1}},
  };
  EXPECT_EQ(counts, expected);
  EXPECT_EQ(with_errors.size(), 100u);
}

TEST_F(VerifyExternal, BtGenBotEvaluationTreesHaveNoError) {
  std::vector<fs::path> trees = xml_files_under(kExternal / "btgenbot/bt_client");
  for (const fs::path& t : xml_files_under(kExternal / "btgenbot/bt_validator"))
    trees.push_back(t);
  ASSERT_EQ(trees.size(), 18u);
  for (const fs::path& tree : trees)
    EXPECT_EQ(errors_of(verify::lint_tree_file(tree.string())), "") << tree;
}
