#include "btcheck/check/check.hpp"

#include <utility>

#include "btcheck/report/diagnostics_report.hpp"
#include "btcheck/verify/verify.hpp"

namespace btcheck::check {

Candidate Candidate::tree_file(std::string path, tree::ReadOptions read) {
  Candidate c;
  c.kind = Kind::tree_file;
  c.tree = std::move(path);
  c.read = std::move(read);
  return c;
}

Candidate Candidate::tree_text(std::string xml, std::string name) {
  Candidate c;
  c.kind = Kind::tree_text;
  c.tree = std::move(xml);
  c.name = std::move(name);
  return c;
}

Candidate Candidate::code(std::vector<codebt::CodeFile> rounds, AnswerKind answer) {
  Candidate c;
  c.kind = Kind::code;
  c.rounds = std::move(rounds);
  c.answer = answer;
  return c;
}

namespace {

// The tree a tree candidate names, with the verifier's findings first when asked for.
tree::TreeDocument read_tree(const domain::Domain& domain, const Candidate& candidate,
                             const CheckOptions& options, CheckResult& out) {
  const bool text = candidate.kind == Candidate::Kind::tree_text;
  if (options.lint_trees) {
    verify::VerifyOptions verify_options;
    verify_options.domain = &domain;
    verify_options.include_roots = candidate.read.include_roots;
    verify::TreeLint lint =
        text ? verify::lint_tree_text(candidate.tree, candidate.name, verify_options)
             : verify::lint_tree_file(candidate.tree, verify_options);
    out.findings = report::sorted_findings(lint.findings);
    out.sources.insert(lint.sources.begin(), lint.sources.end());
  }
  return text ? tree::parse_tree_string(candidate.tree, candidate.name)
              : tree::load_tree_file(candidate.tree, candidate.read);
}

// The tree code converts to, or none when it breaks the rules (its findings say why).
std::optional<tree::TreeDocument> convert_code(const domain::DomainAndTask& task,
                                               const Candidate& candidate,
                                               const CheckOptions& options, CheckResult& out) {
  codebt::CodeLintOptions lint_options;
  lint_options.program = options.program;
  lint_options.program.task = &task.task;
  codebt::CodeLintResult lint = codebt::lint_code(candidate.rounds, task.domain, lint_options);
  out.findings = report::sorted_findings(lint.findings);
  out.sources.insert(lint.sources.begin(), lint.sources.end());
  return std::move(lint.tree);
}

}  // namespace

CheckResult run_check(const domain::DomainAndTask& task, const Scenario& scenario,
                      const Candidate& candidate, const CheckOptions& options) {
  CheckResult out;
  out.answer = candidate.kind == Candidate::Kind::code ? candidate.answer : AnswerKind::tree_xml;
  out.problem = std::make_unique<sim::GroundProblem>(task.domain, task.task);
  for (const domain::GroundAtom& atom : scenario.vary)
    out.problem->add_unknown(atom);
  for (const auto& group : scenario.one_of)
    out.problem->add_one_of(group);
  std::optional<tree::TreeDocument> document;
  if (candidate.kind == Candidate::Kind::code)
    document = convert_code(task, candidate, options, out);
  else
    document = read_tree(task.domain, candidate, options, out);
  if (document)
    out.simulation =
        sim::simulate_tree(*document, *out.problem, options.compile, options.simulation);
  return out;
}

std::string render(const CheckResult& result, OutputFormat format,
                   const report::SimulationReportOptions& options) {
  const AnswerFormat& answer = answer_format(result.answer);
  if (!result.simulated()) {
    if (format == OutputFormat::json) {
      nlohmann::ordered_json out;
      out["simulated"] = false;
      out["findings"] = report::diagnostics_json(result.findings);
      return out.dump(2) + "\n";
    }
    if (format == OutputFormat::feedback)
      return report::render_feedback(result.findings, result.sources,
                                     {std::string(answer.subject), std::string(answer.format)});
    return report::render_text(result.findings, result.sources);
  }
  const sim::TreeSimulation& simulated = *result.simulation;
  switch (format) {
    case OutputFormat::json:
      return report::simulation_json(simulated.compiled, simulated.result, options).dump(2) + "\n";
    case OutputFormat::feedback:
      return report::render_simulation_feedback(simulated.compiled, simulated.result, options,
                                                std::string(answer.format));
    case OutputFormat::text:
      break;
  }
  return report::render_simulation_text(simulated.compiled, simulated.result, options);
}

}  // namespace btcheck::check
