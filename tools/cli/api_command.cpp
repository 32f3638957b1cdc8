// `btcheck api`: print a domain's API library as Code-BT's phase 1 shows it to the LLM.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/domain/domain.hpp"
#include "cli/cli.hpp"

namespace btcheck::cli {
namespace {

struct ApiArgs {
  std::string domain;
  std::string task;
  std::string format = "python";
  std::vector<std::string> only;
};

int run_api(const ApiArgs& args) {
  const domain::Domain domain = domain::load_domain(args.domain);
  std::optional<domain::Task> task;
  if (!args.task.empty()) task = domain::load_task(args.task, domain);
  codebt::ApiRenderOptions options;
  options.only = args.only;
  options.only_where = SourceLocation{"--only", 0, 0};
  options.task = task ? &*task : nullptr;
  std::cout << (args.format == "markdown" ? codebt::render_api_markdown(domain, options)
                                          : codebt::render_api_python(domain, options));
  return kExitGood;
}

}  // namespace

Command add_api_command(CLI::App& app) {
  auto args = std::make_shared<ApiArgs>();
  CLI::App* api = app.add_subcommand(
      "api", "print a domain's API library as Python stubs or markdown (Code-BT prompt material)");
  api->add_option("domain", args->domain, "domain: .json or .pddl")->required();
  api->add_option("--format,-f", args->format, "python stubs or a markdown reference")
      ->check(CLI::IsMember({"python", "markdown"}));
  api->add_option("--task,-t", args->task,
                  "task: .json or .pddl; each parameter then lists the objects of its type");
  api->add_option("--only", args->only, "only these APIs (comma-separated names)")->delimiter(',');
  return {api, [args] { return run_api(*args); }};
}

}  // namespace btcheck::cli
