// btcheck: command-line interface over the btcheck library.
// Exit codes: 0 good / clean, 1 not good / findings, 2 the input is unusable.
#include <iostream>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "cli/cli.hpp"

int main(int argc, char** argv) {
  using namespace btcheck::cli;
  CLI::App app{"btcheck: a behaviour-tree simulator and verifier"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "btcheck 0.1.0");

  std::vector<Command> commands;
  commands.push_back(add_simulate_command(app));
  commands.push_back(add_api_command(app));
  commands.push_back(add_lint_command(app));
  commands.push_back(add_convert_command(app));
  commands.push_back(add_score_command(app));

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
