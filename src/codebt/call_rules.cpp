// Calls and their arguments: unknown names (CB013), calls to functions not defined before
// (CB014), argument counts and names (CB015), argument forms (CB016), a query or an action where
// it cannot stand (CB017), objects and their types (CB018). A call that follows them becomes its
// node: a Condition or Action leaf whose ports are the arguments, or a SubTree.
#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>

#include "btcheck/codebt/api_library.hpp"
#include "codebt/program_passes.hpp"

namespace btcheck::codebt::detail {

using tree::CategoryTag;

std::optional<tree::Node> CallRules::step(const Expr& call) {
  const Expr& callee = call.callee();
  if (call.name.empty() || callee.kind != Expr::Kind::name) {
    std::string help = "call an API of the library or a function defined before, by its name";
    if (callee.kind == Expr::Kind::attribute && context_.apis().find(callee.name))
      help = fmt::format("call the API as `{}(...)`", callee.name);
    context_.report(rules::unknown_function, callee.span,
                    fmt::format("`{}` is not a function of the library",
                                call.name.empty() ? "this call" : call.name),
                    help);
    return std::nullopt;
  }
  const std::string& name = call.name;
  if (const Api* api = context_.apis().find(name)) {
    if (api->kind == Api::Kind::query) {
      context_.report(
          rules::wrong_kind_of_call, call.span,
          fmt::format("`{}` is a query: it names an object and can only be an argument", name),
          fmt::format("pass it to an action or condition, e.g. `go_to({}(...))`", name));
      return std::nullopt;
    }
    return api_call(call, *api);
  }
  if (name == "print") {
    context_.report(rules::statement_not_allowed, call.span, "`print` is not allowed",
                    "a behaviour tree does not print; remove the call");
    return std::nullopt;
  }
  if (const std::size_t f = context_.function_index(name); f < context_.functions().size())
    return subtree_call(call, callee, f);
  report_unknown_call(call, callee);
  return std::nullopt;
}

// A call of function `f` of the program.
std::optional<tree::Node> CallRules::subtree_call(const Expr& call, const Expr& callee,
                                                  std::size_t f) {
  const std::string& name = call.name;
  const std::size_t current = context_.current_function();
  const std::string& caller = context_.function().name;
  if (f >= current) {
    if (f > current) context_.functions()[current].later_callees.insert(name);
    context_.report(rules::call_before_definition, callee.span,
                    f == current
                        ? fmt::format("`{}` calls itself: recursion is not allowed", name)
                        : fmt::format("`{}` is defined after `{}`; a function may call only "
                                      "functions defined before it",
                                      name, caller),
                    f == current ? "a tree cannot contain itself; call the lower-level subtasks"
                                 : fmt::format("define `{}` before `{}` (functions are written "
                                               "bottom-up)",
                                               name, caller));
    return std::nullopt;
  }
  if (!call.args.empty() || !call.keywords.empty())
    context_.report(rules::wrong_arguments, call.span,
                    fmt::format("`{}` is a subtask function and takes no arguments", name),
                    fmt::format("call it as `{}()`", name));
  context_.functions()[current].callees.insert(name);
  tree::Node node;
  node.tag = node.type = "SubTree";
  node.category = CategoryTag::subtree;
  node.subtree_id = name;
  node.where = context_.location(call.span.line, call.span.column);
  node.code_where = context_.code_location(call.span.line, call.span.column);
  return node;
}

namespace {

// A call as reports quote it: on one line (a call written over several keeps single spaces),
// at most 120 characters.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
    if (space && (out.empty() || out.back() == ' ' || out.back() == '(')) continue;
    if (c == ')' && !out.empty() && out.back() == ' ') out.pop_back();
    out.push_back(space ? ' ' : c);
  }
  constexpr std::size_t kLongest = 120;
  if (out.size() > kLongest) out = out.substr(0, kLongest - 3) + "...";
  return out;
}

// Python's builtins an LLM reaches for, and what Code-BT writes instead.
std::optional<std::string> builtin_help(const std::string& name) {
  if (name == "all")
    return std::string(
        "test each call with its own nested `if` (a Sequence): `if a(...):` then, inside, "
        "`if b(...):`, each with `else: return False`");
  if (name == "any")
    return std::string(
        "try each call in turn (a Fallback): `if a(...): return True` with `else:` holding "
        "`if b(...): ...`");
  static const std::set<std::string, std::less<>> kOthers = {
      "abs",   "bool", "dict",       "enumerate", "filter", "float",  "getattr", "hasattr",
      "input", "int",  "isinstance", "len",       "list",   "map",    "max",     "min",
      "next",  "open", "range",      "reversed",  "set",    "sorted", "str",     "sum",
      "tuple", "type", "zip",        "callable",  "iter",   "repr",   "round",   "vars"};
  if (kOthers.count(name))
    return std::string(
        "Code-BT code calls only the library's APIs and its own functions; "
        "write the steps as nested `if`s of API calls");
  return std::nullopt;
}

