// `btcheck plan`: plan for a task (IPC plan or JSON), or with --validate check a plan file the
// way VAL does. Exit codes: 0 solved / valid, 1 proven unsolvable, a limit reached, or an
// invalid plan, 2 unusable input.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/plan/plan_file.hpp"
#include "btcheck/plan/planner.hpp"
#include "btcheck/plan/validate.hpp"
#include "cli/cli.hpp"
#include "cli/domain_input.hpp"

namespace btcheck::cli {
namespace {

struct PlanArgs {
  std::string domain;
  std::string task;
  std::string validate;
  bool optimal = false;
  std::string heuristic = "lmcut";
  std::string format = "ipc";
  double max_seconds = plan::PlanOptions{}.max_seconds;
  std::size_t max_states = plan::PlanOptions{}.max_states;
  bool stats = false;
  std::string initial_state;
  domain::DomainOptions domain_options;
};

void print_notes(const std::vector<std::string>& notes) {
  for (const auto& note : notes)
    std::cerr << "btcheck: note: " << note << "\n";
}

nlohmann::json statistics_json(const plan::SearchStatistics& s) {
  return {{"algorithm", s.algorithm},
          {"expanded", s.expanded},
          {"generated", s.generated},
          {"evaluated", s.evaluated},
          {"stored_states", s.stored_states},
          {"ground_actions", s.ground_actions},
          {"grounded_actions", s.grounded_actions},
          {"atoms", s.atoms},
          {"grounding_seconds", s.grounding_seconds},
          {"search_seconds", s.search_seconds}};
}

std::string plan_json(const plan::PlanResult& result) {
  nlohmann::json out;
  out["status"] = plan::status_name(result.status);
  if (result.status == plan::PlanStatus::solved) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& step : result.steps)
      steps.push_back(step.text);
    out["plan"] = std::move(steps);
    out["cost"] = result.cost;
  } else {
    out["reason"] = result.reason;
    if (!result.unreachable_goals.empty()) out["unreachable_goals"] = result.unreachable_goals;
  }
  out["notes"] = result.notes;
  out["statistics"] = statistics_json(result.statistics);
  return out.dump(2) + "\n";
}

// The IPC form; a problem without a plan gets comment lines only, so the output is always a
// well-formed plan file.
std::string plan_ipc(const plan::PlanResult& result) {
  if (result.status == plan::PlanStatus::solved) return plan::format_plan_ipc(result);
  const char* what = result.status == plan::PlanStatus::unsolvable ? "unsolvable" : "no plan";
  return fmt::format("; {}: {}\n", what, result.reason);
}

int run_plan(const PlanArgs& args) {
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(loaded.domain, std::cerr);
  plan::PlanOptions options;
  options.search = args.optimal ? plan::SearchKind::optimal : plan::SearchKind::fast;
  options.optimal_heuristic =
      args.heuristic == "hmax" ? plan::OptimalHeuristic::hmax : plan::OptimalHeuristic::lmcut;
  options.max_seconds = args.max_seconds;
  options.max_states = args.max_states;
  if (!args.initial_state.empty()) {
    options.initial_state =
        domain::parse_ground_atom_list(args.initial_state, {"--initial-state", 0, 0});
  }
  const plan::PlanResult result = plan::find_plan(loaded.domain, loaded.task, options);
  print_notes(result.notes);
  std::cout << (args.format == "json" ? plan_json(result) : plan_ipc(result));
  if (args.stats && args.format != "json") {
    const auto& s = result.statistics;
    std::cerr << fmt::format(
        "btcheck: {}: {} atoms, {} ground actions ({} before reachability pruning), grounding "
        "{:.3f} s; expanded {}, generated {}, evaluated {}, stored {} states in {:.3f} s\n",
        s.algorithm, s.atoms, s.ground_actions, s.grounded_actions, s.grounding_seconds, s.expanded,
        s.generated, s.evaluated, s.stored_states, s.search_seconds);
  }
  return result.status == plan::PlanStatus::solved ? kExitGood : kExitNotGood;
}

std::string check_text(const plan::PlanCheck& check, const std::string& plan_file) {
  if (check.valid) {
    return fmt::format("{}: valid plan: {} step{}, cost {}; the goal holds {}\n", plan_file,
                       check.steps, check.steps == 1 ? "" : "s", check.steps,
                       check.steps == 0 ? "in the initial state" : "after the last step");
  }
  std::string out;
  for (const auto& problem : check.problems) {
    out += to_string(problem.begin) + ": error: " + problem.message + "\n";
    if (!problem.help.empty()) out += "  help: " + problem.help + "\n";
  }
  return out;
}

std::string check_json(const plan::PlanCheck& check) {
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& p : check.problems) {
    problems.push_back({{"file", p.begin.file},
                        {"line", p.begin.line},
                        {"column", p.begin.column},
                        {"message", p.message},
                        {"help", p.help}});
  }
  nlohmann::json out = {{"valid", check.valid},
                        {"steps_taken", check.steps},
                        {"problems", problems},
                        {"notes", check.notes}};
  if (check.valid) out["cost"] = check.steps;
  return out.dump(2) + "\n";
}

int run_validate(const PlanArgs& args) {
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(loaded.domain, std::cerr);
  InputFileOptions file_options;
  file_options.what = "a plan file";
  const std::string text = read_input_file(args.validate, file_options);
  const std::vector<plan::WrittenStep> steps = plan::read_plan(text, args.validate);
  std::optional<std::vector<domain::GroundAtom>> initial;
  if (!args.initial_state.empty())
    initial = domain::parse_ground_atom_list(args.initial_state, {"--initial-state", 0, 0});
  const plan::PlanCheck check =
      plan::validate_plan(loaded.domain, loaded.task, steps, initial ? &*initial : nullptr);
  print_notes(check.notes);
  std::cout << (args.format == "json" ? check_json(check) : check_text(check, args.validate));
  return check.valid ? kExitGood : kExitNotGood;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* plan = app.add_subcommand(
      "plan", "plan for a task (FF-style greedy search, or A* with --optimal), or validate a plan");
  plan->add_option("--domain,-d", args->domain, "domain: .json or .pddl")->required();
  plan->add_option("--task,-t", args->task, "task: .json or .pddl")->required();
  plan->add_option("--validate", args->validate,
                   "check this plan file (IPC plan or FF output) instead of planning");
  plan->add_flag("--optimal", args->optimal, "A*: a plan with the fewest steps");
  plan->add_option("--heuristic", args->heuristic,
                   "A*'s heuristic: lmcut (h_max where conditional effects make it overcount) "
                   "or hmax")
      ->check(CLI::IsMember({"lmcut", "hmax"}));
  plan->add_option("--format,-f", args->format, "output format")
      ->check(CLI::IsMember({"ipc", "json"}));
  plan->add_option("--max-seconds", args->max_seconds, "time limit in seconds (0: none)")
      ->check(CLI::Range(0.0, 1e9));
  plan->add_option("--max-states", args->max_states, "states the search may store (0: no limit)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 40));
  plan->add_flag("--stats", args->stats, "search statistics on stderr");
  plan->add_option(
      "--initial-state", args->initial_state,
      "plan (or validate) from the state where exactly these atoms hold, e.g. \"(at cup table) "
      "(hand-empty)\", instead of the task's initial state (which may be uncertain)");
  add_domain_options(*plan, args->domain_options);
  return {plan, [args] { return args->validate.empty() ? run_plan(*args) : run_validate(*args); }};
}

}  // namespace btcheck::cli
