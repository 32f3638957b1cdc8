// The API library as Code-BT's phase 1 shows it to the LLM: every condition check, action
// execution and query of a domain, as Python function stubs with docstrings or as a markdown
// reference. `btcheck api` prints it; a generation loop pastes it into its prompts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "btcheck/domain/domain.hpp"

namespace btcheck::codebt {

enum class ApiKind { condition, action, query };

// "condition check", "action execution", "query".
std::string_view to_string(ApiKind kind);

// One function of the library. For a PDDL domain (or a JSON one with
// `predicates_are_conditions`) every predicate is a condition too.
struct ApiFunction {
  ApiKind kind = ApiKind::condition;
  std::string name;  // as the domain declares it
  std::string description;
  std::vector<domain::Parameter> params;
  std::string returns;  // queries: the type of the object named; otherwise empty
  SourceLocation where;
};

// The library in a fixed order: conditions, then predicates used as conditions, then actions,
// then queries, each group in declaration order.
std::vector<ApiFunction> api_functions(const domain::Domain& domain);

// `name` as a Python identifier: `-` and other characters a name may hold but an identifier
// may not become `_`, a leading digit gets a `_` before it, and a Python keyword gets a `_`
// after it (`pick-up` -> `pick_up`, `not` -> `not_`). Identifiers are returned unchanged.
std::string python_identifier(std::string_view name);

struct ApiRenderOptions {
  // Only these functions (by domain name), still in library order; empty means all. A name
  // that is not in the library is an InputError at `only_where` with a did-you-mean.
  std::vector<std::string> only;
  SourceLocation only_where;
  // When given, each parameter lists the objects of its type (the task's and the domain's
  // constants, in declaration order).
  const domain::Task* task = nullptr;
};

// The library as Python stubs: `def name(param: str, ...) -> bool:` (queries `-> str`), each
// with a docstring giving its kind, description and parameters, and the body `...`.
std::string render_api_python(const domain::Domain& domain, const ApiRenderOptions& options);

// The library as markdown: one section and table per kind.
std::string render_api_markdown(const domain::Domain& domain, const ApiRenderOptions& options);

}  // namespace btcheck::codebt
