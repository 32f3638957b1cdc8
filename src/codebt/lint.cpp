#include "btcheck/codebt/lint.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/codebt/response.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "codebt/code_rules.hpp"

namespace btcheck::codebt {
namespace {

bool is_raw_python(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".py" || ext == ".PY";
}

// One round, read and parsed: its module, and how code positions map into its file.
struct ParsedRound {
  std::string code;
  std::optional<ExtractedCode> response;  // for LLM responses
  std::optional<Module> module;
};

// The selection the code under check is held to: the one given, else the answer's own.
const ApiSelection* selection_in_effect(const std::vector<ParsedRound>& parsed,
                                        const CodeLintOptions& options) {
  if (options.selection) return &options.selection->selection;
  const ParsedRound& last = parsed.back();
  if (last.response && last.response->selection && !last.code.empty())
    return &*last.response->selection;
  return nullptr;
}

// CB109: the answer's `function` must be a function its code defines.
void report_function_key(const ExtractedCode& response, const ProgramResult& program,
                         std::vector<Diagnostic>& findings) {
  if (response.function.empty()) return;
  const std::vector<std::string>& defined = program.checked_functions;
  if (std::find(defined.begin(), defined.end(), response.function) != defined.end()) return;
  findings.push_back(rules::function_not_defined.finding(
      response.function_where,
      fmt::format("`function` is `{}`, but the code defines no such function{}", response.function,
                  did_you_mean(response.function, defined)),
      defined.empty() ? "name the function the code defines"
                      : fmt::format("set `function` to the subtask's function (the code defines "
                                    "{})",
                                    fmt::format("`{}`", fmt::join(defined, "`, `")))));
}

}  // namespace

SelectionAnswer read_selection_answer(const std::string& path, const domain::Domain& domain) {
  return selection_answer_of(read_code_file(path), domain);
}

SelectionAnswer selection_answer_of(CodeFile file, const domain::Domain& domain) {
  const std::string& path = file.path;
  ExtractedCode answer = extract_code(file.text, file.path, &domain);
  for (const Diagnostic& finding : answer.findings)
    if (finding.severity == Severity::error)
      throw InputError(
          finding.begin,
          fmt::format("the API selection `{}` cannot be used: {}", path, finding.message),
          "give phase 1's answer, {\"conditions\": [...], \"actions\": [...]}, "
          "after fixing it");
  if (!answer.selection)
    throw InputError({path, 1, 1}, fmt::format("`{}` holds no API selection", path),
                     "give phase 1's answer, {\"conditions\": [...], \"actions\": [...]}");
  return {std::move(file), std::move(*answer.selection)};
}

Diagnostic subtask_not_defined(const std::string& file, const std::string& name,
                               const std::vector<std::string>& defined) {
  return rules::function_not_defined.finding(
      {file, 1, 1},
      fmt::format("this round asks for the function `{}`, but the code defines no such "
                  "function{}",
                  name, did_you_mean(name, defined)),
      fmt::format("write `def {}():` with its docstring", name));
}

CodeFile read_code_file(const std::string& path, std::size_t max_bytes) {
  InputFileOptions options;
  options.what = "a code file";
  options.max_bytes = max_bytes;
  return {path, read_input_file(path, options)};
}

CodeLintResult lint_code(const std::vector<CodeFile>& rounds, const domain::Domain& domain,
                         const CodeLintOptions& options) {
  CodeLintResult result;
  if (options.selection)
    result.sources.emplace_back(options.selection->file.path, options.selection->file.text);
  std::vector<ParsedRound> parsed(rounds.size());
  bool usable = true;
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const CodeFile& file = rounds[i];
    const bool under_check = i + 1 == rounds.size();
    result.sources.emplace_back(file.path, file.text);
    ParsedRound& round = parsed[i];
    std::vector<Diagnostic> round_findings;
    if (is_raw_python(file.path)) {
      round.code = file.text;
    } else {
      round.response = extract_code(file.text, file.path, &domain);
      round.code = round.response->code;
      round_findings = round.response->findings;
    }
    // The decoded code of an answer, for reports that quote the code rather than the JSON.
    if (round.response && round.response->is_json && !round.code.empty())
      result.sources.emplace_back(code_source_name(file.path), round.code);
    const bool extracted = !round.code.empty() || is_raw_python(file.path);
    if (extracted) {
      // A .py file is a source file (its BOM and coding cookie apply); a response's code is a
      // JSON string or a fenced block of the response's UTF-8 text: already text.
      ParseResult parse =
          parse_python(round.code, file.path, options.limits,
                       round.response ? CodeOrigin::unicode_text : CodeOrigin::source_file);
      if (!round.response) {
        // The text as Python read it (decoded, without BOM, "\n" line breaks) is what the
        // findings' positions, quotes and fixes refer to.
        round.code = parse.text;
        result.sources.back().second = std::move(parse.text);
      }
      if (parse.syntax_error) {
        Diagnostic error = *parse.syntax_error;
        if (round.response && round.response->is_json)
          error.in_code = CodePosition{code_source_name(file.path),
                                       error.begin.line,
                                       error.begin.column,
                                       error.end.line,
                                       error.end.column,
                                       ""};
        if (round.response) {
          error.begin = round.response->map_to_file(error.begin.line, error.begin.column);
          if (error.end.known())
            error.end = round.response->map_to_file(error.end.line, error.end.column);
        }
        round_findings.push_back(std::move(error));
      } else {
        round.module = std::move(parse.module);
      }
    }
    if (!under_check) {
      for (const Diagnostic& finding : round_findings)
        if (finding.severity == Severity::error)
          throw InputError(
              finding.begin,
              fmt::format("earlier round `{}` cannot be used: {}", file.path, finding.message),
              "context files are rounds accepted before; fix or drop this one");
      if (!round.module)
        throw InputError({file.path, 1, 1},
                         fmt::format("earlier round `{}` holds no code", file.path));
    }
    if (under_check && round.response && round.response->selection && round.code.empty())
      result.selection_answer = round.response->selection;
    if (!round.module) usable = false;
    result.findings.insert(result.findings.end(), round_findings.begin(), round_findings.end());
  }
  if (!usable) return result;  // the code under check could not be read or parsed

