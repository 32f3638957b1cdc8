// Property: lazy exploration (split a set of initial states only when a node reads an atom
// still unknown in it, memoise configurations, explore in parallel) gives exactly the counts
// of brute force, which simulates every initial state on its own as a task with no
// uncertainty. Random domains and trees exercise failure outcomes, events, durations,
// conditional effects and every common control.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/simulate.hpp"

namespace btcheck {
namespace {

using domain::Formula;
using domain::Term;

struct RandomCase {
  domain::Domain domain;
  domain::Task task;
  tree::TreeDocument document;
  std::string description;
};

class Generator {
 public:
  explicit Generator(uint32_t seed) : rng_(seed) {}

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool coin(int percent) { return pick(100) < percent; }

  Formula literal(int atoms) {
    Formula atom;
    atom.kind = Formula::Kind::atom;
    atom.predicate = "p" + std::to_string(pick(atoms));
    if (!coin(35)) return atom;
    Formula negation;
    negation.kind = Formula::Kind::negation;
    negation.children.push_back(atom);
    return negation;
  }

  Formula conjunction(int atoms, int max_literals) {
    Formula f;
    f.kind = Formula::Kind::conjunction;
    const int n = pick(max_literals + 1);
    for (int i = 0; i < n; ++i)
      f.children.push_back(literal(atoms));
    return f;
  }

  domain::Effect effect(int atoms) {
    domain::Effect e;
    const int n = 1 + pick(2);
    for (int i = 0; i < n; ++i) {
      domain::AtomTemplate t;
      t.predicate = "p" + std::to_string(pick(atoms));
      (coin(60) ? e.add : e.del).push_back(t);
    }
    if (coin(20)) e.condition = conjunction(atoms, 1);
    return e;
  }

  tree::Node leaf(const RandomCase& c) {
    tree::Node n;
    const int k = pick(10);
    if (k < 4) {
      n.type = c.domain.actions[pick(static_cast<int>(c.domain.actions.size()))].name;
    } else if (k < 8) {
      n.type = c.domain.predicates[pick(static_cast<int>(c.domain.predicates.size()))].name;
    } else {
      n.type = k == 8 ? "AlwaysSuccess" : "AlwaysFailure";
    }
    return n;
  }

  tree::Node node(const RandomCase& c, int depth) {
    if (depth >= 3 || coin(30)) return leaf(c);
    static const char* controls[] = {"Sequence",         "Fallback",           "ReactiveSequence",
                                     "ReactiveFallback", "SequenceWithMemory", "Parallel",
                                     "IfThenElse",       "WhileDoElse"};
    static const char* decorators[] = {"Inverter",     "ForceSuccess",
                                       "ForceFailure", "RetryUntilSuccessful",
                                       "Repeat",       "KeepRunningUntilFailure",
                                       "RunOnce"};
    tree::Node n;
    if (coin(70)) {
      n.type = controls[pick(8)];
      int children = 1 + pick(3);
      if (n.type == "IfThenElse" || n.type == "WhileDoElse") children = 2 + pick(2);
      for (int i = 0; i < children; ++i)
        n.children.push_back(node(c, depth + 1));
      if (n.type == "Parallel" && coin(50))
        n.ports.push_back({"success_count", std::to_string(1 + pick(children)), {}});
    } else {
      n.type = decorators[pick(7)];
      if (n.type == "RetryUntilSuccessful")
        n.ports.push_back({"num_attempts", coin(30) ? "-1" : "2", {}});
      if (n.type == "Repeat") n.ports.push_back({"num_cycles", coin(20) ? "-1" : "2", {}});
      n.children.push_back(node(c, depth + 1));
    }
    return n;
  }

