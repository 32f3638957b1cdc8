#include "btcheck/check/loop.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include <fmt/format.h>

#include "btcheck/codebt/prompt.hpp"
#include "btcheck/report/diagnostics_report.hpp"

namespace btcheck::check {
namespace {

using Clock = std::chrono::steady_clock;

// What a step asks for, said once in its prompt.
std::string step_request(const std::string& step, bool has_subtasks) {
  if (step == "selection") return {};
  if (step != "main")
    return fmt::format(
        "Write the subtask function `{}` now, with its docstring. Later rounds call it.\n", step);
  return has_subtasks ? "Write the main task's function now, calling the functions written "
                        "before where they fit. Its `def` is the last one of your code.\n"
                      : "Write the whole program now: the subtask functions first, then the main "
                        "task's function, last.\n";
}

// The prompt of a round: the phase's prompt, what this step asks, and on a retry the previous
// answer with its feedback.
std::string round_prompt(const std::string& base, const std::string& request,
                         const LoopRound* previous) {
  std::string out = base;
  if (!request.empty()) out += "\n## This round\n\n" + request;
  if (previous != nullptr)
    out += "\n## Your previous answer\n\n" + previous->answer +
           (previous->answer.ends_with('\n') ? "" : "\n") + "\n## Feedback\n\n" +
           previous->feedback;
  return out;
}

// The state of a loop between rounds.
class Loop {
 public:
  Loop(const domain::DomainAndTask& task, const Generator& generate, const LoopOptions& options)
      : task_(task), generate_(generate), options_(options) {}

  LoopResult run() {
    if (!selection_step())
      return finish("phase 1 (the API selection) did not pass in " +
                    std::to_string(options_.rounds) + " rounds");
    for (const std::string& subtask : options_.subtasks)
      if (!code_step(subtask))
        return finish(
            fmt::format("subtask `{}` did not pass in {} rounds", subtask, options_.rounds));
    if (!code_step("main"))
      return finish(fmt::format("the main task did not pass in {} rounds", options_.rounds));
    result_.passed = true;
    return finish("passed");
  }

 private:
  LoopResult finish(std::string outcome) {
    result_.outcome = std::move(outcome);
    if (!result_.rounds.empty()) result_.verdict = result_.rounds.back().verdict;
    return std::move(result_);
  }

  std::string answer_name() const { return fmt::format("round{}.json", result_.rounds.size() + 1); }

  // Asks the generator, checks the answer with `check`, keeps the round; true when accepted.
  template <class Check>
  bool ask(LoopPhase phase, const std::string& step, const std::string& base, Check check) {
    const LoopRound* previous = nullptr;
    for (int attempt = 1; attempt <= options_.rounds; ++attempt) {
      LoopRound round;
      round.round = static_cast<int>(result_.rounds.size()) + 1;
      round.phase = phase;
      round.step = step;
      round.attempt = attempt;
      round.prompt = round_prompt(base, step_request(step, !options_.subtasks.empty()), previous);
      const Clock::time_point start = Clock::now();
      round.answer = generate_(round);
      check(round);
      round.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      result_.rounds.push_back(std::move(round));
      if (result_.rounds.back().accepted) return true;
      previous = &result_.rounds.back();
    }
    return false;
  }

  bool selection_step() {
    codebt::PromptOptions prompt;
    prompt.phase = codebt::PromptPhase::selection;
    prompt.task = &task_.task;
    const std::string base = codebt::render_prompt(task_.domain, prompt);
    return ask(LoopPhase::selection, "selection", base, [&](LoopRound& round) {
      const codebt::CodeFile file{answer_name(), round.answer};
      const CheckResult result =
          run_check(task_, {}, Candidate::code({file}, AnswerKind::json_selection), options_.check);
      record(round, result, file.path);
      if (!result.selection_answer) {
        round.accepted = false;
        round.verdict = "lint_error";
        round.feedback =
            fmt::format("Phase 1 asks for an API selection, not code.\nAnswer format: {}\n",
                        answer_format(AnswerKind::json_selection).format);
        return;
      }
      round.accepted = !result.has_errors();
      if (round.accepted) selection_ = codebt::selection_answer_of(file, task_.domain);
    });
  }

  bool code_step(const std::string& step) {
    codebt::PromptOptions prompt;
    prompt.task = &task_.task;
    prompt.only = selection_->selection.names();
    prompt.earlier_functions = functions_;
    const std::string base = codebt::render_prompt(task_.domain, prompt);
    const bool main = step == "main";
    return ask(LoopPhase::code, step, base, [&](LoopRound& round) {
      std::vector<codebt::CodeFile> rounds = accepted_;
      rounds.push_back({answer_name(), round.answer});
      CheckOptions options = options_.check;
      options.selection = selection_;
      options.program.report_unused_selection = main;
      if (main) {
        const CheckResult result =
            run_check(task_, {}, Candidate::code(rounds, AnswerKind::json_code), options);
        record(round, result, rounds.back().path);
        round.accepted =
            result.simulated() && result.simulation->result.verdict == sim::Verdict::good;
      } else {
        check_subtask(round, rounds, options, step);
      }
      if (round.accepted) accept(rounds.back());
    });
  }

