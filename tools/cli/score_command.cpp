// `btcheck score DATASET`: score every row of a dataset (JSONL or a manifest), write one JSON
// record per row (-o), and print a summary. The library (btcheck/score/score.hpp) does the
// work; this file maps options, files, the progress bar and exit codes onto it.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/report/tree_picture.hpp"
#include "btcheck/score/score.hpp"
#include "btcheck/version.hpp"
#include "cli/cli.hpp"

namespace btcheck::cli {
namespace {

namespace fs = std::filesystem;

struct ScoreArgs {
  std::string dataset;
  std::string output;
  bool resume = false;
  int jobs = 0;
  std::string summary = "text";
  std::string summary_out;
  std::string html;  // --html FILE: the self-contained report (docs/pictures.md)
  std::vector<std::string> group_by;
  bool no_time = false;
  bool quiet = false;
  bool no_lint = false;
  bool single_initial_state = false;
  int max_ticks = 10000;
  uint64_t max_states = uint64_t{1} << 32;
  std::size_t memo_mb = 256;
};

// Rows drawn in the --html report, in dataset order; later rows are listed without a picture
// (the page stays a few tens of MB at most).
constexpr std::size_t kMaxHtmlPictures = 1000;

// A one-line bar on a terminal's stderr, redrawn at most ten times a second.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}

  void update(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    std::cerr << fmt::format("\r[{}{}] {}/{} rows · {:.1f} s", std::string(filled, '#'),
                             std::string(kWidth - filled, '.'), done, total, seconds)
              << std::flush;
    drawn_ = true;
  }

