// The compiled half of the Python package `btcheck` (python/btcheck/__init__.py is the other):
// the library's facade — check::run_check, the tree verifier, the Code-BT linter and converter,
// the scorer — bound with pybind11, with the results handed over as the CLI's own JSON text so
// that the package and the CLI cannot disagree (docs/python.md). The top of the layering: it
// links btcheck_lib and nothing in src/ includes it.
//
// The global interpreter lock is released while the library works (simulating, linting,
// scoring). Parsing Code-BT code takes it back from whichever thread parses: the embedded
// parser finds the host's interpreter (src/codebt/embedded_python.cpp) and locks it with
// PyGILState_Ensure.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "btcheck/check/check.hpp"
#include "btcheck/codebt/code_options.hpp"
#include "btcheck/codebt/code_writer.hpp"
#include "btcheck/codebt/lint.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/diagnostics/selection.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/report/diagnostics_report.hpp"
#include "btcheck/score/score.hpp"
#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/verify.hpp"
#include "btcheck/version.hpp"

namespace py = pybind11;

namespace btcheck::python {
namespace {

// ---- Domains and tasks: loaded once, shared by every call that names them.

struct PyDomain {
  std::shared_ptr<const domain::Domain> domain;
  domain::DomainOptions options;
};

struct PyTask {
  std::shared_ptr<const domain::DomainAndTask> loaded;
};

// `is_text`: `path_or_text` is the domain's text (JSON when it starts with `{`, else PDDL), read
// as the file `name`; otherwise a path.
PyDomain load_domain(const std::string& path_or_text, bool is_text, const std::string& name,
                     const std::string& annotates, bool single_initial_state) {
  PyDomain out;
  out.options.annotates = annotates;
  out.options.single_initial_state = single_initial_state;
  py::gil_scoped_release release;
  if (!is_text) {
    out.domain = std::make_shared<domain::Domain>(domain::load_domain(path_or_text, out.options));
    return out;
  }
  const std::size_t first = path_or_text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && path_or_text[first] == '{') {
    out.domain = std::make_shared<domain::Domain>(
        domain::parse_domain_json(path_or_text, name.empty() ? "domain.json" : name, out.options));
  } else {
    out.domain = std::make_shared<domain::Domain>(
        domain::parse_domain_pddl(path_or_text, name.empty() ? "domain.pddl" : name));
  }
  return out;
}

PyTask load_task(const PyDomain& domain, const std::string& path) {
  py::gil_scoped_release release;
  PyTask out;
  out.loaded = std::make_shared<domain::DomainAndTask>(
      domain::load_task_of(*domain.domain, path, domain.options));
  return out;
}

PyTask load_domain_and_task(const std::string& domain_path, const std::string& task_path,
                            const std::string& annotates, bool single_initial_state) {
  domain::DomainOptions options;
  options.annotates = annotates;
  options.single_initial_state = single_initial_state;
  py::gil_scoped_release release;
  PyTask out;
  out.loaded = std::make_shared<domain::DomainAndTask>(
      domain::load_domain_and_task(domain_path, task_path, options));
  return out;
}

// ---- Candidates: what simulate, check and lint read.

// What the package passes for a tree or an answer: a path (read as the CLI reads it), or text
// with the file name its findings use.
struct Input {
  std::string path;  // "" for text
  std::string text;
  std::string name;
  std::vector<std::string> context;  // earlier rounds of Code-BT code: paths, oldest first
  std::vector<std::string> include_roots;

  bool is_tree() const {
    const std::string& file = path.empty() ? name : path;
    std::string ext = std::filesystem::path(file).extension().string();
    for (char& c : ext)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".xml";
  }
  const std::string& file() const { return path.empty() ? name : path; }

  std::vector<codebt::CodeFile> rounds() const {
    std::vector<codebt::CodeFile> out;
    for (const std::string& file : context)
      out.push_back(codebt::read_code_file(file));
    out.push_back(path.empty() ? codebt::CodeFile{name, text} : codebt::read_code_file(path));
    return out;
  }

