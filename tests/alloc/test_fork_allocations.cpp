// Forks allocate nothing (issue 14, item 8): heap allocations counted by this binary's own
// global operator new (so it is a test binary of its own, not part of btcheck_tests) while
// sim::simulate() explores guard trees without memoisation. The count grows with the depth of
// the exploration (a configuration buffer per fork level, the path table's growth), never with
// the number of forks: 2^8 - 1 and 2^14 - 1 forks cost nearly the same.
#include <gtest/gtest.h>

#include <cstdint>

#include "../sim_pddl_fixture.hpp"
#include "btcheck/sim/simulate.hpp"
#include "counting_new.hpp"

namespace btcheck::sim {
namespace {

struct Counted {
  uint64_t forks = 0;
  uint64_t allocations = 0;
};

// One un-memoised exploration of `guards` guards over as many unknown atoms, on this thread.
Counted explore_guards(int guards) {
  const sim_test::FixFixture f(sim_test::fix_task(guards, guards, "(ok o0)"),
                               sim_test::main_tree(sim_test::guards(guards)));
  SimulationOptions options;
  options.threads = 1;
  options.memoize = false;
  const uint64_t before = counting_new::allocations.load();
  const SimulationResult r = simulate(f.tree, options);
  Counted out{r.stats.forks, counting_new::allocations.load() - before};
  EXPECT_EQ(r.counts[0], uint64_t{1} << guards);
  return out;
}

TEST(ForkAllocations, GrowWithDepthNotWithForks) {
  const Counted small = explore_guards(8);
  const Counted big = explore_guards(14);
  EXPECT_EQ(small.forks, (1u << 8) - 1);
  EXPECT_EQ(big.forks, (1u << 14) - 1);
  // 16,128 more forks, 6 more levels: at most a few allocations per extra level (its
  // configuration buffer, a block of the level deque, the path table doubling).
  EXPECT_LE(big.allocations, small.allocations + 3 * 6) << small.allocations;
  // Before: 4 per fork (a copy of the configuration per branch, a path-map node, a vector
  // for the split's children), i.e. 65,532 for the 14-guard tree.
  EXPECT_LT(big.allocations, 200u);
}

}  // namespace
}  // namespace btcheck::sim
