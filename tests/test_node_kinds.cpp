// Tick-by-tick tests of every built-in node kind against BehaviorTree.CPP 4.10's semantics as
// docs/bt-semantics.md states them: for each tickOnce / tickExactlyOnce call, the statuses the
// root and the relevant children returned (in order), the statuses BT.CPP stores, and the world
// atoms afterwards. Section numbers (§) refer to docs/bt-semantics.md.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/runner.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::sim {

// GoogleTest prints statuses by name (internal linkage: other test files may define their own).
[[maybe_unused]] static void PrintTo(Status status, std::ostream* os) {
  *os << to_string(status);
}

namespace {

using enum Status;
using Statuses = std::vector<Status>;

// An action of the test domain. Every action `x` adds `(done-x)` besides `effect`; it is
// RUNNING for `duration` ticks before it finishes; each failure outcome (chosen with
// TickRunner::script_choices, 1 = the first) makes it return FAILURE with no effect.
struct Act {
  Act(std::string name, int duration = 0, std::string precondition = "", std::string effect = "",
      std::vector<std::string> failures = {})
      : name(std::move(name)),
        duration(duration),
        precondition(std::move(precondition)),
        effect(std::move(effect)),
        failures(std::move(failures)) {}
  std::string name;
  int duration;
  std::string precondition;
  std::string effect;
  std::vector<std::string> failures;
};

// The domain every test uses: zero-arity flags, places `kitchen` and `hall`, the action
// `goto(to)` (adds `(robot-at ?to)`), the events `clear_flag`, `set_flag` and `drop` (makes
// the hand empty again), and the actions of the test. Predicates are conditions, so a tree can
// test `<flag/>` directly.
std::string domain_json(const std::vector<Act>& actions) {
  std::string predicates = R"j({"name": "flag"}, {"name": "hand-empty"}, {"name": "holding"},
      {"name": "robot-at", "params": [{"name": "p", "type": "place"}]})j";
  std::string acts = R"j({"name": "goto", "params": [{"name": "to", "type": "place"}],
      "effect": "(robot-at ?to)"})j";
  for (const Act& a : actions) {
    predicates += R"j(, {"name": "done-)j" + a.name + "\"}";
    std::string effect = "(done-" + a.name + ")";
    if (!a.effect.empty()) effect = "(and " + effect + " " + a.effect + ")";
    acts += R"j(, {"name": ")j" + a.name + R"j(", "duration": )j" + std::to_string(a.duration) +
            R"j(, "effect": ")j" + effect + "\"";
    if (!a.precondition.empty()) acts += R"j(, "precondition": ")j" + a.precondition + "\"";
    if (!a.failures.empty()) {
      acts += R"j(, "failure_outcomes": [)j";
      for (std::size_t i = 0; i < a.failures.size(); ++i)
        acts += (i ? ", " : "") + std::string(R"j({"name": ")j") + a.failures[i] + "\"}";
      acts += "]";
    }
    acts += "}";
  }
  return R"j({"domain": "bench", "types": [{"name": "place"}],
    "constants": [{"name": "kitchen", "type": "place"}, {"name": "hall", "type": "place"}],
    "predicates": [)j" +
         predicates + R"j(],
    "actions": [)j" +
         acts + R"j(],
    "events": [
      {"name": "clear_flag", "guard": "(flag)", "effect": "(not (flag))"},
      {"name": "set_flag", "guard": "(not (flag))", "effect": "(flag)"},
      {"name": "drop", "guard": "(holding)", "effect": "(and (hand-empty) (not (holding)))"}],
    "predicates_are_conditions": true})j";
}

struct Case {
  Case(std::vector<Act> actions, std::string tree, std::vector<std::string> init = {},
       std::string goal = "", std::string blackboard = "")
      : actions(std::move(actions)),
        tree(std::move(tree)),
        init(std::move(init)),
        goal(std::move(goal)),
        blackboard(std::move(blackboard)) {}
  std::vector<Act> actions;
  std::string tree;               // the Main tree's root element, or a whole <root> file
  std::vector<std::string> init;  // atoms true initially, e.g. "(flag)"
  std::string goal;               // empty: none
  std::string blackboard;         // the task's initial blackboard as a JSON object, or empty
};

// Loads the domain, task and tree of a Case and compiles them; not movable (the compiled tree
// points into the problem, which points into domain and task).
class Bench {
 public:
  explicit Bench(const Case& setup)
      : domain_(domain::parse_domain_json(domain_json(setup.actions), "bench.json")),
        task_(domain::parse_task_json(task_json(setup), "task.json", domain_)),
        problem_(domain_, task_),
        document_(tree::parse_tree_string(tree_xml(setup.tree), "tree.xml")) {
    compiled_ = compile_tree(document_, problem_, registry_);
    runner_ = std::make_unique<TickRunner>(compiled_);
  }
  Bench(const Bench&) = delete;
  Bench& operator=(const Bench&) = delete;

  Status tick() { return runner_->tick_once(); }
  Status tick_exactly_once() { return runner_->tick_exactly_once(); }
  TickRunner& runner() { return *runner_; }
  const CompiledTree& compiled() const { return compiled_; }

  // The `occurrence`-th node (pre-order) whose label is `label` ("Sequence", a `name`
  // attribute, "a()" for an action, "(flag)" for a condition, "SubTree Go"), or if none has
  // that label, whose type is `label` ("goto" for an action with blackboard arguments).
  int32_t node(const std::string& label, int occurrence = 0) const {
    for (const bool by_type : {false, true}) {
      int seen = 0;
      for (std::size_t i = 0; i < compiled_.info.size(); ++i) {
        const NodeInfo& info = compiled_.info[i];
        if ((by_type ? info.type : info.label) == label && seen++ == occurrence)
          return static_cast<int32_t>(i);
      }
      if (seen > 0) break;
    }
    throw std::invalid_argument("no node labelled " + label);
  }
  // What that node returned during the last call.
  Statuses of(const std::string& label, int occurrence = 0) const {
    return runner_->returned_by(node(label, occurrence));
  }
  Status stored(const std::string& label, int occurrence = 0) {
    return runner_->stored_status(node(label, occurrence));
  }
  bool holds(const std::string& atom) { return runner_->holds(atom); }
  int root_ticks() const { return runner_->root_ticks(); }

 private:
  static std::string task_json(const Case& s) {
    std::string out = R"({"task": "t", "domain": "bench", "init": [)";
    for (std::size_t i = 0; i < s.init.size(); ++i)
      out += (i ? ", \"" : "\"") + s.init[i] + "\"";
    out += "]";
    if (!s.goal.empty()) out += R"(, "goal": ")" + s.goal + "\"";
    if (!s.blackboard.empty()) out += R"(, "blackboard": )" + s.blackboard;
    return out + "}";
  }
  static std::string tree_xml(const std::string& tree) {
    if (tree.rfind("<root", 0) == 0) return tree;
    return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + tree +
           "</BehaviorTree></root>";
  }

  domain::Domain domain_;
  domain::Task task_;
  GroundProblem problem_;
  tree::TreeDocument document_;
  NodeKindRegistry registry_ = NodeKindRegistry::builtin();  // the compiled nodes point into it
  CompiledTree compiled_;
  std::unique_ptr<TickRunner> runner_;
};

// Three synchronous actions, and the same with durations 1 and 2.
const std::vector<Act> kSync = {{"a"}, {"b"}, {"c"}};

// ---------------------------------------------------------------------------------------------
// Sequence (§2.1)

TEST(NodeKindSequence, ResumesAtTheRunningChildWithoutReTickingEarlierOnes) {
  Bench b({{{"a"}, {"b", 2}, {"c"}}, "<Sequence><a/><b/><c/></Sequence>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Sequence"), Statuses{running});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), success);  // not reset until the Sequence completes

  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_FALSE(b.holds("(done-b)"));

  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("Sequence"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
  EXPECT_TRUE(b.holds("(done-b)"));
  EXPECT_TRUE(b.holds("(done-c)"));
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_EQ(b.stored("Sequence"), idle);
}

TEST(NodeKindSequence, FailureResetsAndTheNextTickStartsFromTheFirstChild) {
  Bench b({{{"a"}, {"b", 0, "", "", {"slip"}}, {"c"}}, "<Sequence><a/><b/><c/></Sequence>"});
  b.runner().script_choices({1});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{failure});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-b)"));

  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

TEST(NodeKindSequence, NeverYieldsAChainOfSynchronousChildrenFinishesInOneTick) {
  Bench b({kSync, "<Sequence><a/><b/><c/></Sequence>"});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.root_ticks(), 1);
  EXPECT_EQ(b.of("Sequence"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

TEST(NodeKindSequence, AllChildrenSkippedIsSkippedSomeSkippedIsSuccess) {
  Bench b({kSync, R"(<Sequence>
      <Sequence name="all"><RunOnce><a/></RunOnce><RunOnce><b/></RunOnce></Sequence>
      <Sequence name="some"><RunOnce><c/></RunOnce><AlwaysSuccess/></Sequence>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("all"), Statuses{success});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("all"), Statuses{skipped});
  EXPECT_EQ(b.of("some"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{});
}

// ---------------------------------------------------------------------------------------------
// SequenceWithMemory (§2.2)

TEST(NodeKindSequenceWithMemory, YieldsAfterEverySynchronousChildButTheLast) {
  Bench b({kSync, "<SequenceWithMemory><a/><b/><c/></SequenceWithMemory>"});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("SequenceWithMemory"), Statuses{running});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_EQ(b.root_ticks(), 1);
}

TEST(NodeKindSequenceWithMemory, TickOnceReTicksOnTheWakeUpAndFinishesInOneCall) {
  Bench b({kSync, "<SequenceWithMemory><a/><b/><c/></SequenceWithMemory>"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.root_ticks(), 3);
  EXPECT_EQ(b.of("SequenceWithMemory"), (Statuses{running, running, success}));
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

TEST(NodeKindSequenceWithMemory, AChildThatWasRunningDoesNotYield) {
  Bench b({{{"a", 1}, {"b"}, {"c"}}, "<SequenceWithMemory><a/><b/><c/></SequenceWithMemory>"});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  // a completes asynchronously: no yield, b runs in the same tick and yields.
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

TEST(NodeKindSequenceWithMemory, KeepsItsIndexAfterAFailure) {
  Bench b({{{"a"}, {"b", 0, "", "", {"slip"}}, {"c"}},
           "<SequenceWithMemory><a/><b/><c/></SequenceWithMemory>"});
  b.runner().script_choices({1, 0});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.root_ticks(), 2);
  EXPECT_EQ(b.of("SequenceWithMemory"), (Statuses{running, failure}));
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{failure});
  EXPECT_EQ(b.stored("b()"), idle);  // the failed child and the ones after it are reset

  // Resumes at b: a is not run again.
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

// Under a plain Sequence the yield of a SequenceWithMemory is a RUNNING that tickOnce hides (it
// re-ticks at once) but tickExactlyOnce returns.
TEST(NodeKindSequenceWithMemory, WakeUpRunningIsInvisibleInTickOnceUnderAPlainSequence) {
  const Case setup{kSync,
                   "<Sequence><SequenceWithMemory><a/><b/></SequenceWithMemory><c/></Sequence>"};
  Bench once(setup);
  EXPECT_EQ(once.tick(), success);
  EXPECT_EQ(once.root_ticks(), 2);
  EXPECT_EQ(once.of("Sequence"), (Statuses{running, success}));
  EXPECT_EQ(once.of("SequenceWithMemory"), (Statuses{running, success}));
  EXPECT_EQ(once.of("c()"), Statuses{success});

  Bench exactly(setup);
  EXPECT_EQ(exactly.tick_exactly_once(), running);
  EXPECT_EQ(exactly.of("Sequence"), Statuses{running});
  EXPECT_EQ(exactly.of("b()"), Statuses{});
  EXPECT_EQ(exactly.of("c()"), Statuses{});
  EXPECT_EQ(exactly.tick_exactly_once(), success);
  EXPECT_EQ(exactly.of("b()"), Statuses{success});
  EXPECT_EQ(exactly.of("c()"), Statuses{success});
}

// `pick` clears `hand-empty`; the ReactiveSequence re-checks it on the wake-up re-tick and
// halts the SequenceWithMemory, which keeps its index (§2.2: halt does not reset it).
TEST(NodeKindSequenceWithMemory, ReactiveGuardFailsOncePickClearsHandEmptyAndIndexSurvivesHalt) {
  Bench b({{{"move"}, {"pick", 0, "(hand-empty)", "(and (holding) (not (hand-empty)))"}},
           R"(<ReactiveSequence>
                <hand-empty/>
                <SequenceWithMemory><move/><pick/><move/></SequenceWithMemory>
              </ReactiveSequence>)",
           {"(hand-empty)"}});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.root_ticks(), 3);
  EXPECT_EQ(b.of("ReactiveSequence"), (Statuses{running, running, failure}));
  EXPECT_EQ(b.of("(hand-empty)"), (Statuses{success, success, failure}));
  EXPECT_EQ(b.of("SequenceWithMemory"), (Statuses{running, running}));
  EXPECT_EQ(b.of("move()", 0), Statuses{success});
  EXPECT_EQ(b.of("pick()"), Statuses{success});
  EXPECT_EQ(b.of("move()", 1), Statuses{});
  EXPECT_TRUE(b.holds("(holding)"));
  EXPECT_FALSE(b.holds("(hand-empty)"));
  EXPECT_EQ(b.stored("SequenceWithMemory"), idle);

  // The hand is emptied again: the SequenceWithMemory resumes at the second move.
  b.runner().fire_event("drop()");
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.root_ticks(), 1);
  EXPECT_EQ(b.of("SequenceWithMemory"), Statuses{success});
  EXPECT_EQ(b.of("move()", 0), Statuses{});
  EXPECT_EQ(b.of("pick()"), Statuses{});
  EXPECT_EQ(b.of("move()", 1), Statuses{success});
}

// ---------------------------------------------------------------------------------------------
// AsyncSequence (§2.1, §1.7)

TEST(NodeKindAsyncSequence, YieldsAfterASynchronousChildNotAfterAnAsynchronousOne) {
  const Case setup{{{"a", 1}, {"b"}, {"c"}}, "<AsyncSequence><a/><b/><c/></AsyncSequence>"};
  Bench b(setup);
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.of("c()"), Statuses{success});

  Bench once(setup);
  EXPECT_EQ(once.tick(), running);
  EXPECT_EQ(once.root_ticks(), 1);
  EXPECT_EQ(once.tick(), success);
  EXPECT_EQ(once.root_ticks(), 2);
  EXPECT_EQ(once.of("AsyncSequence"), (Statuses{running, success}));
  EXPECT_EQ(once.of("c()"), Statuses{success});
}

