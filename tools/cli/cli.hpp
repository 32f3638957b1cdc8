// The btcheck command line: each subcommand lives in its own file and registers itself with
// the CLI11 app; main() parses, runs the chosen command and maps errors to exit codes.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace btcheck::cli {

constexpr int kExitGood = 0;      // the tree is good / no findings at or above --fail-on
constexpr int kExitNotGood = 1;   // a verdict other than good / findings
constexpr int kExitUnusable = 2;  // missing file, unreadable domain, bad options

// A registered subcommand: the CLI11 subcommand and what runs when it was chosen. `run` may
// throw InputError (exit 2 with file:line:col) or any std::exception.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_simulate_command(CLI::App& app);
Command add_api_command(CLI::App& app);
Command add_lint_command(CLI::App& app);
Command add_convert_command(CLI::App& app);
Command add_score_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_generate_command(CLI::App& app);
Command add_loop_command(CLI::App& app);
Command add_init_command(CLI::App& app);

}  // namespace btcheck::cli
