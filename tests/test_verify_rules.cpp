// The tree verifier's rules, one fixture pair per rule (fixtures/verify/BTnnn_bad.xml triggers
// the rule at the line given; BTnnn_good.xml must not), the catalogue against docs/rules.md,
// and the lenient reader's guarantees.
#include <algorithm>
#include <fstream>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/verify/verify.hpp"

namespace verify = btcheck::verify;
using btcheck::Diagnostic;
using btcheck::Severity;

namespace {

const std::string kDir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/verify/";

struct RuleCase {
  std::string rule;
  int line;             // where the bad fixture triggers it
  std::string in_file;  // the file the finding is in, when not the fixture itself
  Severity severity = Severity::error;
};

// What a fixture of rule `rule` is checked against.
struct Against {
  btcheck::domain::Domain domain;
  btcheck::domain::Task task;
  verify::VerifyOptions options;
};

std::unique_ptr<Against> options_for(const std::string& rule) {
  auto a = std::make_unique<Against>();
  const int number = std::stoi(rule.substr(2));
  if (number >= 24) {
    a->domain = btcheck::domain::load_domain(kDir + "rooms.pddl");
    a->options.domain = &a->domain;
  }
  if (number >= 26) {
    a->task = btcheck::domain::load_task(kDir + "rooms_task.pddl", a->domain);
    a->options.task = &a->task;
    a->options.simulation.threads = 1;
  }
  if (rule == "BT022") a->options.max_depth = 3;
  return a;
}

std::vector<Diagnostic> of_rule(const std::vector<Diagnostic>& findings, const std::string& rule) {
  std::vector<Diagnostic> out;
  std::copy_if(findings.begin(), findings.end(), std::back_inserter(out),
               [&](const Diagnostic& d) { return d.rule_id == rule; });
  return out;
}

std::string listed(const std::vector<Diagnostic>& findings) {
  std::string out;
  for (const auto& d : findings)
    out += d.rule_id + " " + btcheck::to_string(d.begin) + " " + d.message + "\n";
  return out;
}

class VerifyRuleFixtures : public ::testing::TestWithParam<RuleCase> {};

}  // namespace

TEST_P(VerifyRuleFixtures, BadTriggersAtTheLineGoodDoesNot) {
  const RuleCase& c = GetParam();
  const auto against = options_for(c.rule);
  const auto bad = verify::lint_tree_file(kDir + c.rule + "_bad.xml", against->options);
  const auto found = of_rule(bad.findings, c.rule);
  ASSERT_FALSE(found.empty()) << listed(bad.findings);
  EXPECT_EQ(found.front().begin.line, c.line) << listed(bad.findings);
  EXPECT_EQ(found.front().severity, c.severity);
  const std::string file = c.in_file.empty() ? c.rule + "_bad.xml" : c.in_file;
  EXPECT_TRUE(found.front().begin.file.ends_with("fixtures/verify/" + file))
      << found.front().begin.file;
  const auto good = verify::lint_tree_file(kDir + c.rule + "_good.xml", against->options);
  EXPECT_EQ(listed(of_rule(good.findings, c.rule)), "");
}

INSTANTIATE_TEST_SUITE_P(
    EveryRule, VerifyRuleFixtures,
    ::testing::Values(
        RuleCase{"BT001", 5, "", Severity::error}, RuleCase{"BT002", 3, "", Severity::error},
        RuleCase{"BT003", 3, "", Severity::error}, RuleCase{"BT004", 3, "", Severity::error},
        RuleCase{"BT005", 3, "", Severity::error}, RuleCase{"BT006", 3, "", Severity::error},
        RuleCase{"BT007", 3, "", Severity::error}, RuleCase{"BT008", 3, "", Severity::warning},
        RuleCase{"BT009", 1, "", Severity::warning}, RuleCase{"BT010", 1, "", Severity::error},
        RuleCase{"BT011", 8, "", Severity::error}, RuleCase{"BT012", 3, "", Severity::error},
        RuleCase{"BT013", 3, "", Severity::error}, RuleCase{"BT014", 5, "", Severity::warning},
        RuleCase{"BT015", 2, "", Severity::error}, RuleCase{"BT016", 2, "lib/cycle_c.xml"},
        RuleCase{"BT017", 11, "", Severity::error}, RuleCase{"BT018", 12, "", Severity::warning},
        RuleCase{"BT019", 3, "", Severity::warning}, RuleCase{"BT020", 7, "", Severity::warning},
        RuleCase{"BT021", 1, "", Severity::warning}, RuleCase{"BT022", 6, "", Severity::warning},
        RuleCase{"BT023", 2, "", Severity::error}, RuleCase{"BT024", 3, "", Severity::error},
        RuleCase{"BT025", 3, "", Severity::error}, RuleCase{"BT026", 3, "", Severity::error},
        RuleCase{"BT027", 5, "", Severity::warning}, RuleCase{"BT028", 4, "", Severity::warning},
        RuleCase{"BT029", 4, "", Severity::warning}, RuleCase{"BT030", 4, "", Severity::warning},
        RuleCase{"BT031", 1, "", Severity::warning}, RuleCase{"BT032", 2, "", Severity::error},
        RuleCase{"BT033", 2, "", Severity::warning}),
    [](const ::testing::TestParamInfo<RuleCase>& info) { return info.param.rule; });

