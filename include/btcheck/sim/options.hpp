// The simulator's options, apart from the compiled tree and the engine, so that modules above
// (the verifier's task checks, the facade, the scorer) can carry them without depending on
// the simulator's internals.
#pragma once

#include <cstddef>
#include <cstdint>

namespace btcheck::sim {

struct CompileOptions {
  int tick_period_ms = 100;          // simulated time that passes per tickOnce
  std::size_t max_nodes = 1u << 20;  // after SubTree expansion
  int max_depth = 1024;              // after SubTree expansion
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
};

}  // namespace btcheck::sim
