#include "btcheck/report/diagnostics_report.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "report/source_lines.hpp"

namespace btcheck::report {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kSarifSchema = "https://json.schemastore.org/sarif-2.1.0.json";

std::string dumped(const Json& j) {
  // Replace invalid UTF-8 instead of throwing: messages may quote user bytes.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

bool is_continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

int characters_in(std::string_view s) {
  int n = 0;
  for (char c : s)
    if (!is_continuation(c)) ++n;
  return n;
}

// The line under `source_line` that marks the span: tabs before the span are copied so the
// caret lines up whatever the tab width, every other character becomes a space.
std::string caret_line(std::string_view source_line, int begin_column, int end_line_offset,
                       int end_column) {
  std::string out;
  int column = 1;
  for (std::size_t i = 0; i < source_line.size() && column < begin_column; ++i) {
    if (is_continuation(source_line[i])) continue;
    out += source_line[i] == '\t' ? '\t' : ' ';
    ++column;
  }
  for (; column < begin_column; ++column)
    out += ' ';
  int width = 1;
  if (end_line_offset == 0 && end_column > begin_column)
    width = end_column - begin_column;
  else if (end_line_offset > 0)  // to the end of the first line
    width = std::max(1, characters_in(source_line) + 1 - begin_column);
  out += '^';
  out.append(static_cast<std::size_t>(width - 1), '~');
  return out;
}

std::string caret_line(std::string_view source_line, const Diagnostic& d) {
  if (!d.end.known()) return caret_line(source_line, d.begin.column, -1, 0);
  return caret_line(source_line, d.begin.column, d.end.line - d.begin.line, d.end.column);
}

// The code line a finding in an answer's code points at, with its caret, or nothing when the
// code is not among the sources.
std::string quoted_code(const CodePosition& at, detail::SourceLines<SourceMap>& lines) {
  const auto line = lines.line(at.source, at.line);
  if (!line) return {};
  std::string out = fmt::format("  --> line {}, column {} of the code", at.line, at.column);
  if (!at.function.empty()) out += fmt::format(", in `{}`", at.function);
  out += "\n" + std::string(*line) + "\n";
  const int end_offset = at.end_line > 0 ? at.end_line - at.line : -1;
  if (at.column > 0) out += caret_line(*line, at.column, end_offset, at.end_column) + "\n";
  return out;
}

std::string plural(std::size_t n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

// A part of the position that is not known is null, not 0, as SARIF leaves it out: a reader
// that takes 0 for a column would point at the line's start.
Json position_json(const SourceLocation& where) {
  Json j;
  j["row"] = where.line > 0 ? Json(where.line) : Json(nullptr);
  j["column"] = where.column > 0 ? Json(where.column) : Json(nullptr);
  return j;
}

const SourceLocation& end_or_begin(const SourceLocation& begin, const SourceLocation& end) {
  return end.known() ? end : begin;
}

// Where a finding's span ends (exclusive), the same in JSON and SARIF: its end, or without one
// the end of the single character at its begin (one column; unknown columns stay unknown).
SourceLocation span_end(const Diagnostic& d) {
  if (d.end.known()) return d.end;
  SourceLocation end = d.begin;
  if (end.column > 0) ++end.column;
  return end;
}

// SARIF's levels are btcheck's severity names.
std::string_view sarif_level(Severity s) {
  return to_string(s);
}

// GitHub's workflow commands call a note "notice".
std::string_view github_command(Severity s) {
  return s == Severity::note ? "notice" : to_string(s);
}

bool is_url(std::string_view s) {
  return s.starts_with("https://") || s.starts_with("http://");
}

// Percent-encodes the bytes of a path that may not appear in a URI path as they are.
std::string uri_encode_path(std::string_view path) {
  static constexpr std::string_view kKeep = "-._~/!$&'()*+,;=:@";
  std::string out;
  for (char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) != 0 || kKeep.find(c) != std::string_view::npos)
      out += c;
    else
      out += fmt::format("%{:02X}", u);
  }
  return out;
}

struct ArtifactUri {
  std::string uri;
  bool relative = false;  // relative to %SRCROOT%
};

std::string without_trailing_slashes(std::string s) {
  while (s.size() > 1 && s.back() == '/')
    s.pop_back();
  return s;
}

std::string forward_slashes(std::string_view s) {
  std::string out(s);
  std::replace(out.begin(), out.end(), '\\', '/');
  return out;
}

ArtifactUri artifact_uri(std::string_view file, std::string_view base_dir) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(forward_slashes(file)).lexically_normal();
  auto absolute_uri = [](const fs::path& a) {
    return ArtifactUri{"file://" + uri_encode_path(a.generic_string()), false};
  };
  auto relative_uri = [](const fs::path& r) {
    std::string s = r.generic_string();
    return ArtifactUri{uri_encode_path(s), true};
  };
  if (base_dir.empty()) return p.is_absolute() ? absolute_uri(p) : relative_uri(p);
  const fs::path b =
      fs::path(without_trailing_slashes(forward_slashes(base_dir))).lexically_normal();
  if (p.is_absolute() != b.is_absolute())  // a relative file is taken as relative to base_dir
    return p.is_absolute() ? absolute_uri(p) : relative_uri(p);
  const fs::path rel = p.lexically_relative(b);
  const bool outside = rel.empty() || *rel.begin() == "..";
  if (!outside) return relative_uri(rel);
  if (p.is_absolute()) return absolute_uri(p);
  return ArtifactUri{uri_encode_path(p.generic_string()), false};
}

