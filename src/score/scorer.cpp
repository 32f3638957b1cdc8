// Scoring rows: load (cached) domain and task, read or lint-and-convert the tree, simulate it,
// compare with the expectation; the worker pool that keeps the output in input order; and the
// output record.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <thread>

#include <fmt/format.h>

#include "btcheck/check/check.hpp"
#include "btcheck/codebt/lint.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/tree_picture.hpp"
#include "btcheck/score/score.hpp"

namespace btcheck::score {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The simulator's verdicts in the order reports list them (as the fixture manifests do), which
// is not sim::Verdict's order of badness.
constexpr std::array<sim::Verdict, sim::kVerdictCount> kSimVerdictsInReportOrder{
    sim::Verdict::good, sim::Verdict::bad_logic, sim::Verdict::unreachable, sim::Verdict::stuck};

RowVerdict row_verdict_of(sim::Verdict verdict) {
  switch (verdict) {
    case sim::Verdict::good:
      return RowVerdict::good;
    case sim::Verdict::unreachable:
      return RowVerdict::unreachable;
    case sim::Verdict::stuck:
      return RowVerdict::stuck;
    case sim::Verdict::bad_logic:
      break;
  }
  return RowVerdict::bad_logic;
}

Json counts_json(const std::array<uint64_t, sim::kVerdictCount>& counts) {
  Json out = Json::object();
  for (sim::Verdict v : kSimVerdictsInReportOrder)
    out[std::string(sim::to_string(v))] = counts[static_cast<std::size_t>(v)];
  return out;
}

constexpr std::array<RowVerdict, kRowVerdictCount> kRowVerdicts{
    RowVerdict::good,  RowVerdict::bad_logic,  RowVerdict::unreachable,
    RowVerdict::stuck, RowVerdict::lint_error, RowVerdict::error};

// A row's failure to be scored, carried out of the scoring steps.
struct RowFailure {
  std::string message;
};

// A file a row names must exist: its absence is the dataset's fault (`error`), which the
// readers would otherwise report like a defect of the tree itself.
void require_file(const std::string& path, std::string_view what, const Row& row) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw RowFailure{fmt::format("{}: cannot open the {} `{}`: {}", to_string(row.where), what,
                                 path,
                                 fs::exists(path, ec) ? "not a regular file" : "no such file")};
}

std::string counts_text(const std::array<uint64_t, sim::kVerdictCount>& counts) {
  std::string text;
  for (sim::Verdict v : kSimVerdictsInReportOrder)
    text += fmt::format("{}{} {}", text.empty() ? "" : " · ", sim::to_string(v),
                        counts[static_cast<std::size_t>(v)]);
  return text;
}

void judge(RowResult& result) {
  if (!result.expected) return;
  const Expected& want = *result.expected;
  if (result.verdict != want.verdict) {
    result.mismatch =
        fmt::format("expected {}, got {}", to_string(want.verdict), to_string(result.verdict));
    if (result.verdict == RowVerdict::error) result.mismatch += ": " + result.error;
  } else if (want.counts && *want.counts != result.counts) {
    result.mismatch = fmt::format("expected counts {}, got {}", counts_text(*want.counts),
                                  counts_text(result.counts));
  } else if (want.reason_contains &&
             (result.reasons.empty() ||
              result.reasons.front().find(*want.reason_contains) == std::string::npos)) {
    result.mismatch =
        fmt::format("expected the reason to contain `{}`, got `{}`", *want.reason_contains,
                    result.reasons.empty() ? "" : result.reasons.front());
  }
  result.match = result.mismatch.empty();
}

codebt::CodeFile candidate_code(const Row& row) {
  if (row.source_kind == SourceKind::code_text || row.source_kind == SourceKind::response_text)
    return {row.source_name, row.source};
  require_file(row.source, row.source_kind == SourceKind::code ? "code file" : "response file",
               row);
  return codebt::read_code_file(row.source);
}

}  // namespace

std::string error_text(const InputError& e) {
  std::string text = to_string(e.where()) + ": " + e.message();
  if (!e.help().empty()) text += " (help: " + e.help() + ")";
  return text;
}