  std::vector<ProgramUnit> units;
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    ProgramUnit unit;
    unit.file = rounds[i].path;
    unit.module = &*parsed[i].module;
    unit.code = &parsed[i].code;
    unit.under_check = i + 1 == rounds.size();
    if (parsed[i].response) {
      const ExtractedCode* response = &*parsed[i].response;
      unit.locate = [response](int line, int column) {
        return response->map_to_file(line, column);
      };
      if (response->is_json) unit.code_source = code_source_name(unit.file);
    }
    units.push_back(std::move(unit));
  }
  ProgramOptions program_options = options.program;
  if (const ApiSelection* selection = selection_in_effect(parsed, options))
    program_options.selection = *selection;
  ProgramResult program = check_program(units, domain, program_options);
  result.findings.insert(result.findings.end(), program.findings.begin(), program.findings.end());
  if (parsed.back().response)
    report_function_key(*parsed.back().response, program, result.findings);
  result.function_names = std::move(program.function_names);
  const bool format_error =
      std::any_of(result.findings.begin(), result.findings.end(),
                  [](const Diagnostic& d) { return d.severity == Severity::error; });
  if (!format_error) result.tree = std::move(program.tree);
  return result;
}

Session load_session(const std::string& path) {
  InputFileOptions options;
  options.what = "a session file";
  options.max_bytes = std::size_t{1} << 20;
  const CodeFile file{path, read_input_file(path, options)};
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(file.text, nullptr, true, false);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(location_of_offset(file.text, e.byte > 0 ? e.byte - 1 : 0, path),
                     "the session file is not valid JSON",
                     "write {\"rounds\": [\"round1.py\", ...]}");
  }
  if (!json.is_object() || !json.contains("rounds") || !json["rounds"].is_array())
    throw InputError({path, 1, 1}, "a session file is an object with a \"rounds\" array",
                     "write {\"rounds\": [\"round1.py\", ...]}");
  Session session;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  for (const auto& round : json["rounds"]) {
    if (!round.is_string())
      throw InputError({path, 1, 1}, "each entry of \"rounds\" is a file path (a string)");
    session.rounds.push_back((base / round.get<std::string>()).lexically_normal().string());
  }
  for (const auto& [key, value] : json.items()) {
    if (key == "rounds") continue;
    if (key == "domain" && value.is_string()) {
      session.domain = (base / value.get<std::string>()).lexically_normal().string();
      continue;
    }
    throw InputError({path, 1, 1},
                     fmt::format("unknown key `{}` in the session file{}", key,
                                 did_you_mean(key, {"rounds", "domain"})),
                     "a session file has \"rounds\" and optionally \"domain\"");
  }
  return session;
}

}  // namespace btcheck::codebt
