#include "btcheck/codebt/prompt.hpp"

#include <cctype>

#include <fmt/format.h>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/diagnostics/answer_format.hpp"

namespace btcheck::codebt {
namespace {

using domain::Formula;

std::string term_text(const domain::Term& term) {
  return term.kind == domain::Term::Kind::variable ? "?" + term.name : term.name;
}

std::string variables_text(const std::vector<domain::Parameter>& variables) {
  std::vector<std::string> out;
  for (const auto& v : variables)
    out.push_back(fmt::format("?{} - {}", v.name, v.type));
  return fmt::format("({})", fmt::join(out, " "));
}

// A formula in PDDL's syntax, as a task writes its goal.
std::string formula_text(const Formula& f) {
  std::vector<std::string> parts;
  for (const Formula& c : f.children)
    parts.push_back(formula_text(c));
  std::vector<std::string> args;
  for (const auto& a : f.args)
    args.push_back(term_text(a));
  const std::string inner = fmt::format("{}", fmt::join(parts, " "));
  switch (f.kind) {
    case Formula::Kind::truth:
      return "(and)";
    case Formula::Kind::falsity:
      return "(or)";
    case Formula::Kind::atom:
      return args.empty() ? fmt::format("({})", f.predicate)
                          : fmt::format("({} {})", f.predicate, fmt::join(args, " "));
    case Formula::Kind::equal:
      return fmt::format("(= {})", fmt::join(args, " "));
    case Formula::Kind::negation:
      return fmt::format("(not {})", inner);
    case Formula::Kind::conjunction:
      return fmt::format("(and {})", inner);
    case Formula::Kind::disjunction:
      return fmt::format("(or {})", inner);
    case Formula::Kind::implication:
      return fmt::format("(imply {})", inner);
    case Formula::Kind::forall:
      return fmt::format("(forall {} {})", variables_text(f.variables), inner);
    case Formula::Kind::exists:
      return fmt::format("(exists {} {})", variables_text(f.variables), inner);
    case Formula::Kind::at_most:
      return fmt::format("(at-most {} {} {})", f.bound, variables_text(f.variables), inner);
    case Formula::Kind::at_least:
      break;
  }
  return fmt::format("(at-least {} {} {})", f.bound, variables_text(f.variables), inner);
}

bool is_word_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// `text` with each whole-word occurrence of `word` replaced by `by`.
std::string replace_word(const std::string& text, const std::string& word, const std::string& by) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t found = text.find(word, at);
    if (found == std::string::npos || word.empty()) break;
    const bool starts = found == 0 || !is_word_character(text[found - 1]);
    const std::size_t end = found + word.size();
    const bool ends = end == text.size() || !is_word_character(text[end]);
    out += text.substr(at, found - at);
    out += starts && ends ? by : word;
    at = end;
  }
  return out + text.substr(at);
}

// An atom in the words of its predicate's description: "The robot holds `cup` in a hand."
std::string atom_in_words(const domain::Domain& domain, const Formula& atom) {
  const domain::Predicate* predicate = domain.find_predicate(atom.predicate);
  if (predicate == nullptr || predicate->description.empty() ||
      predicate->params.size() != atom.args.size())
    return {};
  std::string words = predicate->description;
  for (std::size_t i = 0; i < atom.args.size(); ++i)
    words = replace_word(words, predicate->params[i].name, "`" + atom.args[i].name + "`");
  return words;
}

// One literal of the goal in words: "holds: ..." / "must not hold: ...".
std::string literal_in_words(const domain::Domain& domain, const Formula& literal) {
  const bool negated = literal.kind == Formula::Kind::negation && literal.children.size() == 1;
  const Formula& atom = negated ? literal.children[0] : literal;
  const std::string words = atom.kind == Formula::Kind::atom ? atom_in_words(domain, atom) : "";
  const std::string text = formula_text(literal);
  if (words.empty()) return fmt::format("- `{}`", text);
  return fmt::format("- `{}`: {}{}", text, negated ? "this must NOT hold: " : "", words);
}

constexpr std::string_view kCitation =
    "Code-BT: A Code-Driven Approach to Behavior Tree Generation for Robot Tasks Planning with "
    "Large Language Models, Sec. 3.2, \"Constraint Rules\"";

// The linter's own rules on top of the paper's (docs/rules.md), stated as instructions.
constexpr std::string_view kLinterRules =
    "- Write each subtask as a function with a docstring, taking no parameters. Define a "
    "function before the functions that call it (bottom-up); the last function is the main "
    "task.\n"
    "- Use only `if` / `if not` ... `else`, calls of the APIs below and of functions defined "
    "before, and `return True` / `return False`: no `elif`, `and`, `or`, loops, variables, "
    "`try` or comparisons such as `== False`.\n"
    "- Test every call with an `if`; pass objects as string literals, or as a query's "
    "answer (`go_to(locate(\"the table\"))`).\n";

// An example from another domain, written here: both patterns, a subtask and the main task.
constexpr std::string_view kSelectionExample =
    "Task: put the book on the shelf.\n"
    "{\"conditions\": [\"is_holding\", \"is_on_top\"], \"actions\": [\"navigate_to\", "
    "\"grasp\", \"place_on_top\"]}\n";