  check::Candidate candidate() const {
    if (!is_tree()) return check::Candidate::code(rounds(), answer_kind_of_file(file()));
    if (!path.empty()) {
      tree::ReadOptions read;
      read.include_roots = include_roots;
      return check::Candidate::tree_file(path, read);
    }
    return check::Candidate::tree_text(text, name);
  }
};

struct CodeOptions {
  bool allow_and_or = false;
  std::string main_function;
  std::string selection;  // phase 1's answer file
};

codebt::CodeLintOptions code_lint_options(const CodeOptions& code, const domain::Domain& domain) {
  return codebt::code_lint_options(code.allow_and_or, code.main_function, code.selection, domain);
}

// The options of `btcheck simulate` (and `check`), by their Python names.
struct RunOptions {
  std::vector<std::string> vary;
  std::vector<std::string> oneof;
  int max_ticks = 10000;
  uint64_t max_states = uint64_t{1} << 32;
  int tick_ms = 100;
  int threads = 0;
  std::size_t memo_mb = 1024;
  bool memoize = true;
  bool hints = true;
  bool coverage = true;
  bool stats = false;
  bool trace = false;
  CodeOptions code;
};

// One simulated (or not simulated) candidate: the library's result, kept for rendering.
struct Checked {
  std::shared_ptr<const domain::DomainAndTask> loaded;  // the result's problem points into it
  check::CheckResult result;
  report::SimulationReportOptions report;

