// check_program: the passes over a Code-BT program (program_passes.hpp) and the assembly of
// the converted tree. The rules and the conversion run as one walk over the code: each block is
// judged and, when it follows the rules, turned into the node it stands for.
#include "btcheck/codebt/program.hpp"

#include <algorithm>

#include "codebt/program_passes.hpp"

namespace btcheck::codebt {
namespace {

bool has_error(const std::vector<Diagnostic>& findings) {
  return std::any_of(findings.begin(), findings.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

tree::TreeDocument document_of(const std::vector<ProgramUnit>& units,
                               std::vector<tree::BehaviorTree> trees, const std::string& main) {
  tree::TreeDocument document;
  document.dialect = tree::Dialect::btcpp_v4;
  document.main_tree = main;
  document.trees = std::move(trees);
  for (const auto& unit : units)
    document.files.push_back(unit.file);
  if (!units.empty()) document.where = {units.back().file, 1, 1};
  return document;
}

}  // namespace

ProgramResult check_program(const std::vector<ProgramUnit>& units, const domain::Domain& domain,
                            const ProgramOptions& options) {
  detail::ProgramContext context(units, domain, options);
  detail::collect_functions(context);
  detail::BlockConverter converter(context);
  std::vector<tree::BehaviorTree> trees;
  for (std::size_t f = 0; f < context.functions().size(); ++f) {
    context.enter_function(f);
    if (auto tree = converter.function_tree()) trees.push_back(std::move(*tree));
  }
  ProgramResult result;
  for (const auto& f : context.functions()) {
    result.function_names.push_back(f.name);
    if (units[f.unit].under_check) result.checked_functions.push_back(f.name);
  }
  const std::string main = detail::main_function(context);
  detail::report_unused_functions(context, main);
  detail::report_unused_selection(context);
  result.findings = context.take_findings();
  if (!has_error(result.findings) && !main.empty())
    result.tree = document_of(units, std::move(trees), main);
  return result;
}

}  // namespace btcheck::codebt
