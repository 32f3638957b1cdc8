// The summary of a score run, computed from the output records (so that a resumed run
// summarises the earlier rows too), and its four renderings. One table model feeds the text,
// CSV and Markdown renderers, so the three always agree.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "btcheck/score/score.hpp"
#include "score/summary_tables.hpp"

namespace btcheck::score {

using summary_tables::accuracy_text;
using summary_tables::confusion_table;
using summary_tables::group_table;
using summary_tables::headline;
using summary_tables::percent;
using summary_tables::Table;

namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kNone = "(none)";
constexpr std::array<std::string_view, 4> kPlainFields{"expected", "source", "domain", "task"};

std::size_t index_of(RowVerdict v) {
  return static_cast<std::size_t>(v);
}

std::string value_text(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return std::string(kNone);
  return value.dump();
}

std::string field_value(const Json& record, const std::string& field) {
  if (field.rfind("meta.", 0) == 0) {
    const auto meta = record.find("meta");
    if (meta == record.end() || !meta->is_object()) return std::string(kNone);
    const auto value = meta->find(field.substr(5));
    return value == meta->end() ? std::string(kNone) : value_text(*value);
  }
  const auto value = record.find(field);
  if (value == record.end()) return std::string(kNone);
  if (field == "expected")
    return value->is_object() && value->contains("verdict") ? value_text((*value)["verdict"])
                                                            : std::string(kNone);
  return value_text(*value);
}

std::optional<RowVerdict> expected_verdict(const Json& record) {
  const auto expected = record.find("expected");
  if (expected == record.end() || !expected->is_object()) return std::nullopt;
  const auto verdict = expected->find("verdict");
  if (verdict == expected->end() || !verdict->is_string()) return std::nullopt;
  return row_verdict_from_string(verdict->get<std::string>());
}

std::string render_aligned(const Table& table, std::string_view indent) {
  std::vector<std::size_t> widths(table.header.size(), 0);
  const auto measure = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c)
      widths[c] = std::max(widths[c], cells[c].size());
  };
  measure(table.header);
  for (const auto& row : table.rows)
    measure(row);
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string text(indent);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) text += "  ";
      text += c < table.label_columns ? fmt::format("{:<{}}", cells[c], widths[c])
                                      : fmt::format("{:>{}}", cells[c], widths[c]);
    }
    while (!text.empty() && text.back() == ' ')
      text.pop_back();
    out += text + "\n";
  };
  line(table.header);
  for (const auto& row : table.rows)
    line(row);
  return out;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text)
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string render_markdown_table(const Table& table) {
  const auto line = [](const std::vector<std::string>& cells) {
    std::string text = "|";
    for (const auto& cell : cells)
      text += " " + markdown_cell(cell) + " |";
    return text + "\n";
  };
  std::string out = line(table.header) + "|";
  for (std::size_t c = 0; c < table.header.size(); ++c)
    out += c < table.label_columns ? "---|" : "---:|";
  out += "\n";
  for (const auto& row : table.rows)
    out += line(row);
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> count_cells(const VerdictCounts& counts) {
  std::vector<std::string> cells{std::to_string(counts.rows)};
  for (RowVerdict v : all_row_verdicts())
    cells.push_back(std::to_string(counts.by_verdict[index_of(v)]));
  cells.push_back(percent(counts.by_verdict[index_of(RowVerdict::good)], counts.rows));
  const std::optional<double> quality = counts.mean_quality();
  cells.push_back(quality ? fmt::format("{:.1f}", *quality) : "-");
  return cells;
}

Json counts_json(const VerdictCounts& counts) {
  Json by_verdict = Json::object();
  for (RowVerdict v : all_row_verdicts())
    by_verdict[std::string(to_string(v))] = counts.by_verdict[index_of(v)];
  const std::optional<double> quality = counts.mean_quality();
  return Json{{"rows", counts.rows},
              {"counts", by_verdict},
              {"pass_rate", counts.pass_rate()},
              {"mean_quality", quality ? Json(*quality) : Json(nullptr)}};
}

// The meta fields the rows have, for a group-by field none has; a few, not thousands.
std::string meta_fields_help(const std::vector<std::string>& fields) {
  if (fields.empty()) return "the rows have no `meta`";
  constexpr std::size_t kShown = 12;
  std::string help = "the rows' meta fields: ";
  for (std::size_t i = 0; i < std::min(fields.size(), kShown); ++i)
    help += (i == 0 ? "" : ", ") + fields[i];
  if (fields.size() > kShown) help += fmt::format(" and {} more", fields.size() - kShown);
  return help;
}

// A record's quality total, when it has one.
std::optional<double> quality_of(const Json& record) {
  const auto quality = record.find("quality");
  if (quality == record.end() || !quality->is_object()) return std::nullopt;
  const auto total = quality->find("total");
  if (total == quality->end() || !total->is_number()) return std::nullopt;
  return total->get<double>();
}

void add(VerdictCounts& counts, RowVerdict verdict, std::optional<double> quality) {
  ++counts.rows;
  ++counts.by_verdict[index_of(verdict)];
  if (quality) {
    ++counts.scored;
    counts.quality_sum += *quality;
  }
}

}  // namespace

