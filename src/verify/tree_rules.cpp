// The `BT` rule catalogue. docs/rules.md documents every rule registered here (a test checks
// both ways); codes never change meaning.
#include "btcheck/domain/besim_rules.hpp"
#include "btcheck/verify/verify.hpp"

#include "verify/tree_rules.hpp"

namespace btcheck::verify {

const RuleCatalogue& tree_rule_catalogue() {
  static const RuleCatalogue catalogue({
      &rules::not_well_formed_xml,
      &rules::unknown_node_type,
      &rules::wrong_child_count,
      &rules::missing_required_port,
      &rules::unknown_port,
      &rules::port_value_not_convertible,
      &rules::parallel_threshold_too_large,
      &rules::category_tag_mismatch,
      &rules::no_main_tree,
      &rules::unknown_main_tree,
      &rules::duplicate_tree_id,
      &rules::unknown_subtree,
      &rules::subtree_recursion,
      &rules::unused_tree,
      &rules::missing_include,
      &rules::include_cycle,
      &rules::literal_output_port,
      &rules::read_before_write,
      &rules::several_async_reactive_children,
      &rules::dead_children,
      &rules::missing_format,
      &rules::tree_too_deep,
      &rules::invalid_structure,
      &rules::unknown_api,
      &rules::wrong_api_parameters,
      &rules::wrong_object,
      &rules::never_ticked,
      &rules::condition_never_varies,
      &rules::precondition_never_held,
      &rules::not_simulated,
      &rules::simulation_verdict,
      &rules::expansion_too_large,
      &rules::besim_class_ignored,
      &rules::explicit_child_of_reactive_sequence,
      &rules::several_async_sequences,
      &rules::never_written,
      &rules::tree_id_is_node_type,
      &rules::literal_into_untyped_entry,
      &rules::script_does_not_parse,
      &rules::draft_annotation,
      &domain::rules::besim_unknown_key,
      &domain::rules::unused_annotation,
  });
  return catalogue;
}

const std::vector<RuleInfo>& tree_rules() {
  return tree_rule_catalogue().infos();
}

}  // namespace btcheck::verify