// The words of a name or a description, lower-case, with a plural or past-tense ending removed:
// `pick_up` and "Picks obj up" share `pick` and `up`.
std::set<std::string> words_of(std::string_view text) {
  std::set<std::string> out;
  std::string word;
  auto flush = [&] {
    if (word.size() > 4 && word.ends_with("ing"))
      word.resize(word.size() - 3);
    else if (word.size() > 3 && word.ends_with("ed"))
      word.resize(word.size() - 2);
    else if (word.size() > 3 && word.ends_with("s") && !word.ends_with("ss"))
      word.pop_back();
    static const std::set<std::string, std::less<>> kStop = {"a",  "an", "the", "is",  "of",
                                                             "to", "it", "its", "and", "or"};
    if (!word.empty() && !kStop.count(word)) out.insert(word);
    word.clear();
  };
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      if (std::isupper(u) && !word.empty() && std::islower(static_cast<unsigned char>(word.back())))
        flush();  // camelCase
      word.push_back(static_cast<char>(std::tolower(u)));
    } else {
      flush();
    }
  }
  flush();
  return out;
}

}  // namespace

// APIs whose name or description shares the most words with `name` (all of the best, if at
// most three): a suggestion by meaning where spelling finds none (`pick_up` -> `grasp`).
std::vector<std::string> CallRules::similar_by_meaning(const std::string& name) const {
  const std::set<std::string> wanted = words_of(name);
  std::vector<std::string> best;
  std::size_t best_score = 0;
  for (const Api& api : context_.apis().all()) {
    if (api.kind == Api::Kind::query) continue;
    std::set<std::string> words = words_of(api.name);
    if (api.description) words.merge(words_of(*api.description));
    std::size_t score = 0;
    for (const std::string& w : wanted)
      score += words.count(w);
    if (score == 0 || score < best_score) continue;
    if (score > best_score) best.clear();
    best_score = score;
    best.push_back(api.name);
  }
  if (best.size() > 3) best.clear();
  return best;
}

void CallRules::report_unknown_call(const Expr& call, const Expr& callee) {
  const std::string& name = call.name;
  if (const std::optional<std::string> help = builtin_help(name)) {
    context_.report(rules::unknown_function, callee.span,
                    fmt::format("`{}` is a Python builtin, not an API of the library", name),
                    *help);
    return;
  }
  std::vector<std::string> candidates = context_.apis().names();
  // Every unknown call weighs its name against the functions before it: the budget keeps a file
  // of thousands of functions and typos linear. Past it, only API names are suggested.
  const std::size_t current = context_.current_function();
  const std::size_t considered = std::min(current, suggestion_budget_);
  suggestion_budget_ -= considered;
  for (std::size_t f = current - considered; f < current; ++f)
    candidates.push_back(context_.functions()[f].name);
  const std::vector<std::string> close = closest_names(name, candidates);
  std::string suggestion = did_you_mean(name, candidates);
  std::string help =
      close.empty() ? "use only the APIs you were given" : fmt::format("call `{}`", close[0]);
  if (close.empty())
    if (const std::vector<std::string> meant = similar_by_meaning(name); !meant.empty()) {
      std::vector<std::string> quoted;
      for (const std::string& api : meant)
        quoted.push_back(fmt::format("`{}`", api));
      suggestion = fmt::format("; by its description, did you mean {}?", fmt::join(quoted, " or "));
      help = fmt::format("use the library's API for it: {}", fmt::join(quoted, " or "));
    }
  Diagnostic& finding = context_.report(
      rules::unknown_function, callee.span,
      fmt::format("`{}` is neither an API of the library nor a function defined before{}", name,
                  suggestion),
      help);
  if (close.size() == 1)
    context_.attach_fix(finding, fmt::format("call `{}`", close[0]), callee.span, close[0]);
}

