// The generation loop's per-answer cost in-process: one `btcheck check` of a Code-BT answer
// (read, parse with the embedded CPython, lint, convert, simulate, render the JSON document
// with its feedback), with the domain loaded once and the interpreter started before timing.
// Compare with `btcheck check` as a process (README, "The generation loop").
#include <benchmark/benchmark.h>

#include <fstream>
#include <iterator>
#include <string>

#include "btcheck/check/check.hpp"
#include "btcheck/codebt/python.hpp"
#include "btcheck/domain/load.hpp"

namespace {

using namespace btcheck;

std::string read_fixture(const std::string& relative) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/" + relative, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void check_answers(benchmark::State& state, const std::string& answer_file, AnswerKind kind) {
  const domain::DomainAndTask task =
      domain::load_domain_and_task(BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/domain.json",
                                   BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/task.json");
  const codebt::CodeFile answer{answer_file, read_fixture(answer_file)};
  codebt::start_python();
  check::CheckOptions options;
  options.simulation.threads = 1;
  report::SimulationReportOptions report;
  report.tree_file = answer_file;
  for (auto _ : state) {
    const check::CheckResult result =
        check::run_check(task, {}, check::Candidate::code({answer}, kind), options);
    std::string json = check::check_json(result, report).dump();
    benchmark::DoNotOptimize(json);
  }
}

// A good answer: simulated, with an empty feedback.
void BM_CheckGoodAnswer(benchmark::State& state) {
  check_answers(state, "fixtures/codebt/serve/serve.py", AnswerKind::python_code);
}
BENCHMARK(BM_CheckGoodAnswer)->Unit(benchmark::kMicrosecond);

// A JSON answer that is simulated bad_logic: a counterexample and its feedback.
void BM_CheckBadLogicAnswer(benchmark::State& state) {
  check_answers(state, "fixtures/codebt/responses/serve_wrong_place.json", AnswerKind::json_code);
}
BENCHMARK(BM_CheckBadLogicAnswer)->Unit(benchmark::kMicrosecond);

}  // namespace
