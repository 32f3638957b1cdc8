// Renders a domain's API library as Python stubs or markdown (docs/codebt-api.md describes
// both). Output depends only on the domain, the task and the options: declaration order,
// no hash-map iteration.
#include "btcheck/codebt/api_library.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace btcheck::codebt {

std::string_view to_string(ApiKind kind) {
  switch (kind) {
    case ApiKind::condition:
      return "condition check";
    case ApiKind::action:
      return "action execution";
    case ApiKind::query:
      return "query";
  }
  return "api";
}

std::vector<ApiFunction> api_functions(const domain::Domain& domain) {
  std::vector<ApiFunction> out;
  for (const auto& c : domain.conditions)
    out.push_back({ApiKind::condition, c.name, c.description, c.params, {}, c.where});
  if (domain.predicates_are_conditions) {
    for (const auto& p : domain.predicates)
      out.push_back({ApiKind::condition, p.name, p.description, p.params, {}, p.where});
  }
  for (const auto& a : domain.actions)
    out.push_back({ApiKind::action, a.name, a.description, a.params, {}, a.where});
  for (const auto& q : domain.queries)
    out.push_back({ApiKind::query, q.name, q.description, q.params, q.returns, q.where});
  return out;
}

std::string python_identifier(std::string_view name) {
  static constexpr std::array<std::string_view, 35> kKeywords = {
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};
  std::string out;
  out.reserve(name.size() + 1);
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    const bool word = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') ||
                      c == '_' || u >= 0x80;  // Python allows Unicode
    out += word ? c : '_';
  }
  if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out.insert(out.begin(), '_');
  if (std::find(kKeywords.begin(), kKeywords.end(), out) != kKeywords.end()) out += '_';
  return out;
}

namespace {

// The functions the options select, in library order.
std::vector<ApiFunction> selected(const domain::Domain& domain, const ApiRenderOptions& options) {
  std::vector<ApiFunction> all = api_functions(domain);
  if (options.only.empty()) return all;
  std::vector<std::string> names;
  for (const auto& f : all)
    names.push_back(f.name);
  std::set<std::string> wanted;
  for (const auto& name : options.only) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError(options.only_where, "`" + name + "` is not an API of domain `" +
                                               domain.name + "`" + did_you_mean(name, names));
    }
    wanted.insert(name);
  }
  std::vector<ApiFunction> out;
  for (auto& f : all)
    if (wanted.count(f.name) != 0) out.push_back(std::move(f));
  return out;
}

// The objects of `type` (subtypes included) the task and the domain's constants declare.
std::vector<std::string> objects_of(const domain::Domain& domain, const domain::Task* task,
                                    const std::string& type) {
  std::vector<std::string> out;
  if (task == nullptr) return out;
  for (const auto& c : domain.constants)
    if (domain.is_subtype(c.type, type)) out.push_back(c.name);
  for (const auto& o : task->objects)
    if (domain.is_subtype(o.type, type)) out.push_back(o.name);
  return out;
}

std::string joined(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

// What a parameter accepts, in words: "an object of type `item` (cup, mug)".
std::string accepts(const domain::Domain& domain, const domain::Task* task,
                    const domain::Parameter& param, ApiKind kind) {
  if (kind == ApiKind::query) return "a string";
  std::string out = "the name of an object of type `" + param.type + "`";
  const std::vector<std::string> objects = objects_of(domain, task, param.type);
  if (task != nullptr)
    out += objects.empty() ? " (the task has none)" : ": " + joined(objects, ", ");
  return out;
}

std::string query_result(const domain::Domain& domain, const domain::Task* task,
                         const ApiFunction& f) {
  std::string out = "The name of an object of type `" + f.returns + "`";
  const std::vector<std::string> objects = objects_of(domain, task, f.returns);
  if (task != nullptr)
    out += objects.empty() ? " (the task has none)" : ": " + joined(objects, ", ");
  return out + ".";
}

// Text inside a triple-quoted docstring: backslashes, and quotes in runs of three or more
// (which could end it), are escaped; continuation lines are indented like the docstring.
std::string docstring_text(std::string_view text, std::string_view indent) {
  std::string out;
  bool escape_quotes = false;  // whether the run of `"` being copied is three long or more
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' && (i == 0 || text[i - 1] != '"')) {
      const std::size_t end = text.find_first_not_of('"', i);
      escape_quotes = (end == std::string_view::npos ? text.size() : end) - i >= 3;
    }
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '"') {
      out += escape_quotes ? "\\\"" : "\"";
    } else if (c == '\r') {
      continue;
    } else if (c == '\n') {
      out += '\n';
      if (i + 1 < text.size() && text[i + 1] != '\n') out += indent;
    } else {
      out += c;
    }
  }
  return out;
}

