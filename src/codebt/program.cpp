// Code-BT rules and the code -> tree conversion, in one pass over the program: each block is
// judged and, when it follows the rules, turned into the node it stands for.
#include "btcheck/codebt/program.hpp"

#include "btcheck/codebt/api_library.hpp"
#include "codebt/text_lines.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

namespace btcheck::codebt {
namespace {

using tree::CategoryTag;
using tree::Node;

// --- the API library as the code sees it ---------------------------------------------------

struct Api {
  enum class Kind { condition, action, query };
  Kind kind = Kind::condition;
  std::string name;  // as the code calls it: python_identifier(domain name)
  const std::vector<domain::Parameter>* params = nullptr;
  const domain::Query* query = nullptr;
  std::string domain_name;  // as the domain declares it: the tree's node type
};

std::string_view kind_name(Api::Kind kind) {
  switch (kind) {
    case Api::Kind::condition:
      return "condition";
    case Api::Kind::action:
      return "action";
    case Api::Kind::query:
      return "query";
  }
  return "api";
}

class Library {
 public:
  explicit Library(const domain::Domain& domain) {
    for (const auto& condition : domain.conditions)
      add({Api::Kind::condition, condition.name, &condition.params, nullptr, {}});
    for (const auto& action : domain.actions)
      add({Api::Kind::action, action.name, &action.params, nullptr, {}});
    if (domain.predicates_are_conditions)
      for (const auto& predicate : domain.predicates)
        add({Api::Kind::condition, predicate.name, &predicate.params, nullptr, {}});
    for (const auto& query : domain.queries)
      add({Api::Kind::query, query.name, &query.params, &query, {}});
  }

  const Api* find(const std::string& name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? nullptr : &apis_[it->second];
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  void add(Api api) {
    api.domain_name = api.name;
    api.name = python_identifier(api.name);
    if (index_.count(api.name) != 0) return;  // the first declaration wins, as in the simulator
    index_.emplace(api.name, apis_.size());
    names_.push_back(api.name);
    apis_.push_back(std::move(api));
  }

  std::vector<Api> apis_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::string> names_;
};

}  // namespace

namespace {

// --- the rule catalogue --------------------------------------------------------------------

const char* const kRulesUri = "docs/rules.md";

std::vector<RuleInfo> make_rules() {
  auto rule = [](std::string id, std::string brief, std::string full, Severity severity) {
    std::string help = fmt::format("{} See {}, rule {}.", full, kRulesUri, id);
    return RuleInfo{std::move(id), std::move(brief), std::move(full), std::move(help), severity};
  };
  const Severity e = Severity::error;
  return {
      rule("CB001", "Python syntax error",
           "Python's own parser cannot parse the code (message, line and column as Python "
           "reports them).",
           e),
      rule("CB002", "Statement not allowed",
           "Code-BT code holds only function definitions, docstrings, if/else, API calls and "
           "`return True` / `return False`: no assignment, loop, try, with, import, class, "
           "pass, print, raise, assert, global or match.",
           e),
      rule("CB003", "Condition not allowed",
           "An `if` tests a call, or `not` of a call: not a variable, a literal, a comparison, "
           "arithmetic, a lambda, a comprehension or a double negation.",
           e),
      rule("CB004", "Result of a call not used",
           "A call written as a statement throws its result away; every node's result must be "
           "tested by an `if`.",
           e),
      rule("CB005", "Return value not True or False",
           "`return` gives the result of the (sub)tree, which is only `True` (success) or "
           "`False` (failure).",
           e),
      rule("CB006", "Path without a return",
           "Every path through a function ends in `return True` or `return False`.", e),
      rule("CB007", "Unreachable code", "Nothing may follow a return, or an if/else that returns.",
           e),
      rule("CB008", "More than one statement in a block",
           "Each block holds exactly one if-else structure (or one return) that holds the whole "
           "control structure of that (sub)tree (Code-BT rule 3).",
           e),
      rule("CB009", "if without else",
           "Every `if` has an `else`: `if f():` ... `else: return False`, `if not f():` ... "
           "`else: return True` (Code-BT rule 2).",
           e),
      rule("CB010", "elif", "Code-BT uses only nested if/else; `elif` is not allowed.", e),
      rule("CB011", "and / or",
           "Only `not` may combine a node's result; `and` and `or` are not allowed (with "
           "--allow-and-or they are, between calls, as Sequence and Fallback).",
           e),
      rule("CB012", "Branches do not follow a Code-BT pattern",
           "`if f():` continues when f succeeds and its else returns False; `if not f():` runs "
           "its body when f fails and its else returns True (or the symmetric forms). Other "
           "shapes invert or ignore the result (Code-BT rule 2).",
           e),
      rule("CB013", "Unknown function",
           "A call names an API of the library or a function defined before.", e),
      rule("CB014", "Call to a function not defined before",
           "Functions are written bottom-up: a function calls only functions defined before it "
           "(so there is no recursion).",
           e),
      rule("CB015", "Wrong arguments",
           "A call gives each parameter of the API exactly one argument, by position or by its "
           "name; functions of the program take none.",
           e),
      rule("CB016", "Argument not a literal",
           "An argument is a string naming an object, or a query call such as "
           "`locate(\"fridge\")`.",
           e),
      rule("CB017", "Condition, action or query in the wrong place",
           "Queries appear only as arguments; conditions and actions only as steps tested by "
           "`if`; `not` tests a condition.",
           e),
      rule("CB018", "Unknown object or wrong type",
           "An argument names an object of the task (with --task) of the parameter's type.", e),
      rule("CB019", "Function signature",
           "A Code-BT function is a plain top-level `def name():` with no parameters, "
           "decorators or async.",
           e),
      rule("CB020", "Name clash",
           "Each function has its own name, which is not the name of an API.", e),
      rule("CB021", "Code outside a function",
           "At the top level there are only function definitions (and a module docstring).", e),
      rule("CB022", "Missing docstring",
           "Each function starts with a docstring saying what the subtask does.",
           Severity::warning),
      rule("CB023", "No function", "The code defines at least one function.", e),
      rule("CB024", "Function never used",
           "A function of the code under check is neither the main function nor called by "
           "another function.",
           Severity::warning),
  };
}

// --- the checker ---------------------------------------------------------------------------

// What a block of code stands for: a constant result (`return True`), a node, or nothing
// (it broke a rule, already reported).
struct Piece {
  enum class Kind { invalid, constant, node };
  Kind kind = Kind::invalid;
  bool value = false;
  Node node;

