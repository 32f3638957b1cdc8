// Which findings a CI run keeps, as ruff's and clang-tidy's users know it: rule selectors
// (`--select`, `--ignore`: codes or prefixes of any catalogue), inline suppression comments
// (`<!-- btcheck: ignore BT018 -->`, `# btcheck: ignore[CB009]`), and fixes applied to a text.
// docs/ci.md documents the syntax.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck {

// Selectors are rule codes or prefixes of them ("BT018", "BT01", "BT", "CB1", "TP"), or "ALL".
// A code is reported when the longest selector that matches it is a --select one (no --select:
// every code is selected by an implicit "ALL"); on a tie --ignore wins. So `--select BT
// --ignore BT018` reports every BT rule but BT018, and `--ignore BT --select BT018` only BT018.
struct RuleSelection {
  std::vector<std::string> select;
  std::vector<std::string> ignore;

  bool reports(std::string_view code) const;
};

// Throws InputError (naming `option`) for a selector that is malformed or matches none of
// `codes`, with a did-you-mean.
void check_selectors(const std::vector<std::string>& selectors,
                     const std::vector<std::string>& codes, std::string_view option);

// The suppression comments of one file's text. XML: `<!-- btcheck: ignore BT018 BT019 -->`
// (codes separated by spaces or commas; none: every rule) suppresses those rules on the lines
// of the comment and of the start tag of the element right after it;
// `<!-- btcheck: ignore-file BT014 -->` in the whole file. Code (Python, and everything that is
// not XML): `# btcheck: ignore[CB009, CB010]` (no brackets: every rule) on its own line and, when
// the comment stands alone on its line, the next line; `# btcheck: ignore-file[CB022]`.
class Suppressions {
 public:
  enum class Syntax { xml, code };
  Suppressions(std::string_view text, Syntax syntax);

  bool suppresses(int line, std::string_view code) const;

 private:
  void add(int first_line, int last_line, const std::vector<std::string>& codes);
  // Line -> the selectors suppressed there ("" = every rule); line 0: the whole file.
  std::map<int, std::vector<std::string>> lines_;
};

// Drops the findings that a suppression comment of their file (or, for findings in code
// embedded in a JSON answer, of the code) covers; returns how many it dropped. `sources` are
// the texts the findings point into (report::SourceMap).
std::size_t drop_suppressed(std::vector<Diagnostic>& findings,
                            const std::map<std::string, std::string, std::less<>>& sources);

// Byte offset of a 1-based line and code-point column in `text` (a column one past the end of
// a line is its end); npos when the text has no such place.
std::size_t offset_of_position(std::string_view text, int line, int column);

// `text` with the edits of `fixes` made (each fix wholly or not at all: a fix whose edits
// overlap one made already, or point outside the text or into another file than `file`, is
// left out). `applied` gets the number of fixes made.
std::string apply_fixes(std::string_view text, const std::string& file,
                        const std::vector<const Fix*>& fixes, std::size_t* applied);

}  // namespace btcheck
