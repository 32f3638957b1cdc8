// `btcheck loop`: Code-BT's generation loop with a command as the generator (check/loop.hpp).
// The summary goes to stdout; --log writes one JSONL record per round.
#include <iostream>
#include <memory>

#include "btcheck/check/loop.hpp"
#include "btcheck/domain/load.hpp"
#include "cli/cli.hpp"
#include "cli/domain_input.hpp"
#include "cli/generator_process.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

struct LoopArgs {
  std::string domain;
  std::string task;
  GeneratorProcessOptions generator;
  int rounds = 3;
  std::vector<std::string> subtasks;
  std::string log;
  std::string format = "text";
  bool no_time = false;
  int max_ticks = 10000;
  domain::DomainOptions domain_options;
};

int run_loop_command(const LoopArgs& args) {
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(loaded.domain, std::cerr);
  RunInputs inputs;
  inputs.add(loaded.domain);
  inputs.add(loaded.task);
  check::LoopOptions options;
  options.rounds = args.rounds;
  options.subtasks = args.subtasks;
  options.check.simulation.max_ticks = args.max_ticks;
  const check::LoopResult result = check::run_loop(
      loaded, [&](const check::LoopRound& round) { return run_generator(args.generator, round); },
      options);
  if (!args.log.empty()) {
    std::string log;
    for (const check::LoopRound& round : result.rounds)
      log += check::loop_round_json(round, !args.no_time).dump() + "\n";
    // The last record is the outcome, rounds-to-pass included.
    log += nlohmann::ordered_json{{"summary", check::loop_summary_json(result)}}.dump() + "\n";
    write_result(args.log, log, inputs, "--log");
  }
  std::cout << (args.format == "json" ? check::loop_summary_json(result).dump(2) + "\n"
                                      : check::render_loop_summary(result));
  return result.passed ? kExitGood : kExitNotGood;
}

}  // namespace

Command add_loop_command(CLI::App& app) {
  auto args = std::make_shared<LoopArgs>();
  CLI::App* command = app.add_subcommand(
      "loop",
      "run Code-BT's generation loop with a command as the generator: phase 1's selection, "
      "phase 2's code, feedback until clean or --rounds, then simulation; exit 0 when the code "
      "simulates good, 1 when the rounds ran out, 2 on unusable input or a failing generator");
  command->add_option("--domain,-d", args->domain, "domain: .json or .pddl")->required();
  command->add_option("--task,-t", args->task, "task: .json or .pddl")->required();
  command
      ->add_option("--generator,-g", args->generator.command,
                   "shell command: reads a prompt on stdin, writes the answer on stdout")
      ->required();
  command->add_option("--rounds,-n", args->rounds, "answers per step (the paper: 3)")
      ->check(CLI::Range(1, 100));
  command->add_option("--subtask", args->subtasks,
                      "a subtask function phase 2 writes in its own step before the main task "
                      "(repeatable, in order)");
  command->add_option("--log", args->log, "write one JSONL record per round to this file");
  command->add_flag("--no-time", args->no_time, "leave the timings out of the log");
  command->add_option("--format,-f", args->format, "summary format")
      ->check(CLI::IsMember({"text", "json"}));
  command
      ->add_option("--generator-timeout", args->generator.timeout_seconds,
                   "seconds one answer may take")
      ->check(CLI::Range(0.001, 86400.0));
  command
      ->add_option("--max-answer-bytes", args->generator.max_answer_bytes,
                   "the longest answer accepted")
      ->check(CLI::Range(1, 1 << 30));
  command
      ->add_option("--max-ticks", args->max_ticks,
                   "tickOnce calls per run before it counts as stuck")
      ->check(CLI::Range(1, 100000000));
  add_domain_options(*command, args->domain_options);
  return {command, [args] { return run_loop_command(*args); }};
}

}  // namespace btcheck::cli