  static Piece constant_of(bool v) { return {Kind::constant, v, {}}; }
  static Piece node_of(Node n) { return {Kind::node, false, std::move(n)}; }
  bool is_constant(bool v) const { return kind == Kind::constant && value == v; }
};

struct FunctionEntry {
  std::string name;
  std::size_t unit = 0;
  const Stmt* def = nullptr;
  std::set<std::string> callees;
};

std::unordered_map<std::string, std::string> object_types(const domain::Domain& domain,
                                                          const domain::Task* task) {
  std::unordered_map<std::string, std::string> types;
  for (const auto& c : domain.constants)
    types[c.name] = c.type;
  if (task != nullptr)
    for (const auto& o : task->objects)
      types[o.name] = o.type;
  return types;
}

class Checker {
 public:
  Checker(const std::vector<ProgramUnit>& units, const domain::Domain& domain,
          const ProgramOptions& options)
      : units_(units),
        domain_(domain),
        library_(domain),
        options_(options),
        unit_lines_(units.size()),
        object_types_(object_types(domain, options.task)) {}

  ProgramResult run() {
    collect_functions();
    std::vector<tree::BehaviorTree> trees;
    for (std::size_t f = 0; f < functions_.size(); ++f) {
      current_ = f;
      unit_ = functions_[f].unit;
      const Stmt& def = *functions_[f].def;
      Piece body = block(def.body, /*function_body=*/true, def.name_span);
      if (body.kind == Piece::Kind::constant) {
        // `return True` alone: a tree that always succeeds (fails).
        Node leaf;
        leaf.tag = leaf.type = body.value ? "AlwaysSuccess" : "AlwaysFailure";
        leaf.where = location(def.span.line, def.span.column);
        body = Piece::node_of(std::move(leaf));
      }
      if (body.kind == Piece::Kind::node) {
        tree::BehaviorTree tree;
        tree.id = def.name;
        tree.root = std::move(body.node);
        tree.where = location(def.span.line, def.span.column);
        trees.push_back(std::move(tree));
      }
    }
    result_.function_names.clear();
    for (const auto& f : functions_)
      result_.function_names.push_back(f.name);
    const std::string main = main_function();
    report_unused(main);
    const bool has_error =
        std::any_of(result_.findings.begin(), result_.findings.end(),
                    [](const Diagnostic& d) { return d.severity == Severity::error; });
    if (!has_error && !main.empty()) {
      tree::TreeDocument document;
      document.dialect = tree::Dialect::btcpp_v4;
      document.main_tree = main;
      document.trees = std::move(trees);
      for (const auto& unit : units_)
        document.files.push_back(unit.file);
      if (!units_.empty()) document.where = {units_.back().file, 1, 1};
      result_.tree = std::move(document);
    }
    return std::move(result_);
  }

 private:
  // --- locations and findings --------------------------------------------------------------

  SourceLocation location(int line, int column) const {
    const ProgramUnit& unit = units_[unit_];
    if (unit.locate) return unit.locate(line, column);
    return {unit.file, line, column};
  }

  bool fixes_allowed() const {
    // Edits are made on the file's text; inside a JSON string they would need escaping.
    return !units_[unit_].locate && units_[unit_].code != nullptr;
  }

  Diagnostic& report(std::string_view rule, const Span& span, std::string message, std::string help,
                     Severity severity = Severity::error) {
    Diagnostic finding;
    finding.rule_id = std::string(rule);
    finding.severity = severity;
    finding.message = std::move(message);
    finding.help = std::move(help);
    finding.begin = location(std::max(span.line, 1), std::max(span.column, 1));
    if (span.end_line > 0 && (span.end_line > span.line || span.end_column > span.column))
      finding.end = location(span.end_line, span.end_column);
    if (!units_[unit_].under_check) {
      // Earlier rounds were accepted before; their problems are still reported (the
      // assembled program is what converts) but do not fail this round.
      finding.severity = std::min(finding.severity, Severity::warning);
      finding.message += " (in an earlier round)";
    }
    result_.findings.push_back(std::move(finding));
    return result_.findings.back();
  }

  void attach_fix(Diagnostic& finding, std::string message, const Span& span,
                  std::string replacement, bool insertion = false) {
    if (!fixes_allowed()) return;
    TextEdit edit;
    edit.begin = location(span.line, span.column);
    if (!insertion) edit.end = location(span.end_line, span.end_column);
    edit.replacement = std::move(replacement);
    finding.fix = Fix{std::move(message), {std::move(edit)}};
  }

  // The code of `span`, to quote in messages and fixes. The unit's line index is built on first
  // use, so that quoting stays O(1) per finding (scanning from the start made 50,000 findings
  // quadratic).
  std::string source_text(const Span& span) const {
    const std::string* code = units_[unit_].code;
    if (code == nullptr) return {};
    std::unique_ptr<TextLines>& lines = unit_lines_[unit_];
    if (!lines) lines = std::make_unique<TextLines>(*code);
    const std::size_t begin = lines->offset_of(span.line, span.column);
    const std::size_t end = lines->offset_of(span.end_line, span.end_column);
    return end > begin ? code->substr(begin, end - begin) : std::string();
  }

