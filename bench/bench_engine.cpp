// Engine, exploration and compiler benchmarks. Every domain, task and tree is generated here
// as a string (PDDL for the domain and task, BehaviorTree.CPP v4 XML for the tree) and goes
// through the same readers and compiler as the CLI (tools/btcheck_main.cpp), so no files are
// read.
//
// Time: the single-threaded benchmarks (ticks, compile) use Google Benchmark's default, the
// benchmark thread's CPU time, for their rates, which stays meaningful on a loaded machine;
// the "Time" column is wall time. sim::simulate() may explore on threads of its own, so the
// simulate benchmarks measure the whole process's CPU time (MeasureProcessCPUTime) and take
// their rates (initial states per second) from wall time (UseRealTime).
//
// Every benchmark also reports "allocs_per_iter": heap allocations per iteration, counted by
// the global operator new of tests/alloc/counting_new.hpp (one relaxed atomic increment per
// allocation, a few ns, which the library's allocations also pay here). A steady-state tick
// that allocates shows up there.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdint>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "../tests/alloc/counting_new.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/engine.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/runner.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

// ---- allocation counter: tests/alloc/counting_new.hpp ----------------------------------------

namespace {
std::atomic<uint64_t>& g_allocations = counting_new::allocations;
std::atomic<bool>& g_count_allocations = counting_new::counting;
}  // namespace

namespace {

using namespace btcheck;

// ---- generated inputs ----------------------------------------------------------------------

// One object type, `ok` (the atom a guard tests), `noted` (written by an action that does not
// touch `ok`), and three actions: `fix` makes `ok` true, `note` records a fact, `reset` makes
// every `ok` false again.
constexpr const char* kDomain = R"((define (domain bench)
  (:requirements :strips :typing :conditional-effects)
  (:types thing)
  (:predicates (ok ?x - thing) (noted ?x - thing) (ready))
  (:action fix :parameters (?x - thing) :effect (ok ?x))
  (:action note :parameters (?x - thing) :effect (noted ?x))
  (:action reset :parameters () :effect (forall (?x - thing) (not (ok ?x)))))
)";

// Objects o0..o<objects-1>; `(ok oI)` true initially for I < initially_ok, unknown for
// I < unknown (unknown wins). The goal `(ready)` holds initially and nothing deletes it, so
// a run that reaches the end of the tree is good.
std::string task_pddl(int objects, int initially_ok, int unknown) {
  std::string objs, init = "(ready)";
  for (int i = 0; i < objects; ++i) {
    objs += fmt::format(" o{}", i);
    if (i < unknown)
      init += fmt::format(" (unknown (ok o{}))", i);
    else if (i < initially_ok)
      init += fmt::format(" (ok o{})", i);
  }
  return fmt::format(
      "(define (problem bench) (:domain bench) (:objects{} - thing) (:init {}) (:goal (ready)))",
      objs, init);
}

std::string tree_xml(const std::string& body) {
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + body +
         "</BehaviorTree></root>";
}

// <Sequence> with `n` conditions `ok oI`: 1 + n nodes.
std::string flat_sequence(int n) {
  std::string s = "<Sequence>";
  for (int i = 0; i < n; ++i)
    s += fmt::format(R"(<ok x="o{}"/>)", i);
  return s + "</Sequence>";
}

// <Sequence> of `n` guards Fallback(ok oI, <action> oI), then `tail`: 1 + 3n nodes + tail.
std::string guard_sequence(int n, const char* action, const std::string& tail = "") {
  std::string s = "<Sequence>";
  for (int i = 0; i < n; ++i)
    s += fmt::format(R"(<Fallback><ok x="o{0}"/><{1} x="o{0}"/></Fallback>)", i, action);
  return s + tail + "</Sequence>";
}

// Everything a compiled tree points into, kept alive together (GroundProblem holds pointers to
// the domain and the task, CompiledTree to the problem).
struct Fixture {
  std::unique_ptr<domain::Domain> domain;
  std::unique_ptr<domain::Task> task;
  std::unique_ptr<sim::GroundProblem> problem;
  sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  sim::CompiledTree tree;

