// `btcheck api`: print a domain's API library as Code-BT's phase 1 shows it to the LLM, or
// (--nodes) the built-in node kinds a tree can use besides the domain's APIs.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/codebt/prompt.hpp"
#include "btcheck/codebt/response.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/node_kind.hpp"
#include "cli/cli.hpp"
#include "cli/domain_input.hpp"

namespace btcheck::cli {
namespace {

struct ApiArgs {
  std::string domain;
  std::string task;
  std::string format = "python";
  std::vector<std::string> only;
  std::string selection;
  std::string prompt;  // "selection" or "code": the phase's whole prompt
  bool nodes = false;
  domain::DomainOptions domain_options;
};

// The APIs a phase-1 answer selected, plus every query (the answer does not choose queries).
// A response with errors, or without a selection, cannot say what to print: InputError.
std::vector<std::string> selected_names(const std::string& path, const domain::Domain& domain) {
  InputFileOptions options;
  options.what = "a response file";
  const std::string text = read_input_file(path, options);
  const codebt::ExtractedCode response = codebt::extract_code(text, path, &domain);
  for (const Diagnostic& finding : response.findings) {
    if (finding.severity == Severity::error) {
      throw InputError(finding.begin, finding.message + " [" + finding.rule_id + "]", finding.help);
    }
  }
  if (!response.selection) {
    throw InputError(SourceLocation{path, 0, 0},
                     "the response holds no API selection (`conditions` and `actions`)");
  }
  std::vector<std::string> names = response.selection->names();
  for (const auto& query : domain.queries)
    names.push_back(query.name);
  return names;
}

int run_api(const ApiArgs& args) {
  if (args.nodes) {
    std::cout << sim::node_kinds_markdown(sim::builtin_node_kinds());
    return kExitGood;
  }
  domain::Domain domain;
  std::optional<domain::Task> task;
  if (args.task.empty()) {
    domain = domain::load_domain(args.domain, args.domain_options);
  } else {
    auto loaded = domain::load_domain_and_task(args.domain, args.task, args.domain_options);
    domain = std::move(loaded.domain);
    task = std::move(loaded.task);
  }
  // The stubs are prompt material: what the reading noticed goes to stderr, not into them.
  print_domain_warnings(domain, std::cerr);
  codebt::ApiRenderOptions options;
  options.only = args.only;
  if (!args.selection.empty()) {
    const std::vector<std::string> selected = selected_names(args.selection, domain);
    if (options.only.empty()) {
      options.only = selected;
    } else {  // both apply: keep the --only names that the answer selected
      const std::vector<std::string> only = options.only;
      std::erase_if(options.only, [&](const std::string& name) {
        return std::find(selected.begin(), selected.end(), name) == selected.end();
      });
      if (options.only.empty()) {
        codebt::render_api_python(domain, {only, options.only_where, nullptr});  // unknown names
        throw InputError(SourceLocation{"--only", 0, 0},
                         "none of the --only names is among the APIs of " + args.selection);
      }
    }
  }
  options.only_where = SourceLocation{"--only", 0, 0};
  options.task = task ? &*task : nullptr;
  if (!args.prompt.empty()) {
    codebt::PromptOptions prompt;
    prompt.phase =
        args.prompt == "selection" ? codebt::PromptPhase::selection : codebt::PromptPhase::code;
    prompt.task = options.task;
    prompt.only = options.only;
    std::cout << codebt::render_prompt(domain, prompt);
    return kExitGood;
  }
  std::cout << (args.format == "markdown" ? codebt::render_api_markdown(domain, options)
                                          : codebt::render_api_python(domain, options));
  return kExitGood;
}

}  // namespace

Command add_api_command(CLI::App& app) {
  auto args = std::make_shared<ApiArgs>();
  CLI::App* api = app.add_subcommand(
      "api", "print a domain's API library as Python stubs or markdown (Code-BT prompt material)");
  CLI::Option* domain = api->add_option("domain", args->domain, "domain: .json or .pddl");
  CLI::Option* nodes = api->add_flag(
      "--nodes", args->nodes,
      "print the built-in node kinds (BehaviorTree.CPP's and which the simulator runs) as a "
      "markdown table, instead of a domain's APIs");
  nodes->excludes(domain);
  // The domain is required unless --nodes is given (CLI11's own wording for a missing one).
  api->parse_complete_callback([args, domain] {
    if (!args->nodes && domain->count() == 0) throw CLI::RequiredError(domain->get_name());
  });
  api->add_option("--format,-f", args->format, "python stubs or a markdown reference")
      ->check(CLI::IsMember({"python", "markdown"}));
  api->add_option("--task,-t", args->task,
                  "task: .json or .pddl; each parameter then lists the objects of its type");
  api->add_option("--only", args->only, "only these APIs (comma-separated names)")->delimiter(',');
  api->add_option("--selection", args->selection,
                  "a phase-1 answer ({\"conditions\": [...], \"actions\": [...]}): only its "
                  "APIs, and the queries");
  api->add_option("--prompt", args->prompt,
                  "print the whole prompt of a Code-BT phase instead: `selection` (phase 1) or "
                  "`code` (phase 2: the paper's rules, an example, the answer format)")
      ->check(CLI::IsMember({"selection", "code"}));
  add_domain_options(*api, args->domain_options);
  return {api, [args] { return run_api(*args); }};
}

}  // namespace btcheck::cli