  std::string render(check::OutputFormat format) const {
    py::gil_scoped_release release;
    return check::render(result, format, report);
  }
  std::string check_json() const {
    py::gil_scoped_release release;
    return check::check_json(result, report).dump(2) + "\n";
  }
};

check::Scenario scenario_of(const RunOptions& options) {
  return check::Scenario::parse(options.vary, options.oneof, "vary", "oneof");
}

// `btcheck simulate` (llm_check false) or `btcheck check` (true), as the CLI sets them up.
std::unique_ptr<Checked> run(const Input& input, const PyTask& task, const RunOptions& run_options,
                             bool llm_check) {
  py::gil_scoped_release release;
  const domain::DomainAndTask& loaded = *task.loaded;
  check::CheckOptions options;
  options.simulation.max_ticks = run_options.max_ticks;
  options.simulation.threads = run_options.threads;
  if (llm_check) {
    options.lint_trees = true;
    options.simulate_only_clean_trees = true;
  } else {
    options.compile.tick_period_ms = run_options.tick_ms;
    options.simulation.max_states = run_options.max_states;
    options.simulation.memo_bytes = run_options.memo_mb << 20;
    options.simulation.memoize = run_options.memoize;
    options.repair_hints = run_options.hints;
  }
  {
    codebt::CodeLintOptions code = code_lint_options(run_options.code, loaded.domain);
    options.program = code.program;
    options.selection = std::move(code.selection);
  }
  options.quality = true;  // the JSON outputs have it
  auto out = std::make_unique<Checked>();
  out->loaded = task.loaded;
  out->result = check::run_check(loaded, llm_check ? check::Scenario{} : scenario_of(run_options),
                                 input.candidate(), options);
  out->report.trace = run_options.trace;
  out->report.stats = run_options.stats;
  out->report.coverage = run_options.coverage;
  out->report.tree_file = input.file();
  return out;
}

// ---- Lint and convert.

struct LintOptions {
  std::vector<std::string> select, ignore, blackboard;
  bool tamp_profile = false;
  int max_depth = 32;
  CodeOptions code;
};

// The findings as `btcheck lint --format json` lists them, and as text.
std::pair<std::string, std::string> lint(const Input& input, const PyDomain* domain,
                                         const PyTask* task, const LintOptions& lint_options) {
  py::gil_scoped_release release;
  const domain::Domain* the_domain = task != nullptr
                                         ? &task->loaded->domain
                                         : (domain != nullptr ? domain->domain.get() : nullptr);
  std::vector<Diagnostic> findings;
  report::SourceMap sources;
  if (input.is_tree()) {
    verify::VerifyOptions options;
    options.domain = the_domain;
    options.task = task != nullptr ? &task->loaded->task : nullptr;
    options.max_depth = lint_options.max_depth;
    options.include_roots = input.include_roots;
    options.tamp_profile = lint_options.tamp_profile;
    options.blackboard = lint_options.blackboard;
    verify::TreeLint linted = input.path.empty()
                                  ? verify::lint_tree_text(input.text, input.name, options)
                                  : verify::lint_tree_file(input.path, options);
    findings = std::move(linted.findings);
    sources = std::move(linted.sources);
  } else {
    if (the_domain == nullptr)
      throw InputError({input.file(), 0, 0},
                       "Code-BT code is checked against an API library: give domain=",
                       "e.g. btcheck.lint(code, domain=btcheck.load_domain(\"domain.json\"))");
    codebt::CodeLintOptions options = code_lint_options(lint_options.code, *the_domain);
    options.program.task = task != nullptr ? &task->loaded->task : nullptr;
    codebt::CodeLintResult linted = codebt::lint_code(input.rounds(), *the_domain, options);
    findings = std::move(linted.findings);
    sources.insert(linted.sources.begin(), linted.sources.end());
  }
  const RuleSelection selection{lint_options.select, lint_options.ignore};
  std::erase_if(findings, [&](const Diagnostic& d) { return !selection.reports(d.rule_id); });
  drop_suppressed(findings, sources);
  return {report::render_json(findings), report::render_text(findings, sources)};
}

tree::Dialect dialect_named(const std::string& name) {
  if (name == "v3") return tree::Dialect::btcpp_v3;
  if (name == "besim") return tree::Dialect::besimulator;
  if (name == "v4") return tree::Dialect::btcpp_v4;
  throw InputError({"dialect", 0, 0}, "unknown dialect `" + name + "`", "one of v4, v3, besim");
}

// Code -> tree XML (the code's findings, as text, when it breaks the rules and nothing was
// converted), or tree -> code.
struct Converted {
  std::optional<std::string> output;
  std::string findings_json;
  std::string findings_text;
};

Converted convert(const Input& input, const PyDomain* domain, const std::string& dialect,
                  const CodeOptions& code) {
  py::gil_scoped_release release;
  Converted out;
  if (input.is_tree()) {
    tree::ReadOptions read;
    read.include_roots = input.include_roots;
    const tree::TreeDocument document = input.path.empty()
                                            ? tree::parse_tree_string(input.text, input.name, read)
                                            : tree::load_tree_file(input.path, read);
    out.output = codebt::write_code(document, domain != nullptr ? domain->domain.get() : nullptr,
                                    codebt::CodeWriterOptions{});
    out.findings_json = report::render_json({});
    return out;
  }
  if (domain == nullptr)
    throw InputError({input.file(), 0, 0},
                     "Code-BT code is checked against an API library: give domain=");
  const codebt::CodeLintResult lint =
      codebt::lint_code(input.rounds(), *domain->domain, code_lint_options(code, *domain->domain));
  report::SourceMap sources(lint.sources.begin(), lint.sources.end());
  out.findings_json = report::render_json(lint.findings);
  out.findings_text = report::render_text(lint.findings, sources);
  if (lint.tree) out.output = tree::write_tree_xml(*lint.tree, dialect_named(dialect));
  return out;
}

// ---- Scoring.

// A row for a worker (btcheck.dask): its line number and text in the dataset, its input_hash
// and the error the whole dataset gives it (a duplicate id needs every row to be seen).
using PlannedRow = std::tuple<int, std::string, std::string, std::optional<std::string>>;

class PyScorer {
 public:
  explicit PyScorer(const score::ScoreOptions& options) : options_(options), scorer_(options) {}

