#include "btcheck/report/diagnostics_report.hpp"

#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using btcheck::Diagnostic;
using btcheck::Fix;
using btcheck::RuleInfo;
using btcheck::Severity;
using btcheck::SourceLocation;
using btcheck::TextEdit;
namespace report = btcheck::report;

namespace {

// Line 2 starts with a tab and a two-byte character (é) before the span.
const char* const kTreeA = "<root>\n\t\xC3\xA9 <Sequnce>\n    <Seqence/>\n</root>\n";

Diagnostic finding(std::string rule, Severity severity, std::string message, SourceLocation begin,
                   SourceLocation end = {}, std::string help = {}) {
  Diagnostic d;
  d.rule_id = std::move(rule);
  d.severity = severity;
  d.message = std::move(message);
  d.begin = std::move(begin);
  d.end = std::move(end);
  d.help = std::move(help);
  return d;
}

// Deliberately out of report order.
std::vector<Diagnostic> fixture(const std::string& prefix = "") {
  const std::string a = prefix + "trees/a.xml";
  const std::string b = prefix + "trees/b.xml";
  Diagnostic with_fix =
      finding("BT004", Severity::error, "unknown node `Seqence`", {a, 3, 6}, {a, 3, 13});
  with_fix.fix = Fix{"Rename to `Sequence`", {TextEdit{{a, 3, 6}, {a, 3, 13}, "Sequence"}}};
  return {
      with_fix,
      finding("BT003", Severity::error, "missing root: expected <root>, got nothing", {b, 0, 0}),
      finding("BT001", Severity::error, "unknown node `Sequnce`", {a, 2, 5}, {a, 2, 12},
              "did you mean `Sequence`?"),
      finding("BT002", Severity::warning, "root has no ID", {a, 1, 1}),
  };
}

}  // namespace

TEST(DiagnosticsReport, SortsByFileLineColumnRule) {
  std::vector<Diagnostic> in = fixture();
  in.push_back(finding("BT000", Severity::note, "same place, smaller id", {"trees/a.xml", 2, 5}));
  const auto sorted = report::sorted_findings(in);
  std::vector<std::string> ids;
  for (const auto& d : sorted)
    ids.push_back(d.rule_id);
  EXPECT_EQ(ids, (std::vector<std::string>{"BT002", "BT000", "BT001", "BT004", "BT003"}));
}

TEST(DiagnosticsReport, TextWithCaretsAlignedUnderTabsAndUtf8) {
  const report::SourceMap sources{{"trees/a.xml", kTreeA}};
  const std::string expected =
      "trees/a.xml:1:1: warning[BT002]: root has no ID\n"
      "<root>\n"
      "^\n"
      "trees/a.xml:2:5: error[BT001]: unknown node `Sequnce`\n"
      "\t\xC3\xA9 <Sequnce>\n"
      "\t   ^~~~~~~\n"
      "  help: did you mean `Sequence`?\n"
      "trees/a.xml:3:6: error[BT004]: unknown node `Seqence`\n"
      "    <Seqence/>\n"
      "     ^~~~~~~\n"
      "trees/b.xml: error[BT003]: missing root: expected <root>, got nothing\n"
      "3 errors, 1 warning\n";
  EXPECT_EQ(report::render_text(fixture(), sources), expected);
}

TEST(DiagnosticsReport, TextWithoutSourcesOrFindings) {
  const std::vector<Diagnostic> one = {fixture()[2]};
  EXPECT_EQ(report::render_text(one, {}),
            "trees/a.xml:2:5: error[BT001]: unknown node `Sequnce`\n"
            "  help: did you mean `Sequence`?\n"
            "1 error, 0 warnings\n");
  EXPECT_EQ(report::render_text({}, {}), "0 errors, 0 warnings\n");
}

TEST(DiagnosticsReport, TextSpanRunningPastTheLineEndsAtTheLine) {
  const report::SourceMap sources{{"t.xml", "ab\tcd\nef\n"}};
  const std::vector<Diagnostic> one = {
      finding("BT005", Severity::note, "two lines", {"t.xml", 1, 4}, {"t.xml", 2, 2})};
  EXPECT_EQ(report::render_text(one, sources),
            "t.xml:1:4: note[BT005]: two lines\n"
            "ab\tcd\n"
            "  \t^~\n"
            "0 errors, 0 warnings, 1 note\n");
}

