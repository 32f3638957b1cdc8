// A deterministic quality score for a simulated tree, in place of the Code-BT paper's LLM
// evaluator: the paper's five dimensions ("logic and task completion, structure and
// readability, efficiency and performance, error handling and robustness, and scalability and
// maintainability", 100 in all), each 0-20, computed from the simulation, the tree's shape, one
// nominal run against the planner's shortest plan, and the domain's failure outcomes. Every
// sub-score says in words why it is what it is. docs/quality-score.md gives the formula.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/domain/load.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::check {

struct QualityDimension {
  std::string key;   // "logic", "structure", "efficiency", "robustness", "maintainability"
  std::string name;  // the paper's: "logic and task completion", ...
  double score = 0;  // 0 .. 20, rounded to 0.1
  std::string why;
};

struct QualityScore {
  double total = 0;  // the sum, 0 .. 100
  std::vector<QualityDimension> dimensions;
};

// `shortest_plan`: the planner's plan length from the task's nominal initial state (see
// shortest_plan_length), none when it has no plan.
QualityScore quality_score(const tree::TreeDocument& document, const sim::TreeSimulation& simulated,
                           const domain::DomainAndTask& task,
                           std::optional<std::size_t> shortest_plan);

// The planner's shortest plan (fewest steps, by A*) from the nominal initial state: the task's
// known atoms, unknown atoms false, the first atom of each exactly-one group. None when it
// finds no plan within 5,000 states (no time limit: the score must not depend on the
// machine's load), or cannot plan over the domain. Callers that
// score many trees of one task compute it once.
std::optional<std::size_t> shortest_plan_length(const domain::DomainAndTask& task);

// That nominal initial state: the atoms true in it.
std::vector<domain::GroundAtom> nominal_initial_state(const domain::Task& task);

nlohmann::ordered_json quality_json(const QualityScore& score);

}  // namespace btcheck::check