  // Every row of a dataset (a file, or JSONL/manifest text named `file`), records as JSON lines.
  std::vector<std::string> score_dataset(
      const std::optional<std::string>& path, const std::optional<std::string>& text,
      const std::string& file, int jobs, bool with_time,
      const std::function<void(std::size_t, std::size_t)>& progress) {
    std::vector<std::string> lines;
    std::optional<py::error_already_set> failure;
    {
      py::gil_scoped_release release;
      score::Dataset dataset =
          path ? score::load_dataset(*path) : score::parse_dataset(*text, file);
      score::hash_inputs(dataset, options_);
      std::vector<const score::DatasetRow*> rows;
      for (const score::DatasetRow& row : dataset.rows)
        rows.push_back(&row);
      score_rows(rows, jobs, with_time, lines, progress, failure);
    }
    if (failure) throw std::move(*failure);
    return lines;
  }

  // Rows planned by plan_dataset(), on a worker.
  std::vector<std::string> score_planned(const std::string& file,
                                         const std::vector<PlannedRow>& planned, int jobs,
                                         bool with_time) {
    py::gil_scoped_release release;
    std::vector<score::DatasetRow> rows;
    rows.reserve(planned.size());
    for (const auto& [number, text, hash, error] : planned) {
      score::DatasetRow row = score::parse_dataset_line(file, {number, text});
      row.input_hash = hash;
      if (error) row.error = *error;
      rows.push_back(std::move(row));
    }
    std::vector<const score::DatasetRow*> pointers;
    for (const score::DatasetRow& row : rows)
      pointers.push_back(&row);
    std::vector<std::string> lines;
    std::optional<py::error_already_set> failure;
    score_rows(pointers, jobs, with_time, lines, {}, failure);
    return lines;
  }

  const score::ScoreOptions& options() const { return options_; }

 private:
  void score_rows(const std::vector<const score::DatasetRow*>& rows, int jobs, bool with_time,
                  std::vector<std::string>& lines,
                  const std::function<void(std::size_t, std::size_t)>& progress,
                  std::optional<py::error_already_set>& failure) const {
    lines.reserve(rows.size());
    score::score_rows(
        scorer_, rows, jobs,
        [&](const score::RowResult& result) {
          lines.push_back(score::record_json(result, with_time).dump());
        },
        [&](std::size_t done, std::size_t total) {
          if (!progress || failure) return;
          py::gil_scoped_acquire acquire;
          try {
            progress(done, total);
          } catch (py::error_already_set& e) {
            failure = std::move(e);  // raised when the rows are done; scoring cannot stop midway
          }
        });
  }

  score::ScoreOptions options_;
  score::Scorer scorer_;
};

// The driver's half of btcheck.dask: a JSONL dataset read and checked whole (ids, input hashes),
// its rows as the workers get them, and the run's inputs.
std::vector<PlannedRow> plan_dataset(const std::string& path, const score::ScoreOptions& options) {
  py::gil_scoped_release release;
  InputFileOptions read;
  read.what = "a dataset";
  read.max_bytes = score::kMaxDatasetBytes;
  std::string text = read_input_file(path, read);
  score::Dataset dataset = score::parse_dataset(text, path);
  if (dataset.format != score::Dataset::Format::jsonl)
    throw InputError(
        {path, 1, 1},
        "btcheck.dask.score takes a JSONL dataset (one row per line); `" + path + "` is a manifest",
        "write its rows one per line (`jq -c '.[]' FILE`), or score it with "
        "btcheck.score()");
  score::hash_inputs(dataset, options);
  const std::vector<score::DatasetLine> lines = score::jsonl_lines(text);
  std::vector<PlannedRow> out;
  out.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i)
    out.emplace_back(lines[i].number, lines[i].text, dataset.rows[i].input_hash,
                     dataset.rows[i].error);
  return out;
}

