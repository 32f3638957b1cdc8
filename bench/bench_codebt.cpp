// Code-BT benchmarks: parsing with the embedded CPython, checking the rules and converting to
// a tree, on the 61-line program fixtures/codebt/clean/sixty_lines.py against the serve
// domain; and the whole Code-BT layer on one function of 500, 5,000 and 50,000 lines, whose
// times grow by ten at each step when it is linear (BM_CodeBtLongFunction*). The interpreter
// is started before timing (start-up is measured once, separately: BM_CodeBtInterpreterStart
// reports the first start of this process).
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../tests/codebt_long_code.hpp"
#include "btcheck/codebt/lint.hpp"
#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/python.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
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

// Read, parse, convert the AST, check every rule, convert to a tree and write its XML: one
// function of state.range(0) lines, as a .py file.
void long_function(benchmark::State& state, codebt::testing::LongCode shape) {
  const CodeBtBench& input = bench_input();
  const std::vector<codebt::CodeFile> rounds{
      {"plan.py", codebt::testing::long_code(shape, static_cast<int>(state.range(0)))}};
  codebt::CodeLintOptions options;
  options.program.allow_and_or = true;
  codebt::start_python();
  for (auto _ : state) {
    codebt::CodeLintResult result = codebt::lint_code(rounds, input.domain, options);
    std::string xml =
        result.tree ? tree::write_tree_xml(*result.tree, tree::Dialect::btcpp_v4) : std::string();
    benchmark::DoNotOptimize(xml);
    benchmark::DoNotOptimize(result);
  }
  state.SetComplexityN(state.range(0));
}

// A valid function: one `if` over a chain of `and`s, one Sequence child per line.
void BM_CodeBtLongFunctionTree(benchmark::State& state) {
  long_function(state, codebt::testing::LongCode::and_chain);
}
BENCHMARK(BM_CodeBtLongFunctionTree)
    ->Arg(500)
    ->Arg(5000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// A function that breaks a rule on every line: one CB004 finding per line, each quoting its call.
void BM_CodeBtLongFunctionFindings(benchmark::State& state) {
  long_function(state, codebt::testing::LongCode::bare_calls);
}
BENCHMARK(BM_CodeBtLongFunctionFindings)
    ->Arg(500)
    ->Arg(5000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace
