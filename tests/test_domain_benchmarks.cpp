// Every row of the domain benchmarks (domains/*/benchmark.json: household, tamp, nav2) scores its
// expected verdict, counts and reason, through the score library exactly as `btcheck score`
// runs it. One test per row. A benchmark file that does not exist (yet) is one skipped test
// saying so; rows that read ../shared (the nav2 rows read its navigator trees) are skipped,
// counted, without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/score/score.hpp"
#include "shared_fixtures.hpp"

namespace {

namespace fs = std::filesystem;
using namespace btcheck;

const fs::path kSource = fs::path(BTCHECK_SOURCE_DIR);
const fs::path kShared = (kSource / ".." / "shared").lexically_normal();

struct BenchmarkCase {
  std::string name;     // gtest name: benchmark_rowid
  std::string file;     // the manifest
  std::string problem;  // when set, the case only reports it (absent or unreadable file)
  bool problem_is_failure = false;
  std::shared_ptr<const score::Dataset> dataset;
  std::size_t row = 0;
};

void PrintTo(const BenchmarkCase& c, std::ostream* os) {
  *os << c.name;
}

bool under(const fs::path& path, const fs::path& dir) {
  const fs::path p = fs::absolute(path).lexically_normal();
  const auto [d, _] = std::mismatch(dir.begin(), dir.end(), p.begin(), p.end());
  return d == dir.end();
}

// True when the row's tree or task is, or its task points at (a BDDL overlay's `bddl`), a file
// in ../shared.
bool reads_shared(const score::Row& row) {
  const bool source_is_file = row.source_name == row.source;
  if (under(row.task, kShared) || (source_is_file && under(row.source, kShared))) return true;
  if (fs::path(row.task).extension() != ".json") return false;
  std::ifstream in(row.task, std::ios::binary);
  if (!in) return false;
  try {
    const nlohmann::json task = nlohmann::json::parse(in);
    if (task.is_object() && task.contains("bddl") && task["bddl"].is_string())
      return under(fs::path(row.task).parent_path() / task["bddl"].get<std::string>(), kShared);
  } catch (const nlohmann::json::exception&) {
  }
  return false;
}

std::string gtest_name(const std::string& text) {
  std::string name;
  for (char ch : text)
    name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

std::vector<BenchmarkCase> load_cases() {
  std::vector<BenchmarkCase> cases;
  for (const char* benchmark : {"household", "tamp", "nav2"}) {
    const fs::path file = kSource / "domains" / benchmark / "benchmark.json";
    BenchmarkCase head;
    head.name = std::string(benchmark) + "_manifest";
    head.file = file.string();
    if (!fs::exists(file)) {
      head.problem = file.string() + " does not exist yet";
      cases.push_back(head);
      continue;
    }
    try {
      auto dataset = std::make_shared<const score::Dataset>(score::load_dataset(file.string()));
      std::set<std::string> names;
      for (std::size_t i = 0; i < dataset->rows.size(); ++i) {
        BenchmarkCase c;
        // Test names must be unique: ids that differ only in punctuation get a suffix.
        c.name = gtest_name(std::string(benchmark) + "_" + dataset->rows[i].row.id);
        for (int n = 2; !names.insert(c.name).second; ++n)
          c.name = gtest_name(std::string(benchmark) + "_" + dataset->rows[i].row.id) + "_" +
                   std::to_string(n);
        c.file = file.string();
        c.dataset = dataset;
        c.row = i;
        cases.push_back(std::move(c));
      }
    } catch (const InputError& e) {
      head.problem = to_string(e.where()) + ": " + e.message();
      head.problem_is_failure = true;
      cases.push_back(head);
    }
  }
  return cases;
}

const std::vector<BenchmarkCase>& all_cases() {
  static const std::vector<BenchmarkCase> cases = load_cases();
  return cases;
}

class DomainBenchmarkRow : public ::testing::TestWithParam<BenchmarkCase> {};

TEST_P(DomainBenchmarkRow, ScoresItsExpectedVerdict) {
  const BenchmarkCase& c = GetParam();
  if (!c.problem.empty()) {
    if (c.problem_is_failure) FAIL() << c.problem;
    GTEST_SKIP() << c.problem;
  }
  const score::DatasetRow& entry = c.dataset->rows[c.row];
  SCOPED_TRACE(entry.row.why);
  ASSERT_FALSE(entry.error) << *entry.error;
  ASSERT_TRUE(entry.row.expected) << "every benchmark row has an expected verdict";
  // The shipped domains vendor what they need; a row that still reads ../shared is counted.
  if (reads_shared(entry.row)) BTCHECK_REQUIRE_SHARED();
  const score::Scorer scorer;
  const score::RowResult result = scorer.score(entry);
  EXPECT_EQ(score::to_string(result.verdict), score::to_string(entry.row.expected->verdict))
      << result.error;
  if (entry.row.expected->counts && result.simulated) {
    for (int v = 0; v < sim::kVerdictCount; ++v)
      EXPECT_EQ(result.counts[static_cast<std::size_t>(v)],
                (*entry.row.expected->counts)[static_cast<std::size_t>(v)])
          << "count of " << sim::to_string(static_cast<sim::Verdict>(v));
  }
  EXPECT_EQ(result.match, true) << result.mismatch;
}

std::string case_name(const ::testing::TestParamInfo<BenchmarkCase>& info) {
  return info.param.name.empty() ? "case_" + std::to_string(info.index) : info.param.name;
}

INSTANTIATE_TEST_SUITE_P(DomainBenchmarks, DomainBenchmarkRow, ::testing::ValuesIn(all_cases()),
                         case_name);

}  // namespace