std::string sentence(std::string_view kind) {
  std::string out(kind);
  out[0] = static_cast<char>(out[0] - 'a' + 'A');
  return out;
}

void python_stub(std::string& out, const domain::Domain& domain, const domain::Task* task,
                 const ApiFunction& f) {
  const std::string kIndent = "    ";
  out += "def " + python_identifier(f.name) + "(";
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    if (i > 0) out += ", ";
    out += python_identifier(f.params[i].name) + ": str";
  }
  out += f.kind == ApiKind::query ? ") -> str:\n" : ") -> bool:\n";
  out += kIndent + "\"\"\"" + sentence(to_string(f.kind)) + ".";
  if (!f.description.empty()) out += " " + docstring_text(f.description, kIndent);
  out += "\n";
  if (!f.params.empty()) {
    out += "\n" + kIndent + "Args:\n";
    for (const auto& p : f.params) {
      out += kIndent + kIndent + python_identifier(p.name) + ": " +
             docstring_text(accepts(domain, task, p, f.kind), kIndent) + ".\n";
    }
  }
  out += "\n" + kIndent + "Returns:\n" + kIndent + kIndent;
  switch (f.kind) {
    case ApiKind::condition:
      out += "True if the condition holds, False otherwise.\n";
      break;
    case ApiKind::action:
      out += "True if the action succeeded, False if it failed.\n";
      break;
    case ApiKind::query:
      out += docstring_text(query_result(domain, task, f), kIndent) +
             " Call it only as an argument of a condition or action.\n";
      break;
  }
  out += kIndent + "\"\"\"\n" + kIndent + "...\n";
}

// A markdown table cell: `|` would end the cell and a line break the row.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += "<br>";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

std::string signature(const ApiFunction& f) {
  std::string out = python_identifier(f.name) + "(";
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    if (i > 0) out += ", ";
    out += python_identifier(f.params[i].name);
  }
  return out + ")";
}

}  // namespace

std::string render_api_python(const domain::Domain& domain, const ApiRenderOptions& options) {
  std::string out = "# API library of domain `" + domain.name + "`";
  if (options.task != nullptr) out += ", task `" + options.task->name + "`";
  out += ".\n";
  for (const ApiFunction& f : selected(domain, options)) {
    out += "\n\n";
    python_stub(out, domain, options.task, f);
  }
  return out;
}

std::string render_api_markdown(const domain::Domain& domain, const ApiRenderOptions& options) {
  std::string out = "# API library of domain `" + cell(domain.name) + "`";
  if (options.task != nullptr) out += ", task `" + cell(options.task->name) + "`";
  out += "\n";
  const std::vector<ApiFunction> functions = selected(domain, options);
  constexpr std::array<std::pair<ApiKind, std::string_view>, 3> kSections = {{
      {ApiKind::condition, "Condition checks"},
      {ApiKind::action, "Action executions"},
      {ApiKind::query, "Queries"},
  }};
  for (const auto& section : kSections) {
    // Named copies, not a structured binding: clang 14 cannot capture a binding in a lambda.
    const ApiKind kind = section.first;
    const std::string_view title = section.second;
    if (std::none_of(functions.begin(), functions.end(),
                     [&](const ApiFunction& f) { return f.kind == kind; }))
      continue;
    out += "\n## " + std::string(title) + "\n\n";
    out += kind == ApiKind::query
               ? "| Query | Parameters | Returns | Description |\n|---|---|---|---|\n"
               : "| Function | Parameters | Description |\n|---|---|---|\n";
    for (const ApiFunction& f : functions) {
      if (f.kind != kind) continue;
      std::vector<std::string> params;
      for (const auto& p : f.params)
        params.push_back("`" + python_identifier(p.name) +
                         "`: " + accepts(domain, options.task, p, kind));
      out += "| `" + cell(signature(f)) + "` | " +
             cell(params.empty() ? "none" : joined(params, "; ")) + " | ";
      if (kind == ApiKind::query) out += cell(query_result(domain, options.task, f)) + " | ";
      out += cell(f.description) + " |\n";
    }
  }
  return out;
}

}  // namespace btcheck::codebt
