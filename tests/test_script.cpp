// BehaviorTree.CPP 4's script language (docs/bt-semantics.md section 9): the value of every
// operator, precedence and associativity, assignment and its type rules, the run-time errors
// BT.CPP throws and the syntax errors it reports, and the value table.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "btcheck/sim/script.hpp"

namespace btcheck::sim {
namespace {

// A blackboard of named entries; `declared` entries exist without a value.
class MapEnvironment final : public ScriptEnvironment {
 public:
  explicit MapEnvironment(const Script& script) : script_(script) {}
  bool read(int32_t name, ScriptValue* value) override {
    auto it = entries.find(script_.names()[name]);
    if (it == entries.end()) return false;
    *value = it->second;
    return true;
  }
  void write(int32_t name, const ScriptValue& value) override {
    entries[script_.names()[name]] = value;
  }
  std::map<std::string, ScriptValue> entries;

 private:
  const Script& script_;
};

// The script's value as "type value", or "error: message" / "syntax: position: message".
std::string run(const std::string& code, std::map<std::string, ScriptValue> entries = {}) {
  auto parsed = Script::parse(code);
  if (auto* e = std::get_if<ScriptSyntaxError>(&parsed))
    return "syntax: " + std::to_string(e->position) + ": " + e->message;
  const Script& script = std::get<Script>(parsed);
  MapEnvironment env(script);
  env.entries = std::move(entries);
  try {
    const ScriptValue v = script.run(env);
    return std::string(v.type_name()) + " " + v.shown();
  } catch (const ScriptRuntimeError& e) {
    return std::string("error: ") + e.what();
  }
}

const ScriptValue kEmpty{};

TEST(ScriptLiterals, IntegersRealsStringsAndBooleans) {
  EXPECT_EQ(run("5"), "long 5");
  EXPECT_EQ(run("0x1F"), "long 31");
  EXPECT_EQ(run("2.5"), "double 2.500000");
  EXPECT_EQ(run("1e3"), "double 1000.000000");
  EXPECT_EQ(run("'hello world'"), "std::string 'hello world'");
  EXPECT_EQ(run("true"), "double 1.000000");  // booleans are numbers
  EXPECT_EQ(run("false"), "double 0.000000");
}

TEST(ScriptArithmetic, OperatorsPrecedenceAndAssociativity) {
  EXPECT_EQ(run("1 + 2"), "double 3.000000");  // arithmetic gives a double
  EXPECT_EQ(run("1 + 2 * 3"), "double 7.000000");
  EXPECT_EQ(run("(1 + 2) * 3"), "double 9.000000");
  EXPECT_EQ(run("10 - 2 - 3"), "double 5.000000");  // left-associative
  EXPECT_EQ(run("12 / 2 / 3"), "double 2.000000");
  EXPECT_EQ(run("7 / 2"), "double 3.500000");
  EXPECT_EQ(run("-2 * 3"), "double -6.000000");
  EXPECT_EQ(run("2 - -1"), "double 3.000000");
  EXPECT_EQ(run("1 / 0"), "double inf");
}

TEST(ScriptBitwise, IntegersOnlyAndComplement) {
  EXPECT_EQ(run("6 & 3"), "double 2.000000");
  EXPECT_EQ(run("6 | 3"), "double 7.000000");
  EXPECT_EQ(run("6 ^ 3"), "double 5.000000");
  EXPECT_EQ(run("~0"), "double -1.000000");
  EXPECT_EQ(run("1 | 2 & 3"), "double 3.000000");  // & binds tighter than |
  // INT64_MAX as a double is 2^63, out of int64's range (BT.CPP's check lets it through to an
  // undefined conversion; btcheck refuses it).
  EXPECT_EQ(run("~9223372036854775807"), "error: Number out of range for bitwise operation");
  EXPECT_EQ(run("~-4"), "double 3.000000");
  EXPECT_EQ(run("1.5 & 1"),
            "error: Binary operators are not allowed if one of the operands is not an integer");
}

TEST(ScriptLogic, AndBindsTighterThanOrAndOperandsMustBeZeroOrOne) {
  EXPECT_EQ(run("true && false"), "double 0.000000");
  EXPECT_EQ(run("1 || 0"), "double 1.000000");
  EXPECT_EQ(run("1 || 0 && 0"), "double 1.000000");  // 1 || (0 && 0)
  EXPECT_EQ(run("!0"), "double 1.000000");
  EXPECT_EQ(run("!2"), "double 0.000000");
  EXPECT_EQ(run("2 && 1"),
            "error: Logic operators are not allowed if one of the operands is not castable to "
            "bool");
  EXPECT_EQ(run("'a' && 1"), "error: Operation not permitted");
  // No short circuit: both sides run.
  EXPECT_EQ(run("0 && (x := 1); x", {}), "long 1");
}

TEST(ScriptComparison, NumbersStringsMixedAndChains) {
  EXPECT_EQ(run("1 < 2"), "double 1.000000");
  EXPECT_EQ(run("2 <= 1"), "double 0.000000");
  EXPECT_EQ(run("1 < 2 < 3"), "double 1.000000");
  EXPECT_EQ(run("3 > 2 > 1"), "double 1.000000");       // pairwise, not (3 > 2) > 1
  EXPECT_EQ(run("1 == 1.0000001"), "double 1.000000");  // within float epsilon
  EXPECT_EQ(run("1 != 1.001"), "double 1.000000");
  EXPECT_EQ(run("'a' < 'b'"), "double 1.000000");
  EXPECT_EQ(run("'abc' == 'abc'"), "double 1.000000");
  EXPECT_EQ(run("'2' == 2"), "double 1.000000");  // the string is read as a number
  EXPECT_EQ(run("'true' == 1"), "double 1.000000");
  EXPECT_EQ(run("1 + 1 == 2"), "double 1.000000");  // arithmetic binds tighter
  EXPECT_EQ(run("'abc' == 1"), "error: String ['abc'] cannot be converted to a number");
}

TEST(ScriptStrings, JoiningAndTheOperatorsStringsRefuse) {
  EXPECT_EQ(run("'a' + 'b'"), "std::string 'ab'");
  EXPECT_EQ(run("'a' .. 1"), "std::string 'a1'");
  EXPECT_EQ(run("'x' .. 1.5"), "std::string 'x1.500000'");
  EXPECT_EQ(run("65..'a'"), "std::string '65a'");  // "65.." is a number and `..`
  EXPECT_EQ(run("1 .. 2"), "empty empty");         // BT.CPP returns an empty value here
  EXPECT_EQ(run("'a' - 'b'"), "error: Operation not permitted");
  EXPECT_EQ(run("'a' + 1"), "error: Operation not permitted");
  EXPECT_EQ(run("-'a'"), "error: Invalid operator for std::string");
}

TEST(ScriptStrings, AStringPastTheSimulatorsLimitEndsTheRun) {
  // `s += s` doubles: 15 times give 2^16 bytes, the limit; the 16th is refused, by every
  // string operator (found by fuzz_script, which ran out of memory before the limit).
  std::string doubling = "s := 'ab'";
  for (int i = 0; i < 15; ++i)
    doubling += "; s += s";
  EXPECT_EQ(run(doubling).substr(0, 16), "std::string 'aba");
  const std::string refused =
      "error: a string of 131072 bytes, more than the simulator's limit of 65536 "
      "(docs/limits.md)";
  EXPECT_EQ(run(doubling + "; s += s"), refused);
  EXPECT_EQ(run(doubling + "; s + s"), refused);
  EXPECT_EQ(run(doubling + "; s .. s"), refused);
}

TEST(ScriptTernary, ConditionIsANumberOrANonEmptyString) {
  EXPECT_EQ(run("1 ? 'y' : 'n'"), "std::string 'y'");
  EXPECT_EQ(run("0 ? 1 : 2"), "long 2");
  EXPECT_EQ(run("'x' ? 1 : 2"), "long 1");
  EXPECT_EQ(run("2 > 1 ? 'big' : 'small'"), "std::string 'big'");
  EXPECT_EQ(run("'' ? 1 : 2"), "error: String [''] cannot be converted to a number");
}

TEST(ScriptAssignment, CreateAssignAndCompound) {
  EXPECT_EQ(run("x := 3; x"), "long 3");
  EXPECT_EQ(run("x := 1; x += 2; x"), "long 3");  // the double 3.0 goes back into a long
  EXPECT_EQ(run("x := 2; x *= 3"), "long 6");
  EXPECT_EQ(run("x := 9.0; x /= 2"), "double 4.500000");
  EXPECT_EQ(run("x := 1.5; x = 2"), "double 2.000000");
  EXPECT_EQ(run("x := 1; x = '5'"), "double 5.000000");  // a string into a number entry
  EXPECT_EQ(run("s := 'a'; s += 'b'; s"), "std::string 'ab'");
  EXPECT_EQ(run("a := 1; b := a + 1; b"), "double 2.000000");
  EXPECT_EQ(run("x = 1"),
            "error: The blackboard entry [x] doesn't exist, yet.\nIf you want to create a new "
            "one, use the operator [:=] instead of [=]");
  EXPECT_EQ(run("x = 1", {{"x", kEmpty}}), "long 1");  // declared: `=` is enough
}

TEST(ScriptAssignment, TypeErrors) {
  EXPECT_EQ(run("x := 1; x += 0.5"),
            "error: Error assigning a value to entry [x] with type [long]. \nThe right operand "
            "has type [double] and can't be converted to [long]");
  EXPECT_EQ(run("x := 9; x /= 2"),
            "error: Error assigning a value to entry [x] with type [long]. \nThe right operand "
            "has type [double] and can't be converted to [long]");
  EXPECT_EQ(run("s := 'a'; s = 1"),
            "error: Error assigning a value to entry [s] with type [std::string]. \nThe right "
            "operand has type [long] and can't be converted to [std::string]");
  EXPECT_EQ(run("s := 'a'; s -= 'b'"), "error: Operator not supported for strings");
  EXPECT_EQ(run("s := 'a'; s += 1"),
            "error: This Assignment operator can't be used with a non-numeric type");
  EXPECT_EQ(run("y += 1", {{"y", kEmpty}}),
            "error: The left operand of the operator [+=] is not initialized");
  EXPECT_EQ(run("y + 1", {{"y", kEmpty}}),
            "error: The left operand of the operator [+] is not initialized");
  EXPECT_EQ(run("x := y"), "error: Variable not found: y");
  EXPECT_EQ(run("1 = 2"), "error: Assignment left operand not a blackboard entry");
  EXPECT_EQ(run("x := 1 .. 2"), "error: The right operand of the operator [:=] is not initialized");
}

TEST(ScriptSyntax, ErrorsAtTheirPosition) {
  EXPECT_EQ(run(""), "syntax: 0: Empty Script");
  EXPECT_EQ(run(" ; "), "syntax: 1: Expected operand at position 1 (got ';')");
  EXPECT_EQ(run("1 +"), "syntax: 3: Expected operand at position 3 (got '')");
  EXPECT_EQ(run("(1"), "syntax: 2: Parse error at position 2: expected ')' (got '')");
  EXPECT_EQ(run("a ? b"),
            "syntax: 5: Parse error at position 5: expected ':' in ternary expression (got '')");
  EXPECT_EQ(run("x := \"a\""), "syntax: 5: Invalid token '\"' at position 5");
  EXPECT_EQ(run("3foo"), "syntax: 0: Invalid token '3foo' at position 0");
  EXPECT_EQ(run("'abc"), "syntax: 0: Invalid token ''abc' at position 0");
  EXPECT_EQ(run("x := 1 #"), "syntax: 7: Invalid token '#' at position 7");
  EXPECT_EQ(run("a := 1 b := 2; b"), "long 2");  // statements need no `;` between them
  // btcheck's bound on hostile input (BT.CPP has none): nesting, right-nested assignments,
  // and a long left-associative chain, all of which the evaluator would recurse over.
  EXPECT_EQ(run(std::string(300, '(') + "1" + std::string(300, ')')),
            "syntax: 256: Parse error at position 256: the script nests more than 256 levels");
  std::string assignments, chain = "1";
  for (int i = 0; i < 300; ++i) {
    assignments += "a = ";
    chain += "+1";
  }
  EXPECT_EQ(run(assignments + "1"),
            "syntax: 1024: Parse error at position 1024: the script nests more than 256 levels");
  EXPECT_EQ(run(chain),
            "syntax: 513: Parse error at position 513: the script nests more than 256 levels");
  EXPECT_EQ(run(chain.substr(0, 399)), "double 200.000000");
}

TEST(ScriptSyntax, NamesInOrderIncludingRootEntries) {
  auto parsed = Script::parse("@goal := x + y; x = 2");
  ASSERT_TRUE(std::holds_alternative<Script>(parsed));
  EXPECT_EQ(std::get<Script>(parsed).names(), (std::vector<std::string>{"@goal", "x", "y"}));
}

TEST(ScriptTruth, WhatAConditionAccepts) {
  EXPECT_TRUE(script_truth(ScriptValue::of_real(1)));
  EXPECT_FALSE(script_truth(ScriptValue::of_integer(0)));
  EXPECT_TRUE(script_truth(ScriptValue::of_string("true")));
  EXPECT_FALSE(script_truth(ScriptValue::of_string("0")));
  EXPECT_THROW(script_truth(ScriptValue::of_real(2)), ScriptRuntimeError);
  EXPECT_THROW(script_truth(ScriptValue::of_string("yes")), ScriptRuntimeError);
  EXPECT_THROW(script_truth(kEmpty), ScriptRuntimeError);
}

TEST(ValueTable, InternsByTypeAndValueFromManyThreads) {
  ValueTable table(nullptr);
  const int32_t one = table.intern(ScriptValue::of_integer(1));
  EXPECT_EQ(table.intern(ScriptValue::of_integer(1)), one);
  EXPECT_NE(table.intern(ScriptValue::of_real(1)), one);  // 1 and 1.0 differ in type
  EXPECT_NE(table.intern_text("1"), one);
  EXPECT_EQ(table.at(one).text, "1");
  std::vector<std::thread> threads;
  std::vector<std::vector<int32_t>> ids(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10000; ++i)
        ids[t].push_back(table.intern(ScriptValue::of_integer(i)));
    });
  for (auto& th : threads)
    th.join();
  for (int t = 1; t < 4; ++t)
    EXPECT_EQ(ids[t], ids[0]);
  for (int i = 0; i < 10000; ++i)
    ASSERT_EQ(table.at(ids[0][i]).value.integer, i);
  EXPECT_EQ(table.size(), 10002);
}

}  // namespace
}  // namespace btcheck::sim
