// Code-BT's generation loop (the paper's Sec. 3 and 4), driven by any generator: phase 1 asks
// for an API selection, phase 2 for rule-constrained code (one step per subtask, then the main
// task), and every answer is checked with run_check(). An answer with findings goes back with
// its feedback until it is clean or the step's rounds are spent (3 by default, as in the paper);
// the last step's clean code is simulated, and a counterexample goes back as a further round.
// `btcheck loop` runs it with a command as the generator; the Python bindings can pass a
// callable. docs/loop.md describes the prompts, the steps and the log.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/check/check.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::check {

enum class LoopPhase { selection, code };
std::string_view to_string(LoopPhase phase);

// What the generator is asked, and what came of its answer.
struct LoopRound {
  int round = 0;  // from 1, over the whole loop
  LoopPhase phase = LoopPhase::selection;
  std::string step;  // "selection", a subtask's function name, or "main"
  int attempt = 0;   // from 1, within the step
  std::string prompt;
  std::string answer;
  std::string stage;    // as `btcheck check` says it: format, syntax, rules, simulate, selection
  std::string verdict;  // lint_error, selected, clean (a subtask), or the simulated verdict
  std::vector<Diagnostic> findings;
  std::string feedback;  // what the next round's prompt carries ("" when accepted)
  bool accepted = false;
  double seconds = 0;  // the generator's time and the check's
};

struct LoopOptions {
  int rounds = 3;  // attempts per step
  // Phase 2's subtasks, written in this order, each as its own step before the main task; empty:
  // the whole program in one step.
  std::vector<std::string> subtasks;
  CheckOptions check;  // the simulation's options (its selection is set by the loop)
};

struct LoopResult {
  std::vector<LoopRound> rounds;
  bool passed = false;  // the main task's code was simulated good
  std::string verdict;  // the last round's
  // Why the loop ended: "passed", or which step spent its rounds.
  std::string outcome;
};

// Gets the answer to `round.prompt`. Throws InputError when no answer can be had (the
// generator failed); the loop stops with it.
using Generator = std::function<std::string(const LoopRound& round)>;

LoopResult run_loop(const domain::DomainAndTask& task, const Generator& generate,
                    const LoopOptions& options = {});

// One JSONL record of the log; `with_time` adds `seconds`.
nlohmann::ordered_json loop_round_json(const LoopRound& round, bool with_time);
// The outcome: passed, verdict, rounds to pass (null when not passed), rounds per step.
nlohmann::ordered_json loop_summary_json(const LoopResult& result);
std::string render_loop_summary(const LoopResult& result);

}  // namespace btcheck::check
