// Linting all 594 BTGenBot outputs (../shared/fixtures/external/btgenbot/dataset/bt_dataset.json,
// read once, outside the timing) with the tree verifier, no domain. Target: under 1 s.
#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "btcheck/verify/verify.hpp"

namespace {

void BM_LintBtGenBotDataset(benchmark::State& state) {
  const std::filesystem::path dataset =
      std::filesystem::path(BTCHECK_SOURCE_DIR) /
      "../shared/fixtures/external/btgenbot/dataset/bt_dataset.json";
  std::ifstream in(dataset);
  if (!in) {
    state.SkipWithError("BTGenBot dataset not found");
    return;
  }
  const nlohmann::json records = nlohmann::json::parse(in);
  std::vector<std::pair<std::string, std::string>> trees;
  for (std::size_t i = 0; i < records.size(); ++i)
    trees.emplace_back(records[i].at("output").get<std::string>(),
                       (dataset.parent_path() / ("output_" + std::to_string(i) + ".xml")).string());
  std::size_t findings = 0;
  for (auto _ : state) {
    findings = 0;
    for (const auto& [text, name] : trees)
      findings += btcheck::verify::lint_tree_text(text, name).findings.size();
    benchmark::DoNotOptimize(findings);
  }
  state.counters["trees"] = static_cast<double>(trees.size());
  state.counters["findings"] = static_cast<double>(findings);
}
BENCHMARK(BM_LintBtGenBotDataset)->Unit(benchmark::kMillisecond);

}  // namespace
