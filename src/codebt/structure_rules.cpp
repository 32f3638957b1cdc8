// The shape of Code-BT code: one if-else structure per block (CB007, CB008), a return at the end
// of every path (CB006) that gives True or False (CB005), `if` with `else` (CB009) and no `elif`
// (CB010), tests that are calls (CB003) combined only by `not` (CB011), the four branch patterns
// (CB012, and CB017 for `not` of an action), and docstrings (CB022). The converter calls these
// where the code leaves the shapes it converts.
#include <algorithm>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "btcheck/codebt/api_library.hpp"
#include "codebt/program_passes.hpp"

namespace btcheck::codebt::detail {
namespace {

// The `if <test>` part of an if statement: findings about the statement point there rather
// than at its whole body.
Span header_of(const Stmt& stmt) {
  Span span = stmt.span;
  if (stmt.has_value) {
    span.end_line = stmt.value.span.end_line;
    span.end_column = stmt.value.span.end_column;
  }
  return span;
}

std::string indent_of(const Stmt& stmt) {
  return std::string(static_cast<std::size_t>(std::max(stmt.span.column - 1, 0)), ' ');
}

std::string test_text(const ProgramContext& context, const Expr& test) {
  const std::string text = context.source_text(test.span);
  return text.empty() ? "the test" : text;
}

// The test without its `not`.
std::string test_plain(const ProgramContext& context, const Expr& test) {
  const Expr& call =
      test.kind == Expr::Kind::not_op && !test.operands.empty() ? test.operands[0] : test;
  return test_text(context, call);
}

struct PatternAdvice {
  std::string message;
  std::string help;
};

// Both branches return.
PatternAdvice constant_branches(bool on_success, bool on_failure, const std::string& call) {
  if (on_success == on_failure)
    return {fmt::format("both branches return {}: the result of `{}` is ignored",
                        on_success ? "True" : "False", call),
            "test a node only to decide between continuing and returning"};
  return {fmt::format("the branches return the opposite of `{}`", call),
          "return True when the test succeeds: `if f(): return True else: return False`, "
          "or `if not f(): return False else: return True`"};
}

// One branch returns the wrong constant, the other goes on.
PatternAdvice inverted_branches(const ProgramContext& context, const Stmt& stmt, bool negated,
                                bool succeeds_on_failure) {
  if (succeeds_on_failure)
    return {fmt::format("when `{}` fails the (sub)tree succeeds, and when it succeeds the "
                        "code goes on",
                        test_plain(context, stmt.value)),
            negated ? "`if not f():` must have `else: return True` and do the work in its body"
                    : "`if f():` must have `else: return False`; to try something when f "
                      "fails write `if not f(): ... else: return True`"};
  return {fmt::format("when `{}` succeeds the (sub)tree fails, and when it fails the "
                      "code goes on",
                      test_plain(context, stmt.value)),
          negated ? "`if not f():` must have `else: return True`; to go on when f "
                    "succeeds write `if f(): ... else: return False`"
                  : "`if f():` must have `else: return False` and do the work in its body"};
}

}  // namespace

void report_missing_docstring(ProgramContext& context, const Span& def_name) {
  if (!context.unit().under_check) return;
  context.report(rules::missing_docstring, def_name,
                 fmt::format("function `{}` has no docstring", context.function().name),
                 "start the function with a docstring that says what the subtask does");
}

void report_unreachable(ProgramContext& context, const Stmt& returning, const Stmt& first_after,
                        const Stmt& last) {
  Span rest = first_after.span;
  rest.end_line = last.span.end_line;
  rest.end_column = last.span.end_column;
  context.report(rules::unreachable_code, rest,
                 fmt::format("unreachable code: the {} on line {} always returns",
                             returning.kind == Stmt::Kind::return_stmt ? "return" : "if-else",
                             returning.span.line),
                 "remove it, or move it into the branch where it belongs");
}

void report_second_statement(ProgramContext& context, const Stmt& stmt) {
  context.report(rules::several_statements_in_block, stmt.span,
                 fmt::format("a second {} in this block; a block holds exactly one if-else "
                             "structure",
                             stmt.kind == Stmt::Kind::if_stmt ? "`if`" : "`return`"),
                 "nest it inside a branch of the first `if` (the branch where it runs), or make a "
                 "separate subtask function and call it");
}

void report_missing_return(ProgramContext& context, const Span& owner, bool function_body) {
  context.report(rules::missing_return, owner,
                 function_body
                     ? fmt::format("function `{}` does not return", context.function().name)
                     : std::string("this branch does not return"),
                 "end every path with `return True` or `return False`");
}

void report_return_value(ProgramContext& context, const Stmt& stmt) {
  const bool returns_call = stmt.has_value && stmt.value.kind == Expr::Kind::call;
  const std::string what = !stmt.has_value
                               ? "a bare `return`"
                               : fmt::format("`return {}`", context.source_text(stmt.value.span));
  Diagnostic& finding = context.report(
      rules::return_not_boolean, stmt.span,
      fmt::format("{} gives no result: return only True or False", what),
      returns_call ? "to pass a call's result on, test it: `if f(): return True else: return False`"
                   : "write `return True` (success) or `return False` (failure)");
  if (!returns_call || stmt.span.line != stmt.span.end_line) return;
  const std::string indent = indent_of(stmt);
  const std::string call = context.source_text(stmt.value.span);
  context.attach_fix(finding, "test the call and return its result", stmt.span,
                     fmt::format("if {}:\n{}    return True\n{}else:\n{}    return False", call,
                                 indent, indent, indent));
}

void report_elif(ProgramContext& context, const Stmt& elif) {
  context.report(rules::elif_used, elif.span, "`elif` is not allowed in Code-BT code",
                 "write `else:` and nest an `if` inside it (one if-else per block)");
}

void report_missing_else(ProgramContext& context, const Stmt& stmt, bool negated,
                         const Stmt* next) {
  const char* value = negated ? "True" : "False";
  const std::string indent = indent_of(stmt);
  if (next != nullptr && next->kind == Stmt::Kind::return_stmt) {
    Diagnostic& finding = context.report(
        rules::if_without_else, header_of(stmt),
        fmt::format("`if` without `else`; the `return` on line {} after it must be its else "
                    "branch",
                    next->span.line),
        "write that return under `else:`");
    context.attach_fix(finding, "move the return under `else:`",
                       {next->span.line, next->span.column, 0, 0}, "else:\n" + indent + "    ",
                       /*insertion=*/true);
    return;
  }
  Diagnostic& finding = context.report(
      rules::if_without_else, header_of(stmt), "`if` without `else`",
      fmt::format("add `else: return {}` (`if {}f():` {})", value, negated ? "not " : "",
                  negated ? "runs its body when f fails, so otherwise the (sub)tree "
                            "succeeds"
                          : "continues when f succeeds, so otherwise the (sub)tree fails"));
  context.attach_fix(finding, fmt::format("add `else: return {}`", value),
                     {stmt.span.end_line, stmt.span.end_column, 0, 0},
                     fmt::format("\n{}else:\n{}    return {}", indent, indent, value),
                     /*insertion=*/true);
}

void report_negated_action(ProgramContext& context, const Stmt& stmt, const tree::Node& test) {
  context.report(rules::wrong_kind_of_call, Severity::warning, stmt.value.span,
                 fmt::format("`if not {}():` runs its body when the action fails; `not` tests a "
                             "condition",
                             python_identifier(test.type)),
                 "test first, with a condition, whether the action is needed: `if not cond(): "
                 "<action> else: return True`");
}

void report_branch_pattern(ProgramContext& context, const Stmt& stmt, bool negated,
                           const Piece& on_success, const Piece& on_failure) {
  const std::string call = test_text(context, stmt.value);
  PatternAdvice advice;
  if (on_success.kind == Piece::Kind::constant && on_failure.kind == Piece::Kind::constant) {
    advice = constant_branches(on_success.value, on_failure.value, call);
  } else if (on_success.kind == Piece::Kind::node && on_failure.kind == Piece::Kind::node) {
    advice = {fmt::format("both branches of `if {}` go on with more steps", call),
              negated ? "`if not f():` runs its body when f fails; its `else` must be "
                        "`return True`"
                      : "`if f():` goes on when f succeeds; its `else` must be `return False`"};
  } else {
    advice = inverted_branches(context, stmt, negated, on_failure.is_constant(true));
  }
  context.report(rules::branches_not_a_pattern, header_of(stmt), std::move(advice.message),
                 std::move(advice.help));
}

void report_double_negation(ProgramContext& context, const Expr& test) {
  context.report(rules::condition_not_allowed, test.span, "double negation: `not not`",
                 "test the call directly: `if f():`");
}

void report_and_or(ProgramContext& context, const Expr& expr) {
  const bool is_and = expr.kind == Expr::Kind::and_op;
  context.report(rules::and_or_used, expr.span,
                 fmt::format("`{}` is not allowed in Code-BT code", is_and ? "and" : "or"),
                 is_and ? "nest the tests instead: `if a():` then inside it `if b():`"
                        : "nest the tests instead: `if not a():` then inside it `if not b():` "
                          "(each `else: return True`)");
}

void report_not_in_and_or(ProgramContext& context, const Expr& operand, std::string_view word) {
  context.report(rules::and_or_used, operand.span, fmt::format("`not` inside `{}`", word),
                 "only calls may be combined with `and` / `or`; nest the `if`s to negate one");
}

namespace {

// `f() == False` and its kin: the call, and whether the comparison means `not f()`; nullopt
// for any other comparison.
std::optional<std::pair<const Expr*, bool>> boolean_comparison(const Expr& compare) {
  if (compare.compare_ops.size() != 1 || compare.operands.size() != 2) return std::nullopt;
  const Expr* call = &compare.operands[0];
  const Expr* literal = &compare.operands[1];
  if (literal->kind == Expr::Kind::call) std::swap(call, literal);  // `False == f()`
  if (call->kind != Expr::Kind::call || literal->kind != Expr::Kind::constant ||
      literal->constant != Expr::Constant::boolean)
    return std::nullopt;
  const std::string& op = compare.compare_ops[0];
  if (op != "Eq" && op != "Is" && op != "NotEq" && op != "IsNot") return std::nullopt;
  const bool equal = op == "Eq" || op == "Is";
  return std::pair{call, equal != literal->bool_value};
}

// What Python calls an expression, in words ("a list comprehension"), for messages.
std::string expression_in_words(const std::string& python_kind) {
  static const std::map<std::string, std::string, std::less<>> kWords = {
      {"ListComp", "a list comprehension"},
      {"SetComp", "a set comprehension"},
      {"DictComp", "a dict comprehension"},
      {"GeneratorExp", "a generator expression"},
      {"Lambda", "a lambda"},
      {"BinOp", "arithmetic"},
      {"UnaryOp", "a unary operator"},
      {"IfExp", "a conditional expression (`a if c else b`)"},
      {"List", "a list"},
      {"Tuple", "a tuple"},
      {"Set", "a set"},
      {"Dict", "a dict"},
      {"Subscript", "a subscript"},
      {"Attribute", "an attribute"},
      {"NamedExpr", "an assignment expression (`:=`)"},
      {"Await", "`await`"},
      {"JoinedStr", "an f-string"},
  };
  const auto it = kWords.find(python_kind);
  return it != kWords.end() ? it->second : fmt::format("a `{}` expression", python_kind);
}

// CB003 on a comparison: `f() == False` is `not f()`, and the fix says so.
void report_comparison(ProgramContext& context, const Expr& expr, bool in_bool_op) {
  const std::string written = context.source_text(expr.span);
  const std::string quoted = written.empty() ? "" : fmt::format(" `{}`", written);
  const auto boolean = boolean_comparison(expr);
  if (!boolean) {
    context.report(rules::condition_not_allowed, expr.span,
                   fmt::format("the comparison{} cannot be a condition{}", quoted,
                               in_bool_op ? " operand" : ""),
                   "an API call only succeeds or fails: test the call itself, `if f(...):` or "
                   "`if not f(...):`");
    return;
  }
  const auto [call, negated] = *boolean;
  const std::string call_text = context.source_text(call->span);
  const std::string rewrite = call_text.empty() ? std::string(negated ? "not f(...)" : "f(...)")
                                                : (negated ? "not " : "") + call_text;
  Diagnostic& finding = context.report(
      rules::condition_not_allowed, expr.span,
      fmt::format("the comparison{} cannot be a condition{}", quoted, in_bool_op ? " operand" : ""),
      fmt::format("write `if {}:`: an `if` tests the call itself", rewrite));
  if (!call_text.empty())
    context.attach_fix(finding, fmt::format("write `{}`", rewrite), expr.span, rewrite);
}

}  // namespace

void report_not_a_condition(ProgramContext& context, const Expr& expr, bool in_bool_op) {
  if (expr.python_kind == "Compare") {
    report_comparison(context, expr, in_bool_op);
    return;
  }
  std::string what;
  if (expr.kind == Expr::Kind::name)
    what = fmt::format("the name `{}`", expr.name);
  else if (expr.kind == Expr::Kind::constant)
    what = fmt::format("the literal `{}`", expr.literal_text);
  else if (expr.kind == Expr::Kind::not_op)
    what = "`not` here";
  else
    what = expression_in_words(expr.python_kind);
  context.report(rules::condition_not_allowed, expr.span,
                 fmt::format("{} cannot be a condition{}", what, in_bool_op ? " operand" : ""),
                 "an `if` tests an API call or a subtask call: `if f(...):` or `if not f(...):`");
}

}  // namespace btcheck::codebt::detail
