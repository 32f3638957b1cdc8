// The --task checks: compile the main tree against the task, simulate every initial state, and
// read the node coverage. BT027 (never ticked), BT028 (a condition's result never varies),
// BT029 (an action ticked but its precondition never held), BT030 (not simulated), BT031 (the
// verdict). Nodes of a SubTree used several times are judged over all their instances.
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "verify/lint_context.hpp"

namespace btcheck::verify::detail {
namespace {

using sim::Status;

bool returned(uint8_t statuses, Status s) {
  return (statuses & (1u << static_cast<unsigned>(s))) != 0;
}

using PlaceKey = std::tuple<std::string, int, int>;
PlaceKey key_of(const SourceLocation& where) {
  return {where.file, where.line, where.column};
}

// What all compiled instances of one source node did.
struct Place {
  const sim::NodeInfo* info = nullptr;
  uint8_t statuses = 0;
  bool parent_ticked = false;  // in some instance, or the node is the root
  int action_api = -1;         // index into Domain::actions when the node is an action
};

void report_coverage(TreeLintContext& c, const sim::CompiledTree& compiled,
                     const sim::SimulationResult& result) {
  std::map<PlaceKey, Place> places;
  std::vector<PlaceKey> order;
  for (const sim::NodeCoverage& cov : result.coverage) {
    // The hidden decorator of pre/post-condition attributes shares its node's place.
    if (compiled.nodes[static_cast<std::size_t>(cov.node)].kind->name == "@scripted") continue;
    const sim::NodeInfo& info = compiled.info[static_cast<std::size_t>(cov.node)];
    const PlaceKey key = key_of(info.where);
    auto [it, added] = places.emplace(key, Place{&info});
    if (added) order.push_back(key);
    it->second.statuses |= cov.statuses;
    const int32_t parent = compiled.nodes[static_cast<std::size_t>(cov.node)].parent;
    if (parent < 0 || result.coverage[static_cast<std::size_t>(parent)].ticked())
      it->second.parent_ticked = true;
  }
  const domain::Domain& domain = *c.options().domain;
  for (const PlaceKey& key : order) {
    const Place& p = places.at(key);
    const sim::NodeInfo& info = *p.info;
    if (p.statuses == 0) {
      if (p.parent_ticked)
        c.add(
            rules::never_ticked, info.where,
            fmt::format("{} is never ticked in any initial state of the task", ticked(info.label)),
            "remove the branch, or fix what keeps it from running");
      continue;
    }
    const bool succeeded = returned(p.statuses, Status::success);
    const bool failed = returned(p.statuses, Status::failure);
    if (info.is_condition && succeeded != failed)
      c.add(rules::condition_never_varies, info.where,
            fmt::format("condition {} returned {} in every run: the check is redundant for this "
                        "task",
                        ticked(info.label), succeeded ? "SUCCESS" : "FAILURE"),
            "remove it, or add the uncertainty it guards against to the task");
    if (info.is_action && failed && !succeeded && !returned(p.statuses, Status::running)) {
      // Without failure outcomes an action fails only when its precondition is false.
      const domain::Action* action = domain.find_action(info.type);
      if (action && action->failure_outcomes.empty())
        c.add(rules::precondition_never_held, info.where,
              fmt::format("action {} was ticked, but its precondition never held: it failed "
                          "every time",
                          ticked(info.label)),
              "establish the precondition before it (a condition or an action)");
    }
  }
}

}  // namespace

void check_with_task(TreeLintContext& c) {
  const VerifyOptions& options = c.options();
  if (!options.task || !options.domain) return;
  const tree::TreeDocument& doc = c.document();
  const SourceLocation where = doc.where;
  if (c.error_count() > 0) {
    c.add(rules::not_simulated, Severity::note, where, "not simulated: the tree has errors",
          "fix the errors; the task checks run on a tree without errors");
    return;
  }
  try {
    sim::GroundProblem problem(*options.domain, *options.task);
    const sim::TreeSimulation simulated = sim::simulate_tree(doc, problem, {}, options.simulation);
    const sim::SimulationResult& result = simulated.result;
    report_coverage(c, simulated.compiled, result);
    std::string message =
        fmt::format("simulation verdict: {} ({} initial state{}", to_string(result.verdict),
                    result.initial_states, result.initial_states == 1 ? "" : "s");
    for (int v = 1; v < sim::kVerdictCount; ++v)
      if (result.counts[static_cast<std::size_t>(v)] > 0)
        message += fmt::format(", {} {}", result.counts[static_cast<std::size_t>(v)],
                               to_string(static_cast<sim::Verdict>(v)));
    message += ")";
    std::string help;
    if (!result.counterexamples.empty())
      help = "counterexample: " + result.counterexamples.front().reason +
             "; run `btcheck simulate` for its trace";
    c.add(rules::simulation_verdict,
          result.verdict == sim::Verdict::good ? Severity::note : Severity::warning, where, message,
          help);
  } catch (const InputError& error) {
    c.add(rules::not_simulated, error.where().known() ? error.where() : where,
          "not simulated: " + error.message(), error.help());
  }
}

}  // namespace btcheck::verify::detail
