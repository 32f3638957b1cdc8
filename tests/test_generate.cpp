// `btcheck generate` (plan -> behaviour tree, docs/generate.md): the checked-in trees of
// domains/tamp are exactly what the generator writes, they lint clean under --profile tamp, the
// domain format's recovery and decomposition, and the `TP` rules' fixtures
// (fixtures/verify/tamp/, each ending with `<!-- expect: TP002@8 -->`).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/plan/generate.hpp"
#include "btcheck/plan/planner.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/verify.hpp"
#include "cli_test_support.hpp"
#include "input_error_text.hpp"
#include "plan_instances.hpp"

namespace {

namespace fs = std::filesystem;
using namespace btcheck;
using btcheck::testing::input_error_text;
using btcheck::testing::run_cli;

const std::string kSource = BTCHECK_SOURCE_DIR;
const std::string kTamp = kSource + "/domains/tamp/";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Generated {
  domain::DomainAndTask loaded;
  std::vector<domain::GroundAtom> nominal;
  plan::PlanResult plan;
};

Generated plan_for(const std::string& domain, const std::string& task) {
  Generated g{domain::load_domain_and_task(domain, task), {}, {}};
  g.nominal = plan::nominal_initial_state(g.loaded.domain, g.loaded.task);
  plan::PlanOptions options;
  options.initial_state = g.nominal;
  g.plan = plan::find_plan(g.loaded.domain, g.loaded.task, options);
  return g;
}

plan::GeneratedTrees generate(const Generated& g, plan::TreeStyle style) {
  return plan::generate_trees(g.loaded.domain, g.loaded.task, g.nominal, g.plan.steps, style);
}

struct WorldTask {
  std::string world;
  std::string task;
};

const std::vector<WorldTask> kGenerated = {{"pick_place", "place_one"},
                                           {"pick_place", "place_two"},
                                           {"bartender", "full_order"},
                                           {"bartender", "gin_and_tonic"}};

}  // namespace

TEST(Generate, TheCheckedInTreesAreWhatTheGeneratorWrites) {
  for (const auto& [world, task] : kGenerated) {
    const Generated g =
        plan_for(kTamp + world + "/domain.json", kTamp + world + "/tasks/" + task + ".json");
    ASSERT_EQ(g.plan.status, plan::PlanStatus::solved) << task;
    const std::string dir = kTamp + world + "/generated/" + task + "/";
    std::set<std::string> written;
    for (auto style : {plan::TreeStyle::tamp, plan::TreeStyle::sequence, plan::TreeStyle::ppa}) {
      for (const auto& file : generate(g, style).files) {
        written.insert(file.name);
        EXPECT_TRUE(read(dir + file.name) == file.text)
            << dir + file.name << " differs from what btcheck generate writes:\n"
            << file.text;
      }
    }
    std::set<std::string> present;
    for (const auto& entry : fs::directory_iterator(dir))
      present.insert(entry.path().filename().string());
    EXPECT_EQ(present, written) << dir;
  }
}

TEST(Generate, TheTaskLevelFileIsTheSameForEveryProblem) {
  const std::string first = read(kTamp + "pick_place/generated/place_one/task_level.xml");
  for (const auto& [world, task] : kGenerated)
    EXPECT_TRUE(read(kTamp + world + "/generated/" + task + "/task_level.xml") == first) << task;
  EXPECT_NE(first.find("<include path=\"execute_action_plan.xml\"/>"), std::string::npos);
}

TEST(Generate, NominalStateTakesEachOneOfGroupsFirstAtomAndGeometricUnknownsAsTrue) {
  const Generated g =
      plan_for(kTamp + "bartender/domain.json", kTamp + "bartender/tasks/full_order.json");
  std::vector<std::string> atoms;
  for (const auto& a : g.nominal)
    atoms.push_back(domain::to_string(a));
  EXPECT_EQ(atoms, (std::vector<std::string>{"(drink-at gin shelf)", "(pose-valid gin)",
                                             "(robot-at bar)"}));
  ASSERT_EQ(g.plan.status, plan::PlanStatus::solved);
  std::vector<std::string> steps;
  for (const auto& s : g.plan.steps)
    steps.push_back(s.text);
  EXPECT_EQ(steps, (std::vector<std::string>{"(go_to shelf)", "(pick gin)", "(go_to bar)",
                                             "(serve gin)"}));
}

