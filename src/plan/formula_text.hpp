// A formula in PDDL syntax, for messages: the validator's repair advice and the generator's
// comments and errors.
#pragma once

#include <map>
#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/sim/problem.hpp"

namespace btcheck::plan {

// `f` in PDDL syntax with the variables of `binding` replaced by their objects; other
// variables are written `?name`.
std::string formula_text(const domain::Formula& f, const sim::GroundProblem::Binding& binding,
                         const sim::GroundProblem& problem);

// `f` with its free variables named in `values` replaced by those constants (quantified
// variables shadow them).
domain::Formula substitute(domain::Formula f, const std::map<std::string, std::string>& values);

}  // namespace btcheck::plan
