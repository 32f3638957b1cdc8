// The top level of a program: functions and their signatures (CB019), names (CB020), code
// outside functions (CB021), a unit without functions (CB023), functions never called (CB024).
#include <fmt/format.h>

#include "codebt/program_passes.hpp"

namespace btcheck::codebt::detail {
namespace {

void check_signature(ProgramContext& context, const Stmt& def) {
  if (def.is_async)
    context.report(rules::bad_signature, def.span,
                   fmt::format("`{}` is an async function", def.name),
                   "write `def`, not `async def`: a subtree runs when it is ticked");
  if (def.decorator_count > 0)
    context.report(rules::bad_signature, def.span, fmt::format("`{}` has decorators", def.name),
                   "remove the decorators");
  if (!def.params.empty())
    context.report(rules::bad_signature, def.name_span,
                   fmt::format("`{}` takes parameters ({}); Code-BT functions take none", def.name,
                               fmt::join(def.params, ", ")),
                   "a subtree has no arguments: write the objects into its calls as strings");
}

// False (with a finding) when the function's name is taken by an API or an earlier function.
bool name_is_free(ProgramContext& context, const Stmt& def) {
  if (const Api* api = context.apis().find(def.name)) {
    context.report(rules::name_clash, def.name_span,
                   fmt::format("function `{}` has the name of the {} API `{}`", def.name,
                               kind_name(api->kind), def.name),
                   "rename the function: calls to this name mean the API");
    return false;
  }
  const std::size_t earlier = context.function_index(def.name);
  if (earlier == context.functions().size()) return true;
  const FunctionEntry& first = context.functions()[earlier];
  const SourceLocation where = first.def->name_span.line > 0
                                   ? context.location_in(first.unit, first.def->name_span)
                                   : SourceLocation{};
  context.report(
      rules::name_clash, def.name_span,
      fmt::format("function `{}` is defined twice (first at {})", def.name, to_string(where)),
      "give each subtask function its own name");
  return false;
}

// A top-level statement that is not a function definition.
void check_top_level(ProgramContext& context, const Stmt& stmt, bool first) {
  if (first && is_docstring(stmt)) return;                // a module docstring
  if (report_forbidden_statement(context, stmt)) return;  // imports, classes, assignments ...
  context.report(rules::code_outside_function, stmt.span,
                 fmt::format("{} outside a function", describe_statement(stmt)),
                 "put all code inside subtask functions; the last function is the main tree "
                 "(no `if __name__ == \"__main__\":` and no call at the top level)");
}

void collect_unit_functions(ProgramContext& context, std::size_t u) {
  context.enter_unit(u);
  bool any_function = false;
  const std::vector<Stmt>& body = context.units()[u].module->body;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Stmt& stmt = body[i];
    if (stmt.kind != Stmt::Kind::function_def) {
      check_top_level(context, stmt, i == 0);
      continue;
    }
    any_function = true;
    check_signature(context, stmt);
    if (name_is_free(context, stmt)) {
      FunctionEntry entry;
      entry.name = stmt.name;
      entry.unit = u;
      entry.def = &stmt;
      context.add_function(std::move(entry));
    }
  }
  if (!any_function && context.units()[u].under_check)
    context.report(rules::no_function, {1, 1, 0, 0}, "the code defines no function",
                   "write the subtask as `def name():` with a docstring and one if-else structure");
}

}  // namespace

void collect_functions(ProgramContext& context) {
  for (std::size_t u = 0; u < context.units().size(); ++u)
    collect_unit_functions(context, u);
}

std::string main_function(const ProgramContext& context) {
  const std::vector<FunctionEntry>& functions = context.functions();
  const std::string& wanted = context.options().main_function;
  if (wanted.empty()) return functions.empty() ? std::string() : functions.back().name;
  for (const auto& f : functions)
    if (f.name == wanted) return f.name;
  std::vector<std::string> names;
  for (const auto& f : functions)
    names.push_back(f.name);
  throw InputError({"--main", 0, 0}, fmt::format("no function `{}` in the program{}", wanted,
                                                 did_you_mean(wanted, names)));
}

void report_unused_functions(ProgramContext& context, const std::string& main) {
  const std::vector<FunctionEntry>& functions = context.functions();
  std::set<std::string> used{main};
  for (std::size_t f = functions.size(); f-- > 0;)
    if (used.count(functions[f].name) != 0)
      used.insert(functions[f].callees.begin(), functions[f].callees.end());
  for (const auto& f : functions) {
    if (used.count(f.name) != 0 || !context.units()[f.unit].under_check) continue;
    context.enter_unit(f.unit);
    // Written top-down: this is the real main function, calling subtasks defined below it.
    const bool top_down = f.later_callees.count(main) != 0;
    context.report(
        rules::unused_function, f.def->name_span,
        fmt::format("function `{}` is never called (the main tree is `{}`)", f.name, main),
        top_down ? fmt::format("`{}` calls functions defined after it: the code is written "
                               "top-down. Code-BT writes bottom-up: move `{}` after the "
                               "functions it calls, to the end, where it is the main tree",
                               f.name, f.name)
                 : fmt::format("call it from `{}` where the subtask belongs, or remove it", main));
  }
}

}  // namespace btcheck::codebt::detail
