// Runs every case of fixtures/sim/manifest.json through the library (not the CLI): loads the
// domain and task, adds the case's --vary atoms and --oneof groups, compiles the tree and
// simulates it, then checks the verdict, the per-verdict counts of initial states and a
// substring of the first counterexample's reason. Each case also runs single-threaded and must
// give the same result. A case with "skip": true documents a known bug that would hang the test.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/node_kind.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace {

namespace fs = std::filesystem;
using btcheck::sim::Verdict;

const fs::path kFixtures = fs::path(BTCHECK_SOURCE_DIR) / "fixtures" / "sim";
const fs::path kManifest = kFixtures / "manifest.json";

struct ManifestCase {
  std::string name;
  nlohmann::json json;
};

void PrintTo(const ManifestCase& c, std::ostream* os) {
  *os << c.name;
}

// Loaded at test registration; a broken manifest yields no cases (ManifestFile tests fail).
std::vector<ManifestCase> load_cases() {
  std::vector<ManifestCase> out;
  try {
    std::ifstream in(kManifest);
    if (!in) return out;
    const nlohmann::json cases = nlohmann::json::parse(in);
    if (!cases.is_array()) return out;
    for (const auto& c : cases)
      out.push_back({c.value("name", std::string("unnamed")), c});
  } catch (const std::exception&) {
    out.clear();
  }
  return out;
}

const std::vector<ManifestCase>& all_cases() {
  static const std::vector<ManifestCase> cases = load_cases();
  return cases;
}

std::string verdict_name(Verdict v) {
  return std::string(btcheck::sim::to_string(v));
}

struct Outcome {
  Verdict verdict = Verdict::good;
  std::array<uint64_t, btcheck::sim::kVerdictCount> counts{};
  uint64_t initial_states = 0;
  std::string first_reason;
  std::vector<std::string> reasons;
};

// Everything a simulation needs, kept alive together (GroundProblem points into the domain
// and task, the compiled tree into the problem).
Outcome run_case(const nlohmann::json& c, int threads) {
  using namespace btcheck;
  const std::string domain_path = (kFixtures / c.at("domain").get<std::string>()).string();
  const std::string task_path = (kFixtures / c.at("task").get<std::string>()).string();
  const std::string tree_path = (kFixtures / c.at("tree").get<std::string>()).string();
  const domain::Domain domain = domain::load_domain(domain_path);
  const domain::Task task = domain::load_task(task_path, domain);
  auto problem = std::make_unique<sim::GroundProblem>(domain, task);
  for (const auto& atom : c.value("vary", nlohmann::json::array()))
    problem->add_unknown(domain::parse_ground_atom(atom.get<std::string>(), {"--vary", 1, 1}));
  for (const auto& group : c.value("oneof", nlohmann::json::array()))
    problem->add_one_of(
        domain::parse_ground_atom_list(group.get<std::string>(), {"--oneof", 0, 0}));

  const tree::TreeDocument document = tree::load_tree_file(tree_path);
  const sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  const sim::CompiledTree compiled = sim::compile_tree(document, *problem, registry);
  sim::SimulationOptions options;
  if (c.contains("max_ticks")) options.max_ticks = c.at("max_ticks").get<int>();
  options.threads = threads;
  const sim::SimulationResult result = sim::simulate(compiled, options);
  Outcome out;
  out.verdict = result.verdict;
  out.counts = result.counts;
  out.initial_states = result.initial_states;
  for (const auto& cx : result.counterexamples)
    out.reasons.push_back(cx.reason);
  if (!out.reasons.empty()) out.first_reason = out.reasons.front();
  return out;
}

std::optional<Outcome> run_or_report(const nlohmann::json& c, int threads) {
  try {
    return run_case(c, threads);
  } catch (const btcheck::InputError& e) {
    ADD_FAILURE() << "threads=" << threads << ": InputError " << btcheck::to_string(e.where())
                  << ": " << e.message();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threads=" << threads << ": exception: " << e.what();
  }
  return std::nullopt;
}

class ManifestCaseTest : public ::testing::TestWithParam<ManifestCase> {};

