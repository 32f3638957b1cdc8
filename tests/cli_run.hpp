// Test helper: runs the built `btcheck` (BTCHECK_BINARY) from the source directory, so that
// file names in its messages are the relative paths given, and captures exit code and output.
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

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string shell_word(const std::string& s) {
  std::string out = "'";
  for (const char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline CliResult run_btcheck(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  static std::atomic<int> runs{0};
  const fs::path base = fs::temp_directory_path() / ("btcheck_run_" + std::to_string(::getpid()) +
                                                     "_" + std::to_string(runs++));
  const fs::path out = base.string() + ".out", err = base.string() + ".err";
  std::string command =
      "cd " + shell_word(BTCHECK_SOURCE_DIR) + " && " + shell_word(BTCHECK_BINARY);
  for (const auto& a : args)
    command += " " + shell_word(a);
  command += " >" + shell_word(out.string()) + " 2>" + shell_word(err.string());
  const int status = std::system(command.c_str());
  const auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  CliResult result;
  result.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read(out);
  result.err = read(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return result;
}

}  // namespace btcheck::testing