  Fixture(const std::string& task_text, const std::string& tree_text) {
    domain = std::make_unique<domain::Domain>(domain::parse_domain_pddl(kDomain, "bench.pddl"));
    task = std::make_unique<domain::Task>(
        domain::parse_task_pddl(task_text, "bench-task.pddl", *domain));
    problem = std::make_unique<sim::GroundProblem>(*domain, *task);
    const tree::TreeDocument document = tree::parse_tree_string(tree_text, "bench.xml");
    tree = sim::compile_tree(document, *problem, registry);
  }
};

// Sets "allocs_per_iter"; returns it.
double report_allocations(benchmark::State& state, uint64_t before) {
  const uint64_t n = g_allocations.load(std::memory_order_relaxed) - before;
  const double per_iteration =
      state.iterations() == 0 ? 0.0
                              : static_cast<double>(n) / static_cast<double>(state.iterations());
  state.counters["allocs_per_iter"] = per_iteration;
  return per_iteration;
}

// CPU time of the calling thread, in nanoseconds.
double thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

// CPU time of the whole process (every thread), in nanoseconds.
double process_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

// items_processed = node ticks; ns_per_node_tick = the timed loop's thread CPU time (taken
// around it; the loop's own overhead is a few ns per iteration) / node ticks.
void report_node_ticks(benchmark::State& state, int64_t ticks_per_iteration, double cpu_ns) {
  state.SetItemsProcessed(state.iterations() * ticks_per_iteration);
  state.counters["ns_per_node_tick"] =
      cpu_ns / static_cast<double>(state.iterations() * ticks_per_iteration);
}

// ---- 1. flat Sequence of 1,000 true conditions -----------------------------------------------

constexpr int kFlatLeaves = 1000;

// One root tick = the Sequence and each of its 1,000 children ticked once (all SUCCESS); the
// root's SUCCESS resets every status, so each iteration is the same work.
void BM_FlatSequence1000(benchmark::State& state) {
  Fixture f(task_pddl(kFlatLeaves, kFlatLeaves, 0), tree_xml(flat_sequence(kFlatLeaves)));
  sim::TickRunner runner(f.tree);
  if (runner.tick_once() != sim::Status::success ||
      runner.returned().size() != static_cast<std::size_t>(kFlatLeaves + 1)) {
    state.SkipWithError("the flat sequence does not tick 1,001 nodes to SUCCESS");
    return;
  }
  const uint64_t before = g_allocations.load(std::memory_order_relaxed);
  const double start = thread_cpu_ns();
  for (auto _ : state)
    benchmark::DoNotOptimize(runner.tick_once());
  const double cpu_ns = thread_cpu_ns() - start;
  report_allocations(state, before);
  report_node_ticks(state, kFlatLeaves + 1, cpu_ns);
}
BENCHMARK(BM_FlatSequence1000);

// Root ticks on the bare Engine, as the explorer drives it (no RunObserver): run to the root's
// return, then reset its status as tickOnce does after the root completes. `node_ticks`: the
// node ticks one root tick makes.
void time_engine_root_ticks(benchmark::State& state, const sim::CompiledTree& tree,
                            int64_t node_ticks) {
  sim::Engine engine(tree);
  sim::Config config = engine.initial_config();
  engine.attach(config);
  const uint64_t before = g_allocations.load(std::memory_order_relaxed);
  const double start = thread_cpu_ns();
  for (auto _ : state) {
    const sim::EngineStop stop = engine.run();
    engine.reset_status(tree.root);
    benchmark::DoNotOptimize(stop);
  }
  const double cpu_ns = thread_cpu_ns() - start;
  report_allocations(state, before);
  report_node_ticks(state, node_ticks, cpu_ns);
}

