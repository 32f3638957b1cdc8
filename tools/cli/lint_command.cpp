// `btcheck lint FILES...`: static checks of behaviour trees, with one report for all files.
//
// The shape of a run: expand the arguments (globs too: CI shells may pass them quoted), load
// what every file is checked against (--domain, --model, --task; unusable -> exit 2), lint each
// file by its kind (the seam: lint_one_file dispatches on the extension), then render every
// finding in one format and pick the exit code from --fail-on.
#include <fnmatch.h>
#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>

#include "btcheck/codebt/program.hpp"
#include "btcheck/codebt/response.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/diagnostics/selection.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/diagnostics_report.hpp"
#include "btcheck/report/findings_formats.hpp"
#include "btcheck/report/tree_picture.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/verify.hpp"
#include "btcheck/version.hpp"
#include "cli/cli.hpp"
#include "cli/code_input.hpp"
#include "cli/domain_input.hpp"
#include "cli/lint_config.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

namespace fs = std::filesystem;

struct LintArgs {
  std::vector<std::string> files;
  std::string domain;
  std::vector<std::string> models;
  std::string task;
  std::string format = "text";
  std::string fail_on;  // "" when not given: the configuration's, else "error"
  bool fail_on_verdict = false;
  std::vector<std::string> select, ignore, exclude;
  std::vector<std::string> blackboard;  // --blackboard: entries the application sets
  std::string config;
  bool no_config = false;
  bool fix = false;
  std::string output;
  std::string svg;  // --svg FILE: the tree with the findings marked on it
  std::string dot;  // --dot FILE: the same as DOT text
  int max_depth = 32;
  std::vector<std::string> include_roots;
  std::string profile;  // "tamp": also the TP rules
  CodeInputArgs code;   // Code-BT inputs: earlier rounds, --allow-and-or, --main
  domain::DomainOptions domain_options;
};

// What every file of the run is checked against, loaded once.
struct LintContext {
  std::optional<domain::Domain> domain;
  std::optional<domain::Task> task;
  verify::VerifyOptions tree_options;
  const LintArgs* args = nullptr;
};

// The findings of one file and the texts they point into.
struct LintedFile {
  std::vector<Diagnostic> findings;
  report::SourceMap sources;
};

std::string extension_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool has_glob_characters(std::string_view s) {
  return s.find_first_of("*?[") != std::string_view::npos;
}