TEST(NodeKindAsyncSequence, FailureResetsTheIndexUnlikeSequenceWithMemory) {
  Bench b(
      {{{"a"}, {"b", 0, "", "", {"slip"}}, {"c"}}, "<AsyncSequence><a/><b/><c/></AsyncSequence>"});
  b.runner().script_choices({1, 0});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("AsyncSequence"), (Statuses{running, failure}));
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("AsyncSequence"), (Statuses{running, running, success}));
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

// ---------------------------------------------------------------------------------------------
// Fallback and AsyncFallback (§2.3)

TEST(NodeKindFallback, TriesChildrenInOrderAndStopsAtTheFirstSuccess) {
  Bench b({{{"a", 0, "", "", {"slip"}}, {"b", 1}, {"c"}}, "<Fallback><a/><b/><c/></Fallback>"});
  b.runner().script_choices({1});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Fallback"), Statuses{running});
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.stored("a()"), failure);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));
  EXPECT_TRUE(b.holds("(done-b)"));
  EXPECT_FALSE(b.holds("(done-c)"));
}

TEST(NodeKindFallback, AllChildrenFailingIsFailureAndAllSkippedIsSkipped) {
  Bench b({kSync, R"(<Sequence>
      <ForceSuccess><Fallback name="fails"><flag/><AlwaysFailure/></Fallback></ForceSuccess>
      <Fallback name="skips"><RunOnce><a/></RunOnce></Fallback>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("fails"), Statuses{failure});
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("AlwaysFailure"), Statuses{failure});
  EXPECT_EQ(b.of("skips"), Statuses{success});  // RunOnce(a) succeeded
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("skips"), Statuses{skipped});  // its only child skipped
  EXPECT_EQ(b.of("Sequence"), Statuses{success});
}

TEST(NodeKindAsyncFallback, YieldsAfterEverySynchronousFailure) {
  const Case setup{kSync,
                   "<AsyncFallback><AlwaysFailure/><Inverter><a/></Inverter><b/></AsyncFallback>"};
  Bench b(setup);
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("AlwaysFailure"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("Inverter"), Statuses{failure});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("b()"), Statuses{success});

  Bench once(setup);
  EXPECT_EQ(once.tick(), success);
  EXPECT_EQ(once.root_ticks(), 3);
  EXPECT_EQ(once.of("AsyncFallback"), (Statuses{running, running, success}));
}

TEST(NodeKindAsyncFallback, AnAsynchronousFailureDoesNotYield) {
  Bench b({{{"a", 1, "", "", {"slip"}}, {"b"}}, "<AsyncFallback><a/><b/></AsyncFallback>"});
  b.runner().script_choices({1});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("b()"), Statuses{success});
}

// ---------------------------------------------------------------------------------------------
// ReactiveSequence and ReactiveFallback (§2.4, §2.5)

TEST(NodeKindReactiveSequence, ReChecksTheConditionEveryTickAndHaltsTheRunningChild) {
  Bench b({{{"a", 3}}, "<ReactiveSequence><flag/><a/></ReactiveSequence>", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.stored("(flag)"), idle);  // reset when a later child runs
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});

  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("ReactiveSequence"), Statuses{failure});
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));  // halting a running action applies none of its effects

  // a starts afresh: three more ticks.
  b.runner().fire_event("set_flag()");
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
}

