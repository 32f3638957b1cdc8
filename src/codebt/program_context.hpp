// What every pass over a Code-BT program shares (program.cpp runs them): the units, the API
// library as the code calls it, the functions found, where the passes are, and the findings.
// Findings are made here only, so that every one is mapped into its unit's file and an earlier
// round's is downgraded in one place. Private to src/codebt.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "btcheck/codebt/program.hpp"
#include "btcheck/diagnostics/rule.hpp"
#include "codebt/code_rules.hpp"
#include "codebt/text_lines.hpp"

namespace btcheck::codebt::detail {

// An API of the library as the code sees it.
struct Api {
  enum class Kind { condition, action, query };
  Kind kind = Kind::condition;
  std::string name;  // as the code calls it: python_identifier(domain name)
  const std::vector<domain::Parameter>* params = nullptr;
  const domain::Query* query = nullptr;
  std::string domain_name;                   // as the domain declares it: the tree's node type
  const std::string* description = nullptr;  // the library's words for it (may be empty)
};

std::string_view kind_name(Api::Kind kind);

// The domain's APIs by the name the code calls them.
class ApiIndex {
 public:
  explicit ApiIndex(const domain::Domain& domain);

  const Api* find(const std::string& name) const;
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<Api>& all() const { return apis_; }

 private:
  void add(Api api);

  std::vector<Api> apis_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::string> names_;
};

// A function of the program, in definition order over all units.
struct FunctionEntry {
  std::string name;
  std::size_t unit = 0;
  const Stmt* def = nullptr;
  std::set<std::string> callees;
  std::set<std::string> later_callees;  // calls of functions defined after it (CB014)
};

class ProgramContext {
 public:
  ProgramContext(const std::vector<ProgramUnit>& units, const domain::Domain& domain,
                 const ProgramOptions& options);

  const std::vector<ProgramUnit>& units() const { return units_; }
  const domain::Domain& domain() const { return domain_; }
  const ProgramOptions& options() const { return options_; }
  const ApiIndex& apis() const { return apis_; }
  // The type of an object the code may name: a constant of the domain or (winning) an object of
  // the task; nullptr when it is neither.
  const std::string* object_type(const std::string& object) const;

  // --- the functions -------------------------------------------------------------------------
  std::vector<FunctionEntry>& functions() { return functions_; }
  const std::vector<FunctionEntry>& functions() const { return functions_; }
  // Index in functions() of the function `name`; functions().size() when there is none.
  std::size_t function_index(const std::string& name) const;
  void add_function(FunctionEntry function);

  // --- where the passes are ------------------------------------------------------------------
  void enter_unit(std::size_t unit) {
    unit_ = unit;
    in_function_ = false;
  }
  void enter_function(std::size_t function);  // also enters its unit
  std::size_t current_function() const { return function_; }
  const FunctionEntry& function() const { return functions_[function_]; }
  const ProgramUnit& unit() const { return units_[unit_]; }

  // --- locations, quotes and findings --------------------------------------------------------
  // A position in the current unit's code, in its file.
  SourceLocation location(int line, int column) const;
  // The same position in the code itself, for code embedded in a JSON answer (its file is the
  // code's source name); unknown for a unit whose code is its file.
  SourceLocation code_location(int line, int column) const;
  SourceLocation location_in(std::size_t unit, const Span& span) const;
  // The code of `span` in the current unit, to quote in messages and fixes ("" when unknown).
  std::string source_text(const Span& span) const;

  // A finding of `rule` on `span` of the current unit, at the rule's default severity or at
  // `case_severity` (see Rule::finding). An earlier round's finding is at most a warning.
  Diagnostic& report(const Rule& rule, const Span& span, std::string message, std::string help);
  Diagnostic& report(const Rule& rule, Severity case_severity, const Span& span,
                     std::string message, std::string help);
  // A finding of `rule` at a place outside the code (the API selection's file).
  void report_at(const Rule& rule, const SourceLocation& where, std::string message,
                 std::string help);
  // Gives `finding` a one-edit fix replacing `span` (inserting at its start when `insertion`),
  // when the current unit's text can be edited.
  void attach_fix(Diagnostic& finding, std::string message, const Span& span,
                  std::string replacement, bool insertion = false) const;

  // Conditions and actions (domain names) the program calls, in any round.
  std::set<std::string>& called_apis() { return called_apis_; }

  const std::vector<Diagnostic>& findings() const { return findings_; }
  Diagnostic& finding(std::size_t index) { return findings_[index]; }
  std::size_t unit_index() const { return unit_; }
  std::vector<Diagnostic> take_findings() { return std::move(findings_); }

 private:
  bool fixes_allowed() const;
  // Where `span` is in the current unit's code, for a unit embedded in a JSON answer.
  CodePosition code_position(const Span& span) const;

  const std::vector<ProgramUnit>& units_;
  const domain::Domain& domain_;
  const ProgramOptions& options_;
  ApiIndex apis_;
  // Object name -> type: the domain's constants, then the task's objects (which win), as the
  // simulator resolves them; one lookup per argument.
  std::unordered_map<std::string, std::string> object_types_;
  std::vector<FunctionEntry> functions_;
  std::unordered_map<std::string, std::size_t> function_index_;  // name -> functions_ index
  std::size_t function_ = 0;
  bool in_function_ = false;  // function_ is the function the passes are in
  std::size_t unit_ = 0;
  mutable std::vector<std::unique_ptr<TextLines>> unit_lines_;  // see source_text
  std::set<std::string> called_apis_;
  std::vector<Diagnostic> findings_;
};

}  // namespace btcheck::codebt::detail