  // --- functions ---------------------------------------------------------------------------

  void collect_functions() {
    std::unordered_map<std::string, std::size_t>& seen = function_index_;
    for (std::size_t u = 0; u < units_.size(); ++u) {
      unit_ = u;
      bool any_function = false;
      const std::vector<Stmt>& body = units_[u].module->body;
      for (std::size_t i = 0; i < body.size(); ++i) {
        const Stmt& stmt = body[i];
        if (stmt.kind == Stmt::Kind::function_def) {
          any_function = true;
          check_signature(stmt);
          if (const Api* api = library_.find(stmt.name)) {
            report("CB020", stmt.name_span,
                   fmt::format("function `{}` has the name of the {} API `{}`", stmt.name,
                               kind_name(api->kind), stmt.name),
                   "rename the function: calls to this name mean the API");
            continue;
          }
          if (const auto it = seen.find(stmt.name); it != seen.end()) {
            const SourceLocation first = functions_[it->second].def->name_span.line > 0
                                             ? location_in(functions_[it->second].unit,
                                                           functions_[it->second].def->name_span)
                                             : SourceLocation{};
            report("CB020", stmt.name_span,
                   fmt::format("function `{}` is defined twice (first at {})", stmt.name,
                               to_string(first)),
                   "give each subtask function its own name");
            continue;
          }
          seen.emplace(stmt.name, functions_.size());
          functions_.push_back({stmt.name, u, &stmt, {}});
        } else if (i == 0 && is_docstring(stmt)) {
          continue;  // a module docstring
        } else if (forbidden_statement(stmt)) {
          continue;  // reported (imports, classes, assignments ...)
        } else {
          report("CB021", stmt.span, fmt::format("{} outside a function", describe_statement(stmt)),
                 "put all code inside subtask functions; the last function is the main tree "
                 "(no `if __name__ == \"__main__\":` and no call at the top level)");
        }
      }
      if (!any_function && units_[u].under_check)
        report("CB023", {1, 1, 0, 0}, "the code defines no function",
               "write the subtask as `def name():` with a docstring and one if-else structure");
    }
  }

  SourceLocation location_in(std::size_t unit, const Span& span) {
    const std::size_t saved = unit_;
    unit_ = unit;
    SourceLocation where = location(span.line, span.column);
    unit_ = saved;
    return where;
  }

  void check_signature(const Stmt& def) {
    if (def.is_async)
      report("CB019", def.span, fmt::format("`{}` is an async function", def.name),
             "write `def`, not `async def`: a subtree runs when it is ticked");
    if (def.decorator_count > 0)
      report("CB019", def.span, fmt::format("`{}` has decorators", def.name),
             "remove the decorators");
    if (!def.params.empty())
      report("CB019", def.name_span,
             fmt::format("`{}` takes parameters ({}); Code-BT functions take none", def.name,
                         fmt::join(def.params, ", ")),
             "a subtree has no arguments: write the objects into its calls as strings");
  }

  static bool is_docstring(const Stmt& stmt) {
    return stmt.kind == Stmt::Kind::expr_stmt && stmt.has_value &&
           stmt.value.kind == Expr::Kind::constant && stmt.value.constant == Expr::Constant::string;
  }

