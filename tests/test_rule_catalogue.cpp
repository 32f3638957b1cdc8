// The rule catalogues (BT, CB0xx, CB1xx) against themselves and against the docs: every
// registered rule has its heading in docs/rules.md with its name and default severity, the docs
// document no other rule and mention no code that is not registered, and the response table of
// docs/codebt-response.md lists the CB1xx rules with their severities. A rule added, renamed or
// re-graded in the code but not in the docs (or the reverse) fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>
#include <vector>

#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/response.hpp"
#include "btcheck/diagnostics/rule.hpp"
#include "btcheck/verify/verify.hpp"

namespace btcheck {
namespace {

std::string read_doc(const std::string& name) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/" + name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct NamedCatalogue {
  const char* prefix;  // every code of the catalogue starts with it
  const RuleCatalogue* catalogue;
};

std::vector<NamedCatalogue> catalogues() {
  return {{"BT", &verify::tree_rule_catalogue()},
          {"CB0", &codebt::program_rule_catalogue()},
          {"CB1", &codebt::response_rule_catalogue()},
          {"TP", &verify::tamp_rule_catalogue()}};
}

std::vector<const Rule*> every_rule() {
  std::vector<const Rule*> out;
  for (const auto& [prefix, catalogue] : catalogues())
    out.insert(out.end(), catalogue->rules().begin(), catalogue->rules().end());
  return out;
}

// "#### BT009 — No main tree (error without trees; warning when ambiguous)" -> code, name and the
// first word in the parentheses (the default severity), in the order of the page.
struct Heading {
  std::string code;
  std::string name;
  std::string severity;
};

std::vector<Heading> rule_headings(const std::string& doc) {
  std::vector<Heading> out;
  static const std::regex heading("\n#### ([A-Z]{2}[0-9]{3}) \u2014 (.*) \\(([a-z]+)[^\n]*\\)\n");
  for (std::sregex_iterator it(doc.begin(), doc.end(), heading), end; it != end; ++it)
    out.push_back({(*it)[1], (*it)[2], (*it)[3]});
  return out;
}

TEST(RuleCatalogue, CodesAreUniqueSortedAndFound) {
  for (const auto& [prefix, catalogue] : catalogues()) {
    std::string previous;
    for (const Rule* rule : catalogue->rules()) {
      EXPECT_TRUE(rule->code.starts_with(prefix)) << rule->code;
      EXPECT_LT(previous, rule->code);
      previous = std::string(rule->code);
      EXPECT_EQ(catalogue->find(rule->code), rule);
      EXPECT_FALSE(rule->name.empty()) << rule->code;
      EXPECT_FALSE(rule->summary.empty()) << rule->code;
      EXPECT_EQ(rule->docs, kRulesPage) << rule->code;
    }
    EXPECT_EQ(catalogue->find(std::string(prefix) + "99"), nullptr);
    EXPECT_EQ(catalogue->infos().size(), catalogue->rules().size());
  }
}

TEST(RuleCatalogue, ACodeRegisteredTwiceIsRefused) {
  static constexpr Rule first{.code = "XX001",
                              .name = "first",
                              .summary = "s",
                              .fix = "",
                              .severity = Severity::error,
                              .docs = kRulesPage};
  static constexpr Rule again{.code = "XX001",
                              .name = "again",
                              .summary = "s",
                              .fix = "",
                              .severity = Severity::note,
                              .docs = kRulesPage};
  EXPECT_THROW(RuleCatalogue({&first, &again}), std::logic_error);
}

TEST(RuleCatalogue, FindingsCarryTheCodeAndTheDefaultSeverity) {
  const Rule* rule = verify::tree_rule_catalogue().find("BT014");
  ASSERT_NE(rule, nullptr);
  const Diagnostic d = rule->finding({"t.xml", 5, 3}, "message", "help");
  EXPECT_EQ(d.rule_id, "BT014");
  EXPECT_EQ(d.severity, Severity::warning);
  EXPECT_EQ(to_string(d.begin), "t.xml:5:3");
  EXPECT_EQ(d.message, "message");
  EXPECT_EQ(d.help, "help");
  EXPECT_EQ(rule->finding(Severity::note, {}, "m").severity, Severity::note);
}

// What SARIF lists: a rule with a general fix gives it as help; one without (the CB rules, whose
// findings each say how) points at its entry in the docs.
TEST(RuleCatalogue, SarifHelpIsTheFixOrTheDocsEntry) {
  for (const Rule* rule : every_rule()) {
    const RuleInfo info = rule->info();
    EXPECT_EQ(info.id, rule->code);
    EXPECT_EQ(info.short_description, rule->name);
    EXPECT_EQ(info.full_description, rule->summary);
    EXPECT_EQ(info.default_severity, rule->severity);
    if (rule->code.starts_with("BT") || rule->code.starts_with("TP")) {
      EXPECT_FALSE(rule->fix.empty()) << rule->code;
      EXPECT_EQ(info.help_uri_or_text, rule->fix);
    } else {
      EXPECT_TRUE(rule->fix.empty()) << rule->code;
      EXPECT_EQ(info.help_uri_or_text,
                info.full_description + " See docs/rules.md, rule " + info.id + ".");
    }
  }
}

TEST(RuleCatalogue, EveryRuleHasItsHeadingInTheDocs) {
  const std::vector<Heading> headings = rule_headings(read_doc("docs/rules.md"));
  std::map<std::string, Heading> documented;
  for (const Heading& h : headings)
    EXPECT_TRUE(documented.emplace(h.code, h).second) << h.code << " is documented twice";
  std::set<std::string> registered;
  for (const Rule* rule : every_rule()) {
    const std::string code(rule->code);
    registered.insert(code);
    const auto it = documented.find(code);
    if (it == documented.end()) {
      ADD_FAILURE() << code << " has no heading `#### " << code << " \u2014 " << rule->name << " ("
                    << to_string(rule->severity) << ")` in docs/rules.md";
      continue;
    }
    EXPECT_EQ(it->second.name, rule->name) << code;
    EXPECT_EQ(it->second.severity, to_string(rule->severity)) << code;
  }
  for (const auto& [code, heading] : documented)
    EXPECT_EQ(registered.count(code), 1u) << code << " is documented but not registered";
  // Within a section the page lists the rules in code order.
  for (std::size_t i = 1; i < headings.size(); ++i) {
    if (headings[i - 1].code.substr(0, 3) != headings[i].code.substr(0, 3)) continue;
    EXPECT_LT(headings[i - 1].code, headings[i].code);
  }
}

TEST(RuleCatalogue, TheDocsMentionOnlyRegisteredCodes) {
  std::set<std::string> registered;
  for (const Rule* rule : every_rule())
    registered.emplace(rule->code);
  static const std::regex code("\\b(BT|CB|TP)[0-9]{3}\\b");
  std::vector<std::string> pages{"README.md"};
  for (const auto& entry : std::filesystem::directory_iterator(BTCHECK_SOURCE_DIR "/docs"))
    if (entry.path().extension() == ".md")
      pages.push_back("docs/" + entry.path().filename().string());
  for (const std::string& page : pages) {
    const std::string doc = read_doc(page);
    for (std::sregex_iterator it(doc.begin(), doc.end(), code), end; it != end; ++it)
      EXPECT_EQ(registered.count(it->str()), 1u) << page << " mentions " << it->str();
  }
}

TEST(RuleCatalogue, TheResponseTableListsTheResponseRules) {
  const std::string doc = read_doc("docs/codebt-response.md");
  std::vector<std::string> rows;
  static const std::regex row("\n\\| (CB1[0-9]{2}) \\| ([a-z]+) \\|");
  for (std::sregex_iterator it(doc.begin(), doc.end(), row), end; it != end; ++it)
    rows.push_back((*it)[1].str() + " " + (*it)[2].str());
  std::vector<std::string> registered;
  for (const Rule* rule : codebt::response_rule_catalogue().rules())
    registered.push_back(std::string(rule->code) + " " + std::string(to_string(rule->severity)));
  EXPECT_EQ(rows, registered);
}

}  // namespace
}  // namespace btcheck
