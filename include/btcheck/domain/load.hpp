// Loading domains and tasks from files: each file is read once through the capped reader
// (btcheck/diagnostics/files.hpp), its format taken from the extension or sniffed from the text
// (`{` JSON, `(` PDDL), and handed to that format's reader. References between files are
// followed here: an annotation's `annotates` (a BeSimulator task), an overlay's `bddl` (a
// BEHAVIOR-1K activity). Every function throws InputError (file:line:col) on unusable input.
#pragma once

#include <string>

#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

// How a domain file is read. `annotates`: for an annotation of a BeSimulator task
// (docs/besim-import.md), the task file to apply it to instead of the one its `annotates`
// key names, e.g. another variant (good / badlogic / unreachable) of the same task; a path
// as given on the command line (`--annotates`). Refused for a file that is no annotation.
struct DomainOptions {
  std::string annotates;
  // Every task has one initial state, as its source writes it (the Code-BT paper's condition):
  // a BEHAVIOR-1K activity's own `:init`, without the uncertainty a task overlay adds; any
  // other task's nominal state (unknown atoms false, the first atom of each exactly-one group
  // true). load_domain_and_task() applies it.
  bool single_initial_state = false;
};

// A JSON domain file's text: the project's format, a BeSimulator task, or an annotation file
// (whose `annotates` task is read from disk, relative to `file_name`'s directory).
Domain parse_domain_json(const std::string& text, const std::string& file_name,
                         const DomainOptions& options = {});

// One format each.
Domain load_domain_json(const std::string& path, const DomainOptions& options = {});
Task load_task_json(const std::string& path, const Domain& domain);
Domain load_domain_pddl(const std::string& path);
Task load_task_pddl(const std::string& path, const Domain& domain);
Domain load_besim_task(const std::string& path);
BddlTask load_bddl_task(const std::string& path, const Domain& base,
                        const BddlOptions& options = {});
// A JSON task naming a BDDL activity, with the activity read and the overlay applied.
BddlTask load_bddl_overlay(const std::string& path, const Domain& base,
                           const BddlOptions& options = {});

// The format from the file's extension (.json or .pddl) or, failing that, its content.
Domain load_domain(const std::string& path, const DomainOptions& options = {});
Task load_task(const std::string& path, const Domain& domain);

// A domain together with one task of it. Loading them together matters for tasks that extend
// their domain: a BEHAVIOR-1K activity (.bddl, or a JSON overlay naming one) declares its
// objects' types (WordNet synsets) itself, and they are added to the domain. Commands that take
// `--domain` and `--task` load through this.
DomainAndTask load_domain_and_task(const std::string& domain_path, const std::string& task_path,
                                   const DomainOptions& options = {});
// The same for a domain loaded already (`options` as it was loaded with): a caller that keeps one
// domain for many tasks (the Python package's Domain) reads it once.
DomainAndTask load_task_of(Domain domain, const std::string& task_path,
                           const DomainOptions& options = {});

}  // namespace btcheck::domain
