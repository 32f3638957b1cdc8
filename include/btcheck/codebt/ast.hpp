// The project's own model of a Python module, converted from CPython's AST (see python.hpp).
// It keeps everything the Code-BT rules need to judge code, including the constructs they
// forbid (a loop, an assignment, a lambda are kept as nodes of kind `other` with Python's node
// class name), and every node's span. All rule logic works on this model, in C++.
#pragma once

#include <string>
#include <vector>

namespace btcheck::codebt {

// A span in the code: lines from 1, columns in characters (code points) from 1; the end is
// the position just after the last character (as Python's end_col_offset, but in characters).
struct Span {
  int line = 0;
  int column = 0;
  int end_line = 0;
  int end_column = 0;
};

struct Expr {
  enum class Kind {
    call,       // callee(args..., keywords...)
    name,       // an identifier
    attribute,  // value.name
    constant,   // a literal: see `constant`
    keyword,    // name=value inside a call (name empty for **kwargs); operands[0] is the value
    starred,    // *args inside a call
    not_op,     // not operands[0]
    and_op,     // operands[0] and operands[1] and ...
    or_op,      // operands[0] or ...
    other       // anything else: python_kind says what (Compare, Lambda, ListComp, ...)
  };
  enum class Constant { none_value, boolean, integer, floating, string, bytes, ellipsis, other };

  Kind kind = Kind::other;
  std::string python_kind;  // CPython's node class name: "Call", "Name", "Lambda", ...
  Span span;
  // name: the identifier; attribute: the attribute name; keyword: the parameter name;
  // call: the callee's dotted name when it is a Name or a chain of Attributes ("" otherwise).
  std::string name;
  Constant constant = Constant::other;
  std::string string_value;  // a string constant's value (UTF-8)
  bool bool_value = false;
  std::string literal_text;  // a constant as Python prints it (repr), for messages
  // call: the callee expression (operands[0]); not/and/or: the operands; attribute: its value;
  // keyword/starred: the value; a Compare (kind other): left, then the comparators.
  std::vector<Expr> operands;
  std::vector<std::string> compare_ops;  // a Compare's operators: "Eq", "NotEq", "Is", ...
  std::vector<Expr> args;                // call: positional arguments (and starred ones)
  std::vector<Expr> keywords;            // call: keyword arguments (kind keyword)

  const Expr& callee() const { return operands.front(); }
};

struct Stmt {
  enum class Kind {
    function_def,  // def name(params): body   (also async def: see is_async)
    if_stmt,       // if test: body else: orelse  (elif: orelse holds one If with is_elif)
    return_stmt,   // return value (has_value false for a bare return)
    expr_stmt,     // an expression as a statement: a docstring or a bare call
    other          // anything else: python_kind says what (Assign, For, Try, Import, Pass, ...)
  };

  Kind kind = Kind::other;
  std::string python_kind;  // "FunctionDef", "If", "Return", "Expr", "Assign", "For", ...
  Span span;
  // function_def
  std::string name;
  Span name_span;                   // the function's name
  std::vector<std::string> params;  // every parameter name, in order
  bool is_async = false;
  int decorator_count = 0;
  bool has_return_annotation = false;
  // if_stmt and While (kind other): test; return_stmt: value (when has_value); expr_stmt: the
  // expression
  Expr value;
  bool has_value = false;
  bool is_elif = false;  // an If written as `elif` of its parent
  Span else_span;        // if_stmt: the `else` keyword, when there is an else written as such
  std::vector<Stmt> body;
  std::vector<Stmt> orelse;
};

struct Module {
  std::string file;
  std::vector<Stmt> body;
};

}  // namespace btcheck::codebt
