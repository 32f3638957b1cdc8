// Code -> tree (docs/codebt.md): each block holds one if-else structure or a return; the four
// Code-BT patterns become Sequence and Fallback nodes, nested ones flattened. The rules are the
// passes' (program_passes.hpp): where the code leaves the shapes below, a pass reports it and
// the block converts to nothing.
#include "codebt/program_passes.hpp"

namespace btcheck::codebt::detail {
namespace {

using tree::CategoryTag;
using tree::Node;

// `type` of `first` and `rest`; a `rest` of the same type gives its children instead.
Node composite(const char* type, Node first, Node rest, const SourceLocation& where,
               const SourceLocation& code_where) {
  Node node;
  node.tag = node.type = type;
  node.where = where;
  node.code_where = code_where;
  node.children.push_back(std::move(first));
  if (rest.type == type && rest.category == CategoryTag::none) {
    for (Node& child : rest.children)
      node.children.push_back(std::move(child));
  } else {
    node.children.push_back(std::move(rest));
  }
  return node;
}

bool is_control(const Stmt& stmt) {
  return stmt.kind == Stmt::Kind::return_stmt || stmt.kind == Stmt::Kind::if_stmt;
}

}  // namespace

std::optional<tree::BehaviorTree> BlockConverter::function_tree() {
  const Stmt& def = *context_.function().def;
  Piece body = block(def.body, /*function_body=*/true, def.name_span);
  if (body.kind == Piece::Kind::constant) {
    // `return True` alone: a tree that always succeeds (fails).
    Node leaf;
    leaf.tag = leaf.type = body.value ? "AlwaysSuccess" : "AlwaysFailure";
    leaf.where = context_.location(def.span.line, def.span.column);
    leaf.code_where = context_.code_location(def.span.line, def.span.column);
    body = Piece::node_of(std::move(leaf));
  }
  if (body.kind != Piece::Kind::node) return std::nullopt;
  tree::BehaviorTree tree;
  tree.id = def.name;
  tree.root = std::move(body.node);
  tree.where = context_.location(def.span.line, def.span.column);
  return tree;
}

// A block: the function body (after its docstring) or a branch of an if.
Piece BlockConverter::block(const std::vector<Stmt>& stmts, bool function_body, const Span& owner) {
  std::size_t first = 0;
  if (function_body) {
    if (!stmts.empty() && is_docstring(stmts[0]))
      first = 1;
    else
      report_missing_docstring(context_, owner);
  }
  const Stmt* main = nullptr;
  std::size_t main_index = 0;
  bool broken = false;
  for (std::size_t i = first; i < stmts.size(); ++i) {
    const Stmt& stmt = stmts[i];
    if (!is_control(stmt)) {
      broken = true;
      report_stray_statement(context_, calls_, stmt);
      continue;
    }
    if (main == nullptr) {
      main = &stmt;
      main_index = i;
      continue;
    }
    // A second control statement in the block.
    const bool main_returns = main->kind == Stmt::Kind::return_stmt || !main->orelse.empty();
    if (main_returns) {
      report_unreachable(context_, *main, stmt, stmts.back());
      broken = true;
      break;
    }
    if (i == main_index + 1 && stmt.kind == Stmt::Kind::return_stmt) continue;  // see CB009
    report_second_statement(context_, stmt);
    broken = true;
  }
  if (main == nullptr) {
    if (!broken || stmts.size() == first) report_missing_return(context_, owner, function_body);
    return {};
  }
  const Stmt* next = main_index + 1 < stmts.size() ? &stmts[main_index + 1] : nullptr;
  Piece piece = statement(*main, next);
  return broken ? Piece{} : piece;
}

Piece BlockConverter::statement(const Stmt& stmt, const Stmt* next) {
  if (stmt.kind == Stmt::Kind::return_stmt) return return_value(stmt);
  return if_statement(stmt, next);
}

Piece BlockConverter::return_value(const Stmt& stmt) {
  if (stmt.has_value && stmt.value.kind == Expr::Kind::constant &&
      stmt.value.constant == Expr::Constant::boolean)
    return Piece::constant_of(stmt.value.bool_value);
  report_return_value(context_, stmt);
  return {};
}

Piece BlockConverter::if_statement(const Stmt& stmt, const Stmt* next) {
  if (!stmt.orelse.empty() && stmt.orelse[0].is_elif) report_elif(context_, stmt.orelse[0]);
  bool negated = false;
  std::optional<Node> test = condition(stmt.value, negated);
  Piece body = block(stmt.body, false, stmt.span);
  Piece otherwise;
  if (stmt.orelse.empty()) {
    report_missing_else(context_, stmt, negated, next);
  } else {
    const Span else_span = stmt.else_span.line > 0 ? stmt.else_span : stmt.orelse[0].span;
    otherwise = block(stmt.orelse, false, else_span);
  }
  if (!test || body.kind == Piece::Kind::invalid || otherwise.kind == Piece::Kind::invalid)
    return {};
  return combine(stmt, std::move(*test), negated, std::move(body), std::move(otherwise));
}

// The four Code-BT patterns; anything else inverts or ignores the test's result.
Piece BlockConverter::combine(const Stmt& stmt, Node test, bool negated, Piece body,
                              Piece otherwise) {
  // `if not f(): B else: E` is `if f(): E else: B`.
  Piece& on_success = negated ? otherwise : body;
  Piece& on_failure = negated ? body : otherwise;
  const SourceLocation where = context_.location(stmt.span.line, stmt.span.column);
  const SourceLocation code_where = context_.code_location(stmt.span.line, stmt.span.column);
  if (negated && test.category == CategoryTag::action && on_failure.kind == Piece::Kind::node)
    report_negated_action(context_, stmt, test);
  if (on_failure.is_constant(false)) {
    if (on_success.is_constant(true)) return Piece::node_of(std::move(test));
    if (on_success.kind == Piece::Kind::node)
      return Piece::node_of(
          composite("Sequence", std::move(test), std::move(on_success.node), where, code_where));
  }
  if (on_success.is_constant(true) && on_failure.kind == Piece::Kind::node)
    return Piece::node_of(
        composite("Fallback", std::move(test), std::move(on_failure.node), where, code_where));
  report_branch_pattern(context_, stmt, negated, on_success, on_failure);
  return {};
}

// The test of an `if`: a call, `not` of a call, or (--allow-and-or) calls joined by and / or.
std::optional<Node> BlockConverter::condition(const Expr& test, bool& negated) {
  negated = false;
  const Expr* inner = &test;
  if (test.kind == Expr::Kind::not_op && !test.operands.empty()) {
    negated = true;
    inner = &test.operands[0];
    if (inner->kind == Expr::Kind::not_op) {
      report_double_negation(context_, test);
      return std::nullopt;
    }
  }
  return test_operand(*inner, /*in_bool_op=*/false);
}

std::optional<Node> BlockConverter::test_operand(const Expr& expr, bool in_bool_op) {
  if (expr.kind == Expr::Kind::call) return calls_.step(expr);
  if (expr.kind != Expr::Kind::and_op && expr.kind != Expr::Kind::or_op) {
    report_not_a_condition(context_, expr, in_bool_op);
    return std::nullopt;
  }
  if (!context_.options().allow_and_or) {
    report_and_or(context_, expr);
    return std::nullopt;
  }
  Node node;
  node.tag = node.type = expr.kind == Expr::Kind::and_op ? "Sequence" : "Fallback";
  node.where = context_.location(expr.span.line, expr.span.column);
  node.code_where = context_.code_location(expr.span.line, expr.span.column);
  bool ok = true;
  for (const Expr& operand : expr.operands) {
    if (operand.kind == Expr::Kind::not_op) {
      report_not_in_and_or(context_, operand, expr.kind == Expr::Kind::and_op ? "and" : "or");
      ok = false;
      continue;
    }
    std::optional<Node> child = test_operand(operand, true);
    if (!child) {
      ok = false;
      continue;
    }
    if (child->type == node.type && child->category == CategoryTag::none) {
      for (Node& grandchild : child->children)
        node.children.push_back(std::move(grandchild));
    } else {
      node.children.push_back(std::move(*child));
    }
  }
  if (!ok) return std::nullopt;
  return node;
}

}  // namespace btcheck::codebt::detail