// The same root tick on the bare Engine, as the explorer drives it (no RunObserver): the
// difference to BM_FlatSequence1000 is TickRunner's overhead (its Recorder observer).
void BM_FlatSequence1000_Engine(benchmark::State& state) {
  Fixture f(task_pddl(kFlatLeaves, kFlatLeaves, 0), tree_xml(flat_sequence(kFlatLeaves)));
  time_engine_root_ticks(state, f.tree, kFlatLeaves + 1);
}
BENCHMARK(BM_FlatSequence1000_Engine);

// ---- 2. Sequence of 100 Fallback(false condition, action that makes it true) --------------

constexpr int kChain = 100;

// Steady state without a fresh world per iteration: the tree ends with one more action,
// `reset`, whose effect makes every `ok` false again. So each root tick does exactly the
// measured work — 100 × (Fallback, condition FAILURE, action SUCCESS) — and leaves the
// configuration as it found it (the root's SUCCESS resets every node's status and memory; the
// world is back to "all false"). Node ticks per iteration: Sequence 1 + 100 × 3 + reset 1 =
// 302, counted exactly (checked against TickRunner::returned() before timing).
// Why not the alternatives: a PauseTiming/ResumeTiming pair costs about 1.5 µs of CPU here
// (measured on this machine with an empty loop), i.e. 15% of an Engine-level iteration, and
// constructing a runner per iteration and subtracting a separately measured construction cost
// subtracts two noisy numbers. The price of this design: `reset` is a heavier tick than the
// others (100 deletes, about 0.4 µs measured alone, ~4% of the Engine-level iteration), so
// ns_per_node_tick is biased upwards by at most that much.
constexpr int kChainTicks = 1 + 3 * kChain + 1;

std::string fallback_chain_tree() {
  return tree_xml(guard_sequence(kChain, "fix", "<reset/>"));
}

void BM_FallbackChain100(benchmark::State& state) {
  Fixture f(task_pddl(kChain, 0, 0), fallback_chain_tree());
  sim::TickRunner runner(f.tree);
  for (int warm = 0; warm < 2; ++warm) {
    if (runner.tick_once() != sim::Status::success ||
        runner.returned().size() != static_cast<std::size_t>(kChainTicks) ||
        runner.holds("(ok o0)") || runner.holds("(ok o99)")) {
      state.SkipWithError("the fallback chain is not a 302-tick steady state");
      return;
    }
  }
  const uint64_t before = g_allocations.load(std::memory_order_relaxed);
  const double start = thread_cpu_ns();
  for (auto _ : state)
    benchmark::DoNotOptimize(runner.tick_once());
  const double cpu_ns = thread_cpu_ns() - start;
  report_allocations(state, before);
  report_node_ticks(state, kChainTicks, cpu_ns);
}
BENCHMARK(BM_FallbackChain100);

// The same tick on the bare Engine (no observer, so failing conditions format no reasons).
void BM_FallbackChain100_Engine(benchmark::State& state) {
  Fixture f(task_pddl(kChain, 0, 0), fallback_chain_tree());
  time_engine_root_ticks(state, f.tree, kChainTicks);
}
BENCHMARK(BM_FallbackChain100_Engine);

// ---- 2b. the same chain with scripts and pre/post-condition attributes -------------------

// A Script resets the counter `n`; each guard is a Fallback with `_while`, its condition with
// `_skipIf` and its action with `_onSuccess="n += 1"`; the tail `reset` restores the world,
// and `n` counts 0..100 again every tick, so the value table stops growing after the first
// tick and every iteration is the same work. Node ticks per iteration are counted (each node
// with attributes is two compiled nodes, the hidden @scripted decorator and the node).
std::string scripted_chain_tree() {
  std::string s = R"(<Sequence><Script code="n := 0"/>)";
  for (int i = 0; i < kChain; ++i)
    s += fmt::format(R"(<Fallback _while="n &lt; 1000"><ok x="o{0}" _skipIf="n &lt; 0"/>)"
                     R"(<fix x="o{0}" _onSuccess="n += 1"/></Fallback>)",
                     i);
  return tree_xml(s + "<reset/></Sequence>");
}

