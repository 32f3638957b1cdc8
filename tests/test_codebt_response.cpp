// LLM responses for the Code-BT linter: the code and selection extracted from each fixture in
// fixtures/codebt/responses/, every format finding with its rule id, line:col and message, and
// the mapping of code positions into the file through JSON escapes.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "btcheck/codebt/response.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::codebt {
namespace {

const std::string kDir = "fixtures/codebt/responses/";

const domain::Domain& house() {
  static const domain::Domain d = domain::load_domain(std::string(BTCHECK_SOURCE_DIR) +
                                                      "/fixtures/codebt/api/house.domain.json");
  return d;
}

ExtractedCode extract(const std::string& name, const domain::Domain* domain = &house()) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/" + kDir + name, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_FALSE(text.empty()) << name;
  return extract_code(text, kDir + name, domain);
}

// "CB104@2:3 warning: message" for each finding, in the order found.
std::vector<std::string> summary(const ExtractedCode& extracted) {
  std::vector<std::string> out;
  for (const auto& f : extracted.findings) {
    EXPECT_EQ(f.begin.file, extracted.file);
    out.push_back(f.rule_id + "@" + std::to_string(f.begin.line) + ":" +
                  std::to_string(f.begin.column) + " " + std::string(to_string(f.severity)) + ": " +
                  f.message);
  }
  return out;
}

std::string at(const SourceLocation& where) {
  return std::to_string(where.line) + ":" + std::to_string(where.column);
}

using Lines = std::vector<std::string>;

TEST(CodebtResponse, GoodResponse) {
  const ExtractedCode r = extract("good.json");
  EXPECT_TRUE(r.findings.empty());
  EXPECT_TRUE(r.is_json);
  EXPECT_EQ(r.function, "fetch_cup");
  EXPECT_EQ(at(r.function_where), "2:16");
  EXPECT_EQ(r.code,
            "def fetch_cup():\n"
            "    \"\"\"Get the cup.\"\"\"\n"
            "    if not is_holding(\"cup1\"):\n"
            "        if grasp(\"cup1\", locate(\"the table\")):\n"
            "            return True\n"
            "        else:\n"
            "            return False\n"
            "    else:\n"
            "        return True\n");
  EXPECT_FALSE(r.selection.has_value());
  EXPECT_EQ(to_string(r.code_start), kDir + "good.json:4:12");
  EXPECT_EQ(to_string(r.map_to_file(1, 1)), kDir + "good.json:4:12");
  // Line 3 col 12 is `is_holding`: after "def fetch_cup():\n" (16 + 2) and the docstring line
  // `    \"\"\"Get the cup.\"\"\"\n` (4 + 6 + 12 + 6 + 2 = 30) and 11 characters of line 3.
  EXPECT_EQ(at(r.map_to_file(3, 12)), "4:" + std::to_string(12 + 18 + 30 + 11));
}

TEST(CodebtResponse, RawPythonIsTheIdentity) {
  const std::string code = "def f():\n    return True\n";
  const ExtractedCode r = extract_code(code, "plan.py", &house());
  EXPECT_FALSE(r.is_json);
  EXPECT_EQ(r.code, code);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_EQ(to_string(r.map_to_file(2, 5)), "plan.py:2:5");
  EXPECT_EQ(to_string(r.code_start), "plan.py:1:1");
  // Even text that looks like JSON: a .py file is code.
  EXPECT_EQ(extract_code("{\"code\": 1}", "x.PY", nullptr).code, "{\"code\": 1}");
}

TEST(CodebtResponse, EscapesMapToTheFileColumns) {
  const ExtractedCode r = extract("escapes.json");
  EXPECT_TRUE(r.findings.empty());
  // Line 1 of the file: {"code": "def f():\n    \"\"\"Caf\u00e9 é \ud83d\ude00.\"\"\"\n    if ..
  EXPECT_EQ(r.code.substr(0, 9), "def f():\n");
  EXPECT_EQ(r.code.substr(9, 25), "    \"\"\"Caf\xC3\xA9 \xC3\xA9 \xF0\x9F\x98\x80.\"\"\"\n");
  const std::vector<std::pair<std::pair<int, int>, std::string>> expected = {
      {{1, 1}, "1:11"},   // d
      {{1, 8}, "1:18"},   // :
      {{2, 5}, "1:25"},   // first " of the docstring: behind \n
      {{2, 6}, "1:27"},   // behind one \"
      {{2, 8}, "1:31"},   // C, behind three \"
      {{2, 11}, "1:34"},  // é written as \u00e9
      {{2, 12}, "1:40"},  // the space after it
      {{2, 13}, "1:41"},  // é written raw: one column
      {{2, 15}, "1:43"},  // the emoji, a surrogate pair \ud83d\ude00
      {{2, 16}, "1:55"},  // the . after it
      {{3, 8}, "1:71"},   // grasp
      {{3, 14}, "1:77"},  // the " opening its argument, written \"
      {{3, 18}, "1:82"},  // a backslash written \\ .
      {{3, 19}, "1:84"},  // .. and the next one
      {{3, 20}, "1:86"},  // l
      {{3, 23}, "1:90"},  // )
      {{6, 16}, "1:141"},
  };
  for (const auto& [code_position, file_position] : expected) {
    const SourceLocation where = r.map_to_file(code_position.first, code_position.second);
    EXPECT_EQ(at(where), file_position)
        << "code " << code_position.first << ":" << code_position.second;
    EXPECT_EQ(where.file, kDir + "escapes.json");
  }
}

