// The `feedback` (for an LLM's next prompt) and `junit` renderers.
#include <gtest/gtest.h>

#include "btcheck/report/diagnostics_report.hpp"

using btcheck::Diagnostic;
using btcheck::Fix;
using btcheck::RuleInfo;
using btcheck::Severity;
using btcheck::SourceLocation;
using btcheck::TextEdit;
namespace report = btcheck::report;

namespace {

Diagnostic make_finding(std::string rule, Severity severity, std::string message,
                        SourceLocation begin, std::string help = {}) {
  Diagnostic d;
  d.rule_id = std::move(rule);
  d.severity = severity;
  d.message = std::move(message);
  d.begin = std::move(begin);
  d.help = std::move(help);
  return d;
}

const char* const kTree =
    "<root BTCPP_format=\"4\">\n"
    "  <BehaviorTree ID=\"Main\">\n"
    "    <SequenceStar>\n"
    "      <AlwaysSuccess/>\n"
    "    </SequenceStar>\n"
    "  </BehaviorTree>\n"
    "</root>\n";

std::vector<Diagnostic> two_findings() {
  Diagnostic unknown = make_finding("BT010", Severity::error, "unknown node type `SequenceStar`",
                                    {"t.xml", 3, 5}, "`SequenceStar` is the format-3 name");
  unknown.fix =
      Fix{"rename the node", {TextEdit{{"t.xml", 3, 6}, {"t.xml", 3, 18}, "SequenceWithMemory"}}};
  return {make_finding("BT030", Severity::warning, "tree `Main` is never used", {"t.xml", 2, 3}),
          unknown};
}

}  // namespace

TEST(FeedbackReport, NumberedProblemsWithLineQuoteHelpFixThenAnswerFormat) {
  const report::SourceMap sources{{"t.xml", kTree}};
  const std::string out = report::render_feedback(
      two_findings(), sources, {"Your behaviour tree", "the whole corrected XML, nothing else"});
  EXPECT_EQ(out,
            "Your behaviour tree has 2 problems (1 error, 1 warning):\n"
            "1. line 2, warning BT030: tree `Main` is never used\n"
            "   at: <BehaviorTree ID=\"Main\">\n"
            "2. line 3, error BT010: unknown node type `SequenceStar`\n"
            "   at: <SequenceStar>\n"
            "   how to fix: `SequenceStar` is the format-3 name\n"
            "   fix: rename the node: write `SequenceWithMemory`\n"
            "Answer format: the whole corrected XML, nothing else\n");
}

// An edit that spans lines (a return moved under `else:`) is described by its message: its text
// would break the one-line fix.
TEST(FeedbackReport, AFixOverSeveralLinesIsItsMessageOnly) {
  Diagnostic d = make_finding("CB009", Severity::error, "`if` without `else`", {"p.py", 5, 9});
  d.fix = Fix{"move the return under `else:`",
              {TextEdit{{"p.py", 10, 9}, {"p.py", 10, 9}, "else:\n            "}}};
  const std::string out = report::render_feedback({d}, {}, {"Your code", ""});
  EXPECT_EQ(out,
            "Your code has 1 problem (1 error):\n"
            "1. line 5, error CB009: `if` without `else`\n"
            "   fix: move the return under `else:`\n");
}

TEST(FeedbackReport, NoFindingsIsOneLine) {
  EXPECT_EQ(report::render_feedback({}, {}, {"Your code", "a Python block"}),
            "Your code: no problems found.\n");
}

TEST(FeedbackReport, NamesFilesOnlyWhenSeveralAndCutsLongLines) {
  const std::string long_line = "<Action ID=\"" + std::string(200, 'x') + "\"/>";
  const report::SourceMap sources{{"b.xml", long_line + "\n"}};
  const std::vector<Diagnostic> findings{
      make_finding("BT001", Severity::error, "malformed XML", {"a.xml", 0, 0}),
      make_finding("BT002", Severity::note, "a note", {"b.xml", 1, 1})};
  const std::string out = report::render_feedback(findings, sources, {"Your trees", ""});
  EXPECT_EQ(out,
            "Your trees has 2 problems (1 error, 1 note):\n"
            "1. a.xml, whole file, error BT001: malformed XML\n"
            "2. b.xml, line 1, note BT002: a note\n"
            "   at: " +
                long_line.substr(0, 120) + "...\n");
}

TEST(JunitReport, OneSuitePerFileOneCasePerRule) {
  const std::vector<RuleInfo> rules{{"BT010", "unknown node type", "", "", Severity::error},
                                    {"BT030", "unused tree", "", "", Severity::warning}};
  report::JunitOptions options;
  options.fail_on = Severity::error;
  const std::string out =
      report::render_junit(two_findings(), {"t.xml", "clean.xml"}, rules, options);
  EXPECT_EQ(out,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"btcheck lint\" tests=\"4\" failures=\"1\" errors=\"0\">\n"
            "    <testsuite name=\"t.xml\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\">\n"
            "        <testcase classname=\"t.xml\" name=\"BT010: unknown node type\">\n"
            "            <failure message=\"unknown node type `SequenceStar`\" type=\"error\">"
            "3:5: error: unknown node type `SequenceStar` (help: `SequenceStar` is the format-3 "
            "name)</failure>\n"
            "        </testcase>\n"
            "        <testcase classname=\"t.xml\" name=\"BT030: unused tree\">\n"
            "            <system-out>2:3: warning: tree `Main` is never used\n"
            "</system-out>\n"
            "        </testcase>\n"
            "    </testsuite>\n"
            "    <testsuite name=\"clean.xml\" tests=\"2\" failures=\"0\" errors=\"0\" "
            "skipped=\"0\">\n"
            "        <testcase classname=\"clean.xml\" name=\"BT010: unknown node type\"/>\n"
            "        <testcase classname=\"clean.xml\" name=\"BT030: unused tree\"/>\n"
            "    </testsuite>\n"
            "</testsuites>\n");
}
