// The prompts of Code-BT's two phases: their sections in order, the task in words, the paper's
// rules quoted exactly (checked against the paper's text in ../shared/seeds), and a one-shot
// example that itself lints clean.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "btcheck/codebt/lint.hpp"
#include "btcheck/codebt/prompt.hpp"
#include "btcheck/domain/load.hpp"
#include "codebt_test_support.hpp"
#include "shared_fixtures.hpp"

namespace btcheck::codebt {
namespace {

const domain::Domain& household() {
  static const domain::Domain d =
      domain::load_domain(BTCHECK_SOURCE_DIR "/domains/household/domain.json");
  return d;
}

std::string code_prompt() {
  PromptOptions options;
  options.task = &testing::serve_task();
  return render_prompt(testing::serve_domain(), options);
}

// The positions of `headings` in `text`, which must all be there, in this order.
void expect_sections_in_order(const std::string& text, const std::vector<std::string>& headings) {
  std::size_t at = 0;
  for (const std::string& heading : headings) {
    const std::size_t found = text.find("\n## " + heading + "\n", at);
    ASSERT_NE(found, std::string::npos) << heading << "\n" << text;
    at = found + 1;
  }
}

TEST(CodeBtPrompt, PhaseTwoHasTaskLibraryRulesExampleAndFormat) {
  const std::string prompt = code_prompt();
  EXPECT_EQ(prompt.rfind("# Code-BT phase 2: write the behaviour tree as code\n", 0), 0u);
  expect_sections_in_order(prompt, {"Task", "API library", "Rules",
                                    "Example (another task and library)", "Answer format"});
  EXPECT_NE(prompt.find("Objects: `guest` (place), `cup` (item), `table` (place), `kitchen` "
                        "(place).\n"),
            std::string::npos)
      << prompt;
  EXPECT_NE(prompt.find("Goal: `(served cup)`\n"), std::string::npos);
  EXPECT_NE(prompt.find("def hand_over(obj: str) -> bool:"), std::string::npos);
  EXPECT_NE(prompt.find("1. \"In addition to using the `if-else` keywords"), std::string::npos);
  EXPECT_NE(prompt.find("\n\nAnswer with one JSON object only: {\"code\":"), std::string::npos);
}

TEST(CodeBtPrompt, PhaseOneAsksForASelection) {
  PromptOptions options;
  options.phase = PromptPhase::selection;
  options.task = &testing::serve_task();
  const std::string prompt = render_prompt(testing::serve_domain(), options);
  expect_sections_in_order(
      prompt, {"Task", "API library", "Example (another task and library)", "Answer format"});
  EXPECT_EQ(prompt.find("## Rules"), std::string::npos);
  EXPECT_NE(prompt.find("Answer with one JSON object only: {\"conditions\": "), std::string::npos);
}

TEST(CodeBtPrompt, PhaseTwoShowsOnlyTheSelectedApisAndEarlierFunctions) {
  PromptOptions options;
  options.task = &testing::serve_task();
  options.only = {"is_holding", "grasp"};
  options.earlier_functions = {"fetch_cup"};
  const std::string prompt = render_prompt(testing::serve_domain(), options);
  EXPECT_NE(prompt.find("def grasp("), std::string::npos);
  EXPECT_EQ(prompt.find("def go_to("), std::string::npos);
  EXPECT_NE(prompt.find("## Functions written before\n\nThe code may call these, defined in "
                        "earlier rounds: `fetch_cup`.\n"),
            std::string::npos)
      << prompt;
}

// A goal literal is said in the words of its predicate's description, negation included.
TEST(CodeBtPrompt, TheGoalInWords) {
  domain::Task task = testing::serve_task();
  task.goal = domain::parse_formula_text("(and (served cup) (not (holding cup)))", {});
  domain::Domain domain = testing::serve_domain();
  domain.predicates[2].description = "The robot holds obj.";
  domain.predicates[3].description = "obj was handed over.";
  EXPECT_EQ(describe_task(domain, task).substr(describe_task(domain, task).find("Goal:")),
            "Goal: `(and (served cup) (not (holding cup)))`\n"
            "\n"
            "In words, when the task is done:\n"
            "- `(served cup)`: `cup` was handed over.\n"
            "- `(not (holding cup))`: this must NOT hold: The robot holds `cup`.\n");
}

// The example is code the linter accepts: the prompt does not teach what it then refuses.
TEST(CodeBtPrompt, TheOneShotExampleLintsClean) {
  const std::string prompt = code_prompt();
  const std::size_t begin = prompt.find("{\"function\": \"shelve_book\"");
  ASSERT_NE(begin, std::string::npos);
  const std::string answer = prompt.substr(begin, prompt.find('\n', begin) - begin);
  const CodeLintResult lint = lint_code({{"example.json", answer}}, household());
  EXPECT_TRUE(lint.findings.empty()) << lint.findings.front().message;
  EXPECT_TRUE(lint.tree.has_value());
}

std::string without_spaces(const std::string& text) {
  std::string out;
  for (char c : text)
    if (c != ' ' && c != '\n') out += c;
  return out;
}

// Each rule is the paper's sentence as the paper writes it (spaces aside: the text the project
// has lost a few in extraction, "False.If").
TEST(CodeBtPrompt, TheRulesAreQuotedFromThePaper) {
  BTCHECK_REQUIRE_SHARED();
  std::ifstream in(BTCHECK_SOURCE_DIR "/../shared/seeds/000_f0daeb6db9277882.txt");
  std::string paper{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_FALSE(paper.empty());
  // The second rule is split by a figure caption in the extracted text: each part is found.
  const std::string paper_flat = without_spaces(paper);
  ASSERT_EQ(code_bt_constraint_rules().size(), 3u);
  for (const std::string& rule : code_bt_constraint_rules()) {
    const std::string flat = without_spaces(rule);
    const std::size_t split = flat.find("False.Ifallsteps");
    if (split == std::string::npos) {
      EXPECT_NE(paper_flat.find(flat), std::string::npos) << rule;
      continue;
    }
    EXPECT_NE(paper_flat.find(flat.substr(0, split)), std::string::npos) << rule;
    EXPECT_NE(paper_flat.find(flat.substr(split)), std::string::npos) << rule;
  }
  EXPECT_NE(paper.find(std::string(code_bt_citation()).substr(0, 60)), std::string::npos);
}

}  // namespace
}  // namespace btcheck::codebt
