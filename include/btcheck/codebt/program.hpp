// A Code-BT program: checks Python code written in the Code-BT style against its rules
// (docs/rules.md, ids CB001-CB099) and converts it to a behaviour tree.
//
// A program is one or more units (files or LLM responses), in round order: earlier rounds
// first, the code under check last. Each function is a subtree; a function may call APIs of
// the library and functions defined before it. Conversion (docs/codebt.md):
//   if f(): REST else: return False        -> Sequence(f, REST)
//   if not f(): REST else: return True     -> Fallback(f, REST)
//   if f(): return True else: REST         -> Fallback(f, REST)
//   if not f(): return False else: REST    -> Sequence(f, REST)
// a REST that is `return True` leaves f alone; nested Sequences (Fallbacks) are flattened.
// A call to an earlier function becomes <SubTree ID=..>; an API call becomes <Condition> or
// <Action> by the API's kind, its arguments ports named after the API's parameters, and a
// query call in an argument (`locate("table")`) the object it names. Code calls an API by
// python_identifier(name) (api_library.hpp): PDDL's `door-open` is `door_open`.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/codebt/ast.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/rule.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::codebt {

// One parsed unit of the program.
struct ProgramUnit {
  std::string file;                   // the name findings and tree nodes use
  const Module* module = nullptr;     // its parsed code (must outlive the call)
  const std::string* code = nullptr;  // its text, for fixes and quoting (may be null)
  // Maps a position in the code (line, column, from 1) to the file: the identity for a .py
  // file, through the JSON string for an LLM response. Empty: the identity.
  std::function<SourceLocation(int line, int column)> locate;
  // For code inside a JSON string: the key of its decoded text among the reports' sources
  // (code_source_name(file)); findings then also carry their place in the code (in_code).
  std::string code_source;
  bool under_check = true;  // false for earlier rounds given as context
};

// One API named in a selection answer.
struct SelectedApi {
  std::string name;      // as the domain names it (`plug-in` even if the answer wrote `plug_in`)
  SourceLocation where;  // the string in the response
};

// Phase 1's answer: the conditions and actions chosen for a subtask. Names that are not in the
// library, or of the wrong kind, are findings and are left out of these lists.
struct ApiSelection {
  std::vector<SelectedApi> conditions;
  std::vector<SelectedApi> actions;

  std::vector<std::string> names() const;  // conditions then actions
};

struct ProgramOptions {
  // The paper allows neither; with this, `a() and b()` in an `if` test is
  // Sequence(a, b) and `a() or b()` Fallback(a, b), of calls only.
  bool allow_and_or = false;
  std::string main_function;           // empty: the last function of the last unit
  const domain::Task* task = nullptr;  // when given, object arguments are checked against it
  // Set: the conditions and actions phase 1 selected (response.hpp reads them). The code under
  // check may call no other (CB025), and should call each (CB026). Queries are never selected.
  std::optional<ApiSelection> selection;
  // CB026 counts the calls of every round; false skips it (a loop's subtask rounds, which use
  // part of the selection each).
  bool report_unused_selection = true;
};

struct ProgramResult {
  std::vector<Diagnostic> findings;  // in the order found (renderers sort them)
  // The converted tree, one <BehaviorTree> per function, when no finding is an error. Every
  // node's `where` is the code's position (mapped into its file): the source map.
  std::optional<tree::TreeDocument> tree;
  std::vector<std::string> function_names;     // all units, in definition order
  std::vector<std::string> checked_functions;  // those the code under check defines
};

// Checks and converts. Never throws for bad code; throws InputError when `main_function`
// names no function (it is an option, not code).
ProgramResult check_program(const std::vector<ProgramUnit>& units, const domain::Domain& domain,
                            const ProgramOptions& options = {});

// Every CB0xx rule, registered by code (src/codebt/code_rules.hpp), and what reports list of
// them (SARIF; docs/rules.md, which a test keeps in step with the catalogue).
const RuleCatalogue& program_rule_catalogue();
const std::vector<RuleInfo>& program_rules();

}  // namespace btcheck::codebt
