// `btcheck check`: one LLM answer — Code-BT code (.py or a JSON answer) or a tree (.xml) —
// through every stage a generation loop needs (format, syntax, rules, simulation), with one
// machine-readable result whatever the stage, and exit codes that tell the stages apart.
#include <iostream>
#include <memory>

#include "btcheck/check/check.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/domain/load.hpp"
#include "cli/cli.hpp"
#include "cli/code_input.hpp"
#include "cli/domain_input.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

// The answer breaks its format, Python's syntax or the rules: it was not simulated. Distinct
// from kExitNotGood (simulated, a verdict other than good) and kExitUnusable (bad input).
constexpr int kExitAnswerHasErrors = 3;

struct CheckArgs {
  std::string answer;
  std::string domain;
  std::string task;
  std::string format = "json";
  int max_ticks = 10000;
  int threads = 0;
  bool trace = false;
  std::vector<std::string> include_roots;
  CodeInputArgs code;
  domain::DomainOptions domain_options;
};

check::Candidate candidate_of(const CheckArgs& args) {
  if (!is_code_input(args.answer)) {
    tree::ReadOptions read;
    read.include_roots = args.include_roots;
    return check::Candidate::tree_file(args.answer, read);
  }
  return check::Candidate::code(code_rounds(args.answer, args.code),
                                answer_kind_of_file(args.answer));
}

int run_check(const CheckArgs& args) {
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(loaded.domain, std::cerr);
  check::CheckOptions options;
  options.lint_trees = true;
  options.simulate_only_clean_trees = true;
  options.simulation.max_ticks = args.max_ticks;
  options.simulation.threads = args.threads;
  {
    codebt::CodeLintOptions code = code_lint_options(args.code, loaded.domain);
    options.program = code.program;
    options.selection = std::move(code.selection);
  }
  options.quality = true;  // in the JSON outputs
  const check::CheckResult result = check::run_check(loaded, {}, candidate_of(args), options);

  report::SimulationReportOptions report_options;
  report_options.trace = args.trace;
  report_options.tree_file = args.answer;
  if (args.format == "json")
    std::cout << check::check_json(result, report_options).dump(2) << "\n";
  else
    std::cout << check::render(
        result,
        args.format == "feedback" ? check::OutputFormat::feedback : check::OutputFormat::text,
        report_options);
  if (!result.simulated())
    return result.selection_answer && !result.has_errors() ? kExitGood : kExitAnswerHasErrors;
  return result.simulation->result.verdict == sim::Verdict::good ? kExitGood : kExitNotGood;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* command = app.add_subcommand(
      "check",
      "check one LLM answer (code or tree) through format, syntax, rules and simulation; "
      "exit 0 good (or a clean API selection), 1 simulated but not good, 2 unusable input, 3 the "
      "answer has errors");
  command->add_option("answer", args->answer, "Code-BT code (.py or JSON answer) or tree XML")
      ->required();
  command->add_option("--domain,-d", args->domain, "domain: .json or .pddl")->required();
  command->add_option("--task,-t", args->task, "task: .json or .pddl")->required();
  command->add_option("--format,-f", args->format, "output format (json: one document)")
      ->check(CLI::IsMember({"json", "text", "feedback"}));
  command
      ->add_option("--max-ticks", args->max_ticks,
                   "tickOnce calls per run before it counts as stuck")
      ->check(CLI::Range(1, 100000000));
  command->add_option("--threads,-j", args->threads, "worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  command->add_flag("--trace", args->trace, "text: print every tick of each counterexample");
  add_include_root_option(*command, args->include_roots);
  add_domain_options(*command, args->domain_options);
  add_code_input_options(*command, args->code);
  return {command, [args] { return run_check(*args); }};
}

}  // namespace btcheck::cli