std::pair<std::string, int> summarize(const std::vector<std::string>& lines,
                                      const std::vector<std::string>& group_by,
                                      const std::string& format) {
  score::check_group_by(group_by, "group_by");
  py::gil_scoped_release release;
  std::vector<nlohmann::ordered_json> records;
  records.reserve(lines.size());
  for (const std::string& line : lines)
    records.push_back(nlohmann::ordered_json::parse(line));
  const score::Summary summary = score::summarize(records, group_by);
  std::string text;
  if (format == "csv")
    text = score::render_summary_csv(summary);
  else if (format == "json")
    text = score::render_summary_json(summary);
  else if (format == "markdown")
    text = score::render_summary_markdown(summary);
  else if (format == "text")
    text = score::render_summary_text(summary);
  else
    throw InputError({"format", 0, 0}, "unknown summary format `" + format + "`",
                     "one of text, csv, json, markdown");
  return {text, score::summary_exit_code(summary)};
}

// ---- Errors: btcheck.InputError(message) with file, line, column and help.

void raise_input_error(const py::object& type, const InputError& e) {
  py::object error = type(std::string(e.what()));
  error.attr("file") = e.where().file;
  error.attr("line") = e.where().line;
  error.attr("column") = e.where().column;
  error.attr("message") = e.message();
  error.attr("help") = e.help();
  PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace
}  // namespace btcheck::python

