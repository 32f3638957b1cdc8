// Code-BT benchmarks: parsing with the embedded CPython, checking the rules and converting to
// a tree, on the 61-line program fixtures/codebt/clean/sixty_lines.py against the serve
// domain. The interpreter is started before timing (start-up is measured once, separately:
// BM_CodeBtInterpreterStart reports the first start of this process).
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <string>

#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/python.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/tree/tree.hpp"

namespace {

using namespace btcheck;

std::string read_fixture(const std::string& relative) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/" + relative, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct CodeBtBench {
  std::string code = read_fixture("fixtures/codebt/clean/sixty_lines.py");
  domain::Domain domain =
      domain::parse_domain_json(read_fixture("fixtures/codebt/serve/domain.json"), "domain.json");
};

const CodeBtBench& bench_input() {
  static const CodeBtBench input;
  return input;
}

codebt::ProgramResult check(const codebt::Module& module, const CodeBtBench& input) {
  codebt::ProgramUnit unit;
  unit.file = "plan.py";
  unit.module = &module;
  unit.code = &input.code;
  return codebt::check_program({unit}, input.domain);
}

void BM_CodeBtInterpreterStart(benchmark::State& state) {
  for (auto _ : state) {
    const auto begin = std::chrono::steady_clock::now();
    codebt::start_python();  // only the first call in the process does the work
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  }
}
BENCHMARK(BM_CodeBtInterpreterStart)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_CodeBtParse(benchmark::State& state) {
  const CodeBtBench& input = bench_input();
  codebt::start_python();
  for (auto _ : state) {
    codebt::ParseResult parsed = codebt::parse_python(input.code, "plan.py");
    if (!parsed.module) state.SkipWithError("the fixture does not parse");
    benchmark::DoNotOptimize(parsed);
  }
}
BENCHMARK(BM_CodeBtParse)->Unit(benchmark::kMicrosecond);

void BM_CodeBtCheckAndConvert(benchmark::State& state) {
  const CodeBtBench& input = bench_input();
  const codebt::ParseResult parsed = codebt::parse_python(input.code, "plan.py");
  for (auto _ : state) {
    codebt::ProgramResult result = check(*parsed.module, input);
    if (!result.tree) state.SkipWithError("the fixture has findings");
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_CodeBtCheckAndConvert)->Unit(benchmark::kMicrosecond);

// The whole step after start-up: parse, check every rule, convert, write the XML.
void BM_CodeBtLintConvertWrite(benchmark::State& state) {
  const CodeBtBench& input = bench_input();
  codebt::start_python();
  for (auto _ : state) {
    codebt::ParseResult parsed = codebt::parse_python(input.code, "plan.py");
    codebt::ProgramResult result = check(*parsed.module, input);
    if (!result.tree) state.SkipWithError("the fixture has findings");
    std::string xml = tree::write_tree_xml(*result.tree, tree::Dialect::btcpp_v4);
    benchmark::DoNotOptimize(xml);
  }
}
BENCHMARK(BM_CodeBtLintConvertWrite)->Unit(benchmark::kMicrosecond);

}  // namespace