// `**` matches any number of directories (as in GitHub Actions' path filters); POSIX glob(3)
// does not know it, so such patterns walk the tree below their fixed prefix with fnmatch(3).
std::vector<std::string> expand_recursive(const std::string& pattern) {
  // The walk starts at the directory before the first wildcard of any kind.
  const std::size_t wild = pattern.find_first_of("*?[");
  const std::size_t slash = pattern.rfind('/', wild);
  const std::string base = slash == std::string::npos ? "." : pattern.substr(0, slash);
  std::string flat = pattern;  // "a/**/b" also matches "a/b"
  for (std::size_t p; (p = flat.find("**/")) != std::string::npos;)
    flat.erase(p, 3);
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(base, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(
           base, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string path = it->path().generic_string();
    if (slash == std::string::npos && path.starts_with("./")) path.erase(0, 2);
    if (fnmatch(pattern.c_str(), path.c_str(), 0) == 0 ||
        fnmatch(flat.c_str(), path.c_str(), FNM_PATHNAME) == 0)
      out.push_back(path);
  }
  return out;
}

std::vector<std::string> expand_glob(const std::string& pattern) {
  if (pattern.find("**") != std::string::npos) return expand_recursive(pattern);
  std::vector<std::string> out;
  glob_t matches{};
  if (glob(pattern.c_str(), GLOB_NOSORT, nullptr, &matches) == 0)
    for (std::size_t i = 0; i < matches.gl_pathc; ++i)
      out.emplace_back(matches.gl_pathv[i]);
  globfree(&matches);
  return out;
}

// Whether `path` or a folder it is in matches the --exclude glob `pattern` (`*` also matches
// `/`, so `build/**` and `**/old/*.xml` work); a pattern without a slash also matches a name.
bool excluded_by(const std::string& pattern, const std::string& path) {
  // Both absolute: a configuration's globs are written from its folder, the files as given.
  std::error_code ec;
  const std::string normal = fs::absolute(path, ec).lexically_normal().generic_string();
  const bool anywhere = pattern.find('/') == std::string::npos || pattern.starts_with("**/");
  const std::string glob =
      anywhere ? pattern : fs::absolute(pattern, ec).lexically_normal().generic_string();
  for (fs::path p = normal; !p.empty() && p != p.root_path(); p = p.parent_path()) {
    if (fnmatch(glob.c_str(), p.generic_string().c_str(), 0) == 0) return true;
    if (glob.find('/') == std::string::npos &&
        fnmatch(glob.c_str(), p.filename().string().c_str(), 0) == 0)
      return true;
    if (!p.has_parent_path()) break;
  }
  return false;
}

// The files named on the command line, globs expanded, each once, in argument order (a glob's
// matches sorted, less those --exclude names; a file named as such is never excluded). A name
// that matches nothing is an InputError.
std::vector<std::string> expand_arguments(const std::vector<std::string>& arguments,
                                          const std::vector<std::string>& exclude) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const std::string& argument : arguments) {
    std::vector<std::string> names{argument};
    std::error_code ec;
    if (has_glob_characters(argument) && !fs::exists(argument, ec)) {
      names = expand_glob(argument);
      std::sort(names.begin(), names.end());
      if (names.empty())
        throw InputError({argument, 0, 0}, "no file matches `" + argument + "`",
                         "quote-free globs are expanded by the shell; check the pattern");
      std::erase_if(names, [&](const std::string& name) {
        return std::any_of(exclude.begin(), exclude.end(),
                           [&](const std::string& glob) { return excluded_by(glob, name); });
      });
    }
    for (std::string& name : names)
      if (seen.insert(name).second) out.push_back(std::move(name));
  }
  return out;
}

// A file of node models and no tree (Nav2's nav2_tree_nodes.xml) among the files: it is used as
// a --model, not linted (it would be BT009, "no tree").
bool is_model_file(const std::string& path) {
  if (extension_of(path) != ".xml") return false;
  try {
    const tree::TreeDocument document = tree::load_tree_file(path);
    return document.trees.empty() &&
           (!document.models.empty() || !document.blackboard_entries.empty());
  } catch (const InputError&) {
    return false;  // linted, and reported as what it is
  }
}

// Code-BT code (.py) or an LLM response holding it (.json, .md, ...), with the earlier rounds.
LintedFile lint_code(const std::string& path, const LintContext& context) {
  if (!context.domain)
    throw InputError({path, 0, 0}, "Code-BT code is checked against an API library: give --domain",
                     "e.g. --domain domain.json (a PDDL domain works too)");
  codebt::CodeLintResult lint = lint_code_input(path, *context.domain, context.args->code,
                                                context.task ? &*context.task : nullptr);
  LintedFile out;
  out.findings = std::move(lint.findings);
  for (auto& [file, text] : lint.sources)
    out.sources.emplace(file, std::move(text));
  return out;
}

LintedFile lint_tree(const std::string& path, const LintContext& context) {
  verify::TreeLint lint = verify::lint_tree_file(path, context.tree_options);
  return {std::move(lint.findings), std::move(lint.sources)};
}

// The seam between input kinds: one file in, its findings and texts out.
LintedFile lint_one_file(const std::string& path, const LintContext& context) {
  const std::string ext = extension_of(path);
  if (ext == ".xml") return lint_tree(path, context);
  return lint_code(path, context);
}