TEST(CodebtResponse, MultiLineStringWithoutEscapesMapsOnItsLine) {
  const ExtractedCode r = extract_code("{\n  \"code\": \"pass\"}", "r.json", nullptr);
  EXPECT_EQ(r.code, "pass");
  EXPECT_EQ(to_string(r.map_to_file(1, 3)), "r.json:2:14");
}

TEST(CodebtResponse, SelectionAnswer) {
  const ExtractedCode r = extract("selection.json");
  EXPECT_TRUE(r.findings.empty());
  EXPECT_EQ(r.code, "");
  ASSERT_TRUE(r.selection.has_value());
  EXPECT_EQ(r.selection->names(), (Lines{"is_holding", "hand_empty", "go_to", "grasp"}));
  ASSERT_EQ(r.selection->actions.size(), 2u);
  EXPECT_EQ(at(r.selection->actions[1].where), "2:23");  // the string's quote
}

TEST(CodebtResponse, SelectionErrors) {
  const ExtractedCode r = extract("selection_errors.json");
  EXPECT_EQ(
      summary(r),
      (Lines{"CB105@2:18 error: `is_holdin` is not an API of domain `house`; did you mean "
             "`is_holding`?",
             "CB106@2:31 error: `grasp` is an action execution, not a condition check",
             "CB108@2:54 warning: `is_holding` is listed twice in `conditions`",
             "CB103@2:68 error: each entry of `conditions` must be a string (an API name), "
             "got number",
             "CB106@3:15 error: `locate` is a query, not an action execution",
             "CB106@3:34 error: `hand_empty` is a condition check, not an action execution"}));
  EXPECT_EQ(r.findings[1].help, "list it under `actions`");
  ASSERT_TRUE(r.selection.has_value());
  EXPECT_EQ(r.selection->names(), (Lines{"is_holding", "go_to"}));
}

TEST(CodebtResponse, SelectionWithoutADomainKeepsNamesAsWritten) {
  const ExtractedCode r = extract("selection_errors.json", nullptr);
  EXPECT_EQ(summary(r),
            (Lines{"CB108@2:54 warning: `is_holding` is listed twice in `conditions`",
                   "CB103@2:68 error: each entry of `conditions` must be a string (an API name), "
                   "got number"}));
  EXPECT_EQ(r.selection->names(),
            (Lines{"is_holdin", "grasp", "is_holding", "locate", "go_to", "hand_empty"}));
}

TEST(CodebtResponse, SelectionNamesMayBeThePythonIdentifiers) {
  const domain::Domain lamp =
      domain::load_domain(std::string(BTCHECK_SOURCE_DIR) + "/fixtures/sim/lamp/domain.pddl");
  const ExtractedCode r = extract_code(
      R"({"conditions": ["light_on", "power"], "actions": ["plug_in", "toggle", "plug-in"]})",
      "s.json", &lamp);
  EXPECT_EQ(summary(r), (Lines{"CB108@1:72 warning: `plug-in` is listed twice in `actions`"}));
  EXPECT_EQ(r.selection->names(), (Lines{"light-on", "power", "plug-in", "toggle"}));
}

TEST(CodebtResponse, HalfASelection) {
  EXPECT_EQ(summary(extract("selection_half.json")),
            (Lines{"CB103@1:16 error: `conditions` must be an array of API names, got string",
                   "CB102@1:1 error: missing key `actions` in the API selection (it has "
                   "`conditions`)"}));
}

TEST(CodebtResponse, MissingCodeAndUnknownKeys) {
  const ExtractedCode r = extract("missing_code.json");
  EXPECT_EQ(summary(r),
            (Lines{"CB104@2:3 warning: unknown key `cod` in the response; did you mean `code`?",
                   "CB104@3:3 warning: unknown key `functon` in the response; did you mean "
                   "`function`?",
                   "CB102@1:1 error: missing key `code`: the response must hold the Python code "
                   "in `code`"}));
  EXPECT_EQ(r.code, "");
  EXPECT_EQ(r.findings[2].help,
            "answer with one JSON object only: {\"code\": \"<the Python code, \\n between "
            "lines>\"}, the code being Python functions written with nested if / if not ... "
            "else, calling only the given APIs and functions defined before, each path ending "
            "in return True or return False");
}

