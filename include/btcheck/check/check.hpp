// The pipeline, assembled once: given a loaded domain and task, the initial states a scenario
// adds, and a candidate — a tree file, tree XML text, or Code-BT code with its earlier rounds —
// read the tree (or lint the code and convert it), optionally lint the tree, compile it,
// simulate it, and render the outcome. `btcheck simulate`, `btcheck score` and the Python
// bindings all go through run_check(), so they cannot disagree on what a candidate means.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/check/quality.hpp"
#include "btcheck/codebt/lint.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/plan/repair.hpp"
#include "btcheck/report/simulation_report.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::check {

// Initial states beyond the task's own: atoms whose initial value is unknown, and groups of
// atoms exactly one of which is true.
struct Scenario {
  std::vector<domain::GroundAtom> vary;
  std::vector<std::vector<domain::GroundAtom>> one_of;

  // From the texts `--vary "(door-open)"` and `--oneof "(at cup a) (at cup b)"` take; errors
  // are InputErrors located at the option's name (`vary_name`, `one_of_name`).
  static Scenario parse(const std::vector<std::string>& vary,
                        const std::vector<std::string>& one_of, const std::string& vary_name,
                        const std::string& one_of_name);
};

// What is checked.
struct Candidate {
  enum class Kind { tree_file, tree_text, code };
  Kind kind = Kind::tree_file;
  std::string tree;                      // tree_file: the path; tree_text: the XML itself
  std::string name;                      // tree_text: the file name findings use
  tree::ReadOptions read;                // tree_file: include roots
  std::vector<codebt::CodeFile> rounds;  // code: the earlier rounds, oldest first, then this one
  AnswerKind answer = AnswerKind::tree_xml;  // what the next answer must look like

  static Candidate tree_file(std::string path, tree::ReadOptions read = {});
  static Candidate tree_text(std::string xml, std::string name);
  // `answer`: python_code for a raw .py round, json_code for a JSON answer.
  static Candidate code(std::vector<codebt::CodeFile> rounds, AnswerKind answer);
};

struct CheckOptions {
  sim::CompileOptions compile;
  sim::SimulationOptions simulation;
  codebt::ProgramOptions program;  // Code-BT rules; its `task` is set to the checked task
  std::optional<codebt::SelectionAnswer> selection;  // phase 1's (CodeLintOptions)
  bool lint_trees = false;  // a tree candidate also goes through the tree verifier
  // With lint_trees: a tree with an error finding is not simulated (an LLM loop's check: the
  // answer goes back with its findings first).
  bool simulate_only_clean_trees = false;
  bool quality = false;  // score the simulated tree (quality.hpp)
  // The task's shortest plan for the quality score, when the caller caches it (a dataset's
  // rows share tasks); unset: planned for this check.
  std::function<std::optional<std::size_t>()> shortest_plan;
  // A bad_logic counterexample whose failing node is an action with an unmet precondition gets
  // the planner's shortest sequence of actions that makes it hold there (Counterexample::repair;
  // docs/repair-hints.md). Bounded by `repair.max_states`; off: no planning after simulating.
  bool repair_hints = true;
  plan::RepairOptions repair;
  // A tree with the Execute ActionPlan subtree and `ReplanTasks` replans in simulation: the
  // planner plans from each state `ReplanTasks` meets, and the generated plan's subtrees run
  // (docs/simulation.md, "Replanning"). Off: `ReplanTasks` fails.
  bool replan = true;
  // SimulationOptions::reinit_on_change; unset: on for a tree in the tamp style (one with the
  // Task Level behaviour's ID), as the paper's executor does, off for others. The value in
  // `simulation` is ignored.
  std::optional<bool> reinit_on_change;
  // `btcheck simulate --perturb` (docs/simulation.md, "Perturbations"): with atoms here, each is
  // flipped once after each tickOnce 1..perturb_ticks, one perturbation per simulation, and
  // CheckResult::robustness says how many the tree survives.
  std::vector<domain::GroundAtom> perturb;
  // With `perturb` empty: perturb the atoms the task's goal reads, in the goal's order (a task
  // that marks no atom perturbable: a finished part of the goal undone, or done by another).
  bool perturb_goal_atoms = false;
  int perturb_ticks = 20;
};

// One perturbation: `atom` flipped after tickOnce `after_tick`.
struct Perturbation {
  std::string atom;  // "(at cube a)"
  int after_tick = 0;
  sim::Verdict verdict = sim::Verdict::good;
  std::array<uint64_t, sim::kVerdictCount> counts{};
  std::optional<sim::Counterexample> counterexample;  // the worst verdict's
};

struct Robustness {
  std::vector<std::string> atoms;
  int ticks = 0;
  uint64_t perturbations = 0;  // atoms x ticks
  uint64_t survived = 0;       // perturbations after which every initial state is good
  uint64_t runs = 0;           // perturbations x initial states
  uint64_t good_runs = 0;
  // The first not survived, in the order tick by tick, atoms in their order.
  std::optional<Perturbation> first_failure;
};

struct CheckResult {
  std::vector<Diagnostic> findings;  // the Code-BT linter's or the tree verifier's, sorted
  std::map<std::string, std::string, std::less<>> sources;  // texts the findings point into
  AnswerKind answer = AnswerKind::tree_xml;
  // Phase 1's answer (an API selection, no code): checked against the task, never simulated.
  bool selection_answer = false;
  // The simulated tree, absent when code broke the rules (nothing could be converted). The
  // compiled tree inside points into `problem`.
  std::unique_ptr<sim::GroundProblem> problem;
  std::optional<sim::TreeSimulation> simulation;
  std::optional<QualityScore> quality;   // with CheckOptions::quality, when simulated
  std::optional<Robustness> robustness;  // with CheckOptions::perturb, when simulated

  bool simulated() const { return simulation.has_value(); }
  bool has_errors() const;  // an error finding
};

// Throws InputError when an input is unusable (an unreadable tree, an unknown node type, a
// tree over a limit); a candidate's rule violations are findings instead.
CheckResult run_check(const domain::DomainAndTask& task, const Scenario& scenario,
                      const Candidate& candidate, const CheckOptions& options = {});

// How far a candidate got: its format (a JSON answer's shape, XML well-formedness), its
// syntax (Python), the rules (Code-BT's, the tree verifier's), or the simulation; a phase-1
// selection answer whose format is right is at `selection` (checked against the task).
enum class Stage { format, syntax, rules, simulate, selection };
std::string_view to_string(Stage stage);
Stage stage_of(const CheckResult& result);
// The verdict `btcheck check` reports: the simulated one, else `selected` for a clean selection
// answer, else `lint_error`.
std::string verdict_of(const CheckResult& result);

enum class OutputFormat { text, json, feedback };

// The outcome as `btcheck simulate --format ...` prints it. Code that was not simulated gives
// its findings (as JSON, an object with "simulated": false and the findings). The JSON has
// `quality` when the result has one.
std::string render(const CheckResult& result, OutputFormat format,
                   const report::SimulationReportOptions& options);

// One JSON document for an LLM loop, whatever the stage: `answer`, `stage`, `verdict`
// (`lint_error` when not simulated, `selected` for a selection answer without errors), `findings`,
// `simulation` (the simulate JSON, or null) and `feedback`, the text to put in the next prompt.
nlohmann::ordered_json check_json(const CheckResult& result,
                                  const report::SimulationReportOptions& options);

}  // namespace btcheck::check