constexpr std::string_view kCodeExample =
    "Task: put the book on the shelf.\n"
    "{\"function\": \"shelve_book\", \"code\": \"def fetch_book():\\n    \\\"\\\"\\\"Hold the "
    "book.\\\"\\\"\\\"\\n    if not is_holding(\\\"book\\\"):\\n        if "
    "navigate_to(\\\"desk\\\"):\\n            if grasp(\\\"book\\\"):\\n                return "
    "True\\n            else:\\n                return False\\n        else:\\n            "
    "return False\\n    else:\\n        return True\\n\\n\\ndef shelve_book():\\n    "
    "\\\"\\\"\\\"Put the book on the shelf.\\\"\\\"\\\"\\n    if fetch_book():\\n        if "
    "navigate_to(\\\"shelf\\\"):\\n            if place_on_top(\\\"book\\\", \\\"shelf\\\"):\\n  "
    "              return True\\n            else:\\n                return False\\n        "
    "else:\\n            return False\\n    else:\\n        return False\\n\"}\n";

void add_section(std::string& out, std::string_view title, const std::string& body) {
  if (!out.empty()) out += "\n";
  out += fmt::format("## {}\n\n{}", title, body);
  if (!body.empty() && body.back() != '\n') out += "\n";
}

std::string rules_section() {
  std::string out = fmt::format("The code follows the three constraint rules of Code-BT ({}):\n\n",
                                code_bt_citation());
  int n = 0;
  for (const std::string& rule : code_bt_constraint_rules())
    out += fmt::format("{}. \"{}\"\n", ++n, rule);
  out += "\nbtcheck checks them, and these too:\n\n";
  out += kLinterRules;
  return out;
}

}  // namespace

const std::vector<std::string>& code_bt_constraint_rules() {
  static const std::vector<std::string> rules = {
      "In addition to using the `if-else` keywords, we allow the use of `not` to evaluate the "
      "execution results of nodes. The `return` keyword is used to indicate the result, which "
      "can only be failure or success, represented by boolean values (`False` or `True`).",
      "The control flow within code blocks follows two logical patterns: If the condition is not "
      "met (`if not`), execute the corresponding function; otherwise, return `True`. If the "
      "condition is met or the operation is successful (`if`), execute the corresponding "
      "function; otherwise, return False. If all steps are successful, return True; otherwise, "
      "return False.",
      "Each code block can only use nested `if(not)` statements: Specifically, nested `if(not)` "
      "keywords are used to determine whether to proceed with the execution of the next "
      "function. Within a code block, only one if-else structure with the lowest indentation "
      "level is allowed, and this if-else structure contains all the control structure "
      "information of a behavior tree (subtree).",
  };
  return rules;
}

std::string_view code_bt_citation() {
  return kCitation;
}

std::string describe_task(const domain::Domain& domain, const domain::Task& task) {
  std::string out;
  if (!task.description.empty()) out += task.description + "\n\n";
  std::vector<std::string> objects;
  for (const auto& c : domain.constants)
    objects.push_back(fmt::format("`{}` ({})", c.name, c.type));
  for (const auto& o : task.objects)
    objects.push_back(fmt::format("`{}` ({})", o.name, o.type));
  out += fmt::format("Objects: {}.\n\n", fmt::join(objects, ", "));
  out += fmt::format("Goal: `{}`\n", formula_text(task.goal));
  const std::vector<Formula> literals = task.goal.kind == Formula::Kind::conjunction
                                            ? task.goal.children
                                            : std::vector<Formula>{task.goal};
  std::string words;
  for (const Formula& literal : literals)
    words += literal_in_words(domain, literal) + "\n";
  if (!words.empty()) out += "\nIn words, when the task is done:\n" + words;
  return out;
}

std::string render_prompt(const domain::Domain& domain, const PromptOptions& options) {
  const bool code = options.phase == PromptPhase::code;
  std::string out = code ? "# Code-BT phase 2: write the behaviour tree as code\n"
                         : "# Code-BT phase 1: select the APIs the task needs\n";
  out += "\n";
  out += code ? "Organise the selected APIs into Python functions, one per subtask, that follow "
                "the rules below; the code is converted into a behaviour tree.\n"
              : "Choose, from the API library below, the condition checks and action executions "
                "needed to accomplish the task.\n";
  if (options.task != nullptr) add_section(out, "Task", describe_task(domain, *options.task));
  ApiRenderOptions api;
  api.task = options.task;
  if (code) api.only = options.only;
  add_section(out, "API library", "```python\n" + render_api_python(domain, api) + "```\n");
  if (code) {
    add_section(out, "Rules", rules_section());
    if (!options.earlier_functions.empty())
      add_section(out, "Functions written before",
                  fmt::format("The code may call these, defined in earlier rounds: `{}`.\n",
                              fmt::join(options.earlier_functions, "`, `")));
  }
  add_section(out, "Example (another task and library)",
              std::string(code ? kCodeExample : kSelectionExample));
  const AnswerFormat& format =
      answer_format(code ? AnswerKind::json_code : AnswerKind::json_selection);
  std::string answer(format.format);
  answer[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(answer[0])));
  add_section(out, "Answer format", answer + ".\n");
  return out;
}

}  // namespace btcheck::codebt
