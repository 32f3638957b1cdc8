#include "cli/domain_input.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::cli {

void add_domain_options(CLI::App& command, domain::DomainOptions& options) {
  command.add_option("--annotates", options.annotates,
                     "with an annotation file as --domain: the BeSimulator task (des file) to "
                     "apply it to instead of the one it names, e.g. another variant of the task");
  command.add_flag("--single-initial-state", options.single_initial_state,
                   "each task's one initial state as its source writes it (a BEHAVIOR-1K "
                   "activity's :init), without the uncertainty a task adds: the Code-BT paper's "
                   "conditions");
}

void print_domain_warnings(const domain::Domain& domain, std::ostream& out) {
  for (const Diagnostic& notice : domain.notices) {
    if (notice.severity != Severity::warning) continue;
    out << to_string(notice.begin) << ": warning[" << notice.rule_id << "]: " << notice.message
        << "\n";
    if (!notice.help.empty()) out << "  help: " << notice.help << "\n";
  }
}

}  // namespace btcheck::cli
