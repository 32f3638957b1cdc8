// The project's JSON task formats from text (docs/domain-format.md): plain tasks, and overlays
// that take a BEHAVIOR-1K activity and add uncertainty to it (docs/bddl-import.md). JSON domain
// files, which may name other files (an annotation's `annotates`), are read by load.hpp.
#pragma once

#include <optional>
#include <string>

#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

// Read and validated against `domain`; InputError (file:line:col) otherwise.
Task parse_task_json(const std::string& text, const std::string& file_name, const Domain& domain);

// A JSON task file that names a BDDL activity (`"bddl": "path/problem0.bddl"`, relative to the
// overlay) and adds to it: `task`, `description`, `unknown`, `one_of`, `goal` (replaces the
// activity's goal; PDDL formula syntax as in the JSON task format) and `blackboard`. Atoms it
// makes unknown or one-of leave the activity's `:init`.
struct BddlOverlay {
  Task task;  // name, description, unknown, one_of, goal (if given), blackboard
  bool has_goal = false;
  std::string bddl_path;  // as resolved against the overlay's directory
  SourceLocation bddl_where;
};

// Reads `text` as a JSON task; returns nothing when it is a plain task (no `bddl` key), and
// the overlay otherwise.
std::optional<BddlOverlay> parse_bddl_overlay_json(const std::string& text,
                                                   const std::string& file_name);

// The overlay applied to its activity (read against the domain to extend), validated.
BddlTask apply_bddl_overlay(const BddlOverlay& overlay, BddlTask activity);

}  // namespace btcheck::domain
