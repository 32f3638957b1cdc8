// The static verifier for behaviour-tree XML (`btcheck lint tree.xml`): reads a file leniently
// (a problem is a finding, not the end of the reading) and checks it against the BT.CPP
// dialect rules, the node models (<TreeNodesModel> in the file or given separately), a domain's
// API library and, with a task, what the simulator observes. Every finding has a rule id of the
// `BT` catalogue (tree_rule_catalogue(), documented in docs/rules.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/rule.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/sim/options.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::verify {

// File name (as in SourceLocation::file) -> the file's text (the report module's SourceMap).
using SourceTexts = std::map<std::string, std::string, std::less<>>;

struct VerifyOptions {
  const domain::Domain* domain = nullptr;  // --domain: leaves must be its APIs
  const domain::Task* task = nullptr;      // --task (needs domain): objects, simulation checks
  std::vector<tree::NodeModel> models;     // --model: node types besides the file's own models
  int max_depth = 32;                      // BT022: deeper nesting (within one tree) is reported
  sim::SimulationOptions simulation;       // for the --task checks
  std::vector<std::string> include_roots;  // --include-root (tree::ReadOptions::include_roots)
  // --profile tamp: also the `TP` rules, the TAMP paper's structure (tamp_rule_catalogue()).
  bool tamp_profile = false;
  // --blackboard: entries the application sets before the first tick (BT018 counts them as
  // written; with any declared, BT038 reports an entry read that nothing writes as an error).
  std::vector<std::string> blackboard;
};

struct TreeLint {
  std::vector<Diagnostic> findings;  // in the order found; renderers sort them
  SourceTexts sources;               // the file and every file it includes that could be read
};

// Lints one tree file and its includes. Malformed XML is a finding (BT001); only an input that
// cannot be read at all (missing file, a directory) throws InputError.
TreeLint lint_tree_file(const std::string& path, const VerifyOptions& options = {});
TreeLint lint_tree_text(const std::string& text, const std::string& file_name,
                        const VerifyOptions& options = {});

// The rules of the `BT` catalogue, registered by code, and what reports list of them (sorted
// by code).
const RuleCatalogue& tree_rule_catalogue();
const std::vector<RuleInfo>& tree_rules();
// The `TP` rules of `--profile tamp` (docs/rules.md, docs/generate.md).
const RuleCatalogue& tamp_rule_catalogue();
const std::vector<RuleInfo>& tamp_rules();

// Reads the <TreeNodesModel> of a file (e.g. Nav2's nav2_tree_nodes.xml) for `--model`: its
// node models and the blackboard entries it declares (<BlackboardEntry name="goal"/>, btcheck's
// extension, which VerifyOptions::blackboard takes). Throws InputError when the file is
// unusable or declares neither.
struct NodeModelFile {
  std::vector<tree::NodeModel> models;
  std::vector<std::string> blackboard;
};
NodeModelFile load_node_model_file(const std::string& path);

// The control and decorator nodes a domain declares (domain::CustomNode), as node models: the
// category and child counts of the kind that takes their children, and their own ports.
std::vector<tree::NodeModel> models_of_custom_nodes(const domain::Domain& domain);
std::vector<tree::NodeModel> load_node_models(const std::string& path);

}  // namespace btcheck::verify
