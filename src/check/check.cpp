#include "btcheck/check/check.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/codebt/response.hpp"
#include "btcheck/plan/planner.hpp"
#include "btcheck/report/diagnostics_report.hpp"
#include "btcheck/verify/verify.hpp"
#include "replan.hpp"

namespace btcheck::check {

Scenario Scenario::parse(const std::vector<std::string>& vary,
                         const std::vector<std::string>& one_of, const std::string& vary_name,
                         const std::string& one_of_name) {
  Scenario scenario;
  for (const auto& atom : vary)
    scenario.vary.push_back(domain::parse_ground_atom(atom, {vary_name, 0, 0}));
  for (const auto& group : one_of)
    scenario.one_of.push_back(domain::parse_ground_atom_list(group, {one_of_name, 0, 0}));
  return scenario;
}

Candidate Candidate::tree_file(std::string path, tree::ReadOptions read) {
  Candidate c;
  c.kind = Kind::tree_file;
  c.tree = std::move(path);
  c.read = std::move(read);
  return c;
}

Candidate Candidate::tree_text(std::string xml, std::string name) {
  Candidate c;
  c.kind = Kind::tree_text;
  c.tree = std::move(xml);
  c.name = std::move(name);
  return c;
}

Candidate Candidate::code(std::vector<codebt::CodeFile> rounds, AnswerKind answer) {
  Candidate c;
  c.kind = Kind::code;
  c.rounds = std::move(rounds);
  c.answer = answer;
  return c;
}

namespace {

bool has_error(const std::vector<Diagnostic>& findings) {
  return std::any_of(findings.begin(), findings.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

// The tree a tree candidate names, with the verifier's findings first when asked for (none
// when they hold an error and only clean trees are simulated).
std::optional<tree::TreeDocument> read_tree(const domain::Domain& domain,
                                            const Candidate& candidate, const CheckOptions& options,
                                            CheckResult& out) {
  const bool text = candidate.kind == Candidate::Kind::tree_text;
  if (options.lint_trees) {
    verify::VerifyOptions verify_options;
    verify_options.domain = &domain;
    verify_options.include_roots = candidate.read.include_roots;
    verify::TreeLint lint =
        text ? verify::lint_tree_text(candidate.tree, candidate.name, verify_options)
             : verify::lint_tree_file(candidate.tree, verify_options);
    out.findings = report::sorted_findings(lint.findings);
    out.sources.insert(lint.sources.begin(), lint.sources.end());
    // Malformed XML and the like are the answer's findings: the tree is not read further.
    if (options.simulate_only_clean_trees && has_error(out.findings)) return std::nullopt;
  }
  return text ? tree::parse_tree_string(candidate.tree, candidate.name)
              : tree::load_tree_file(candidate.tree, candidate.read);
}

// Phase 1's answer against the task (CB110): if the selected actions alone cannot reach the
// goal while the whole library can, the selection misses what the library's plan uses. The
// planner's state limit is small (and no time limit, so the answer does not depend on the
// machine's load); a task it cannot decide in it is not judged.
void check_selection(const domain::DomainAndTask& task, const codebt::ApiSelection& selection,
                     const std::string& file, std::vector<Diagnostic>& findings) {
  std::set<std::string> selected;
  for (const codebt::SelectedApi& api : selection.actions)
    selected.insert(api.name);
  domain::Domain restricted = task.domain;
  std::erase_if(restricted.actions,
                [&](const domain::Action& a) { return !selected.count(a.name); });
  plan::PlanOptions options;
  options.max_seconds = 0;  // no time limit: the state limit keeps the answer deterministic
  options.max_states = 50000;
  options.initial_state = nominal_initial_state(task.task);  // quality.hpp
  try {
    if (plan::find_plan(restricted, task.task, options).status != plan::PlanStatus::unsolvable)
      return;
    const plan::PlanResult full = plan::find_plan(task.domain, task.task, options);
    if (full.status != plan::PlanStatus::solved) return;  // not the selection's fault
    std::vector<std::string> missing;
    for (const plan::PlanStep& step : full.steps) {
      const std::string& name = task.domain.actions[static_cast<std::size_t>(step.action)].name;
      if (!selected.count(name) && std::find(missing.begin(), missing.end(), name) == missing.end())
        missing.push_back(name);
    }
    if (!missing.empty())
      findings.push_back(codebt::selection_cannot_reach_goal(selection, file, missing));
  } catch (const InputError&) {
    // A domain the planner cannot plan over (actions without semantics): no judgement.
  }
}

// The tree code converts to, or none when it breaks the rules (its findings say why).
std::optional<tree::TreeDocument> convert_code(const domain::DomainAndTask& task,
                                               const Candidate& candidate,
                                               const CheckOptions& options, CheckResult& out) {
  codebt::CodeLintOptions lint_options;
  lint_options.program = options.program;
  lint_options.program.task = &task.task;
  lint_options.selection = options.selection;
  codebt::CodeLintResult lint = codebt::lint_code(candidate.rounds, task.domain, lint_options);
  if (lint.selection_answer) {
    out.selection_answer = true;
    out.answer = AnswerKind::json_selection;
    if (!has_error(lint.findings))
      check_selection(task, *lint.selection_answer, candidate.rounds.back().path, lint.findings);
  }
  out.findings = report::sorted_findings(lint.findings);
  out.sources.insert(lint.sources.begin(), lint.sources.end());
  return std::move(lint.tree);
}

// A simulation's feedback with the linter's warnings on the code before its last line (the
// answer format): "`open_fridge` is never called" is often exactly what a failing run needs.
std::string with_warnings(std::string feedback, const CheckResult& result) {
  if (result.findings.empty() || result.simulation->result.verdict == sim::Verdict::good ||
      feedback.size() < 2)
    return feedback;
  const std::string warnings =
      report::render_feedback(result.findings, result.sources, {"Besides, your code", ""});
  const std::size_t last_line = feedback.rfind('\n', feedback.size() - 2);
  const std::size_t at = last_line == std::string::npos ? 0 : last_line + 1;
  return feedback.substr(0, at) + warnings + feedback.substr(at);
}

// The atoms true where counterexample `cx` failed: the problem's initial state with the
// counterexample's uncertain atoms, then every effect its trace records, in order. (The trace is
// the replay of the run, so this needs nothing from the engine.)
std::vector<domain::GroundAtom> failing_state(const sim::GroundProblem& problem,
                                              const sim::Counterexample& cx) {
  std::set<std::string> state;
  for (const sim::AtomId atom : problem.initially_true())
    state.insert(problem.atom_text(atom));
  for (const auto& a : cx.initial_state) {
    if (a.value)
      state.insert(a.atom);
    else
      state.erase(a.atom);
  }
  for (const auto& e : cx.trace) {
    if (e.kind != sim::TraceEvent::Kind::effects) continue;
    for (const auto& d : e.deleted)
      state.erase(d);
    for (const auto& a : e.added)
      state.insert(a);
  }
  std::vector<domain::GroundAtom> out;
  for (const auto& text : state)
    out.push_back(domain::parse_ground_atom(text, {}));
  return out;
}

// Whether the unconditional effects of `action` all hold in `state` already (`open(box)` on an
// open box): then the run needs a guard, not the steps that would undo them first.
bool already_done(const sim::GroundProblem& problem, const sim::GroundAction& action,
                  const std::vector<domain::GroundAtom>& state) {
  std::set<std::string> holds;
  for (const auto& a : state)
    holds.insert(domain::to_string(a));
  bool any = false;
  for (const auto& e : action.effects) {
    if (e.condition != sim::kNoFormula) continue;
    for (const sim::AtomId a : e.add) {
      if (!holds.count(problem.atom_text(a))) return false;
      any = true;
    }
    for (const sim::AtomId a : e.del) {
      if (holds.count(problem.atom_text(a))) return false;
      any = true;
    }
  }
  return any;
}

// Counterexample::repair for each bad_logic counterexample whose failing node is an action
// (bound to one ground action when compiled) that failed on its precondition.
// A step as Code-BT code calls it: `go_to("table")`.
std::string code_call(const domain::Domain& domain, const plan::PlanStep& step) {
  std::vector<std::string> args;
  for (const std::string& arg : step.args)
    args.push_back(fmt::format("\"{}\"", arg));
  return fmt::format(
      "{}({})",
      codebt::python_identifier(domain.actions[static_cast<std::size_t>(step.action)].name),
      fmt::join(args, ", "));
}

// `as_code`: the candidate is Code-BT code, whose calls the hint spells as the code does.
void add_repair_hints(const domain::DomainAndTask& task, const CheckOptions& options, bool as_code,
                      CheckResult& out) {
  const sim::CompiledTree& tree = out.simulation->compiled;
  for (auto& cx : out.simulation->result.counterexamples) {
    if (cx.verdict != sim::Verdict::bad_logic || cx.failing_node < 0) continue;
    const sim::NodeInfo& info = tree.info[static_cast<std::size_t>(cx.failing_node)];
    if (!info.is_action || info.ground < 0 ||
        cx.reason.find("failed: precondition does not hold") == std::string::npos)
      continue;
    const sim::GroundAction& action = out.problem->actions()[static_cast<std::size_t>(info.ground)];
    const std::vector<domain::GroundAtom> state = failing_state(*out.problem, cx);
    if (already_done(*out.problem, action, state)) continue;
    std::vector<std::string> args;
    for (const int object : action.args)
      args.push_back(out.problem->object_name(object));
    const auto steps =
        plan::plan_precondition(task.domain, task.task, action.action, args, state, options.repair);
    if (!steps) continue;
    for (const auto& step : *steps)
      cx.repair.push_back(as_code ? code_call(task.domain, step)
                                  : plan::call_label(task.domain, step));
  }
}

// The perturbations, one simulation each, tick by tick and atom by atom; the first one not
// survived is simulated again for its counterexample.
template <typename Simulate>
Robustness robustness(const sim::GroundProblem& problem, const std::vector<sim::AtomId>& atoms,
                      int ticks, sim::SimulationOptions options, const Simulate& simulate) {
  Robustness out;
  for (const sim::AtomId atom : atoms)
    out.atoms.push_back(problem.atom_text(atom));
  out.ticks = ticks;
  options.counterexamples = false;
  for (int tick = 1; tick <= ticks; ++tick) {
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      options.perturb_atom = atoms[i];
      options.perturb_after_tick = tick;
      const sim::SimulationResult result = simulate(options).result;
      ++out.perturbations;
      out.runs += result.initial_states;
      out.good_runs += result.counts[static_cast<std::size_t>(sim::Verdict::good)];
      if (result.verdict == sim::Verdict::good) {
        ++out.survived;
        continue;
      }
      if (out.first_failure) continue;
      Perturbation p{out.atoms[i], tick, result.verdict, result.counts, std::nullopt};
      options.counterexamples = true;
      const sim::SimulationResult traced = simulate(options).result;
      options.counterexamples = false;
      if (!traced.counterexamples.empty()) p.counterexample = traced.counterexamples.front();
      out.first_failure = std::move(p);
    }
  }
  return out;
}

}  // namespace

CheckResult run_check(const domain::DomainAndTask& task, const Scenario& scenario,
                      const Candidate& candidate, const CheckOptions& options) {
  CheckResult out;
  out.answer = candidate.kind == Candidate::Kind::code ? candidate.answer : AnswerKind::tree_xml;
  out.problem = std::make_unique<sim::GroundProblem>(task.domain, task.task);
  for (const domain::GroundAtom& atom : scenario.vary)
    out.problem->add_unknown(atom);
  for (const auto& group : scenario.one_of)
    out.problem->add_one_of(group);
  // Interned before the tree is compiled against the problem.
  std::vector<sim::AtomId> perturbed;
  for (const domain::GroundAtom& atom : options.perturb)
    perturbed.push_back(out.problem->intern_atom(atom, {task.task.source_file, 0, 0}));
  if (perturbed.empty() && options.perturb_goal_atoms) {
    const auto& nodes = out.problem->formula_nodes();
    const sim::FormulaId goal = out.problem->goal();
    std::set<sim::AtomId> seen;
    for (int32_t i = goal; goal != sim::kNoFormula && i < goal + nodes[goal].size; ++i)
      if (nodes[i].op == sim::FormulaNode::Op::atom && seen.insert(nodes[i].arg).second)
        perturbed.push_back(nodes[i].arg);
  }
  std::optional<tree::TreeDocument> document;
  if (candidate.kind == Candidate::Kind::code)
    document = convert_code(task, candidate, options, out);
  else
    document = read_tree(task.domain, candidate, options, out);
  if (document) {
    sim::SimulationOptions simulation = options.simulation;
    simulation.reinit_on_change = options.reinit_on_change.value_or(is_tamp_style(*document));
    const bool replans = options.replan && can_replan(*document);
    ReplanState replanned;
    const auto simulate = [&](const sim::SimulationOptions& with) {
      return replans ? simulate_replanning(replanned, task, *document, *out.problem,
                                           options.compile, with)
                     : sim::simulate_tree(*document, *out.problem, options.compile, with);
    };
    out.simulation = simulate(simulation);
    if (!perturbed.empty() || options.perturb_goal_atoms)
      out.robustness =
          robustness(*out.problem, perturbed, options.perturb_ticks, simulation, simulate);
    if (options.quality)
      out.quality = quality_score(
          *document, *out.simulation, task,
          options.shortest_plan ? options.shortest_plan() : shortest_plan_length(task));
  }
  if (out.simulation && options.repair_hints) {
    try {
      add_repair_hints(task, options, candidate.kind == Candidate::Kind::code, out);
    } catch (const InputError&) {
      // A hint is an extra: a state the planner cannot take (over its grounding bounds) gives
      // none, never an error for a candidate that was simulated.
    }
  }
  return out;
}

bool CheckResult::has_errors() const {
  return has_error(findings);
}

std::string_view to_string(Stage stage) {
  switch (stage) {
    case Stage::format:
      return "format";
    case Stage::syntax:
      return "syntax";
    case Stage::rules:
      return "rules";
    case Stage::selection:
      return "selection";
    case Stage::simulate:
      break;
  }
  return "simulate";
}

// The earliest stage an error finding belongs to: answer-format rules (CB1xx) and malformed XML
// (BT001) are the format, Python's own errors (CB001) the syntax, the rest the rules.
Stage stage_of(const CheckResult& result) {
  if (result.simulated()) return Stage::simulate;
  Stage stage = result.selection_answer ? Stage::selection : Stage::rules;
  for (const Diagnostic& d : result.findings) {
    if (d.severity != Severity::error || codebt::is_selection_task_finding(d)) continue;
    if (d.rule_id == "BT001" || d.rule_id.rfind("CB1", 0) == 0) return Stage::format;
    if (d.rule_id == "CB001") stage = Stage::syntax;
  }
  return stage;
}

std::string verdict_of(const CheckResult& result) {
  if (result.simulated()) return std::string(to_string(result.simulation->result.verdict));
  return result.selection_answer && !result.has_errors() ? "selected" : "lint_error";
}

nlohmann::ordered_json check_json(const CheckResult& result,
                                  const report::SimulationReportOptions& options) {
  nlohmann::ordered_json out;
  out["answer"] = options.tree_file;
  out["stage"] = to_string(stage_of(result));
  out["verdict"] = verdict_of(result);
  out["findings"] = report::diagnostics_json(result.findings);
  out["simulation"] =
      result.simulated()
          ? report::simulation_json(result.simulation->compiled, result.simulation->result, options)
          : nlohmann::ordered_json(nullptr);
  out["feedback"] = render(result, OutputFormat::feedback, options);
  if (result.quality) out["quality"] = quality_json(*result.quality);
  return out;
}

namespace {

std::string percent(uint64_t part, uint64_t whole) {
  return whole == 0 ? std::string("-") : fmt::format("{:.1f}%", 100.0 * part / whole);
}

nlohmann::ordered_json robustness_json(const Robustness& r) {
  nlohmann::ordered_json out;
  out["atoms"] = r.atoms;
  out["ticks"] = r.ticks;
  out["perturbations"] = r.perturbations;
  out["survived"] = r.survived;
  out["survived_share"] =
      r.perturbations == 0 ? 1.0 : static_cast<double>(r.survived) / r.perturbations;
  out["runs"] = r.runs;
  out["good_runs"] = r.good_runs;
  if (!r.first_failure) {
    out["first_failure"] = nullptr;
    return out;
  }
  const Perturbation& p = *r.first_failure;
  nlohmann::ordered_json f;
  f["atom"] = p.atom;
  f["after_tick"] = p.after_tick;
  f["verdict"] = std::string(to_string(p.verdict));
  f["counts"] = nlohmann::ordered_json::object();
  for (int v = 0; v < sim::kVerdictCount; ++v)
    f["counts"][std::string(to_string(static_cast<sim::Verdict>(v)))] = p.counts[v];
  if (p.counterexample) {
    nlohmann::ordered_json initial = nlohmann::ordered_json::object();
    for (const auto& a : p.counterexample->initial_state)
      initial[a.atom] = a.value;
    f["initial_state"] = std::move(initial);
    f["choices"] = p.counterexample->choices;
    f["reason"] = p.counterexample->reason;
  }
  out["first_failure"] = std::move(f);
  return out;
}

std::string robustness_text(const Robustness& r) {
  std::string out = fmt::format(
      "\nperturbations: {} ({} atom{} flipped once after each of ticks 1-{}); survived {} "
      "({}): the goal reached in every initial state; runs good {} of {} ({})\n",
      r.perturbations, r.atoms.size(), r.atoms.size() == 1 ? "" : "s", r.ticks, r.survived,
      percent(r.survived, r.perturbations), r.good_runs, r.runs, percent(r.good_runs, r.runs));
  if (!r.first_failure) return out + "  every perturbation survived\n";
  const Perturbation& p = *r.first_failure;
  out += fmt::format("  first not survived: `{}` flipped after tick {}: {} (good {} of {})\n",
                     p.atom, p.after_tick, to_string(p.verdict),
                     p.counts[static_cast<std::size_t>(sim::Verdict::good)],
                     p.counts[0] + p.counts[1] + p.counts[2] + p.counts[3]);
  if (p.counterexample) {
    std::vector<std::string> initial;
    for (const auto& a : p.counterexample->initial_state)
      initial.push_back(fmt::format("{}={}", a.atom, a.value ? "true" : "false"));
    if (!initial.empty()) out += fmt::format("    initial state: {}\n", fmt::join(initial, " "));
    for (const auto& c : p.counterexample->choices)
      out += "    environment: " + c + "\n";
    out += "    reason: " + p.counterexample->reason + "\n";
  }
  return out;
}

}  // namespace

std::string render(const CheckResult& result, OutputFormat format,
                   const report::SimulationReportOptions& options) {
  const AnswerFormat& answer = answer_format(result.answer);
  if (!result.simulated()) {
    if (format == OutputFormat::json) {
      nlohmann::ordered_json out;
      out["simulated"] = false;
      out["findings"] = report::diagnostics_json(result.findings);
      return out.dump(2) + "\n";
    }
    if (format == OutputFormat::feedback)
      return report::render_feedback(result.findings, result.sources,
                                     {std::string(answer.subject), std::string(answer.format)});
    return report::render_text(result.findings, result.sources);
  }
  const sim::TreeSimulation& simulated = *result.simulation;
  switch (format) {
    case OutputFormat::json: {
      nlohmann::ordered_json json =
          report::simulation_json(simulated.compiled, simulated.result, options);
      if (result.quality) json["quality"] = quality_json(*result.quality);
      if (result.robustness) json["robustness"] = robustness_json(*result.robustness);
      return json.dump(2) + "\n";
    }
    case OutputFormat::feedback:
      return with_warnings(report::render_simulation_feedback(simulated.compiled, simulated.result,
                                                              options, std::string(answer.format)),
                           result);
    case OutputFormat::text:
      break;
  }
  std::string out = report::render_simulation_text(simulated.compiled, simulated.result, options);
  if (result.robustness) out += robustness_text(*result.robustness);
  if (!result.findings.empty() && simulated.result.verdict != sim::Verdict::good)
    out += "\nthe code's warnings (often the fix):\n" +
           report::render_text(result.findings, result.sources);
  return out;
}

}  // namespace btcheck::check
