// The Code-BT layer (read, parse, AST conversion, rules, code -> tree, XML) is linear in the
// code's size: a 50,000-line function lints in about a second (Release). Each shape that once
// was quadratic is linted at 5,000 and at 50,000 lines, and the CPU time of the larger must be
// under 30 times that of the smaller (linear work gives 10; the quadratic code gave 70 to 110).
// CPU time of this thread, not wall time, so that other processes on the machine do not count;
// the bound on the ratio holds in sanitizer builds too, which are slower by a constant factor.
// An absolute bound (60 s of CPU for 50,000 lines) catches anything pathological either way.
#include <gtest/gtest.h>

#include <time.h>

#include <algorithm>
#include <string>
#include <vector>

#include "btcheck/codebt/lint.hpp"
#include "btcheck/tree/tree.hpp"
#include "codebt_long_code.hpp"
#include "codebt_test_support.hpp"

namespace btcheck::codebt {
namespace {

using testing::LongCode;

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

struct Linted {
  double seconds = 0;
  std::size_t findings = 0;
  std::size_t xml_bytes = 0;
};

// Lints the code as a .py file or as the `code` of an LLM response, and writes its tree.
Linted lint_timed(const std::string& code, bool as_response) {
  CodeLintOptions options;
  options.program.allow_and_or = true;
  std::string text = code;
  if (as_response) {
    text = "{\"code\": \"";
    for (char c : code)
      text += c == '\n' ? std::string("\\n") : c == '"' ? std::string("\\\"") : std::string(1, c);
    text += "\"}";
  }
  const std::vector<CodeFile> rounds{{as_response ? "answer.json" : "plan.py", text}};
  Linted out;
  const double begin = thread_cpu_seconds();
  const CodeLintResult result = lint_code(rounds, testing::serve_domain(), options);
  if (result.tree)
    out.xml_bytes = tree::write_tree_xml(*result.tree, tree::Dialect::btcpp_v4).size();
  out.seconds = thread_cpu_seconds() - begin;
  out.findings = result.findings.size();
  return out;
}

// The smaller of two runs, to be fair to the one that met a cold cache.
Linted best_of_two(const std::string& code, bool as_response) {
  Linted first = lint_timed(code, as_response);
  const Linted second = lint_timed(code, as_response);
  if (second.seconds < first.seconds) first.seconds = second.seconds;
  return first;
}

void expect_linear(LongCode shape, bool as_response, std::size_t min_findings, bool makes_a_tree) {
  start_python();
  const Linted small = best_of_two(testing::long_code(shape, 5000), as_response);
  const Linted large = lint_timed(testing::long_code(shape, 50000), as_response);
  EXPECT_GE(large.findings, min_findings);
  EXPECT_EQ(large.xml_bytes > 0, makes_a_tree);
  EXPECT_LT(large.seconds, 60.0);
  EXPECT_LT(large.seconds, 30 * std::max(small.seconds, 1e-3))
      << "5,000 lines: " << small.seconds << " s, 50,000 lines: " << large.seconds << " s";
}

TEST(CodeBtScaling, FindingsThatQuoteTheirCode) {
  expect_linear(LongCode::bare_calls, false, 50000, false);  // a CB004 quoting its call per line
}

TEST(CodeBtScaling, FindingsInAResponse) {
  expect_linear(LongCode::bare_calls, true, 50000, false);  // mapped through the JSON escapes
}

TEST(CodeBtScaling, ALongAndChainConvertsToOneSequence) {
  expect_linear(LongCode::and_chain, false, 0, true);
}

TEST(CodeBtScaling, OneLongNonAsciiLine) {
  expect_linear(LongCode::one_line, false, 0, true);  // columns of nodes far along one line
}

TEST(CodeBtScaling, ManyFunctionsCallingUnknownNames) {
  expect_linear(LongCode::typos, false, 8332, false);  // a CB013 with a did-you-mean each
}

}  // namespace
}  // namespace btcheck::codebt
