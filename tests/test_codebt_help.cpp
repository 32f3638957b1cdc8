// The help of Code-BT findings gives the rewrite for the case at hand, not only the reason:
// each test is one mistake LLMs make, with the exact message, help and (for raw code) fix.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "codebt_test_support.hpp"

namespace btcheck::codebt {
namespace {

using testing::check_code;

// The code of `fetch` with `test` as its if test.
std::string fetch_testing(const std::string& test) {
  return "def fetch():\n"
         "    \"\"\"Get the cup.\"\"\"\n"
         "    if " +
         test +
         ":\n"
         "        return True\n"
         "    else:\n"
         "        return False\n";
}

// The only finding of `code`.
Diagnostic only_finding(const std::string& code) {
  const testing::Checked checked = check_code(code);
  EXPECT_EQ(checked.findings.size(), 1u) << code;
  return checked.findings.empty() ? Diagnostic{} : checked.findings.front();
}

struct BooleanComparison {
  std::string test;
  std::string rewrite;
};

// `== False` means `not`: today's help must not reverse the logic.
TEST(CodeBtHelp, AComparisonWithABooleanGetsTheEquivalentTest) {
  for (const BooleanComparison& c :
       {BooleanComparison{"is_holding(\"cup\") == False", "not is_holding(\"cup\")"},
        BooleanComparison{"is_holding(\"cup\") is False", "not is_holding(\"cup\")"},
        BooleanComparison{"is_holding(\"cup\") != True", "not is_holding(\"cup\")"},
        BooleanComparison{"is_holding(\"cup\") == True", "is_holding(\"cup\")"},
        BooleanComparison{"is_holding(\"cup\") is not False", "is_holding(\"cup\")"},
        BooleanComparison{"False == is_holding(\"cup\")", "not is_holding(\"cup\")"}}) {
    SCOPED_TRACE(c.test);
    const Diagnostic d = only_finding(fetch_testing(c.test));
    EXPECT_EQ(d.rule_id, "CB003");
    EXPECT_EQ(d.message, "the comparison `" + c.test + "` cannot be a condition");
    EXPECT_EQ(d.help, "write `if " + c.rewrite + ":`: an `if` tests the call itself");
    ASSERT_TRUE(d.fix.has_value());
    ASSERT_EQ(d.fix->edits.size(), 1u);
    EXPECT_EQ(d.fix->edits[0].replacement, c.rewrite);
    EXPECT_EQ(d.fix->edits[0].begin.column, 8);
    EXPECT_EQ(d.fix->edits[0].end.column, 8 + static_cast<int>(c.test.size()));
  }
}

TEST(CodeBtHelp, OtherComparisonsAreNamedWithoutARewrite) {
  const Diagnostic d = only_finding(fetch_testing("is_holding(\"cup\") == 1"));
  EXPECT_EQ(d.message, "the comparison `is_holding(\"cup\") == 1` cannot be a condition");
  EXPECT_EQ(d.help,
            "an API call only succeeds or fails: test the call itself, `if f(...):` or "
            "`if not f(...):`");
  EXPECT_FALSE(d.fix.has_value());
}

TEST(CodeBtHelp, ComprehensionsAndBuiltinsAreNamedAsWhatTheyAre) {
  EXPECT_EQ(only_finding(fetch_testing("[is_at(p) for p in [\"table\"]]")).message,
            "a list comprehension cannot be a condition");
  EXPECT_EQ(only_finding(fetch_testing("(is_at(p) for p in [\"table\"])")).message,
            "a generator expression cannot be a condition");

  const Diagnostic all =
      only_finding(fetch_testing("all([is_holding(\"cup\"), is_at(\"table\")])"));
  EXPECT_EQ(all.rule_id, "CB013");
  EXPECT_EQ(all.message, "`all` is a Python builtin, not an API of the library");
  EXPECT_EQ(all.help,
            "test each call with its own nested `if` (a Sequence): `if a(...):` then, inside, "
            "`if b(...):`, each with `else: return False`");
  const Diagnostic any = only_finding(fetch_testing("any(is_at(p) for p in [\"table\"])"));
  EXPECT_EQ(any.message, "`any` is a Python builtin, not an API of the library");
  EXPECT_EQ(any.help.rfind("try each call in turn (a Fallback)", 0), 0u) << any.help;
  EXPECT_EQ(only_finding(fetch_testing("len(\"cup\")")).message,
            "`len` is a Python builtin, not an API of the library");
}

TEST(CodeBtHelp, WhileNotGetsTheIfNotElseReturnTruePattern) {
  const Diagnostic d = only_finding(
      "def fetch():\n"
      "    \"\"\"Get the cup.\"\"\"\n"
      "    while not is_holding(\"cup\"):\n"
      "        if grasp(\"cup\"):\n"
      "            return True\n"
      "        else:\n"
      "            return False\n"
      "    return True\n");
  EXPECT_EQ(d.rule_id, "CB002");
  EXPECT_EQ(d.message, "`while` loop is not allowed in Code-BT code");
  EXPECT_EQ(
      d.help,
      "to make `is_holding(\"cup\")` hold, write `if not is_holding(\"cup\"):` with the steps "
      "that achieve it in its body and `else: return True` (the tree retries on its next "
      "tick, not in a loop)");
}

TEST(CodeBtHelp, TryIsRemovedAndGlobalBecomesATest) {
  const Diagnostic t = only_finding(
      "def fetch():\n"
      "    \"\"\"Get the cup.\"\"\"\n"
      "    try:\n"
      "        if grasp(\"cup\"):\n"
      "            return True\n"
      "        else:\n"
      "            return False\n"
      "    except Exception:\n"
      "        return False\n");
  EXPECT_EQ(t.message, "`try` is not allowed in Code-BT code");
  EXPECT_EQ(t.help,
            "remove `try:` and its `except` blocks and keep the body: a call that fails returns "
            "False, and the `if` that tests it decides what happens next");
  const testing::Checked g = check_code(
      "def fetch():\n"
      "    \"\"\"Get the cup.\"\"\"\n"
      "    global done\n"
      "    if grasp(\"cup\"):\n"
      "        return True\n"
      "    else:\n"
      "        return False\n");
  ASSERT_FALSE(g.findings.empty());
  EXPECT_EQ(g.findings[0].message, "`global` is not allowed in Code-BT code");
  EXPECT_EQ(g.findings[0].help.rfind("remove it: Code-BT code keeps no state; where the code would "
                                     "read the variable, test the world instead",
                                     0),
            0u)
      << g.findings[0].help;
}

// No name is close in spelling, but the library's description says what the call meant.
TEST(CodeBtHelp, AnUnknownApiGetsSuggestionsByMeaning) {
  const Diagnostic d = only_finding(fetch_testing("pick_up(\"cup\")"));
  EXPECT_EQ(d.rule_id, "CB013");
  EXPECT_EQ(d.message,
            "`pick_up` is neither an API of the library nor a function defined before; by its "
            "description, did you mean `grasp`?");
  EXPECT_EQ(d.help, "use the library's API for it: `grasp`");
  // Spelling still wins when it finds a name.
  EXPECT_EQ(only_finding(fetch_testing("grap(\"cup\")")).message,
            "`grap` is neither an API of the library nor a function defined before; did you "
            "mean `grasp`?");
  // Words that describe nothing in the library suggest nothing.
  EXPECT_EQ(only_finding(fetch_testing("juggle(\"cup\")")).message,
            "`juggle` is neither an API of the library nor a function defined before");
}

// One wrong object named on several lines is one finding that lists them, with the objects the
// parameter accepts.
TEST(CodeBtHelp, AnUnknownObjectIsOneFindingWithTheValidObjects) {
  ProgramOptions options;
  options.task = &testing::serve_task();
  const testing::Checked checked = check_code(
      "def fetch():\n"
      "    \"\"\"Get the cup.\"\"\"\n"
      "    if not is_holding(\"mug\"):\n"
      "        if go_to(\"counter\"):\n"
      "            if grasp(\"mug\"):\n"
      "                if hand_over(\"mug\"):\n"
      "                    return True\n"
      "                else:\n"
      "                    return False\n"
      "            else:\n"
      "                return False\n"
      "        else:\n"
      "            return False\n"
      "    else:\n"
      "        return True\n",
      options);
  ASSERT_EQ(checked.ids(), (std::vector<std::string>{"CB018@3", "CB018@4"}));
  EXPECT_EQ(checked.findings[0].message, "`mug` is not an object of the task (also on lines 5, 6)");
  EXPECT_EQ(checked.findings[0].help,
            "parameter `obj` of `is_holding` takes an `item`: one of `cup`");
  EXPECT_EQ(checked.findings[1].message, "`counter` is not an object of the task");
  EXPECT_EQ(checked.findings[1].help,
            "parameter `target` of `go_to` takes a `place`: one of `guest`, `table`, `kitchen`");
}

// Main written first: the advice is to move it to the end, not to call it from a helper.
TEST(CodeBtHelp, TopDownCodeIsToldToMoveItsMainFunctionLast) {
  const testing::Checked checked = check_code(
      "def serve():\n"
      "    \"\"\"Serve.\"\"\"\n"
      "    if fetch():\n"
      "        return True\n"
      "    else:\n"
      "        return False\n"
      "\n"
      "\n"
      "def fetch():\n"
      "    \"\"\"Get the cup.\"\"\"\n"
      "    if grasp(\"cup\"):\n"
      "        return True\n"
      "    else:\n"
      "        return False\n");
  ASSERT_EQ(checked.ids(), (std::vector<std::string>{"CB024@1", "CB014@3"}));
  const auto unused = std::find_if(checked.findings.begin(), checked.findings.end(),
                                   [](const Diagnostic& d) { return d.rule_id == "CB024"; });
  ASSERT_NE(unused, checked.findings.end());
  EXPECT_EQ(unused->help,
            "`serve` calls functions defined after it: the code is written top-down. Code-BT "
            "writes bottom-up: move `serve` after the functions it calls, to the end, where it is "
            "the main tree");
}

}  // namespace
}  // namespace btcheck::codebt
