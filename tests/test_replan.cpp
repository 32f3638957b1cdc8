// Replanning in simulation (issue 10 item 3; docs/simulation.md, "Replanning"): the TAMP paper's
// ReplanTasks plans again from the simulated state and runs the new plan's Execute ActionPlan,
// and the executor re-initialises the tree on an observed change of state. Per TAMP task of
// domains/tamp, the tamp tree's exact counts with replanning and without, so each change of the
// world that needs the task level is seen to be recovered from.
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/check/check.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/simulate.hpp"
#include "cli_test_support.hpp"
#include "input_error_text.hpp"

namespace {

using namespace btcheck;

const std::string kTamp = std::string(BTCHECK_SOURCE_DIR) + "/domains/tamp/";

using Counts = std::array<uint64_t, sim::kVerdictCount>;  // good, unreachable, stuck, bad_logic

struct Outcome {
  Counts counts{};
  std::string reason;  // the worst counterexample's
};

struct Options {
  bool replan = true;
  std::optional<bool> reinit;
  int threads = 1;
  bool memoize = true;
};

Outcome simulate(const std::string& world, const std::string& tree, const std::string& task,
                 const Options& o = {}) {
  const auto loaded = domain::load_domain_and_task(kTamp + world + "/domain.json",
                                                   kTamp + world + "/tasks/" + task + ".json");
  check::CheckOptions options;
  options.replan = o.replan;
  options.reinit_on_change = o.reinit;
  options.simulation.threads = o.threads;
  options.simulation.parallel_after_forks = o.threads > 1 ? 0 : 4096;
  options.simulation.memoize = o.memoize;
  const auto result = check::run_check(
      loaded, {}, check::Candidate::tree_file(kTamp + world + "/" + tree), options);
  Outcome run;
  run.counts = result.simulation->result.counts;
  if (!result.simulation->result.counterexamples.empty())
    run.reason = result.simulation->result.counterexamples.front().reason;
  return run;
}

Counts counts(uint64_t good, uint64_t bad_logic, uint64_t unreachable = 0, uint64_t stuck = 0) {
  return {good, unreachable, stuck, bad_logic};
}

struct TaskCase {
  const char* world;
  const char* tree;
  const char* task;
  Counts replanning;
  Counts without;  // --no-replan: ReplanTasks fails
};

const char* const kPlaceOne = "generated/place_one/task_level.xml";
const char* const kFullOrder = "generated/full_order/task_level.xml";

// Every task of domains/tamp with the tamp tree generated for it or for its world's first task.
const TaskCase kCases[] = {
    {"pick_place", kPlaceOne, "place_one", counts(2, 0), counts(2, 0)},
    {"pick_place", kPlaceOne, "nudged", counts(2, 0), counts(2, 0)},
    {"pick_place", kPlaceOne, "arm_anywhere", counts(4, 0), counts(4, 0)},
    // The cube already in b: the empty plan.
    {"pick_place", kPlaceOne, "maybe_done", counts(4, 0), counts(2, 2)},
    // Moved to c during execution: re-initialised, then replanned from c.
    {"pick_place", kPlaceOne, "moved", counts(2, 0), counts(0, 2)},
    {"pick_place", "generated/place_two/task_level.xml", "place_two", counts(4, 0), counts(4, 0)},
    {"bartender", kFullOrder, "pose_changed", counts(2, 0), counts(2, 0)},
    // Moved to the fridge or the cabinet.
    {"bartender", kFullOrder, "location_changed", counts(6, 0), counts(2, 4)},
    // Moved to the fridge, or sold out: search, then tell the customer.
    {"bartender", kFullOrder, "full_order", counts(6, 0), counts(2, 4)},
    {"bartender", "generated/gin_and_tonic/task_level.xml", "gin_and_tonic", counts(6, 0),
     counts(2, 4)},
    // Sold out, and the goal has no alternative: no plan.
    {"bartender", kFullOrder, "must_serve", counts(2, 2), counts(2, 2)},
};

TEST(Replan, ReplanTasksRecoversFromEveryTampTasksChangesOfTheWorld) {
  for (const TaskCase& c : kCases) {
    SCOPED_TRACE(std::string(c.world) + " " + c.task);
    EXPECT_EQ(simulate(c.world, c.tree, c.task).counts, c.replanning);
    Options off;
    off.replan = false;
    EXPECT_EQ(simulate(c.world, c.tree, c.task, off).counts, c.without);
  }
}

TEST(Replan, WithoutReplanningReplanTasksFailsSayingSo) {
  Options off;
  off.replan = false;
  EXPECT_EQ(simulate("pick_place", kPlaceOne, "maybe_done", off).reason,
            "`ReplanTasks` at " + kTamp +
                "pick_place/generated/place_one/task_level.xml:12:9 failed: `ReplanTasks`: the "
                "state differs from the one the plan was computed from, and this simulation does "
                "not replan (docs/simulation.md)");
}

TEST(Replan, NoPlanFailsWithThePlannersReason) {
  const Outcome run = simulate("bartender", kFullOrder, "must_serve");
  EXPECT_EQ(run.counts, counts(2, 2));
  EXPECT_NE(run.reason.find("failed: `ReplanTasks`: no plan from the perceived state: the search "
                            "explored all the states reachable from the initial state"),
            std::string::npos)
      << run.reason;
}

// The executor's re-initialisation: without it the Sequence goes on with the old plan after the
// cube was moved, and pick fails where the plan expected the cube.
TEST(Replan, ReinitOnChangeIsWhatRecoversFromAChangeDuringExecution) {
  Options no_reinit;
  no_reinit.reinit = false;
  const Outcome run = simulate("pick_place", kPlaceOne, "moved", no_reinit);
  EXPECT_EQ(run.counts, counts(0, 2));
  EXPECT_NE(run.reason.find("`pick({obj}, {region})`"), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find("`(at cube a)` is false"), std::string::npos) << run.reason;
  Options reinit;
  reinit.reinit = true;
  EXPECT_EQ(simulate("pick_place", kPlaceOne, "moved", reinit).counts, counts(2, 0));
  // The default for a tamp tree is on; for the ppa tree (no TaskLevelBehavior) off, and turning
  // it on changes nothing there, since backward chaining has no plan to redo.
  EXPECT_EQ(simulate("pick_place", "generated/place_one/ppa.xml", "moved").counts, counts(0, 2));
  EXPECT_EQ(simulate("pick_place", "generated/place_one/ppa.xml", "moved", reinit).counts,
            counts(0, 2));
}

TEST(Replan, TheSameCountsOnTwoThreadsAndWithoutMemoisation) {
  for (const TaskCase& c : kCases) {
    SCOPED_TRACE(std::string(c.world) + " " + c.task);
    Options parallel;
    parallel.threads = 2;
    EXPECT_EQ(simulate(c.world, c.tree, c.task, parallel).counts, c.replanning);
    Options no_memo;
    no_memo.memoize = false;
    EXPECT_EQ(simulate(c.world, c.tree, c.task, no_memo).counts, c.replanning);
  }
}

// --- btcheck simulate --perturb (item 6) ---

check::Robustness perturbed(const std::string& tree, const std::string& task, int ticks,
                            std::optional<bool> reinit = std::nullopt) {
  const auto loaded = domain::load_domain_and_task(kTamp + "pick_place/domain.json",
                                                   kTamp + "pick_place/tasks/" + task + ".json");
  check::CheckOptions options;
  options.simulation.threads = 1;
  options.reinit_on_change = reinit;
  options.perturb = loaded.task.perturbable;
  options.perturb_ticks = ticks;
  const auto result = check::run_check(
      loaded, {}, check::Candidate::tree_file(kTamp + "pick_place/" + tree), options);
  return *result.robustness;
}

TEST(Perturb, TheSequenceSurvivesNoFlipOfTheGraspPoseAndSaysWhichFirst) {
  const check::Robustness r = perturbed("generated/place_one/sequence.xml", "place_one", 5);
  EXPECT_EQ(r.atoms, std::vector<std::string>{"(grasp-valid cube)"});
  EXPECT_EQ(r.perturbations, 5u);
  EXPECT_EQ(r.survived, 0u);
  EXPECT_EQ(r.runs, 10u);
  // The stale pose fails the sequence whenever it is flipped (5 runs); a valid one made stale
  // after tick 1 fails it too, since pick starts after the two ticks of move_arm; later flips
  // come after the pick, and the run with a valid pose is good.
  EXPECT_EQ(r.good_runs, 5u);
  ASSERT_TRUE(r.first_failure.has_value());
  const check::Perturbation& p = *r.first_failure;
  EXPECT_EQ(p.atom, "(grasp-valid cube)");
  EXPECT_EQ(p.after_tick, 1);
  EXPECT_EQ(p.verdict, sim::Verdict::bad_logic);
  EXPECT_EQ(p.counts, counts(1, 1));
  ASSERT_TRUE(p.counterexample.has_value());
  ASSERT_EQ(p.counterexample->initial_state.size(), 1u);
  EXPECT_TRUE(p.counterexample->initial_state[0].value);
  EXPECT_EQ(p.counterexample->reason,
            "`pick(cube, a)` at " + kTamp +
                "pick_place/generated/place_one/sequence.xml:7:7 failed: precondition does not "
                "hold: `(grasp-valid cube)` is false (`detect_grasp_pose`, `place` can make it "
                "true)");
  // The flip is in the trace as an event with its effect.
  const auto& trace = p.counterexample->trace;
  std::size_t at = 0;
  while (at < trace.size() &&
         !(trace[at].kind == sim::TraceEvent::Kind::event &&
           trace[at].text == "perturbation: `(grasp-valid cube)` becomes false"))
    ++at;
  ASSERT_LT(at + 1, trace.size());
  EXPECT_EQ(trace[at].tick, 2);  // "before tick 2", as an event between ticks 1 and 2 is
  EXPECT_EQ(trace[at + 1].kind, sim::TraceEvent::Kind::effects);
  EXPECT_EQ(trace[at + 1].deleted, std::vector<std::string>{"(grasp-valid cube)"});
}

TEST(Perturb, TheTampTreeSurvivesEveryFlipOfTheGraspPose) {
  const check::Robustness r = perturbed("generated/place_one/task_level.xml", "place_one", 5);
  EXPECT_EQ(r.perturbations, 5u);
  EXPECT_EQ(r.survived, 5u);
  EXPECT_EQ(r.runs, 10u);
  EXPECT_EQ(r.good_runs, 10u);
  EXPECT_FALSE(r.first_failure.has_value());
}

// The cube moved during execution on top of a flipped pose: without re-initialisation no
// perturbation is survived, with it (the default for the tamp tree) every one.
TEST(Perturb, ReinitialisationDecidesWhetherTheTampTreeSurvivesOnMoved) {
  const check::Robustness off = perturbed("generated/place_one/task_level.xml", "moved", 5, false);
  EXPECT_EQ(off.survived, 0u);
  EXPECT_EQ(off.good_runs, 0u);
  const check::Robustness on = perturbed("generated/place_one/task_level.xml", "moved", 5);
  EXPECT_EQ(on.survived, 5u);
  EXPECT_EQ(on.good_runs, 10u);
}

TEST(Perturb, ThePerturbableAtomsOfATaskAreValidatedWhereTheyAreWritten) {
  const auto d = domain::load_domain(kTamp + "pick_place/domain.json");
  const std::string text =
      R"J({"task": "t", "objects": [{"name": "cube", "type": "item"}], "init": [],)J"
      "\n"
      R"J( "perturbable": ["(grasp-valid cube)", "(grasp-valid cub)"], "goal": "(holding cube)"})J";
  EXPECT_EQ(btcheck::testing::input_error_text([&] { domain::parse_task_json(text, "t.json", d); }),
            "t.json:2:41: unknown object `cub` in (grasp-valid cub); did you mean `cube`?");
  const std::string twice =
      R"J({"task": "t", "objects": [{"name": "cube", "type": "item"}], "init": [],)J"
      "\n"
      R"J( "perturbable": ["(grasp-valid cube)", "(grasp-valid cube)"], "goal": "(holding cube)"})J";
  EXPECT_EQ(
      btcheck::testing::input_error_text([&] { domain::parse_task_json(twice, "t.json", d); }),
      "t.json:2:41: atom `(grasp-valid cube)` is listed twice in perturbable");
}

TEST(Perturb, TheCliReportsTheShareAndTheFirstPerturbationNotSurvived) {
  const std::string tamp = "domains/tamp/pick_place/";
  const auto run = btcheck::testing::run_cli(
      {"simulate", tamp + "generated/place_one/sequence.xml", "-d", tamp + "domain.json", "-t",
       tamp + "tasks/place_one.json", "--no-coverage", "--perturb", "--perturb-ticks", "5"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const std::string expected =
      "\nperturbations: 5 (1 atom flipped once after each of ticks 1-5); survived 0 (0.0%): the "
      "goal reached in every initial state; runs good 5 of 10 (50.0%)\n"
      "  first not survived: `(grasp-valid cube)` flipped after tick 1: bad_logic (good 1 of 2)\n"
      "    initial state: (grasp-valid cube)=true\n"
      "    reason: `pick(cube, a)` at " +
      tamp +
      "generated/place_one/sequence.xml:7:7 failed: precondition does not hold: `(grasp-valid "
      "cube)` is false (`detect_grasp_pose`, `place` can make it true)\n";
  ASSERT_GE(run.out.size(), expected.size());
  EXPECT_EQ(run.out.substr(run.out.size() - expected.size()), expected) << run.out;
  // --perturbable and --perturb-ticks need --perturb; the two re-initialisation flags exclude
  // each other.
  EXPECT_EQ(btcheck::testing::run_cli({"simulate", tamp + "generated/place_one/sequence.xml", "-d",
                                       tamp + "domain.json", "-t", tamp + "tasks/place_one.json",
                                       "--perturb-ticks", "5"})
                .exit_code,
            2);
  EXPECT_EQ(btcheck::testing::run_cli({"simulate", tamp + "generated/place_one/sequence.xml", "-d",
                                       tamp + "domain.json", "-t", tamp + "tasks/place_one.json",
                                       "--reinit-on-change", "--no-reinit-on-change"})
                .exit_code,
            2);
}

}  // namespace
