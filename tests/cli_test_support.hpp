// Runs the built `btcheck` (BTCHECK_BINARY) from the source directory, so that file names in
// its messages are the relative paths given, and captures its exit code and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace btcheck::testing {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs `btcheck <args>` with the source directory as working directory, and `environment`
// ("NAME=value", as env(1) takes it) added to its environment.
inline CliRun run_cli(const std::vector<std::string>& args, const std::string& environment = {}) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path();
  const std::string stem =
      "btcheck_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const fs::path out = dir / (stem + ".out");
  const fs::path err = dir / (stem + ".err");
  std::string command = "cd " + shell_quote(BTCHECK_SOURCE_DIR) + " && " +
                        (environment.empty() ? "" : "env " + shell_quote(environment) + " ") +
                        shell_quote(BTCHECK_BINARY);
  for (const auto& a : args)
    command += " " + shell_quote(a);
  command += " >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string());
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return run;
}

}  // namespace btcheck::testing
