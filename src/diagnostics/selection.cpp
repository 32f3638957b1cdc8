// RuleSelection, Suppressions and apply_fixes (btcheck/diagnostics/selection.hpp).
#include "btcheck/diagnostics/selection.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace btcheck {
namespace {

bool is_upper(char c) {
  return c >= 'A' && c <= 'Z';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// "BT018", "BT", "CB1", "TP0": capital letters, then digits.
bool well_formed_selector(std::string_view s) {
  if (s == "ALL") return true;
  std::size_t i = 0;
  while (i < s.size() && is_upper(s[i]))
    ++i;
  if (i == 0) return false;
  while (i < s.size() && is_digit(s[i]))
    ++i;
  return i == s.size();
}

bool matches(std::string_view selector, std::string_view code) {
  return selector == "ALL" || code.starts_with(selector);
}

// The length of the longest selector of `list` matching `code` ("ALL" counts as 0); -1: none.
int longest_match(const std::vector<std::string>& list, std::string_view code) {
  int best = -1;
  for (const std::string& s : list)
    if (matches(s, code)) best = std::max(best, s == "ALL" ? 0 : static_cast<int>(s.size()));
  return best;
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_space(s.back()))
    s.remove_suffix(1);
  return s;
}

// "BT018, BT019 BT02" -> its codes; "" -> {""} (every rule).
std::vector<std::string> codes_in(std::string_view list) {
  std::vector<std::string> out;
  std::string current;
  for (const char c : list) {
    if (c == ',' || is_space(c)) {
      if (!current.empty()) out.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) out.push_back(std::move(current));
  if (out.empty()) out.emplace_back();
  return out;
}

// A directive's body after "btcheck:" ("ignore BT018", "ignore-file[CB009]"): whether it is
// file-wide, and its codes; false when it is no directive.
bool parse_directive(std::string_view body, bool brackets, bool* file_wide,
                     std::vector<std::string>* codes) {
  body = trimmed(body);
  *file_wide = body.starts_with("ignore-file");
  if (!*file_wide && !body.starts_with("ignore")) return false;
  body.remove_prefix(*file_wide ? 11 : 6);
  if (brackets) {
    body = trimmed(body);
    if (body.empty()) {
      *codes = {""};
      return true;
    }
    if (body.front() != '[') return false;
    const std::size_t close = body.find(']');
    if (close == std::string_view::npos) return false;
    *codes = codes_in(body.substr(1, close - 1));
    return true;
  }
  if (!body.empty() && !is_space(body.front())) return false;  // "ignored", "ignorance"
  *codes = codes_in(body);
  return true;
}

class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  int line_of(std::size_t offset) const {
    return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), offset) -
                            starts_.begin());
  }

 private:
  std::vector<std::size_t> starts_;
};

// The end (after `>`) of the start tag at `i`, quote-aware; npos when it is none.
std::size_t start_tag_end(std::string_view text, std::size_t i) {
  if (i + 1 >= text.size() || text[i] != '<' ||
      !(std::isalpha(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '_'))
    return std::string_view::npos;
  char quote = 0;
  for (std::size_t k = i + 1; k < text.size(); ++k) {
    const char c = text[k];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return k + 1;
    }
  }
  return std::string_view::npos;
}

}  // namespace

bool RuleSelection::reports(std::string_view code) const {
  const int selected = select.empty() ? 0 : longest_match(select, code);
  const int ignored = longest_match(ignore, code);
  return selected >= 0 && selected > ignored;
}

void check_selectors(const std::vector<std::string>& selectors,
                     const std::vector<std::string>& codes, std::string_view option) {
  for (const std::string& selector : selectors) {
    const SourceLocation where{std::string(option), 0, 0};
    if (!well_formed_selector(selector))
      throw InputError(
          where, "`" + selector + "` is not a rule code or prefix" + did_you_mean(selector, codes),
          "give codes or prefixes such as BT018, BT0 or CB, separated by commas");
    if (std::none_of(codes.begin(), codes.end(),
                     [&](const std::string& code) { return matches(selector, code); }))
      throw InputError(where, "`" + selector + "` matches no rule" + did_you_mean(selector, codes),
                       "docs/rules.md lists the rules");
  }
}