TEST(DiagnosticsReport, JsonInRuffShape) {
  const std::string expected = R"([
  {
    "code": "BT002",
    "message": "root has no ID",
    "severity": "warning",
    "filename": "trees/a.xml",
    "location": {
      "row": 1,
      "column": 1
    },
    "end_location": {
      "row": 1,
      "column": 2
    },
    "fix": null,
    "help": null,
    "url": null
  },
  {
    "code": "BT001",
    "message": "unknown node `Sequnce`",
    "severity": "error",
    "filename": "trees/a.xml",
    "location": {
      "row": 2,
      "column": 5
    },
    "end_location": {
      "row": 2,
      "column": 12
    },
    "fix": null,
    "help": "did you mean `Sequence`?",
    "url": null
  },
  {
    "code": "BT004",
    "message": "unknown node `Seqence`",
    "severity": "error",
    "filename": "trees/a.xml",
    "location": {
      "row": 3,
      "column": 6
    },
    "end_location": {
      "row": 3,
      "column": 13
    },
    "fix": {
      "message": "Rename to `Sequence`",
      "edits": [
        {
          "content": "Sequence",
          "location": {
            "row": 3,
            "column": 6
          },
          "end_location": {
            "row": 3,
            "column": 13
          }
        }
      ]
    },
    "help": null,
    "url": null
  },
  {
    "code": "BT003",
    "message": "missing root: expected <root>, got nothing",
    "severity": "error",
    "filename": "trees/b.xml",
    "location": {
      "row": null,
      "column": null
    },
    "end_location": {
      "row": null,
      "column": null
    },
    "fix": null,
    "help": null,
    "url": null
  }
]
)";
  EXPECT_EQ(report::render_json(fixture()), expected);
  EXPECT_EQ(report::render_json({}), "[]\n");
}

