// What every check of the verifier sees: the document, the options, the node models by ID and
// the findings list. Private to src/verify.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/sim/node_kind.hpp"
#include "btcheck/verify/verify.hpp"
#include "verify/tree_rules.hpp"

namespace btcheck::verify::detail {

// What a node's type resolves to, most specific first: built-in, node model, domain API.
struct ResolvedNode {
  const sim::NodeKind* builtin = nullptr;  // a built-in kind of the file's format
  const tree::NodeModel* model = nullptr;
  const domain::Action* action = nullptr;
  const domain::Condition* condition = nullptr;
  const domain::Predicate* predicate = nullptr;  // a PDDL predicate used as a condition
  bool known() const { return builtin || model || action || condition || predicate; }
};

// What one lint run shares: the document and options, the node types they make known, and the
// findings, which every check adds through add().
class TreeLintContext {
 public:
  TreeLintContext(const tree::TreeDocument& document, const VerifyOptions& options,
                  std::vector<Diagnostic>& findings);

  const tree::TreeDocument& document() const { return document_; }
  const VerifyOptions& options() const { return options_; }
  bool v3() const { return document_.dialect != tree::Dialect::btcpp_v4; }
  bool has_models() const { return !models_.empty(); }
  const tree::NodeModel* find_model(const std::string& id) const;
  ResolvedNode resolve(const tree::Node& node) const;
  // Names for did-you-mean: built-ins of the file's format, models, domain APIs.
  const std::vector<std::string>& known_types() const { return known_types_; }

  // A finding of `rule` at its default severity, or at `case_severity` for a case the rule
  // reports differently (see Rule::finding).
  Diagnostic& add(const Rule& rule, SourceLocation where, std::string message,
                  std::string help = {});
  Diagnostic& add(const Rule& rule, Severity case_severity, SourceLocation where,
                  std::string message, std::string help = {});
  std::size_t error_count() const;

 private:
  const tree::TreeDocument& document_;
  const VerifyOptions& options_;
  std::vector<Diagnostic>& findings_;
  std::map<std::string, const tree::NodeModel*, std::less<>> models_;
  std::vector<tree::NodeModel> domain_models_;  // the domain's own nodes (domain::CustomNode)
  std::vector<std::string> known_types_;
};

// The checks, one family per file.
void check_nodes(TreeLintContext& context);            // node_checks.cpp: BT002-008, 017, 019-026
void check_tree_graph(TreeLintContext& context);       // tree_graph.cpp: BT009-016
void check_blackboard_flow(TreeLintContext& context);  // dataflow.cpp: BT018
void check_with_task(TreeLintContext& context);        // task_checks.cpp: BT027-031
void check_tamp_profile(TreeLintContext& context);     // tamp_profile.cpp: TP001-005
// xml_wellformed.cpp: BT001 for what XML forbids but tinyxml2 accepts.
void check_xml_wellformed(std::string_view text, const std::string& file,
                          std::vector<Diagnostic>& findings);

// "`text`"
inline std::string ticked(std::string_view text) {
  return '`' + std::string(text) + '`';
}

// The one name of `candidates` that `name` is a one-off typo of: the only one that differs
// from it in case alone, or else the only one a single edit away; nullopt otherwise (and when
// `name` is itself a candidate). A fix, or a finding that only a typo justifies, needs that.
std::optional<std::string> one_off_name(std::string_view name,
                                        const std::vector<std::string>& candidates);
// Equal but for ASCII case.
bool lowered_equal(std::string_view a, std::string_view b);

// "{key}" -> "key" (also "{=}" -> "="); "" when `value` is not a blackboard reference.
std::string blackboard_key_of(std::string_view value);

}  // namespace btcheck::verify::detail
