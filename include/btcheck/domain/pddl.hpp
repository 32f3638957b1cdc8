// The PDDL reader: a domain and a problem from text (STRIPS, :typing, :negative-preconditions,
// :equality, :conditional-effects, quantifiers, constants, the counting extension, and the
// conformant-planning :init forms `(unknown atom)` and `(oneof atom ...)`). Files: load.hpp.
#pragma once

#include <string>

#include "btcheck/domain/domain.hpp"

namespace btcheck::domain {

// Read and validated; InputError (file:line:col) on anything unusable.
Domain parse_domain_pddl(const std::string& text, const std::string& file_name);
Task parse_task_pddl(const std::string& text, const std::string& file_name, const Domain& domain);

}  // namespace btcheck::domain
