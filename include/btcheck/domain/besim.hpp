// BeSimulator task import (docs/besim-import.md). A BeSimulator task description (BeSimulator,
// "A Large Language Model Powered Text-based Behavior Simulator", 2024) names a task's
// condition and action nodes and describes them in prose:
//   {"id": 1, "name": "CleanPool", "bt_task": "...", "bt_xml_path": "...",
//    "action_node": {"move_to_brush": {"description": "...", "precondition": null}, ...},
//    "condition_node": {"IsNearBrush?": "Check if ...", ...}}
// It reads as a Domain of names and descriptions whose conditions and actions are marked
// `annotated = false`: enough for `btcheck api`, the linters and `btcheck convert`, refused by
// the simulator. An annotation file, a JSON domain with `"annotates": "<task.json>"`, gives the
// names formulas and effects; `load_domain` reads it as the merged, simulatable domain (with
// DomainOptions::annotates, merged with another variant of the task). Keys the format does
// not have and annotations the task does not use are Domain::notices, not errors.
#pragma once

#include <cstddef>
#include <string>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

// Read and validated; InputError (file:line:col, did-you-mean for unknown keys) otherwise.
// `load_domain` and `load_domain_json` (load.hpp) recognise the format by its content as well.
Domain parse_besim_task(const std::string& text, const std::string& file_name);

}  // namespace btcheck::domain
