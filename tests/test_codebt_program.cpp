// Code-BT programs: conversion to trees (exact XML) and each rule on a minimal example.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "btcheck/tree/tree.hpp"
#include "codebt_test_support.hpp"

namespace btcheck::codebt {
namespace {

using testing::check_code;
using testing::Checked;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CodeBtConvert, TheIssueExampleBecomesTwoTrees) {
  const Checked checked = check_code(read(BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/serve.py"));
  EXPECT_TRUE(checked.findings.empty()) << checked.ids().size();
  ASSERT_TRUE(checked.tree.has_value());
  EXPECT_EQ(checked.tree->main_tree, "serve_cup");
  EXPECT_EQ(tree::write_tree_xml(*checked.tree, tree::Dialect::btcpp_v4),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"serve_cup\">\n"
            "  <BehaviorTree ID=\"fetch_cup\">\n"
            "    <Fallback>\n"
            "      <Condition ID=\"is_holding\" obj=\"cup\"/>\n"
            "      <Sequence>\n"
            "        <Action ID=\"go_to\" target=\"table\"/>\n"
            "        <Action ID=\"grasp\" obj=\"cup\"/>\n"
            "      </Sequence>\n"
            "    </Fallback>\n"
            "  </BehaviorTree>\n"
            "  <BehaviorTree ID=\"serve_cup\">\n"
            "    <Sequence>\n"
            "      <SubTree ID=\"fetch_cup\"/>\n"
            "      <Action ID=\"go_to\" target=\"guest\"/>\n"
            "      <Action ID=\"hand_over\" obj=\"cup\"/>\n"
            "    </Sequence>\n"
            "  </BehaviorTree>\n"
            "</root>\n");
  // The source map: each node points at its code.
  const tree::Node& fallback = checked.tree->trees[0].root;
  EXPECT_EQ(to_string(fallback.where), "round1.py:3:5");
  EXPECT_EQ(to_string(fallback.children[0].where), "round1.py:3:12");
  EXPECT_EQ(to_string(fallback.children[1].children[1].where), "round1.py:5:16");
  EXPECT_EQ(to_string(fallback.children[1].children[0].ports[0].where), "round1.py:4:18");
}

}  // namespace
}  // namespace btcheck::codebt

namespace btcheck::codebt {
namespace {

// Each fixture's first lines say what it must give: `# expect: CB009@4 CB022@2` (rule id and
// line, in report order), optionally `# options: task allow-and-or`, and optionally
// `# selection: go_to is_holding`, phase 1's selection (each name at the fixture's 1:1).
struct FixtureExpectation {
  std::vector<std::string> expected;
  bool task = false;
  bool allow_and_or = false;
  std::optional<ApiSelection> selection;
};

void add_selected(ApiSelection& selection, const std::string& name, const std::string& file) {
  const domain::Domain& domain = testing::serve_domain();
  const bool condition = std::any_of(domain.conditions.begin(), domain.conditions.end(),
                                     [&](const auto& c) { return c.name == name; });
  (condition ? selection.conditions : selection.actions).push_back({name, {file, 1, 1}});
}

FixtureExpectation expectation_of(const std::string& code, const std::string& file = "") {
  FixtureExpectation out;
  std::istringstream lines(code);
  std::string line;
  while (std::getline(lines, line) && line.rfind("# ", 0) == 0) {
    std::istringstream words(line.substr(2));
    std::string key, word;
    words >> key;
    while (words >> word) {
      if (key == "expect:") out.expected.push_back(word);
      if (key == "options:" && word == "task") out.task = true;
      if (key == "options:" && word == "allow-and-or") out.allow_and_or = true;
      if (key == "selection:") {
        if (!out.selection) out.selection.emplace();
        add_selected(*out.selection, word, file);
      }
    }
  }
  return out;
}

std::vector<std::filesystem::path> fixtures_in(const std::string& folder) {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".py") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

void expect_fixture(const std::filesystem::path& path) {
  const std::string code = read(path.string());
  const FixtureExpectation expectation = expectation_of(code, "round1.py");
  ProgramOptions options;
  options.allow_and_or = expectation.allow_and_or;
  options.selection = expectation.selection;
  if (expectation.task) options.task = &testing::serve_task();
  const Checked checked = check_code(code, options);
  EXPECT_EQ(checked.ids(), expectation.expected) << path.filename();
  const bool errors =
      std::any_of(checked.findings.begin(), checked.findings.end(),
                  [](const Diagnostic& d) { return d.severity == Severity::error; });
  EXPECT_EQ(checked.tree.has_value(), !errors) << path.filename();
}

TEST(CodeBtRules, EachFailingFixtureGivesExactlyItsFindings) {
  const auto paths = fixtures_in(BTCHECK_SOURCE_DIR "/fixtures/codebt/rules");
  ASSERT_GE(paths.size(), 24u);
  for (const auto& path : paths)
    expect_fixture(path);
}

TEST(CodeBtRules, CleanFixturesGiveNoFindings) {
  auto paths = fixtures_in(BTCHECK_SOURCE_DIR "/fixtures/codebt/clean");
  paths.push_back(BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/serve.py");
  ASSERT_GE(paths.size(), 4u);
  for (const auto& path : paths)
    expect_fixture(path);
}

TEST(CodeBtRules, EveryRuleHasAFailingFixture) {
  std::set<std::string> covered;
  for (const auto& path : fixtures_in(BTCHECK_SOURCE_DIR "/fixtures/codebt/rules"))
    for (const std::string& id : expectation_of(read(path.string())).expected)
      covered.insert(id.substr(0, id.find('@')));
  for (const RuleInfo& rule : program_rules())
    EXPECT_EQ(covered.count(rule.id), 1u) << rule.id << " has no fixture that triggers it";
}

}  // namespace
}  // namespace btcheck::codebt