TEST_P(ManifestCaseTest, HasTheExpectedVerdictCountsAndReason) {
  const nlohmann::json& c = GetParam().json;
  SCOPED_TRACE(c.value("why", std::string()));
  if (c.value("skip", false))
    GTEST_SKIP() << "BUG: " << c.value("bug", std::string("(no description)"));
  if (c.contains("bug")) RecordProperty("bug", c.at("bug").get<std::string>());

  const std::optional<Outcome> got = run_or_report(c, 0);
  ASSERT_TRUE(got.has_value());
  const nlohmann::json& expected = c.at("expected");
  const std::string bug_note =
      c.contains("bug") ? "\n(known bug: " + c.at("bug").get<std::string>() + ")" : "";
  EXPECT_EQ(verdict_name(got->verdict), expected.at("verdict").get<std::string>()) << bug_note;
  const nlohmann::json& counts = expected.at("counts");
  uint64_t total = 0;
  for (Verdict v : {Verdict::good, Verdict::bad_logic, Verdict::unreachable, Verdict::stuck}) {
    const uint64_t want = counts.at(verdict_name(v)).get<uint64_t>();
    total += want;
    EXPECT_EQ(got->counts[static_cast<int>(v)], want) << "count of " << verdict_name(v) << bug_note;
  }
  EXPECT_EQ(got->initial_states, total) << "the counts must add up to the initial states";
  if (expected.contains("reason_contains")) {
    const std::string want = expected.at("reason_contains").get<std::string>();
    EXPECT_NE(got->first_reason.find(want), std::string::npos)
        << "first counterexample's reason: " << got->first_reason
        << "\nexpected to contain: " << want << bug_note;
  }
  // One counterexample per failing verdict, none for a good tree.
  std::size_t failing_verdicts = 0;
  for (Verdict v : {Verdict::bad_logic, Verdict::unreachable, Verdict::stuck})
    if (got->counts[static_cast<int>(v)] > 0) ++failing_verdicts;
  EXPECT_EQ(got->reasons.size(), failing_verdicts);

  // The thread count must not change anything.
  const std::optional<Outcome> single = run_or_report(c, 1);
  ASSERT_TRUE(single.has_value());
  EXPECT_EQ(single->verdict, got->verdict);
  EXPECT_EQ(single->counts, got->counts);
  EXPECT_EQ(single->reasons, got->reasons);
}

std::string case_name(const ::testing::TestParamInfo<ManifestCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name.empty() ? "case_" + std::to_string(info.index) : name;
}

INSTANTIATE_TEST_SUITE_P(Manifest, ManifestCaseTest, ::testing::ValuesIn(all_cases()), case_name);

// The manifest itself: well formed, every file present, every feature the fixtures promise.
TEST(ManifestFile, IsWellFormedAndCoversEveryVerdict) {
  std::ifstream in(kManifest);
  ASSERT_TRUE(in) << "cannot open " << kManifest;
  nlohmann::json cases;
  ASSERT_NO_THROW(cases = nlohmann::json::parse(in));
  ASSERT_TRUE(cases.is_array());
  EXPECT_GE(cases.size(), 25u);
  ASSERT_EQ(all_cases().size(), cases.size());

  std::set<std::string> names, verdicts;
  bool vary = false, oneof = false, budget_stuck = false, loop_stuck = false;
  for (const auto& c : cases) {
    const std::string name = c.value("name", std::string());
    SCOPED_TRACE(name);
    EXPECT_FALSE(name.empty());
    EXPECT_TRUE(names.insert(name).second) << "duplicate case name";
    EXPECT_FALSE(c.value("why", std::string()).empty()) << "every case says why it exists";
    for (const char* key : {"tree", "domain", "task"}) {
      ASSERT_TRUE(c.contains(key) && c.at(key).is_string()) << key;
      EXPECT_TRUE(fs::is_regular_file(kFixtures / c.at(key).get<std::string>()))
          << c.at(key).get<std::string>();
    }
    ASSERT_TRUE(c.contains("vary") && c.at("vary").is_array());
    ASSERT_TRUE(c.contains("oneof") && c.at("oneof").is_array());
    vary = vary || !c.at("vary").empty();
    oneof = oneof || !c.at("oneof").empty();
    const nlohmann::json& e = c.at("expected");
    const std::string verdict = e.at("verdict").get<std::string>();
    verdicts.insert(verdict);
    for (const char* key : {"good", "bad_logic", "unreachable", "stuck"})
      EXPECT_TRUE(e.at("counts").contains(key)) << key;
    if (verdict == "stuck" && !c.contains("bug")) {
      const std::string reason = e.value("reason_contains", std::string());
      if (reason.find("--max-ticks") != std::string::npos) budget_stuck = true;
      if (reason.find("repeats itself") != std::string::npos) loop_stuck = true;
    }
  }
  EXPECT_EQ(verdicts, (std::set<std::string>{"good", "bad_logic", "unreachable", "stuck"}));
  EXPECT_TRUE(vary) << "some case uses --vary";
  EXPECT_TRUE(oneof) << "some case uses --oneof";
  EXPECT_TRUE(budget_stuck) << "some case is stuck by --max-ticks";
  EXPECT_TRUE(loop_stuck) << "some case is stuck by a loop";
}

}  // namespace