PYBIND11_MODULE(_btcheck, m) {
  using namespace btcheck;
  using namespace btcheck::python;
  m.doc() = "btcheck's library, bound with pybind11; use the package `btcheck` (docs/python.md)";
  m.attr("__version__") = std::string(kVersion);

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(input_error, e);
    }
  });

  py::class_<PyDomain>(m, "Domain")
      .def_property_readonly("name", [](const PyDomain& d) { return d.domain->name; })
      .def_property_readonly("file", [](const PyDomain& d) { return d.domain->source_file; });
  py::class_<PyTask>(m, "Task")
      .def_property_readonly("name", [](const PyTask& t) { return t.loaded->task.name; })
      .def_property_readonly("file", [](const PyTask& t) { return t.loaded->task.source_file; })
      .def_property_readonly("domain_name", [](const PyTask& t) { return t.loaded->domain.name; });
  m.def("load_domain", &load_domain, py::arg("path_or_text"), py::arg("is_text"),
        py::arg("name") = "", py::arg("annotates") = "", py::arg("single_initial_state") = false);
  m.def("load_task", &load_task, py::arg("domain"), py::arg("path"));
  m.def("load_domain_and_task", &load_domain_and_task, py::arg("domain"), py::arg("task"),
        py::arg("annotates") = "", py::arg("single_initial_state") = false);

  py::class_<Input>(m, "Input")
      .def(py::init<>())
      .def_readwrite("path", &Input::path)
      .def_readwrite("text", &Input::text)
      .def_readwrite("name", &Input::name)
      .def_readwrite("context", &Input::context)
      .def_readwrite("include_roots", &Input::include_roots);
  py::class_<CodeOptions>(m, "CodeOptions")
      .def(py::init<>())
      .def_readwrite("allow_and_or", &CodeOptions::allow_and_or)
      .def_readwrite("main", &CodeOptions::main_function)
      .def_readwrite("selection", &CodeOptions::selection);
  py::class_<RunOptions>(m, "RunOptions")
      .def(py::init<>())
      .def_readwrite("vary", &RunOptions::vary)
      .def_readwrite("oneof", &RunOptions::oneof)
      .def_readwrite("max_ticks", &RunOptions::max_ticks)
      .def_readwrite("max_states", &RunOptions::max_states)
      .def_readwrite("tick_ms", &RunOptions::tick_ms)
      .def_readwrite("threads", &RunOptions::threads)
      .def_readwrite("memo_mb", &RunOptions::memo_mb)
      .def_readwrite("memoize", &RunOptions::memoize)
      .def_readwrite("hints", &RunOptions::hints)
      .def_readwrite("coverage", &RunOptions::coverage)
      .def_readwrite("stats", &RunOptions::stats)
      .def_readwrite("trace", &RunOptions::trace)
      .def_readwrite("code", &RunOptions::code);
  py::class_<LintOptions>(m, "LintOptions")
      .def(py::init<>())
      .def_readwrite("select", &LintOptions::select)
      .def_readwrite("ignore", &LintOptions::ignore)
      .def_readwrite("blackboard", &LintOptions::blackboard)
      .def_readwrite("tamp_profile", &LintOptions::tamp_profile)
      .def_readwrite("max_depth", &LintOptions::max_depth)
      .def_readwrite("code", &LintOptions::code);

  py::class_<Checked>(m, "Checked")
      .def_property_readonly("simulated", [](const Checked& c) { return c.result.simulated(); })
      .def_property_readonly("verdict",
                             [](const Checked& c) { return check::verdict_of(c.result); })
      .def_property_readonly(
          "stage", [](const Checked& c) { return std::string(to_string(stage_of(c.result))); })
      .def("json", [](const Checked& c) { return c.render(check::OutputFormat::json); })
      .def("text", [](const Checked& c) { return c.render(check::OutputFormat::text); })
      .def("feedback", [](const Checked& c) { return c.render(check::OutputFormat::feedback); })
      .def("check_json", &Checked::check_json);
  m.def(
      "simulate",
      [](const Input& input, const PyTask& task, const RunOptions& options) {
        return run(input, task, options, false);
      },
      py::arg("input"), py::arg("task"), py::arg("options"));
  m.def(
      "check",
      [](const Input& input, const PyTask& task, const RunOptions& options) {
        return run(input, task, options, true);
      },
      py::arg("input"), py::arg("task"), py::arg("options"));
  m.def("lint", &lint, py::arg("input"), py::arg("domain"), py::arg("task"), py::arg("options"));
  py::class_<Converted>(m, "Converted")
      .def_readonly("output", &Converted::output)
      .def_readonly("findings_json", &Converted::findings_json)
      .def_readonly("findings_text", &Converted::findings_text);
  m.def("convert", &convert, py::arg("input"), py::arg("domain"), py::arg("dialect"),
        py::arg("code"));

  py::class_<score::ScoreOptions>(m, "ScoreOptions")
      .def(py::init<>())
      .def_readwrite("max_ticks", &score::ScoreOptions::max_ticks)
      .def_readwrite("max_states", &score::ScoreOptions::max_states)
      .def_readwrite("memo_bytes", &score::ScoreOptions::memo_bytes)
      .def_readwrite("lint_trees", &score::ScoreOptions::lint_trees)
      .def_readwrite("single_initial_state", &score::ScoreOptions::single_initial_state)
      .def(py::pickle(
          [](const score::ScoreOptions& o) {
            return py::make_tuple(o.max_ticks, o.max_states, o.memo_bytes, o.lint_trees,
                                  o.single_initial_state);
          },
          [](const py::tuple& t) {
            score::ScoreOptions o;
            o.max_ticks = t[0].cast<int>();
            o.max_states = t[1].cast<uint64_t>();
            o.memo_bytes = t[2].cast<std::size_t>();
            o.lint_trees = t[3].cast<bool>();
            o.single_initial_state = t[4].cast<bool>();
            return o;
          }));
  py::class_<PyScorer>(m, "Scorer")
      .def(py::init<const score::ScoreOptions&>(), py::arg("options"))
      .def_property_readonly("options", &PyScorer::options)
      .def("score_dataset", &PyScorer::score_dataset, py::arg("path"), py::arg("text"),
           py::arg("file"), py::arg("jobs"), py::arg("with_time"), py::arg("progress"))
      .def("score_planned", &PyScorer::score_planned, py::arg("file"), py::arg("rows"),
           py::arg("jobs"), py::arg("with_time"));
  m.def("plan_dataset", &plan_dataset, py::arg("path"), py::arg("options"));
  m.def("summarize", &summarize, py::arg("records"), py::arg("group_by"), py::arg("format"));
}
