#include "btcheck/diagnostics/diagnostics.hpp"

#include <algorithm>
#include <cctype>

namespace btcheck {

std::string code_source_name(std::string_view file) {
  return std::string(file) + "#code";
}

std::string to_string(const SourceLocation& where) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    out += ':' + std::to_string(where.line);
    if (where.column > 0) out += ':' + std::to_string(where.column);
  }
  return out;
}

std::string_view to_string(Severity severity) {
  switch (severity) {
    case Severity::note:
      return "note";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
  }
  return "error";
}

InputError::InputError(SourceLocation where, const std::string& message, std::string help)
    : std::runtime_error(to_string(where) + ": " + message),
      where_(std::move(where)),
      message_(message),
      help_(std::move(help)) {}

namespace {

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Optimal-string-alignment distance (Levenshtein plus adjacent transposition), so that
// "RetryUntilSuccesful" and "SequenceStar"-style typos score as the small edits they are.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

}  // namespace

std::vector<std::string> closest_names(std::string_view name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_suggestions) {
  if (name.size() > 256) return {};  // hostile input: do not spend quadratic time on it
  const std::string key = lowered(name);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& candidate : candidates) {
    if (candidate == name || candidate.size() > 256) continue;
    const std::string lower = lowered(candidate);
    std::size_t distance = lower == key ? 0 : edit_distance(key, lower);
    // Accept roughly one edit per three characters, at least one, at most five.
    const std::size_t limit = std::clamp<std::size_t>(std::max(key.size(), lower.size()) / 3, 1, 5);
    bool prefix = key.size() >= 3 && (lower.rfind(key, 0) == 0 || key.rfind(lower, 0) == 0);
    if (distance <= limit || prefix)
      scored.emplace_back(prefix ? std::min(distance, limit) : distance, candidate);
  }
  std::sort(scored.begin(), scored.end());
  scored.erase(std::unique(scored.begin(), scored.end()), scored.end());
  std::vector<std::string> out;
  for (auto& [distance, candidate] : scored) {
    if (out.size() == max_suggestions) break;
    out.push_back(candidate);
  }
  return out;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  const auto close = closest_names(name, candidates);
  if (close.empty()) return {};
  std::string out = "; did you mean ";
  for (std::size_t i = 0; i < close.size(); ++i) {
    if (i > 0) out += i + 1 == close.size() ? " or " : ", ";
    out += '`' + close[i] + '`';
  }
  return out + '?';
}

SourceLocation location_of_offset(std::string_view text, std::size_t offset, std::string file) {
  SourceLocation where{std::move(file), 1, 1};
  offset = std::min(offset, text.size());
  for (std::size_t i = 0; i < offset; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++where.line;
      where.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // count code points: skip UTF-8 continuation bytes
      ++where.column;
    }
  }
  return where;
}

}  // namespace btcheck
