#include "cli/domain_input.hpp"
#include "btcheck/domain/load.hpp"

#include <fmt/format.h>
#include <string>
#include <vector>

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
  // Entries `btcheck init` wrote and nobody has filled in yet (lint --domain: BT042).
  std::vector<std::string> drafts;
  for (const auto& c : domain.conditions)
    if (c.draft) drafts.push_back(c.name);
  for (const auto& a : domain.actions)
    if (a.draft) drafts.push_back(a.name);
  for (const auto& n : domain.nodes)
    if (n.draft) drafts.push_back(n.name);
  if (drafts.empty()) return;
  constexpr std::size_t kShown = 5;
  const std::size_t n = drafts.size();
  if (n > kShown) {
    drafts.resize(kShown);
    drafts.push_back(fmt::format("and {} more", n - kShown));
  }
  out << fmt::format(
      "{}: note: {} {} that `btcheck init` wrote ({}): what btcheck says "
      "about {} is not yet about the real node{}\n",
      domain.source_file, n, n == 1 ? "entry is a draft" : "entries are drafts",
      fmt::join(drafts, ", "), n == 1 ? "it" : "them", n == 1 ? "" : "s");
}

}  // namespace btcheck::cli
