#include "cli/output.hpp"

#include "btcheck/diagnostics/files.hpp"

namespace btcheck::cli {

void RunInputs::add(const std::string& path) {
  if (!path.empty() && path != "-") paths_.push_back(path);
}

void RunInputs::add(const std::vector<std::string>& paths) {
  for (const std::string& path : paths)
    add(path);
}

void RunInputs::add(const tree::TreeDocument& document) {
  add(document.files);
}

void RunInputs::add(const domain::Domain& domain) {
  add(domain.source_file);
  add(domain.also_read);
}

void RunInputs::add(const domain::Task& task) {
  add(task.source_file);
  add(task.also_read);
}

void write_result(const std::string& path, std::string_view text, const RunInputs& inputs,
                  std::string_view option) {
  if (path.empty() || path == "-") {
    write_stdout(text);
    return;
  }
  write_output_file(path, text, inputs.paths(), option);
}

void add_include_root_option(CLI::App& command, std::vector<std::string>& roots) {
  command
      .add_option("--include-root", roots,
                  "a folder <include>s may read from besides the tree file's own (repeatable)")
      ->check(CLI::ExistingDirectory);
}

}  // namespace btcheck::cli
