// Offline scoring of a dataset of behaviour trees (`btcheck score`): a JSONL file or a JSON
// manifest whose rows each name one tree (BT XML, Code-BT code or a raw LLM response), a domain
// and a task, optionally an expected verdict and free metadata. Each row is linted and
// simulated and becomes one JSON record; the records are summarised (pass rate per group,
// confusion matrix against expected verdicts) as text, CSV, JSON or Markdown.
//
// Nothing a row holds stops a run: a row that cannot be read or scored gets the verdict `error`
// with its `file:line:col: message`. Only a dataset that is not JSON/JSONL at all (or is
// missing) is an InputError. Records and summaries are deterministic; `time_ms` is the only
// field that varies from run to run (and can be left out). The row format and the decisions
// are documented in docs/score.md.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/check/quality.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/sim/simulate.hpp"

namespace btcheck {
class AtomicOutputFile;  // btcheck/diagnostics/files.hpp
}  // namespace btcheck

namespace btcheck::score {

// The outcome of one row: the simulator's four verdicts, `lint_error` for Code-BT input whose
// code breaks the rules (it has findings and no tree, so it is not simulated), and `error` for
// a row that could not be scored at all (the row, a file it names, its domain or task, or a
// tree that cannot be read or compiled).
enum class RowVerdict : uint8_t { good, bad_logic, unreachable, stuck, lint_error, error };
constexpr int kRowVerdictCount = 6;
std::string_view to_string(RowVerdict verdict);
std::optional<RowVerdict> row_verdict_from_string(std::string_view name);
// All verdicts in report order (the order above).
const std::array<RowVerdict, kRowVerdictCount>& all_row_verdicts();

// The simulator's verdicts in the order reports and manifests list them (good, bad_logic,
// unreachable, stuck), which is not sim::Verdict's order of badness.
const std::array<sim::Verdict, sim::kVerdictCount>& sim_verdicts_in_report_order();

// Where a row's tree comes from: a file or inline text, of tree XML, Code-BT code or an LLM
// response (the keys of the row format).
enum class SourceKind : uint8_t { tree, tree_xml, code, code_text, response, response_text };
std::string_view to_string(SourceKind kind);

struct Expected {
  RowVerdict verdict = RowVerdict::good;
  // Initial states per simulator verdict, indexed by sim::Verdict.
  std::optional<std::array<uint64_t, sim::kVerdictCount>> counts;
  std::optional<std::string> reason_contains;  // in the first counterexample's reason
};

// One row as read and checked. Paths are resolved against the directory of the dataset file.
struct Row {
  std::string id;
  SourceLocation where;  // the row's first character
  SourceKind source_kind = SourceKind::tree;
  std::string source;       // the path, or the inline text
  std::string source_name;  // the file name findings use (the path, or a name for inline text)
  std::string session;      // "" when none
  std::string domain;       // "" only when the session names the domain
  std::string task;
  std::vector<domain::GroundAtom> vary;
  std::vector<std::vector<domain::GroundAtom>> oneof;
  std::optional<int> max_ticks;
  std::optional<Expected> expected;
  std::string why;
  nlohmann::ordered_json meta = nlohmann::ordered_json::object();
};

// "file:line:col: message (help: ...)": how a row's error is written in its record.
std::string error_text(const InputError& error);

// A row of the dataset: read, or not readable (then `error` says why, as file:line:col:
// message, and only `row.id` and `row.where` are set).
struct DatasetRow {
  Row row;
  std::optional<std::string> error;
  // A hash of the row as written (its JSONL line; a manifest row's JSON): part of input_hash.
  std::uint64_t text_hash = 0;
  // What the row's record depends on (see hash_inputs); empty until hash_inputs has run.
  std::string input_hash;
};

struct Dataset {
  enum class Format { jsonl, manifest };
  std::string file;
  Format format = Format::jsonl;
  std::vector<DatasetRow> rows;
};

// A file whose first non-blank character is `[` is a manifest (one JSON array of rows), `{` a
// JSONL file (one row per line; blank lines are skipped). Anything else, a missing or empty
// file (or one over kMaxDatasetBytes), a manifest that is not valid JSON, JSONL whose objects
// are each spread over several lines (pretty-printed), or no rows at all is an InputError. A
// bad row is not: it becomes a DatasetRow with an error. Duplicate ids: the later rows are
// errors.
inline constexpr std::size_t kMaxDatasetBytes = std::size_t{1} << 30;
Dataset load_dataset(const std::string& path);
Dataset parse_dataset(const std::string& text, const std::string& file);

// A JSONL dataset's rows one by one, for scoring a slice of a dataset elsewhere (the Python
// package's Dask scoring, docs/scale-out.md): the lines that hold rows (not blank), numbered from
// 1, without their line ends; and the row parse_dataset() reads from one of them, less the
// duplicate-id check, which needs every row. `text` without a byte order mark.
struct DatasetLine {
  int number = 0;
  std::string text;
};
std::vector<DatasetLine> jsonl_lines(std::string_view text);
DatasetRow parse_dataset_line(const std::string& file, const DatasetLine& line);

struct ScoreOptions {
  int max_ticks = 10000;  // per run, unless the row sets `max_ticks`
  uint64_t max_states = uint64_t{1} << 32;
  std::size_t memo_bytes = std::size_t{256} << 20;  // per row (rows run in parallel)
  bool lint_trees = true;  // verifier findings (btcheck lint with the domain) on XML rows
  // The paper's conditions (DomainOptions::single_initial_state); rows' `vary` and `oneof` are
  // left out too.
  bool single_initial_state = false;
  // Each simulated row's tree picture as DOT text (RowResult::picture_dot), for the HTML report.
  bool pictures = false;
};

struct RowResult {
  std::string id;
  RowVerdict verdict = RowVerdict::error;
  bool simulated = false;  // counts, initial_states and reasons are meaningful
  std::array<uint64_t, sim::kVerdictCount> counts{};
  uint64_t initial_states = 0;
  std::vector<std::string> reasons;            // counterexample reasons, worst verdict first
  std::optional<check::QualityScore> quality;  // when simulated (check/quality.hpp)
  std::vector<Diagnostic> findings;  // lint findings (Code-BT linter or tree verifier), sorted
  std::string error;                 // file:line:col: message, for `error`
  std::optional<Expected> expected;
  std::optional<bool> match;  // empty when no expectation; false for an unreadable row
  std::string mismatch;       // why it does not match
  std::optional<SourceKind> source_kind;
  std::string domain, task;
  nlohmann::ordered_json meta = nlohmann::ordered_json::object();
  std::string input_hash;  // the row's (DatasetRow::input_hash)
  double time_ms = 0;
  // With ScoreOptions::pictures, a simulated row's tree (report::simulation_dot); else empty.
  // Not part of the record.
  std::string picture_dot;
};

// Sets every row's input_hash, the key --resume matches earlier records by (with the id): a
// hash of the row as written, where it is (its records' messages name its line), the options
// that change records (max_ticks, max_states, lint_trees; not memo_bytes, which changes only
// the speed), and the path and content of every file the row reads: its tree, code or
// response file, its session and the rounds that lists, its domain (or the session's), its
// task and the BDDL activity a task overlay names. A file that cannot be read counts by its
// error, so that its appearing later changes the hash. Returns the dataset file and every such
// file, each once, sorted: the run's inputs, which no output may overwrite.
std::vector<std::string> hash_inputs(Dataset& dataset, const ScoreOptions& options);

class TaskCache;  // defined in src/score/scorer.cpp

// Scores rows. Loaded domains and tasks are cached by (domain, task) path pair and shared by
// every row that names them (loaded once, also when rows run in parallel; a load error is the
// `error` of every row using the pair). score() is thread-safe and never throws.
class Scorer {
 public:
  explicit Scorer(ScoreOptions options = {});
  ~Scorer();
  Scorer(const Scorer&) = delete;
  Scorer& operator=(const Scorer&) = delete;