  // A subtask is linted, not simulated (the task's goal is the main task's), and must define the
  // function asked for.
  void check_subtask(LoopRound& round, const std::vector<codebt::CodeFile>& rounds,
                     const CheckOptions& options, const std::string& step) {
    codebt::CodeLintOptions lint;
    lint.program = options.program;
    lint.program.task = &task_.task;
    lint.selection = options.selection;
    codebt::CodeLintResult result = codebt::lint_code(rounds, task_.domain, lint);
    if (result.tree && std::find(result.function_names.begin(), result.function_names.end(),
                                 step) == result.function_names.end())
      result.findings.push_back(
          codebt::subtask_not_defined(rounds.back().path, step, result.function_names));
    CheckResult checked;
    checked.answer = AnswerKind::json_code;
    checked.findings = report::sorted_findings(result.findings);
    checked.sources.insert(result.sources.begin(), result.sources.end());
    record(round, checked, rounds.back().path);
    round.accepted = !checked.has_errors();
    if (round.accepted) round.verdict = "clean";
  }

  void record(LoopRound& round, const CheckResult& result, const std::string& name) {
    round.stage = std::string(to_string(stage_of(result)));
    round.verdict = verdict_of(result);
    round.findings = result.findings;
    report::SimulationReportOptions report;
    report.tree_file = name;
    round.feedback = render(result, OutputFormat::feedback, report);
  }

  void accept(const codebt::CodeFile& file) {
    accepted_.push_back(file);
    const codebt::CodeLintResult lint = codebt::lint_code(accepted_, task_.domain, {});
    functions_ = lint.function_names;
  }

  const domain::DomainAndTask& task_;
  const Generator& generate_;
  const LoopOptions& options_;
  std::optional<codebt::SelectionAnswer> selection_;
  std::vector<codebt::CodeFile> accepted_;  // the code answers accepted so far
  std::vector<std::string> functions_;      // the functions they define
  LoopResult result_;
};

}  // namespace

std::string_view to_string(LoopPhase phase) {
  return phase == LoopPhase::selection ? "selection" : "code";
}

LoopResult run_loop(const domain::DomainAndTask& task, const Generator& generate,
                    const LoopOptions& options) {
  return Loop(task, generate, options).run();
}

nlohmann::ordered_json loop_round_json(const LoopRound& round, bool with_time) {
  nlohmann::ordered_json out;
  out["round"] = round.round;
  out["phase"] = std::string(to_string(round.phase));
  out["step"] = round.step;
  out["attempt"] = round.attempt;
  out["stage"] = round.stage;
  out["verdict"] = round.verdict;
  out["accepted"] = round.accepted;
  out["findings"] = report::diagnostics_json(round.findings);
  out["prompt"] = round.prompt;
  out["answer"] = round.answer;
  out["feedback"] = round.feedback;
  if (with_time) out["seconds"] = round.seconds;
  return out;
}

nlohmann::ordered_json loop_summary_json(const LoopResult& result) {
  nlohmann::ordered_json out;
  out["passed"] = result.passed;
  out["verdict"] = result.verdict;
  out["outcome"] = result.outcome;
  out["rounds"] = result.rounds.size();
  out["rounds_to_pass"] =
      result.passed ? nlohmann::ordered_json(result.rounds.size()) : nlohmann::ordered_json();
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const LoopRound& round : result.rounds) {
    if (steps.empty() || steps.back()["step"] != round.step)
      steps.push_back({{"step", round.step}, {"rounds", 0}, {"passed", false}});
    steps.back()["rounds"] = steps.back()["rounds"].get<int>() + 1;
    steps.back()["passed"] = round.accepted;
  }
  out["steps"] = std::move(steps);
  return out;
}

std::string render_loop_summary(const LoopResult& result) {
  std::string out;
  for (const LoopRound& round : result.rounds) {
    std::vector<std::string> codes;
    for (const Diagnostic& d : round.findings)
      if (std::find(codes.begin(), codes.end(), d.rule_id) == codes.end())
        codes.push_back(d.rule_id);
    out += fmt::format("round {:>2}  {:<9}  {:<12}  attempt {}  {:<9}  {:<11}  {}{}\n", round.round,
                       to_string(round.phase), round.step, round.attempt, round.stage,
                       round.verdict, round.accepted ? "accepted" : "sent back",
                       codes.empty() ? "" : fmt::format(" ({})", fmt::join(codes, " ")));
  }
  out +=
      result.passed
          ? fmt::format("passed in {} rounds: the code simulates good\n", result.rounds.size())
          : fmt::format("not passed after {} rounds: {}\n", result.rounds.size(), result.outcome);
  return out;
}

}  // namespace btcheck::check