  RandomCase make() {
    RandomCase c;
    const int atoms = 5;
    for (int i = 0; i < atoms; ++i) {
      domain::Predicate predicate;
      predicate.name = "p" + std::to_string(i);
      c.domain.predicates.push_back(predicate);
    }
    c.domain.predicates_are_conditions = true;
    for (int i = 0; i < 4; ++i) {
      domain::Action a;
      a.name = "a" + std::to_string(i);
      a.precondition = conjunction(atoms, 2);
      a.effects.push_back(effect(atoms));
      if (coin(30)) a.duration_ticks = 1 + pick(2);
      if (coin(25)) a.failure_outcomes.push_back({"slip", "", {effect(atoms)}, {}});
      c.domain.actions.push_back(a);
    }
    if (coin(30)) {
      domain::ExogenousEvent e;
      e.name = "e";
      e.guard = conjunction(atoms, 1);
      e.effects.push_back(effect(atoms));
      e.max_occurrences = 1 + pick(2);
      c.domain.events.push_back(e);
    }
    std::vector<int> order{0, 1, 2, 3, 4};
    std::shuffle(order.begin(), order.end(), rng_);
    auto atom = [](int i) { return domain::GroundAtom{"p" + std::to_string(i), {}, {}}; };
    // Two free atoms, then a third free atom or a one-of group of two or three atoms; the
    // remaining atoms are fixed, true or false.
    c.task.unknown = {atom(order[0]), atom(order[1])};
    int fixed_from = 3;
    const int shape = pick(3);
    if (shape == 0) {
      c.task.unknown.push_back(atom(order[2]));
    } else if (shape == 1) {
      c.task.one_of.push_back({atom(order[2]), atom(order[3])});
      fixed_from = 4;
    } else {
      c.task.one_of.push_back({atom(order[2]), atom(order[3]), atom(order[4])});
      fixed_from = 5;
    }
    for (int i = fixed_from; i < atoms; ++i)
      if (coin(50)) c.task.init.push_back(atom(order[i]));
    c.task.goal = conjunction(atoms, 2);
    c.document.trees.push_back({"Main", node(c, 0), {}});
    c.document.main_tree = "Main";
    return c;
  }

 private:
  std::mt19937 rng_;
};

std::array<uint64_t, sim::kVerdictCount> lazy_counts(const RandomCase& c, int threads, bool memo) {
  sim::GroundProblem problem(c.domain, c.task);
  const auto registry = sim::NodeKindRegistry::builtin();
  const sim::CompiledTree tree = sim::compile_tree(c.document, problem, registry);
  sim::SimulationOptions options;
  options.max_ticks = 60;
  options.threads = threads;
  // More than one thread: the parallel path from the start, the workers exploring all but the
  // first fork.
  options.parallel_after_forks = 0;
  options.parallel_frontier_depth = 1;
  options.memoize = memo;
  options.counterexamples = false;
  return sim::simulate(tree, options).counts;
}

// Every initial state simulated as its own task.
std::array<uint64_t, sim::kVerdictCount> brute_force_counts(const RandomCase& c) {
  std::vector<std::vector<std::vector<domain::GroundAtom>>> choices;  // per variable: values
  for (const auto& a : c.task.unknown)
    choices.push_back({{}, {a}});
  for (const auto& g : c.task.one_of) {
    std::vector<std::vector<domain::GroundAtom>> values;
    for (const auto& a : g)
      values.push_back({a});
    choices.push_back(values);
  }
  std::array<uint64_t, sim::kVerdictCount> counts{};
  std::vector<std::size_t> cursor(choices.size(), 0);
  for (;;) {
    domain::Task concrete = c.task;
    concrete.unknown.clear();
    concrete.one_of.clear();
    for (std::size_t v = 0; v < choices.size(); ++v)
      for (const auto& a : choices[v][cursor[v]])
        concrete.init.push_back(a);
    RandomCase one{c.domain, concrete, c.document, ""};
    const auto single = lazy_counts(one, 1, false);
    for (int v = 0; v < sim::kVerdictCount; ++v)
      counts[v] += single[v];
    std::size_t i = 0;
    for (; i < cursor.size(); ++i) {
      if (++cursor[i] < choices[i].size()) break;
      cursor[i] = 0;
    }
    if (i == cursor.size()) break;
  }
  return counts;
}

RC_GTEST_PROP(ExploreProperty, LazyExplorationEqualsBruteForce, (uint32_t seed)) {
  Generator generator(seed);
  const RandomCase c = generator.make();
  const auto expected = brute_force_counts(c);
  RC_ASSERT(lazy_counts(c, 1, true) == expected);
  RC_ASSERT(lazy_counts(c, 1, false) == expected);
  RC_ASSERT(lazy_counts(c, 2, true) == expected);
  RC_ASSERT(lazy_counts(c, 8, false) == expected);
}

// Found by the property (seed 4049): event `e` (guard true) deletes p0 `when (p2)`, with p2
// still unknown when the environment chose it. The event was applied as if its condition were
// false, so two initial states (p0 and p2 true) counted good; after the event, action a1's
// precondition (p0) fails on Repeat's second cycle and the tree fails. The explorer now
// splits on an enabled event's unknown `when` conditions first, as it does for an action's.
TEST(ExploreProperty, EventWithUnknownWhenConditionSplitsFirst) {
  Generator generator(4049);
  const RandomCase c = generator.make();
  const std::array<uint64_t, sim::kVerdictCount> expected{6, 0, 0, 6};
  EXPECT_EQ(brute_force_counts(c), expected);
  EXPECT_EQ(lazy_counts(c, 1, true), expected);
  EXPECT_EQ(lazy_counts(c, 1, false), expected);
  EXPECT_EQ(lazy_counts(c, 2, true), expected);
}

}  // namespace
}  // namespace btcheck
