// Planner benchmarks on generated STRIPS instances in the IPC's style (tests/plan_instances.hpp):
// gripper with n balls, blocksworld with n blocks (random towers to random towers, seed 1),
// logistics with c cities of 3 locations, a truck each, c/2 + 1 airplanes and p packages.
// Each run plans once with a 10 s limit, as docs/planning.md reports it; the counters are:
//   solved      1 when a plan was found within the limits
//   length      the plan's number of steps
//   expanded    states expanded by the search
//   evaluated   states whose heuristic was computed
//   states/s    expanded states per second of the thread's CPU time (parsing and grounding
//               included); evals/s the same for heuristic evaluations
//   ground      ground actions after relaxed reachability pruning
// The "Time" column includes parsing and grounding. `fast` is the default search (enforced
// hill-climbing, then greedy best-first, both with h_FF), `optimal` A* with LM-cut, and
// `optimal_hmax` A* with h_max.
//
//   build/dev/btcheck_bench --benchmark_filter=Plan
#include <benchmark/benchmark.h>

#include <string>

#include "../tests/plan_instances.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/plan/planner.hpp"

namespace {

using namespace btcheck;

void plan_once(benchmark::State& state, const std::string& domain_file, const std::string& problem,
               plan::SearchKind search,
               plan::OptimalHeuristic heuristic = plan::OptimalHeuristic::lmcut) {
  const domain::Domain d =
      domain::parse_domain_pddl(testing::ipc_fixture(domain_file), domain_file);
  const domain::Task t = domain::parse_task_pddl(problem, "generated.pddl", d);
  plan::PlanOptions options;
  options.search = search;
  options.optimal_heuristic = heuristic;
  options.max_seconds = 10;
  options.max_states = 20000000;
  plan::PlanResult result;
  for (auto _ : state) {
    result = plan::find_plan(d, t, options);
    benchmark::DoNotOptimize(result.cost);
  }
  const auto& s = result.statistics;
  state.counters["solved"] = result.status == plan::PlanStatus::solved ? 1 : 0;
  state.counters["length"] = result.cost;
  state.counters["expanded"] = static_cast<double>(s.expanded);
  state.counters["evaluated"] = static_cast<double>(s.evaluated);
  // Per second of the benchmark thread's CPU time (the machine may be shared), whole run.
  state.counters["states/s"] =
      benchmark::Counter(static_cast<double>(s.expanded), benchmark::Counter::kIsRate);
  state.counters["evals/s"] =
      benchmark::Counter(static_cast<double>(s.evaluated), benchmark::Counter::kIsRate);
  state.counters["ground"] = static_cast<double>(s.ground_actions);
}

void BM_PlanGripperFast(benchmark::State& state) {
  plan_once(state, "gripper-domain.pddl",
            testing::gripper_problem(static_cast<int>(state.range(0))), plan::SearchKind::fast);
}
void BM_PlanGripperOptimal(benchmark::State& state) {
  plan_once(state, "gripper-domain.pddl",
            testing::gripper_problem(static_cast<int>(state.range(0))), plan::SearchKind::optimal);
}
void BM_PlanBlocksFast(benchmark::State& state) {
  plan_once(state, "blocksworld-domain.pddl",
            testing::blocksworld_problem(static_cast<int>(state.range(0)), 1),
            plan::SearchKind::fast);
}
void BM_PlanBlocksOptimal(benchmark::State& state) {
  plan_once(state, "blocksworld-domain.pddl",
            testing::blocksworld_problem(static_cast<int>(state.range(0)), 1),
            plan::SearchKind::optimal);
}
std::string logistics(int cities) {
  return testing::logistics_problem(cities, 3, cities / 2 + 1, cities * 2, 1);
}
void BM_PlanLogisticsFast(benchmark::State& state) {
  plan_once(state, "logistics-domain.pddl", logistics(static_cast<int>(state.range(0))),
            plan::SearchKind::fast);
}
void BM_PlanLogisticsOptimal(benchmark::State& state) {
  plan_once(state, "logistics-domain.pddl", logistics(static_cast<int>(state.range(0))),
            plan::SearchKind::optimal);
}

// A* with h_max instead of LM-cut.
void BM_PlanGripperOptimalHmax(benchmark::State& state) {
  plan_once(state, "gripper-domain.pddl",
            testing::gripper_problem(static_cast<int>(state.range(0))), plan::SearchKind::optimal,
            plan::OptimalHeuristic::hmax);
}
void BM_PlanBlocksOptimalHmax(benchmark::State& state) {
  plan_once(state, "blocksworld-domain.pddl",
            testing::blocksworld_problem(static_cast<int>(state.range(0)), 1),
            plan::SearchKind::optimal, plan::OptimalHeuristic::hmax);
}
void BM_PlanLogisticsOptimalHmax(benchmark::State& state) {
  plan_once(state, "logistics-domain.pddl", logistics(static_cast<int>(state.range(0))),
            plan::SearchKind::optimal, plan::OptimalHeuristic::hmax);
}

// One planning run each: the big ones take seconds.
BENCHMARK(BM_PlanGripperFast)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Arg(12)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Arg(160)
    ->Arg(320)
    ->Arg(480)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanGripperOptimal)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Arg(12)
    ->Arg(14)
    ->Arg(16)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanBlocksFast)
    ->Arg(5)
    ->Arg(6)
    ->Arg(7)
    ->Arg(8)
    ->Arg(9)
    ->Arg(10)
    ->Arg(20)
    ->Arg(30)
    ->Arg(40)
    ->Arg(60)
    ->Arg(80)
    ->Arg(100)
    ->Arg(120)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanBlocksOptimal)
    ->Arg(5)
    ->Arg(6)
    ->Arg(7)
    ->Arg(8)
    ->Arg(9)
    ->Arg(10)
    ->Arg(12)
    ->Arg(14)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanLogisticsFast)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Arg(12)
    ->Arg(15)
    ->Arg(20)
    ->Arg(25)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanLogisticsOptimal)->Arg(2)->Arg(3)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
BENCHMARK(BM_PlanGripperOptimalHmax)
    ->Arg(10)
    ->Arg(12)
    ->Arg(14)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanBlocksOptimalHmax)
    ->Arg(8)
    ->Arg(9)
    ->Arg(10)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanLogisticsOptimalHmax)
    ->Arg(2)
    ->Arg(3)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
}  // namespace
