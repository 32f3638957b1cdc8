// `btcheck generate`: a behaviour tree from a plan (planned here unless --plan is given), in the
// TAMP paper's structure (tamp), as one Sequence (sequence) or backward chained (ppa);
// docs/generate.md. Exit codes: 0 written, 1 no plan was found, 2 unusable input.
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/plan/generate.hpp"
#include "btcheck/plan/plan_file.hpp"
#include "btcheck/plan/planner.hpp"
#include "btcheck/plan/validate.hpp"
#include "cli/cli.hpp"
#include "cli/domain_input.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

struct GenerateArgs {
  std::string domain;
  std::string task;
  std::string plan;
  std::string style = "tamp";
  std::string output;
  std::string initial_state;
  double max_seconds = plan::PlanOptions{}.max_seconds;
  std::size_t max_states = plan::PlanOptions{}.max_states;
  domain::DomainOptions domain_options;
};

std::string lowercase(std::string text) {
  for (char& c : text)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The plan's steps as the planner gives them, from a plan file validated from `initial`.
std::vector<plan::PlanStep> read_steps(const GenerateArgs& args,
                                       const domain::DomainAndTask& loaded,
                                       const std::vector<domain::GroundAtom>& initial) {
  InputFileOptions file_options;
  file_options.what = "a plan file";
  const std::string text = read_input_file(args.plan, file_options);
  const std::vector<plan::WrittenStep> written = plan::read_plan(text, args.plan);
  const plan::PlanCheck check = plan::validate_plan(loaded.domain, loaded.task, written, &initial);
  if (!check.valid) {
    const Diagnostic& problem = check.problems.front();
    throw InputError(problem.begin,
                     "the plan is not valid from the state it is generated for: " + problem.message,
                     problem.help);
  }
  std::vector<plan::PlanStep> steps;
  for (const auto& w : written) {
    plan::PlanStep step;
    for (std::size_t a = 0; a < loaded.domain.actions.size(); ++a) {
      if (lowercase(loaded.domain.actions[a].name) == lowercase(w.action))
        step.action = static_cast<int>(a);
    }
    // Objects as the task spells them (the validator matched them case-insensitively).
    for (const auto& arg : w.args) {
      std::string name = arg;
      for (const auto* objects : {&loaded.task.objects, &loaded.domain.constants}) {
        for (const auto& o : *objects)
          if (lowercase(o.name) == lowercase(arg)) name = o.name;
      }
      step.args.push_back(name);
    }
    step.text = "(" + loaded.domain.actions[static_cast<std::size_t>(step.action)].name;
    for (const auto& a : step.args)
      step.text += " " + a;
    step.text += ")";
    steps.push_back(std::move(step));
  }
  return steps;
}

int run_generate(const GenerateArgs& args) {
  const domain::DomainAndTask loaded =
      domain::load_domain_and_task(args.domain, args.task, args.domain_options);
  print_domain_warnings(loaded.domain, std::cerr);
  const std::vector<domain::GroundAtom> initial =
      args.initial_state.empty()
          ? plan::nominal_initial_state(loaded.domain, loaded.task)
          : domain::parse_ground_atom_list(args.initial_state, {"--initial-state", 0, 0});
  const plan::TreeStyle style = args.style == "sequence" ? plan::TreeStyle::sequence
                                : args.style == "ppa"    ? plan::TreeStyle::ppa
                                                         : plan::TreeStyle::tamp;
  if (style == plan::TreeStyle::tamp && args.output.empty()) {
    throw InputError({"--output", 0, 0}, "--style tamp writes several files: give -o DIR",
                     "e.g. btcheck generate ... --style tamp -o trees/");
  }
  std::vector<plan::PlanStep> steps;
  if (!args.plan.empty()) {
    steps = read_steps(args, loaded, initial);
  } else {
    plan::PlanOptions options;
    options.max_seconds = args.max_seconds;
    options.max_states = args.max_states;
    options.initial_state = initial;
    const plan::PlanResult result = plan::find_plan(loaded.domain, loaded.task, options);
    for (const auto& note : result.notes)
      std::cerr << "btcheck: note: " << note << "\n";
    if (result.status != plan::PlanStatus::solved) {
      std::cerr << "btcheck: no plan, so no tree: " << result.reason << "\n";
      return kExitNotGood;
    }
    steps = result.steps;
  }
  const plan::GeneratedTrees trees =
      plan::generate_trees(loaded.domain, loaded.task, initial, steps, style);
  for (const auto& note : trees.notes)
    std::cerr << "btcheck: note: " << note << "\n";
  RunInputs inputs;
  inputs.add(loaded.domain);
  inputs.add(loaded.task);
  if (!args.plan.empty()) inputs.add(args.plan);
  if (args.output.empty() || args.output == "-") {
    write_result(args.output, trees.files.front().text, inputs);
    return kExitGood;
  }
  std::error_code error;
  std::filesystem::create_directories(args.output, error);
  if (error) {
    throw InputError({args.output, 0, 0},
                     fmt::format("cannot create the output folder: {}", error.message()));
  }
  for (const auto& file : trees.files) {
    const std::string path = (std::filesystem::path(args.output) / file.name).string();
    write_result(path, file.text, inputs);
    std::cerr << "btcheck: wrote " << path << "\n";
  }
  return kExitGood;
}

}  // namespace

Command add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* generate = app.add_subcommand(
      "generate",
      "write a behaviour tree from a plan: the TAMP paper's structure (tamp), one "
      "Sequence (sequence) or backward chaining (ppa)");
  generate->add_option("--domain,-d", args->domain, "domain: .json or .pddl")->required();
  generate->add_option("--task,-t", args->task, "task: .json or .pddl")->required();
  generate->add_option("--plan", args->plan,
                       "the plan (IPC plan file or FF output); planned here when not given");
  generate->add_option("--style", args->style, "tree structure")
      ->check(CLI::IsMember({"tamp", "sequence", "ppa"}));
  generate->add_option("--output,-o", args->output,
                       "folder for the files (tamp: required; sequence, ppa: stdout when not "
                       "given)");
  generate->add_option(
      "--initial-state", args->initial_state,
      "the state the plan is for, e.g. \"(at cup table) (hand-empty)\"; default: the task's "
      "nominal state (one-of groups' first atoms, unknown geometric atoms true)");
  generate->add_option("--max-states", args->max_states,
                       "states the planner's search may store (0: no limit)");
  generate->add_option("--max-seconds", args->max_seconds, "planning time limit (0: none)")
      ->check(CLI::Range(0.0, 1e9));
  add_domain_options(*generate, args->domain_options);
  return {generate, [args] { return run_generate(*args); }};
}

}  // namespace btcheck::cli