std::optional<tree::Node> CallRules::api_call(const Expr& call, const Api& api) {
  context_.called_apis().insert(api.domain_name);
  if (context_.unit().under_check) report_unselected(call, api);
  tree::Node node;
  node.type = api.domain_name;
  node.tag = api.kind == Api::Kind::action ? "Action" : "Condition";
  node.category = api.kind == Api::Kind::action ? CategoryTag::action : CategoryTag::condition;
  node.where = context_.location(call.span.line, call.span.column);
  node.code_where = context_.code_location(call.span.line, call.span.column);
  node.code_text = one_line(context_.source_text(call.span));
  std::optional<std::vector<tree::Port>> ports = arguments(call, api);
  if (!ports) return std::nullopt;
  node.ports = std::move(*ports);
  return node;
}

// CB025: phase 2's code calls only what phase 1 selected.
void CallRules::report_unselected(const Expr& call, const Api& api) {
  const std::optional<ApiSelection>& selection = context_.options().selection;
  if (!selection) return;
  const std::vector<std::string> selected = selection->names();
  if (std::find(selected.begin(), selected.end(), api.domain_name) != selected.end()) return;
  std::vector<std::string> same_kind;
  for (const SelectedApi& other :
       api.kind == Api::Kind::action ? selection->actions : selection->conditions)
    same_kind.push_back(fmt::format("`{}`", python_identifier(other.name)));
  const std::string_view kind = api.kind == Api::Kind::action ? "action" : "condition";
  context_.report(
      rules::api_not_selected, call.callee().span,
      fmt::format("`{}` is not among the APIs selected for this subtask", api.name),
      same_kind.empty()
          ? fmt::format("the selection has no {}; select `{}` in phase 1, or do without it", kind,
                        api.name)
          : fmt::format("use the selected {}s ({}), or select `{}` in phase 1", kind,
                        fmt::join(same_kind, ", "), api.name));
}

void report_unused_selection(ProgramContext& context) {
  const std::optional<ApiSelection>& selection = context.options().selection;
  if (!selection || !context.options().report_unused_selection) return;
  for (const auto* list : {&selection->conditions, &selection->actions})
    for (const SelectedApi& api : *list)
      if (!context.called_apis().count(api.name))
        context.report_at(
            rules::selected_api_unused, api.where,
            fmt::format("`{}` was selected for this subtask but the code never calls it",
                        python_identifier(api.name)),
            "call it where the subtask needs it, or drop it from the selection");
}

CallRules::Binding::Binding(const Api& api) : params(*api.params), bound(params.size(), nullptr) {
  for (const auto& p : params)
    param_names.push_back(python_identifier(p.name));
  signature = fmt::format("{}({})", api.name, fmt::join(param_names, ", "));
}

// Binds a call's arguments to the API's parameters; the values are object names.
std::optional<std::vector<tree::Port>> CallRules::arguments(const Expr& call, const Api& api) {
  Binding binding(api);
  bind_positional(call, api, binding);
  bind_keywords(call, api, binding);
  for (std::size_t i = 0; i < binding.params.size() && binding.ok; ++i) {
    if (binding.bound[i] != nullptr) continue;
    context_.report(
        rules::wrong_arguments, call.span,
        fmt::format("`{}` is missing its argument `{}`", api.name, binding.params[i].name),
        fmt::format("call it as `{}`", binding.signature));
    binding.ok = false;
  }
  if (!binding.ok) return std::nullopt;
  return ports_of(api, binding);
}

void CallRules::bind_positional(const Expr& call, const Api& api, Binding& binding) {
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    const Expr& arg = call.args[i];
    if (arg.kind == Expr::Kind::starred) {
      context_.report(rules::argument_not_literal, arg.span, "`*` arguments are not allowed",
                      fmt::format("write each argument as a string: `{}`", binding.signature));
      binding.ok = false;
    } else if (i >= binding.params.size()) {
      const std::size_t count = binding.params.size();
      context_.report(rules::wrong_arguments, arg.span,
                      fmt::format("`{}` takes {} argument{}, {} given", api.name, count,
                                  count == 1 ? "" : "s", call.args.size()),
                      fmt::format("call it as `{}`", binding.signature));
      binding.ok = false;
      return;
    } else {
      binding.bound[i] = &arg;
    }
  }
}