TEST(Generate, SequenceIsThePlanAsOneSequence) {
  const Generated g =
      plan_for(kTamp + "pick_place/domain.json", kTamp + "pick_place/tasks/place_one.json");
  const auto trees = generate(g, plan::TreeStyle::sequence);
  ASSERT_EQ(trees.files.size(), 1u);
  EXPECT_EQ(trees.files[0].name, "sequence.xml");
  EXPECT_EQ(trees.files[0].text,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">\n"
            "  <!-- written by btcheck generate, style sequence, for task `place_one` of domain "
            "`tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm b) (place cube b) "
            "-->\n"
            "  <BehaviorTree ID=\"MainTree\">\n"
            "    <Sequence>\n"
            "      <move_arm region=\"a\"/>\n"
            "      <pick obj=\"cube\" region=\"a\"/>\n"
            "      <move_arm region=\"b\"/>\n"
            "      <place obj=\"cube\" region=\"b\"/>\n"
            "    </Sequence>\n"
            "  </BehaviorTree>\n"
            "</root>\n");
}

TEST(Generate, TampFilesAreSeparateAndTheStructureOfThePaper) {
  const Generated g =
      plan_for(kTamp + "pick_place/domain.json", kTamp + "pick_place/tasks/place_one.json");
  const auto trees = generate(g, plan::TreeStyle::tamp);
  std::vector<std::string> names;
  for (const auto& f : trees.files)
    names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"task_level.xml", "execute_action_plan.xml",
                                             "move_arm_behavior.xml", "pick_behavior.xml",
                                             "place_behavior.xml"}));
  const std::string& plan_file = trees.files[1].text;
  EXPECT_NE(plan_file.find("<SubTree ID=\"move_arm_behavior\" name=\"move_arm_3\" region=\"b\"/>"),
            std::string::npos)
      << plan_file;
  // The Task Level pre-condition is what the plan takes from the initial state, without the
  // geometric grasp pose and without the arm's start, which no step needs.
  EXPECT_NE(plan_file.find("  <BehaviorTree ID=\"InitialStateHolds\">\n"
                           "    <Sequence>\n"
                           "      <object_at obj=\"cube\" region=\"a\"/>\n"
                           "      <hand_is_empty/>\n"
                           "    </Sequence>\n"),
            std::string::npos)
      << plan_file;
  // place's post-condition is what the rest of the plan needs: the goal's (at cube b) only.
  EXPECT_NE(trees.files[4].text.find("      <Fallback>\n"
                                     "        <object_at obj=\"{obj}\" region=\"{region}\"/>\n"
                                     "        <place obj=\"{obj}\" region=\"{region}\"/>\n"),
            std::string::npos)
      << trees.files[4].text;
}

TEST(Generate, GeneratedTreesLintCleanUnderTheTampProfile) {
  for (const auto& [world, task] : kGenerated) {
    const domain::Domain d = domain::load_domain(kTamp + world + "/domain.json");
    verify::VerifyOptions options;
    options.domain = &d;
    options.tamp_profile = true;
    const std::string dir = kTamp + world + "/generated/" + task + "/";
    for (const char* file : {"task_level.xml", "sequence.xml", "ppa.xml"}) {
      const auto lint = verify::lint_tree_file(dir + file, options);
      std::string listed;
      for (const auto& f : lint.findings)
        if (std::string(file) == "task_level.xml" || !f.rule_id.starts_with("TP"))
          listed += f.rule_id + " " + to_string(f.begin) + " " + f.message + "\n";
      EXPECT_EQ(listed, "") << dir + file;
    }
  }
}

