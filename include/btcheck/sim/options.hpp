// The simulator's options, apart from the compiled tree and the engine, so that modules above
// (the verifier's task checks, the facade, the scorer) can carry them without depending on
// the simulator's internals.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace btcheck::sim {

// Task-level replanning (the TAMP paper's `ReplanTasks`; docs/simulation.md). The simulator
// cannot plan (the planner is a later module), so the layer that can (check::run_check) fills
// this table, keyed by the state a plan is computed from: the world's value bits, one bit per
// atom (AtomId order, 64 to a word). `variant` is the index of the plan's subtrees among the
// children of the tree's `@plan_variants` nodes, or -1 when no plan exists (`reason` says why).
// A `ReplanTasks` ticked in a state the table does not hold fails and records the state in
// `requested`; the planning layer plans for those and simulates again, until nothing is
// requested, so the exploration that counts is one over a fixed table: deterministic,
// memoised, exhaustive.
struct ReplanTable {
  struct Entry {
    int32_t variant = -1;
    std::string reason;
  };
  std::map<std::vector<uint64_t>, Entry> plans;
  int32_t variants = 1;  // children of each `@plan_variants` node (0: the original plan)
  // Written while simulating (by every thread); read between simulations.
  mutable std::mutex mutex;
  mutable std::set<std::vector<uint64_t>> requested;
};

struct CompileOptions {
  int tick_period_ms = 100;          // simulated time that passes per tickOnce
  std::size_t max_nodes = 1u << 20;  // after SubTree expansion
  int max_depth = 1024;              // after SubTree expansion
  // Null: `ReplanTasks` fails, saying that this simulation does not replan.
  std::shared_ptr<const ReplanTable> replan;
};

struct SimulationOptions {
  int max_ticks = 10000;                    // tickOnce calls per run before it counts as stuck
  uint64_t max_states = uint64_t{1} << 32;  // initial states; more is refused up front
  std::size_t memo_bytes = std::size_t{1} << 30;  // memo table budget; past it, no new entries
  std::size_t max_decision_nodes = std::size_t{1} << 25;
  int threads = 0;  // 0: all cores
  // Forks explored on the calling thread before the exploration starts over on `threads`
  // threads (most trees finish long before threads would have started). The result is the same
  // either way; tests set 0 so that small trees take the parallel path too.
  uint64_t parallel_after_forks = 4096;
  // Fork levels the parallel exploration expands itself before handing each subtree to a
  // worker; -1: enough levels for 8 subtrees per thread. Tests set 1 so that the workers
  // explore nearly everything even in small trees.
  int parallel_frontier_depth = -1;
  bool memoize = true;
  bool counterexamples = true;
  // The TAMP paper's executor re-initialises the tree when it observes a change of state: after
  // an exogenous event happened, the tree is halted (BT.CPP's haltTree) before the next tick, so
  // every check runs again from the root. docs/simulation.md.
  bool reinit_on_change = false;
  // `btcheck simulate --perturb` (docs/simulation.md, "Perturbations"): after tickOnce
  // `perturb_after_tick` (1-based) of a run that is still going, atom `perturb_atom` (an AtomId)
  // is flipped, once: an observed change of state, like an event's. -1: none.
  int32_t perturb_atom = -1;
  int32_t perturb_after_tick = 0;
};

}  // namespace btcheck::sim
