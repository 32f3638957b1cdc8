// The Code-BT options a caller names — the CLI's --allow-and-or, --main and --selection, the
// Python package's keywords of the same names — made into the linter's options, in one place.
#pragma once

#include <string>

#include "btcheck/codebt/lint.hpp"
#include "btcheck/domain/domain.hpp"

namespace btcheck::codebt {

// `selection`: the path of phase 1's answer (read here, against `domain`; an InputError when it
// is unusable), or "" for none.
CodeLintOptions code_lint_options(bool allow_and_or, const std::string& main_function,
                                  const std::string& selection, const domain::Domain& domain);

}  // namespace btcheck::codebt