Suppressions::Suppressions(std::string_view text, Syntax syntax) {
  const LineIndex index(text);
  bool file_wide = false;
  std::vector<std::string> codes;
  if (syntax == Syntax::xml) {
    for (std::size_t i = 0; (i = text.find("<!--", i)) != std::string_view::npos;) {
      const std::size_t close = text.find("-->", i + 4);
      if (close == std::string_view::npos) break;
      const std::string_view body = trimmed(text.substr(i + 4, close - i - 4));
      const std::size_t after = close + 3;
      if (body.starts_with("btcheck:") &&
          parse_directive(body.substr(8), false, &file_wide, &codes)) {
        if (file_wide) {
          add(0, 0, codes);
        } else {
          int last = index.line_of(close);
          // Alone on its line, it is about the element after it; after a tag, about its line.
          const std::size_t line_start =
              text.rfind('\n', i) == std::string_view::npos ? 0 : text.rfind('\n', i) + 1;
          std::size_t k = after;
          while (k < text.size() && is_space(text[k]))
            ++k;
          const std::size_t end = start_tag_end(text, k);
          if (trimmed(text.substr(line_start, i - line_start)).empty() &&
              end != std::string_view::npos)
            last = index.line_of(end - 1);
          add(index.line_of(i), last, codes);
        }
      }
      i = after;
    }
    return;
  }
  std::size_t line_start = 0;
  for (int line = 1; line_start <= text.size(); ++line) {
    std::size_t line_end = text.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = text.size();
    const std::string_view content = text.substr(line_start, line_end - line_start);
    for (std::size_t hash = content.find('#'); hash != std::string_view::npos;
         hash = content.find('#', hash + 1)) {
      const std::string_view body = trimmed(content.substr(hash + 1));
      if (!body.starts_with("btcheck:") ||
          !parse_directive(body.substr(8), true, &file_wide, &codes))
        continue;
      const bool alone = trimmed(content.substr(0, hash)).empty();
      if (file_wide)
        add(0, 0, codes);
      else
        add(line, alone ? line + 1 : line, codes);
      break;
    }
    line_start = line_end + 1;
  }
}

void Suppressions::add(int first_line, int last_line, const std::vector<std::string>& codes) {
  for (int line = first_line; line <= last_line; ++line) {
    std::vector<std::string>& at = lines_[line];
    at.insert(at.end(), codes.begin(), codes.end());
  }
}

bool Suppressions::suppresses(int line, std::string_view code) const {
  for (const int at : {0, line}) {
    const auto it = lines_.find(at);
    if (it == lines_.end()) continue;
    for (const std::string& selector : it->second)
      if (selector.empty() || code.starts_with(selector)) return true;
  }
  return false;
}

std::size_t drop_suppressed(std::vector<Diagnostic>& findings,
                            const std::map<std::string, std::string, std::less<>>& sources) {
  std::map<std::string, Suppressions, std::less<>> by_file;
  auto suppressions_of = [&](const std::string& file) -> const Suppressions* {
    if (const auto it = by_file.find(file); it != by_file.end()) return &it->second;
    const auto text = sources.find(file);
    if (text == sources.end()) return nullptr;
    const bool xml = file.size() >= 4 && file.ends_with(".xml");
    return &by_file
                .emplace(file, Suppressions(text->second, xml ? Suppressions::Syntax::xml
                                                              : Suppressions::Syntax::code))
                .first->second;
  };
  const std::size_t before = findings.size();
  std::erase_if(findings, [&](const Diagnostic& d) {
    const std::string& file = d.in_code ? d.in_code->source : d.begin.file;
    const int line = d.in_code ? d.in_code->line : d.begin.line;
    const Suppressions* s = suppressions_of(file);
    return s && s->suppresses(line, d.rule_id);
  });
  return before - findings.size();
}

std::size_t offset_of_position(std::string_view text, int line, int column) {
  if (line < 1 || column < 1) return std::string_view::npos;
  std::size_t i = 0;
  for (int l = 1; l < line; ++l) {
    i = text.find('\n', i);
    if (i == std::string_view::npos) return i;
    ++i;
  }
  for (int c = 1; c < column; ++c) {
    if (i >= text.size() || text[i] == '\n') return std::string_view::npos;
    ++i;
    while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80)
      ++i;
  }
  return i;
}

std::string apply_fixes(std::string_view text, const std::string& file,
                        const std::vector<const Fix*>& fixes, std::size_t* applied) {
  struct Edit {
    std::size_t begin, end;
    const std::string* replacement;
  };
  std::vector<Edit> accepted;
  *applied = 0;
  auto clash = [](const Edit& a, const Edit& b) {
    return a.begin == b.begin || (b.begin < a.end && a.begin < b.end);
  };
  for (const Fix* fix : fixes) {
    std::vector<Edit> edits;
    bool usable = !fix->edits.empty();
    for (const TextEdit& edit : fix->edits) {
      if (edit.begin.file != file || (edit.end.known() && edit.end.file != file)) usable = false;
      const std::size_t begin = offset_of_position(text, edit.begin.line, edit.begin.column);
      const std::size_t end =
          edit.end.known() ? offset_of_position(text, edit.end.line, edit.end.column) : begin;
      if (begin == std::string_view::npos || end == std::string_view::npos || end < begin)
        usable = false;
      if (!usable) break;
      edits.push_back({begin, end, &edit.replacement});
    }
    for (std::size_t i = 0; usable && i < edits.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j)
        usable = usable && !clash(edits[j], edits[i]);
      for (const Edit& a : accepted)
        usable = usable && !clash(a, edits[i]);
    }
    if (!usable) continue;
    accepted.insert(accepted.end(), edits.begin(), edits.end());
    ++*applied;
  }
  std::sort(accepted.begin(), accepted.end(),
            [](const Edit& a, const Edit& b) { return a.begin > b.begin; });
  std::string out(text);
  for (const Edit& e : accepted)
    out.replace(e.begin, e.end - e.begin, *e.replacement);
  return out;
}

}  // namespace btcheck