// BT.CPP 4.10's XML check rejects explicit <Action ID=..> children of a ReactiveSequence (its
// async-child check only knows registered node names: a parser bug). The simulator accepts
// them, and they tick like the compact form.
TEST(NodeKindReactiveSequence, ExplicitActionAndConditionChildrenAreAccepted) {
  Bench b({{{"a", 1}},
           R"(<ReactiveSequence><Condition ID="flag"/><Action ID="a"/></ReactiveSequence>)",
           {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
}

// §2.4: BT.CPP 4.10's VerifyXML refuses a ReactiveSequence with two AsyncSequence children,
// and so does the compiler; one is fine, and ReactiveFallback has no such check.
TEST(NodeKindReactiveSequence, TwoAsyncSequenceChildrenAreALoadError) {
  const std::string two = R"(<ReactiveSequence><AsyncSequence><a/></AsyncSequence>
      <Control ID="AsyncSequence"><b/></Control></ReactiveSequence>)";
  try {
    Bench b({kSync, two, {}});
    FAIL() << "compiled";
  } catch (const InputError& e) {
    EXPECT_EQ(to_string(e.where()), "tree.xml:2:7");
    EXPECT_EQ(e.message(),
              "a ReactiveSequence cannot have more than one async child: this AsyncSequence is "
              "its second (the first is at line 1); BehaviorTree.CPP 4.10 refuses to load the "
              "tree");
  }
  Bench one({kSync,
             "<ReactiveSequence><AsyncSequence><a/><b/></AsyncSequence><c/></ReactiveSequence>",
             {}});
  EXPECT_EQ(one.tick_exactly_once(), running);  // the AsyncSequence yields after a
  EXPECT_EQ(one.of("a()"), Statuses{success});
  Bench fallback({kSync,
                  "<ReactiveFallback><AsyncSequence><a/><b/></AsyncSequence>"
                  "<AsyncSequence><c/></AsyncSequence></ReactiveFallback>",
                  {}});
  EXPECT_EQ(fallback.tick_exactly_once(), running);
  EXPECT_EQ(fallback.of("a()"), Statuses{success});
}

// §2.4: a running child halts every other child, also a later one that was running before.
TEST(NodeKindReactiveSequence, ARunningChildHaltsALaterRunningChild) {
  Bench b({{{"w", 2}, {"y", 5}},
           "<ReactiveSequence><Fallback><flag/><w/></Fallback><y/></ReactiveSequence>",
           {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Fallback"), Statuses{success});
  EXPECT_EQ(b.of("y()"), Statuses{running});
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Fallback"), Statuses{running});
  EXPECT_EQ(b.of("w()"), Statuses{running});
  EXPECT_EQ(b.of("y()"), Statuses{});
  EXPECT_EQ(b.stored("y()"), idle);
  EXPECT_EQ(b.stored("w()"), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);  // w done; y starts again from the beginning
  EXPECT_EQ(b.of("w()"), Statuses{success});
  EXPECT_EQ(b.of("y()"), Statuses{running});
  EXPECT_TRUE(b.holds("(done-w)"));
  EXPECT_FALSE(b.holds("(done-y)"));
}

TEST(NodeKindReactiveSequence, HasNoYieldRuleAndSkipsWhenAllChildrenSkip) {
  Bench b({kSync,
           "<ReactiveSequence><RunOnce><a/></RunOnce><RunOnce><b/></RunOnce></ReactiveSequence>"});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), skipped);
  EXPECT_EQ(b.of("RunOnce", 0), Statuses{skipped});
  EXPECT_EQ(b.of("RunOnce", 1), Statuses{skipped});
}

TEST(NodeKindReactiveFallback, SucceedsAsSoonAsTheConditionHoldsAndHaltsTheRunningChild) {
  Bench b({{{"a", 2}}, "<ReactiveFallback><flag/><a/></ReactiveFallback>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.stored("(flag)"), idle);
  b.runner().fire_event("set_flag()");
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));
}

TEST(NodeKindReactiveFallback, ReTicksTheFailingConditionEveryTickUntilTheChildFinishes) {
  Bench b({{{"a", 2}}, "<ReactiveFallback><flag/><a/></ReactiveFallback>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
}

TEST(NodeKindReactiveFallback, AllChildrenFailingIsFailure) {
  Bench b({kSync, "<ReactiveFallback><flag/><AlwaysFailure/></ReactiveFallback>"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("AlwaysFailure"), Statuses{failure});
}

// ---------------------------------------------------------------------------------------------
// Parallel (§2.6)

TEST(NodeKindParallel, DefaultsNeedEveryChildAndCompletedChildrenAreNotTickedAgain) {
  Bench b({{{"a", 1}, {"b", 2}, {"c"}}, "<Parallel><a/><b/><c/></Parallel>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.stored("c()"), idle);
}

TEST(NodeKindParallel, DefaultsFailAtTheFirstFailureWithoutTickingTheRest) {
  Bench b({{{"a", 1}, {"b"}}, "<Parallel><AlwaysFailure/><a/><b/></Parallel>"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("Parallel"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{});
}

TEST(NodeKindParallel, AFailureLaterInTheLoopHaltsTheRunningChildren) {
  Bench b({{{"a", 3}, {"b"}}, "<Parallel><a/><AlwaysFailure/><b/></Parallel>"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));
}

TEST(NodeKindParallel, SuccessThresholdIsCheckedAfterEachChildAndTheRestAreNotTicked) {
  Bench b({{{"a", 2}, {"b"}, {"c"}}, R"(<Parallel success_count="1"><a/><b/><c/></Parallel>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);  // halted by resetChildren
  EXPECT_FALSE(b.holds("(done-a)"));
  EXPECT_TRUE(b.holds("(done-b)"));
  EXPECT_FALSE(b.holds("(done-c)"));
}

TEST(NodeKindParallel, FailureCountIsReachedByEquality) {
  Bench b({{{"x", 2}, {"y", 2}},
           R"(<Parallel success_count="1" failure_count="2">
                <AlwaysFailure name="f1"/><x/><AlwaysFailure name="f2"/><y/>
              </Parallel>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("f1"), Statuses{failure});
  EXPECT_EQ(b.of("x()"), Statuses{running});
  EXPECT_EQ(b.of("f2"), Statuses{failure});
  EXPECT_EQ(b.of("y()"), Statuses{});
  EXPECT_EQ(b.stored("x()"), idle);
}

TEST(NodeKindParallel, FailsWhenSuccessIsNoLongerReachable) {
  // success_count 2 of 3: one failure leaves 2 possible, the second leaves 1 < 2.
  Bench b({{{"a", 2}},
           R"(<Parallel success_count="2" failure_count="3">
                <AlwaysFailure name="f1"/><a/><AlwaysFailure name="f2"/>
              </Parallel>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("f1"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.of("f2"), Statuses{failure});
}

TEST(NodeKindParallel, NegativeCountsAreRelativeToTheChildCount) {
  // success_count -2 of 3 children = 2.
  Bench s({{{"a"}, {"b", 3}, {"c"}}, R"(<Parallel success_count="-2"><a/><b/><c/></Parallel>)"});
  EXPECT_EQ(s.tick(), success);
  EXPECT_EQ(s.of("a()"), Statuses{success});
  EXPECT_EQ(s.of("b()"), Statuses{running});
  EXPECT_EQ(s.of("c()"), Statuses{success});
  EXPECT_EQ(s.stored("b()"), idle);

  // failure_count -2 of 3 children = 2.
  Bench f({{{"a"}},
           R"(<Parallel success_count="1" failure_count="-2">
                <AlwaysFailure name="f1"/><AlwaysFailure name="f2"/><a/>
              </Parallel>)"});
  EXPECT_EQ(f.tick(), failure);
  EXPECT_EQ(f.of("f2"), Statuses{failure});
  EXPECT_EQ(f.of("a()"), Statuses{});
}

TEST(NodeKindParallel, ZeroCounts) {
  // success_count 0: SUCCESS right after child 0 (which is halted).
  Bench s({{{"a", 2}, {"b"}}, R"(<Parallel success_count="0"><a/><b/></Parallel>)"});
  EXPECT_EQ(s.tick(), success);
  EXPECT_EQ(s.of("a()"), Statuses{running});
  EXPECT_EQ(s.of("b()"), Statuses{});
  EXPECT_EQ(s.stored("a()"), idle);

  // failure_count 0: FAILURE right after child 0 unless it met the success threshold.
  Bench f({{{"a"}, {"b"}}, R"(<Parallel success_count="2" failure_count="0"><a/><b/></Parallel>)"});
  EXPECT_EQ(f.tick(), failure);
  EXPECT_EQ(f.of("a()"), Statuses{success});
  EXPECT_EQ(f.of("b()"), Statuses{});
}

TEST(NodeKindParallel, SkippedCountsAsSuccessOnlyWithANegativeSuccessCount) {
  Bench neg({kSync, "<Parallel><RunOnce><a/></RunOnce><RunOnce><b/></RunOnce></Parallel>"});
  EXPECT_EQ(neg.tick(), success);
  EXPECT_EQ(neg.tick(), success);  // all skipped: SUCCESS, not SKIPPED
  EXPECT_EQ(neg.of("RunOnce", 0), Statuses{skipped});
  EXPECT_EQ(neg.of("RunOnce", 1), Statuses{skipped});

  Bench pos(
      {kSync,
       R"(<Parallel success_count="2"><RunOnce><a/></RunOnce><RunOnce><b/></RunOnce></Parallel>)"});
  EXPECT_EQ(pos.tick(), success);
  EXPECT_EQ(pos.tick(), skipped);  // all skipped, non-negative count: SKIPPED

  // A skipped child never completes: with a non-negative count equal to n, RUNNING forever.
  Bench stuck({kSync,
               R"(<Sequence><RunOnce><a/></RunOnce>
                   <Parallel success_count="2"><RunOnce><b/></RunOnce><c/></Parallel></Sequence>)"});
  EXPECT_EQ(stuck.tick(), success);
  EXPECT_EQ(stuck.tick(), running);
  EXPECT_EQ(stuck.of("RunOnce", 1), Statuses{skipped});
  EXPECT_EQ(stuck.of("c()"), Statuses{success});
  EXPECT_EQ(stuck.tick(), running);
  EXPECT_EQ(stuck.of("c()"), Statuses{});
}

TEST(NodeKindParallel, CountsBeyondTheChildrenAreALoadError) {
  EXPECT_THROW(Bench({kSync, R"(<Parallel success_count="3"><a/><b/></Parallel>)"}), InputError);
  EXPECT_THROW(Bench({kSync, R"(<Parallel failure_count="3"><a/><b/></Parallel>)"}), InputError);
  EXPECT_THROW(Bench({kSync, R"(<Parallel success_threshold="1"><a/><b/></Parallel>)"}),
               InputError);
}

// ---------------------------------------------------------------------------------------------
// ParallelAll (§2.7)

TEST(NodeKindParallelAll, RunsEveryChildToTheEndThenFailsOnMaxFailures) {
  Bench b({{{"a", 1}, {"b", 2}}, "<ParallelAll><a/><AlwaysFailure/><b/></ParallelAll>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.of("AlwaysFailure"), Statuses{failure});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("AlwaysFailure"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
  EXPECT_TRUE(b.holds("(done-b)"));
}

TEST(NodeKindParallelAll, MaxFailuresUsesGreaterOrEqual) {
  Bench two({kSync, R"(<ParallelAll max_failures="2"><AlwaysFailure/><a/></ParallelAll>)"});
  EXPECT_EQ(two.tick(), success);
  Bench zero({kSync, R"(<ParallelAll max_failures="0"><AlwaysSuccess/><a/></ParallelAll>)"});
  EXPECT_EQ(zero.tick(), failure);
  Bench minus({kSync, R"(<ParallelAll max_failures="-1"><AlwaysFailure/><a/></ParallelAll>)"});
  EXPECT_EQ(minus.tick(), success);  // -1 = all children: 1 failure of 2 is not enough
  Bench all(
      {kSync, R"(<ParallelAll max_failures="-1"><AlwaysFailure/><AlwaysFailure/></ParallelAll>)"});
  EXPECT_EQ(all.tick(), failure);
  EXPECT_THROW(Bench({kSync, R"(<ParallelAll max_failures="3"><a/><b/></ParallelAll>)"}),
               InputError);
}

TEST(NodeKindParallelAll, AllSkippedIsSkippedSomeSkippedCompletes) {
  Bench b({kSync, R"(<Sequence>
      <ParallelAll name="all"><RunOnce><a/></RunOnce></ParallelAll>
      <ParallelAll name="some"><RunOnce><b/></RunOnce><c/></ParallelAll>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("all"), Statuses{skipped});
  EXPECT_EQ(b.of("some"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{success});
}

// ---------------------------------------------------------------------------------------------
// IfThenElse (§2.8)

TEST(NodeKindIfThenElse, ThreeChildrenConditionIsNotReEvaluatedWhileTheBranchRuns) {
  Bench b({{{"a", 1}, {"b"}}, "<IfThenElse><flag/><a/><b/></IfThenElse>", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.stored("(flag)"), idle);
  // Now the condition fails: the else branch.
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
}

TEST(NodeKindIfThenElse, TwoChildrenFalseConditionFailsWithoutResettingTheCondition) {
  Bench b({kSync, "<IfThenElse><flag/><a/></IfThenElse>"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.stored("(flag)"), failure);   // no reset here (§2.8)
  EXPECT_EQ(b.stored("IfThenElse"), idle);  // the root is reset by tickOnce

  b.runner().fire_event("set_flag()");
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.stored("(flag)"), idle);
}

TEST(NodeKindIfThenElse, ASkippedBranchIsReturnedAndASkippedConditionThrows) {
  Bench branch({kSync, "<IfThenElse><AlwaysSuccess/><RunOnce><a/></RunOnce></IfThenElse>"});
  EXPECT_EQ(branch.tick(), success);
  EXPECT_EQ(branch.tick(), skipped);
  EXPECT_EQ(branch.of("IfThenElse"), Statuses{skipped});

  Bench condition({kSync, "<IfThenElse><RunOnce><AlwaysSuccess/></RunOnce><a/><b/></IfThenElse>"});
  EXPECT_EQ(condition.tick(), success);
  EXPECT_THROW(condition.tick(), std::runtime_error);
}

TEST(NodeKindIfThenElse, NeedsTwoOrThreeChildren) {
  EXPECT_THROW(Bench({kSync, "<IfThenElse><a/></IfThenElse>"}), InputError);
  EXPECT_THROW(Bench({kSync, "<IfThenElse><a/><b/><c/><a/></IfThenElse>"}), InputError);
}

// ---------------------------------------------------------------------------------------------
// WhileDoElse (§2.9)

TEST(NodeKindWhileDoElse, ReChecksTheConditionEveryTickAndSwitchesBranches) {
  Bench b({{{"a", 2}, {"b", 2}}, "<WhileDoElse><flag/><a/><b/></WhileDoElse>", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.stored("(flag)"), success);  // the running branch does not reset it
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{failure});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-b)"));
  EXPECT_EQ(b.stored("(flag)"), idle);
}

// §1.5: a durative action is a StatefulActionNode. Completed and not reset by its parent (the
// condition of a WhileDoElse whose branch runs), it returns its stored status when ticked
// again, without onStart(): the precondition is not checked again and nothing is applied.
TEST(NodeKindWhileDoElse, ACompletedDurativeConditionReturnsItsStoredStatus) {
  Bench b({{{"c", 1, "(flag)"}, {"a", 3}}, "<WhileDoElse><c/><a/></WhileDoElse>", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("c()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.stored("c()"), success);
  b.runner().fire_event("clear_flag()");  // c's precondition no longer holds
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("c()"), Statuses{success});  // stored, not re-started
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.stored("c()"), idle);  // WhileDoElse resets its children when it completes
}

// A synchronous action (SyncActionNode) has no stored status to return: it runs again.
TEST(NodeKindWhileDoElse, ASynchronousConditionActionRunsAgainEveryTick) {
  Bench b({{{"c", 0, "(flag)"}, {"a", 2}}, "<WhileDoElse><c/><a/></WhileDoElse>", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("c()"), Statuses{success});
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), failure);  // c fails its precondition; no else branch: halt a, FAILURE
  EXPECT_EQ(b.of("c()"), Statuses{failure});
  EXPECT_EQ(b.stored("a()"), idle);
}

TEST(NodeKindWhileDoElse, TwoChildrenFalseConditionHaltsTheDoBranchAndFails) {
  Bench b({{{"a", 3}}, "<WhileDoElse><flag/><a/></WhileDoElse>", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_EQ(b.stored("(flag)"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));
}

TEST(NodeKindWhileDoElse, ASkippedConditionThrows) {
  Bench b({kSync, "<WhileDoElse><RunOnce><AlwaysSuccess/></RunOnce><a/><b/></WhileDoElse>"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_THROW(b.tick(), std::runtime_error);
}

// ---------------------------------------------------------------------------------------------
// TryCatch (§2.11)

TEST(NodeKindTryCatch, TryChildrenRunAsASequenceAndTheCatchIsNotTicked) {
  Bench b({{{"a"}, {"b", 1}, {"c"}}, "<TryCatch><a/><b/><c/></TryCatch>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});  // resumes at the RUNNING try child
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.of("c()"), Statuses{});
  EXPECT_FALSE(b.holds("(done-c)"));
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_EQ(b.stored("TryCatch"), idle);
}

TEST(NodeKindTryCatch, AFailingTryChildTicksTheCatchAtOnceAndTheNodeFails) {
  Bench b({{{"a", 0, "", "", {"slip"}}, {"b"}, {"c"}}, "<TryCatch><a/><b/><c/></TryCatch>"});
  b.runner().script_choices({1});
  EXPECT_EQ(b.tick_exactly_once(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-c)"));
  EXPECT_EQ(b.stored("c()"), idle);
  // The next tick starts the try block afresh.
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
}

TEST(NodeKindTryCatch, ARunningCatchKeepsTheNodeInTheCatchUntilItFinishes) {
  Bench b(
      {{{"a", 0, "", "", {"slip"}}, {"c", 1, "", "", {"stuck"}}}, "<TryCatch><a/><c/></TryCatch>"});
  b.runner().script_choices({1, 1});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("c()"), Statuses{running});
  EXPECT_EQ(b.tick(), failure);  // a failing catch fails the node too
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("c()"), Statuses{failure});
}

TEST(NodeKindTryCatch, AllTryChildrenSkippedIsSkipped) {
  Bench b({kSync, "<TryCatch><RunOnce><a/></RunOnce><b/></TryCatch>"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.tick(), skipped);
  EXPECT_EQ(b.stored("TryCatch"), running);  // §1.6: SKIPPED is never stored
}

TEST(NodeKindTryCatch, NeedsTwoChildrenAndNoCatchOnHalt) {
  EXPECT_THROW(Bench({kSync, "<TryCatch><a/></TryCatch>"}), InputError);
  EXPECT_THROW(Bench({kSync, R"(<TryCatch catch_on_halt="true"><a/><b/></TryCatch>)"}), InputError);
  Bench b({kSync, R"(<TryCatch catch_on_halt="false"><a/><b/></TryCatch>)"});
  EXPECT_EQ(b.tick(), success);
}

// ---------------------------------------------------------------------------------------------
// Inverter, ForceSuccess, ForceFailure (§3.1, §3.2)

TEST(NodeKindInverter, SwapsResultsAndPassesRunningAndSkippedThrough) {
  Bench b({{{"a", 1}, {"b"}}, R"(<Sequence>
      <Inverter name="i1"><a/></Inverter>
      <Inverter name="i2"><AlwaysFailure/></Inverter>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("i1"), Statuses{running});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("i1"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.stored("a()"), idle);  // reset after completion

  Bench s({kSync, R"(<Sequence><Inverter><AlwaysFailure/></Inverter>
                       <Inverter name="skip"><RunOnce><a/></RunOnce></Inverter></Sequence>)"});
  EXPECT_EQ(s.tick(), failure);  // Inverter(a) fails
  EXPECT_EQ(s.of("Inverter"), Statuses{success});
  EXPECT_EQ(s.of("skip"), Statuses{failure});
  EXPECT_EQ(s.tick(), success);
  EXPECT_EQ(s.of("skip"), Statuses{skipped});
}

TEST(NodeKindForceSuccess, TurnsACompletedChildIntoSuccess) {
  Bench b({{{"a", 1, "", "", {"slip"}}}, "<ForceSuccess><a/></ForceSuccess>"});
  b.runner().script_choices({1});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("ForceSuccess"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("ForceSuccess"), Statuses{success});
  EXPECT_FALSE(b.holds("(done-a)"));
  EXPECT_EQ(b.stored("a()"), idle);
}

TEST(NodeKindForceFailure, TurnsACompletedChildIntoFailure) {
  Bench b({{{"a", 1}}, "<ForceFailure><a/></ForceFailure>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("ForceFailure"), Statuses{failure});
  EXPECT_TRUE(b.holds("(done-a)"));
  Bench f({kSync, "<ForceFailure><AlwaysFailure/></ForceFailure>"});
  EXPECT_EQ(f.tick(), failure);
}

// ---------------------------------------------------------------------------------------------
// Repeat (§3.4)

// The compiler's messages for what BT.CPP accepts but the simulator does not run: a blackboard
// count; scripting attributes on a leaf or a control are simulated (§9).
TEST(NodeKindRepeat, ABlackboardCountAndScriptingOnALeafAreExplained) {
  auto message = [](const std::string& tree) {
    try {
      Bench b({kSync, tree});
    } catch (const InputError& e) {
      return to_string(e.where()) + ": " + e.message();
    }
    return std::string("compiled");
  };
  EXPECT_EQ(message(R"(<Repeat num_cycles="{k}"><a/></Repeat>)"),
            "tree.xml:1:84: port `num_cycles` of `Repeat` reads the blackboard entry `k`: "
            "BehaviorTree.CPP reads it when the node starts, but the simulator fixes `num_cycles` "
            "when it compiles the tree and cannot take it from the blackboard; write the number, "
            "e.g. num_cycles=\"3\"");
  EXPECT_EQ(message(R"(<Sequence><a _successIf="x"/></Sequence>)"), "compiled");
  EXPECT_EQ(message(R"(<Sequence _successIf="x"><a/></Sequence>)"), "compiled");
  EXPECT_EQ(message(R"(<Sequence><a to="x"/></Sequence>)"),
            "tree.xml:1:89: `a` has no parameter `to` (it takes none)");
}

TEST(NodeKindRepeat, ASynchronousChildYieldsAfterEveryCycle) {
  const Case setup{kSync, R"(<Repeat num_cycles="3"><a/></Repeat>)"};
  Bench b(setup);
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});

  Bench once(setup);
  EXPECT_EQ(once.tick(), success);
  EXPECT_EQ(once.root_ticks(), 3);
  EXPECT_EQ(once.of("Repeat"), (Statuses{running, running, success}));
  EXPECT_EQ(once.of("a()"), (Statuses{success, success, success}));
  // A new activation starts counting from zero.
  EXPECT_EQ(once.tick(), success);
  EXPECT_EQ(once.of("a()"), (Statuses{success, success, success}));
}

TEST(NodeKindRepeat, AnAsynchronousChildGoesStraightIntoTheNextCycle) {
  Bench b({{{"a", 1}}, R"(<Repeat num_cycles="2"><a/></Repeat>)"});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), (Statuses{success, running}));
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
}

TEST(NodeKindRepeat, MinusOneRepeatsUntilTheChildFails) {
  Bench b({{{"a", 1, "", "", {"slip"}}}, R"(<Repeat num_cycles="-1"><a/></Repeat>)"});
  b.runner().script_choices({0, 0, 1});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), (Statuses{success, running}));
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), (Statuses{success, running}));
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("Repeat"), Statuses{failure});
}

TEST(NodeKindRepeat, ZeroCyclesSucceedsWithoutTickingTheChild) {
  Bench b({kSync, R"(<Repeat num_cycles="0"><a/></Repeat>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.root_ticks(), 1);
}

TEST(NodeKindRepeat, AFailureResetsTheCountAndASkipKeepsIt) {
  Bench b({{{"a", 0, "", "", {"slip"}}}, R"(<Repeat num_cycles="2"><a/></Repeat>)"});
  b.runner().script_choices({0, 1});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), (Statuses{success, failure}));
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), (Statuses{success, success}));

  Bench s({kSync, R"(<Repeat num_cycles="2"><RunOnce><a/></RunOnce></Repeat>)"});
  EXPECT_EQ(s.tick(), skipped);  // cycle 1 succeeds and yields; cycle 2 is skipped
  EXPECT_EQ(s.of("Repeat"), (Statuses{running, skipped}));
  EXPECT_EQ(s.of("RunOnce"), (Statuses{success, skipped}));
  EXPECT_EQ(s.tick(), skipped);  // the count (1) is kept: one more skipped cycle
  EXPECT_EQ(s.of("Repeat"), Statuses{skipped});
}

TEST(NodeKindRepeat, MinusOneOverASynchronousChildNeverReturnsFromTickOnce) {
  Bench b({kSync, R"(<Repeat num_cycles="-1"><AlwaysSuccess/></Repeat>)"});
  EXPECT_EQ(b.tick_exactly_once(), running);  // one cycle per tickExactlyOnce
  EXPECT_THROW(b.tick(), std::runtime_error);
}

// ---------------------------------------------------------------------------------------------
// RetryUntilSuccessful (§3.5)

TEST(NodeKindRetryUntilSuccessful, ASynchronousFailureYieldsAndSuccessEndsTheLoop) {
  Bench b({{{"a", 0, "", "", {"slip"}}},
           R"(<RetryUntilSuccessful num_attempts="3"><a/></RetryUntilSuccessful>)"});
  b.runner().script_choices({1, 1, 0});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
}

TEST(NodeKindRetryUntilSuccessful, GivesUpAfterNumAttempts) {
  Bench b(
      {kSync, R"(<RetryUntilSuccessful num_attempts="2"><AlwaysFailure/></RetryUntilSuccessful>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.root_ticks(), 2);
  EXPECT_EQ(b.of("AlwaysFailure"), (Statuses{failure, failure}));
  EXPECT_EQ(b.of("RetryUntilSuccessful"), (Statuses{running, failure}));
  // The count starts again at the next activation.
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("AlwaysFailure"), (Statuses{failure, failure}));
}

TEST(NodeKindRetryUntilSuccessful, ZeroAttemptsFailsWithoutTickingTheChild) {
  Bench b({kSync, R"(<RetryUntilSuccessful num_attempts="0"><a/></RetryUntilSuccessful>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{});
}

TEST(NodeKindRetryUntilSuccessful, MinusOneRetriesAnAsynchronousChildInTheSameTick) {
  Bench b({{{"a", 1, "", "", {"slip"}}},
           R"(<RetryUntilSuccessful num_attempts="-1"><a/></RetryUntilSuccessful>)"});
  b.runner().script_choices({1, 1, 0});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), (Statuses{failure, running}));
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), (Statuses{failure, running}));
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
}

// ---------------------------------------------------------------------------------------------
// KeepRunningUntilFailure (§3.3)

TEST(NodeKindKeepRunningUntilFailure, SuccessIsRunningWithoutAWakeUp) {
  Bench b(
      {{{"a", 0, "", "", {"slip"}}}, "<KeepRunningUntilFailure><a/></KeepRunningUntilFailure>"});
  b.runner().script_choices({0, 0, 1});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.root_ticks(), 1);  // no wake-up: tickOnce does not re-tick
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
}

TEST(NodeKindKeepRunningUntilFailure, ASkippedChildIsRunning) {
  Bench b({kSync, "<KeepRunningUntilFailure><RunOnce><a/></RunOnce></KeepRunningUntilFailure>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("RunOnce"), Statuses{skipped});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.tick(), running);
}

// ---------------------------------------------------------------------------------------------
// RunOnce (§3.6)

TEST(NodeKindRunOnce, ThenSkipReturnsSkippedFromTheRootForever) {
  Bench b({{{"a", 1}}, "<RunOnce><a/></RunOnce>"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.stored("RunOnce"), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.tick(), skipped);
  EXPECT_EQ(b.of("RunOnce"), Statuses{skipped});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.root_ticks(), 1);
  EXPECT_EQ(b.tick(), skipped);
  EXPECT_EQ(b.of("a()"), Statuses{});
}

TEST(NodeKindRunOnce, ThenSkipFalseRepeatsTheFirstResultWithoutTicking) {
  Bench b({{{"a", 0, "", "", {"slip"}}}, R"(<RunOnce then_skip="false"><a/></RunOnce>)"});
  b.runner().script_choices({1, 0});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_FALSE(b.holds("(done-a)"));
}

TEST(NodeKindRunOnce, AHaltWhileTheChildRunsLetsItStartAgain) {
  Bench b({{{"a", 2}},
           "<ReactiveSequence><flag/><RunOnce><a/></RunOnce></ReactiveSequence>",
           {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.stored("a()"), idle);
  b.runner().fire_event("set_flag()");
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("RunOnce"), Statuses{success});
  EXPECT_EQ(b.tick(), success);  // the condition succeeds, RunOnce skips: not all skipped
  EXPECT_EQ(b.of("RunOnce"), Statuses{skipped});
  EXPECT_EQ(b.of("a()"), Statuses{});
}

// ---------------------------------------------------------------------------------------------
// Timeout (§3.7)

TEST(NodeKindTimeout, HaltsAChildStillRunningAtTheDeadlineAndFailsWithoutTickingIt) {
  // 250 ms at 100 ms per tick: the deadline passes before the fourth tick.
  Bench b({{{"a", 5}}, R"(<Timeout msec="250"><a/></Timeout>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("Timeout"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_FALSE(b.holds("(done-a)"));  // halted: no effects
  // A new activation starts a new timer.
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
}

TEST(NodeKindTimeout, AChildFinishingInTimePassesItsResult) {
  Bench b({{{"a", 2}}, R"(<Timeout msec="500"><a/></Timeout>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
}

TEST(NodeKindTimeout, ZeroMsecNeverTimesOut) {
  Bench b({{{"a", 4}}, R"(<Timeout msec="0"><a/></Timeout>)"});
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
}

// ---------------------------------------------------------------------------------------------
// Delay (§3.8)

TEST(NodeKindDelay, WaitsWithoutTickingTheChildThenRunsItNormally) {
  Bench b({{{"a", 1}}, R"(<Delay delay_msec="200"><a/></Delay>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  // The next activation waits again.
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
}

TEST(NodeKindDelay, ZeroDelayReturnsRunningAndItsWakeUpReTicksWithinTickOnce) {
  const Case setup{kSync, R"(<Delay delay_msec="0"><a/></Delay>)"};
  Bench once(setup);
  EXPECT_EQ(once.tick(), success);
  EXPECT_EQ(once.root_ticks(), 2);
  EXPECT_EQ(once.of("Delay"), (Statuses{running, success}));
  Bench exactly(setup);
  EXPECT_EQ(exactly.tick_exactly_once(), running);
  EXPECT_EQ(exactly.of("a()"), Statuses{});
  EXPECT_EQ(exactly.tick_exactly_once(), success);
}

// ---------------------------------------------------------------------------------------------
// AlwaysSuccess, AlwaysFailure, Sleep (§4)

TEST(NodeKindAlwaysSuccess, ReturnsSuccess) {
  Bench b({kSync, "<AlwaysSuccess/>"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("AlwaysSuccess"), Statuses{success});
  EXPECT_EQ(b.tick(), success);
}

TEST(NodeKindAlwaysFailure, ReturnsFailure) {
  Bench b({kSync, "<AlwaysFailure/>"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("AlwaysFailure"), Statuses{failure});
  EXPECT_EQ(b.tick(), failure);
}

TEST(NodeKindSleep, RunsForMsecRoundedUpToTicks) {
  Bench b({kSync, R"(<Sequence><Sleep msec="150"/><a/></Sequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Sleep"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("Sleep"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{success});

  Bench zero({kSync, R"(<Sleep msec="0"/>)"});
  EXPECT_EQ(zero.tick(), success);
}

// §1.5: a StatefulActionNode ticked again while its completed status was not reset returns it
// without calling onStart. WhileDoElse does not reset its condition while a branch runs.
TEST(NodeKindSleep, ACompletedSleepTickedAgainBeforeAResetReturnsSuccess) {
  Bench b({{{"a", 2}}, R"(<WhileDoElse><Sleep msec="100"/><a/></WhileDoElse>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Sleep"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Sleep"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("Sleep"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
}

TEST(NodeKindSleep, AHaltedSleepStartsAgain) {
  Bench b(
      {kSync, R"(<ReactiveSequence><flag/><Sleep msec="200"/></ReactiveSequence>)", {"(flag)"}});
  EXPECT_EQ(b.tick(), running);
  b.runner().fire_event("clear_flag()");
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.stored("Sleep"), idle);
  b.runner().fire_event("set_flag()");
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
}

// ---------------------------------------------------------------------------------------------
// Scripting (§9): Script, ScriptCondition, the pre/post-condition attributes (§1.1-1.3) and
// Precondition

// The message of the InputError compiling `tree` throws, or "compiled".
std::string compile_message(const std::string& tree) {
  try {
    Bench b({kSync, tree});
  } catch (const InputError& e) {
    return to_string(e.where()) + ": " + e.message();
  }
  return "compiled";
}

// What the first tick of `tree` throws when the tree aborts (bad_logic), with its reason.
std::string abort_message(const std::string& tree) {
  Bench b({kSync, tree});
  b.runner().explain_reasons = true;
  try {
    b.tick();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no abort";
}

TEST(NodeKindScript, AssignsTypedValuesThatAScriptConditionReads) {
  Bench b({kSync, R"(<Sequence>
      <Script code="n := 0"/>
      <Repeat num_cycles="3"><Script code="n += 1"/></Repeat>
      <ScriptCondition code="n == 3"/>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("Script", 1), (Statuses{success, success, success}));
  EXPECT_EQ(b.of("ScriptCondition"), Statuses{success});
  EXPECT_EQ(b.runner().entry("Main:n"), "long 3");
}

TEST(NodeKindScript, AStringAssignedByAScriptIsAnActionsObject) {
  // `target` exists before the script runs: goto's port names it, so `=` is enough.
  Bench b({kSync, R"(<Sequence>
      <Script code="target = 'kit' .. 'chen'"/>
      <goto to="{target}"/>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_TRUE(b.holds("(robot-at kitchen)"));
}

TEST(NodeKindScriptCondition, FalseIsFailureAndARunTimeErrorIsBadLogicWithTheReason) {
  Bench b({kSync, R"(<Fallback><ScriptCondition code="1 > 2"/><a/></Fallback>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("ScriptCondition"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{success});

  EXPECT_EQ(abort_message(R"(<Sequence><Script code="x = 1"/></Sequence>)"),
            "the tree aborted (BehaviorTree.CPP would throw): the script `x = 1` throws: The "
            "blackboard entry [x] doesn't exist, yet. If you want to create a new one, use "
            "the operator [:=] instead of [=]");
  EXPECT_EQ(abort_message(R"(<ScriptCondition code="2"/>)"),
            "the tree aborted (BehaviorTree.CPP would throw): the script `2` gives 2, which "
            "is no boolean: Implicit casting of 2 to bool is not allowed");
  EXPECT_EQ(abort_message(R"(<a _skipIf="y"/>)"),
            "the tree aborted (BehaviorTree.CPP would throw): _skipIf `y` throws: Variable not "
            "found: y");
}

TEST(NodeKindScript, TaskNumbersAreNumbersAndTaskStringsAreStrings) {
  Bench b({kSync,
           R"(<Sequence><Script code="count += 1; label += '!'"/>
                <ScriptCondition code="count == 4 &amp;&amp; label == 'go!'"/></Sequence>)",
           {},
           "",
           R"({"count": 3, "label": "go"})"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.runner().entry("Main:count"), "long 4");
  EXPECT_EQ(b.runner().entry("Main:label"), "std::string 'go!'");
}

TEST(NodeKindScript, SyntaxErrorsAreLoadErrorsAtTheAttribute) {
  EXPECT_EQ(compile_message(R"(<Script code="x :="/>)"),
            "tree.xml:1:84: port `code` of `Script`: the script `x :=` does not parse: Expected "
            "operand at position 4 (got '')");
  EXPECT_EQ(compile_message(R"(<Sequence><a _skipIf="1 +"/></Sequence>)"),
            "tree.xml:1:89: `_skipIf` of `a`: the script `1 +` does not parse: Expected operand "
            "at position 3 (got '')");
  EXPECT_EQ(compile_message(R"(<Precondition if=""><a/></Precondition>)"),
            "tree.xml:1:90: port `if` of `Precondition`: the script `` does not parse: Empty "
            "Script");
  // Item 7 of issue 12: a pre/post attribute on a leaf is the attribute, not a parameter; a
  // misspelt one is named as such.
  EXPECT_EQ(compile_message(R"(<Sequence><a _successIf="true"/></Sequence>)"), "compiled");
  EXPECT_EQ(compile_message(R"(<Sequence><a _sucessIf="true"/></Sequence>)"),
            "tree.xml:1:89: `a`: `_sucessIf` is not an attribute of BehaviorTree.CPP (its "
            "pre/post-condition attributes are _failureIf, _successIf, _skipIf, _while, "
            "_onSuccess, _onFailure, _onHalted, _post)");
}

TEST(NodeKindPreConditions, FailureIfThenSuccessIfThenSkipIfAndTheNodeIsNotTicked) {
  Bench both({kSync, R"(<Sequence><Script code="x := 1"/>
      <a _failureIf="x == 1" _successIf="x == 1"/></Sequence>)"});
  EXPECT_EQ(both.tick(), failure);  // _failureIf is checked first
  EXPECT_EQ(both.of("@scripted"), Statuses{failure});
  EXPECT_EQ(both.of("a()"), Statuses{});
  EXPECT_FALSE(both.holds("(done-a)"));

  Bench success_if({kSync, R"(<Sequence><Script code="x := 1"/>
      <a _successIf="x == 1" _skipIf="true"/><b/></Sequence>)"});
  EXPECT_EQ(success_if.tick(), success);
  EXPECT_EQ(success_if.of("a()"), Statuses{});
  EXPECT_FALSE(success_if.holds("(done-a)"));
  EXPECT_TRUE(success_if.holds("(done-b)"));

  Bench skip({kSync, R"(<Sequence><a _skipIf="true"/><b _while="false"/></Sequence>)"});
  EXPECT_EQ(skip.tick(), skipped);  // every child skipped
  EXPECT_EQ(skip.of("@scripted", 0), Statuses{skipped});
  EXPECT_EQ(skip.of("@scripted", 1), Statuses{skipped});
  EXPECT_FALSE(skip.holds("(done-a)"));
  EXPECT_FALSE(skip.holds("(done-b)"));

  Bench pass({kSync, R"(<Sequence><a _failureIf="false" _while="true"/></Sequence>)"});
  EXPECT_EQ(pass.tick(), success);
  EXPECT_EQ(pass.of("a()"), Statuses{success});
}

// While the node is RUNNING only `_while` is checked; false halts it (running `_onHalted`) and
// returns SKIPPED.
TEST(NodeKindPreConditions, OnlyWhileIsCheckedWhileRunning) {
  Bench b({{{"a"}, {"b", 3}},
           R"(<Sequence><Script code="k := 0; h := 0"/>
      <ReactiveSequence>
        <Script code="k += 1"/>
        <b _skipIf="k &gt;= 2" _while="k &lt; 3" _onHalted="h := 7"/>
      </ReactiveSequence></Sequence>)"});
  EXPECT_EQ(b.tick(), running);  // k = 1: b starts
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);  // k = 2: `_skipIf` is not checked while b runs
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);  // k = 3: `_while` is false: halted, SKIPPED
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.of("@scripted"), Statuses{skipped});
  EXPECT_EQ(b.of("ReactiveSequence"), Statuses{success});
  EXPECT_FALSE(b.holds("(done-b)"));
  EXPECT_EQ(b.runner().entry("Main:h"), "long 7");
}

// Every node with attributes is two nodes on the engine's stack (the decorator and the node):
// a running leaf under 40 of them keeps the whole path, and the depth limit still counts the
// file's levels.
TEST(NodeKindPreConditions, NestedScriptedNodesKeepTheirStack) {
  std::string tree = "<b _post=\"n += 1\"/>";
  for (int i = 0; i < 40; ++i)
    tree = "<Sequence _post=\"n += 1\">" + tree + "</Sequence>";
  Bench b({{{"b", 1}}, "<Sequence><Script code=\"n := 0\"/>" + tree + "</Sequence>"});
  EXPECT_EQ(b.compiled().max_depth, 1 + 2 * 41);  // the root Sequence, then 41 pairs
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.runner().entry("Main:n"), "long 41");
}

TEST(NodeKindPostConditions, OnSuccessOrOnFailureThenPost) {
  Bench ok({kSync, R"(<Sequence><Script code="r := 0"/>
      <a _onSuccess="r = 1" _onFailure="r = 2" _post="r += 10"/></Sequence>)"});
  EXPECT_EQ(ok.tick(), success);
  EXPECT_EQ(ok.runner().entry("Main:r"), "long 11");

  Bench failed({{{"a", 0, "(flag)"}}, R"(<Sequence><Script code="r := 0"/>
      <Fallback><a _onSuccess="r = 1" _onFailure="r = 2" _post="r *= 5"/><AlwaysSuccess/></Fallback>
      </Sequence>)"});
  EXPECT_EQ(failed.tick(), success);
  EXPECT_EQ(failed.of("a()"), Statuses{failure});
  EXPECT_EQ(failed.runner().entry("Main:r"), "long 10");

  // A status given by a pre-condition runs the post-conditions too (executeTick, §1.1).
  Bench pre({kSync, R"(<Sequence><Script code="r := 0"/>
      <a _successIf="true" _onSuccess="r = 3" _post="r += 1"/></Sequence>)"});
  EXPECT_EQ(pre.tick(), success);
  EXPECT_EQ(pre.of("a()"), Statuses{});
  EXPECT_EQ(pre.runner().entry("Main:r"), "long 4");

  // Neither runs while the node is RUNNING.
  Bench running_node({{{"b", 1}}, R"(<Sequence><Script code="r := 0"/>
      <b _onSuccess="r += 1" _post="r += 10"/></Sequence>)"});
  EXPECT_EQ(running_node.tick(), running);
  EXPECT_EQ(running_node.runner().entry("Main:r"), "long 0");
  EXPECT_EQ(running_node.tick(), success);
  EXPECT_EQ(running_node.runner().entry("Main:r"), "long 11");
}

TEST(NodeKindPostConditions, OnHaltedRunsWhenTheParentHaltsTheRunningNode) {
  Bench b({{{"b", 2}}, R"(<Sequence><Script code="h := 0"/>
      <ReactiveFallback><flag/><b _onHalted="h := 7" _post="h := 9"/></ReactiveFallback>
      </Sequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.runner().entry("Main:h"), "long 0");
  b.runner().fire_event("set_flag()");
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("(flag)"), Statuses{success});
  EXPECT_EQ(b.runner().entry("Main:h"), "long 7");  // halted: `_post` does not run
}

TEST(NodeKindPrecondition, ChecksIfOnlyUntilTheChildStarts) {
  Bench b({{{"b", 2}}, R"(<Sequence><Script code="go := 1"/>
      <ReactiveSequence>
        <Script code="go -= 1"/>
        <Precondition if="go &gt;= 0"><b/></Precondition>
      </ReactiveSequence></Sequence>)"});
  EXPECT_EQ(b.tick(), running);  // go = 0: b starts
  EXPECT_EQ(b.tick(), running);  // go = -1: not evaluated again while b runs
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("Precondition"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-b)"));

  Bench otherwise({kSync, R"(<Sequence>
      <Precondition if="false"><a/></Precondition>
      <Precondition if="false" else="SKIPPED"><b/></Precondition>
      <Precondition if="1 == 1" else="SKIPPED"><c/></Precondition>
    </Sequence>)"});
  EXPECT_EQ(otherwise.tick(), failure);  // else defaults to FAILURE
  EXPECT_EQ(otherwise.of("a()"), Statuses{});

  Bench skipping({kSync, R"(<Sequence>
      <Precondition if="false" else="SKIPPED"><b/></Precondition>
      <Precondition if="1 == 1" else="SKIPPED"><c/></Precondition>
    </Sequence>)"});
  EXPECT_EQ(skipping.tick(), success);
  EXPECT_EQ(skipping.of("Precondition", 0), Statuses{skipped});
  EXPECT_FALSE(skipping.holds("(done-b)"));
  EXPECT_TRUE(skipping.holds("(done-c)"));
}

TEST(NodeKindScript, SubTreeScopesAndAutoremap) {
  Bench b({kSync, R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><Sequence>
        <Script code="x := 1"/>
        <SubTree ID="Inner" _autoremap="true"/>
        <SubTree ID="Inner"/>
        <ScriptCondition code="x == 2"/>
      </Sequence></BehaviorTree>
      <BehaviorTree ID="Inner"><Script code="x := 5; x = 2"/></BehaviorTree>
    </root>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.runner().entry("Main:x"), "long 2");     // the remapped instance wrote it
  EXPECT_EQ(b.runner().entry("Inner#2:x"), "long 2");  // the other has its own
}

// ---------------------------------------------------------------------------------------------
// LoopInt, LoopDouble, LoopString, LoopBool (§3.12)

// One element per tick: the child runs with it and the loop returns RUNNING; the tick after
// the last element returns if_empty.
TEST(NodeKindLoop, PopsOneElementPerTickThenReturnsIfEmpty) {
  Bench b({kSync, R"(<Sequence><Script code="sum := 0"/>
      <LoopInt queue="1;2;3" value="{x}"><Script code="sum += x"/></LoopInt></Sequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("LoopInt"), Statuses{running});
  EXPECT_EQ(b.runner().entry("Main:x"), "long 1");
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.runner().entry("Main:sum"), "long 6");
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("Script", 1), Statuses{});  // the empty queue ticks no child
}

TEST(NodeKindLoop, ValuesAreTypedAndAFailingChildFailsTheLoop) {
  Bench d({kSync, R"(<LoopDouble queue="0.5;2" value="{v}"><Script code="w := v"/></LoopDouble>)"});
  EXPECT_EQ(d.tick(), running);
  EXPECT_EQ(d.runner().entry("Main:v"), "double 0.500000");
  Bench s(
      {kSync, R"(<LoopString queue="kitchen;hall" value="{to}"><goto to="{to}"/></LoopString>)"});
  EXPECT_EQ(s.tick(), running);
  EXPECT_TRUE(s.holds("(robot-at kitchen)"));
  EXPECT_EQ(s.tick(), running);
  EXPECT_TRUE(s.holds("(robot-at hall)"));
  EXPECT_EQ(s.tick(), success);
  Bench f({kSync, R"(<LoopBool queue="true;false;true" value="{ok}">
      <ScriptCondition code="ok == 1"/></LoopBool>)"});
  EXPECT_EQ(f.tick(), running);
  EXPECT_EQ(f.tick(), failure);  // the second element fails the child
  EXPECT_EQ(f.tick(), running);  // IDLE again: a fresh copy of the queue
  EXPECT_EQ(f.runner().entry("Main:ok"), "long 1");
  Bench skip(
      {kSync, R"(<Sequence><LoopInt queue="" if_empty="SKIPPED"><a/></LoopInt><b/></Sequence>)"});
  EXPECT_EQ(skip.tick(), success);
  EXPECT_EQ(skip.of("LoopInt"), Statuses{skipped});
}

TEST(NodeKindLoop, ARunningChildKeepsItsElementAndBadQueuesAreLoadErrors) {
  Bench b({{{"b", 1}}, R"(<LoopInt queue="7;8" value="{x}"><b/></LoopInt>)"});
  EXPECT_EQ(b.tick(), running);  // b runs with 7
  EXPECT_EQ(b.tick(), running);  // b finishes; still 7
  EXPECT_EQ(b.runner().entry("Main:x"), "long 7");
  EXPECT_EQ(b.tick(), running);  // b starts with 8
  EXPECT_EQ(b.runner().entry("Main:x"), "long 8");
  EXPECT_EQ(compile_message(R"(<LoopInt queue="1;x"><a/></LoopInt>)"),
            "tree.xml:1:85: `LoopInt`: element `x` of `queue` is not an int");
  EXPECT_EQ(compile_message(R"(<LoopInt queue="{q}"><a/></LoopInt>)"),
            "tree.xml:1:85: `LoopInt`: a queue read from the blackboard entry `q` is not "
            "simulated (the entry would hold a std::deque); write the elements, e.g. "
            "queue=\"1;2;3\"");
}

// ---------------------------------------------------------------------------------------------
// SetBlackboard and UnsetBlackboard (§4)

TEST(NodeKindSetBlackboard, ALiteralIsReadByAnActionThroughItsKey) {
  Bench b({kSync, R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="target"/>
      <goto to="{target}"/>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("SetBlackboard"), Statuses{success});
  EXPECT_EQ(b.of("goto"), Statuses{success});
  EXPECT_TRUE(b.holds("(robot-at kitchen)"));
  EXPECT_FALSE(b.holds("(robot-at hall)"));
}

TEST(NodeKindSetBlackboard, CopiesAnotherEntryAndOverwrites) {
  Bench b({kSync,
           R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="target"/>
      <SetBlackboard value="hall" output_key="other"/>
      <SetBlackboard value="{other}" output_key="target"/>
      <goto to="{target}"/>
    </Sequence>)",
           {},
           "",
           R"({"other": "kitchen"})"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_TRUE(b.holds("(robot-at hall)"));
  EXPECT_FALSE(b.holds("(robot-at kitchen)"));
}

// An entry created untyped when the tree loads (SetBlackboard's `value="{k}"` is AnyTypeAllowed):
// BT.CPP 4.10 stores nothing for a literal written into it and returns SUCCESS (parseString
// has no converter); a second literal write throws. A task value or UnsetBlackboard ends that.
TEST(NodeKindSetBlackboard, ALiteralIntoAnEntryCreatedUntypedStoresNothing) {
  Bench b({kSync, R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="k"/>
      <SetBlackboard value="{k}" output_key="target"/>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("SetBlackboard", 0), Statuses{success});
  EXPECT_EQ(b.of("SetBlackboard", 1), Statuses{failure});  // `k` holds no value to copy

  Bench twice({kSync, R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="k"/>
      <SetBlackboard value="hall" output_key="k"/>
      <SetBlackboard value="{k}" output_key="target"/>
    </Sequence>)"});
  EXPECT_THROW(twice.tick(), std::runtime_error);

  Bench unset({kSync, R"(<Sequence>
      <UnsetBlackboard key="k"/>
      <SetBlackboard value="kitchen" output_key="k"/>
      <SetBlackboard value="{k}" output_key="target"/>
      <goto to="{target}"/>
    </Sequence>)"});
  EXPECT_EQ(unset.tick(), success);
  EXPECT_TRUE(unset.holds("(robot-at kitchen)"));

  // A value from the task types the entry: CopiesAnotherEntryAndOverwrites writes `other`.
}

TEST(NodeKindSetBlackboard, TheTaskBlackboardGivesInitialValues) {
  Bench b({kSync, R"(<goto to="{target}"/>)", {}, "", R"({"target": "hall"})"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_TRUE(b.holds("(robot-at hall)"));
}

TEST(NodeKindSetBlackboard, AnActionReadingAnEntryWithoutValueFails) {
  Bench b({kSync, R"(<goto to="{target}"/>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_FALSE(b.holds("(robot-at hall)"));
  EXPECT_FALSE(b.holds("(robot-at kitchen)"));
}

// §4: copying an entry that holds no value ("empty value") returns FAILURE.
TEST(NodeKindSetBlackboard, CopyingAnEntryWithoutValueFails) {
  Bench b({kSync, R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="target"/>
      <SetBlackboard value="{nothing}" output_key="target"/>
      <goto to="{target}"/>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("SetBlackboard", 1), Statuses{failure});
  EXPECT_EQ(b.of("goto"), Statuses{});
}

TEST(NodeKindUnsetBlackboard, RemovesTheEntry) {
  Bench b({kSync, R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="target"/>
      <UnsetBlackboard key="target"/>
      <goto to="{target}"/>
    </Sequence>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("UnsetBlackboard"), Statuses{success});
  EXPECT_EQ(b.of("goto"), Statuses{failure});
  EXPECT_FALSE(b.holds("(robot-at kitchen)"));
}

TEST(NodeKindUnsetBlackboard, UnsettingAMissingEntrySucceeds) {
  Bench b({kSync, R"(<UnsetBlackboard key="never"/>)"});
  EXPECT_EQ(b.tick(), success);
}

// ---------------------------------------------------------------------------------------------
// SubTree (§3.11)

std::string with_subtree(const std::string& main, const std::string& sub) {
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + main +
         R"(</BehaviorTree><BehaviorTree ID="Go">)" + sub + "</BehaviorTree></root>";
}

TEST(NodeKindSubTree, ALiteralRemapIsTheSubtreesOwnEntry) {
  Bench b({kSync, with_subtree(R"(<SubTree ID="Go" dest="kitchen"/>)", R"(<goto to="{dest}"/>)")});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("SubTree Go"), Statuses{success});
  EXPECT_TRUE(b.holds("(robot-at kitchen)"));
}

TEST(NodeKindSubTree, AKeyRemapAliasesTheParentEntryBothWays) {
  Bench b({kSync, with_subtree(R"(<Sequence>
        <SetBlackboard value="hall" output_key="where"/>
        <SubTree ID="Go" dest="{where}" out="{result}"/>
        <goto to="{result}"/>
      </Sequence>)",
                               R"(<Sequence>
        <goto to="{dest}"/>
        <SetBlackboard value="kitchen" output_key="out"/>
      </Sequence>)")});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("goto", 0), Statuses{success});
  EXPECT_EQ(b.of("goto", 1), Statuses{success});
  EXPECT_TRUE(b.holds("(robot-at hall)"));
  EXPECT_TRUE(b.holds("(robot-at kitchen)"));
}

TEST(NodeKindSubTree, AutoremapSharesUnmappedKeysAndWithoutItTheyArePrivate) {
  const std::string sub = R"(<goto to="{where}"/>)";
  const std::string main_auto = R"(<Sequence>
      <SetBlackboard value="hall" output_key="where"/>
      <SubTree ID="Go" _autoremap="true"/>
    </Sequence>)";
  Bench autoremap({kSync, with_subtree(main_auto, sub)});
  EXPECT_EQ(autoremap.tick(), success);
  EXPECT_TRUE(autoremap.holds("(robot-at hall)"));

  const std::string main_private = R"(<Sequence>
      <SetBlackboard value="hall" output_key="where"/>
      <SubTree ID="Go"/>
    </Sequence>)";
  Bench isolated({kSync, with_subtree(main_private, sub)});
  EXPECT_EQ(isolated.tick(), failure);
  EXPECT_EQ(isolated.of("SubTree Go"), Statuses{failure});
  EXPECT_FALSE(isolated.holds("(robot-at hall)"));
}

// §3.11 step 5: with _autoremap, keys starting with `_` stay private to the subtree; `@key`
// is always the root blackboard's entry.
TEST(NodeKindSubTree, AutoremapSkipsUnderscoreKeysAndAtKeysReachTheRoot) {
  const std::string main_tree = R"(<Sequence>
      <SetBlackboard value="hall" output_key="_where"/>
      <SubTree ID="Go" _autoremap="true"/>
    </Sequence>)";
  Bench underscore({kSync, with_subtree(main_tree, R"(<goto to="{_where}"/>)")});
  EXPECT_EQ(underscore.tick(), failure);
  EXPECT_FALSE(underscore.holds("(robot-at hall)"));

  const std::string isolated = R"(<Sequence>
      <SetBlackboard value="kitchen" output_key="where"/>
      <SubTree ID="Go"/>
    </Sequence>)";
  Bench at_key({kSync, with_subtree(isolated, R"(<goto to="{@where}"/>)")});
  EXPECT_EQ(at_key.tick(), success);
  EXPECT_TRUE(at_key.holds("(robot-at kitchen)"));
}

TEST(NodeKindSetBlackboard, AnOutputKeyReadFromTheBlackboardIsRefused) {
  try {
    Bench b({kSync, R"(<SetBlackboard value="hall" output_key="{where}"/>)"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 104);  // the `output_key` attribute
    EXPECT_EQ(e.message(),
              "SetBlackboard: output_key `{where}` takes the entry's name from the blackboard, "
              "which the simulator does not support; write the entry name itself, e.g. "
              "output_key=\"where\"");
  }
}

TEST(NodeKindSubTree, PassesRunningThroughAndEachInstanceHasItsOwnMemory) {
  Bench b({{{"a", 1}},
           with_subtree(R"(<Sequence>
        <SubTree ID="Go" name="first"/><SubTree ID="Go" name="second"/>
      </Sequence>)",
                        "<SequenceWithMemory><a/><AlwaysSuccess/></SequenceWithMemory>")});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("SubTree Go", 0), Statuses{running});
  EXPECT_EQ(b.of("a()", 0), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("SubTree Go", 0), Statuses{success});
  EXPECT_EQ(b.of("a()", 1), Statuses{running});
  EXPECT_EQ(b.stored("SubTree Go", 0), success);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("SubTree Go", 1), Statuses{success});
}

// ---------------------------------------------------------------------------------------------
// The other subtle cases of §6

// §1.6 / §6.6: a control that returns SKIPPED stays stored as RUNNING; its parent's reset later
// halts it.
TEST(NodeKindSubtle, AControlReturningSkippedStaysRunningUntilItsParentResetsIt) {
  Bench b({{{"a"}, {"b", 1}},
           R"(<Sequence name="outer"><Sequence name="inner"><RunOnce><a/></RunOnce></Sequence>
               <b/></Sequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("inner"), Statuses{success});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("inner"), Statuses{skipped});
  EXPECT_EQ(b.stored("inner"), running);
  EXPECT_EQ(b.stored("RunOnce"), idle);
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.stored("inner"), idle);
}

// §1.8: a root returning SKIPPED is returned and not reset, so a root control stays RUNNING.
TEST(NodeKindSubtle, ARootReturningSkippedIsNotReset) {
  Bench b({kSync, "<Sequence><RunOnce><a/></RunOnce></Sequence>"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.stored("Sequence"), idle);
  EXPECT_EQ(b.tick(), skipped);
  EXPECT_EQ(b.stored("Sequence"), running);
}

// §1.8 / §6.12: a wake-up emitted in a tick that ends the tree stays latched, so the next
// tickOnce whose first root tick returns RUNNING re-ticks at once.
TEST(NodeKindSubtle, AWakeUpFromAFinishedTickStaysLatched) {
  Bench b({{{"a", 1}}, R"(<Sequence>
      <RunOnce><Parallel><AsyncSequence><AlwaysSuccess/><AlwaysSuccess/></AsyncSequence>
                         <AlwaysFailure/></Parallel></RunOnce>
      <a/>
    </Sequence>)"});
  // RunOnce(Parallel): the AsyncSequence yields (wake-up), AlwaysFailure fails the Parallel.
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.root_ticks(), 1);
  // RunOnce skips, a starts (RUNNING); the latched signal re-ticks the root once.
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.root_ticks(), 2);
  EXPECT_EQ(b.of("a()"), (Statuses{running, running}));
}

// A wake-up loop that never leaves tickOnce (Repeat -1 over a synchronous child): the simulator
// sees the run repeat itself and calls it stuck.
TEST(NodeKindSubtle, AWakeUpLoopInsideOneTickOnceIsStuck) {
  for (const std::string tree : {R"(<Repeat num_cycles="-1"><AlwaysSuccess/></Repeat>)",
                                 R"(<RetryUntilSuccessful num_attempts="-1"><AlwaysFailure/>
                                    </RetryUntilSuccessful>)"}) {
    Bench b({kSync, tree, {}, "(done-a)"});
    SimulationOptions options;
    options.threads = 1;
    const SimulationResult result = simulate(b.compiled(), options);
    EXPECT_EQ(result.verdict, Verdict::stuck) << tree;
    EXPECT_EQ(result.counts[static_cast<int>(Verdict::stuck)], 1u) << tree;
  }
}

// A root can return SKIPPED: Repeat's second cycle ticks a RunOnce that has run. The run is
// over and nothing failed, so the goal decides (docs/simulation.md): good or unreachable.
TEST(NodeKindSubtle, ARootReturningSkippedIsJudgedByTheGoal) {
  const std::string tree = R"(<Repeat num_cycles="2"><RunOnce><a/></RunOnce></Repeat>)";
  SimulationOptions options;
  options.threads = 1;
  {
    Bench b({kSync, tree, {}, "(done-a)"});
    EXPECT_EQ(b.tick(), skipped);
    EXPECT_EQ(b.of("a()"), Statuses{success});
    EXPECT_EQ(simulate(b.compiled(), options).verdict, Verdict::good);
  }
  Bench b({kSync, tree, {}, "(flag)"});
  const SimulationResult result = simulate(b.compiled(), options);
  EXPECT_EQ(result.verdict, Verdict::unreachable);
  ASSERT_EQ(result.counterexamples.size(), 1u);
  EXPECT_EQ(result.counterexamples[0].reason,
            "the root returned SKIPPED but the goal does not hold: `(flag)` is false");
}

TEST(NodeKindSubtle, KeepRunningUntilFailureOverASuccessIsStuckAcrossTicks) {
  Bench b({kSync, "<KeepRunningUntilFailure><a/></KeepRunningUntilFailure>", {}, "(done-a)"});
  SimulationOptions options;
  options.threads = 1;
  EXPECT_EQ(simulate(b.compiled(), options).verdict, Verdict::stuck);
}

// ReplanTasks (the TAMP paper's task-level recovery, src/sim/tamp_nodes.cpp): compiled without a
// replanning table (CompileOptions::replan, which check::run_check supplies; tests/test_replan.cpp)
// it fails at once and changes nothing; a Fallback after it goes on to its next child.
TEST(NodeKindReplanTasks, FailsAtOnceAndChangesNothing) {
  Bench b({kSync, "<Fallback><ReplanTasks/><a/></Fallback>"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("ReplanTasks"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_TRUE(b.holds("(done-a)"));
  EXPECT_FALSE(b.holds("(done-b)"));
}

// ---------------------------------------------------------------------------------------------
// Switch2 ... Switch6 (§2.10)

TEST(NodeKindSwitch, TicksTheChildOfTheFirstMatchingCaseElseTheLast) {
  const std::string tree =
      R"(<Switch3 variable="{mode}" case_1="walk" case_2="3" case_3="run"><a/><b/><c/><goto to="hall"/></Switch3>)";
  Bench walk({kSync, tree, {}, "", R"({"mode": "walk"})"});
  EXPECT_EQ(walk.tick(), success);
  EXPECT_EQ(walk.of("a()"), Statuses{success});
  EXPECT_EQ(walk.of("b()"), Statuses{});
  // "3.0" equals case "3" as a number; "03" as an integer.
  Bench three({kSync, tree, {}, "", R"({"mode": "3.0"})"});
  EXPECT_EQ(three.tick(), success);
  EXPECT_EQ(three.of("b()"), Statuses{success});
  Bench other({kSync, tree, {}, "", R"({"mode": "fly"})"});
  EXPECT_EQ(other.tick(), success);
  EXPECT_EQ(other.of("a()"), Statuses{});
  EXPECT_TRUE(other.holds("(robot-at hall)"));
  // No value at all: the default child.
  Bench unset({kSync, tree});
  EXPECT_EQ(unset.tick(), success);
  EXPECT_TRUE(unset.holds("(robot-at hall)"));
}

TEST(NodeKindSwitch, ARunningChildKeepsItRunningAndItNeedsNPlusOneChildren) {
  Bench b(
      {{{"a", 3}, {"b", 1}},
       R"(<Sequence><Switch2 variable="{mode}" case_1="one" case_2="two"><a/><b/><AlwaysFailure/></Switch2></Sequence>)",
       {},
       "",
       R"({"mode": "one"})"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.stored("Switch2"), running);
  EXPECT_THROW(Bench({kSync, R"(<Switch2 variable="x" case_1="x"><a/><b/></Switch2>)"}),
               InputError);  // needs 3 children
}

TEST(NodeKindSwitch, AChangedVariableHaltsTheRunningChild) {
  // The first child sets mode from next (one), then next to two: mode is two from tick 2.
  Bench b(
      {{{"a", 3}, {"b", 1}},
       R"(<ReactiveSequence><Sequence><SetBlackboard output_key="mode" value="{next}"/><SetBlackboard output_key="next" value="two"/></Sequence><Switch2 variable="{mode}" case_1="one" case_2="two"><a/><b/><AlwaysFailure/></Switch2></ReactiveSequence>)",
       {},
       "",
       R"({"next": "one"})"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);  // mode is "two" now: a is halted, b starts
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.stored("a()"), idle);
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_FALSE(b.holds("(done-a)"));
}

// ---------------------------------------------------------------------------------------------
// Nav2's controls and decorators (§8; src/sim/nav2_nodes.cpp). `(flag)` and its events are not
// used: every world here is deterministic.
// ---------------------------------------------------------------------------------------------
// SkipUnlessUpdated, WaitValueUpdate, WasEntryUpdated (section 3.10): an entry's sequence id
// against the one the node saw last.

TEST(NodeKindEntryUpdated, AnEntryCreatedAtLoadIsNotUpdatedUntilWritten) {
  // `x` exists from the load (SetBlackboard's port names it) with sequence id 0: the first
  // SkipUnlessUpdated skips; after the write the second one ticks its child.
  Bench b({kSync, R"(<Sequence><SkipUnlessUpdated entry="{x}"><a/></SkipUnlessUpdated>
      <SetBlackboard output_key="x" value="1"/>
      <SkipUnlessUpdated entry="{x}" name="second"><b/></SkipUnlessUpdated></Sequence>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("SkipUnlessUpdated"), Statuses{skipped});
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("second"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  // Next tickOnce: each SkipUnlessUpdated sees the write made since its last look (writing
  // the same value again is an update: Blackboard::set moves the sequence id).
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
}

TEST(NodeKindEntryUpdated, WasEntryUpdatedSeesTheApplicationsValueOnce) {
  // The task sets `x` (sequence id 1): the first look is an update, the second is not.
  Bench b(
      {kSync, R"(<Sequence><WasEntryUpdated entry="{x}"/><a/></Sequence>)", {}, "", R"({"x": 3})"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("WasEntryUpdated"), Statuses{success});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("WasEntryUpdated"), Statuses{failure});
  EXPECT_EQ(b.of("a()"), Statuses{});
}

TEST(NodeKindEntryUpdated, AMissingEntryIsNeverUpdated) {
  // Nothing creates `y`: getEntry() finds nothing, every look fails.
  Bench b({kSync, R"(<WasEntryUpdated entry="y"/>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.tick(), failure);
}

TEST(NodeKindEntryUpdated, WaitValueUpdateRunsUntilTheEntryIsWritten) {
  Bench b({kSync, R"(<Parallel success_count="2" failure_count="1">
      <WaitValueUpdate entry="{x}"><a/></WaitValueUpdate>
      <Sequence><Sleep msec="100"/><SetBlackboard output_key="x" value="go"/></Sequence>
    </Parallel>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("WaitValueUpdate"), Statuses{running});
  EXPECT_EQ(b.tick(), running);  // it looked before the write of this tick
  EXPECT_EQ(b.of("WaitValueUpdate"), Statuses{running});
  EXPECT_EQ(b.of("SetBlackboard"), Statuses{success});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
}

TEST(NodeKindEntryUpdated, ARunningChildIsTickedAgainWithoutLooking) {
  // still_executing_child_: b runs 2 ticks, and the decorator does not look meanwhile.
  Bench b({{{"a"}, {"b", 1}}, R"(<Sequence><SetBlackboard output_key="x" value="1"/>
      <SkipUnlessUpdated entry="{x}"><b/></SkipUnlessUpdated></Sequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("b()"), Statuses{success});
}

TEST(NodeKindEntryUpdated, WaitingForAnEntryNothingWritesIsStuck) {
  Bench b({kSync, R"(<WaitValueUpdate entry="{x}"><a/></WaitValueUpdate>)", {}, "(done-a)"});
  SimulationOptions options;
  options.threads = 1;
  EXPECT_EQ(simulate(b.compiled(), options).verdict, Verdict::stuck);
}

namespace nav2 {

TEST(NodeKindPipelineSequence, ReTicksEarlierChildrenWhileALaterOneRuns) {
  // a runs 3 ticks, b 1 tick: pipeline_sequence.cpp's table, A RUNNING then B.
  Bench b({{{"a", 0}, {"b", 2}}, R"(<PipelineSequence><a/><b/></PipelineSequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  // a is ticked again (and succeeds again) before b goes on.
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.stored("b()"), idle);  // halted by the wrap-up
}

TEST(NodeKindPipelineSequence, AnEarlierRunningChildDoesNotStopTheLaterOnes) {
  // a (3 ticks) runs first; once b has run, a RUNNING a lets the pipeline go on to b.
  Bench b(
      {{{"a", 3}, {"b", 5}},
       R"(<PipelineSequence><RetryUntilSuccessful num_attempts="-1"><a/></RetryUntilSuccessful><b/></PipelineSequence>)"});
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.of("b()"), Statuses{});
  EXPECT_EQ(b.tick(), running);  // a succeeds, b starts
  EXPECT_EQ(b.of("b()"), Statuses{running});
}

TEST(NodeKindPipelineSequence, AFailureHaltsEveryChild) {
  Bench b({{{"a", 2}, {"b", 0, "(flag)"}}, R"(<PipelineSequence><a/><b/></PipelineSequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("b()"), Statuses{failure});
  EXPECT_EQ(b.stored("a()"), idle);
}

TEST(NodeKindRecoveryNode, RetriesTheFirstChildAfterEachSuccessfulRecovery) {
  // a needs (flag), which never holds; the recovery r succeeds: 2 retries, then FAILURE.
  Bench b({{{"a", 0, "(flag)"}, {"r"}},
           R"(<RecoveryNode number_of_retries="2"><a/><r/></RecoveryNode>)"});
  EXPECT_EQ(b.tick(), failure);
  EXPECT_EQ(b.of("a()"), (Statuses{failure, failure, failure}));
  EXPECT_EQ(b.of("r()"), (Statuses{success, success}));
}

TEST(NodeKindRecoveryNode, SucceedsWhenTheRecoveryFixesTheFirstChild) {
  Bench b(
      {{{"a", 0, "(flag)"}, {"r", 1, "", "(flag)"}}, R"(<RecoveryNode><a/><r/></RecoveryNode>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("r()"), Statuses{running});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("r()"), Statuses{success});
  EXPECT_EQ(b.of("a()"), Statuses{success});
}

TEST(NodeKindRecoveryNode, AFailingRecoveryFailsAtOnceAndZeroRetriesNeverRecover) {
  Bench failing({{{"a", 0, "(flag)"}, {"r", 0, "(flag)"}},
                 R"(<RecoveryNode number_of_retries="5"><a/><r/></RecoveryNode>)"});
  EXPECT_EQ(failing.tick(), failure);
  EXPECT_EQ(failing.of("r()"), Statuses{failure});
  Bench zero({{{"a", 0, "(flag)"}, {"r"}},
              R"(<RecoveryNode number_of_retries="0"><a/><r/></RecoveryNode>)"});
  EXPECT_EQ(zero.tick(), failure);
  EXPECT_EQ(zero.of("r()"), Statuses{});
  EXPECT_THROW(Bench({kSync, R"(<RecoveryNode><a/></RecoveryNode>)"}), InputError);
}

TEST(NodeKindRoundRobin, StartsEachActivationAtTheChildAfterTheLastSuccess) {
  Bench b({kSync, R"(<RoundRobin><a/><b/><c/></RoundRobin>)"});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("c()"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{success});
}

TEST(NodeKindRoundRobin, FailuresMoveOnAndAllFailingIsFailure) {
  Bench b({{{"a", 0, "(flag)"}, {"b"}, {"c", 0, "(flag)"}},
           R"(<RoundRobin><a/><b/><c/></RoundRobin>)"});
  EXPECT_EQ(b.tick_exactly_once(), success);
  EXPECT_EQ(b.of("a()"), Statuses{failure});
  EXPECT_EQ(b.of("b()"), Statuses{success});
  Bench none({{{"a", 0, "(flag)"}, {"b", 0, "(flag)"}}, R"(<RoundRobin><a/><b/></RoundRobin>)"});
  EXPECT_EQ(none.tick_exactly_once(), failure);
  EXPECT_EQ(none.of("a()"), Statuses{failure});
  EXPECT_EQ(none.of("b()"), Statuses{failure});
}

// Under a PipelineSequence whose last child `z` keeps running, as in Nav2's trees: the
// controllers are not halted between ticks. `ticked` lists the ticks (1-based) at which `a()`
// returned something.
std::vector<int> ticks_of_a(Bench& b, int ticks) {
  std::vector<int> out;
  for (int i = 1; i <= ticks; ++i) {
    EXPECT_EQ(b.tick(), running);
    if (!b.of("a()").empty()) out.push_back(i);
  }
  return out;
}

TEST(NodeKindRateController, TicksTheChildOncePerPeriodAndRunsMeanwhile) {
  // hz=5 at 100 ms per tick: a period of 2 ticks from each SUCCESS.
  Bench b(
      {{{"a"}, {"z", 50}},
       R"(<PipelineSequence><RateController hz="5"><a/></RateController><z/></PipelineSequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("RateController"), Statuses{success});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("RateController"), Statuses{running});  // its own status, set on tick
  EXPECT_EQ(b.of("z()"), Statuses{running});             // the pipeline goes on
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(ticks_of_a(b, 4), (std::vector<int>{2, 4}));  // ticks 5 and 7
}

TEST(NodeKindRateController, ARunningChildIsTickedEveryTick) {
  Bench b({{{"a", 3}}, R"(<RateController hz="1"><a/></RateController>)"});
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(b.tick(), running);
    EXPECT_EQ(b.of("a()"), Statuses{running});
  }
  EXPECT_EQ(b.tick(), success);
  EXPECT_THROW(Bench({kSync, R"(<RateController hz="0"><a/></RateController>)"}), InputError);
}

TEST(NodeKindDistanceController, ADistanceIsTheTimeTheSimulatedRobotTakesToDriveIt) {
  // 0.05 m at 0.25 m/s: 0.2 s, 2 ticks; 0.1 m: 4 ticks.
  Bench near(
      {{{"a"}, {"z", 50}},
       R"(<PipelineSequence><DistanceController distance="0.05"><a/></DistanceController><z/></PipelineSequence>)"});
  EXPECT_EQ(ticks_of_a(near, 7), (std::vector<int>{1, 3, 5, 7}));
  Bench far(
      {{{"a"}, {"z", 50}},
       R"(<PipelineSequence><DistanceController distance="0.1"><a/></DistanceController><z/></PipelineSequence>)"});
  EXPECT_EQ(ticks_of_a(far, 9), (std::vector<int>{1, 5, 9}));
}

TEST(NodeKindSpeedController, FirstPeriodFromMaxRateThenFromTheSimulatedSpeed) {
  // max_rate 5 Hz: 2 ticks first; then 0.25 m/s of 0..0.5 m/s gives 2.5 + 2.5 * 0.5 = 3.75 Hz,
  // 0.267 s, 3 ticks, counted from the tick at which the period passed.
  Bench b(
      {{{"a"}, {"z", 50}},
       R"(<PipelineSequence><SpeedController min_rate="2.5" max_rate="5"><a/></SpeedController><z/></PipelineSequence>)"});
  EXPECT_EQ(ticks_of_a(b, 9), (std::vector<int>{1, 3, 6, 9}));
  EXPECT_THROW(Bench({kSync, R"(<SpeedController min_rate="0"><a/></SpeedController>)"}),
               InputError);
}

TEST(NodeKindGoalUpdatedController, TicksTheChildAgainOnlyWhenTheGoalEntryChanges) {
  Bench b({{{"a"}, {"b"}, {"z", 50}},
           R"(<PipelineSequence>
      <GoalUpdatedController><a/></GoalUpdatedController>
      <GoalUpdater input_goal="kitchen" output_goal="{goal}"><b/></GoalUpdater>
      <z/></PipelineSequence>)",
           {},
           "",
           R"({"goal": "hall"})"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("b()"), Statuses{success});  // writes goal = kitchen
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});  // the goal changed
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{});  // unchanged: RUNNING without the child
  EXPECT_EQ(b.of("GoalUpdatedController"), Statuses{running});
}

TEST(NodeKindSingleTrigger, TicksTheChildUntilItCompletesThenFails) {
  Bench b({{{"a", 1}, {"z", 50}},
           R"(<PipelineSequence><SingleTrigger><a/></SingleTrigger><z/></PipelineSequence>)"});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{running});
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("SingleTrigger"), Statuses{success});
  EXPECT_EQ(b.tick(), failure);  // triggered once: FAILURE, the pipeline fails and halts it
  EXPECT_EQ(b.of("a()"), Statuses{});
  EXPECT_EQ(b.of("SingleTrigger"), Statuses{failure});
  // Reset to IDLE (not halted: it was not RUNNING), it may trigger again. Its child was never
  // reset (Nav2's SingleTrigger does not reset it, and PipelineSequence resets only its own
  // children), so the durative `a` returns its stored SUCCESS without starting over, as
  // BT.CPP's StatefulActionNode::tick() does for a node that is not IDLE.
  EXPECT_EQ(b.tick(), running);
  EXPECT_EQ(b.of("a()"), Statuses{success});
  EXPECT_EQ(b.of("SingleTrigger"), Statuses{success});
}

TEST(NodeKindPathExpiringTimer, FailsOnTheFirstTickThenSucceedsOncePerPeriod) {
  Bench b(
      {kSync,
       R"(<Repeat num_cycles="-1"><ForceSuccess><PathExpiringTimer seconds="0.2"/></ForceSuccess></Repeat>)"});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("PathExpiringTimer"), Statuses{failure});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("PathExpiringTimer"), Statuses{failure});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("PathExpiringTimer"), Statuses{success});
  EXPECT_EQ(b.tick_exactly_once(), running);
  EXPECT_EQ(b.of("PathExpiringTimer"), Statuses{failure});
}

TEST(NodeKindPathLongerOnApproach, SucceedsWithoutTickingItsChild) {
  Bench b({kSync, R"(<PathLongerOnApproach path="{path}"><a/></PathLongerOnApproach>)"});
  EXPECT_EQ(b.tick(), success);
  EXPECT_EQ(b.of("a()"), Statuses{});
}

}  // namespace nav2

}  // namespace
}  // namespace btcheck::sim
