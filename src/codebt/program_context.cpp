#include "codebt/program_context.hpp"

#include <algorithm>

#include "btcheck/codebt/api_library.hpp"

namespace btcheck::codebt::detail {
namespace {

std::unordered_map<std::string, std::string> object_types(const domain::Domain& domain,
                                                          const domain::Task* task) {
  std::unordered_map<std::string, std::string> types;
  for (const auto& c : domain.constants)
    types[c.name] = c.type;
  if (task != nullptr)
    for (const auto& o : task->objects)
      types[o.name] = o.type;
  return types;
}

SourceLocation location_in_unit(const ProgramUnit& unit, int line, int column) {
  if (unit.locate) return unit.locate(line, column);
  return {unit.file, line, column};
}

}  // namespace

std::string_view kind_name(Api::Kind kind) {
  switch (kind) {
    case Api::Kind::condition:
      return "condition";
    case Api::Kind::action:
      return "action";
    case Api::Kind::query:
      return "query";
  }
  return "api";
}

ApiIndex::ApiIndex(const domain::Domain& domain) {
  for (const auto& condition : domain.conditions)
    add({Api::Kind::condition,
         condition.name,
         &condition.params,
         nullptr,
         {},
         &condition.description});
  for (const auto& action : domain.actions)
    add({Api::Kind::action, action.name, &action.params, nullptr, {}, &action.description});
  if (domain.predicates_are_conditions)
    for (const auto& predicate : domain.predicates)
      add({Api::Kind::condition,
           predicate.name,
           &predicate.params,
           nullptr,
           {},
           &predicate.description});
  for (const auto& query : domain.queries)
    add({Api::Kind::query, query.name, &query.params, &query, {}, &query.description});
}

const Api* ApiIndex::find(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? nullptr : &apis_[it->second];
}

void ApiIndex::add(Api api) {
  api.domain_name = api.name;
  api.name = python_identifier(api.name);
  if (index_.count(api.name) != 0) return;  // the first declaration wins, as in the simulator
  index_.emplace(api.name, apis_.size());
  names_.push_back(api.name);
  apis_.push_back(std::move(api));
}

ProgramContext::ProgramContext(const std::vector<ProgramUnit>& units, const domain::Domain& domain,
                               const ProgramOptions& options)
    : units_(units),
      domain_(domain),
      options_(options),
      apis_(domain),
      object_types_(object_types(domain, options.task)),
      unit_lines_(units.size()) {}

const std::string* ProgramContext::object_type(const std::string& object) const {
  const auto known = object_types_.find(object);
  return known == object_types_.end() ? nullptr : &known->second;
}

std::size_t ProgramContext::function_index(const std::string& name) const {
  const auto it = function_index_.find(name);
  return it == function_index_.end() ? functions_.size() : it->second;
}

void ProgramContext::add_function(FunctionEntry function) {
  function_index_.emplace(function.name, functions_.size());
  functions_.push_back(std::move(function));
}

void ProgramContext::enter_function(std::size_t function) {
  function_ = function;
  in_function_ = true;
  unit_ = functions_[function].unit;
}

SourceLocation ProgramContext::location(int line, int column) const {
  return location_in_unit(units_[unit_], line, column);
}

SourceLocation ProgramContext::code_location(int line, int column) const {
  const ProgramUnit& unit = units_[unit_];
  if (unit.code_source.empty()) return {};
  return {unit.code_source, line, column};
}

SourceLocation ProgramContext::location_in(std::size_t unit, const Span& span) const {
  return location_in_unit(units_[unit], span.line, span.column);
}

// The unit's line index is built on first use, so that quoting stays O(1) per finding
// (scanning from the start made 50,000 findings quadratic).
std::string ProgramContext::source_text(const Span& span) const {
  const std::string* code = units_[unit_].code;
  if (code == nullptr) return {};
  std::unique_ptr<TextLines>& lines = unit_lines_[unit_];
  if (!lines) lines = std::make_unique<TextLines>(*code);
  const std::size_t begin = lines->offset_of(span.line, span.column);
  const std::size_t end = lines->offset_of(span.end_line, span.end_column);
  return end > begin ? code->substr(begin, end - begin) : std::string();
}

Diagnostic& ProgramContext::report(const Rule& rule, const Span& span, std::string message,
                                   std::string help) {
  return report(rule, rule.severity, span, std::move(message), std::move(help));
}

Diagnostic& ProgramContext::report(const Rule& rule, Severity case_severity, const Span& span,
                                   std::string message, std::string help) {
  Diagnostic finding =
      rule.finding(case_severity, location(std::max(span.line, 1), std::max(span.column, 1)),
                   std::move(message), std::move(help));
  if (span.end_line > 0 && (span.end_line > span.line || span.end_column > span.column))
    finding.end = location(span.end_line, span.end_column);
  if (!units_[unit_].code_source.empty()) finding.in_code = code_position(span);
  if (!units_[unit_].under_check) {
    // Earlier rounds were accepted before; their problems are still reported (the assembled
    // program is what converts) but do not fail this round.
    finding.severity = std::min(finding.severity, Severity::warning);
    finding.message += " (in an earlier round)";
  }
  findings_.push_back(std::move(finding));
  return findings_.back();
}

void ProgramContext::report_at(const Rule& rule, const SourceLocation& where, std::string message,
                               std::string help) {
  findings_.push_back(rule.finding(where, std::move(message), std::move(help)));
}

CodePosition ProgramContext::code_position(const Span& span) const {
  CodePosition at;
  at.source = units_[unit_].code_source;
  at.line = std::max(span.line, 1);
  at.column = std::max(span.column, 1);
  if (span.end_line > 0 && (span.end_line > span.line || span.end_column > span.column)) {
    at.end_line = span.end_line;
    at.end_column = span.end_column;
  }
  if (in_function_) at.function = functions_[function_].name;
  return at;
}

// Edits are made on the file's text; inside a JSON string they would need escaping.
bool ProgramContext::fixes_allowed() const {
  return !units_[unit_].locate && units_[unit_].code != nullptr;
}

void ProgramContext::attach_fix(Diagnostic& finding, std::string message, const Span& span,
                                std::string replacement, bool insertion) const {
  if (!fixes_allowed()) return;
  TextEdit edit;
  edit.begin = location(span.line, span.column);
  if (!insertion) edit.end = location(span.end_line, span.end_column);
  edit.replacement = std::move(replacement);
  finding.fix = Fix{std::move(message), {std::move(edit)}};
}

}  // namespace btcheck::codebt::detail
