// btcheck: command-line interface over the btcheck library.
// Exit codes: 0 good / clean, 1 not good / findings, 2 the input is unusable.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/version.hpp"
#include "cli/cli.hpp"

int main(int argc, char** argv) {
  using namespace btcheck::cli;
  CLI::App app{"btcheck: a behaviour-tree simulator and verifier"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("btcheck {}", btcheck::kVersion));

  std::vector<Command> commands;
  commands.push_back(add_simulate_command(app));
  commands.push_back(add_api_command(app));
  commands.push_back(add_lint_command(app));
  commands.push_back(add_convert_command(app));
  commands.push_back(add_score_command(app));
  commands.push_back(add_check_command(app));
  commands.push_back(add_plan_command(app));
  commands.push_back(add_generate_command(app));
  commands.push_back(add_loop_command(app));
  commands.push_back(add_init_command(app));

  // CLI11 says only "A subcommand is required" for a misspelt command; name it.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const Command& command : commands)
      names.push_back(command.app->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "btcheck: error: unknown command `" << argv[1] << "`"
                << btcheck::did_you_mean(argv[1], names) << "\n  help: the commands are "
                << fmt::format("{}", fmt::join(names, ", ")) << "; see btcheck --help\n";
      return kExitUnusable;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses exit codes from 100 up; unusable input is 2 here.
    app.exit(e);
    return kExitUnusable;
  }
  try {
    for (const Command& command : commands) {
      if (!*command.app) continue;
      const int code = command.run();
      // A full disk or a closed pipe under stdout is an error, not a result.
      btcheck::finish_stdout();
      return code;
    }
  } catch (const btcheck::InputError& e) {
    std::cerr << btcheck::to_string(e.where()) << ": error: " << e.message() << "\n";
    if (!e.help().empty()) std::cerr << "  help: " << e.help() << "\n";
    return kExitUnusable;
  } catch (const std::bad_alloc&) {
    std::cerr << "btcheck: error: out of memory\n";
    return kExitUnusable;
  } catch (const std::exception& e) {
    std::cerr << "btcheck: internal error: " << e.what() << "\n";
    return kExitUnusable;
  }
  return kExitUnusable;
}