// The IPC instances of fixtures/pddl/ipc, generated in every style from their own plans and
// simulated from their one initial state: tamp and sequence always succeed; ppa, plain backward
// chaining that chains a step in once, fails where the plan re-achieves a fact (docs/generate.md).
TEST(Generate, EveryStyleOnTheIpcInstances) {
  const std::string ipc = kSource + "/fixtures/pddl/ipc/";
  const fs::path out =
      fs::temp_directory_path() / ("btcheck_generate_ipc_" + std::to_string(getpid()));
  struct Case {
    std::string domain, task;
    sim::Verdict ppa;
  };
  for (const Case& c : std::vector<Case>{{"blocksworld", "blocksworld-4-0", sim::Verdict::good},
                                         {"blocksworld", "blocksworld-5-1", sim::Verdict::good},
                                         {"logistics", "logistics-4-0", sim::Verdict::bad_logic},
                                         {"gripper", "gripper-4", sim::Verdict::bad_logic},
                                         {"zenotravel", "zenotravel-2", sim::Verdict::good}}) {
    const Generated g = plan_for(ipc + c.domain + "-domain.pddl", ipc + c.task + ".pddl");
    ASSERT_EQ(g.plan.status, plan::PlanStatus::solved) << c.task;
    for (auto style : {plan::TreeStyle::tamp, plan::TreeStyle::sequence, plan::TreeStyle::ppa}) {
      fs::remove_all(out);
      fs::create_directories(out);
      const auto trees = generate(g, style);
      for (const auto& file : trees.files)
        std::ofstream(out / file.name, std::ios::binary) << file.text;
      const tree::TreeDocument doc = tree::load_tree_file((out / trees.files[0].name).string());
      domain::DomainAndTask copy = g.loaded;
      sim::GroundProblem problem(copy.domain, copy.task);
      sim::SimulationOptions options;
      options.threads = 1;
      const auto run = sim::simulate_tree(doc, problem, {}, options);
      const sim::Verdict wanted = style == plan::TreeStyle::ppa ? c.ppa : sim::Verdict::good;
      EXPECT_EQ(run.result.verdict, wanted) << c.task << " " << trees.files[0].name;
      // Linear in the plan: no SubTree expansion past the verifier's bound (BT032).
      verify::VerifyOptions lint_options;
      lint_options.domain = &copy.domain;
      lint_options.tamp_profile = style == plan::TreeStyle::tamp;
      EXPECT_TRUE(verify::lint_tree_file((out / trees.files[0].name).string(), lint_options)
                      .findings.empty())
          << c.task << " " << trees.files[0].name;
    }
  }
  fs::remove_all(out);
}

// A step supplying several later steps is chained in once: for a 40-block blocksworld plan the
// ppa tree has one subtree per step it chains, and it lints clean (a subtree referenced from
// every consumer expanded to 13,709,451,315 nodes, BT032).
TEST(Generate, PpaStaysLinearInThePlan) {
  const std::string ipc = kSource + "/fixtures/pddl/ipc/";
  Generated g{{domain::load_domain(ipc + "blocksworld-domain.pddl"), {}}, {}, {}};
  g.loaded.task = domain::parse_task_pddl(btcheck::testing::blocksworld_problem(40, 1), "b40.pddl",
                                          g.loaded.domain);
  g.nominal = plan::nominal_initial_state(g.loaded.domain, g.loaded.task);
  g.plan = plan::find_plan(g.loaded.domain, g.loaded.task);
  ASSERT_EQ(g.plan.status, plan::PlanStatus::solved);
  const auto trees = generate(g, plan::TreeStyle::ppa);
  const tree::TreeDocument doc = tree::parse_tree_string(trees.files[0].text, "ppa.xml");
  EXPECT_LE(doc.trees.size(), g.plan.steps.size() + 1);
  EXPECT_LT(tree::expanded_size(doc, doc.trees[0]).nodes, 20 * g.plan.steps.size());
  verify::VerifyOptions options;
  options.domain = &g.loaded.domain;
  EXPECT_TRUE(verify::lint_tree_text(trees.files[0].text, "ppa.xml", options).findings.empty());
}