  static std::string describe_statement(const Stmt& stmt) {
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

  // Reports a statement kind Code-BT never allows; false for the others.
  bool forbidden_statement(const Stmt& stmt) {
    static const std::map<std::string, std::pair<std::string, std::string>, std::less<>> kinds = {
        {"Assign", {"assignment", "test the call directly: `if f(...):`"}},
        {"AugAssign", {"assignment", "test the call directly: `if f(...):`"}},
        {"AnnAssign", {"assignment", "test the call directly: `if f(...):`"}},
        {"For", {"`for` loop", "write each step as its own nested `if`; a BT has no loops here"}},
        {"AsyncFor", {"`for` loop", "write each step as its own nested `if`"}},
        {"While", {"`while` loop", "write each step as its own nested `if`"}},
        {"Try", {"`try`", "a failing call returns False: test it with `if`"}},
        {"TryStar", {"`try`", "a failing call returns False: test it with `if`"}},
        {"With", {"`with`", "call the APIs directly inside the if-else structure"}},
        {"AsyncWith", {"`with`", "call the APIs directly inside the if-else structure"}},
        {"Import", {"`import`", "the API functions are given; nothing is imported"}},
        {"ImportFrom", {"`import`", "the API functions are given; nothing is imported"}},
        {"ClassDef", {"`class`", "write subtasks as plain functions"}},
        {"Pass", {"`pass`", "end the path with `return True` or `return False`"}},
        {"Raise", {"`raise`", "report failure with `return False`"}},
        {"Assert", {"`assert`", "test the condition with `if` and `return False` otherwise"}},
        {"Global", {"`global`", "Code-BT code keeps no state"}},
        {"Nonlocal", {"`nonlocal`", "Code-BT code keeps no state"}},
        {"Delete", {"`del`", "Code-BT code keeps no state"}},
        {"Match", {"`match`", "use nested `if` / `if not`"}},
        {"Break", {"`break`", "Code-BT code has no loops"}},
        {"Continue", {"`continue`", "Code-BT code has no loops"}},
    };
    if (stmt.kind == Stmt::Kind::expr_stmt && stmt.has_value &&
        stmt.value.kind == Expr::Kind::call && stmt.value.name == "print") {
      report("CB002", stmt.span, "`print` is not allowed",
             "a behaviour tree does not print; remove the call");
      return true;
    }
    const auto it = kinds.find(stmt.python_kind);
    if (it == kinds.end()) return false;
    report("CB002", stmt.span, fmt::format("{} is not allowed in Code-BT code", it->second.first),
           it->second.second);
    return true;
  }

  // --- blocks ------------------------------------------------------------------------------

  // A block: the function body (after its docstring) or a branch of an if.
  Piece block(const std::vector<Stmt>& stmts, bool function_body, const Span& owner) {
    std::size_t first = 0;
    if (function_body) {
      if (!stmts.empty() && is_docstring(stmts[0])) {
        first = 1;
      } else if (units_[unit_].under_check) {
        report("CB022", owner,
               fmt::format("function `{}` has no docstring", functions_[current_].name),
               "start the function with a docstring that says what the subtask does",
               Severity::warning);
      }
    }
    const Stmt* main = nullptr;
    std::size_t main_index = 0;
    bool broken = false;
    for (std::size_t i = first; i < stmts.size(); ++i) {
      const Stmt& stmt = stmts[i];
      const bool control = stmt.kind == Stmt::Kind::return_stmt || stmt.kind == Stmt::Kind::if_stmt;
      if (!control) {
        broken = true;
        other_statement(stmt);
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
        Span rest = stmt.span;
        rest.end_line = stmts.back().span.end_line;
        rest.end_column = stmts.back().span.end_column;
        report("CB007", rest,
               fmt::format("unreachable code: the {} on line {} always returns",
                           main->kind == Stmt::Kind::return_stmt ? "return" : "if-else",
                           main->span.line),
               "remove it, or move it into the branch where it belongs");
        broken = true;
        break;
      }
      if (i == main_index + 1 && stmt.kind == Stmt::Kind::return_stmt) continue;  // see CB009
      report("CB008", stmt.span,
             fmt::format("a second {} in this block; a block holds exactly one if-else "
                         "structure",
                         stmt.kind == Stmt::Kind::if_stmt ? "`if`" : "`return`"),
             "nest it inside a branch of the first `if` (the branch where it runs), or make a "
             "separate subtask function and call it");
      broken = true;
    }
    if (main == nullptr) {
      if (!broken || stmts.size() == first)
        report("CB006", owner,
               function_body
                   ? fmt::format("function `{}` does not return", functions_[current_].name)
                   : std::string("this branch does not return"),
               "end every path with `return True` or `return False`");
      return {};
    }
    const Stmt* next = main_index + 1 < stmts.size() ? &stmts[main_index + 1] : nullptr;
    Piece piece = statement(*main, next);
    return broken ? Piece{} : piece;
  }

  void other_statement(const Stmt& stmt) {
    if (forbidden_statement(stmt)) return;
    if (stmt.kind == Stmt::Kind::function_def) {
      report("CB019", stmt.name_span,
             fmt::format("function `{}` is defined inside another function", stmt.name),
             "define every subtask function at the top level, before the functions that call it");
      return;
    }
    if (stmt.kind == Stmt::Kind::expr_stmt && stmt.has_value) {
      const Expr& value = stmt.value;
      if (value.kind == Expr::Kind::call) {
        step(value);  // still check the call itself
        report("CB004", stmt.span,
               fmt::format("the result of `{}` is not used",
                           value.name.empty() ? "the call" : value.name),
               fmt::format("test it: `if {}:` ... `else: return False`",
                           source_text(value.span).empty() ? value.name + "(...)"
                                                           : source_text(value.span)));
        return;
      }
      if (value.kind == Expr::Kind::constant && value.constant == Expr::Constant::string) {
        report("CB002", stmt.span, "a string statement is not allowed here",
               "only the first statement of a function may be a string (its docstring)");
        return;
      }
      report("CB002", stmt.span,
             fmt::format("a `{}` expression statement is not allowed", value.python_kind),
             "a block holds one if-else structure or a return");
      return;
    }
    report("CB002", stmt.span, fmt::format("a `{}` statement is not allowed", stmt.python_kind),
           "a block holds one if-else structure or a return");
  }

  Piece statement(const Stmt& stmt, const Stmt* next) {
    if (stmt.kind == Stmt::Kind::return_stmt) return return_value(stmt);
    return if_statement(stmt, next);
  }

  Piece return_value(const Stmt& stmt) {
    if (stmt.has_value && stmt.value.kind == Expr::Kind::constant &&
        stmt.value.constant == Expr::Constant::boolean)
      return Piece::constant_of(stmt.value.bool_value);
    const std::string what = !stmt.has_value
                                 ? "a bare `return`"
                                 : fmt::format("`return {}`", source_text(stmt.value.span));
    Diagnostic& finding = report(
        "CB005", stmt.span, fmt::format("{} gives no result: return only True or False", what),
        stmt.has_value && stmt.value.kind == Expr::Kind::call
            ? "to pass a call's result on, test it: `if f(): return True else: return False`"
            : "write `return True` (success) or `return False` (failure)");
    if (stmt.has_value && stmt.value.kind == Expr::Kind::call &&
        stmt.span.line == stmt.span.end_line) {
      const std::string indent(static_cast<std::size_t>(std::max(stmt.span.column - 1, 0)), ' ');
      const std::string call = source_text(stmt.value.span);
      attach_fix(finding, "test the call and return its result", stmt.span,
                 fmt::format("if {}:\n{}    return True\n{}else:\n{}    return False", call, indent,
                             indent, indent));
    }
    return {};
  }

  Piece if_statement(const Stmt& stmt, const Stmt* next) {
    if (!stmt.orelse.empty() && stmt.orelse[0].is_elif) {
      report("CB010", stmt.orelse[0].span, "`elif` is not allowed in Code-BT code",
             "write `else:` and nest an `if` inside it (one if-else per block)");
    }
    bool negated = false;
    std::optional<Node> test = condition(stmt.value, negated);
    Piece body = block(stmt.body, false, stmt.span);
    Piece otherwise;
    if (stmt.orelse.empty()) {
      missing_else(stmt, negated, next);
    } else {
      Span else_span = stmt.else_span.line > 0 ? stmt.else_span : stmt.orelse[0].span;
      otherwise = block(stmt.orelse, false, else_span);
    }
    if (!test || body.kind == Piece::Kind::invalid || otherwise.kind == Piece::Kind::invalid)
      return {};
    return combine(stmt, std::move(*test), negated, std::move(body), std::move(otherwise));
  }

  // The `if <test>` part of an if statement: findings about the statement point there rather
  // than at its whole body.
  static Span header_of(const Stmt& stmt) {
    Span span = stmt.span;
    if (stmt.has_value) {
      span.end_line = stmt.value.span.end_line;
      span.end_column = stmt.value.span.end_column;
    }
    return span;
  }

  void missing_else(const Stmt& stmt, bool negated, const Stmt* next) {
    const char* value = negated ? "True" : "False";
    const std::string indent(static_cast<std::size_t>(std::max(stmt.span.column - 1, 0)), ' ');
    if (next != nullptr && next->kind == Stmt::Kind::return_stmt) {
      Diagnostic& finding = report(
          "CB009", header_of(stmt),
          fmt::format("`if` without `else`; the `return` on line {} after it must be its else "
                      "branch",
                      next->span.line),
          "write that return under `else:`");
      attach_fix(finding, "move the return under `else:`",
                 {next->span.line, next->span.column, 0, 0}, "else:\n" + indent + "    ",
                 /*insertion=*/true);
      return;
    }
    Diagnostic& finding = report(
        "CB009", header_of(stmt), "`if` without `else`",
        fmt::format("add `else: return {}` (`if {}f():` {})", value, negated ? "not " : "",
                    negated ? "runs its body when f fails, so otherwise the (sub)tree "
                              "succeeds"
                            : "continues when f succeeds, so otherwise the (sub)tree fails"));
    attach_fix(finding, fmt::format("add `else: return {}`", value),
               {stmt.span.end_line, stmt.span.end_column, 0, 0},
               fmt::format("\n{}else:\n{}    return {}", indent, indent, value), true);
  }

  // The four Code-BT patterns; anything else inverts or ignores the test's result.
  Piece combine(const Stmt& stmt, Node test, bool negated, Piece body, Piece otherwise) {
    // `if not f(): B else: E` is `if f(): E else: B`.
    Piece& on_success = negated ? otherwise : body;
    Piece& on_failure = negated ? body : otherwise;
    const SourceLocation where = location(stmt.span.line, stmt.span.column);
    if (negated && test.category == CategoryTag::action && on_failure.kind == Piece::Kind::node)
      report("CB017", stmt.value.span,
             fmt::format("`if not {}():` runs its body when the action fails; `not` tests a "
                         "condition",
                         python_identifier(test.type)),
             "test first, with a condition, whether the action is needed: `if not cond(): "
             "<action> else: return True`",
             Severity::warning);
    if (on_failure.is_constant(false)) {
      if (on_success.is_constant(true)) return Piece::node_of(std::move(test));
      if (on_success.kind == Piece::Kind::node)
        return Piece::node_of(
            composite("Sequence", std::move(test), std::move(on_success.node), where));
    }
    if (on_success.is_constant(true) && on_failure.kind == Piece::Kind::node)
      return Piece::node_of(
          composite("Fallback", std::move(test), std::move(on_failure.node), where));
    // Not a pattern: say what the code does instead.
    const std::string call = test_text(stmt.value);
    std::string message;
    std::string help;
    if (on_success.kind == Piece::Kind::constant && on_failure.kind == Piece::Kind::constant) {
      if (on_success.value == on_failure.value) {
        message = fmt::format("both branches return {}: the result of `{}` is ignored",
                              on_success.value ? "True" : "False", call);
        help = "test a node only to decide between continuing and returning";
      } else {
        message = fmt::format("the branches return the opposite of `{}`", call);
        help =
            "return True when the test succeeds: `if f(): return True else: return False`, "
            "or `if not f(): return False else: return True`";
      }
    } else if (on_success.kind == Piece::Kind::node && on_failure.kind == Piece::Kind::node) {
      message = fmt::format("both branches of `if {}` go on with more steps", call);
      help = negated ? "`if not f():` runs its body when f fails; its `else` must be "
                       "`return True`"
                     : "`if f():` goes on when f succeeds; its `else` must be `return False`";
    } else {
      if (on_failure.is_constant(true)) {
        message = fmt::format(
            "when `{}` fails the (sub)tree succeeds, and when it succeeds the "
            "code goes on",
            test_plain(stmt.value));
        help = negated ? "`if not f():` must have `else: return True` and do the work in its body"
                       : "`if f():` must have `else: return False`; to try something when f "
                         "fails write `if not f(): ... else: return True`";
      } else {
        message = fmt::format(
            "when `{}` succeeds the (sub)tree fails, and when it fails the "
            "code goes on",
            test_plain(stmt.value));
        help = negated ? "`if not f():` must have `else: return True`; to go on when f "
                         "succeeds write `if f(): ... else: return False`"
                       : "`if f():` must have `else: return False` and do the work in its body";
      }
    }
    report("CB012", header_of(stmt), std::move(message), std::move(help));
    return {};
  }

  std::string test_text(const Expr& test) const {
    const std::string text = source_text(test.span);
    return text.empty() ? "the test" : text;
  }
  std::string test_plain(const Expr& test) const {
    const Expr& call =
        test.kind == Expr::Kind::not_op && !test.operands.empty() ? test.operands[0] : test;
    return test_text(call);
  }

  static Node composite(const char* type, Node first, Node rest, const SourceLocation& where) {
    Node node;
    node.tag = node.type = type;
    node.where = where;
    node.children.push_back(std::move(first));
    if (rest.type == type && rest.category == CategoryTag::none) {
      for (Node& child : rest.children)
        node.children.push_back(std::move(child));
    } else {
      node.children.push_back(std::move(rest));
    }
    return node;
  }

  // --- tests and calls ---------------------------------------------------------------------

  std::optional<Node> condition(const Expr& test, bool& negated) {
    negated = false;
    const Expr* inner = &test;
    if (test.kind == Expr::Kind::not_op && !test.operands.empty()) {
      negated = true;
      inner = &test.operands[0];
      if (inner->kind == Expr::Kind::not_op) {
        report("CB003", test.span, "double negation: `not not`",
               "test the call directly: `if f():`");
        return std::nullopt;
      }
    }
    std::optional<Node> node = test_operand(*inner, /*in_bool_op=*/false);
    return node;
  }

  std::optional<Node> test_operand(const Expr& expr, bool in_bool_op) {
    if (expr.kind == Expr::Kind::call) return step(expr);
    if (expr.kind == Expr::Kind::and_op || expr.kind == Expr::Kind::or_op) {
      const char* word = expr.kind == Expr::Kind::and_op ? "and" : "or";
      if (!options_.allow_and_or) {
        report("CB011", expr.span, fmt::format("`{}` is not allowed in Code-BT code", word),
               expr.kind == Expr::Kind::and_op
                   ? "nest the tests instead: `if a():` then inside it `if b():`"
                   : "nest the tests instead: `if not a():` then inside it `if not b():` (each "
                     "`else: return True`)");
        return std::nullopt;
      }
      Node node;
      node.tag = node.type = expr.kind == Expr::Kind::and_op ? "Sequence" : "Fallback";
      node.where = location(expr.span.line, expr.span.column);
      bool ok = true;
      for (const Expr& operand : expr.operands) {
        if (operand.kind == Expr::Kind::not_op) {
          report("CB011", operand.span, fmt::format("`not` inside `{}`", word),
                 "only calls may be combined with `and` / `or`; nest the `if`s to negate one");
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
    std::string what;
    if (expr.kind == Expr::Kind::name)
      what = fmt::format("the name `{}`", expr.name);
    else if (expr.kind == Expr::Kind::constant)
      what = fmt::format("the literal `{}`", expr.literal_text);
    else if (expr.kind == Expr::Kind::not_op)
      what = "`not` here";
    else
      what = fmt::format("a `{}` expression", expr.python_kind);
    report("CB003", expr.span,
           fmt::format("{} cannot be a condition{}", what, in_bool_op ? " operand" : ""),
           expr.python_kind == "Compare"
               ? "test the call itself: `if f():` (not `if f() == True:`)"
               : "an `if` tests an API call or a subtask call: `if f(...):` or `if not f(...):`");
    return std::nullopt;
  }

  // A call used as a step: an API condition or action, or a function of the program.
  std::optional<Node> step(const Expr& call) {
    const Expr& callee = call.callee();
    if (call.name.empty() || callee.kind != Expr::Kind::name) {
      std::string help = "call an API of the library or a function defined before, by its name";
      if (callee.kind == Expr::Kind::attribute && library_.find(callee.name))
        help = fmt::format("call the API as `{}(...)`", callee.name);
      report("CB013", callee.span,
             fmt::format("`{}` is not a function of the library",
                         call.name.empty() ? "this call" : call.name),
             help);
      return std::nullopt;
    }
    const std::string& name = call.name;
    if (const Api* api = library_.find(name)) {
      if (api->kind == Api::Kind::query) {
        report("CB017", call.span,
               fmt::format("`{}` is a query: it names an object and can only be an argument", name),
               fmt::format("pass it to an action or condition, e.g. `go_to({}(...))`", name));
        return std::nullopt;
      }
      return api_call(call, *api);
    }
    if (name == "print") {
      report("CB002", call.span, "`print` is not allowed",
             "a behaviour tree does not print; remove the call");
      return std::nullopt;
    }
    if (const auto found = function_index_.find(name); found != function_index_.end()) {
      const std::size_t f = found->second;
      if (f >= current_) {
        report("CB014", callee.span,
               f == current_ ? fmt::format("`{}` calls itself: recursion is not allowed", name)
                             : fmt::format("`{}` is defined after `{}`; a function may call only "
                                           "functions defined before it",
                                           name, functions_[current_].name),
               f == current_ ? "a tree cannot contain itself; call the lower-level subtasks"
                             : fmt::format("define `{}` before `{}` (functions are written "
                                           "bottom-up)",
                                           name, functions_[current_].name));
        return std::nullopt;
      }
      if (!call.args.empty() || !call.keywords.empty())
        report("CB015", call.span,
               fmt::format("`{}` is a subtask function and takes no arguments", name),
               fmt::format("call it as `{}()`", name));
      functions_[current_].callees.insert(name);
      Node node;
      node.tag = node.type = "SubTree";
      node.category = CategoryTag::subtree;
      node.subtree_id = name;
      node.where = location(call.span.line, call.span.column);
      return node;
    }
    std::vector<std::string> candidates = library_.names();
    // Every unknown call weighs its name against the functions before it: the budget keeps a file
    // of thousands of functions and typos linear. Past it, only API names are suggested.
    const std::size_t considered = std::min(current_, suggestion_budget_);
    suggestion_budget_ -= considered;
    for (std::size_t f = current_ - considered; f < current_; ++f)
      candidates.push_back(functions_[f].name);
    const std::vector<std::string> close = closest_names(name, candidates);
    Diagnostic& finding = report(
        "CB013", callee.span,
        fmt::format("`{}` is neither an API of the library nor a function defined before{}", name,
                    did_you_mean(name, candidates)),
        close.empty() ? "use only the APIs you were given" : fmt::format("call `{}`", close[0]));
    if (close.size() == 1)
      attach_fix(finding, fmt::format("call `{}`", close[0]), callee.span, close[0]);
    return std::nullopt;
  }

  std::optional<Node> api_call(const Expr& call, const Api& api) {
    Node node;
    node.type = api.domain_name;
    node.tag = api.kind == Api::Kind::action ? "Action" : "Condition";
    node.category = api.kind == Api::Kind::action ? CategoryTag::action : CategoryTag::condition;
    node.where = location(call.span.line, call.span.column);
    std::optional<std::vector<tree::Port>> ports = arguments(call, api);
    if (!ports) return std::nullopt;
    node.ports = std::move(*ports);
    return node;
  }

  // Binds a call's arguments to the API's parameters; the values are object names.
  std::optional<std::vector<tree::Port>> arguments(const Expr& call, const Api& api) {
    const std::vector<domain::Parameter>& params = *api.params;
    std::vector<std::string> param_names;  // as the code writes them (`from` is `from_`)
    for (const auto& p : params)
      param_names.push_back(python_identifier(p.name));
    const std::string signature = fmt::format("{}({})", api.name, fmt::join(param_names, ", "));
    std::vector<const Expr*> bound(params.size(), nullptr);
    bool ok = true;
    for (std::size_t i = 0; i < call.args.size(); ++i) {
      const Expr& arg = call.args[i];
      if (arg.kind == Expr::Kind::starred) {
        report("CB016", arg.span, "`*` arguments are not allowed",
               fmt::format("write each argument as a string: `{}`", signature));
        ok = false;
      } else if (i >= params.size()) {
        report("CB015", arg.span,
               fmt::format("`{}` takes {} argument{}, {} given", api.name, params.size(),
                           params.size() == 1 ? "" : "s", call.args.size()),
               fmt::format("call it as `{}`", signature));
        ok = false;
        break;
      } else {
        bound[i] = &arg;
      }
    }
    for (const Expr& keyword : call.keywords) {
      if (keyword.name.empty()) {
        report("CB016", keyword.span, "`**` arguments are not allowed",
               fmt::format("write each argument as a string: `{}`", signature));
        ok = false;
        continue;
      }
      const auto at = std::find(param_names.begin(), param_names.end(), keyword.name);
      if (at == param_names.end()) {
        report("CB015", keyword.span,
               fmt::format("`{}` has no parameter `{}`{}", api.name, keyword.name,
                           did_you_mean(keyword.name, param_names)),
               fmt::format("its parameters: `{}`", signature));
        ok = false;
        continue;
      }
      const std::size_t index = static_cast<std::size_t>(at - param_names.begin());
      if (bound[index] != nullptr) {
        report("CB015", keyword.span,
               fmt::format("parameter `{}` of `{}` is given twice", keyword.name, api.name),
               fmt::format("give each parameter one argument: `{}`", signature));
        ok = false;
        continue;
      }
      bound[index] = &keyword.operands.at(0);
    }
    for (std::size_t i = 0; i < params.size() && ok; ++i) {
      if (bound[i] != nullptr) continue;
      report("CB015", call.span,
             fmt::format("`{}` is missing its argument `{}`", api.name, params[i].name),
             fmt::format("call it as `{}`", signature));
      ok = false;
    }
    if (!ok) return std::nullopt;
    std::vector<tree::Port> ports;
    for (std::size_t i = 0; i < params.size(); ++i) {
      std::optional<std::string> object = argument_value(*bound[i], api, params[i]);
      if (!object) {
        ok = false;
        continue;
      }
      ports.push_back(
          {params[i].name, *object, location(bound[i]->span.line, bound[i]->span.column)});
    }
    if (!ok) return std::nullopt;
    return ports;
  }

  std::optional<std::string> argument_value(const Expr& arg, const Api& api,
                                            const domain::Parameter& param) {
    if (arg.kind == Expr::Kind::constant && arg.constant == Expr::Constant::string)
      return checked_object(arg.string_value, arg.span, api.name, param);
    if (arg.kind == Expr::Kind::call) {
      const Api* inner = arg.name.empty() ? nullptr : library_.find(arg.name);
      if (inner != nullptr && inner->kind == Api::Kind::query)
        return query_value(arg, *inner, api, param);
      if (inner != nullptr) {
        report("CB017", arg.span,
               fmt::format("`{}` is {} {}; an argument must name an object", arg.name,
                           inner->kind == Api::Kind::action ? "an" : "a", kind_name(inner->kind)),
               "test it in its own `if` before this call, and pass the object as a string");
        return std::nullopt;
      }
      report("CB016", arg.span,
             fmt::format("`{}` is not a query of the library; an argument is a string or a "
                         "query call",
                         arg.name.empty() ? "this call" : arg.name),
             "pass the object's name as a string");
      return std::nullopt;
    }
    if (arg.kind == Expr::Kind::name) {
      Diagnostic& finding = report(
          "CB016", arg.span,
          fmt::format("the name `{}` is not a literal; Code-BT code has no variables", arg.name),
          fmt::format("write the object as a string: `\"{}\"`", arg.name));
      attach_fix(finding, fmt::format("quote `{}`", arg.name), arg.span,
                 fmt::format("\"{}\"", arg.name));
      return std::nullopt;
    }
    const std::string what = arg.kind == Expr::Kind::constant
                                 ? fmt::format("the literal `{}`", arg.literal_text)
                                 : fmt::format("a `{}` expression", arg.python_kind);
    report("CB016", arg.span,
           fmt::format("{} cannot be an argument of `{}`: parameter `{}` takes an object name",
                       what, api.name, param.name),
           "pass the object's name as a string, e.g. `\"table\"`, or a query call");
    return std::nullopt;
  }

  std::optional<std::string> query_value(const Expr& call, const Api& query, const Api& outer,
                                         const domain::Parameter& param) {
    const std::vector<domain::Parameter>& params = *query.params;
    if (!call.keywords.empty() || call.args.size() != params.size()) {
      report("CB015", call.span,
             fmt::format("query `{}` takes {} argument{}, {} given", query.name, params.size(),
                         params.size() == 1 ? "" : "s", call.args.size() + call.keywords.size()),
             fmt::format("call it as `{}(\"...\")`", query.name));
      return std::nullopt;
    }
    std::vector<std::string> values;
    for (const Expr& arg : call.args) {
      if (arg.kind != Expr::Kind::constant || arg.constant != Expr::Constant::string) {
        report("CB016", arg.span,
               fmt::format("an argument of query `{}` must be a string", query.name),
               fmt::format("e.g. `{}(\"fridge\")`", query.name));
        return std::nullopt;
      }
      values.push_back(arg.string_value);
    }
    if (values.empty()) {
      report("CB016", call.span, fmt::format("query `{}` names no object", query.name),
             "a query takes the name of what it looks for");
      return std::nullopt;
    }
    const auto answer = query.query->answers.find(values[0]);
    const std::string object = answer != query.query->answers.end() ? answer->second : values[0];
    const std::string& returns = query.query->returns;
    if (!domain_.is_subtype(returns, param.type) && !domain_.is_subtype(param.type, returns)) {
      report("CB018", call.span,
             fmt::format("`{}` gives a `{}`, but parameter `{}` of `{}` takes a `{}`", query.name,
                         returns, param.name, outer.name, param.type),
             "pass an object of the parameter's type");
      return std::nullopt;
    }
    return checked_object(object, call.span, outer.name, param);
  }

  std::optional<std::string> checked_object(const std::string& object, const Span& span,
                                            const std::string& api,
                                            const domain::Parameter& param) {
    const domain::Task* task = options_.task;
    const auto known = object_types_.find(object);
    const std::string type = known == object_types_.end() ? std::string() : known->second;
    if (type.empty()) {
      if (task == nullptr) return object;  // objects are known only with a task
      // The candidates for the did-you-mean are collected only for the error.
      std::vector<std::string> names;
      for (const auto& c : domain_.constants)
        names.push_back(c.name);
      for (const auto& o : task->objects)
        names.push_back(o.name);
      report(
          "CB018", span,
          fmt::format("`{}` is not an object of the task{}", object, did_you_mean(object, names)),
          fmt::format("parameter `{}` of `{}` takes a `{}`", param.name, api, param.type));
      return std::nullopt;
    }
    if (!domain_.is_subtype(type, param.type)) {
      report("CB018", span,
             fmt::format("parameter `{}` of `{}` takes a `{}`, but `{}` is a `{}`", param.name, api,
                         param.type, object, type),
             "pass an object of the parameter's type");
      return std::nullopt;
    }
    return object;
  }

  // --- the program as a whole --------------------------------------------------------------

  std::string main_function() const {
    if (!options_.main_function.empty()) {
      for (const auto& f : functions_)
        if (f.name == options_.main_function) return f.name;
      std::vector<std::string> names;
      for (const auto& f : functions_)
        names.push_back(f.name);
      throw InputError({"--main", 0, 0},
                       fmt::format("no function `{}` in the program{}", options_.main_function,
                                   did_you_mean(options_.main_function, names)));
    }
    return functions_.empty() ? std::string() : functions_.back().name;
  }

  void report_unused(const std::string& main) {
    std::set<std::string> used{main};
    for (std::size_t f = functions_.size(); f-- > 0;)
      if (used.count(functions_[f].name) != 0)
        used.insert(functions_[f].callees.begin(), functions_[f].callees.end());
    for (const auto& f : functions_) {
      if (used.count(f.name) != 0 || !units_[f.unit].under_check) continue;
      unit_ = f.unit;
      report("CB024", f.def->name_span,
             fmt::format("function `{}` is never called (the main tree is `{}`)", f.name, main),
             fmt::format("call it from `{}` where the subtask belongs, or remove it", main),
             Severity::warning);
    }
  }

  const std::vector<ProgramUnit>& units_;
  const domain::Domain& domain_;
  Library library_;
  const ProgramOptions& options_;
  std::vector<FunctionEntry> functions_;
  std::unordered_map<std::string, std::size_t> function_index_;  // name -> functions_ index
  // Function names an unknown call may still be compared with, for its did-you-mean (CB013).
  std::size_t suggestion_budget_ = 200'000;
  mutable std::vector<std::unique_ptr<TextLines>> unit_lines_;  // see source_text
  // Object name -> type: the domain's constants, then the task's objects (which win), as the
  // simulator resolves them; one lookup per argument.
  std::unordered_map<std::string, std::string> object_types_;
  std::size_t current_ = 0;
  std::size_t unit_ = 0;
  ProgramResult result_;
};

}  // namespace

ProgramResult check_program(const std::vector<ProgramUnit>& units, const domain::Domain& domain,
                            const ProgramOptions& options) {
  return Checker(units, domain, options).run();
}

const std::vector<RuleInfo>& program_rules() {
  static const std::vector<RuleInfo> rules = make_rules();
  return rules;
}

}  // namespace btcheck::codebt
