// Generated Code-BT programs of a given size, for the scaling test and the benchmark: the shapes
// that once made linting quadratic in the code's size (docs/codebt.md, "Size").
#pragma once

#include <string>
#include <string_view>

namespace btcheck::codebt::testing {

enum class LongCode {
  bare_calls,  // one function of `lines` bare calls: a CB004 finding, quoting its call, each
  and_chain,   // one `if` testing `lines` calls joined by `and` (--allow-and-or): a valid tree
  one_line,    // one `if` whose test is `lines` non-ASCII calls joined by `and`, on one line
  typos,       // functions of six lines, each calling an unknown name close to the one before
};

inline std::string long_code(LongCode shape, int lines) {
  std::string code;
  const auto repeat = [&](std::string_view piece, int times) {
    for (int i = 0; i < times; ++i)
      code += piece;
  };
  switch (shape) {
    case LongCode::bare_calls:
      code = "def fetch():\n    \"\"\"Many steps, none tested.\"\"\"\n";
      repeat("    go_to(\"table\")\n", lines);
      code += "    return True\n";
      break;
    case LongCode::and_chain:
      code = "def fetch():\n    \"\"\"One long test.\"\"\"\n    if (go_to(\"table\")\n";
      repeat("            and is_at(\"table\")\n", lines);
      code += "            ):\n        return True\n    else:\n        return False\n";
      break;
    case LongCode::one_line:
      code = "def fetch():\n    \"\"\"One long line.\"\"\"\n    if go_to(\"table\")";
      repeat(" and is_at(\"t\xc3\xa9\")", lines);
      code += ":\n        return True\n    else:\n        return False\n";
      break;
    case LongCode::typos:
      code = "def f0():\n    \"\"\"The first.\"\"\"\n    return True\n";
      for (int i = 1; i < lines / 6; ++i)
        code += "def f" + std::to_string(i) + "():\n    \"\"\"Next.\"\"\"\n    if f" +
                std::to_string(i - 1) +
                "x():\n        return True\n    else:\n        return False\n";
      break;
  }
  return code;
}

}  // namespace btcheck::codebt::testing