// Everything the files are checked against; throws InputError (exit 2) when unusable.
LintContext load_context(const LintArgs& args) {
  LintContext context;
  context.args = &args;
  // A Code-BT session file may name the domain instead of --domain.
  const std::string domain_path = !args.domain.empty() || args.code.session.empty()
                                      ? args.domain
                                      : codebt::load_session(args.code.session).domain;
  if (!args.task.empty() && domain_path.empty())
    throw InputError({args.task, 0, 0}, "--task needs --domain",
                     "the task's objects and goal are read in terms of a domain");
  if (!args.task.empty()) {
    auto loaded = domain::load_domain_and_task(domain_path, args.task, args.domain_options);
    context.domain = std::move(loaded.domain);
    context.task = std::move(loaded.task);
    context.tree_options.task = &*context.task;
  } else if (!domain_path.empty()) {
    context.domain = domain::load_domain(domain_path, args.domain_options);
  }
  if (context.domain) {
    sim::check_api_names_against_node_kinds(*context.domain, sim::NodeKindRegistry::builtin());
    sim::check_custom_nodes(*context.domain, sim::builtin_node_kinds());
    context.tree_options.domain = &*context.domain;
  }
  for (const std::string& model : args.models) {
    verify::NodeModelFile file = verify::load_node_model_file(model);
    context.tree_options.models.insert(context.tree_options.models.end(),
                                       std::make_move_iterator(file.models.begin()),
                                       std::make_move_iterator(file.models.end()));
    context.tree_options.blackboard.insert(context.tree_options.blackboard.end(),
                                           file.blackboard.begin(), file.blackboard.end());
  }
  context.tree_options.max_depth = args.max_depth;
  context.tree_options.include_roots = args.include_roots;
  context.tree_options.tamp_profile = args.profile == "tamp";
  context.tree_options.blackboard.insert(context.tree_options.blackboard.end(),
                                         args.blackboard.begin(), args.blackboard.end());
  return context;
}

// What reading the --domain file noticed (docs/rules.md, BT034 and BT035) is reported with the
// files' findings, with the lines it points into.
void add_domain_notices(const domain::Domain& domain, std::vector<Diagnostic>& findings,
                        report::SourceMap& sources) {
  for (const Diagnostic& notice : domain.notices) {
    findings.push_back(notice);
    const std::string& file = notice.begin.file;
    if (sources.count(file) != 0) continue;
    std::ifstream in(file, std::ios::binary);  // read once already, as the domain
    if (in) sources.emplace(file, std::string(std::istreambuf_iterator<char>(in), {}));
  }
}

Severity severity_named(const std::string& name) {
  if (name == "note") return Severity::note;
  if (name == "warning") return Severity::warning;
  return Severity::error;
}

std::vector<RuleInfo> rules_of_run() {
  std::vector<RuleInfo> rules = verify::tree_rules();
  rules.insert(rules.end(), verify::tamp_rules().begin(), verify::tamp_rules().end());
  for (const auto* code_rules : {&codebt::program_rules(), &codebt::response_rules()})
    rules.insert(rules.end(), code_rules->begin(), code_rules->end());
  return rules;
}

// The answer the footer asks for: the kind all the files hold; code as .py when code files of
// both kinds are mixed, and a tree when trees and code are.
report::FeedbackOptions feedback_options(const std::vector<std::string>& files) {
  AnswerKind kind = files.empty() ? AnswerKind::tree_xml : answer_kind_of_file(files.front());
  for (const std::string& file : files) {
    const AnswerKind other = answer_kind_of_file(file);
    if (other == kind) continue;
    kind = other == AnswerKind::tree_xml || kind == AnswerKind::tree_xml ? AnswerKind::tree_xml
                                                                         : AnswerKind::python_code;
  }
  const AnswerFormat& answer = answer_format(kind);
  return {std::string(answer.subject), std::string(answer.format)};
}

std::string rendered(const LintArgs& args, const std::vector<std::string>& files,
                     const std::vector<Diagnostic>& findings, const report::SourceMap& sources) {
  const std::vector<RuleInfo> rules = rules_of_run();
  const std::string base_dir = fs::current_path().generic_string();
  report::FindingsRun run;
  run.findings = &findings;
  run.sources = &sources;
  run.files = &files;
  run.rules = &rules;
  run.tool_version = kVersion;
  run.base_dir = base_dir;
  run.fail_on = severity_named(args.fail_on);
  run.feedback = feedback_options(files);
  return report::find_findings_format(args.format)->render(run);
}

// The --format choices: the registry's names.
std::vector<std::string> findings_format_names() {
  std::vector<std::string> names;
  for (const report::FindingsFormat& format : report::findings_formats())
    names.emplace_back(format.name);
  return names;
}

