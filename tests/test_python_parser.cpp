// The embedded CPython parser: AST conversion, positions in characters, syntax errors as
// Python reports them, hostile input.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "btcheck/codebt/python.hpp"

namespace btcheck::codebt {
namespace {

Module parse_ok(const std::string& code) {
  ParseResult result = parse_python(code, "plan.py");
  EXPECT_FALSE(result.syntax_error.has_value())
      << (result.syntax_error ? result.syntax_error->message : "");
  return result.module.value_or(Module{});
}

Diagnostic parse_error(const std::string& code) {
  ParseResult result = parse_python(code, "plan.py");
  EXPECT_FALSE(result.module.has_value());
  return result.syntax_error.value_or(Diagnostic{});
}

TEST(PythonParser, ConvertsFunctionsIfsCallsAndReturns) {
  const Module module = parse_ok(
      "def fetch_cup():\n"
      "    \"\"\"Get the cup.\"\"\"\n"
      "    if not is_holding(\"cup\"):\n"
      "        if go_to(locate(\"table\"), speed=2):\n"
      "            return True\n"
      "        else:\n"
      "            return False\n"
      "    else:\n"
      "        return True\n");
  ASSERT_EQ(module.body.size(), 1u);
  const Stmt& def = module.body[0];
  EXPECT_EQ(def.kind, Stmt::Kind::function_def);
  EXPECT_EQ(def.name, "fetch_cup");
  EXPECT_EQ(def.name_span.column, 5);
  EXPECT_EQ(def.name_span.end_column, 14);
  ASSERT_EQ(def.body.size(), 2u);
  EXPECT_EQ(def.body[0].kind, Stmt::Kind::expr_stmt);
  EXPECT_EQ(def.body[0].value.constant, Expr::Constant::string);
  EXPECT_EQ(def.body[0].value.string_value, "Get the cup.");
  const Stmt& outer = def.body[1];
  EXPECT_EQ(outer.kind, Stmt::Kind::if_stmt);
  EXPECT_EQ(outer.span.line, 3);
  EXPECT_EQ(outer.span.column, 5);
  EXPECT_EQ(outer.value.kind, Expr::Kind::not_op);
  const Expr& test = outer.value.operands.at(0);
  EXPECT_EQ(test.kind, Expr::Kind::call);
  EXPECT_EQ(test.name, "is_holding");
  EXPECT_EQ(test.args.at(0).string_value, "cup");
  EXPECT_EQ(outer.else_span.line, 8);
  EXPECT_EQ(outer.else_span.column, 5);
  const Stmt& inner = outer.body.at(0);
  const Expr& go_to = inner.value;
  EXPECT_EQ(go_to.name, "go_to");
  EXPECT_EQ(go_to.span.column, 12);
  ASSERT_EQ(go_to.args.size(), 1u);
  EXPECT_EQ(go_to.args[0].kind, Expr::Kind::call);
  EXPECT_EQ(go_to.args[0].name, "locate");
  ASSERT_EQ(go_to.keywords.size(), 1u);
  EXPECT_EQ(go_to.keywords[0].name, "speed");
  EXPECT_EQ(go_to.keywords[0].operands.at(0).constant, Expr::Constant::integer);
  EXPECT_EQ(inner.body.at(0).kind, Stmt::Kind::return_stmt);
  EXPECT_TRUE(inner.body.at(0).value.bool_value);
  EXPECT_FALSE(inner.orelse.at(0).value.bool_value);
  EXPECT_FALSE(inner.orelse.empty());
}

TEST(PythonParser, KeepsForbiddenConstructsByName) {
  const Module module = parse_ok(
      "import os\n"
      "def f(a, *rest, k=1, **kw):\n"
      "    x = 1\n"
      "    for i in range(3):\n"
      "        pass\n"
      "    return lambda: x == 2\n");
  EXPECT_EQ(module.body[0].python_kind, "Import");
  EXPECT_EQ(module.body[0].kind, Stmt::Kind::other);
  const Stmt& def = module.body[1];
  EXPECT_EQ(def.params, (std::vector<std::string>{"a", "k", "rest", "kw"}));
  EXPECT_EQ(def.body[0].python_kind, "Assign");
  EXPECT_EQ(def.body[1].python_kind, "For");
  ASSERT_EQ(def.body[1].body.size(), 1u);
  EXPECT_EQ(def.body[1].body[0].python_kind, "Pass");
  EXPECT_EQ(def.body[2].value.kind, Expr::Kind::other);
  EXPECT_EQ(def.body[2].value.python_kind, "Lambda");
}

TEST(PythonParser, TellsElifFromElseIf) {
  const Module module = parse_ok(
      "if a():\n"
      "    return True\n"
      "elif b():\n"
      "    return True\n"
      "else:\n"
      "    if c():\n"
      "        return True\n");
  const Stmt& top = module.body[0];
  ASSERT_EQ(top.orelse.size(), 1u);
  EXPECT_TRUE(top.orelse[0].is_elif);
  EXPECT_EQ(top.else_span.line, 0);  // no `else` keyword of its own
  const Stmt& elif = top.orelse[0];
  EXPECT_EQ(elif.else_span.line, 5);
  ASSERT_EQ(elif.orelse.size(), 1u);
  EXPECT_FALSE(elif.orelse[0].is_elif);
}

TEST(PythonParser, ColumnsCountCharactersNotBytes) {
  const Module module = parse_ok("if é(\"ü\") and ö():\n    return True\n");
  const Expr& test = module.body[0].value;
  ASSERT_EQ(test.kind, Expr::Kind::and_op);
  EXPECT_EQ(test.operands[1].name, "ö");
  EXPECT_EQ(test.operands[1].span.column, 15);  // bytes would say 18
  EXPECT_EQ(test.operands[1].span.end_column, 18);
  EXPECT_EQ(test.operands[0].args[0].string_value, "ü");
}

TEST(PythonParser, SyntaxErrorsAsPythonReportsThem) {
  Diagnostic unclosed = parse_error("def f():\n    if go('é'(:\n        return True\n");
  EXPECT_EQ(unclosed.rule_id, "CB001");
  EXPECT_EQ(unclosed.begin.file, "plan.py");
  EXPECT_EQ(unclosed.begin.line, 2);
  EXPECT_EQ(unclosed.message, "invalid syntax");
  EXPECT_EQ(unclosed.begin.column, 15);  // the `(` after `'é'`, in characters (bytes: 16)

  Diagnostic indent = parse_error("def f():\nreturn True\n");
  EXPECT_EQ(indent.message, "expected an indented block after function definition on line 1");
  EXPECT_EQ(indent.begin.line, 2);
  EXPECT_EQ(indent.begin.column, 1);

  Diagnostic never_closed = parse_error("x = ('ééé'\n");
  EXPECT_EQ(never_closed.message, "'(' was never closed");
  EXPECT_EQ(never_closed.begin.column, 5);
}

TEST(PythonParser, HostileInputIsAFindingNeverACrash) {
  Diagnostic nul = parse_error(std::string("def f():\n    ret\0urn True\n", 26));
  EXPECT_EQ(nul.message, "source code cannot contain null bytes");
  EXPECT_EQ(nul.begin.line, 2);
  EXPECT_EQ(nul.begin.column, 8);

  std::string deep;
  for (int i = 0; i < 200; ++i)
    deep += std::string(static_cast<std::size_t>(i), ' ') + "if a():\n";
  Diagnostic indentation = parse_error(deep);
  EXPECT_EQ(indentation.message, "too many levels of indentation");

  Diagnostic nested =
      parse_error("x = " + std::string(100000, '(') + "1" + std::string(100000, ')') + "\n");
  EXPECT_EQ(nested.rule_id, "CB001");

  Diagnostic not_utf8 = parse_error("x = '\xff'\n");
  EXPECT_EQ(not_utf8.rule_id, "CB001");
  EXPECT_EQ(not_utf8.begin.line, 1);

  ParseLimits small;
  small.max_bytes = 10;
  ParseResult big = parse_python("def f():\n    return True\n", "plan.py", small);
  ASSERT_TRUE(big.syntax_error.has_value());
  EXPECT_EQ(big.syntax_error->message, "the code is 25 bytes long; the limit is 10 bytes");

  ParseLimits shallow;
  shallow.max_depth = 5;
  ParseResult deep_ast =
      parse_python("def g():\n    return f(f(f(f(f(f(1))))))\n", "plan.py", shallow);
  ASSERT_TRUE(deep_ast.syntax_error.has_value());
  EXPECT_EQ(deep_ast.syntax_error->message, "the code nests deeper than 5 levels; simplify it");
}

TEST(PythonParser, ParsesFromManyThreads) {
  std::vector<std::thread> threads;
  std::vector<int> function_counts(8, 0);
  for (std::size_t t = 0; t < function_counts.size(); ++t) {
    threads.emplace_back([t, &function_counts] {
      for (int i = 0; i < 50; ++i) {
        ParseResult result =
            parse_python("def a():\n    return True\ndef b():\n    return False\n", "plan.py");
        if (result.module) function_counts[t] += static_cast<int>(result.module->body.size());
      }
    });
  }
  for (auto& thread : threads)
    thread.join();
  for (int count : function_counts)
    EXPECT_EQ(count, 100);
}

}  // namespace
}  // namespace btcheck::codebt
