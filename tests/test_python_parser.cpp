// The embedded CPython parser: AST conversion, positions in characters, syntax errors as
// Python reports them, hostile input.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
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
  EXPECT_EQ(big.text, "def f():\n    return True\n");  // what the finding quotes
}

// Nesting errors point at the place that nests too deeply, not at 1:1.
TEST(PythonParser, NestingErrorsAtTheOffendingPlace) {
  // btcheck's own limit: the first node deeper than it (module > def > return > f > f > f).
  ParseLimits shallow;
  shallow.max_depth = 5;
  ParseResult deep_ast = parse_python(
      "def g():\n    \"\"\"Deep.\"\"\"\n    return f(f(f(f(f(f(1))))))\n", "plan.py", shallow);
  ASSERT_TRUE(deep_ast.syntax_error.has_value());
  EXPECT_EQ(deep_ast.syntax_error->message, "the code nests deeper than 5 levels; simplify it");
  EXPECT_EQ(deep_ast.syntax_error->begin.line, 3);
  EXPECT_EQ(deep_ast.syntax_error->begin.column, 16);

  // Python's: 100 levels of indentation, at the line that has them.
  std::string indented;
  for (int i = 0; i < 101; ++i)
    indented += std::string(static_cast<std::size_t>(i), ' ') + "if a():\n";
  const Diagnostic indentation = parse_error(indented);
  EXPECT_EQ(indentation.message, "too many levels of indentation");
  EXPECT_EQ(indentation.begin.line, 101);
  EXPECT_EQ(indentation.begin.column, 1);
}

// "too many statically nested blocks" comes from CPython's compiler, which parsing alone does
// not run: it is reported where `compile()` reports it, at the 21st block.
TEST(PythonParser, TooManyStaticallyNestedBlocksAtTheBlock) {
  const auto nested = [](int loops, const std::string& block) {
    std::string code = "def f():\n";
    for (int i = 1; i <= loops; ++i)
      code += std::string(static_cast<std::size_t>(4 * i), ' ') + block + "\n";
    return code + std::string(static_cast<std::size_t>(4 * loops + 4), ' ') + "return True\n";
  };
  const Diagnostic loops = parse_error(nested(21, "for x in y():"));
  EXPECT_EQ(loops.rule_id, "CB001");
  EXPECT_EQ(loops.message, "too many statically nested blocks");
  EXPECT_EQ(loops.begin.line, 22);
  EXPECT_EQ(loops.begin.column, 85);
  EXPECT_TRUE(parse_python(nested(20, "for x in y():"), "plan.py").module.has_value());
  // Each item of a `with` is a block: 18 loops and three items are 21.
  std::string with = "def f():\n";
  for (int i = 1; i <= 18; ++i)
    with += std::string(static_cast<std::size_t>(4 * i), ' ') + "while a():\n";
  with += std::string(76, ' ') + "with a(), b(), c():\n" + std::string(80, ' ') + "pass\n";
  const Diagnostic items = parse_error(with);
  EXPECT_EQ(items.message, "too many statically nested blocks");
  EXPECT_EQ(items.begin.line, 20);
  EXPECT_EQ(items.begin.column, 77);
  // `if`s are not blocks to the compiler.
  EXPECT_TRUE(parse_python(nested(60, "if a():"), "plan.py").module.has_value());
}

// RecursionError and MemoryError say no place: the first prefix of the code that makes Python
// give up is found, to the line and character.
TEST(PythonParser, PythonGivingUpAtTheOffendingPlace) {
  const std::string head = "def f():\n    \"\"\"Deep.\"\"\"\n";
  const auto repeated = [](std::string_view piece, int times) {
    std::string out;
    for (int i = 0; i < times; ++i)
      out += piece;
    return out;
  };
  // The AST of 1+1+... is too deep to build from about its 3,000th operand on.
  const Diagnostic sum = parse_error(head + "    return " + repeated("1+", 5000) + "1\n");
  EXPECT_EQ(sum.message,
            "Python could not parse the code: RecursionError: maximum recursion depth exceeded "
            "during ast construction (it nests too deeply here for Python's parser)");
  EXPECT_EQ(sum.begin.line, 3);
  EXPECT_EQ(sum.begin.column, 6006);  // the 2,998th `1`
  // Unary minus fills the parser's stack (MemoryError) while it reads the chain.
  const Diagnostic minus = parse_error(head + "    return " + std::string(100000, '-') + "1\n");
  EXPECT_EQ(minus.message,
            "Python could not parse the code: MemoryError (it nests too deeply here for Python's "
            "parser)");
  EXPECT_EQ(minus.begin.line, 3);
  EXPECT_EQ(minus.begin.column, 6250);
  // An elif chain nests in the AST without indenting: the place is in the chain, past line 1.
  const Diagnostic elif = parse_error(head + "    if a():\n        return True\n" +
                                      repeated("    elif b():\n        return True\n", 4000) +
                                      "    else:\n        return False\n");
  EXPECT_EQ(elif.begin.line, 5996);  // the `return` of the 2,996th `elif`
  EXPECT_EQ(elif.begin.column, 9);
  // An expression that only parses whole is placed where it ends.
  const Diagnostic lines = parse_error("x = (1\n" + repeated("     + 1\n", 5000) + ")\n");
  EXPECT_EQ(lines.begin.line, 5002);
  EXPECT_EQ(lines.begin.column, 1);
}

// A function's name is found after `def`, not inside it (`f` is in `def`).
TEST(PythonParser, FunctionNameSpanFollowsTheKeyword) {
  const Module module = parse_ok("def f():\n    return True\nasync def e():\n    return True\n");
  ASSERT_EQ(module.body.size(), 2u);
  EXPECT_EQ(module.body[0].name_span.column, 5);
  EXPECT_EQ(module.body[0].name_span.end_column, 6);
  EXPECT_EQ(module.body[1].name_span.column, 11);
  EXPECT_EQ(module.body[1].name_span.end_column, 12);
}

// CPython 3.11 reopens the file named in a parse to quote an error's line, and counts the
// column in what it read there. The code parsed is what counts, whatever is on the disk under
// that name (a response, a decoded file, a file changed since, a FIFO).
TEST(PythonParser, ErrorColumnsComeFromTheCodeNotFromTheFileOnDisk) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("btcheck_disk_" + std::to_string(::getpid()) + ".py");
  std::ofstream(file) << "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n";
  const ParseResult result = parse_python("\xc3\xa9\xc3\xa9\xc3\xa9 = 1 2\n", file.string());
  std::filesystem::remove(file);
  ASSERT_TRUE(result.syntax_error.has_value());
  EXPECT_EQ(result.syntax_error->message, "invalid syntax");
  EXPECT_EQ(result.syntax_error->begin.column, 9);  // the disk's line said 12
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
