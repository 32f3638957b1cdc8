// `btcheck simulate`: tick a tree over every initial state of a task and classify it.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "btcheck/check/check.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/simulation_report.hpp"
#include "btcheck/report/tree_picture.hpp"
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
  uint64_t parallel_after_forks = sim::SimulationOptions{}.parallel_after_forks;
  std::size_t memo_mb = 1024;
  std::string format = "text";
  bool trace = false;
  bool no_memo = false;
  bool stats = false;
  bool no_coverage = false;
  bool no_hints = false;
  std::string dot;  // --dot FILE: the picture's DOT text
  std::string svg;  // --svg FILE: the picture drawn
  bool reinit = false;
  bool no_reinit = false;
  bool no_replan = false;
  bool perturb = false;
  std::vector<std::string> perturbable;
  int perturb_ticks = 20;
  std::vector<std::string> include_roots;
  CodeInputArgs code;
  domain::DomainOptions domain_options;
};

check::OutputFormat output_format(const std::string& name) {
  if (name == "json") return check::OutputFormat::json;
  if (name == "feedback") return check::OutputFormat::feedback;
  return check::OutputFormat::text;
}

// --dot and --svg: the simulated tree coloured by coverage, the first counterexample's path
// highlighted (docs/pictures.md). Written before the report, so that a refused picture (a
// tree too large to draw) is an error before anything is printed.
void write_pictures(const SimulateArgs& args, const domain::DomainAndTask& loaded,
                    const check::CheckResult& result) {
  report::PictureOptions picture;
  picture.title = args.tree;
  const std::string dot =
      report::simulation_dot(result.simulation->compiled, result.simulation->result, picture);
  RunInputs inputs;
  inputs.add(args.tree);
  inputs.add(loaded.domain);
  inputs.add(loaded.task);
  for (const auto& [file, text] : result.sources)
    inputs.add(file);
  if (!args.dot.empty()) write_result(args.dot, dot, inputs, "--dot");
  if (!args.svg.empty()) write_result(args.svg, report::dot_to_svg(dot), inputs, "--svg");
}

int run_simulate(const SimulateArgs& args) {
  for (const auto& [option, path] : {std::pair{"--dot", &args.dot}, {"--svg", &args.svg}})
    if (*path == "-")
      throw InputError({option, 0, 0}, fmt::format("{} writes a file, not standard output", option),
                       fmt::format("give {} FILE", option));
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(loaded.domain, std::cerr);
  const check::Scenario scenario =
      check::Scenario::parse(args.vary, args.oneof, "--vary", "--oneof");

  check::Candidate candidate;
  if (is_code_input(args.tree)) {
    candidate =
        check::Candidate::code(code_rounds(args.tree, args.code), answer_kind_of_file(args.tree));
  } else {
    tree::ReadOptions read;
    read.include_roots = args.include_roots;
    candidate = check::Candidate::tree_file(args.tree, read);
  }
  check::CheckOptions options;
  options.compile.tick_period_ms = args.tick_ms;
  options.simulation.max_ticks = args.max_ticks;
  options.simulation.max_states = args.max_states;
  options.simulation.threads = args.threads;
  options.simulation.parallel_after_forks = args.parallel_after_forks;
  options.simulation.memo_bytes = args.memo_mb << 20;
  options.simulation.memoize = !args.no_memo;
  options.repair_hints = !args.no_hints;
  options.replan = !args.no_replan;
  if (args.perturb) {
    options.perturb = loaded.task.perturbable;
    if (!args.perturbable.empty()) options.perturb.clear();
    for (const auto& atom : args.perturbable)
      options.perturb.push_back(domain::parse_ground_atom(atom, {"--perturbable", 0, 0}));
    // A task that marks none: the atoms its goal reads.
    options.perturb_goal_atoms = options.perturb.empty();
    options.perturb_ticks = args.perturb_ticks;
  }
  if (args.reinit || args.no_reinit) options.reinit_on_change = args.reinit;
  {
    codebt::CodeLintOptions code = code_lint_options(args.code, loaded.domain);
    options.program = code.program;
    options.selection = std::move(code.selection);
  }
  options.quality = args.format == "json";  // shown only there
  const check::CheckResult result = check::run_check(loaded, scenario, candidate, options);

  report::SimulationReportOptions report_options;
  report_options.trace = args.trace;
  report_options.stats = args.stats;
  report_options.coverage = !args.no_coverage;
  report_options.tree_file = args.tree;
  const check::OutputFormat format = output_format(args.format);
  if (result.simulated() && (!args.dot.empty() || !args.svg.empty()))
    write_pictures(args, loaded, result);
  std::cout << check::render(result, format, report_options);
  if (!result.simulated()) {
    if (!args.dot.empty() || !args.svg.empty())
      std::cerr << "btcheck: note: no picture written: the code was not simulated\n";
    // Code that breaks the rules is not simulated.
    if (format == check::OutputFormat::text)
      std::cerr << "btcheck: error: not simulated: the code has errors (see above)\n";
    return kExitNotGood;
  }
  return result.simulation->result.verdict == sim::Verdict::good ? kExitGood : kExitNotGood;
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
      ->add_option("--parallel-after-forks", args->parallel_after_forks,
                   "forks explored on one thread before exploring on --threads threads "
                   "(the result is the same; 0 takes the parallel path at once, for tests)")
      ->check(CLI::Range(uint64_t{0}, UINT64_MAX));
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
  auto* reinit = simulate->add_flag(
      "--reinit-on-change", args->reinit,
      "re-initialise the tree when an exogenous event changes the state, as the TAMP paper's "
      "executor does (default for a tree with the Task Level behaviour, TaskLevelBehavior)");
  simulate
      ->add_flag("--no-reinit-on-change", args->no_reinit,
                 "never re-initialise the tree on a change of state (the default for other trees)")
      ->excludes(reinit);
  auto* perturb = simulate->add_flag(
      "--perturb", args->perturb,
      "flip each perturbable atom once, after each of ticks 1..--perturb-ticks, one "
      "perturbation per simulation, and report the share the tree survives");
  simulate
      ->add_option("--perturbable", args->perturbable,
                   "with --perturb: an atom to flip, instead of the task's `perturbable` "
                   "(repeatable)")
      ->needs(perturb);
  simulate
      ->add_option("--perturb-ticks", args->perturb_ticks,
                   "with --perturb: the last tick after which an atom is flipped (default 20)")
      ->check(CLI::Range(1, 10000))
      ->needs(perturb);
  simulate->add_flag("--no-replan", args->no_replan,
                     "`ReplanTasks` fails instead of planning again from the simulated state");
  simulate->add_flag("--no-hints", args->no_hints,
                     "no repair hints (the planner's steps that make a failed action's "
                     "precondition hold; docs/repair-hints.md)");

  simulate->add_option("--dot", args->dot,
                       "write the tree as Graphviz DOT to FILE, coloured by coverage with the "
                       "counterexample's path highlighted (docs/pictures.md)");
  simulate->add_option("--svg", args->svg, "draw that picture as SVG into FILE");
  add_include_root_option(*simulate, args->include_roots);
  add_domain_options(*simulate, args->domain_options);
  add_code_input_options(*simulate, args->code);
  return {simulate, [args] { return run_simulate(*args); }};
}

}  // namespace btcheck::cli