  RowResult score(const DatasetRow& row) const;

 private:
  ScoreOptions options_;
  std::unique_ptr<TaskCache> cache_;
};

// Scores `rows` on `jobs` worker threads (each row simulated single-threaded) and hands the
// results to `emit` in input order, on the calling thread, as soon as each one and all before
// it are done. `progress(done, total)` is called on the calling thread as rows finish.
void score_rows(const Scorer& scorer, const std::vector<const DatasetRow*>& rows, int jobs,
                const std::function<void(const RowResult&)>& emit,
                const std::function<void(std::size_t, std::size_t)>& progress = {});

// The output record of a row (one JSON line): id, verdict, counts, initial_states, reasons,
// findings, error, expected, match, mismatch, source, domain, task, meta, input_hash and
// (with_time) time_ms. Every key is always present (null when it does not apply).
nlohmann::ordered_json record_json(const RowResult& result, bool with_time);

// An earlier run's output, for --resume: its records and the byte length of the complete
// lines (a last line without its newline was torn by an interrupted run and is not counted).
// A missing file is an empty output; a complete line that is not a record is an InputError.
struct PriorOutput {
  std::vector<nlohmann::ordered_json> records;
  std::uintmax_t complete_bytes = 0;
};
PriorOutput read_prior_output(const std::string& path);

// What a resumed run keeps of an earlier output: a record is kept when a row of the dataset has
// its id and its input_hash (the row and every file it reads are as they were), and that row is
// not scored again. Every other row is scored; every other record is dropped.
struct ResumePlan {
  std::vector<std::optional<nlohmann::ordered_json>> kept;  // one per dataset row
  std::vector<std::string> changed;  // rows with a record of their id that is out of date
  std::vector<std::string> dropped;  // records whose id no row of the dataset has
};
ResumePlan plan_resume(const Dataset& dataset, std::vector<nlohmann::ordered_json> records);

// Where a run's records go: nowhere (""), stdout ("-"), straight into a device or pipe, or a
// file. A file is never written in place: the records stream into `FILE.partial` beside it,
// each written through (flushed) as it comes, and when the run completes FILE is replaced
// atomically by all records in dataset order and the partial file removed. A killed run
// leaves FILE as it was and the partial file with every record finished so far, which
// --resume continues from. Write errors are InputErrors naming the file.
class RecordOutput {
 public:
  explicit RecordOutput(std::string path);
  ~RecordOutput();
  RecordOutput(const RecordOutput&) = delete;
  RecordOutput& operator=(const RecordOutput&) = delete;

