// Statements Code-BT has no node for (CB002), calls whose result is thrown away (CB004) and
// functions defined inside functions (CB019).
#include <map>

#include <fmt/format.h>

#include "codebt/program_passes.hpp"

namespace btcheck::codebt::detail {
namespace {

struct ForbiddenKind {
  std::string what;  // in the message: "`for` loop is not allowed ..."
  std::string help;
};

// Python statement kind (its AST class name) -> why Code-BT has no node for it.
const std::map<std::string, ForbiddenKind, std::less<>>& forbidden_kinds() {
  static const std::map<std::string, ForbiddenKind, std::less<>> kinds = {
      {"Assign", {"assignment", "test the call directly: `if f(...):`"}},
      {"AugAssign", {"assignment", "test the call directly: `if f(...):`"}},
      {"AnnAssign", {"assignment", "test the call directly: `if f(...):`"}},
      {"For", {"`for` loop", "write each step as its own nested `if`; a BT has no loops here"}},
      {"AsyncFor", {"`for` loop", "write each step as its own nested `if`"}},
      {"While", {"`while` loop", "write each step as its own nested `if`"}},
      {"Try",
       {"`try`",
        "remove `try:` and its `except` blocks and keep the body: a call that fails returns "
        "False, and the `if` that tests it decides what happens next"}},
      {"TryStar",
       {"`try`",
        "remove `try:` and its `except` blocks and keep the body: a call that fails returns "
        "False, and the `if` that tests it decides what happens next"}},
      {"With", {"`with`", "call the APIs directly inside the if-else structure"}},
      {"AsyncWith", {"`with`", "call the APIs directly inside the if-else structure"}},
      {"Import", {"`import`", "the API functions are given; nothing is imported"}},
      {"ImportFrom", {"`import`", "the API functions are given; nothing is imported"}},
      {"ClassDef", {"`class`", "write subtasks as plain functions"}},
      {"Pass", {"`pass`", "end the path with `return True` or `return False`"}},
      {"Raise", {"`raise`", "report failure with `return False`"}},
      {"Assert", {"`assert`", "test the condition with `if` and `return False` otherwise"}},
      {"Global",
       {"`global`",
        "remove it: Code-BT code keeps no state; where the code would read the variable, test "
        "the world instead with a condition API (`if is_holding(...):`)"}},
      {"Nonlocal",
       {"`nonlocal`",
        "remove it: Code-BT code keeps no state; where the code would read the variable, test "
        "the world instead with a condition API (`if is_holding(...):`)"}},
      {"Delete", {"`del`", "Code-BT code keeps no state"}},
      {"Match", {"`match`", "use nested `if` / `if not`"}},
      {"Break", {"`break`", "Code-BT code has no loops"}},
      {"Continue", {"`continue`", "Code-BT code has no loops"}},
  };
  return kinds;
}

// An expression statement of a block: a call (checked, then CB004), a string, or another
// expression (CB002).
void report_expression_statement(ProgramContext& context, CallRules& calls, const Stmt& stmt) {
  const Expr& value = stmt.value;
  if (value.kind == Expr::Kind::call) {
    calls.step(value);  // still check the call itself
    const std::string quoted = context.source_text(value.span);
    context.report(
        rules::unused_call_result, stmt.span,
        fmt::format("the result of `{}` is not used", value.name.empty() ? "the call" : value.name),
        fmt::format("test it: `if {}:` ... `else: return False`",
                    quoted.empty() ? value.name + "(...)" : quoted));
    return;
  }
  if (value.kind == Expr::Kind::constant && value.constant == Expr::Constant::string) {
    context.report(rules::statement_not_allowed, stmt.span,
                   "a string statement is not allowed here",
                   "only the first statement of a function may be a string (its docstring)");
    return;
  }
  context.report(rules::statement_not_allowed, stmt.span,
                 fmt::format("a `{}` expression statement is not allowed", value.python_kind),
                 "a block holds one if-else structure or a return");
}

// `while not f(): steps` means "make f hold": Fallback(f, steps), written as the if-else whose
// body does the steps and whose else returns True.
std::string while_help(const ProgramContext& context, const Stmt& loop) {
  const Expr& test = loop.value;
  if (!loop.has_value || test.kind != Expr::Kind::not_op || test.operands.empty() ||
      test.operands[0].kind != Expr::Kind::call)
    return "write each step as its own nested `if`; a tree here has no loops";
  std::string call = context.source_text(test.operands[0].span);
  if (call.empty()) call = test.operands[0].name + "(...)";
  return fmt::format(
      "to make `{0}` hold, write `if not {0}:` with the steps that achieve it in its body and "
      "`else: return True` (the tree retries on its next tick, not in a loop)",
      call);
}

}  // namespace

bool is_docstring(const Stmt& stmt) {
  return stmt.kind == Stmt::Kind::expr_stmt && stmt.has_value &&
         stmt.value.kind == Expr::Kind::constant && stmt.value.constant == Expr::Constant::string;
}

std::string describe_statement(const Stmt& stmt) {
  switch (stmt.kind) {
    case Stmt::Kind::if_stmt:
      return "an `if`";
    case Stmt::Kind::return_stmt:
      return "a `return`";
    case Stmt::Kind::expr_stmt:
      return stmt.value.kind == Expr::Kind::call ? fmt::format("a call to `{}`", stmt.value.name)
                                                 : "an expression";
    default:
      return fmt::format("a `{}` statement", stmt.python_kind);
  }
}

bool report_forbidden_statement(ProgramContext& context, const Stmt& stmt) {
  if (stmt.kind == Stmt::Kind::expr_stmt && stmt.has_value && stmt.value.kind == Expr::Kind::call &&
      stmt.value.name == "print") {
    context.report(rules::statement_not_allowed, stmt.span, "`print` is not allowed",
                   "a behaviour tree does not print; remove the call");
    return true;
  }
  const auto it = forbidden_kinds().find(stmt.python_kind);
  if (it == forbidden_kinds().end()) return false;
  context.report(rules::statement_not_allowed, stmt.span,
                 fmt::format("{} is not allowed in Code-BT code", it->second.what),
                 stmt.python_kind == "While" ? while_help(context, stmt) : it->second.help);
  return true;
}

void report_stray_statement(ProgramContext& context, CallRules& calls, const Stmt& stmt) {
  if (report_forbidden_statement(context, stmt)) return;
  if (stmt.kind == Stmt::Kind::function_def) {
    context.report(
        rules::bad_signature, stmt.name_span,
        fmt::format("function `{}` is defined inside another function", stmt.name),
        "define every subtask function at the top level, before the functions that call it");
    return;
  }
  if (stmt.kind == Stmt::Kind::expr_stmt && stmt.has_value) {
    report_expression_statement(context, calls, stmt);
    return;
  }
  context.report(rules::statement_not_allowed, stmt.span,
                 fmt::format("a `{}` statement is not allowed", stmt.python_kind),
                 "a block holds one if-else structure or a return");
}

}  // namespace btcheck::codebt::detail