TEST(DiagnosticsReport, SarifRequiredFieldsAndRelativeUris) {
  std::vector<Diagnostic> in = fixture("/work/proj/");
  in.push_back(finding("BT001", Severity::error, "outside", {"/elsewhere/c.xml", 4, 2}));
  const std::vector<RuleInfo> rules = {
      {"BT009", "Unused rule", "Listed because it was given.", "", Severity::note},
      {"BT001", "Unknown node", "A node type that the tree's dialect does not define.",
       "https://example.org/rules/BT001", Severity::error},
  };
  const std::string text = report::render_sarif(in, rules, "0.1.0", "/work/proj/");
  const nlohmann::json log = nlohmann::json::parse(text);

  EXPECT_EQ(log["$schema"], "https://json.schemastore.org/sarif-2.1.0.json");
  EXPECT_EQ(log["version"], "2.1.0");
  ASSERT_EQ(log["runs"].size(), 1u);
  const auto& run = log["runs"][0];
  const auto& driver = run["tool"]["driver"];
  EXPECT_EQ(driver["name"], "btcheck");
  EXPECT_EQ(driver["version"], "0.1.0");
  EXPECT_FALSE(driver.contains("informationUri"));
  EXPECT_EQ(run["columnKind"], "unicodeCodePoints");

  const auto& r = driver["rules"];
  ASSERT_EQ(r.size(), 5u);  // BT001..BT004 used, BT009 given
  std::vector<std::string> ids;
  for (const auto& rule : r) {
    ids.push_back(rule["id"]);
    EXPECT_TRUE(rule["shortDescription"]["text"].is_string());
    EXPECT_TRUE(rule["fullDescription"]["text"].is_string());
    EXPECT_TRUE(rule["help"]["text"].is_string());
    EXPECT_TRUE(rule["defaultConfiguration"]["level"].is_string());
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"BT001", "BT002", "BT003", "BT004", "BT009"}));
  EXPECT_EQ(r[0]["shortDescription"]["text"], "Unknown node");
  EXPECT_EQ(r[0]["helpUri"], "https://example.org/rules/BT001");
  EXPECT_EQ(r[1]["shortDescription"]["text"], "BT002");  // unknown id: described by its id
  EXPECT_EQ(r[1]["fullDescription"]["text"], "BT002");
  EXPECT_EQ(r[1]["defaultConfiguration"]["level"], "warning");
  EXPECT_EQ(r[4]["defaultConfiguration"]["level"], "note");

  const auto& results = run["results"];
  ASSERT_EQ(results.size(), 5u);
  // Sorted: /elsewhere/c.xml, then a.xml 1:1, 2:5, 3:6, then b.xml.
  EXPECT_EQ(results[0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
            "file:///elsewhere/c.xml");
  EXPECT_FALSE(
      results[0]["locations"][0]["physicalLocation"]["artifactLocation"].contains("uriBaseId"));

  const auto& bt001 = results[2];
  EXPECT_EQ(bt001["ruleId"], "BT001");
  EXPECT_EQ(bt001["ruleIndex"], 0);
  EXPECT_EQ(bt001["level"], "error");
  EXPECT_EQ(bt001["message"]["text"], "unknown node `Sequnce`\nhelp: did you mean `Sequence`?");
  const auto& physical = bt001["locations"][0]["physicalLocation"];
  EXPECT_EQ(physical["artifactLocation"]["uri"], "trees/a.xml");
  EXPECT_EQ(physical["artifactLocation"]["uriBaseId"], "%SRCROOT%");
  EXPECT_EQ(physical["region"]["startLine"], 2);
  EXPECT_EQ(physical["region"]["startColumn"], 5);
  EXPECT_EQ(physical["region"]["endLine"], 2);
  EXPECT_EQ(physical["region"]["endColumn"], 12);

  EXPECT_EQ(results[1]["ruleIndex"], 1);
  EXPECT_EQ(results[1]["level"], "warning");
  EXPECT_EQ(results[1]["locations"][0]["physicalLocation"]["region"]["endColumn"], 2);
  EXPECT_EQ(results[3]["ruleIndex"], 3);
  // A finding with a fix carries it as SARIF `fixes` (one artifactChange per file), with the
  // same region as the JSON edit; findings without one have none.
  EXPECT_FALSE(results[2].contains("fixes"));
  const auto& fixes = results[3]["fixes"];
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(fixes[0]["description"]["text"], "Rename to `Sequence`");
  ASSERT_EQ(fixes[0]["artifactChanges"].size(), 1u);
  const auto& change = fixes[0]["artifactChanges"][0];
  EXPECT_EQ(change["artifactLocation"]["uri"], "trees/a.xml");
  EXPECT_EQ(change["artifactLocation"]["uriBaseId"], "%SRCROOT%");
  ASSERT_EQ(change["replacements"].size(), 1u);
  EXPECT_EQ(change["replacements"][0]["deletedRegion"],
            nlohmann::json::parse(
                R"({"startLine": 3, "startColumn": 6, "endLine": 3, "endColumn": 13})"));
  EXPECT_EQ(change["replacements"][0]["insertedContent"]["text"], "Sequence");

  // No line: the whole file, without a region.
  const auto& no_line = results[4]["locations"][0]["physicalLocation"];
  EXPECT_EQ(no_line["artifactLocation"]["uri"], "trees/b.xml");
  EXPECT_FALSE(no_line.contains("region"));

  // Deterministic, and relative input paths stay relative to %SRCROOT%.
  EXPECT_EQ(text, report::render_sarif(in, rules, "0.1.0", "/work/proj"));
  const nlohmann::json rel = nlohmann::json::parse(report::render_sarif(fixture(), {}, "1", "."));
  EXPECT_EQ(
      rel["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
      "trees/a.xml");
}

TEST(DiagnosticsReport, GithubWorkflowCommands) {
  const std::string expected =
      "::warning file=trees/a.xml,line=1,col=1,title=BT002::root has no ID\n"
      "::error file=trees/a.xml,line=2,col=5,endLine=2,endColumn=12,title=BT001::unknown node "
      "`Sequnce`\n"
      "::error file=trees/a.xml,line=3,col=6,endLine=3,endColumn=13,title=BT004::unknown node "
      "`Seqence`\n"
      "::error file=trees/b.xml,title=BT003::missing root: expected <root>, got nothing\n";
  EXPECT_EQ(report::render_github(fixture()), expected);
}

TEST(DiagnosticsReport, GithubEscaping) {
  EXPECT_EQ(report::github_escape_data("100%\r\nok: a,b"), "100%25%0D%0Aok: a,b");
  EXPECT_EQ(report::github_escape_property("a:b,c%\r\n"), "a%3Ab%2Cc%25%0D%0A");
  const std::vector<Diagnostic> one = {
      finding("X:1,2", Severity::note, "50% done\nnext: a,b", {"dir,x/f:1.xml", 7, 0})};
  EXPECT_EQ(report::render_github(one),
            "::notice file=dir%2Cx/f%3A1.xml,line=7,title=X%3A1%2C2::50%25 done%0Anext: a,b\n");
}

TEST(DiagnosticsReport, SameInputSameBytesWhateverTheOrder) {
  std::vector<Diagnostic> reversed = fixture();
  std::reverse(reversed.begin(), reversed.end());
  const report::SourceMap sources{{"trees/a.xml", kTreeA}};
  EXPECT_EQ(report::render_text(fixture(), sources), report::render_text(reversed, sources));
  EXPECT_EQ(report::render_json(fixture()), report::render_json(reversed));
  EXPECT_EQ(report::render_github(fixture()), report::render_github(reversed));
  EXPECT_EQ(report::render_sarif(fixture(), {}, "1", "."),
            report::render_sarif(reversed, {}, "1", "."));
}

TEST(DiagnosticsReport, ExitCodes) {
  const auto all = fixture();
  EXPECT_EQ(report::exit_code_for({}, Severity::note), 0);
  EXPECT_EQ(report::exit_code_for(all, Severity::error), 1);
  const std::vector<Diagnostic> warning_only = {all[3]};
  EXPECT_EQ(report::exit_code_for(warning_only, Severity::error), 0);
  EXPECT_EQ(report::exit_code_for(warning_only, Severity::warning), 1);
  EXPECT_EQ(report::exit_code_for(warning_only, Severity::note), 1);
  const std::vector<Diagnostic> note_only = {finding("N", Severity::note, "fyi", {"f.xml", 1, 1})};
  EXPECT_EQ(report::exit_code_for(note_only, Severity::warning), 0);
  EXPECT_EQ(report::exit_code_for(note_only, Severity::note), 1);
}