void BM_ScriptedChain100_Engine(benchmark::State& state) {
  Fixture f(task_pddl(kChain, 0, 0), scripted_chain_tree());
  int64_t ticks = 0;
  {
    sim::TickRunner runner(f.tree);
    for (int warm = 0; warm < 2; ++warm) {
      if (runner.tick_once() != sim::Status::success || runner.holds("(ok o0)") ||
          runner.entry("Main:n") != "long 100") {
        state.SkipWithError("the scripted chain is not a steady state");
        return;
      }
      ticks = static_cast<int64_t>(runner.returned().size());
    }
  }
  time_engine_root_ticks(state, f.tree, ticks);
}
BENCHMARK(BM_ScriptedChain100_Engine);

// ---- 3. simulate over 2^20 initial states -----------------------------------------------------

// 20 unknown atoms `ok o0..o19`, tree: Sequence of 20 guards Fallback(ok oI, fix oI) = 61
// nodes. (A Fallback(condition, action) guard is 3 nodes, so 20 of them cannot fit in 50
// nodes; 61 is the smallest tree of this shape that reads all 20 atoms.) Every atom is read
// on every path — the action always succeeds, so the Sequence always reaches the next guard —
// hence without memoisation the explorer follows all 2^20 behaviours (2^20 - 1 splits). With
// memoisation, the two branches of a guard converge (`ok oI` is true afterwards either way,
// and the Fallback's SUCCESS resets its children), so 2 × 20 − 1 = 39 forks suffice (19 of
// them memo hits). 2^20 is fast enough without memoisation (about 0.5 s of CPU), so the
// NoMemo variant runs the full 2^20 too.
constexpr int kAtoms20 = 20;

void run_simulate(benchmark::State& state, const Fixture& f, bool memoize,
                  uint64_t expected_forks) {
  sim::SimulationOptions options;
  options.memoize = memoize;
  options.threads = static_cast<int>(state.range(0));
  const sim::SimulationResult check = sim::simulate(f.tree, options);
  if (check.verdict != sim::Verdict::good || check.counts[0] != check.initial_states ||
      (expected_forks != 0 && check.stats.forks != expected_forks)) {
    state.SkipWithError(fmt::format("unexpected result: verdict {}, {} good of {}, {} forks "
                                    "(expected {})",
                                    sim::to_string(check.verdict), check.counts[0],
                                    check.initial_states, check.stats.forks, expected_forks)
                            .c_str());
    return;
  }
  sim::SimulationStats stats;
  uint64_t states = 0;
  const bool single_threaded = options.threads == 1;
  g_count_allocations.store(single_threaded, std::memory_order_relaxed);
  const uint64_t before = g_allocations.load(std::memory_order_relaxed);
  double critical_ns = 0;
  for (auto _ : state) {
    const double cpu_before = process_cpu_ns();
    const sim::SimulationResult result = sim::simulate(f.tree, options);
    // The process's CPU time with the workers' replaced by the busiest one's: the time the
    // run takes when each thread has a core of its own, which a loaded machine does not show.
    critical_ns += process_cpu_ns() - cpu_before -
                   static_cast<double>(result.stats.worker_cpu_ns_sum) +
                   static_cast<double>(result.stats.worker_cpu_ns_max);
    stats = result.stats;
    states = result.initial_states;
    benchmark::DoNotOptimize(result.verdict);
  }
  state.counters["critical_path_ms"] =
      state.iterations() == 0 ? 0.0 : critical_ns / 1e6 / static_cast<double>(state.iterations());
  const double allocations = single_threaded ? report_allocations(state, before) : 0.0;
  g_count_allocations.store(true, std::memory_order_relaxed);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(states));
  state.counters["forks"] = static_cast<double>(stats.forks);
  state.counters["memo_hits"] = static_cast<double>(stats.memo_hits);
  state.counters["root_ticks"] = static_cast<double>(stats.root_ticks);
  // Bytes of one configuration: what the explorer copies, hashes and compares per fork.
  state.counters["config_bytes"] =
      static_cast<double>(sim::Engine(f.tree).layout().total_words * sizeof(uint64_t));
  state.counters["allocs_per_fork"] =
      stats.forks == 0 ? 0.0 : allocations / static_cast<double>(stats.forks);
}

