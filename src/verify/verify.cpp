// lint_tree_file / lint_tree_text: the lenient reading, its problems as findings, then the
// check families (see lint_context.hpp).
#include "btcheck/verify/verify.hpp"

#include "btcheck/diagnostics/files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "verify/lint_context.hpp"

namespace btcheck::verify {

std::vector<tree::NodeModel> models_of_custom_nodes(const domain::Domain& domain) {
  std::vector<tree::NodeModel> out;
  for (const domain::CustomNode& custom : domain.nodes) {
    if (custom.stages.empty()) continue;
    const sim::NodeKind* last = sim::builtin_node_kinds().find(custom.stages.back().kind);
    tree::NodeModel model;
    model.id = custom.name;
    model.where = custom.where;
    const bool control = last && last->category == sim::NodeCategory::control;
    model.category = control ? "Control" : "Decorator";
    if (control) {
      model.min_children = last->min_children;
      model.max_children = last->max_children;
    }
    for (const domain::NodePort& port : custom.ports) {
      tree::PortModel p;
      p.name = port.name;
      p.direction = "input";
      p.default_value = port.default_value;
      p.has_default = port.has_default;
      p.description = port.description;
      model.ports.push_back(std::move(p));
    }
    out.push_back(std::move(model));
  }
  return out;
}

namespace detail {

TreeLintContext::TreeLintContext(const tree::TreeDocument& document, const VerifyOptions& options,
                                 std::vector<Diagnostic>& findings)
    : document_(document), options_(options), findings_(findings) {
  // The file's own models win over --model ones of the same ID, and those over the domain's.
  if (options.domain) domain_models_ = models_of_custom_nodes(*options.domain);
  for (const tree::NodeModel& model : domain_models_)
    models_[model.id] = &model;
  for (const tree::NodeModel& model : options.models)
    models_[model.id] = &model;
  for (const tree::NodeModel& model : document.models)
    models_[model.id] = &model;
  for (const auto& kind : sim::builtin_node_kinds().kinds())
    if (!kind->name.starts_with('@') && kind->in_format(v3())) known_types_.push_back(kind->name);
  for (const auto& [id, model] : models_)
    known_types_.push_back(id);
  if (options.domain)
    for (std::string& name : options.domain->api_names())
      known_types_.push_back(std::move(name));
}

const tree::NodeModel* TreeLintContext::find_model(const std::string& id) const {
  const auto it = models_.find(id);
  return it == models_.end() ? nullptr : it->second;
}

ResolvedNode TreeLintContext::resolve(const tree::Node& node) const {
  ResolvedNode out;
  if (node.category == tree::CategoryTag::subtree) {
    out.builtin = sim::builtin_node_kinds().find_in_format("SubTree", v3());
    return out;
  }
  if ((out.builtin = sim::builtin_node_kinds().find_in_format(node.type, v3()))) return out;
  out.model = find_model(node.type);
  if (const domain::Domain* d = options_.domain) {
    out.action = d->find_action(node.type);
    if (!out.action) out.condition = d->find_condition(node.type);
    if (!out.action && !out.condition && d->predicates_are_conditions)
      out.predicate = d->find_predicate(node.type);
  }
  return out;
}

Diagnostic& TreeLintContext::add(const Rule& rule, SourceLocation where, std::string message,
                                 std::string help) {
  return add(rule, rule.severity, std::move(where), std::move(message), std::move(help));
}

Diagnostic& TreeLintContext::add(const Rule& rule, Severity case_severity, SourceLocation where,
                                 std::string message, std::string help) {
  findings_.push_back(
      rule.finding(case_severity, std::move(where), std::move(message), std::move(help)));
  return findings_.back();
}

std::size_t TreeLintContext::error_count() const {
  return static_cast<std::size_t>(
      std::count_if(findings_.begin(), findings_.end(),
                    [](const auto& d) { return d.severity == Severity::error; }));
}

bool lowered_equal(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

namespace {

// One character inserted, deleted or replaced, or two neighbours swapped (case-sensitively).
bool one_edit_apart(std::string_view a, std::string_view b) {
  if (a.size() < b.size()) std::swap(a, b);
  if (a.size() - b.size() > 1) return false;
  std::size_t i = 0;
  while (i < b.size() && a[i] == b[i])
    ++i;
  if (a.size() != b.size()) return a.substr(i + 1) == b.substr(i);
  if (i + 1 < a.size() && a[i] == b[i + 1] && a[i + 1] == b[i] &&
      a.substr(i + 2) == b.substr(i + 2))
    return true;
  return a.substr(i + 1) == b.substr(std::min(i + 1, b.size()));
}

}  // namespace

std::optional<std::string> one_off_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  std::set<std::string> same_case, one_edit;
  for (const std::string& candidate : candidates) {
    if (candidate == name) return std::nullopt;
    if (lowered_equal(candidate, name))
      same_case.insert(candidate);
    else if (one_edit_apart(candidate, name))
      one_edit.insert(candidate);
  }
  if (same_case.size() == 1) return *same_case.begin();
  if (same_case.empty() && one_edit.size() == 1) return *one_edit.begin();
  return std::nullopt;
}

std::string blackboard_key_of(std::string_view value) {
  if (value.size() < 3 || value.front() != '{' || value.back() != '}') return {};
  return std::string(value.substr(1, value.size() - 2));
}

}  // namespace detail

namespace {

const Rule& rule_of(tree::ReadProblem::Kind kind) {
  switch (kind) {
    case tree::ReadProblem::Kind::malformed_include:
      return rules::not_well_formed_xml;
    case tree::ReadProblem::Kind::missing_include:
      return rules::missing_include;
    case tree::ReadProblem::Kind::structure:
      return rules::invalid_structure;
    case tree::ReadProblem::Kind::besim_class:
      return rules::besim_class_ignored;
  }
  return rules::invalid_structure;
}

// The texts of every tree file the document read, for source lines in reports. Files that
// did not parse as trees (a malformed or non-XML include) are never quoted.
void collect_sources(const tree::TreeDocument& document, SourceTexts& sources) {
  for (const auto& [file, text] : document.texts)
    if (sources.count(file) == 0) sources.emplace(file, text);
}

TreeLint lint_document(const tree::TreeDocument& document, const VerifyOptions& options,
                       SourceTexts sources) {
  TreeLint out;
  out.sources = std::move(sources);
  collect_sources(document, out.sources);
  for (const std::string& file : document.files)
    if (const auto text = out.sources.find(file); text != out.sources.end())
      detail::check_xml_wellformed(text->second, file, out.findings);
  for (const tree::ReadProblem& problem : document.problems) {
    // Each problem's rule reports it at its default severity: BT033's ignored BeSimulator class
    // changes nothing (a warning); every other problem is one BT.CPP refuses (an error).
    out.findings.push_back(
        rule_of(problem.kind).finding(problem.where, problem.message, problem.help));
  }
  detail::TreeLintContext context(document, options, out.findings);
  detail::check_tree_graph(context);
  detail::check_nodes(context);
  detail::check_blackboard_flow(context);
  detail::check_with_task(context);
  if (options.tamp_profile) detail::check_tamp_profile(context);
  return out;
}

tree::ReadOptions lenient_reading(const VerifyOptions& options) {
  tree::ReadOptions read;
  read.lenient = true;
  read.keep_texts = true;
  read.include_roots = options.include_roots;
  return read;
}

TreeLint unreadable(const InputError& error, const std::string& file_name, SourceTexts sources) {
  TreeLint out;
  out.sources = std::move(sources);
  SourceLocation where = error.where();
  if (where.file.empty()) where.file = file_name;
  out.findings.push_back(
      rules::not_well_formed_xml.finding(std::move(where), error.message(), error.help()));
  return out;
}

}  // namespace

TreeLint lint_tree_text(const std::string& text, const std::string& file_name,
                        const VerifyOptions& options) {
  SourceTexts sources{{file_name, text}};
  tree::TreeDocument document;
  try {
    document = tree::parse_tree_string(text, file_name, lenient_reading(options));
  } catch (const InputError& error) {
    return unreadable(error, file_name, std::move(sources));
  }
  return lint_document(document, options, std::move(sources));
}

// Read once: the same text is parsed and quoted (a pipe cannot be read twice).
TreeLint lint_tree_file(const std::string& path, const VerifyOptions& options) {
  InputFileOptions read;
  read.what = "a tree file";
  read.max_bytes = tree::ReadOptions{}.max_bytes;
  return lint_tree_text(read_input_file(path, read), path, options);
}

NodeModelFile load_node_model_file(const std::string& path) {
  tree::TreeDocument document = tree::load_tree_file(path);
  if (document.models.empty() && document.blackboard_entries.empty())
    throw InputError({path, 0, 0}, "`" + path + "` holds no <TreeNodesModel> entries",
                     "--model takes a file with <root><TreeNodesModel>...</TreeNodesModel></root>");
  return {std::move(document.models), std::move(document.blackboard_entries)};
}

std::vector<tree::NodeModel> load_node_models(const std::string& path) {
  return load_node_model_file(path).models;
}

}  // namespace btcheck::verify