Json rule_json(const RuleInfo& rule) {
  const std::string& short_text = rule.short_description.empty() ? rule.id : rule.short_description;
  const std::string& full_text = rule.full_description.empty() ? short_text : rule.full_description;
  Json j;
  j["id"] = rule.id;
  j["shortDescription"] = {{"text", short_text}};
  j["fullDescription"] = {{"text", full_text}};
  if (is_url(rule.help_uri_or_text)) {
    j["helpUri"] = rule.help_uri_or_text;
    j["help"] = {{"text", full_text}};
  } else {
    j["help"] = {{"text", rule.help_uri_or_text.empty() ? full_text : rule.help_uri_or_text}};
  }
  j["defaultConfiguration"] = {{"level", sarif_level(rule.default_severity)}};
  return j;
}

Json region_json(const SourceLocation& begin, const SourceLocation& end) {
  Json r;
  r["startLine"] = begin.line;
  if (begin.column > 0) r["startColumn"] = begin.column;
  if (end.known()) {
    r["endLine"] = end.line;
    if (end.column > 0) r["endColumn"] = end.column;
  }
  return r;
}

Json artifact_location_json(std::string_view file, std::string_view base_dir) {
  const ArtifactUri uri = artifact_uri(file, base_dir);
  Json artifact;
  artifact["uri"] = uri.uri;
  if (uri.relative) artifact["uriBaseId"] = "%SRCROOT%";
  return artifact;
}

// SARIF's `fixes` of a finding: one fix, its edits grouped by file (artifactChanges), each a
// replacement of a region (empty for an insertion) by the edit's text.
Json sarif_fixes(const Fix& fix, std::string_view base_dir) {
  std::map<std::string, Json> replacements;  // by file, in file order
  for (const TextEdit& e : fix.edits) {
    Json replacement;
    replacement["deletedRegion"] = region_json(e.begin, end_or_begin(e.begin, e.end));
    replacement["insertedContent"] = {{"text", e.replacement}};
    Json& list = replacements[e.begin.file];
    if (list.is_null()) list = Json::array();
    list.push_back(std::move(replacement));
  }
  Json changes = Json::array();
  for (auto& [file, list] : replacements)
    changes.push_back(
        {{"artifactLocation", artifact_location_json(file, base_dir)}, {"replacements", list}});
  Json one;
  one["description"] = {{"text", fix.message}};
  one["artifactChanges"] = std::move(changes);
  return Json::array({std::move(one)});
}

}  // namespace

