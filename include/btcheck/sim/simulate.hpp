// Exhaustive simulation: every initial state (free atoms, one-of groups) and every environment
// choice (failure outcomes, exogenous events), explored lazily — a set of initial states is
// split only when a node reads an atom still unknown in it — with configurations memoised and
// repeated configurations detected as "stuck". Yields a verdict per initial state, counts, a
// counterexample per failing verdict, and node coverage.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/node_kind.hpp"
#include "btcheck/sim/options.hpp"

namespace btcheck::sim {

// Ordered from best to worst: an initial state takes the worst of its environment branches,
// and the tree the worst of its initial states.
enum class Verdict : uint8_t { good = 0, unreachable = 1, stuck = 2, bad_logic = 3 };
std::string_view to_string(Verdict verdict);
constexpr int kVerdictCount = 4;

struct TraceEvent {
  enum class Kind { status, effects, outcome, event, halt };
  Kind kind = Kind::status;
  int tick = 0;  // the tickOnce (1-based) it happened in
  int32_t node = -1;
  Status status = Status::idle;
  std::vector<std::string> added, deleted;  // effects: facts that changed
  std::string text;                         // outcome / event name; failure reason
};

struct InitialAtom {
  std::string atom;  // "(door-open)"
  bool value = false;
};

struct Counterexample {
  Verdict verdict = Verdict::good;
  std::vector<InitialAtom> initial_state;  // the uncertain atoms
  std::vector<std::string> choices;        // the environment's choices, in order
  std::vector<TraceEvent> trace;
  std::string reason;
  int32_t failing_node = -1;  // the leaf whose failure decided the run, if any
  int ticks = 0;
  // A repair hint, filled by the facade (check::run_check), not the simulator: when the failing
  // node is an action whose precondition did not hold, the calls ("open(fridge)") of the
  // planner's shortest sequence of domain actions that makes it hold from the state there.
  std::vector<std::string> repair;
};

struct NodeCoverage {
  int32_t node = -1;
  uint8_t statuses = 0;  // bit (1 << Status) for each status the node returned in some run
  bool ticked() const { return statuses != 0; }
};

struct SimulationStats {
  uint64_t forks = 0;
  uint64_t memo_hits = 0;
  uint64_t memo_entries = 0;
  uint64_t root_ticks = 0;
  uint64_t decision_nodes = 0;
  bool memo_full = false;
  // A parallel exploration's workers: the CPU time of the busiest one and of all, in ns (0 on
  // one thread). Timing, so not deterministic; no report shows it. The benchmarks derive the
  // critical path from it: what 2 free cores would take, whatever else loads the machine.
  uint64_t worker_cpu_ns_max = 0;
  uint64_t worker_cpu_ns_sum = 0;
};

struct SimulationResult {
  Verdict verdict = Verdict::good;
  std::array<uint64_t, kVerdictCount> counts{};  // initial states per verdict
  uint64_t initial_states = 0;
  std::vector<Counterexample> counterexamples;  // one per verdict other than good, worst first
  std::vector<NodeCoverage> coverage;           // per compiled node
  SimulationStats stats;
};

// Throws InputError when a bound is exceeded (initial states over max_states, decision
// diagram over max_decision_nodes): the exploration is refused or stopped, never
// allowed to exhaust memory.
SimulationResult simulate(const CompiledTree& tree, const SimulationOptions& options = {});

// The simulator's pipeline for one tree: compiled against `problem` with the built-in node
// kinds (builtin_node_kinds(), built once per process), then explored. The compiled tree
// points into `problem`, which must outlive it.
struct TreeSimulation {
  CompiledTree compiled;
  SimulationResult result;
};
TreeSimulation simulate_tree(const tree::TreeDocument& document, GroundProblem& problem,
                             const CompileOptions& compile_options = {},
                             const SimulationOptions& options = {});

}  // namespace btcheck::sim
