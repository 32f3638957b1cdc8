#include "btcheck/codebt/code_options.hpp"

namespace btcheck::codebt {

CodeLintOptions code_lint_options(bool allow_and_or, const std::string& main_function,
                                  const std::string& selection, const domain::Domain& domain) {
  CodeLintOptions options;
  options.program.allow_and_or = allow_and_or;
  options.program.main_function = main_function;
  if (!selection.empty()) options.selection = read_selection_answer(selection, domain);
  return options;
}

}  // namespace btcheck::codebt
