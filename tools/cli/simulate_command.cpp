// `btcheck simulate`: tick a tree over every initial state of a task and classify it.
#include <iostream>
#include <memory>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/diagnostics_report.hpp"
#include "btcheck/report/simulation_report.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"
#include "cli/cli.hpp"
#include "cli/code_input.hpp"
#include "cli/domain_input.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

struct SimulateArgs {
  std::string tree;
  std::string domain;
  std::string task;
  std::vector<std::string> vary;
  std::vector<std::string> oneof;
  int max_ticks = 10000;
  uint64_t max_states = uint64_t{1} << 32;
  int tick_ms = 100;
  int threads = 0;
  std::size_t memo_mb = 1024;
  std::string format = "text";
  bool trace = false;
  bool no_memo = false;
  bool stats = false;
  bool no_coverage = false;
  std::vector<std::string> include_roots;
  CodeInputArgs code;
  domain::DomainOptions domain_options;
};

// The answer format restated by the feedback format.
constexpr const char* kCodeAnswerFormat =
    "answer with the corrected Code-BT code (functions of nested if/else over the given APIs, "
    "each returning True or False).";
constexpr const char* kTreeAnswerFormat =
    "answer with the whole corrected tree as one BehaviorTree.CPP XML document.";

int run_simulate(const SimulateArgs& args) {
  auto [domain, task] = domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(domain, std::cerr);
  sim::GroundProblem problem(domain, task);
  for (const auto& atom : args.vary)
    problem.add_unknown(domain::parse_ground_atom(atom, {"--vary", 0, 0}));
  for (const auto& group : args.oneof)
    problem.add_one_of(domain::parse_ground_atom_list(group, {"--oneof", 0, 0}));
  const bool code_input = is_code_input(args.tree);
  tree::TreeDocument document;
  if (code_input) {
    // Code-BT code: lint and convert it first; code that breaks the rules is not simulated.
    const codebt::CodeLintResult lint = lint_code_input(args.tree, domain, args.code, &task);
    if (!lint.tree) {
      report::SourceMap sources(lint.sources.begin(), lint.sources.end());
      std::cout << (args.format == "feedback"
                        ? report::render_feedback(lint.findings, sources,
                                                  {"Your code", kCodeAnswerFormat})
                        : report::render_text(lint.findings, sources));
      if (args.format != "feedback")
        std::cerr << "btcheck: error: not simulated: the code has errors (see above)\n";
      return kExitNotGood;
    }
    document = *lint.tree;
  } else {
    tree::ReadOptions read;
    read.include_roots = args.include_roots;
    document = tree::load_tree_file(args.tree, read);
  }
  sim::CompileOptions compile_options;
  compile_options.tick_period_ms = args.tick_ms;
  const sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  sim::CompiledTree compiled = sim::compile_tree(document, problem, registry, compile_options);

  sim::SimulationOptions options;
  options.max_ticks = args.max_ticks;
  options.max_states = args.max_states;
  options.threads = args.threads;
  options.memo_bytes = args.memo_mb << 20;
  options.memoize = !args.no_memo;
  const sim::SimulationResult result = sim::simulate(compiled, options);

  report::SimulationReportOptions report_options;
  report_options.trace = args.trace;
  report_options.stats = args.stats;
  report_options.coverage = !args.no_coverage;
  report_options.tree_file = args.tree;
  if (args.format == "json")
    std::cout << report::simulation_json(compiled, result, report_options).dump(2) << "\n";
  else if (args.format == "feedback")
    std::cout << report::render_simulation_feedback(
        compiled, result, report_options, code_input ? kCodeAnswerFormat : kTreeAnswerFormat);
  else
    std::cout << report::render_simulation_text(compiled, result, report_options);
  return result.verdict == sim::Verdict::good ? kExitGood : kExitNotGood;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* simulate = app.add_subcommand(
      "simulate", "tick a tree over every initial state of a task and classify it");
  simulate->add_option("tree", args->tree, "behaviour tree XML, or Code-BT code (.py / response)")
      ->required();
  simulate->add_option("--domain,-d", args->domain, "domain: .json or .pddl")->required();
  simulate->add_option("--task,-t", args->task, "task: .json or .pddl")->required();
  simulate->add_option("--vary", args->vary,
                       "an atom whose initial value is unknown, e.g. \"(door-open)\"");
  simulate->add_option(
      "--oneof", args->oneof,
      "a group of atoms exactly one of which is true, e.g. \"(at cup a) (at cup b)\"");
  simulate
      ->add_option("--max-ticks", args->max_ticks,
                   "tickOnce calls per run before it counts as stuck")
      ->check(CLI::Range(1, 100000000));
  simulate->add_option("--max-states", args->max_states, "refuse tasks with more initial states")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 62));
  simulate->add_option("--tick-ms", args->tick_ms, "simulated milliseconds per tick")
      ->check(CLI::Range(1, 3600000));
  simulate->add_option("--threads,-j", args->threads, "worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  simulate
      ->add_option("--memo-mb", args->memo_mb,
                   "memo table budget in MiB (past it nothing more is memoised)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 20));
  simulate->add_option("--format,-f", args->format, "output format")
      ->check(CLI::IsMember({"text", "json", "feedback"}));
  simulate->add_flag("--trace", args->trace, "print every tick of each counterexample");
  simulate->add_flag("--no-memo", args->no_memo, "do not memoise configurations (for benchmarks)");
  simulate->add_flag("--stats", args->stats, "exploration statistics");
  simulate->add_flag("--no-coverage", args->no_coverage, "leave node coverage out");

  add_include_root_option(*simulate, args->include_roots);
  add_domain_options(*simulate, args->domain_options);
  add_code_input_options(*simulate, args->code);
  return {simulate, [args] { return run_simulate(*args); }};
}

}  // namespace btcheck::cli
