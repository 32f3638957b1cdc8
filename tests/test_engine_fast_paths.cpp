// The engine's fast paths (docs/simulation.md, "Speed"): immediate leaves ticked inside their
// parent's loop, children of the Sequence family ticked from within it (bounded nesting), and
// the explorer's reused per-depth buffers. Each test states exactly what BehaviorTree.CPP's
// semantics give, so that a fast path that differs from the kinds' own tick() fails here.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btcheck/sim/runner.hpp"
#include "btcheck/sim/simulate.hpp"
#include "sim_pddl_fixture.hpp"

namespace btcheck::sim {
namespace {

using sim_test::FixFixture;

constexpr int kNesting = 40;  // more than the engine's 32 levels of ticks inside parents' loops

// kNesting Sequences, one inside the other, around <ok o0/> <fix o1/>: Sequences are nodes
// 0..39 (pre-order), the condition 40, the action 41.
std::string nested_sequences() {
  std::string open, close;
  for (int i = 0; i < kNesting; ++i) {
    open += "<Sequence>";
    close += "</Sequence>";
  }
  return sim_test::main_tree(open + R"(<ok x="o0"/><fix x="o1"/>)" + close);
}

std::vector<TickRunner::Returned> expected_returns(bool ok) {
  std::vector<TickRunner::Returned> out{{kNesting, ok ? Status::success : Status::failure}};
  if (ok) out.push_back({kNesting + 1, Status::success});
  for (int i = kNesting - 1; i >= 0; --i)
    out.push_back({i, ok ? Status::success : Status::failure});
  return out;
}

bool same(const std::vector<TickRunner::Returned>& a, const std::vector<TickRunner::Returned>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].node != b[i].node || a[i].status != b[i].status) return false;
  return true;
}

TEST(EngineFastPaths, NestedSequencesPastTheInlineLimitTickInOrder) {
  const FixFixture f(sim_test::fix_task(2, 1, "(ok o1)"), nested_sequences());
  ASSERT_EQ(f.tree.nodes.size(), static_cast<std::size_t>(kNesting + 2));
  for (const bool ok : {true, false}) {
    TickRunner runner(f.tree, {ok ? 1 : 0});
    EXPECT_EQ(runner.tick_once(), ok ? Status::success : Status::failure);
    EXPECT_TRUE(same(runner.returned(), expected_returns(ok))) << "ok = " << ok;
    EXPECT_EQ(runner.holds("(ok o1)"), ok);
    // The root's SUCCESS or FAILURE resets every status; a second tick does the same again.
    EXPECT_EQ(runner.tick_once(), ok ? Status::success : Status::failure);
    EXPECT_TRUE(same(runner.returned(), expected_returns(ok))) << "ok = " << ok;
  }
}

TEST(EngineFastPaths, SplitBelowTheInlineLimitResumesAtTheLeaf) {
  const FixFixture f(sim_test::fix_task(2, 1, "(ok o1)"), nested_sequences());
  for (const int threads : {1, 2}) {
    SimulationOptions options;
    options.threads = threads;
    options.parallel_after_forks = 0;
    const SimulationResult r = simulate(f.tree, options);
    EXPECT_EQ(r.verdict, Verdict::bad_logic);
    EXPECT_EQ(r.counts[static_cast<int>(Verdict::good)], 1u);
    EXPECT_EQ(r.counts[static_cast<int>(Verdict::bad_logic)], 1u);
    EXPECT_EQ(r.stats.forks, 1u);
    ASSERT_EQ(r.counterexamples.size(), 1u);
    // The traced run ticks through the kinds' own functions (it wants failure reasons): the
    // same statuses in the same order as the fast path, the condition's with its reason.
    const Counterexample& c = r.counterexamples[0];
    EXPECT_EQ(c.failing_node, kNesting);
    std::vector<TickRunner::Returned> traced;
    for (const TraceEvent& e : c.trace)
      if (e.kind == TraceEvent::Kind::status) traced.push_back({e.node, e.status});
    EXPECT_TRUE(same(traced, expected_returns(false)));
    ASSERT_FALSE(c.trace.empty());
    EXPECT_EQ(c.trace[0].text, "`(ok o0)` is false (`fix` can make it true)");
  }
}

TEST(EngineFastPaths, GuardsExploreEveryBehaviourOrShareThem) {
  constexpr int kGuards = 10;
  const FixFixture f(sim_test::fix_task(kGuards, kGuards, "(ok o0)"),
                     sim_test::main_tree(sim_test::guards(kGuards)));
  SimulationOptions options;
  options.threads = 1;
  options.memoize = false;
  SimulationResult r = simulate(f.tree, options);
  EXPECT_EQ(r.verdict, Verdict::good);
  EXPECT_EQ(r.counts[0], 1u << kGuards);
  EXPECT_EQ(r.stats.forks, (1u << kGuards) - 1);  // every behaviour: one split per atom
  EXPECT_EQ(r.stats.memo_hits, 0u);
  options.memoize = true;
  r = simulate(f.tree, options);
  EXPECT_EQ(r.counts[0], 1u << kGuards);
  // Both branches of a guard meet again: 2 forks per guard but the last, half of them hits.
  EXPECT_EQ(r.stats.forks, 2u * kGuards - 1);
  EXPECT_EQ(r.stats.memo_hits, kGuards - 1u);
  options.memoize = false;
  options.threads = 2;
  options.parallel_after_forks = 0;
  r = simulate(f.tree, options);
  EXPECT_EQ(r.counts[0], 1u << kGuards);
}

}  // namespace
}  // namespace btcheck::sim
