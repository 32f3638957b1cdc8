// The tree verifier's rules, one fixture pair per rule (fixtures/verify/BTnnn_bad.xml triggers
// the rule, BTnnn_good.xml does not; each file says what it gives), the catalogue against
// docs/rules.md, and the lenient reader's guarantees.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/verify/verify.hpp"

namespace verify = btcheck::verify;
using btcheck::Diagnostic;
using btcheck::Severity;

namespace {

const std::string kDir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/verify/";

// Each fixture ends with what it must give, in the file (as the CB fixtures begin with it):
//   <!-- expect: BT015@2 BT012@4 -->   rule and line of every finding, in any order; a finding
//                                      in another file is BT016@lib/cycle_c.xml:2 (relative to
//                                      fixtures/verify), one at a severity other than the rule's
//                                      default BT009@1=warning
//   <!-- options: domain task max-depth=3 -->   rooms.pddl, rooms_task.pddl, --max-depth
//   <!-- options: domain=lib/drafts.domain.json -->   another domain (relative to fixtures/verify)
struct FixtureExpectation {
  bool stated = false;                // the file has an expect line
  std::vector<std::string> findings;  // sorted
  bool domain = false;
  std::string domain_file = "rooms.pddl";
  bool task = false;
  std::optional<int> max_depth;
};

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> words_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string word; in >> word;)
    out.push_back(word);
  return out;
}

FixtureExpectation expectation_of(const std::string& text) {
  FixtureExpectation out;
  static const std::regex comment("<!-- (expect|options):([^>]*)-->");
  for (std::sregex_iterator it(text.begin(), text.end(), comment), end; it != end; ++it) {
    const std::vector<std::string> words = words_of((*it)[2]);
    if ((*it)[1] == "expect") {
      out.stated = true;
      out.findings.insert(out.findings.end(), words.begin(), words.end());
      continue;
    }
    for (const std::string& word : words) {
      if (word == "domain") out.domain = true;
      if (word.starts_with("domain=")) {
        out.domain = true;
        out.domain_file = word.substr(7);
      }
      if (word == "task") out.task = true;
      if (word.starts_with("max-depth=")) out.max_depth = std::stoi(word.substr(10));
    }
  }
  std::sort(out.findings.begin(), out.findings.end());
  return out;
}

// What a fixture is checked against.
struct Against {
  btcheck::domain::Domain domain;
  btcheck::domain::Task task;
  verify::VerifyOptions options;
};

std::unique_ptr<Against> options_for(const FixtureExpectation& expectation) {
  auto a = std::make_unique<Against>();
  if (expectation.domain) {
    a->domain = btcheck::domain::load_domain(kDir + expectation.domain_file);
    a->options.domain = &a->domain;
  }
  if (expectation.task) {
    a->task = btcheck::domain::load_task(kDir + "rooms_task.pddl", a->domain);
    a->options.task = &a->task;
    a->options.simulation.threads = 1;
  }
  if (expectation.max_depth) a->options.max_depth = *expectation.max_depth;
  return a;
}

// A finding as an expect line writes it.
std::string expected_form(const Diagnostic& d, const std::string& fixture) {
  namespace fs = std::filesystem;
  std::string out = d.rule_id + "@";
  const fs::path file = fs::path(d.begin.file).lexically_normal();
  if (file != fs::path(fixture).lexically_normal())
    out += file.lexically_relative(fs::path(kDir).lexically_normal()).generic_string() + ":";
  out += std::to_string(d.begin.line);
  const btcheck::Rule* rule = verify::tree_rule_catalogue().find(d.rule_id);
  if (rule == nullptr) ADD_FAILURE() << d.rule_id << " is reported but not registered";
  if (rule == nullptr || d.severity != rule->severity)
    out += "=" + std::string(btcheck::to_string(d.severity));
  return out;
}

std::vector<std::string> fixture_names() {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, std::regex("BT[0-9]{3}_(bad|good)\\.xml"))) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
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

class VerifyRuleFixtures : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(VerifyRuleFixtures, GiveExactlyTheirExpectedFindings) {
  const std::string path = kDir + GetParam();
  const FixtureExpectation expectation = expectation_of(read(path));
  ASSERT_TRUE(expectation.stated) << GetParam() << " has no <!-- expect: ... --> line";
  const auto against = options_for(expectation);
  const auto lint = verify::lint_tree_file(path, against->options);
  std::vector<std::string> found;
  for (const Diagnostic& d : lint.findings)
    found.push_back(expected_form(d, path));
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, expectation.findings) << listed(lint.findings);
}

INSTANTIATE_TEST_SUITE_P(EveryFixture, VerifyRuleFixtures, ::testing::ValuesIn(fixture_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

// BTnnn_bad.xml triggers rule BTnnn, BTnnn_good.xml (its fix) does not; every rule has a pair,
// but for the BeSimulator task rules, whose input is a task file (test_besim_import.cpp).
TEST(VerifyRules, EveryRuleHasAFixturePair) {
  std::set<std::string> with_pair;
  for (const std::string& name : fixture_names()) {
    const std::string rule = name.substr(0, 5);
    const FixtureExpectation expectation = expectation_of(read(kDir + name));
    const bool triggered =
        std::any_of(expectation.findings.begin(), expectation.findings.end(),
                    [&](const std::string& f) { return f.starts_with(rule + "@"); });
    const bool bad = name.ends_with("_bad.xml");
    EXPECT_EQ(triggered, bad) << name;
    if (bad && std::filesystem::exists(kDir + rule + "_good.xml")) with_pair.insert(rule);
  }
  for (const btcheck::Rule* rule : verify::tree_rule_catalogue().rules()) {
    if (rule->code == "BT034" || rule->code == "BT035") continue;
    EXPECT_EQ(with_pair.count(std::string(rule->code)), 1u) << rule->code << " has no fixture pair";
  }
}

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
