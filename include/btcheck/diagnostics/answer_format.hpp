// What an LLM's next answer must look like, worded once. Every feedback that restates the
// answer format (lint's and simulate's footers, the response rules' help) reads it from here,
// so the advice a model gets never contradicts itself between a finding and the footer.
#pragma once

#include <string_view>

namespace btcheck {

enum class AnswerKind {
  tree_xml,       // a BehaviorTree.CPP XML document
  python_code,    // Code-BT code as a raw .py file
  json_code,      // Code-BT code inside a JSON answer, {"code": "..."} (phase 2)
  json_selection  // an API selection, {"conditions": [...], "actions": [...]} (phase 1)
};

struct AnswerFormat {
  std::string_view subject;  // what the feedback talks about: "Your code"
  std::string_view format;   // what to reply with: "reply with ..."
};

const AnswerFormat& answer_format(AnswerKind kind);

// The kind of answer a file given on the command line holds: .xml is a tree, .py code, anything
// else a JSON answer holding code.
AnswerKind answer_kind_of_file(std::string_view path);

}  // namespace btcheck
