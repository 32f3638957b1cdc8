// The planner: exact plan lengths and optimal costs on IPC-style instances, unsolvable problems
// proven by relaxed reachability (with the goal atoms named) and by exhausting the search,
// the limits, what it refuses, and negative preconditions, conditional and forall effects.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/plan/plan_file.hpp"
#include "btcheck/plan/planner.hpp"
#include "btcheck/plan/task.hpp"
#include "btcheck/plan/validate.hpp"
#include "input_error_text.hpp"
#include "plan_instances.hpp"

namespace btcheck::plan {
namespace {

const std::string kIpc = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/pddl/ipc/";

PlanResult plan_files(const std::string& domain, const std::string& task, SearchKind search,
                      PlanOptions options = {}) {
  const domain::DomainAndTask loaded = domain::load_domain_and_task(domain, task);
  options.search = search;
  return find_plan(loaded.domain, loaded.task, options);
}

PlanResult plan_ipc(const std::string& domain, const std::string& task, SearchKind search) {
  return plan_files(kIpc + domain, kIpc + task, search);
}

std::vector<std::string> texts(const PlanResult& result) {
  std::vector<std::string> out;
  for (const auto& step : result.steps)
    out.push_back(step.text);
  return out;
}

struct Instance {
  const char* domain;
  const char* task;
  int fast_cost;
  int optimal_cost;
};

TEST(Planner, IpcInstancesFastAndOptimal) {
  const std::vector<Instance> instances = {
      {"blocksworld-domain.pddl", "blocksworld-4-0.pddl", 6, 6},
      {"blocksworld-domain.pddl", "blocksworld-5-1.pddl", 10, 10},
      {"gripper-domain.pddl", "gripper-4.pddl", 13, 11},
      {"logistics-domain.pddl", "logistics-4-0.pddl", 20, 20},
      {"zenotravel-domain.pddl", "zenotravel-2.pddl", 10, 8},
  };
  for (const Instance& i : instances) {
    SCOPED_TRACE(i.task);
    const PlanResult fast = plan_ipc(i.domain, i.task, SearchKind::fast);
    ASSERT_EQ(fast.status, PlanStatus::solved) << fast.reason;
    EXPECT_EQ(fast.cost, i.fast_cost);
    EXPECT_EQ(fast.cost, static_cast<int>(fast.steps.size()));
    const PlanResult optimal = plan_ipc(i.domain, i.task, SearchKind::optimal);
    ASSERT_EQ(optimal.status, PlanStatus::solved) << optimal.reason;
    EXPECT_EQ(optimal.cost, i.optimal_cost);
    EXPECT_EQ(optimal.statistics.algorithm, "A* (LM-cut)");
  }
}

TEST(Planner, StepsUseTheDeclaredSpelling) {
  // The problem writes `(ON D C)` and declares `D`; the domain declares `stack`.
  const PlanResult result =
      plan_ipc("blocksworld-domain.pddl", "blocksworld-4-0.pddl", SearchKind::optimal);
  EXPECT_EQ(texts(result), (std::vector<std::string>{"(pick-up B)", "(stack B A)", "(pick-up C)",
                                                     "(stack C B)", "(pick-up D)", "(stack D C)"}));
  EXPECT_EQ(result.steps[1].args, (std::vector<std::string>{"B", "A"}));
}

TEST(Planner, EitherParametersBindOnlyTheirMembers) {
  // check-in's parameter is (either person aircraft): cities are never checked in.
  const PlanResult result =
      plan_ipc("zenotravel-domain.pddl", "zenotravel-2.pddl", SearchKind::optimal);
  for (const auto& step : result.steps) {
    if (step.text.rfind("(check-in", 0) == 0) {
      EXPECT_NE(step.args[0].rfind("City", 0), 0u) << step.text;
    }
  }
  EXPECT_EQ(result.statistics.ground_actions, 45u);
}

TEST(Planner, RelaxedReachabilityProvesUnsolvableAndNamesTheGoalAtoms) {
  const PlanResult result =
      plan_ipc("blocksworld-domain.pddl", "blocksworld-unsolvable.pddl", SearchKind::fast);
  EXPECT_EQ(result.status, PlanStatus::unsolvable);
  EXPECT_EQ(result.unreachable_goals, (std::vector<std::string>{"(on A B)", "(on B A)"}));
  EXPECT_EQ(result.reason,
            "the goal atoms (on A B), (on B A) are unreachable: no sequence of actions makes "
            "them true, even ignoring every delete (relaxed reachability)");
  EXPECT_EQ(result.statistics.expanded, 0u);
}

TEST(Planner, ExhaustedSearchProvesUnsolvable) {
  // Two blocks: every atom is relaxed-reachable, but a tower and its reverse never hold at once.
  const domain::Domain d = domain::parse_domain_pddl(
      testing::ipc_fixture("blocksworld-domain.pddl"), "blocksworld-domain.pddl");
  const domain::Task t = domain::parse_task_pddl(
      "(define (problem cycle) (:domain BLOCKS) (:objects A B)\n"
      " (:init (ONTABLE A) (ONTABLE B) (CLEAR A) (CLEAR B) (HANDEMPTY))\n"
      " (:goal (and (ON A B) (ON B A))))",
      "cycle.pddl", d);
  for (SearchKind search : {SearchKind::fast, SearchKind::optimal}) {
    PlanOptions options;
    options.search = search;
    const PlanResult result = find_plan(d, t, options);
    EXPECT_EQ(result.status, PlanStatus::unsolvable);
    EXPECT_TRUE(result.unreachable_goals.empty());
    EXPECT_EQ(result.reason,
              "the search explored all the states reachable from the initial state (5 states, "
              "pruning only those from which the relaxed problem cannot reach the goal) and none "
              "satisfies the goal");
  }
}

TEST(Planner, StateLimitEndsWithAMessage) {
  PlanOptions options;
  options.max_states = 50;
  const PlanResult result = plan_files(kIpc + "logistics-domain.pddl", kIpc + "logistics-4-0.pddl",
                                       SearchKind::optimal, options);
  EXPECT_EQ(result.status, PlanStatus::state_limit);
  EXPECT_EQ(result.reason.rfind("the state limit of 50 was reached after expanding ", 0), 0u)
      << result.reason;
  EXPECT_NE(result.reason.find("the problem may still be solvable"), std::string::npos);
}

TEST(Planner, TimeLimitEndsWithAMessage) {
  const domain::Domain d = domain::parse_domain_pddl(testing::ipc_fixture("logistics-domain.pddl"),
                                                     "logistics-domain.pddl");
  const domain::Task t =
      domain::parse_task_pddl(testing::logistics_problem(4, 4, 2, 12, 3), "l.pddl", d);
  PlanOptions options;
  options.search = SearchKind::optimal;
  options.max_seconds = 0.2;
  options.max_states = 0;
  const PlanResult result = find_plan(d, t, options);
  EXPECT_EQ(result.status, PlanStatus::time_limit);
  // During the search here; while grounding on a slow machine or under the sanitizers.
  EXPECT_TRUE(result.reason.rfind("the time limit was reached after expanding ", 0) == 0 ||
              result.reason.rfind("the time limit was reached while grounding `", 0) == 0)
      << result.reason;
}

TEST(Planner, ATimeLimitReachedWhileGroundingIsALimitNotUnusableInput) {
  const domain::Domain d = domain::parse_domain_pddl(testing::ipc_fixture("logistics-domain.pddl"),
                                                     "logistics-domain.pddl");
  const domain::Task t =
      domain::parse_task_pddl(testing::logistics_problem(60, 6, 12, 60, 3), "l.pddl", d);
  PlanOptions options;
  options.max_seconds = 1e-9;  // passed at the first deadline check of grounding
  const PlanResult result = find_plan(d, t, options);
  EXPECT_EQ(result.status, PlanStatus::time_limit);
  EXPECT_EQ(result.reason.rfind("the time limit was reached while grounding `", 0), 0u)
      << result.reason;
}

TEST(Planner, NegativePreconditionsConditionalAndForallEffects) {
  // blocks.pddl: `(not (= ?b ?s))`, `when` effects, a forall sweep, negative goal literals.
  const std::string f = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/pddl/";
  const PlanResult fast =
      plan_files(f + "blocks.pddl", f + "blocks-problem.pddl", SearchKind::fast);
  EXPECT_EQ(texts(fast), (std::vector<std::string>{"(pick a table1)", "(place a b)"}));
  const domain::Domain d = domain::load_domain_pddl(f + "blocks.pddl");
  // A fragile block breaks when it is placed (a `when` effect), and only the forall sweep
  // mends it; the goal wants the hand free and nothing broken (negative goal literals).
  const domain::Task t = domain::parse_task_pddl(
      "(define (problem fragile) (:domain blocks) (:objects a - block)\n"
      " (:init (holding a) (fragile a) (clear table1))\n"
      " (:goal (and (not (holding a)) (forall (?x - block) (not (broken ?x))))))",
      "fragile.pddl", d);
  PlanOptions options;
  options.search = SearchKind::optimal;
  const PlanResult result = find_plan(d, t, options);
  ASSERT_EQ(result.status, PlanStatus::solved) << result.reason;
  EXPECT_EQ(texts(result), (std::vector<std::string>{"(place a table1)", "(sweep)"}));
  // Conditional effects: LM-cut could count an action twice, so A* takes h_max.
  EXPECT_EQ(result.statistics.algorithm, "A* (h_max)");
}

TEST(Planner, JsonDomainsAndWhatThePlanAssumes) {
  const std::string root = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/";
  const PlanResult result = plan_files(root + "json/kitchen.domain.json",
                                       root + "plan/kitchen-known.task.json", SearchKind::fast);
  EXPECT_EQ(texts(result), (std::vector<std::string>{"(pick mug shelf)", "(open_door)"}));
  EXPECT_EQ(result.notes,
            (std::vector<std::string>{
                "the plan assumes that `pick` succeeds; its failure outcomes are not planned for",
                "the domain's exogenous events are not planned for (the plan assumes that none "
                "happens)"}));
}

TEST(Planner, RefusesAnUncertainInitialState) {
  const std::string root = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/json/";
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(root + "kitchen.domain.json", root + "fetch_cup.task.json");
  EXPECT_EQ(testing::input_error_text([&] { find_plan(loaded.domain, loaded.task); }),
            root +
                "fetch_cup.task.json:10:16: the planner needs a known initial state, but "
                "(door-open) is unknown");
}

TEST(Planner, PlansFromAGivenStateOfAnUncertainTask) {
  // fetch_cup leaves (door-open) and the mug's place open; replanning from a state reached in
  // simulation gives them values.
  const std::string root = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/json/";
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(root + "kitchen.domain.json", root + "fetch_cup.task.json");
  PlanOptions options;
  options.initial_state =
      domain::parse_ground_atom_list("(at cup shelf) (at mug table) (hand-empty)", {});
  const PlanResult result = find_plan(loaded.domain, loaded.task, options);
  EXPECT_EQ(texts(result), (std::vector<std::string>{"(pick cup shelf)"}));
  options.initial_state = domain::parse_ground_atom_list("(at cup shelf)", {});
  const PlanResult stuck = find_plan(loaded.domain, loaded.task, options);
  EXPECT_EQ(stuck.unreachable_goals, (std::vector<std::string>{"(holding cup)"}));
  options.initial_state =
      domain::parse_ground_atom_list("(at cup shlf)", {"--initial-state", 0, 0});
  EXPECT_EQ(testing::input_error_text([&] { find_plan(loaded.domain, loaded.task, options); }),
            "--initial-state: unknown object `shlf`; did you mean `shelf`?");
}

TEST(Planner, GeneratedInstancesSolve) {
  const domain::Domain gripper =
      domain::parse_domain_pddl(testing::ipc_fixture("gripper-domain.pddl"), "gripper-domain.pddl");
  // Six balls: A* proves 17 optimal in well under a second, also under the sanitizers (ten
  // took past the default 60 s limit there).
  const domain::Task g = domain::parse_task_pddl(testing::gripper_problem(6), "g.pddl", gripper);
  const PlanResult fast = find_plan(gripper, g);
  ASSERT_EQ(fast.status, PlanStatus::solved);
  PlanOptions optimal;
  optimal.search = SearchKind::optimal;
  const PlanResult best = find_plan(gripper, g, optimal);
  ASSERT_EQ(best.status, PlanStatus::solved);
  EXPECT_EQ(best.cost, 17);  // 3n - 1 for n balls and two grippers
  EXPECT_GE(fast.cost, best.cost);
}

TEST(PlanFile, EveryPrefixOfAPlanReadsOrFailsWithALocation) {
  const domain::Domain d = domain::parse_domain_pddl(
      testing::ipc_fixture("blocksworld-domain.pddl"), "blocksworld-domain.pddl");
  const domain::Task t = domain::parse_task_pddl(testing::ipc_fixture("blocksworld-4-0.pddl"),
                                                 "blocksworld-4-0.pddl", d);
  const std::string plans = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/plan/";
  for (const char* file : {"blocks-4-0.plan", "blocks-4-0.ff.txt", "blocks-wrong-arity.plan"}) {
    std::ifstream in(plans + file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t n = 0; n <= text.size(); ++n) {
      try {
        const std::vector<WrittenStep> steps = read_plan(text.substr(0, n), "p.plan");
        const PlanCheck check = validate_plan(d, t, steps);
        EXPECT_EQ(check.valid, check.problems.empty());
      } catch (const InputError& e) {
        EXPECT_TRUE(e.where().known()) << file << " cut at " << n << ": " << e.what();
      }
    }
  }
}

TEST(PlanFile, HostileNamesAreShortenedInMessages) {
  const domain::Domain d = domain::parse_domain_pddl(
      testing::ipc_fixture("blocksworld-domain.pddl"), "blocksworld-domain.pddl");
  const domain::Task t = domain::parse_task_pddl(testing::ipc_fixture("blocksworld-4-0.pddl"),
                                                 "blocksworld-4-0.pddl", d);
  const std::string name(1 << 20, 'x');
  const PlanCheck check = validate_plan(d, t, read_plan("(" + name + " a)", "p.plan"));
  ASSERT_EQ(check.problems.size(), 1u);
  EXPECT_LT(check.problems[0].message.size(), 600u);
}

}  // namespace
}  // namespace btcheck::plan