std::vector<std::string> rule_codes() {
  std::vector<std::string> codes;
  for (const RuleInfo& rule : rules_of_run())
    codes.push_back(rule.id);
  return codes;
}

// The command line over the configuration file (docs/ci.md): lists given on the command line
// replace the file's, models and excludes add up.
LintArgs with_config(LintArgs args) {
  std::optional<std::string> path;
  if (!args.config.empty()) {
    path = args.config;
  } else if (!args.no_config) {
    // Found from the first file's folder (a glob's fixed part for a pattern).
    std::string start = args.files.empty() ? std::string(".") : args.files.front();
    const std::size_t wild = start.find_first_of("*?[");
    if (wild != std::string::npos) start.erase(wild);
    std::error_code ec;
    fs::path folder = start.empty() ? fs::path(".") : fs::path(start);
    if (!fs::is_directory(folder, ec)) folder = folder.parent_path();
    path = find_lint_config(folder.empty() ? "." : folder.string());
  }
  if (!path) {
    if (args.fail_on.empty()) args.fail_on = "error";
    return args;
  }
  const LintConfig config = read_lint_config(*path);
  if (args.select.empty()) args.select = config.select;
  if (args.ignore.empty()) args.ignore = config.ignore;
  args.exclude.insert(args.exclude.begin(), config.exclude.begin(), config.exclude.end());
  args.models.insert(args.models.begin(), config.models.begin(), config.models.end());
  args.blackboard.insert(args.blackboard.begin(), config.blackboard.begin(),
                         config.blackboard.end());
  if (args.fail_on.empty()) args.fail_on = config.fail_on.value_or("error");
  if (!args.fail_on_verdict) args.fail_on_verdict = config.fail_on_verdict.value_or(false);
  return args;
}

// Every finding of the run, selected (--select, --ignore) and without the suppressed ones.
struct LintRun {
  std::vector<Diagnostic> findings;
  report::SourceMap sources;
  std::size_t suppressed = 0;
};

LintRun lint_files(const LintArgs& args, const LintContext& context,
                   const std::vector<std::string>& files) {
  LintRun run;
  // Feedback is for the author of the trees, who cannot change the --domain file.
  if (context.domain && args.format != "feedback")
    add_domain_notices(*context.domain, run.findings, run.sources);
  for (const std::string& file : files) {
    LintedFile linted = lint_one_file(file, context);
    run.findings.insert(run.findings.end(), std::make_move_iterator(linted.findings.begin()),
                        std::make_move_iterator(linted.findings.end()));
    run.sources.merge(linted.sources);
  }
  const RuleSelection selection{args.select, args.ignore};
  std::erase_if(run.findings, [&](const Diagnostic& d) { return !selection.reports(d.rule_id); });
  run.suppressed = drop_suppressed(run.findings, run.sources);
  return run;
}

// The rules whose findings mean the file was not read: --fix never writes over such a file.
bool unparsed_file_rule(std::string_view code) {
  return code == "BT001" || code == "CB001" || code == "CB100";
}

// --fix: makes the fixes of the findings in the linted files, each file written atomically
// (never a half-written file) and only when it was read in full; returns the fixes made.
std::size_t apply_lint_fixes(const LintRun& run, const std::vector<std::string>& files) {
  std::size_t total = 0;
  for (const std::string& file : files) {
    std::vector<const Fix*> fixes;
    bool unparsed = false;
    for (const Diagnostic& d : run.findings) {
      if (d.begin.file != file) continue;
      unparsed = unparsed || unparsed_file_rule(d.rule_id);
      if (d.fix && !d.in_code) fixes.push_back(&*d.fix);
    }
    const auto text = run.sources.find(file);
    if (unparsed || fixes.empty() || text == run.sources.end()) continue;
    std::size_t applied = 0;
    const std::string fixed = apply_fixes(text->second, file, fixes, &applied);
    if (applied == 0 || fixed == text->second) continue;
    AtomicOutputFile out(file);
    out.write(fixed);
    out.commit();
    std::cerr << "btcheck: " << file << ": " << applied << (applied == 1 ? " fix" : " fixes")
              << " made\n";
    total += applied;
  }
  return total;
}