namespace summary_tables {

std::string percent(uint64_t part, uint64_t whole) {
  return whole == 0 ? std::string("-")
                    : fmt::format("{:.1f}%",
                                  100.0 * static_cast<double>(part) / static_cast<double>(whole));
}

Table group_table(const Summary& summary) {
  Table table;
  table.header = summary.group_by.empty() ? std::vector<std::string>{"group"} : summary.group_by;
  table.label_columns = table.header.size();
  table.header.emplace_back("rows");
  for (RowVerdict v : all_row_verdicts())
    table.header.emplace_back(to_string(v));
  table.header.emplace_back("pass rate");
  table.header.emplace_back("quality");
  for (const SummaryGroup& group : summary.groups) {
    std::vector<std::string> row = group.key;
    for (std::string& cell : count_cells(group.counts))
      row.push_back(std::move(cell));
    table.rows.push_back(std::move(row));
  }
  std::vector<std::string> all(table.label_columns, "");
  all.front() = "all";
  for (std::string& cell : count_cells(summary.total))
    all.push_back(std::move(cell));
  table.rows.push_back(std::move(all));
  return table;
}

// One row per expected verdict that occurs: actual verdict counts, rows, verdict matches.
Table confusion_table(const Summary& summary) {
  Table table;
  table.header = {"expected \\ actual"};
  for (RowVerdict v : all_row_verdicts())
    table.header.emplace_back(to_string(v));
  table.header.emplace_back("rows");
  table.header.emplace_back("matched");
  for (RowVerdict expected : all_row_verdicts()) {
    const auto& actual = summary.confusion[index_of(expected)];
    uint64_t rows = 0;
    for (uint64_t n : actual)
      rows += n;
    if (rows == 0) continue;
    std::vector<std::string> row{std::string(to_string(expected))};
    for (uint64_t n : actual)
      row.push_back(std::to_string(n));
    row.push_back(std::to_string(rows));
    row.push_back(percent(actual[index_of(expected)], rows));
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string accuracy_text(const Summary& summary) {
  return fmt::format(
      "verdict accuracy {}/{} ({}) · full match (verdict, counts, reason) {}/{} ({})",
      summary.verdict_matches, summary.with_expected,
      percent(summary.verdict_matches, summary.with_expected), summary.full_matches,
      summary.with_expected, percent(summary.full_matches, summary.with_expected));
}

std::string headline(const Summary& summary) {
  return fmt::format(
      "{} rows · pass rate {} ({} good)", summary.total.rows,
      percent(summary.total.by_verdict[index_of(RowVerdict::good)], summary.total.rows),
      summary.total.by_verdict[index_of(RowVerdict::good)]);
}

}  // namespace summary_tables

std::optional<double> VerdictCounts::mean_quality() const {
  if (scored == 0) return std::nullopt;
  return std::round(quality_sum / static_cast<double>(scored) * 10) / 10;
}

double VerdictCounts::pass_rate() const {
  return rows == 0 ? 0.0
                   : static_cast<double>(by_verdict[index_of(RowVerdict::good)]) /
                         static_cast<double>(rows);
}

void check_group_by(const std::vector<std::string>& fields, const std::string& option) {
  for (const std::string& field : fields) {
    if (field.rfind("meta.", 0) == 0 && field.size() > 5) continue;
    if (std::find(kPlainFields.begin(), kPlainFields.end(), field) != kPlainFields.end()) continue;
    // A bare metadata name (`model`) most likely means the meta field.
    std::string suggestion =
        did_you_mean(field, std::vector<std::string>(kPlainFields.begin(), kPlainFields.end()));
    if (suggestion.empty() && field.find('.') == std::string::npos)
      suggestion = fmt::format("; did you mean `meta.{}`?", field);
    throw InputError({option, 0, 0},
                     fmt::format("unknown group-by field `{}`{}", field, suggestion),
                     "group by `meta.NAME` (a field of the rows' `meta`), `expected`, `source`, "
                     "`domain` or `task`");
  }
}

void check_group_by_rows(const std::vector<std::string>& fields, const Dataset& dataset,
                         const std::string& option) {
  std::set<std::string> keys;
  for (const DatasetRow& entry : dataset.rows)
    if (!entry.error)
      for (auto it = entry.row.meta.begin(); it != entry.row.meta.end(); ++it)
        keys.insert("meta." + it.key());
  for (const std::string& field : fields) {
    if (field.rfind("meta.", 0) != 0 || keys.contains(field)) continue;
    const std::vector<std::string> candidates(keys.begin(), keys.end());
    throw InputError({option, 0, 0},
                     fmt::format("no row of `{}` has the group-by field `{}`{}", dataset.file,
                                 field, did_you_mean(field, candidates)),
                     meta_fields_help(candidates));
  }
}

Summary summarize(const std::vector<Json>& records, const std::vector<std::string>& group_by) {
  Summary summary;
  summary.group_by = group_by;
  std::map<std::vector<std::string>, VerdictCounts> groups;
  for (const Json& record : records) {
    const RowVerdict verdict =
        row_verdict_from_string(record.value("verdict", std::string())).value_or(RowVerdict::error);
    const std::optional<double> quality = quality_of(record);
    add(summary.total, verdict, quality);
    if (!group_by.empty()) {
      std::vector<std::string> key;
      for (const std::string& field : group_by)
        key.push_back(field_value(record, field));
      add(groups[key], verdict, quality);
    }
    if (const std::optional<RowVerdict> expected = expected_verdict(record)) {
      ++summary.with_expected;
      ++summary.confusion[index_of(*expected)][index_of(verdict)];
      if (*expected == verdict) ++summary.verdict_matches;
      if (record.value("match", false)) ++summary.full_matches;
    }
    const auto match = record.find("match");
    if (match != record.end() && match->is_boolean() && !match->get<bool>()) {
      const auto detail = record.find("mismatch");
      summary.mismatches.push_back(
          {record.value("id", std::string()), detail != record.end() && detail->is_string()
                                                  ? detail->get<std::string>()
                                                  : std::string("does not match")});
    }
  }
  for (auto& [key, counts] : groups)
    summary.groups.push_back({key, counts});
  return summary;
}

std::string render_summary_text(const Summary& summary) {
  std::string out = headline(summary) + "\n\n" + render_aligned(group_table(summary), "");
  if (summary.with_expected == 0) {
    out += "\nno row has an expected verdict\n";
  } else {
    out += fmt::format("\nexpected × actual ({} rows with an expected verdict):\n",
                       summary.with_expected);
    out += render_aligned(confusion_table(summary), "");
    out += accuracy_text(summary) + "\n";
  }
  if (!summary.mismatches.empty()) {
    out += fmt::format("\nmismatches ({}):\n", summary.mismatches.size());
    for (const Mismatch& m : summary.mismatches)
      out += fmt::format("  {}: {}\n", m.id, m.detail);
  }
  return out;
}

std::string render_summary_markdown(const Summary& summary) {
  std::string out = headline(summary) + "\n\n" + render_markdown_table(group_table(summary));
  if (summary.with_expected == 0) {
    out += "\nNo row has an expected verdict.\n";
  } else {
    out += fmt::format("\nExpected × actual ({} rows with an expected verdict):\n\n",
                       summary.with_expected);
    out += render_markdown_table(confusion_table(summary));
    out += "\n" + accuracy_text(summary) + "\n";
  }
  if (!summary.mismatches.empty()) {
    out += fmt::format("\nMismatches ({}):\n\n", summary.mismatches.size());
    for (const Mismatch& m : summary.mismatches)
      out += fmt::format("- `{}`: {}\n", m.id, markdown_cell(m.detail));
  }
  return out;
}

// One rectangular table: `group` rows (key "field=value;..." or "all"; rate = pass rate), then
// `expected` rows of the confusion matrix (key = expected verdict; rate = share matched) and
// their `all` total (rate = verdict accuracy).
std::string render_summary_csv(const Summary& summary) {
  std::vector<std::string> header{"table", "key", "rows"};
  for (RowVerdict v : all_row_verdicts())
    header.emplace_back(to_string(v));
  header.emplace_back("rate");
  header.emplace_back("quality");
  std::vector<std::vector<std::string>> rows;
  const auto add_row = [&](std::string table, std::string key, uint64_t n,
                           const std::array<uint64_t, kRowVerdictCount>& by_verdict,
                           std::string rate, std::optional<double> quality = std::nullopt) {
    std::vector<std::string> row{std::move(table), std::move(key), std::to_string(n)};
    for (uint64_t count : by_verdict)
      row.push_back(std::to_string(count));
    row.push_back(std::move(rate));
    row.push_back(quality ? fmt::format("{:.1f}", *quality) : std::string());
    rows.push_back(std::move(row));
  };
  const auto rate = [](uint64_t part, uint64_t whole) {
    return whole == 0
               ? std::string()
               : fmt::format("{:.4f}", static_cast<double>(part) / static_cast<double>(whole));
  };
  for (const SummaryGroup& group : summary.groups) {
    std::string key;
    for (std::size_t i = 0; i < group.key.size(); ++i)
      key += fmt::format("{}{}={}", i == 0 ? "" : ";", summary.group_by[i], group.key[i]);
    add_row("group", key, group.counts.rows, group.counts.by_verdict,
            rate(group.counts.by_verdict[index_of(RowVerdict::good)], group.counts.rows),
            group.counts.mean_quality());
  }
  add_row("group", "all", summary.total.rows, summary.total.by_verdict,
          rate(summary.total.by_verdict[index_of(RowVerdict::good)], summary.total.rows),
          summary.total.mean_quality());
  if (summary.with_expected > 0) {
    std::array<uint64_t, kRowVerdictCount> column_totals{};
    for (RowVerdict expected : all_row_verdicts()) {
      const auto& actual = summary.confusion[index_of(expected)];
      uint64_t n = 0;
      for (std::size_t a = 0; a < actual.size(); ++a) {
        n += actual[a];
        column_totals[a] += actual[a];
      }
      if (n > 0)
        add_row("expected", std::string(to_string(expected)), n, actual,
                rate(actual[index_of(expected)], n));
    }
    add_row("expected", "all", summary.with_expected, column_totals,
            rate(summary.verdict_matches, summary.with_expected));
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) out += ',';
      out += csv_field(cells[i]);
    }
    out += "\n";
  };
  line(header);
  for (const auto& row : rows)
    line(row);
  return out;
}