TEST(VerifyRules, MessagesNameTheFaultAndTheFix) {
  const auto bad = verify::lint_tree_file(kDir + "BT002_bad.xml");
  const auto found = of_rule(bad.findings, "BT002");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].message,
            "`SequenceStar` is not a node type of BehaviorTree.CPP format 4: `SequenceStar` is the "
            "format-3 name");
  EXPECT_EQ(found[0].help, "write `SequenceWithMemory` instead (in the start and the end tag)");
  const auto cycle = of_rule(verify::lint_tree_file(kDir + "BT013_bad.xml").findings, "BT013");
  ASSERT_EQ(cycle.size(), 1u);
  EXPECT_EQ(cycle[0].message,
            "recursion among subtrees: `Main` -> `Loop` (SubTree at line 3) -> `Main` (SubTree at "
            "line 8)");
}

TEST(VerifyRules, AnExponentialSubTreeExpansionIsReportedQuickly) {
  // 2^40 leaves: counted once per tree, not copy by copy (simulate refuses it as fast). Tree
  // Ti has 3 + 2 * |Ti+1| nodes (its Sequence, two SubTree nodes and two copies): 4 * 2^40 - 3.
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < 40; ++i)
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><Sequence><SubTree ID=\"T" +
           std::to_string(i + 1) + "\"/><SubTree ID=\"T" + std::to_string(i + 1) +
           "\"/></Sequence></BehaviorTree>\n";
  xml += "<BehaviorTree ID=\"T40\"><AlwaysSuccess/></BehaviorTree></root>\n";
  const auto found = of_rule(verify::lint_tree_text(xml, "d.xml").findings, "BT032");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].message,
            "main tree `T0` has 4398046511101 nodes once its SubTrees are expanded, more than the "
            "1048576 btcheck simulates (BehaviorTree.CPP would build every copy)");
  EXPECT_EQ(to_string(found[0].begin), "d.xml:2:1");
}

TEST(VerifyRules, GoodFixturesOfTheStaticRulesAreClean) {
  for (const char* file : {"BT001_good.xml", "BT003_good.xml", "BT009_good.xml", "BT015_good.xml",
                           "BT018_good.xml", "BT020_good.xml"}) {
    const auto lint = verify::lint_tree_file(kDir + file);
    EXPECT_EQ(listed(lint.findings), "") << file;
  }
}

TEST(VerifyRules, MissingFileIsUnusableNotAFinding) {
  EXPECT_THROW(verify::lint_tree_file(kDir + "no_such_file.xml"), btcheck::InputError);
  EXPECT_THROW(verify::lint_tree_file(kDir), btcheck::InputError);
}

TEST(VerifyRules, TextInputAndSourcesForQuotes) {
  const std::string text =
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    "
      "<Sequnce><AlwaysSuccess/></Sequnce>\n"
      "  </BehaviorTree>\n</root>\n";
  const auto lint = verify::lint_tree_text(text, "mem.xml");
  ASSERT_EQ(lint.findings.size(), 1u) << listed(lint.findings);
  EXPECT_EQ(lint.findings[0].rule_id, "BT002");
  EXPECT_EQ(lint.findings[0].message, "unknown node type `Sequnce`; did you mean `Sequence`?");
  EXPECT_EQ(lint.sources.at("mem.xml"), text);
}

// Every BT id in the code is documented in docs/rules.md's BT section and vice versa.
TEST(VerifyRules, CatalogueMatchesDocsRules) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/docs/rules.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto section = doc.find("## Tree rules (`BT`)");
  ASSERT_NE(section, std::string::npos);
  const std::string bt = doc.substr(section);
  std::set<std::string> documented;
  const std::regex heading("\n#### (BT[0-9]{3}) — ");
  for (std::sregex_iterator it(bt.begin(), bt.end(), heading), end; it != end; ++it)
    documented.insert((*it)[1]);
  std::set<std::string> in_code;
  for (const auto& rule : verify::tree_rules()) {
    in_code.insert(rule.id);
    EXPECT_FALSE(rule.short_description.empty()) << rule.id;
    EXPECT_FALSE(rule.full_description.empty()) << rule.id;
    EXPECT_FALSE(rule.help_uri_or_text.empty()) << rule.id;
    EXPECT_NE(bt.find("#### " + rule.id + " — " + rule.short_description + " ("), std::string::npos)
        << rule.id << ": heading should be `#### " << rule.id << " — " << rule.short_description
        << " (severity)`";
  }
  EXPECT_EQ(documented, in_code);
  EXPECT_TRUE(std::is_sorted(verify::tree_rules().begin(), verify::tree_rules().end(),
                             [](const auto& a, const auto& b) { return a.id < b.id; }));
}