constexpr int kMaxFixRounds = 10;

// --fail-on-verdict: a verdict other than good (BT031 above a note), or none (BT030).
bool verdict_fails(const std::vector<Diagnostic>& findings) {
  return std::any_of(findings.begin(), findings.end(), [](const Diagnostic& d) {
    return (d.rule_id == "BT031" && d.severity >= Severity::warning) || d.rule_id == "BT030";
  });
}

// --svg / --dot: needs exactly one tree file (checked before linting).
void check_picture_options(const LintArgs& args, const std::vector<std::string>& files) {
  for (const auto& [option, path] : {std::pair{"--dot", &args.dot}, {"--svg", &args.svg}}) {
    if (path->empty()) continue;
    if (*path == "-")
      throw InputError({option, 0, 0}, std::string(option) + " writes a file, not standard output",
                       std::string("give ") + option + " FILE");
    if (files.size() != 1 || extension_of(files.front()) != ".xml")
      throw InputError({option, 0, 0},
                       std::string(option) + " draws one tree file (.xml); " +
                           std::to_string(files.size()) + " file(s) given",
                       "lint the file to draw alone; Code-BT code is drawn by `btcheck simulate "
                       "--svg`");
  }
}

// The tree file drawn with its findings (docs/pictures.md). A file that cannot be read as a tree
// at all has no picture; its findings (BT001) say why.
void write_lint_pictures(const LintArgs& args, const std::string& file, const LintRun& run,
                         const RunInputs& inputs) {
  if (args.dot.empty() && args.svg.empty()) return;
  tree::ReadOptions read;
  read.lenient = true;
  read.include_roots = args.include_roots;
  std::optional<tree::TreeDocument> document;
  try {
    document = tree::load_tree_file(file, read);
  } catch (const InputError& error) {
    std::cerr << "btcheck: note: no picture written: " << to_string(error.where()) << ": "
              << error.message() << "\n";
    return;
  }
  std::vector<Diagnostic> drawn;
  for (const Diagnostic& d : run.findings)
    if (d.begin.file.empty() || std::find(document->files.begin(), document->files.end(),
                                          d.begin.file) != document->files.end())
      drawn.push_back(d);
  report::PictureOptions picture;
  picture.title = file;
  const std::string dot = report::findings_dot(*document, drawn, picture);
  if (!args.dot.empty()) write_result(args.dot, dot, inputs, "--dot");
  if (!args.svg.empty()) write_result(args.svg, report::dot_to_svg(dot), inputs, "--svg");
}

int run_lint(const LintArgs& given) {
  const LintArgs args = with_config(given);
  if (args.fail_on_verdict && args.task.empty())
    throw InputError({"--fail-on-verdict", 0, 0}, "--fail-on-verdict needs --task",
                     "the verdict is the simulator's, over the task's initial states");
  const std::vector<std::string> codes = rule_codes();
  check_selectors(args.select, codes, "--select");
  check_selectors(args.ignore, codes, "--ignore");
  std::vector<std::string> files = expand_arguments(args.files, args.exclude);
  // Every file must exist before any is linted: a typo in a CI job is exit 2, not a report.
  for (const std::string& file : files) {
    std::error_code ec;
    if (!fs::exists(file, ec))
      throw InputError({file, 0, 0}, "cannot open `" + file + "`: no such file");
    if (fs::is_directory(file, ec))
      throw InputError({file, 0, 0}, "`" + file +
                                         "` is a directory; give files or a glob such "
                                         "as `" +
                                         file + "/**/*.xml`");
  }
  LintArgs effective = args;
  std::erase_if(files, [&](const std::string& file) {
    if (!is_model_file(file)) return false;
    effective.models.push_back(file);
    return true;
  });
  if (files.empty())
    throw InputError({args.files.front(), 0, 0},
                     "nothing to lint: every file given holds only node models",
                     "give the tree files too; model files are used as --model");
  check_picture_options(args, files);
  const LintContext context = load_context(effective);
  LintRun run = lint_files(effective, context, files);
  // --fix: as ruff, again on the fixed files until nothing is left to fix (a fix may uncover
  // another: an unquoted argument in the call a fix wrapped in an `if`), at most 10 rounds.
  for (int round = 0; args.fix && round < kMaxFixRounds && apply_lint_fixes(run, files) > 0;
       ++round)
    run = lint_files(effective, context, files);
  RunInputs inputs;
  inputs.add(files);
  for (const std::string& path : {args.domain, args.task, args.code.session})
    inputs.add(path);
  inputs.add(effective.models);
  inputs.add(args.code.context);
  for (const auto& [file, text] : run.sources)
    inputs.add(file);
  if (context.domain) inputs.add(*context.domain);
  if (context.task) inputs.add(*context.task);
  write_lint_pictures(args, files.front(), run, inputs);
  write_result(args.output, rendered(args, files, run.findings, run.sources), inputs);
  const bool fails = report::exit_code_for(run.findings, severity_named(args.fail_on)) != 0 ||
                     (args.fail_on_verdict && verdict_fails(run.findings));
  return fails ? kExitNotGood : kExitGood;
}

}  // namespace

