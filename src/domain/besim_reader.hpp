// The BeSimulator reader's entry points for the JSON domain reader, which parses a file once
// and hands a BeSimulator task (recognised by its keys) or an annotation file's `annotates`
// over to it.
#pragma once

#include <string>
#include <string_view>

#include "btcheck/domain/domain.hpp"
#include "json/located_json.hpp"

namespace btcheck::domain {

// A top-level object with `bt_task`, `action_node` or `condition_node` and without the JSON
// domain format's required `domain` key (a domain file with a misspelt key stays a domain
// file, and gets a did-you-mean).
bool is_besim_task(const json::Json& root);

// The task as a Domain (not yet validated) whose conditions and actions are not annotated.
Domain read_besim_task(const json::Walker& walker);

// Merges the annotation `annotation` (read from a JSON domain file) into the BeSimulator task
// that its `annotates` value names (relative to the annotation file's directory), reported
// at `annotates_at`, or into `chosen` when it is not empty (--annotates: another variant of
// the task, a path as given). A name the annotation files under the wrong kind is an error; a
// name the task does not list is a BT035 note in `Domain::notices`. The result has the task's
// conditions and actions in the task's order, annotated where the annotation says so.
Domain apply_besim_annotation(Domain annotation, const std::string& annotates,
                              const SourceLocation& annotates_at, const std::string& chosen);

// The error for --annotates with a domain file that is no annotation; `why` says what it is.
InputError not_an_annotation(const std::string& path, std::string_view why);

// The whole file, refusing directories and files over the located-JSON size cap (defined in
// json_reader.cpp).
std::string read_domain_file(const std::string& path);

}  // namespace btcheck::domain
