// The exploration's strategies and limits: a run deeper than the caller's stack moves to a
// big-stack thread, a large exploration moves from the sequential attempt to threads, and
// every way gives the same result.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::sim {
namespace {

const std::string kDeep = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/sim/deep/";

// Many behaviours: `n` unknown atoms, each read by a guard whose action sets another atom, so
// no two branches meet again and nothing can be memoised away.
struct Wide {
  explicit Wide(int n) {
    std::string predicates, init, tree;
    for (int i = 0; i < n; ++i) {
      predicates += "(c" + std::to_string(i) + ") (d" + std::to_string(i) + ") ";
      init += "(unknown (c" + std::to_string(i) + ")) ";
      tree += "<Fallback><c" + std::to_string(i) + "/><set" + std::to_string(i) + "/></Fallback>";
    }
    std::string actions;
    for (int i = 0; i < n; ++i)
      actions += "(:action set" + std::to_string(i) + " :parameters () :effect (d" +
                 std::to_string(i) + "))";
    domain = domain::parse_domain_pddl(
        "(define (domain wide) (:predicates " + predicates + ") " + actions + ")", "wide.pddl");
    task = domain::parse_task_pddl(
        "(define (problem p) (:domain wide) (:init " + init + ") (:goal (and)))", "p.pddl", domain);
    document =
        tree::parse_tree_string("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Sequence>" +
                                    tree + "</Sequence></BehaviorTree></root>",
                                "wide.xml");
  }
  domain::Domain domain;
  domain::Task task;
  tree::TreeDocument document;
};

SimulationResult run(const domain::Domain& d, const domain::Task& t, const tree::TreeDocument& doc,
                     int threads, bool memoize) {
  GroundProblem problem(d, t);
  const NodeKindRegistry registry = NodeKindRegistry::builtin();
  const CompiledTree tree = compile_tree(doc, problem, registry);
  SimulationOptions options;
  options.threads = threads;
  options.memoize = memoize;
  return simulate(tree, options);
}

TEST(ExploreLimits, AChainOfChoicesDeeperThanTheCallersStackMovesToABigStack) {
  const domain::Domain d = domain::load_domain(kDeep + "domain.json");
  const domain::Task t = domain::load_task(kDeep + "task.json", d);
  const tree::TreeDocument doc = tree::load_tree_file(kDeep + "repeat_3000.xml");
  for (int threads : {1, 2}) {
    const SimulationResult r = run(d, t, doc, threads, true);
    // The environment can make every one of the 3,000 tries slip: the root succeeds (each
    // failure is forced to success) and the goal does not hold.
    EXPECT_EQ(r.verdict, Verdict::unreachable) << threads;
    ASSERT_EQ(r.counterexamples.size(), 1u);
    EXPECT_EQ(r.counterexamples[0].choices.size(), 3000u);
    EXPECT_EQ(r.counterexamples[0].choices.front(), "tick 1: `try()` fails with outcome `slip`");
  }
}

TEST(ExploreLimits, PastTheSequentialBudgetThreadsGiveTheSameResult) {
  const Wide wide(13);  // 2^13 behaviours, more forks than the sequential attempt may take
  const SimulationResult one = run(wide.domain, wide.task, wide.document, 1, false);
  const SimulationResult two = run(wide.domain, wide.task, wide.document, 2, false);
  EXPECT_EQ(one.initial_states, 8192u);
  EXPECT_EQ(one.counts[static_cast<int>(Verdict::good)], 8192u);
  EXPECT_EQ(one.stats.forks, 8191u);  // one split per inner node of the binary tree
  EXPECT_EQ(two.counts, one.counts);
  EXPECT_EQ(two.stats.forks, 8191u);  // the same work, split between the threads at the top
  ASSERT_EQ(one.coverage.size(), two.coverage.size());
  for (std::size_t i = 0; i < one.coverage.size(); ++i)
    EXPECT_EQ(one.coverage[i].statuses, two.coverage[i].statuses) << i;
}

TEST(ExploreLimits, MoreInitialStatesThanTheBoundAreRefusedUpFront) {
  const Wide wide(20);
  GroundProblem problem(wide.domain, wide.task);
  const NodeKindRegistry registry = NodeKindRegistry::builtin();
  const CompiledTree tree = compile_tree(wide.document, problem, registry);
  SimulationOptions options;
  options.max_states = 1000;
  try {
    simulate(tree, options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(),
              "the task has 1048576 initial states (20 uncertain facts), more than --max-states "
              "1000");
  }
}

TEST(ExploreLimits, WithoutMemoryForTheMemoTheResultIsTheSame) {
  const Wide wide(8);
  GroundProblem problem(wide.domain, wide.task);
  const NodeKindRegistry registry = NodeKindRegistry::builtin();
  const CompiledTree tree = compile_tree(wide.document, problem, registry);
  SimulationOptions roomy, none;
  none.memo_bytes = 0;
  const SimulationResult a = simulate(tree, roomy);
  const SimulationResult b = simulate(tree, none);
  EXPECT_EQ(a.counts, b.counts);
  EXPECT_TRUE(b.stats.memo_full);
  EXPECT_EQ(b.stats.memo_entries, 0u);
}

}  // namespace
}  // namespace btcheck::sim