std::vector<Diagnostic> sorted_findings(const std::vector<Diagnostic>& findings) {
  std::vector<Diagnostic> out = findings;
  auto key = [](const Diagnostic& d) {
    return std::tie(d.begin.file, d.begin.line, d.begin.column, d.rule_id, d.message, d.end.line,
                    d.end.column);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
  return out;
}

std::string render_text(const std::vector<Diagnostic>& findings, const SourceMap& sources) {
  std::string out;
  std::size_t errors = 0, warnings = 0, notes = 0;
  detail::SourceLines lines(sources);
  for (const Diagnostic& d : sorted_findings(findings)) {
    (d.severity == Severity::error ? errors : d.severity == Severity::warning ? warnings : notes)++;
    out += fmt::format("{}: {}[{}]: {}\n", to_string(d.begin), to_string(d.severity), d.rule_id,
                       d.message);
    const std::string code = d.in_code ? quoted_code(*d.in_code, lines) : std::string();
    if (!code.empty()) {
      out += code;
    } else if (d.begin.known()) {
      if (const auto line = lines.line(d.begin.file, d.begin.line)) {
        out += *line;
        out += '\n';
        if (d.begin.column > 0) out += caret_line(*line, d) + '\n';
      }
    }
    if (!d.help.empty()) out += fmt::format("  help: {}\n", d.help);
  }
  out += plural(errors, "error") + ", " + plural(warnings, "warning");
  if (notes > 0) out += ", " + plural(notes, "note");
  out += '\n';
  return out;
}

nlohmann::ordered_json diagnostics_json(const std::vector<Diagnostic>& findings) {
  Json out = Json::array();
  for (const Diagnostic& d : sorted_findings(findings)) {
    Json j;
    j["code"] = d.rule_id;
    j["message"] = d.message;
    j["severity"] = to_string(d.severity);
    j["filename"] = d.begin.file;
    j["location"] = position_json(d.begin);
    j["end_location"] = position_json(span_end(d));
    if (d.fix) {
      Json edits = Json::array();
      for (const TextEdit& e : d.fix->edits) {
        Json ej;
        ej["content"] = e.replacement;
        ej["location"] = position_json(e.begin);
        ej["end_location"] = position_json(end_or_begin(e.begin, e.end));
        edits.push_back(std::move(ej));
      }
      j["fix"] = {{"message", d.fix->message}, {"edits", std::move(edits)}};
    } else {
      j["fix"] = nullptr;
    }
    j["help"] = d.help.empty() ? Json(nullptr) : Json(d.help);
    j["url"] = nullptr;
    if (d.in_code) {
      // The place in the code of a JSON answer (`location` is the place in the file).
      j["code_row"] = d.in_code->line;
      j["code_column"] = d.in_code->column;
      j["code_function"] = d.in_code->function.empty() ? Json(nullptr) : Json(d.in_code->function);
    }
    out.push_back(std::move(j));
  }
  return out;
}

std::string render_json(const std::vector<Diagnostic>& findings) {
  return dumped(diagnostics_json(findings));
}

nlohmann::ordered_json diagnostics_sarif(const std::vector<Diagnostic>& findings,
                                         const std::vector<RuleInfo>& rules,
                                         std::string_view tool_version, std::string_view base_dir) {
  const std::vector<Diagnostic> sorted = sorted_findings(findings);
  std::map<std::string, RuleInfo> listed;
  for (const RuleInfo& r : rules)
    listed.emplace(r.id, r);      // the first description of an id wins
  std::set<std::string> unknown;  // ids only findings name: level = their highest severity
  for (const Diagnostic& d : sorted) {
    auto [it, added] =
        listed.emplace(d.rule_id, RuleInfo{d.rule_id, d.rule_id, d.rule_id, {}, d.severity});
    if (added) unknown.insert(d.rule_id);
    if (unknown.count(d.rule_id) != 0)
      it->second.default_severity = std::max(it->second.default_severity, d.severity);
  }
  std::map<std::string, int> index;
  Json rules_json = Json::array();
  for (const auto& [id, rule] : listed) {
    index[id] = static_cast<int>(rules_json.size());
    rules_json.push_back(rule_json(rule));
  }

  Json results = Json::array();
  for (const Diagnostic& d : sorted) {
    Json r;
    r["ruleId"] = d.rule_id;
    r["ruleIndex"] = index.at(d.rule_id);
    r["level"] = sarif_level(d.severity);
    r["message"] = {{"text", d.help.empty() ? d.message : d.message + "\nhelp: " + d.help}};
    Json locations = Json::array();
    if (!d.begin.file.empty()) {
      Json physical;
      physical["artifactLocation"] = artifact_location_json(d.begin.file, base_dir);
      if (d.begin.known()) physical["region"] = region_json(d.begin, span_end(d));
      locations.push_back({{"physicalLocation", std::move(physical)}});
    }
    r["locations"] = std::move(locations);
    // Every fix btcheck attaches is safe (docs/ci.md): code scanning may offer it.
    if (d.fix && !d.fix->edits.empty()) r["fixes"] = sarif_fixes(*d.fix, base_dir);
    if (d.in_code) {
      Json properties;
      properties["codeRow"] = d.in_code->line;
      properties["codeColumn"] = d.in_code->column;
      if (!d.in_code->function.empty()) properties["codeFunction"] = d.in_code->function;
      r["properties"] = std::move(properties);
    }
    results.push_back(std::move(r));
  }

  Json driver;
  driver["name"] = "btcheck";
  driver["version"] = tool_version;
  // No informationUri: it is optional in SARIF, and the project has no public address yet.
  driver["rules"] = std::move(rules_json);
  Json run;
  run["tool"] = {{"driver", std::move(driver)}};
  const std::string base = without_trailing_slashes(forward_slashes(base_dir));
  if (!base.empty() && base.front() == '/')
    run["originalUriBaseIds"] = {
        {"%SRCROOT%", {{"uri", "file://" + uri_encode_path(base == "/" ? base : base + "/")}}}};
  run["columnKind"] = "unicodeCodePoints";
  run["results"] = std::move(results);
  Json log;
  log["$schema"] = kSarifSchema;
  log["version"] = "2.1.0";
  log["runs"] = Json::array({std::move(run)});
  return log;
}

std::string render_sarif(const std::vector<Diagnostic>& findings,
                         const std::vector<RuleInfo>& rules, std::string_view tool_version,
                         std::string_view base_dir) {
  return dumped(diagnostics_sarif(findings, rules, tool_version, base_dir));
}

std::string github_escape_data(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '%':
        out += "%25";
        break;
      case '\r':
        out += "%0D";
        break;
      case '\n':
        out += "%0A";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string github_escape_property(std::string_view text) {
  std::string out;
  for (char c : github_escape_data(text)) {
    if (c == ':')
      out += "%3A";
    else if (c == ',')
      out += "%2C";
    else
      out += c;
  }
  return out;
}

std::string render_github(const std::vector<Diagnostic>& findings) {
  std::string out;
  for (const Diagnostic& d : sorted_findings(findings)) {
    std::vector<std::string> props;
    if (!d.begin.file.empty()) props.push_back("file=" + github_escape_property(d.begin.file));
    if (d.begin.known()) {
      props.push_back(fmt::format("line={}", d.begin.line));
      if (d.begin.column > 0) props.push_back(fmt::format("col={}", d.begin.column));
      if (d.end.known()) {
        props.push_back(fmt::format("endLine={}", d.end.line));
        if (d.end.column > 0) props.push_back(fmt::format("endColumn={}", d.end.column));
      }
    }
    if (!d.rule_id.empty()) props.push_back("title=" + github_escape_property(d.rule_id));
    out += "::";
    out += github_command(d.severity);
    for (std::size_t i = 0; i < props.size(); ++i)
      out += (i == 0 ? " " : ",") + props[i];
    out += "::" + github_escape_data(d.message) + '\n';
  }
  return out;
}

int exit_code_for(const std::vector<Diagnostic>& findings, Severity fail_on) {
  return std::any_of(findings.begin(), findings.end(),
                     [&](const Diagnostic& d) { return d.severity >= fail_on; })
             ? 1
             : 0;
}

}  // namespace btcheck::report
