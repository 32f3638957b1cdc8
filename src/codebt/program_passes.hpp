// The passes over a Code-BT program (program.cpp runs them), one family of rules per file, and
// the converter that turns the blocks that follow them into nodes. They run as one walk over
// the code, so findings keep the order in which the code is read:
//   function_rules.cpp   CB019-CB021, CB023, CB024 and the main function: the top level
//   statement_rules.cpp  CB002, CB004, CB019 (a nested def): statements Code-BT has no node for
//   structure_rules.cpp  CB003, CB005-CB012, CB017 (`not` of an action), CB022: the shape of
//                        blocks and if-else structures
//   call_rules.cpp       CB013-CB018 (and CB002 for `print`): calls and their arguments; a
//                        good call becomes its leaf
//   block_converter.cpp  no rules: blocks -> Sequence / Fallback / SubTree nodes
// Private to src/codebt.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "btcheck/tree/tree.hpp"
#include "codebt/program_context.hpp"

namespace btcheck::codebt::detail {

// What a block of code stands for: a constant result (`return True`), a node, or nothing (it
// broke a rule, already reported).
struct Piece {
  enum class Kind { invalid, constant, node };
  Kind kind = Kind::invalid;
  bool value = false;
  tree::Node node;

  static Piece constant_of(bool v) { return {Kind::constant, v, {}}; }
  static Piece node_of(tree::Node n) { return {Kind::node, false, std::move(n)}; }
  bool is_constant(bool v) const { return kind == Kind::constant && value == v; }
};

// --- function_rules.cpp ----------------------------------------------------------------------

// Finds every unit's functions (context.functions()), reporting what the top level may not hold.
void collect_functions(ProgramContext& context);
// --main, or the last function; "" for a program without functions. Throws InputError when
// --main names no function (it is an option, not code).
std::string main_function(const ProgramContext& context);
void report_unused_functions(ProgramContext& context, const std::string& main);

// --- statement_rules.cpp ---------------------------------------------------------------------

bool is_docstring(const Stmt& stmt);
std::string describe_statement(const Stmt& stmt);  // "an `if`", "a call to `f`" ...
// Reports a statement kind Code-BT never allows (imports, loops, assignments ...); false for
// the others.
bool report_forbidden_statement(ProgramContext& context, const Stmt& stmt);

class CallRules;
// A statement in a block that is neither an `if` nor a `return`; a call in it is still checked.
void report_stray_statement(ProgramContext& context, CallRules& calls, const Stmt& stmt);

// --- structure_rules.cpp ---------------------------------------------------------------------

void report_missing_docstring(ProgramContext& context, const Span& def_name);
void report_unreachable(ProgramContext& context, const Stmt& returning, const Stmt& first_after,
                        const Stmt& last);
void report_second_statement(ProgramContext& context, const Stmt& stmt);
void report_missing_return(ProgramContext& context, const Span& owner, bool function_body);
void report_return_value(ProgramContext& context, const Stmt& stmt);  // not True or False
void report_elif(ProgramContext& context, const Stmt& elif);
void report_missing_else(ProgramContext& context, const Stmt& stmt, bool negated, const Stmt* next);
// `if not action():` with work in its body: legal, but `not` tests a condition.
void report_negated_action(ProgramContext& context, const Stmt& stmt, const tree::Node& test);
// An if-else that is none of the four patterns: says what the code does instead.
void report_branch_pattern(ProgramContext& context, const Stmt& stmt, bool negated,
                           const Piece& on_success, const Piece& on_failure);
void report_double_negation(ProgramContext& context, const Expr& test);
void report_and_or(ProgramContext& context, const Expr& expr);  // without --allow-and-or
void report_not_in_and_or(ProgramContext& context, const Expr& operand, std::string_view word);
void report_not_a_condition(ProgramContext& context, const Expr& expr, bool in_bool_op);

// --- call_rules.cpp ---------------------------------------------------------------------------

// CB026, after the walk: a selected API the code under check never called.
void report_unused_selection(ProgramContext& context);

// --------------------------------------------------------------------------

// A call used as a step: an API condition or action (a leaf), or a function defined before (a
// SubTree); nullopt when it breaks a rule (reported).
class CallRules {
 public:
  explicit CallRules(ProgramContext& context) : context_(context) {}

  std::optional<tree::Node> step(const Expr& call);

 private:
  std::optional<tree::Node> subtree_call(const Expr& call, const Expr& callee, std::size_t f);
  void report_unknown_call(const Expr& call, const Expr& callee);
  std::vector<std::string> similar_by_meaning(const std::string& name) const;
  std::optional<tree::Node> api_call(const Expr& call, const Api& api);
  void report_unselected(const Expr& call, const Api& api);
  // A call's arguments as they are bound to the API's parameters.
  struct Binding {
    explicit Binding(const Api& api);
    const std::vector<domain::Parameter>& params;
    std::vector<std::string> param_names;  // as the code writes them (`from` is `from_`)
    std::string signature;                 // "go_to(target)", for the help
    std::vector<const Expr*> bound;        // per parameter; nullptr while unbound
    bool ok = true;                        // false once a finding is reported
  };
  std::optional<std::vector<tree::Port>> arguments(const Expr& call, const Api& api);
  void bind_positional(const Expr& call, const Api& api, Binding& binding);
  void bind_keywords(const Expr& call, const Api& api, Binding& binding);
  std::optional<std::vector<tree::Port>> ports_of(const Api& api, const Binding& binding);
  std::optional<std::string> argument_value(const Expr& arg, const Api& api,
                                            const domain::Parameter& param);
  std::optional<std::string> query_value(const Expr& call, const Api& query, const Api& outer,
                                         const domain::Parameter& param);
  std::optional<std::string> checked_object(const std::string& object, const Span& span,
                                            const std::string& api, const domain::Parameter& param);

  void report_unknown_object(const std::string& object, const Span& span, const std::string& api,
                             const domain::Parameter& param);
  std::string objects_of_type(const std::string& type) const;

  ProgramContext& context_;
  // Function names an unknown call may still be compared with, for its did-you-mean (CB013).
  std::size_t suggestion_budget_ = 200'000;
  // An unknown object is one CB018 per unit, which lists the other lines that name it.
  struct UnknownObject {
    std::size_t finding = 0;  // index in the context's findings
    std::string message;      // without the lines
    std::vector<int> other_lines;
  };
  std::map<std::pair<std::size_t, std::string>, UnknownObject> unknown_objects_;
};

// --- block_converter.cpp ---------------------------------------------------------------------

// Converts each function's body: the four Code-BT patterns become Sequence and Fallback
// nodes, calls their leaves; whatever breaks a rule is reported by the rule passes above and
// converts to nothing.
class BlockConverter {
 public:
  explicit BlockConverter(ProgramContext& context) : context_(context), calls_(context) {}

  // The tree of the current function (context.enter_function), or nullopt when it broke a rule.
  std::optional<tree::BehaviorTree> function_tree();

 private:
  Piece block(const std::vector<Stmt>& stmts, bool function_body, const Span& owner);
  Piece statement(const Stmt& stmt, const Stmt* next);
  Piece return_value(const Stmt& stmt);
  Piece if_statement(const Stmt& stmt, const Stmt* next);
  Piece combine(const Stmt& stmt, tree::Node test, bool negated, Piece body, Piece otherwise);
  std::optional<tree::Node> condition(const Expr& test, bool& negated);
  std::optional<tree::Node> test_operand(const Expr& expr, bool in_bool_op);

  ProgramContext& context_;
  CallRules calls_;
};

}  // namespace btcheck::codebt::detail