Command add_lint_command(CLI::App& app) {
  auto args = std::make_shared<LintArgs>();
  CLI::App* lint = app.add_subcommand(
      "lint", "check behaviour-tree files statically and report every finding with a rule id");
  lint->add_option("files", args->files,
                   "tree files (.xml), Code-BT code (.py) or LLM responses (.json), or globs")
      ->required();
  lint->add_option("--domain,-d", args->domain, "domain (.json or .pddl): leaves must be its APIs");
  lint->add_option("--model,-m", args->models,
                   "a file with a <TreeNodesModel> (e.g. nav2_tree_nodes.xml); repeatable")
      ->allow_extra_args(false);
  lint->add_option("--task,-t", args->task,
                   "task (.json or .pddl, needs --domain): objects exist; simulation checks");
  lint->add_option("--format,-f", args->format, "output format")
      ->check(CLI::IsMember(findings_format_names()));
  lint->add_option("--fail-on", args->fail_on,
                   "lowest severity that makes the exit code 1 (default: error)")
      ->check(CLI::IsMember({"error", "warning", "note"}));
  lint->add_flag("--fail-on-verdict", args->fail_on_verdict,
                 "with --task: exit 1 when the simulated verdict is not good");
  lint->add_option("--select", args->select,
                   "report only these rules: codes or prefixes (BT018, BT0, CB), comma-separated")
      ->delimiter(',')
      ->allow_extra_args(false);
  lint->add_option("--ignore", args->ignore, "do not report these rules: codes or prefixes")
      ->delimiter(',')
      ->allow_extra_args(false);
  lint->add_option("--exclude", args->exclude,
                   "leave out the files a glob matches that this glob matches; repeatable")
      ->allow_extra_args(false);
  lint->add_option("--blackboard", args->blackboard,
                   "blackboard entries the application sets before the first tick, "
                   "comma-separated (BT018, BT038)")
      ->delimiter(',')
      ->allow_extra_args(false);
  lint->add_flag("--fix", args->fix, "make the safe fixes in the files (atomically), then report");
  lint->add_option("--config", args->config,
                   "the configuration file (default: the nearest btcheck.toml or pyproject.toml "
                   "with [tool.btcheck] at or above the first file)");
  lint->add_flag("--no-config", args->no_config, "read no configuration file");
  lint->add_option("--output,-o", args->output, "write the report to this file, not stdout");
  lint->add_option("--svg", args->svg,
                   "draw the tree file as SVG into FILE with its findings marked on the nodes "
                   "(docs/pictures.md)");
  lint->add_option("--dot", args->dot, "write that picture as Graphviz DOT to FILE");
  add_include_root_option(*lint, args->include_roots);
  lint->add_option("--profile", args->profile,
                   "also check a structure: tamp, the TAMP paper's (rules TP001-TP005)")
      ->check(CLI::IsMember({"tamp"}));
  lint->add_option("--max-depth", args->max_depth, "nesting depth over which BT022 is reported")
      ->check(CLI::Range(1, 1000));
  add_domain_options(*lint, args->domain_options);
  add_code_input_options(*lint, args->code);
  return {lint, [args] { return run_lint(*args); }};
}

}  // namespace btcheck::cli
