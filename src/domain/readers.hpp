// The readers' entry points that the loader (load.cpp) composes. Each reader turns text (or a
// parsed JSON document) into the model and never calls another reader or opens a file; the
// loader follows references between files. Private to src/domain.
#pragma once

#include <optional>
#include <string>

#include "btcheck/domain/domain.hpp"
#include "json/located_json.hpp"

namespace btcheck::domain {

// A top-level object with `bt_task`, `action_node` or `condition_node` and without the JSON
// domain format's required `domain` key (a domain file with a misspelt key stays a domain
// file, and gets a did-you-mean).
bool is_besim_task(const json::Json& root);

// The BeSimulator task as a Domain (not yet validated) whose conditions and actions are not
// annotated.
Domain read_besim_task(const json::Walker& walker);

// A JSON domain file in the project's format. `annotates` is set when the file is an
// annotation of a BeSimulator task (docs/besim-import.md); then the domain is not validated
// yet, since it is only complete once merged with its task.
struct JsonDomainFile {
  Domain domain;
  std::optional<std::string> annotates;
  SourceLocation annotates_at;
};
JsonDomainFile read_json_domain(const json::Walker& walker);

// The annotation merged into `task` (the BeSimulator task read from `task_path`), validated.
// A name the annotation files under the wrong kind, or twice, is an error; a name the task does
// not list is a BT035 note in `Domain::notices` (one annotation serves every variant of a task).
// The result has the task's conditions and actions in the task's order, annotated where the
// annotation says so.
Domain merge_besim_annotation(Domain annotation, Domain task, const std::string& task_path);

}  // namespace btcheck::domain