void CallRules::bind_keywords(const Expr& call, const Api& api, Binding& binding) {
  const std::vector<std::string>& names = binding.param_names;
  for (const Expr& keyword : call.keywords) {
    if (keyword.name.empty()) {
      context_.report(rules::argument_not_literal, keyword.span, "`**` arguments are not allowed",
                      fmt::format("write each argument as a string: `{}`", binding.signature));
      binding.ok = false;
      continue;
    }
    const auto at = std::find(names.begin(), names.end(), keyword.name);
    if (at == names.end()) {
      context_.report(rules::wrong_arguments, keyword.span,
                      fmt::format("`{}` has no parameter `{}`{}", api.name, keyword.name,
                                  did_you_mean(keyword.name, names)),
                      fmt::format("its parameters: `{}`", binding.signature));
      binding.ok = false;
      continue;
    }
    const Expr*& slot = binding.bound[static_cast<std::size_t>(at - names.begin())];
    if (slot != nullptr) {
      context_.report(rules::wrong_arguments, keyword.span,
                      fmt::format("parameter `{}` of `{}` is given twice", keyword.name, api.name),
                      fmt::format("give each parameter one argument: `{}`", binding.signature));
      binding.ok = false;
      continue;
    }
    slot = &keyword.operands.at(0);
  }
}

// Every parameter is bound: each argument's object, checked, is the port of its parameter.
std::optional<std::vector<tree::Port>> CallRules::ports_of(const Api& api, const Binding& binding) {
  bool ok = true;
  std::vector<tree::Port> ports;
  for (std::size_t i = 0; i < binding.params.size(); ++i) {
    const Expr& arg = *binding.bound[i];
    std::optional<std::string> object = argument_value(arg, api, binding.params[i]);
    if (!object) {
      ok = false;
      continue;
    }
    ports.push_back(
        {binding.params[i].name, *object, context_.location(arg.span.line, arg.span.column)});
  }
  if (!ok) return std::nullopt;
  return ports;
}

std::optional<std::string> CallRules::argument_value(const Expr& arg, const Api& api,
                                                     const domain::Parameter& param) {
  if (arg.kind == Expr::Kind::constant && arg.constant == Expr::Constant::string)
    return checked_object(arg.string_value, arg.span, api.name, param);
  if (arg.kind == Expr::Kind::call) {
    const Api* inner = arg.name.empty() ? nullptr : context_.apis().find(arg.name);
    if (inner != nullptr && inner->kind == Api::Kind::query)
      return query_value(arg, *inner, api, param);
    if (inner != nullptr) {
      context_.report(
          rules::wrong_kind_of_call, arg.span,
          fmt::format("`{}` is {} {}; an argument must name an object", arg.name,
                      inner->kind == Api::Kind::action ? "an" : "a", kind_name(inner->kind)),
          "test it in its own `if` before this call, and pass the object as a string");
      return std::nullopt;
    }
    context_.report(rules::argument_not_literal, arg.span,
                    fmt::format("`{}` is not a query of the library; an argument is a string or a "
                                "query call",
                                arg.name.empty() ? "this call" : arg.name),
                    "pass the object's name as a string");
    return std::nullopt;
  }
  if (arg.kind == Expr::Kind::name) {
    Diagnostic& finding = context_.report(
        rules::argument_not_literal, arg.span,
        fmt::format("the name `{}` is not a literal; Code-BT code has no variables", arg.name),
        fmt::format("write the object as a string: `\"{}\"`", arg.name));
    context_.attach_fix(finding, fmt::format("quote `{}`", arg.name), arg.span,
                        fmt::format("\"{}\"", arg.name));
    return std::nullopt;
  }
  const std::string what = arg.kind == Expr::Kind::constant
                               ? fmt::format("the literal `{}`", arg.literal_text)
                               : fmt::format("a `{}` expression", arg.python_kind);
  context_.report(
      rules::argument_not_literal, arg.span,
      fmt::format("{} cannot be an argument of `{}`: parameter `{}` takes an object name", what,
                  api.name, param.name),
      "pass the object's name as a string, e.g. `\"table\"`, or a query call");
  return std::nullopt;
}

