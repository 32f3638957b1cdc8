// `btcheck init`: a JSON domain skeleton from node models (a <TreeNodesModel>, e.g. Nav2's
// nav2_tree_nodes.xml) and the trees that use them: every node that is not built in, with its
// ports, each leaf as an action or condition that does nothing yet and each control or
// decorator as a node that behaves like its child, all marked `"draft": true` so that
// `btcheck api` lists them and `btcheck lint --domain` warns (BT042) until the user fills them
// in (docs/domain-format.md "Starting from a node model").
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/tree/tree.hpp"

namespace btcheck::verify {

struct SkeletonInput {
  std::string domain_name;
  std::vector<std::string> model_files;   // shown in the description
  std::vector<tree::NodeModel> models;    // in the order read; the first of an ID wins
  std::vector<tree::TreeDocument> trees;  // their node types the models do not declare
};

struct Skeleton {
  nlohmann::ordered_json domain;
  int actions = 0, conditions = 0, nodes = 0;
  // Node types of the trees that no model declares and whose category the XML does not say
  // (a compact `<Foo/>`): written as actions, and listed here so the command can say so.
  std::vector<std::string> guessed_actions;
};

Skeleton domain_skeleton(const SkeletonInput& input);

}  // namespace btcheck::verify
