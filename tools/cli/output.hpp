// Where a command's result goes: standard output, or a file written atomically that may not be
// any of the run's inputs (btcheck/diagnostics/files.hpp). Shared by every command with -o.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::cli {

// The files a run read, for refusing an output that would overwrite one of them.
class RunInputs {
 public:
  void add(const std::string& path);
  void add(const std::vector<std::string>& paths);
  void add(const tree::TreeDocument& document);  // the tree file and its includes
  void add(const domain::Domain& domain);
  void add(const domain::Task& task);
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::vector<std::string> paths_;
};

// `path` empty or "-": standard output (its write errors surface in finish_stdout()).
// Otherwise an atomic file, refused when it is one of `inputs`; `option` names it in messages.
void write_result(const std::string& path, std::string_view text, const RunInputs& inputs,
                  std::string_view option = "--output");

// --include-root DIR (repeatable): folders besides the tree's own that <include>s may read.
void add_include_root_option(CLI::App& command, std::vector<std::string>& roots);

}  // namespace btcheck::cli