std::string_view to_string(RowVerdict verdict) {
  switch (verdict) {
    case RowVerdict::good:
      return "good";
    case RowVerdict::bad_logic:
      return "bad_logic";
    case RowVerdict::unreachable:
      return "unreachable";
    case RowVerdict::stuck:
      return "stuck";
    case RowVerdict::lint_error:
      return "lint_error";
    case RowVerdict::error:
      break;
  }
  return "error";
}

std::optional<RowVerdict> row_verdict_from_string(std::string_view name) {
  for (RowVerdict v : kRowVerdicts)
    if (to_string(v) == name) return v;
  return std::nullopt;
}

const std::array<RowVerdict, kRowVerdictCount>& all_row_verdicts() {
  return kRowVerdicts;
}

const std::array<sim::Verdict, sim::kVerdictCount>& sim_verdicts_in_report_order() {
  return kSimVerdictsInReportOrder;
}

std::string_view to_string(SourceKind kind) {
  switch (kind) {
    case SourceKind::tree:
      return "tree";
    case SourceKind::tree_xml:
      return "tree_xml";
    case SourceKind::code:
      return "code";
    case SourceKind::code_text:
      return "code_text";
    case SourceKind::response:
      return "response";
    case SourceKind::response_text:
      break;
  }
  return "response_text";
}

// Domain and task per (domain, task) path pair, loaded by the first row that needs them while
// rows that need the same pair wait for it; other pairs load in parallel.
class TaskCache {
 public:
  struct Slot {
    std::once_flag once;
    std::shared_ptr<const domain::DomainAndTask> loaded;
    std::string error;
    std::once_flag plan_once;  // the shortest plan, for the quality score: once per task
    std::optional<std::size_t> shortest_plan;
  };

  explicit TaskCache(domain::DomainOptions options) : options(std::move(options)) {}

  std::shared_ptr<const domain::DomainAndTask> get(const std::string& domain_path,
                                                   const std::string& task_path) {
    std::shared_ptr<Slot> slot;
    {
      const std::lock_guard lock(mutex);
      std::shared_ptr<Slot>& entry = slots[{domain_path, task_path}];
      if (!entry) entry = std::make_shared<Slot>();
      slot = entry;
    }
    std::call_once(slot->once, [&] {
      try {
        slot->loaded = std::make_shared<const domain::DomainAndTask>(
            domain::load_domain_and_task(domain_path, task_path, options));
      } catch (const InputError& e) {
        slot->error = error_text(e);
      } catch (const std::bad_alloc&) {
        slot->error = fmt::format("{}: out of memory while loading the task", task_path);
      } catch (const std::exception& e) {
        slot->error = fmt::format("{}: internal error while loading: {}", task_path, e.what());
      }
    });
    if (!slot->loaded) throw RowFailure{slot->error};
    return slot->loaded;
  }

  // The task's shortest plan (check::shortest_plan_length), planned by the first row that asks.
  std::optional<std::size_t> shortest_plan(const std::string& domain_path,
                                           const std::string& task_path) {
    std::shared_ptr<Slot> slot;
    {
      const std::lock_guard lock(mutex);
      slot = slots.at({domain_path, task_path});
    }
    std::call_once(slot->plan_once,
                   [&] { slot->shortest_plan = check::shortest_plan_length(*slot->loaded); });
    return slot->shortest_plan;
  }

 private:
  const domain::DomainOptions options;
  std::mutex mutex;
  std::map<std::pair<std::string, std::string>, std::shared_ptr<Slot>> slots;
};

Scorer::Scorer(ScoreOptions options)
    : options_(options),
      cache_(std::make_unique<TaskCache>(domain::DomainOptions{
          .annotates = {}, .single_initial_state = options.single_initial_state})) {}
Scorer::~Scorer() = default;

