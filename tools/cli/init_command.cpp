// `btcheck init`: a domain skeleton from node models and trees (verify/skeleton.hpp), the
// first step of annotating an existing BehaviorTree.CPP application: every node the models
// declare or the trees use, as a draft entry the user fills in. Exit codes: 0 written, 2
// unusable input (a model or tree that cannot be read, an output that exists or is an input).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/skeleton.hpp"
#include "btcheck/verify/verify.hpp"
#include "cli/cli.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

struct InitArgs {
  std::vector<std::string> models;
  std::vector<std::string> trees;
  std::string output;
  std::string name;
  bool force = false;
};

int run_init(const InitArgs& args) {
  if (args.models.empty() && args.trees.empty())
    throw InputError(SourceLocation{}, "`btcheck init` needs a --model or a --tree to start from",
                     "e.g. btcheck init --model nav2_tree_nodes.xml -o domain.json");
  verify::SkeletonInput input;
  RunInputs inputs;
  for (const std::string& path : args.models) {
    verify::NodeModelFile file = verify::load_node_model_file(path);
    input.models.insert(input.models.end(), file.models.begin(), file.models.end());
    input.model_files.push_back(path);
    inputs.add(path);
  }
  for (const std::string& path : args.trees) {
    tree::TreeDocument document = tree::load_tree_file(path);
    inputs.add(document);
    input.trees.push_back(std::move(document));
  }
  const std::string& first = args.models.empty() ? args.trees.front() : args.models.front();
  input.domain_name = args.name.empty() ? std::filesystem::path(first).stem().string() : args.name;
  if (!args.output.empty() && args.output != "-" && !args.force &&
      std::filesystem::exists(args.output))
    throw InputError(SourceLocation{args.output, 0, 0},
                     "the output exists; `btcheck init` writes a new domain and would replace "
                     "the annotations in it",
                     "choose another file, or give --force to replace it");
  const verify::Skeleton skeleton = verify::domain_skeleton(input);
  write_result(args.output, skeleton.domain.dump(1) + "\n", inputs);
  std::cerr << fmt::format(
      "btcheck init: {} action{}, {} condition{}, {} node{} written as "
      "drafts; fill them in and remove each `\"draft\": true`\n",
      skeleton.actions, skeleton.actions == 1 ? "" : "s", skeleton.conditions,
      skeleton.conditions == 1 ? "" : "s", skeleton.nodes, skeleton.nodes == 1 ? "" : "s");
  if (!skeleton.guessed_actions.empty())
    std::cerr << fmt::format(
        "  note: no model or tag says whether {}{} an action or a condition; "
        "written as action{}\n",
        fmt::join(skeleton.guessed_actions, ", "),
        skeleton.guessed_actions.size() == 1 ? " is" : " are",
        skeleton.guessed_actions.size() == 1 ? "" : "s");
  return kExitGood;
}

}  // namespace

Command add_init_command(CLI::App& app) {
  auto args = std::make_shared<InitArgs>();
  CLI::App* init = app.add_subcommand(
      "init", "write a domain skeleton (JSON) from node models and trees, to annotate");
  init->add_option("--model,-m", args->models,
                   "a file with a <TreeNodesModel> (e.g. nav2_tree_nodes.xml); repeatable");
  init->add_option("--tree", args->trees, "tree files whose node types to include; repeatable");
  init->add_option("--output,-o", args->output, "the domain file to write (default: stdout)");
  init->add_option("--name", args->name, "the domain's name (default: the first file's stem)");
  init->add_flag("--force", args->force, "replace an existing output file");
  return {init, [args] { return run_init(*args); }};
}

}  // namespace btcheck::cli