// The paper's Fig. 6 Pick: recovery = update the geometry, then replan the motion (a Sequence);
// behaviour = three primitive actions; primitives are never planned.
TEST(Generate, RecoveryAndDecompositionAreThePapersPick) {
  const std::string dir = kSource + "/fixtures/generate/";
  const Generated g = plan_for(dir + "paper_pick.json", dir + "paper_pick_task.json");
  ASSERT_EQ(g.plan.status, plan::PlanStatus::solved);
  ASSERT_EQ(g.plan.steps.size(), 1u);
  EXPECT_EQ(g.plan.steps[0].text, "(pick cup)");
  const auto trees = generate(g, plan::TreeStyle::tamp);
  ASSERT_EQ(trees.files.size(), 3u);
  EXPECT_EQ(trees.files[2].text,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<root BTCPP_format=\"4\">\n"
            "  <!-- Action Level behavior of `pick` (written by btcheck generate, style tamp) "
            "-->\n"
            "  <BehaviorTree ID=\"pick_behavior\">\n"
            "    <Sequence>\n"
            "      <Fallback>\n"
            "        <Sequence>\n"
            "          <pose_is_nominal obj=\"{obj}\"/>\n"
            "          <hand_is_empty/>\n"
            "        </Sequence>\n"
            "        <Sequence>\n"
            "          <update_geometry obj=\"{obj}\"/>\n"
            "          <replan_motion obj=\"{obj}\"/>\n"
            "        </Sequence>\n"
            "      </Fallback>\n"
            "      <Fallback>\n"
            "        <gripper_holds obj=\"{obj}\"/>\n"
            "        <Sequence>\n"
            "          <move_arm_to_grasp obj=\"{obj}\"/>\n"
            "          <close_gripper obj=\"{obj}\"/>\n"
            "          <move_arm_home/>\n"
            "        </Sequence>\n"
            "      </Fallback>\n"
            "    </Sequence>\n"
            "  </BehaviorTree>\n"
            "</root>\n");
  // Planning from a state whose pose is not nominal: only primitives could fix it, and the
  // planner does not use them.
  plan::PlanOptions options;
  options.initial_state = std::vector<domain::GroundAtom>{{"hand-empty", {}, {}}};
  EXPECT_EQ(plan::find_plan(g.loaded.domain, g.loaded.task, options).status,
            plan::PlanStatus::unsolvable);
}

TEST(Generate, TheGeneratedPaperPickIsGoodWhateverThePerceivedPose) {
  const fs::path out = fs::temp_directory_path() / ("btcheck_generate_" + std::to_string(getpid()));
  const auto run = run_cli({"generate", "-d", "fixtures/generate/paper_pick.json", "-t",
                            "fixtures/generate/paper_pick_task.json", "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto sim = run_cli({"simulate", (out / "task_level.xml").string(), "-d",
                            "fixtures/generate/paper_pick.json", "-t",
                            "fixtures/generate/paper_pick_task.json"});
  EXPECT_EQ(sim.exit_code, 0) << sim.out;
  EXPECT_NE(sim.out.find("good in all 2 initial states"), std::string::npos) << sim.out;
  fs::remove_all(out);
}

