// The `CB` rule catalogues. docs/rules.md documents every rule registered here (a test checks
// both ways); codes never change meaning.
#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/response.hpp"

#include "codebt/code_rules.hpp"

namespace btcheck::codebt {

const RuleCatalogue& program_rule_catalogue() {
  static const RuleCatalogue catalogue({
      &rules::python_syntax_error,   &rules::statement_not_allowed,
      &rules::condition_not_allowed, &rules::unused_call_result,
      &rules::return_not_boolean,    &rules::missing_return,
      &rules::unreachable_code,      &rules::several_statements_in_block,
      &rules::if_without_else,       &rules::elif_used,
      &rules::and_or_used,           &rules::branches_not_a_pattern,
      &rules::unknown_function,      &rules::call_before_definition,
      &rules::wrong_arguments,       &rules::argument_not_literal,
      &rules::wrong_kind_of_call,    &rules::wrong_object,
      &rules::bad_signature,         &rules::name_clash,
      &rules::code_outside_function, &rules::missing_docstring,
      &rules::no_function,           &rules::unused_function,
      &rules::api_not_selected,      &rules::selected_api_unused,
  });
  return catalogue;
}

const RuleCatalogue& response_rule_catalogue() {
  static const RuleCatalogue catalogue({
      &rules::invalid_json,
      &rules::not_a_json_object,
      &rules::missing_key,
      &rules::wrong_type,
      &rules::unknown_key,
      &rules::unknown_selected_api,
      &rules::selected_api_wrong_kind,
      &rules::wrapper_removed,
      &rules::api_selected_twice,
      &rules::function_not_defined,
      &rules::selection_cannot_reach_goal,
  });
  return catalogue;
}

const std::vector<RuleInfo>& program_rules() {
  return program_rule_catalogue().infos();
}

const std::vector<RuleInfo>& response_rules() {
  return response_rule_catalogue().infos();
}

}  // namespace btcheck::codebt