TEST(CodebtResponse, WrongTypes) {
  EXPECT_EQ(summary(extract("code_not_string.json")),
            (Lines{"CB103@1:10 error: `code` must be a string (the Python code, with \\n between "
                   "lines), got array"}));
  const ExtractedCode inner = extract("inner_fence.json");
  EXPECT_EQ(summary(inner),
            (Lines{"CB103@1:14 error: `function` must be a string, got number",
                   "CB107@1:25 warning: the code in `code` was wrapped in a markdown code fence "
                   "(```python), which was removed"}));
}

TEST(CodebtResponse, FenceInsideTheCodeIsBlankedKeepingPositions) {
  const ExtractedCode r = extract("inner_fence.json");
  EXPECT_EQ(r.code, std::string(9, ' ') + "\ndef f():\n    return True\n   \n");
  // `def` is on code line 2, which starts after the `\n` escape ending the fence line.
  EXPECT_EQ(at(r.map_to_file(2, 1)), "1:37");
}

TEST(CodebtResponse, EmptyCode) {
  EXPECT_EQ(summary(extract("empty_code.json")),
            (Lines{"CB102@1:10 error: `code` is empty: it must hold the Python code"}));
}

TEST(CodebtResponse, JsonSyntaxErrorsAreLocated) {
  EXPECT_EQ(summary(extract("syntax_error.json")),
            (Lines{"CB100@3:3 error: the response is not valid JSON: JSON syntax error while "
                   "parsing object - unexpected string literal; expected '}'"}));
  EXPECT_EQ(summary(extract("duplicate_key.json")),
            (Lines{"CB100@1:24 error: the response is not valid JSON: duplicate key `code` "
                   "(first at 1:2)"}));
  // Deep nesting is refused before anything deep is built.
  const std::string deep = "{\"code\": " + std::string(100, '[') + std::string(100, ']') + "}";
  EXPECT_EQ(summary(extract_code(deep, "deep.json", nullptr)),
            (Lines{"CB100@1:73 error: the response is not valid JSON: JSON nesting is too deep "
                   "(the limit is 64 levels)"}));
  EXPECT_EQ(summary(extract_code("{\"code\": 1e999}", "n.json", nullptr)),
            (Lines{"CB100@1:10 error: the response is not valid JSON: number `1e999` is out of "
                   "range"}));
  EXPECT_EQ(summary(extract_code(std::string("{\"code\": \"a\0\"}", 14), "nul.json", nullptr)),
            (Lines{"CB100@1:12 error: the response is not valid JSON: the file contains a NUL "
                   "byte, which JSON does not allow"}));
}

TEST(CodebtResponse, NotAnObject) {
  EXPECT_EQ(summary(extract("not_object.json")),
            (Lines{"CB101@1:1 error: the response must be a JSON object, got array"}));
  EXPECT_EQ(summary(extract_code("I cannot do that.", "r.json", nullptr)),
            (Lines{"CB101@1:1 error: the response is not a JSON object: it holds no `{`"}));
  EXPECT_EQ(summary(extract_code(" \n\t", "r.json", nullptr)),
            (Lines{"CB101@1:1 error: the response is empty"}));
}

TEST(CodebtResponse, FencedJsonIsReadWithAWarning) {
  const ExtractedCode r = extract("fenced.json");
  EXPECT_EQ(summary(r), (Lines{"CB107@3:1 warning: the JSON answer was wrapped in a markdown "
                               "code fence (```json), which was removed"}));
  EXPECT_EQ(r.findings[0].help, "answer with the bare JSON object only, without a ``` fence");
  EXPECT_EQ(r.code, "def f():\n    return True\n");
  EXPECT_EQ(at(r.map_to_file(2, 5)), "4:25");
}

TEST(CodebtResponse, ProseAroundTheJsonIsIgnoredWithWarnings) {
  const ExtractedCode r = extract("prose.json");
  EXPECT_EQ(summary(r),
            (Lines{"CB107@1:1 warning: text before the JSON object was ignored (the object "
                   "starts at 2:1)",
                   "CB107@3:1 warning: text after the JSON object was ignored"}));
  EXPECT_EQ(r.code, "def f():\n    return True\n");
  EXPECT_EQ(at(r.code_start), "2:11");
}

TEST(CodebtResponse, FencedPythonInsteadOfJson) {
  const ExtractedCode r = extract("python_block.json");
  EXPECT_EQ(summary(r), (Lines{"CB101@1:1 error: the response is a ```python code block, not a "
                               "JSON object (its code was checked as it is)"}));
  EXPECT_FALSE(r.is_json);
  EXPECT_EQ(r.code, std::string(9, ' ') + "\ndef f():\n    return True\n   \n");
  EXPECT_EQ(at(r.map_to_file(3, 5)), "3:5");
}

}  // namespace
}  // namespace btcheck::codebt