TEST(Generate, CommandLineRefusals) {
  const auto no_dir = run_cli({"generate", "-d", "domains/tamp/pick_place/domain.json", "-t",
                               "domains/tamp/pick_place/tasks/place_one.json"});
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_NE(no_dir.err.find("--style tamp writes several files: give -o DIR"), std::string::npos)
      << no_dir.err;
  const fs::path plan = fs::temp_directory_path() / ("btcheck_bad_" + std::to_string(getpid()));
  std::ofstream(plan) << "(pick cube a)\n";
  const auto bad = run_cli({"generate", "-d", "domains/tamp/pick_place/domain.json", "-t",
                            "domains/tamp/pick_place/tasks/place_one.json", "--style", "sequence",
                            "--plan", plan.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find(plan.string() +
                         ":1:1: error: the plan is not valid from the state it is generated "
                         "for: step 1 `(pick cube a)`: the precondition `(arm-at a)` does not "
                         "hold"),
            std::string::npos)
      << bad.err;
  std::ofstream(plan) << "(move_arm a)\n(pick cube a)\n(move_arm b)\n(place cube b)\n";
  const auto good = run_cli({"generate", "-d", "domains/tamp/pick_place/domain.json", "-t",
                             "domains/tamp/pick_place/tasks/place_one.json", "--style", "sequence",
                             "--plan", plan.string()});
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_TRUE(good.out == read(kTamp + "pick_place/generated/place_one/sequence.xml")) << good.out;
  fs::remove(plan);
}

TEST(Generate, AQuantifierNoConditionTestsIsExpandedOverTheObjects) {
  // detect_grasp_pose's precondition, `(exists (?r - region) (and (at ?obj ?r) (arm-at ?r)))`,
  // is tested by no condition of the domain: it becomes a Fallback over the regions.
  const std::string d = kTamp + "pick_place/domain.json";
  const auto loaded = domain::load_domain_and_task(d, kTamp + "pick_place/tasks/place_one.json");
  std::vector<plan::PlanStep> steps{{1, {"cube"}, "(detect_grasp_pose cube)"}};
  const auto trees = plan::generate_trees(loaded.domain, loaded.task,
                                          plan::nominal_initial_state(loaded.domain, loaded.task),
                                          steps, plan::TreeStyle::tamp);
  const auto file = std::find_if(trees.files.begin(), trees.files.end(), [](const auto& f) {
    return f.name == "detect_grasp_pose_behavior.xml";
  });
  ASSERT_NE(file, trees.files.end());
  EXPECT_NE(file->text.find("<Fallback>\n"
                            "        <Sequence>\n"
                            "          <object_at obj=\"{obj}\" region=\"home\"/>\n"
                            "          <arm_at region=\"home\"/>\n"
                            "        </Sequence>\n"
                            "        <Sequence>\n"
                            "          <object_at obj=\"{obj}\" region=\"a\"/>\n"
                            "          <arm_at region=\"a\"/>\n"
                            "        </Sequence>\n"
                            "        <Sequence>\n"
                            "          <object_at obj=\"{obj}\" region=\"b\"/>\n"
                            "          <arm_at region=\"b\"/>\n"
                            "        </Sequence>\n"
                            "      </Fallback>"),
            std::string::npos)
      << file->text;
}

// A counting goal no condition tests: `(at-most 1 (?x) (ontable ?x))` over four blocks is a
// Parallel that succeeds when 3 of the negated instances do and fails when 2 fail; the plan
// stacks two blocks and holds a third, and the generated tree is good.
TEST(Generate, ACountingGoalIsAParallelOverItsInstances) {
  const std::string ipc = kSource + "/fixtures/pddl/ipc/";
  Generated g{
      domain::load_domain_and_task(ipc + "blocksworld-domain.pddl", ipc + "blocksworld-4-0.pddl"),
      {},
      {}};
  g.loaded.task.goal = domain::parse_formula_text("(at-most 1 (?x) (ontable ?x))", {"goal", 1, 1});
  g.nominal = plan::nominal_initial_state(g.loaded.domain, g.loaded.task);
  plan::PlanOptions options;
  options.initial_state = g.nominal;
  g.plan = plan::find_plan(g.loaded.domain, g.loaded.task, options);
  ASSERT_EQ(g.plan.status, plan::PlanStatus::solved);
  EXPECT_EQ(g.plan.cost, 5);  // the last block held is off the table too
  const auto trees = generate(g, plan::TreeStyle::tamp);
  const fs::path out =
      fs::temp_directory_path() / ("btcheck_generate_count_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  for (const auto& file : trees.files)
    std::ofstream(out / file.name, std::ios::binary) << file.text;
  const std::string plan_file = read((out / plan::kExecuteActionPlanFile).string());
  EXPECT_NE(plan_file.find("  <BehaviorTree ID=\"GoalHolds\">\n"
                           "    <Parallel success_count=\"3\" failure_count=\"2\">\n"
                           "      <Inverter>\n"
                           "        <ontable x=\"D\"/>\n"
                           "      </Inverter>\n"),
            std::string::npos)
      << plan_file;
  const tree::TreeDocument doc = tree::load_tree_file((out / plan::kTaskLevelFile).string());
  sim::GroundProblem problem(g.loaded.domain, g.loaded.task);
  const auto run = sim::simulate_tree(doc, problem);
  EXPECT_EQ(run.result.verdict, sim::Verdict::good);
  fs::remove_all(out);
}

TEST(Generate, AFormulaWithoutAConditionIsRefusedAtItsPlace) {
  // Without the condition `arm_at`, nothing tests `(arm-at home)`, which the plan relies on in
  // the initial state: refused at the task.
  const std::string d = kTamp + "pick_place/domain.json";
  auto loaded = domain::load_domain_and_task(d, kTamp + "pick_place/tasks/place_one.json");
  std::erase_if(loaded.domain.conditions, [](const auto& c) { return c.name == "arm_at"; });
  std::vector<plan::PlanStep> steps{{1, {"cube"}, "(detect_grasp_pose cube)"}};
  EXPECT_EQ(input_error_text([&] {
              plan::generate_trees(loaded.domain, loaded.task,
                                   plan::nominal_initial_state(loaded.domain, loaded.task), steps,
                                   plan::TreeStyle::tamp);
            }),
            kTamp +
                "pick_place/tasks/place_one.json:2:11: no condition of domain `tamp_pick_place` "
                "tests `(arm-at home)`, which the generated tree must check");
}

// Names from the domain and task end up in comments and file names: `--` is spaced out of the
// comments (XML forbids it there), and characters a file name cannot keep become `_`.
TEST(Generate, HostileNamesMakeWellFormedFilesInTheOutputFolder) {
  const domain::Domain d = domain::parse_domain_json(
      R"j({"domain": "evil--d", "predicates": [{"name": "done"}],
 "conditions": [{"name": "is--done", "formula": "(done)"}],
 "actions": [{"name": "x--y:z", "effect": "(done)"}]})j",
      "d.json");
  const domain::Task t = domain::parse_task_json(
      R"j({"task": "t-->", "domain": "evil--d", "init": [], "goal": "(done)"})j", "t.json", d);
  const auto plan = plan::find_plan(d, t);
  ASSERT_EQ(plan.status, plan::PlanStatus::solved);
  const auto trees = plan::generate_trees(d, t, {}, plan.steps, plan::TreeStyle::tamp);
  ASSERT_EQ(trees.files.size(), 3u);
  EXPECT_EQ(trees.files[2].name, "x--y_z_behavior.xml");
  EXPECT_NE(
      trees.files[1].text.find("<!-- written by btcheck generate, style tamp, for task `t- ->` "
                               "of domain `evil- -d`; plan: (x- -y:z);"),
      std::string::npos)
      << trees.files[1].text;
  for (const auto& f : trees.files) {
    const auto lint = verify::lint_tree_text(f.text, f.name);
    for (const auto& finding : lint.findings)
      EXPECT_NE(finding.rule_id, "BT001") << f.name << ": " << finding.message;
  }
}

