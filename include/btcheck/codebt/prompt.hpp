// The prompts of Code-BT's two generation phases, as text a generation loop sends to an LLM:
// phase 1 asks for an API selection, phase 2 for rule-constrained code. Each prompt has the task
// in words (description, objects, goal), the API library, and the answer format; phase 2 adds the
// paper's three constraint rules (quoted, with attribution), the rules the linter adds, a
// one-shot example and, in later rounds, the functions written before. `btcheck api --prompt`
// prints them and `btcheck loop` sends them (docs/loop.md).
#pragma once

#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"

namespace btcheck::codebt {

enum class PromptPhase { selection, code };

struct PromptOptions {
  PromptPhase phase = PromptPhase::code;
  const domain::Task* task = nullptr;  // the task in words, and objects per parameter
  // Phase 2: only these APIs (domain names; empty: all), as phase 1 selected them.
  std::vector<std::string> only;
  // Phase 2 in later rounds: the functions accepted before, which the code may call.
  std::vector<std::string> earlier_functions;
};

std::string render_prompt(const domain::Domain& domain, const PromptOptions& options);

// The task in words: its description, its objects with their types, and its goal, as PDDL and
// literal by literal in the words of the predicates' descriptions.
std::string describe_task(const domain::Domain& domain, const domain::Task& task);

// The paper's three constraint rules, verbatim, with where they are from.
const std::vector<std::string>& code_bt_constraint_rules();
std::string_view code_bt_citation();

}  // namespace btcheck::codebt
