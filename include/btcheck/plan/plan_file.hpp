// Plan files: the IPC's form, one step a line, `(pick cube a)`, with `;` comments and, as
// temporal planners write them, an optional `0:` / `0.000:` prefix and `[1]` duration; and FF's
// output, `step    0: PICK CUBE A` then `        1: ...`, whose other lines (FF's banner and
// times) are skipped. Names are kept as written; the validator matches them case-insensitively.
#pragma once

#include <string>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/plan/planner.hpp"

namespace btcheck::plan {

struct WrittenStep {
  std::string action;
  std::vector<std::string> args;
  SourceLocation where;  // the step's first character
  std::vector<SourceLocation> arg_where;
  std::string text() const;  // "(pick cube a)" as written
};

inline constexpr std::size_t kMaxPlanSteps = 1000000;

// InputError (file:line:col) on text that is no plan.
std::vector<WrittenStep> read_plan(const std::string& text, const std::string& file_name);

// The IPC form of a solved plan: one step a line, then `; cost N`.
std::string format_plan_ipc(const PlanResult& result);

}  // namespace btcheck::plan