namespace {

// The steps of scoring one readable row; failures are thrown (RowFailure or InputError).
void score_readable(const Row& row, const ScoreOptions& options, TaskCache& cache,
                    RowResult& result) {
  std::string domain_path = row.domain;
  std::vector<std::string> earlier_rounds;
  if (!row.session.empty()) {
    require_file(row.session, "session file", row);
    codebt::Session session = codebt::load_session(row.session);
    if (domain_path.empty()) domain_path = session.domain;
    if (domain_path.empty())
      throw RowFailure{fmt::format("{}: the row has no `domain` and its session `{}` names none",
                                   to_string(row.where), row.session)};
    earlier_rounds = std::move(session.rounds);
  }
  const std::shared_ptr<const domain::DomainAndTask> loaded = cache.get(domain_path, row.task);
  check::Scenario scenario{row.vary, row.oneof};
  if (options.single_initial_state) scenario = {};
  check::Candidate candidate;
  if (row.source_kind == SourceKind::tree || row.source_kind == SourceKind::tree_xml) {
    if (row.source_kind == SourceKind::tree_xml) {
      candidate = check::Candidate::tree_text(row.source, row.source_name);
    } else {
      require_file(row.source, "tree file", row);
      candidate = check::Candidate::tree_file(row.source);
    }
  } else {
    std::vector<codebt::CodeFile> rounds;
    for (const std::string& file : earlier_rounds)
      rounds.push_back(codebt::read_code_file(file));
    rounds.push_back(candidate_code(row));
    const bool raw =
        row.source_kind == SourceKind::code || row.source_kind == SourceKind::code_text;
    candidate = check::Candidate::code(std::move(rounds),
                                       raw ? AnswerKind::python_code : AnswerKind::json_code);
  }
  check::CheckOptions check_options;
  check_options.lint_trees = options.lint_trees;
  check_options.simulation.max_ticks = row.max_ticks.value_or(options.max_ticks);
  check_options.simulation.max_states = options.max_states;
  check_options.simulation.memo_bytes = options.memo_bytes;
  check_options.simulation.threads = 1;  // rows run in parallel instead
  check_options.quality = true;
  check_options.shortest_plan = [&] { return cache.shortest_plan(domain_path, row.task); };
  check::CheckResult checked = check::run_check(*loaded, scenario, candidate, check_options);
  result.findings = std::move(checked.findings);
  result.quality = std::move(checked.quality);
  if (!checked.simulated()) {
    result.verdict = RowVerdict::lint_error;
    return;
  }
  const sim::SimulationResult& simulated = checked.simulation->result;
  result.verdict = row_verdict_of(simulated.verdict);
  result.simulated = true;
  result.counts = simulated.counts;
  result.initial_states = simulated.initial_states;
  for (const sim::Counterexample& cx : simulated.counterexamples)
    result.reasons.push_back(cx.reason);
  // A tree too large to draw gets no picture (its DOT text would only be refused).
  if (options.pictures && checked.simulation->compiled.nodes.size() <= report::kMaxPictureNodes) {
    report::PictureOptions picture;
    picture.title = row.id;
    result.picture_dot = report::simulation_dot(checked.simulation->compiled, simulated, picture);
  }
}

}  // namespace