std::optional<std::string> CallRules::query_value(const Expr& call, const Api& query,
                                                  const Api& outer,
                                                  const domain::Parameter& param) {
  const std::vector<domain::Parameter>& params = *query.params;
  if (!call.keywords.empty() || call.args.size() != params.size()) {
    context_.report(
        rules::wrong_arguments, call.span,
        fmt::format("query `{}` takes {} argument{}, {} given", query.name, params.size(),
                    params.size() == 1 ? "" : "s", call.args.size() + call.keywords.size()),
        fmt::format("call it as `{}(\"...\")`", query.name));
    return std::nullopt;
  }
  std::vector<std::string> values;
  for (const Expr& arg : call.args) {
    if (arg.kind != Expr::Kind::constant || arg.constant != Expr::Constant::string) {
      context_.report(rules::argument_not_literal, arg.span,
                      fmt::format("an argument of query `{}` must be a string", query.name),
                      fmt::format("e.g. `{}(\"fridge\")`", query.name));
      return std::nullopt;
    }
    values.push_back(arg.string_value);
  }
  if (values.empty()) {
    context_.report(rules::argument_not_literal, call.span,
                    fmt::format("query `{}` names no object", query.name),
                    "a query takes the name of what it looks for");
    return std::nullopt;
  }
  const auto answer = query.query->answers.find(values[0]);
  const std::string object = answer != query.query->answers.end() ? answer->second : values[0];
  const std::string& returns = query.query->returns;
  if (!context_.domain().is_subtype(returns, param.type) &&
      !context_.domain().is_subtype(param.type, returns)) {
    context_.report(rules::wrong_object, call.span,
                    fmt::format("`{}` gives a `{}`, but parameter `{}` of `{}` takes a `{}`",
                                query.name, returns, param.name, outer.name, param.type),
                    "pass an object of the parameter's type");
    return std::nullopt;
  }
  return checked_object(object, call.span, outer.name, param);
}

namespace {

// "a `place`", "an `object`".
std::string a_type(const std::string& type) {
  const bool vowel =
      !type.empty() && std::string_view("aeiouAEIOU").find(type[0]) != std::string_view::npos;
  return fmt::format("{} `{}`", vowel ? "an" : "a", type);
}

}  // namespace

// The objects a parameter of `type` accepts, for the help: the domain's constants and the
// task's objects, in declaration order, at most twelve.
std::string CallRules::objects_of_type(const std::string& type) const {
  std::vector<std::string> names;
  auto add = [&](const std::string& name, const std::string& of) {
    if (context_.domain().is_subtype(of, type)) names.push_back(fmt::format("`{}`", name));
  };
  for (const auto& c : context_.domain().constants)
    add(c.name, c.type);
  for (const auto& o : context_.options().task->objects)
    add(o.name, o.type);
  constexpr std::size_t kListed = 12;
  if (names.size() <= kListed) return fmt::format("{}", fmt::join(names, ", "));
  return fmt::format("{}, and {} more", fmt::join(names.begin(), names.begin() + kListed, ", "),
                     names.size() - kListed);
}

// CB018 for a name that is no object: once per unit and name, with the valid objects; the
// finding lists the other lines that use the name.
void CallRules::report_unknown_object(const std::string& object, const Span& span,
                                      const std::string& api, const domain::Parameter& param) {
  const auto key = std::pair{context_.unit_index(), object};
  if (const auto seen = unknown_objects_.find(key); seen != unknown_objects_.end()) {
    UnknownObject& first = seen->second;
    first.other_lines.push_back(span.line);
    context_.finding(first.finding).message =
        fmt::format("{} (also on line{} {})", first.message,
                    first.other_lines.size() == 1 ? "" : "s", fmt::join(first.other_lines, ", "));
    return;
  }
  std::vector<std::string> names;
  for (const auto& c : context_.domain().constants)
    names.push_back(c.name);
  for (const auto& o : context_.options().task->objects)
    names.push_back(o.name);
  const std::string valid = objects_of_type(param.type);
  std::string message =
      fmt::format("`{}` is not an object of the task{}", object, did_you_mean(object, names));
  context_.report(rules::wrong_object, span, message,
                  valid.empty()
                      ? fmt::format("parameter `{}` of `{}` takes {}, and the task has none",
                                    param.name, api, a_type(param.type))
                      : fmt::format("parameter `{}` of `{}` takes {}: one of {}", param.name, api,
                                    a_type(param.type), valid));
  unknown_objects_.emplace(key,
                           UnknownObject{context_.findings().size() - 1, std::move(message), {}});
}

std::optional<std::string> CallRules::checked_object(const std::string& object, const Span& span,
                                                     const std::string& api,
                                                     const domain::Parameter& param) {
  const domain::Task* task = context_.options().task;
  const std::string* known = context_.object_type(object);
  const std::string type = known == nullptr ? std::string() : *known;
  if (type.empty()) {
    if (task == nullptr) return object;  // objects are known only with a task
    report_unknown_object(object, span, api, param);
    return std::nullopt;
  }
  if (!context_.domain().is_subtype(type, param.type)) {
    context_.report(rules::wrong_object, span,
                    fmt::format("parameter `{}` of `{}` takes {}, but `{}` is {}", param.name, api,
                                a_type(param.type), object, a_type(type)),
                    "pass an object of the parameter's type");
    return std::nullopt;
  }
  return object;
}

}  // namespace btcheck::codebt::detail
