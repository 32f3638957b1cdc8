// BEHAVIOR-1K activity definitions (BDDL) as tasks, and JSON overlays that add uncertainty to
// them. docs/bddl-import.md gives the mapping, the decisions and the load report over the 1016
// activities of BEHAVIOR-1K.
//
// A BDDL activity declares its objects' types (WordNet synsets such as `ashtray.n.01`) itself,
// so reading one extends the domain it is read against: the result is the base domain plus the
// activity's types, and the task over that domain.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

struct BddlOptions {
  // Predicates the base domain lacks are declared from their first use (parameters of type
  // `object`, arity from that use) instead of being errors.
  bool declare_missing_predicates = false;
};

// A BDDL activity read against a base domain. Files and overlays: load.hpp, json.hpp.
struct BddlTask : DomainAndTask {
  std::string bddl_domain;  // `(:domain omnigibson)`: recorded, not checked against the base
  SourceLocation bddl_domain_where;
};

// Reads `(define (problem NAME) (:domain D) (:objects ..) (:init ..) (:goal ..))`. The domain
// of the result is `base` plus a type (parent `object`) for every synset of `:objects` that
// `base` lacks, and the type `room` if `base` lacks it; rooms named in `(inroom x kitchen)`
// that are not declared objects become task objects of type `room`. Throws InputError at
// file:line:col on anything unusable.
BddlTask parse_bddl_task(std::string_view text, const std::string& file_name, const Domain& base,
                         const BddlOptions& options = {});
}  // namespace btcheck::domain