TEST(Generate, ATreeIdThatIsAnApiNameIsRefused) {
  const domain::Domain d = domain::parse_domain_json(
      R"j({"domain": "d", "predicates": [{"name": "done"}],
 "conditions": [{"name": "go_behavior", "formula": "(done)"}],
 "actions": [{"name": "go", "effect": "(done)"}]})j",
      "d.json");
  const domain::Task t =
      domain::parse_task_json(R"j({"task": "t", "domain": "d", "goal": "(done)"})j", "t.json", d);
  const auto plan = plan::find_plan(d, t);
  ASSERT_EQ(plan.status, plan::PlanStatus::solved);
  EXPECT_EQ(
      input_error_text([&] { plan::generate_trees(d, t, {}, plan.steps, plan::TreeStyle::tamp); }),
      "d.json:3:23: the generated tree `go_behavior` would have the name of an API of the "
      "domain, which BehaviorTree.CPP refuses as a tree ID");
  EXPECT_EQ(plan::generate_trees(d, t, {}, plan.steps, plan::TreeStyle::sequence).files.size(), 1u);
}

TEST(DomainFormat, RecoveryAndDecompositionCallsAreValidated) {
  const std::string head =
      R"j({"domain": "d", "types": [{"name": "t"}], "predicates": [{"name": "p", "params": [{"name": "x", "type": "t"}]}],
 "actions": [{"name": "b", "params": [{"name": "x", "type": "t"}]},
             {"name": "a", "params": [{"name": "x", "type": "t"}], )j";
  const auto error = [&](const std::string& rest) {
    return input_error_text([&] { domain::parse_domain_json(head + rest + "}]}", "d.json"); });
  };
  EXPECT_EQ(error(R"j("recovery": ["(c ?x)"])j"),
            "d.json:3:81: unknown action `c` in `(c ?x)`; did you mean `a` or `b`?");
  EXPECT_EQ(error(R"j("recovery": ["(b)"])j"),
            "d.json:3:81: `(b)`: `b` takes 1 argument, but 0 are given");
  EXPECT_EQ(error(R"j("decomposition": ["(b ?y)"])j"),
            "d.json:3:86: unbound variable `?y`; did you mean `?x`?");
  EXPECT_EQ(error(R"j("decomposition": ["(a ?x)"])j"),
            "d.json:3:86: `a` cannot call itself in its recovery or decomposition: `(a ?x)`");
  EXPECT_EQ(error(R"j("recovery": [3])j"),
            "d.json:3:81: a call in `recovery` must be a string such as `(pick ?obj)`, got number");
  EXPECT_EQ(error(R"j("recovery": ["b ?x"])j"),
            "d.json:3:81: expected a call such as `(pick ?obj)`, found `b ?x`");
  EXPECT_EQ(error(R"j("recovery": [[]])j"),
            "d.json:3:81: an alternative of `recovery` needs at least one call");
  const domain::Domain ok = domain::parse_domain_json(
      head +
          R"j("recovery": ["(b ?x)", ["(b ?x)", "(b ?x)"]], "decomposition": ["(b ?x)"], "primitive": true}]})j",
      "d.json");
  const domain::Action& a = ok.actions[1];
  ASSERT_EQ(a.recovery.size(), 2u);
  EXPECT_EQ(a.recovery[1].size(), 2u);
  EXPECT_EQ(domain::to_string(a.recovery[0][0]), "(b ?x)");
  EXPECT_EQ(a.decomposition.size(), 1u);
  EXPECT_TRUE(a.primitive);
}

// ---------------------------------------------------------------------------------------------
// The TP rules, one fixture pair each

namespace {

const std::string kFixtures = kSource + "/fixtures/verify/tamp/";

std::vector<std::string> expected_of(const std::string& text) {
  static const std::regex comment("<!-- expect:([^>]*)-->");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, comment));
  std::istringstream in(m[1].str());
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> tp_fixtures() {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(kFixtures))
    out.push_back(entry.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> found_in(const std::string& path) {
  verify::VerifyOptions options;
  options.tamp_profile = true;
  std::vector<std::string> found;
  for (const auto& d : verify::lint_tree_file(path, options).findings)
    found.push_back(d.rule_id + "@" + std::to_string(d.begin.line));
  std::sort(found.begin(), found.end());
  return found;
}

class TampRuleFixtures : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(TampRuleFixtures, GiveExactlyTheirExpectedFindings) {
  const std::string path = kFixtures + GetParam();
  EXPECT_EQ(found_in(path), expected_of(read(path)));
}

INSTANTIATE_TEST_SUITE_P(EveryFixture, TampRuleFixtures, ::testing::ValuesIn(tp_fixtures()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(0, info.param.find('.'));
                         });

TEST(TampRules, EveryRuleHasAFixturePairAndTheProfileIsOffByDefault) {
  for (const Rule* rule : verify::tamp_rule_catalogue().rules()) {
    const std::string code(rule->code);
    const std::string bad = kFixtures + code + "_bad.xml";
    ASSERT_TRUE(fs::exists(bad)) << code;
    ASSERT_TRUE(fs::exists(kFixtures + code + "_good.xml")) << code;
    const auto expected = expected_of(read(bad));
    EXPECT_TRUE(std::any_of(expected.begin(), expected.end(), [&](const std::string& e) {
      return e.starts_with(code + "@");
    })) << code;
    EXPECT_TRUE(verify::lint_tree_file(bad).findings.empty()) << code;
  }
}

// An action whose adds are all conditional cannot state a post-condition: its behaviour alone
// may be the last step, which only --domain can tell.
TEST(TampRules, ABareBehaviourIsAcceptedForAnActionWithoutUnconditionalAdds) {
  const domain::Domain d = domain::parse_domain_json(
      R"j({"domain": "d", "predicates": [{"name": "p"}, {"name": "q"}],
 "actions": [{"name": "look", "effect": "(when (p) (q))"}]})j",
      "d.json");
  const std::string xml = R"j(<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree"><SubTree ID="TaskLevelBehavior"/></BehaviorTree>
  <BehaviorTree ID="TaskLevelBehavior">
    <Sequence>
      <Fallback><AlwaysSuccess/><ReplanTasks/></Fallback>
      <Fallback><AlwaysFailure/><SubTree ID="ExecuteActionPlan"/></Fallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="ExecuteActionPlan">
    <Sequence><SubTree ID="look_behavior" name="look_1"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="look_behavior">
    <look/>
  </BehaviorTree>
</root>
)j";
  const auto tp = [&](const domain::Domain* with) {
    verify::VerifyOptions options;
    options.domain = with;
    options.tamp_profile = true;
    std::vector<std::string> out;
    for (const auto& f : verify::lint_tree_text(xml, "t.xml", options).findings)
      if (f.rule_id.starts_with("TP"))
        out.push_back(f.rule_id + "@" + std::to_string(f.begin.line));
    return out;
  };
  EXPECT_EQ(tp(&d), std::vector<std::string>{});
  EXPECT_EQ(tp(nullptr), std::vector<std::string>{"TP004@13"});
}

TEST(TampRules, MutantsOfTheGeneratedTreesBreakTheStructureTheyName) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> mutants = {
      {"pick_place/mutants/tamp_no_recovery.xml", {}},
      {"pick_place/mutants/tamp_post_first.xml", {"TP002@9"}},
      {"pick_place/mutants/tamp_behaviour_first.xml", {"TP004@44"}},
      {"pick_place/mutants/tamp_skipped_action.xml", {"TP003@23"}},
      {"pick_place/mutants/tamp_wrong_goal.xml", {}},
      {"bartender/mutants/tamp_no_occlusion_recovery.xml", {}},
      {"bartender/mutants/tamp_no_pose_recovery.xml", {}},
      {"bartender/mutants/tamp_post_first.xml", {"TP002@9"}},
      {"bartender/mutants/tamp_wrong_goal.xml", {}},
      {"bartender/mutants/tamp_copied_behaviour.xml", {"TP005@23"}}};
  for (const auto& [file, expected] : mutants)
    EXPECT_EQ(found_in(kTamp + file), expected) << file;
}