void BM_Simulate2Pow20(benchmark::State& state) {
  const Fixture f(task_pddl(kAtoms20, 0, kAtoms20), tree_xml(guard_sequence(kAtoms20, "fix")));
  // The fork count is checked for one thread only: with several, the top of the exploration
  // is expanded up front and each worker memoises on its own, so the count depends on them.
  run_simulate(state, f, /*memoize=*/true, state.range(0) == 1 ? 2 * kAtoms20 - 1 : 0);
}
BENCHMARK(BM_Simulate2Pow20)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_Simulate2Pow20_NoMemo(benchmark::State& state) {
  const Fixture f(task_pddl(kAtoms20, 0, kAtoms20), tree_xml(guard_sequence(kAtoms20, "fix")));
  run_simulate(state, f, /*memoize=*/false,
               state.range(0) == 1 ? (uint64_t{1} << kAtoms20) - 1 : 0);
}
BENCHMARK(BM_Simulate2Pow20_NoMemo)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- 4. a tree that reads 14 of 20 unknown atoms -------------------------------------------

// 20 unknown atoms; tree: Sequence of 14 guards Fallback(ok oI, note oI) = 43 nodes. `note`
// writes `noted oI`, not `ok oI`, so the two branches of a guard stay different and even with
// memoisation (default options) the explorer follows 2^14 = 16,384 distinct behaviours
// (16,383 splits); the 6 atoms the tree never reads are never split, so each behaviour stands
// for 2^6 initial states.
constexpr int kRead14 = 14;

void BM_Simulate14of20(benchmark::State& state) {
  const Fixture f(task_pddl(kAtoms20, 0, kAtoms20), tree_xml(guard_sequence(kRead14, "note")));
  run_simulate(state, f, /*memoize=*/true, state.range(0) == 1 ? (uint64_t{1} << kRead14) - 1 : 0);
  state.counters["behaviours"] = static_cast<double>(uint64_t{1} << kRead14);
}
BENCHMARK(BM_Simulate14of20)
    ->Arg(1)
    ->ArgName("threads")
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- 5. parse + compile a 1,000-node tree ------------------------------------------------

// Sequence of 333 guards Fallback(ok oI, fix oI): 1 + 999 = 1,000 nodes, 333 ground conditions
// and 333 ground actions. Per iteration: XML parse, a fresh GroundProblem (the compiler grounds
// API calls into it, so reusing one would skip the grounding after the first iteration) and
// compile_tree. The domain and task are parsed once, outside the loop.
constexpr int kCompileGuards = 333;

void BM_CompileTree(benchmark::State& state) {
  const std::string xml = tree_xml(guard_sequence(kCompileGuards, "fix"));
  const domain::Domain domain = domain::parse_domain_pddl(kDomain, "bench.pddl");
  const domain::Task task =
      domain::parse_task_pddl(task_pddl(kCompileGuards, 0, 0), "bench-task.pddl", domain);
  const sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  {
    sim::GroundProblem problem(domain, task);
    const sim::CompiledTree tree =
        sim::compile_tree(tree::parse_tree_string(xml, "bench.xml"), problem, registry);
    if (tree.nodes.size() != 1000) {
      state.SkipWithError("the generated tree does not have 1,000 nodes");
      return;
    }
  }
  const uint64_t before = g_allocations.load(std::memory_order_relaxed);
  for (auto _ : state) {
    const tree::TreeDocument document = tree::parse_tree_string(xml, "bench.xml");
    sim::GroundProblem problem(domain, task);
    const sim::CompiledTree tree = sim::compile_tree(document, problem, registry);
    benchmark::DoNotOptimize(tree.nodes.data());
  }
  report_allocations(state, before);
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_CompileTree)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
