// Code-BT input shared by `lint`, `convert` and `simulate`: the options that say what the
// earlier rounds are, and the one way to lint a code file with them.
#pragma once

#include <string>
#include <vector>

#include "btcheck/codebt/lint.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "cli/cli.hpp"

namespace btcheck::cli {

struct CodeInputArgs {
  std::vector<std::string> context;  // earlier rounds, oldest first
  std::string session;               // a session file listing earlier rounds
  bool allow_and_or = false;
  std::string main_function;
  std::string selection;  // phase 1's answer: the APIs the code may call
};

// Adds --context, --session, --allow-and-or, --main and --selection to `command`.
void add_code_input_options(CLI::App& command, CodeInputArgs& args);

// True for files read as Code-BT input rather than tree XML: everything but .xml.
bool is_code_input(const std::string& path);

// The domain named by --domain, or by the session file when --domain is empty; a code input
// without either is an InputError naming the option.
domain::Domain load_code_domain(const std::string& domain_path, const CodeInputArgs& args,
                                const std::string& input,
                                const domain::DomainOptions& options = {});

// The rounds of a code input: the session's and --context's, oldest first, then `path`.
std::vector<codebt::CodeFile> code_rounds(const std::string& path, const CodeInputArgs& args);

// The lint options --allow-and-or, --main and --selection give (reading the selection file).
codebt::CodeLintOptions code_lint_options(const CodeInputArgs& args, const domain::Domain& domain);

// Lints `path` with the earlier rounds of `args` as context.
codebt::CodeLintResult lint_code_input(const std::string& path, const domain::Domain& domain,
                                       const CodeInputArgs& args,
                                       const domain::Task* task = nullptr);

}  // namespace btcheck::cli