std::string render_summary_json(const Summary& summary) {
  Json out;
  out["group_by"] = summary.group_by;
  Json groups = Json::array();
  for (const SummaryGroup& group : summary.groups) {
    Json key = Json::object();
    for (std::size_t i = 0; i < group.key.size(); ++i)
      key[summary.group_by[i]] = group.key[i];
    Json entry{{"key", key}};
    entry.update(counts_json(group.counts));
    groups.push_back(std::move(entry));
  }
  out["groups"] = groups;
  out["total"] = counts_json(summary.total);
  Json matrix = Json::object();
  for (RowVerdict expected : all_row_verdicts()) {
    Json actual = Json::object();
    for (RowVerdict v : all_row_verdicts())
      actual[std::string(to_string(v))] = summary.confusion[index_of(expected)][index_of(v)];
    matrix[std::string(to_string(expected))] = actual;
  }
  const auto share = [](uint64_t part, uint64_t whole) {
    return whole == 0 ? Json(nullptr)
                      : Json(static_cast<double>(part) / static_cast<double>(whole));
  };
  out["confusion"] =
      Json{{"rows", summary.with_expected},
           {"matrix", matrix},
           {"verdict_matches", summary.verdict_matches},
           {"verdict_accuracy", share(summary.verdict_matches, summary.with_expected)},
           {"full_matches", summary.full_matches},
           {"full_accuracy", share(summary.full_matches, summary.with_expected)}};
  Json mismatches = Json::array();
  for (const Mismatch& m : summary.mismatches)
    mismatches.push_back(Json{{"id", m.id}, {"detail", m.detail}});
  out["mismatches"] = mismatches;
  return out.dump(2) + "\n";
}

int summary_exit_code(const Summary& summary) {
  return summary.mismatches.empty() ? 0 : 1;
}

}  // namespace btcheck::score
