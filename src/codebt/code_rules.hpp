// The rules of the Code-BT linter (`CB`), one `Rule` each, in code order: CB0xx for the code
// (checked by the program passes, program.cpp), CB1xx for the LLM response around it
// (response.cpp). code_rules.cpp registers them; docs/rules.md documents them (a test checks
// both ways). Their `fix` is empty: each finding's help says how to fix it, and SARIF's help
// points at the docs entry. Private to src/codebt.
#pragma once

#include "btcheck/diagnostics/rule.hpp"

namespace btcheck::codebt::rules {

// --- the code (CB0xx) --------------------------------------------------------------------------

inline constexpr Rule python_syntax_error{
    .code = "CB001",
    .name = "Python syntax error",
    .summary =
        "Python's own parser cannot parse the code (message, line and column as Python "
        "reports them).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule statement_not_allowed{
    .code = "CB002",
    .name = "Statement not allowed",
    .summary =
        "Code-BT code holds only function definitions, docstrings, if/else, API calls and "
        "`return True` / `return False`: no assignment, loop, try, with, import, class, "
        "pass, print, raise, assert, global or match.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule condition_not_allowed{
    .code = "CB003",
    .name = "Condition not allowed",
    .summary =
        "An `if` tests a call, or `not` of a call: not a variable, a literal, a comparison, "
        "arithmetic, a lambda, a comprehension or a double negation.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unused_call_result{
    .code = "CB004",
    .name = "Result of a call not used",
    .summary =
        "A call written as a statement throws its result away; every node's result must be "
        "tested by an `if`.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule return_not_boolean{
    .code = "CB005",
    .name = "Return value not True or False",
    .summary =
        "`return` gives the result of the (sub)tree, which is only `True` (success) or "
        "`False` (failure).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule missing_return{
    .code = "CB006",
    .name = "Path without a return",
    .summary = "Every path through a function ends in `return True` or `return False`.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unreachable_code{
    .code = "CB007",
    .name = "Unreachable code",
    .summary = "Nothing may follow a return, or an if/else that returns.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule several_statements_in_block{
    .code = "CB008",
    .name = "More than one statement in a block",
    .summary =
        "Each block holds exactly one if-else structure (or one return) that holds the whole "
        "control structure of that (sub)tree (Code-BT rule 3).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule if_without_else{
    .code = "CB009",
    .name = "if without else",
    .summary =
        "Every `if` has an `else`: `if f():` ... `else: return False`, `if not f():` ... "
        "`else: return True` (Code-BT rule 2).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule elif_used{
    .code = "CB010",
    .name = "elif",
    .summary = "Code-BT uses only nested if/else; `elif` is not allowed.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule and_or_used{
    .code = "CB011",
    .name = "and / or",
    .summary =
        "Only `not` may combine a node's result; `and` and `or` are not allowed (with "
        "--allow-and-or they are, between calls, as Sequence and Fallback).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule branches_not_a_pattern{
    .code = "CB012",
    .name = "Branches do not follow a Code-BT pattern",
    .summary =
        "`if f():` continues when f succeeds and its else returns False; `if not f():` runs "
        "its body when f fails and its else returns True (or the symmetric forms). Other "
        "shapes invert or ignore the result (Code-BT rule 2).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_function{
    .code = "CB013",
    .name = "Unknown function",
    .summary = "A call names an API of the library or a function defined before.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule call_before_definition{
    .code = "CB014",
    .name = "Call to a function not defined before",
    .summary =
        "Functions are written bottom-up: a function calls only functions defined before it "
        "(so there is no recursion).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_arguments{
    .code = "CB015",
    .name = "Wrong arguments",
    .summary =
        "A call gives each parameter of the API exactly one argument, by position or by its "
        "name; functions of the program take none.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule argument_not_literal{
    .code = "CB016",
    .name = "Argument not a literal",
    .summary =
        "An argument is a string naming an object, or a query call such as "
        "`locate(\"fridge\")`.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_kind_of_call{
    .code = "CB017",
    .name = "Condition, action or query in the wrong place",
    .summary =
        "Queries appear only as arguments; conditions and actions only as steps tested by "
        "`if`; `not` tests a condition.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_object{
    .code = "CB018",
    .name = "Unknown object or wrong type",
    .summary = "An argument names an object of the task (with --task) of the parameter's type.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule bad_signature{
    .code = "CB019",
    .name = "Function signature",
    .summary =
        "A Code-BT function is a plain top-level `def name():` with no parameters, "
        "decorators or async.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule name_clash{
    .code = "CB020",
    .name = "Name clash",
    .summary = "Each function has its own name, which is not the name of an API.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule code_outside_function{
    .code = "CB021",
    .name = "Code outside a function",
    .summary = "At the top level there are only function definitions (and a module docstring).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule missing_docstring{
    .code = "CB022",
    .name = "Missing docstring",
    .summary = "Each function starts with a docstring saying what the subtask does.",
    .fix = "",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule no_function{.code = "CB023",
                                  .name = "No function",
                                  .summary = "The code defines at least one function.",
                                  .fix = "",
                                  .severity = Severity::error,
                                  .docs = kRulesPage};

inline constexpr Rule unused_function{
    .code = "CB024",
    .name = "Function never used",
    .summary =
        "A function of the code under check is neither the main function nor called by "
        "another function.",
    .fix = "",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule api_not_selected{
    .code = "CB025",
    .name = "API not selected",
    .summary =
        "The code calls a condition or action that the API selection (phase 1's answer, or "
        "the selection the code answer carries) does not list.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule selected_api_unused{
    .code = "CB026",
    .name = "Selected API not used",
    .summary =
        "An API of the selection is never called by the program (this round or an earlier one).",
    .fix = "",
    .severity = Severity::warning,
    .docs = kRulesPage};

// --- the response (CB1xx) ----------------------------------------------------------------------

inline constexpr Rule invalid_json{
    .code = "CB100",
    .name = "Response is not valid JSON",
    .summary =
        "The response cannot be read as JSON: a syntax error, a duplicate key, nesting deeper "
        "than 64 levels, a NUL byte or a number out of range.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule not_a_json_object{
    .code = "CB101",
    .name = "Response is not a JSON object",
    .summary =
        "The response holds no JSON object: another JSON value, plain text, or a Python code "
        "block instead of JSON.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule missing_key{
    .code = "CB102",
    .name = "Required key missing or empty",
    .summary =
        "`code` is missing or empty, or an API selection has `conditions` without `actions` "
        "(or the reverse).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_type{
    .code = "CB103",
    .name = "Wrong type",
    .summary =
        "A field has the wrong JSON type: `code`, `function` and `explanation` are strings, "
        "`conditions` and `actions` arrays of strings.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_key{
    .code = "CB104",
    .name = "Unknown key",
    .summary =
        "The response has a key the format does not define (it is ignored): the keys are "
        "`code`, `function`, `explanation`, `conditions` and `actions`.",
    .fix = "",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule unknown_selected_api{
    .code = "CB105",
    .name = "Selected API not in the library",
    .summary = "A name in `conditions` or `actions` is not an API of the domain.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule selected_api_wrong_kind{
    .code = "CB106",
    .name = "Selected API of the wrong kind",
    .summary =
        "A condition check listed under `actions`, an action execution under `conditions`, "
        "or a query in either (queries are not selected).",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrapper_removed{
    .code = "CB107",
    .name = "Fence or prose around the answer removed",
    .summary =
        "The answer was wrapped in a markdown code fence or surrounded by text; btcheck "
        "removed it and read what was inside. Answer with the bare JSON object only.",
    .fix = "",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule api_selected_twice{
    .code = "CB108",
    .name = "API selected twice",
    .summary = "A name appears twice in `conditions` or in `actions`.",
    .fix = "",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule function_not_defined{
    .code = "CB109",
    .name = "`function` names no function of the code",
    .summary = "The response's `function` key names a function that its `code` does not define.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule selection_cannot_reach_goal{
    .code = "CB110",
    .name = "Selection cannot reach the goal",
    .summary =
        "With only the selected actions, no plan reaches the task's goal, while the whole "
        "library has one: the selection lacks an action the task needs.",
    .fix = "",
    .severity = Severity::error,
    .docs = kRulesPage};

}  // namespace btcheck::codebt::rules