  static std::string partial_path_of(const std::string& path);
  bool resumable() const { return kind_ == Kind::file; }
  // The files a run writes (the output and its partial file), for refusing one that is an input.
  std::vector<std::string> written_files() const;
  // What --resume reads: the partial file of an interrupted run when there is one, else FILE.
  std::string resume_source() const;

  // Starts the stream with `kept` (lines of an earlier run): the partial file is replaced
  // atomically by them, so that an interruption never loses a kept record.
  void start(const std::vector<std::string>& kept);
  void append(const std::string& line);
  // `lines`: every record of the run in dataset order (what a file is replaced with).
  void finish(const std::vector<std::string>& lines);

 private:
  enum class Kind : uint8_t { none, standard_output, stream, file };
  void write_partial(std::string_view bytes);

  std::string path_;
  Kind kind_ = Kind::none;
  int partial_fd_ = -1;
  std::unique_ptr<AtomicOutputFile> stream_;  // Kind::stream
};

// Summary over records (as record_json writes them, also those of an earlier run).
struct VerdictCounts {
  uint64_t rows = 0;
  std::array<uint64_t, kRowVerdictCount> by_verdict{};
  uint64_t scored = 0;                         // rows with a quality score (the simulated ones)
  double quality_sum = 0;                      // their quality totals
  double pass_rate() const;                    // share of `good`; 0 for no rows
  std::optional<double> mean_quality() const;  // none when no row was scored
};

struct SummaryGroup {
  std::vector<std::string> key;  // one value per group-by field ("(none)" when missing)
  VerdictCounts counts;
};

struct Mismatch {
  std::string id;
  std::string detail;  // "expected stuck, got bad_logic", ...
};

struct Summary {
  std::vector<std::string> group_by;
  std::vector<SummaryGroup> groups;  // sorted by key; empty without group-by
  VerdictCounts total;
  // confusion[expected][actual], over rows with an expected verdict.
  std::array<std::array<uint64_t, kRowVerdictCount>, kRowVerdictCount> confusion{};
  uint64_t with_expected = 0;
  uint64_t verdict_matches = 0;      // actual verdict == expected verdict
  uint64_t full_matches = 0;         // and counts and reason as expected
  std::vector<Mismatch> mismatches;  // rows whose `match` is false, in record order
};

// The group-by fields: `meta.NAME`, `expected`, `source`, `domain`, `task`. Anything else is an
// InputError at `option` with a did-you-mean.
void check_group_by(const std::vector<std::string>& fields, const std::string& option);
// Refuses a `meta.NAME` field that no readable row of `dataset` has, with a did-you-mean over
// the rows' own meta keys: a misspelt field would put every row in `(none)` without a word.
void check_group_by_rows(const std::vector<std::string>& fields, const Dataset& dataset,
                         const std::string& option);
Summary summarize(const std::vector<nlohmann::ordered_json>& records,
                  const std::vector<std::string>& group_by);

std::string render_summary_text(const Summary& summary);
std::string render_summary_csv(const Summary& summary);
std::string render_summary_json(const Summary& summary);
std::string render_summary_markdown(const Summary& summary);

// One self-contained HTML page (docs/pictures.md): the headline, the summary table, the pass
// rate per group as an inline SVG bar chart, the confusion matrix as an inline SVG heat map, the
// mismatches, one table row per record (verdict, expected, reason) linked to its tree picture,
// and the pictures. `records` are as record_json writes them, in dataset order; `pictures[i]`
// is record i's SVG (report::dot_to_svg of RowResult::picture_dot) or empty (no picture).
// No script, style sheet, font or image is fetched from anywhere.
struct HtmlReportOptions {
  std::string dataset;  // the dataset file, as given
  std::string version;  // btcheck's, for the page's footer
};
std::string render_summary_html(const Summary& summary,
                                const std::vector<nlohmann::ordered_json>& records,
                                const std::vector<std::string>& pictures,
                                const HtmlReportOptions& options);

// 0 when every record with an expectation matched it (or none had one), else 1.
int summary_exit_code(const Summary& summary);

}  // namespace btcheck::score
