#include "btcheck/diagnostics/answer_format.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace btcheck {
namespace {

// The Code-BT rules every code answer must keep, restated with the format (the paper's loop
// repeats the constraints with each round of feedback).
#define BTCHECK_CODE_RULES                                                                  \
  "Python functions written with nested if / if not ... else, calling only the given APIs " \
  "and functions defined before, each path ending in return True or return False"

constexpr std::array<AnswerFormat, 4> kFormats{{
    {"Your behaviour tree",
     "reply with the whole corrected tree as one BehaviorTree.CPP XML document "
     "(<root BTCPP_format=\"4\"> ... </root>), and nothing else"},
    {"Your code", "reply with the corrected code only: " BTCHECK_CODE_RULES},
    {"Your answer",
     "answer with one JSON object only: {\"code\": \"<the Python code, \\n between lines>\"}, "
     "the code being " BTCHECK_CODE_RULES},
    {"Your selection",
     "answer with one JSON object only: {\"conditions\": [\"<condition API>\", ...], "
     "\"actions\": [\"<action API>\", ...]}, naming only APIs of the library"},
}};

#undef BTCHECK_CODE_RULES

}  // namespace

const AnswerFormat& answer_format(AnswerKind kind) {
  return kFormats[static_cast<std::size_t>(kind)];
}

AnswerKind answer_kind_of_file(std::string_view path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string extension;
  if (dot != std::string_view::npos && (slash == std::string_view::npos || dot > slash))
    extension = std::string(path.substr(dot));
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".xml") return AnswerKind::tree_xml;
  if (extension == ".py") return AnswerKind::python_code;
  return AnswerKind::json_code;
}

}  // namespace btcheck