RowResult Scorer::score(const DatasetRow& entry) const {
  const auto start = std::chrono::steady_clock::now();
  const Row& row = entry.row;
  RowResult result;
  result.id = row.id;
  result.input_hash = entry.input_hash;
  if (entry.error) {
    // Its expectation is unknown, so it cannot count as met: a broken row never passes.
    result.error = *entry.error;
    result.match = false;
    result.mismatch = "the row cannot be read: " + result.error;
  } else {
    result.expected = row.expected;
    result.source_kind = row.source_kind;
    result.domain = row.domain;
    result.task = row.task;
    result.meta = row.meta;
    try {
      score_readable(row, options_, *cache_, result);
    } catch (const RowFailure& failure) {
      result.error = failure.message;
    } catch (const InputError& e) {
      result.error = error_text(e);
    } catch (const std::bad_alloc&) {
      result.error = fmt::format("{}: out of memory", to_string(row.where));
    } catch (const std::exception& e) {
      result.error = fmt::format("{}: internal error: {}", to_string(row.where), e.what());
    }
    if (!result.error.empty()) {
      result.verdict = RowVerdict::error;
      result.simulated = false;
      result.counts = {};
      result.initial_states = 0;
      result.reasons.clear();
    }
    judge(result);
  }
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void score_rows(const Scorer& scorer, const std::vector<const DatasetRow*>& rows, int jobs,
                const std::function<void(const RowResult&)>& emit,
                const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t total = rows.size();
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(jobs > 0 ? jobs : 1, total));
  std::vector<std::optional<RowResult>> results(total);
  std::mutex mutex;
  std::condition_variable finished;
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  auto work = [&] {
    for (std::size_t i = next++; i < total; i = next++) {
      RowResult result = scorer.score(*rows[i]);
      const std::lock_guard lock(mutex);
      results[i] = std::move(result);
      ++done;
      finished.notify_one();
    }
  };
  std::vector<std::jthread> pool;
  for (std::size_t w = 1; w < workers; ++w)
    pool.emplace_back(work);
  if (workers == 1) {
    work();  // on the calling thread: no pool for a single job
  }
  std::size_t emitted = 0;
  std::size_t reported = 0;
  while (emitted < total) {
    std::unique_lock lock(mutex);
    if (workers > 1)
      finished.wait(lock, [&] { return results[emitted].has_value() || done > reported; });
    const std::size_t now_done = done;
    std::vector<RowResult> ready;
    while (emitted < total && results[emitted]) {
      ready.push_back(std::move(*results[emitted]));
      results[emitted].reset();
      ++emitted;
    }
    lock.unlock();
    try {
      for (const RowResult& result : ready)
        emit(result);
    } catch (...) {
      next = total;  // the workers take no new row; the pool joins on the way out
      throw;
    }
    if (progress && now_done != reported) progress(now_done, total);
    reported = now_done;
  }
}

Json record_json(const RowResult& result, bool with_time) {
  Json record;
  record["id"] = result.id;
  record["verdict"] = to_string(result.verdict);
  if (result.simulated) {
    record["counts"] = counts_json(result.counts);
    record["initial_states"] = result.initial_states;
    record["reasons"] = result.reasons;
  } else {
    record["counts"] = nullptr;
    record["initial_states"] = nullptr;
    record["reasons"] = nullptr;
  }
  Json findings = Json::array();
  for (const Diagnostic& d : result.findings)
    findings.push_back(Json{{"rule", d.rule_id},
                            {"severity", to_string(d.severity)},
                            {"file", d.begin.file},
                            {"line", d.begin.line},
                            {"col", d.begin.column},
                            {"message", d.message}});
  record["findings"] = findings;
  record["quality"] = result.quality ? Json(check::quality_json(*result.quality)) : Json(nullptr);
  record["error"] = result.error.empty() ? Json(nullptr) : Json(result.error);
  if (result.expected) {
    Json expected{{"verdict", to_string(result.expected->verdict)}};
    if (result.expected->counts) expected["counts"] = counts_json(*result.expected->counts);
    if (result.expected->reason_contains)
      expected["reason_contains"] = *result.expected->reason_contains;
    record["expected"] = expected;
  } else {
    record["expected"] = nullptr;
  }
  record["match"] = result.match ? Json(*result.match) : Json(nullptr);
  record["mismatch"] = result.mismatch.empty() ? Json(nullptr) : Json(result.mismatch);
  record["source"] = result.source_kind ? Json(to_string(*result.source_kind)) : Json(nullptr);
  record["domain"] = result.domain.empty() ? Json(nullptr) : Json(result.domain);
  record["task"] = result.task.empty() ? Json(nullptr) : Json(result.task);
  record["meta"] = result.meta;
  record["input_hash"] = result.input_hash.empty() ? Json(nullptr) : Json(result.input_hash);
  if (with_time) record["time_ms"] = std::round(result.time_ms * 1000.0) / 1000.0;
  return record;
}

}  // namespace btcheck::score
