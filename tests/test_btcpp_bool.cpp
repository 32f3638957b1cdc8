// One reading of a boolean port value for the reader, the writer, the compiler and the
// verifier: BehaviorTree.CPP's convertFromString<bool> (basic_types.cpp) accepts exactly
// "true", "True", "TRUE", "1", "false", "False", "FALSE", "0" and throws on anything else.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/verify.hpp"

namespace btcheck {
namespace {

TEST(BtcppBool, TheSpellingsBehaviorTreeCppAccepts) {
  for (const char* yes : {"true", "True", "TRUE", "1"})
    EXPECT_EQ(tree::parse_btcpp_bool(yes), true) << yes;
  for (const char* no : {"false", "False", "FALSE", "0"})
    EXPECT_EQ(tree::parse_btcpp_bool(no), false) << no;
  for (const char* other : {"tRuE", "yes", "on", "", " true", "01", "2", "t"})
    EXPECT_EQ(tree::parse_btcpp_bool(other), std::nullopt) << other;
}

std::vector<std::string> rule_ids(const std::string& then_skip) {
  const std::string xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "  <BehaviorTree ID=\"Main\">\n"
      "    <RunOnce then_skip=\"" +
      then_skip +
      "\">\n"
      "      <AlwaysSuccess/>\n"
      "    </RunOnce>\n"
      "  </BehaviorTree>\n"
      "</root>\n";
  std::vector<std::string> ids;
  for (const Diagnostic& d : verify::lint_tree_text(xml, "run_once.xml").findings)
    ids.push_back(d.rule_id + "@" + std::to_string(d.begin.line));
  return ids;
}

TEST(BtcppBool, TheVerifierRefusesWhatBehaviorTreeCppRefuses) {
  EXPECT_EQ(rule_ids("TRUE"), std::vector<std::string>{});
  EXPECT_EQ(rule_ids("0"), std::vector<std::string>{});
  EXPECT_EQ(rule_ids("tRuE"), std::vector<std::string>{"BT006@3"});
  EXPECT_EQ(rule_ids("yes"), std::vector<std::string>{"BT006@3"});
}

}  // namespace
}  // namespace btcheck
