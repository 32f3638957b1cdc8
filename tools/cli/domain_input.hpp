// The --domain side shared by the commands that read one: `--annotates` (apply a BeSimulator
// annotation file to another variant of its task) and how the reading's notices are shown.
#pragma once

#include <ostream>
#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "cli/cli.hpp"

namespace btcheck::cli {

// Adds --annotates to `command`, filling `options.annotates`.
void add_domain_options(CLI::App& command, domain::DomainOptions& options);

// Prints the warnings among `domain.notices` as lint prints findings, without source lines
// ("file:line:col: warning[BT034]: message", then its help). Notes are left to `lint`: they
// say that an annotation serves another variant of the task, which a run need not repeat.
void print_domain_warnings(const domain::Domain& domain, std::ostream& out);

}  // namespace btcheck::cli