  void clear() {
    if (drawn_) std::cerr << "\r\033[K" << std::flush;
    drawn_ = false;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
};

std::string render_summary(const score::Summary& summary, const std::string& format) {
  if (format == "csv") return score::render_summary_csv(summary);
  if (format == "json") return score::render_summary_json(summary);
  if (format == "markdown") return score::render_summary_markdown(summary);
  return score::render_summary_text(summary);
}

void check_option_combinations(const ScoreArgs& args) {
  if (args.resume && (args.output.empty() || args.output == "-"))
    throw InputError({"--resume", 0, 0}, "--resume needs the output file: give -o FILE",
                     "the records already in FILE are kept and their rows skipped");
  if (args.html == "-")
    throw InputError({"--html", 0, 0}, "--html writes a file, not standard output",
                     "give --html FILE");
  if (args.output == "-" && args.summary != "none" && args.summary_out.empty())
    throw InputError({"--output", 0, 0},
                     "the records (-o -) and the summary would both go to stdout",
                     "give --summary-out FILE, or --summary none");
}

score::ScoreOptions score_options(const ScoreArgs& args) {
  score::ScoreOptions options;
  options.max_ticks = args.max_ticks;
  options.max_states = args.max_states;
  options.memo_bytes = args.memo_mb << 20;
  options.lint_trees = !args.no_lint;
  options.single_initial_state = args.single_initial_state;
  options.pictures = !args.html.empty();
  return options;
}

// Whether two output paths name one file: by identity when both exist, else by their absolute
// spelling with symbolic links resolved (an output that is not written yet).
bool same_output(const std::string& a, const std::string& b) {
  const auto first = identity_of(a), second = identity_of(b);
  if (first && second) {
    std::error_code ec;
    return *first == *second && fs::is_regular_file(a, ec);  // two writes to /dev/null harm none
  }
  std::error_code ec_a, ec_b;
  const fs::path path_a = fs::weakly_canonical(fs::absolute(a), ec_a);
  const fs::path path_b = fs::weakly_canonical(fs::absolute(b), ec_b);
  return !ec_a && !ec_b && path_a == path_b;
}

// Refuses `path` (the file of `option`) when it is one of `others`, which `other_option` writes.
void refuse_same_output(const std::string& path, std::string_view option,
                        const std::vector<std::string>& others, std::string_view other_option) {
  for (const std::string& file : others)
    if (same_output(path, file))
      throw InputError({path, 0, 0},
                       fmt::format("{} `{}` is the same file as `{}`, which {} writes: one would "
                                   "overwrite the other",
                                   option, path, file, other_option),
                       "give each output its own file");
}

// No output may replace an input (the dataset, a file a row reads) or another output.
// `inputs` is sorted.
void refuse_overwrites(const ScoreArgs& args, const score::RecordOutput& records,
                       const std::vector<std::string>& inputs) {
  for (const std::string& file : records.written_files())
    refuse_output_over_input(file, inputs, "--output");
  const bool summary_file = !args.summary_out.empty() && args.summary != "none";
  if (!args.html.empty()) {
    refuse_output_over_input(args.html, inputs, "--html");
    refuse_same_output(args.html, "--html", records.written_files(), "--output");
    if (summary_file) refuse_same_output(args.html, "--html", {args.summary_out}, "--summary-out");
  }
  if (!summary_file) return;
  refuse_output_over_input(args.summary_out, inputs, "--summary-out");
  refuse_same_output(args.summary_out, "--summary-out", records.written_files(), "--output");
}

// "`a`, `b` and 3 more": the ids a note names, a few of them.
std::string some_ids(const std::vector<std::string>& ids) {
  constexpr std::size_t kShown = 10;
  std::string text;
  for (std::size_t i = 0; i < std::min(ids.size(), kShown); ++i)
    text += fmt::format("{}`{}`", i == 0 ? "" : ", ", ids[i]);
  if (ids.size() > kShown) text += fmt::format(" and {} more", ids.size() - kShown);
  return text;
}

void note_resume(const score::ResumePlan& plan, const std::string& source) {
  if (!plan.dropped.empty())
    std::cerr << fmt::format(
        "note: `{}`: {} {} of rows no longer in the dataset left out of the output and the "
        "summary: {}\n",
        source, plan.dropped.size(), plan.dropped.size() == 1 ? "record" : "records",
        some_ids(plan.dropped));
  if (!plan.changed.empty())
    std::cerr << fmt::format(
        "note: `{}`: {} {} changed since {} scored (the row, a file it reads, or an option), "
        "scored again: {}\n",
        source, plan.changed.size(), plan.changed.size() == 1 ? "row" : "rows",
        plan.changed.size() == 1 ? "it was" : "they were", some_ids(plan.changed));
}

// The records of an earlier run that still hold, one slot per dataset row (empty: score it).
std::vector<std::optional<nlohmann::ordered_json>> resumed_records(
    const score::Dataset& dataset, const score::RecordOutput& output, const ScoreArgs& args) {
  if (!output.resumable())
    throw InputError(
        {args.output, 0, 0},
        fmt::format("--resume needs a regular file to resume into; `{}` is not one", args.output));
  const std::string source = output.resume_source();
  if (source != args.output)
    std::cerr << fmt::format("note: resuming from `{}`, left by an interrupted run\n", source);
  score::ResumePlan plan = score::plan_resume(dataset, score::read_prior_output(source).records);
  note_resume(plan, source);
  for (auto& record : plan.kept)
    if (record && args.no_time) record->erase("time_ms");
  return std::move(plan.kept);
}

// A run without --resume starts afresh, but its user may have meant to continue the last one.
void note_stale_partial(const score::RecordOutput& output, const std::string& path) {
  std::error_code ec;
  const std::string partial = score::RecordOutput::partial_path_of(path);
  if (output.resumable() && fs::exists(partial, ec))
    std::cerr << fmt::format(
        "note: replacing `{}`, left by an interrupted run (--resume would continue it)\n", partial);
}

void write_summary(const ScoreArgs& args, const score::Summary& summary,
                   const std::vector<std::string>& inputs) {
  if (args.summary == "none") return;
  const std::string text = render_summary(summary, args.summary);
  if (args.summary_out.empty()) {
    write_stdout(text);
    finish_stdout();
  } else {
    write_output_file(args.summary_out, text, inputs, "--summary-out");
  }
}

int run_score(const ScoreArgs& args) {
  score::check_group_by(args.group_by, "--group-by");
  check_option_combinations(args);
  score::Dataset dataset = score::load_dataset(args.dataset);
  score::check_group_by_rows(args.group_by, dataset, "--group-by");
  const score::ScoreOptions options = score_options(args);
  const std::vector<std::string> inputs = score::hash_inputs(dataset, options);
  score::RecordOutput output(args.output);
  refuse_overwrites(args, output, inputs);

  if (!args.resume) note_stale_partial(output, args.output);
  std::vector<std::optional<nlohmann::ordered_json>> records =
      args.resume ? resumed_records(dataset, output, args)
                  : std::vector<std::optional<nlohmann::ordered_json>>(dataset.rows.size());
  std::vector<std::string> lines(dataset.rows.size());  // the records as written, in row order
  std::vector<std::string> kept;
  std::vector<const score::DatasetRow*> todo;
  std::vector<std::size_t> todo_index;  // the dataset row of each entry of `todo`
  for (std::size_t i = 0; i < dataset.rows.size(); ++i) {
    if (records[i]) {
      lines[i] = records[i]->dump();
      kept.push_back(lines[i]);
    } else {
      todo.push_back(&dataset.rows[i]);
      todo_index.push_back(i);
    }
  }
  output.start(kept);

  const score::Scorer scorer(options);
  const int jobs = args.jobs > 0
                       ? args.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ProgressBar bar(!args.quiet && ::isatty(STDERR_FILENO) == 1);
  std::size_t emitted = 0;
  std::vector<std::string> pictures(args.html.empty() ? 0 : dataset.rows.size());
  std::size_t drawn = 0;
  score::score_rows(
      scorer, todo, jobs,
      [&](const score::RowResult& result) {
        const std::size_t row = todo_index[emitted++];
        if (!result.picture_dot.empty() && drawn < kMaxHtmlPictures) {
          try {
            pictures[row] = report::dot_to_svg(result.picture_dot);
            ++drawn;
          } catch (const InputError&) {
            // A tree too large to draw: its row is listed without a picture.
          }
        }
        records[row] = score::record_json(result, !args.no_time);
        lines[row] = records[row]->dump();
        output.append(lines[row]);
      },
      [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.clear();

  output.finish(lines);
  std::vector<nlohmann::ordered_json> in_order;
  for (auto& record : records)
    in_order.push_back(std::move(*record));
  const score::Summary summary = score::summarize(in_order, args.group_by);
  write_summary(args, summary, inputs);
  if (!args.html.empty())
    write_output_file(
        args.html,
        score::render_summary_html(summary, in_order, pictures,
                                   {.dataset = args.dataset, .version = std::string(kVersion)}),
        inputs, "--html");
  return score::summary_exit_code(summary) == 0 ? kExitGood : kExitNotGood;
}

}  // namespace

Command add_score_command(CLI::App& app) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* score = app.add_subcommand(
      "score", "score a dataset of trees (JSONL or a manifest) and summarise the verdicts");
  score->add_option("dataset", args->dataset, "JSONL file (one row per line) or JSON manifest")
      ->required();
  score->add_option("--output,-o", args->output,
                    "write one JSON record per row to FILE (- : stdout)");
  score->add_flag("--resume", args->resume,
                  "keep the records already in the -o file and score only the other rows");
  score->add_option("--jobs,-j", args->jobs, "rows scored in parallel (0: all cores)")
      ->check(CLI::Range(0, 1024));
  score->add_option("--summary", args->summary, "summary format")
      ->check(CLI::IsMember({"text", "csv", "json", "markdown", "none"}));
  score->add_option("--summary-out", args->summary_out, "write the summary to FILE, not stdout");
  score->add_option("--html", args->html,
                    "write one self-contained HTML report to FILE: the summary, charts and each "
                    "row's tree picture (docs/pictures.md)");
  score
      ->add_option("--group-by", args->group_by,
                   "group the summary by fields: meta.NAME, expected, source, domain, task")
      ->delimiter(',');
  score->add_flag("--no-time", args->no_time,
                  "leave time_ms out of the records (the output is then the same bytes every run)");
  score->add_flag("--quiet,-q", args->quiet, "no progress bar");
  score->add_flag("--no-lint", args->no_lint, "no verifier findings for tree XML rows");
  score->add_flag("--single-initial-state", args->single_initial_state,
                  "the Code-BT paper's conditions: each task's one initial state as its source "
                  "writes it (a BEHAVIOR-1K activity's :init), without added uncertainty or rows' "
                  "vary/oneof");
  score
      ->add_option("--max-ticks", args->max_ticks,
                   "tickOnce calls per run before it counts as stuck (rows may set max_ticks)")
      ->check(CLI::Range(1, 100000000));
  score->add_option("--max-states", args->max_states, "refuse rows with more initial states")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 62));
  score->add_option("--memo-mb", args->memo_mb, "memo table budget per row in MiB")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 20));
  return {score, [args] { return run_score(*args); }};
}

}  // namespace btcheck::cli
