// Renderers for simulation results: a short text for a person at a terminal, and one JSON
// object for machines. Both are deterministic: the same result gives the same bytes.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "btcheck/sim/simulate.hpp"

namespace btcheck::report {

struct SimulationReportOptions {
  bool trace = false;     // text: print every tick of each counterexample
  bool coverage = true;   // include node coverage
  bool stats = false;     // exploration statistics (depend on --threads; off by default)
  std::string tree_file;  // as given on the command line
};

std::string render_simulation_text(const sim::CompiledTree& tree,
                                   const sim::SimulationResult& result,
                                   const SimulationReportOptions& options);

// A compact block for an LLM's next prompt: the verdict, then one numbered item per
// counterexample (its line when the failing node has one, the reason, the initial state and
// the environment's choices), the nodes never ticked, and `answer_format` restated last.
std::string render_simulation_feedback(const sim::CompiledTree& tree,
                                       const sim::SimulationResult& result,
                                       const SimulationReportOptions& options,
                                       const std::string& answer_format);

nlohmann::ordered_json simulation_json(const sim::CompiledTree& tree,
                                       const sim::SimulationResult& result,
                                       const SimulationReportOptions& options);

}  // namespace btcheck::report
