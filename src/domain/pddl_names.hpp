// PDDL's names are case-insensitive (the IPC's own files write `CLEAR` for a predicate declared
// `clear`, `Depot` for a type declared `depot`). The PDDL reader keeps every name as written;
// these passes then resolve each use to its declaration's spelling, so that the model (and
// every message) shows one spelling per name and the rest of btcheck compares exactly. Two
// declarations that differ only in case are duplicates.
//
// They also resolve `either` types, which the grammar leaves as the text "(either t1 t2 ...)":
// a predicate's parameter gets the members' closest common supertype (it only checks
// arguments); an action's parameter or a quantified variable gets that supertype and a
// *type trait* predicate that holds exactly for the members' objects, conjoined with what
// it constrains, so grounding (and planning) only binds objects of the member types.
// Private to src/domain.
#pragma once

#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

// Before validate(domain): names resolved, `either` types resolved; InputError on a duplicate
// by case or an unknown member type of `either`.
void resolve_domain_names(Domain& domain);

// Before validate(task, domain): the task's objects, types and atoms resolved against the
// domain's declarations and the task's objects.
void resolve_task_names(Task& task, const Domain& domain);

}  // namespace btcheck::domain
