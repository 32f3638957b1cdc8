// `btcheck score --html FILE`: the summary, its charts and every row's tree on one page that
// needs nothing else (docs/pictures.md). Tables come from the same model as the text, CSV and
// Markdown summaries (summary_tables.hpp); charts are inline SVG drawn here.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "btcheck/report/tree_picture.hpp"
#include "btcheck/score/score.hpp"
#include "score/summary_tables.hpp"

namespace btcheck::score {
namespace {

using Json = nlohmann::ordered_json;
using report::xml_escape;

const char* verdict_colour(RowVerdict verdict) {
  switch (verdict) {
    case RowVerdict::good:
      return "#2e9e44";
    case RowVerdict::bad_logic:
      return "#d64541";
    case RowVerdict::unreachable:
      return "#8e6fd1";
    case RowVerdict::stuck:
      return "#e6a100";
    case RowVerdict::lint_error:
      return "#5a8fd6";
    case RowVerdict::error:
      return "#555555";
  }
  return "#555555";
}

constexpr std::string_view kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; margin: 24px; color: #222; max-width: 1200px; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 32px; } h3 { font-size: 15px; }
table { border-collapse: collapse; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: top; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
tr.total td { font-weight: bold; background: #f4f4f4; }
.verdict { display: inline-block; padding: 0 6px; border-radius: 3px; color: #fff; }
.no { color: #b00; font-weight: bold; } .yes { color: #2e7d32; }
.picture { overflow: auto; border: 1px solid #ddd; padding: 6px; margin-bottom: 12px; }
.reason { font-family: monospace; font-size: 12px; white-space: pre-wrap; overflow-wrap: anywhere; }
table.rows { width: 100%; }
footer { margin-top: 40px; font-size: 11px; color: #777; }
)";

std::string table_html(const summary_tables::Table& table, bool last_is_total) {
  std::string out = "<table>\n<tr>";
  for (const std::string& cell : table.header)
    out += "<th>" + xml_escape(cell) + "</th>";
  out += "</tr>\n";
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    out += last_is_total && r + 1 == table.rows.size() ? "<tr class=\"total\">" : "<tr>";
    for (std::size_t c = 0; c < table.rows[r].size(); ++c)
      out += (c < table.label_columns ? "<td>" : "<td class=\"n\">") +
             xml_escape(table.rows[r][c]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string badge(RowVerdict verdict) {
  return fmt::format("<span class=\"verdict\" style=\"background:{}\">{}</span>",
                     verdict_colour(verdict), to_string(verdict));
}

std::string group_name(const Summary& summary, const SummaryGroup& group) {
  std::string name;
  for (std::size_t i = 0; i < group.key.size(); ++i)
    name += (i ? " · " : "") + group.key[i];
  return summary.group_by.empty() ? "all" : name;
}

// Groups drawn in the bar chart; the table lists them all.
constexpr std::size_t kMaxBars = 200;

// One stacked bar per group (the share of each verdict), its pass rate written beside it.
std::string bar_chart(const Summary& summary) {
  std::vector<std::pair<std::string, const VerdictCounts*>> bars;
  for (const SummaryGroup& group : summary.groups)
    if (bars.size() < kMaxBars) bars.emplace_back(group_name(summary, group), &group.counts);
  bars.emplace_back("all", &summary.total);
  constexpr int kLabel = 260, kBar = 480, kRow = 24, kTop = 30;
  const int height = kTop + static_cast<int>(bars.size()) * kRow + 10;
  const int width = kLabel + kBar + 130;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"pass rate per group\" font-family=\"Helvetica, Arial, sans-serif\" "
      "font-size=\"12\">\n",
      width, height);
  int x = kLabel;
  for (RowVerdict v : all_row_verdicts()) {  // the legend
    out += fmt::format(
        "<rect x=\"{}\" y=\"6\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{}\" "
        "y=\"16\">{}</text>\n",
        x, verdict_colour(v), x + 16, to_string(v));
    x += 24 + static_cast<int>(to_string(v).size()) * 7;
  }
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const auto& [name, counts] = bars[i];
    const int y = kTop + static_cast<int>(i) * kRow;
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\"{}>{}</text>\n", kLabel - 8,
                       y + 15, name == "all" && i + 1 == bars.size() ? " font-weight=\"bold\"" : "",
                       xml_escape(report::shorten_text(name, 40)));
    double offset = 0;
    for (RowVerdict v : all_row_verdicts()) {
      const uint64_t n = counts->by_verdict[static_cast<std::size_t>(v)];
      if (n == 0 || counts->rows == 0) continue;
      const double w = kBar * static_cast<double>(n) / static_cast<double>(counts->rows);
      out += fmt::format(
          "<rect x=\"{:.1f}\" y=\"{}\" width=\"{:.1f}\" height=\"18\" fill=\"{}\"><title>{}: {} "
          "of {}</title></rect>\n",
          kLabel + offset, y + 2, w, verdict_colour(v), to_string(v), n, counts->rows);
      offset += w;
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\">{} ({}/{})</text>\n", kLabel + kBar + 8, y + 15,
                       summary_tables::percent(counts->by_verdict[0], counts->rows),
                       counts->by_verdict[0], counts->rows);
  }
  return out + "</svg>\n";
}

// Expected (rows) against actual (columns): each cell shaded by its share of its row, green on
// the diagonal (the verdict expected), red elsewhere.
std::string heat_map(const Summary& summary) {
  std::vector<RowVerdict> expected_rows;
  for (RowVerdict v : all_row_verdicts()) {
    uint64_t n = 0;
    for (uint64_t c : summary.confusion[static_cast<std::size_t>(v)])
      n += c;
    if (n > 0) expected_rows.push_back(v);
  }
  constexpr int kLabel = 110, kCell = 84, kHeight = 34, kTop = 46;
  const int width = kLabel + kCell * kRowVerdictCount + 10;
  const int height = kTop + kHeight * static_cast<int>(expected_rows.size()) + 10;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"expected against actual verdict\" font-family=\"Helvetica, Arial, "
      "sans-serif\" font-size=\"12\">\n"
      "<text x=\"{}\" y=\"14\" text-anchor=\"middle\" font-weight=\"bold\">actual</text>\n"
      "<text x=\"4\" y=\"{}\" font-weight=\"bold\">expected</text>\n",
      width, height, kLabel + kCell * kRowVerdictCount / 2, kTop - 6);
  for (int a = 0; a < kRowVerdictCount; ++a)
    out += fmt::format("<text x=\"{}\" y=\"34\" text-anchor=\"middle\">{}</text>\n",
                       kLabel + a * kCell + kCell / 2, to_string(all_row_verdicts()[a]));
  for (std::size_t r = 0; r < expected_rows.size(); ++r) {
    const auto& row = summary.confusion[static_cast<std::size_t>(expected_rows[r])];
    uint64_t total = 0;
    for (uint64_t c : row)
      total += c;
    const int y = kTop + static_cast<int>(r) * kHeight;
    out += fmt::format("<text x=\"4\" y=\"{}\">{}</text>\n", y + kHeight / 2 + 4,
                       to_string(expected_rows[r]));
    for (int a = 0; a < kRowVerdictCount; ++a) {
      const uint64_t n = row[static_cast<std::size_t>(a)];
      const double share = total == 0 ? 0 : static_cast<double>(n) / static_cast<double>(total);
      const bool diagonal = all_row_verdicts()[a] == expected_rows[r];
      // Interpolated from white to a full green or red.
      const auto channel = [&](int full) {
        return static_cast<int>(std::lround(255 - (255 - full) * share));
      };
      const std::string fill =
          diagonal ? fmt::format("#{:02x}{:02x}{:02x}", channel(46), channel(158), channel(68))
                   : fmt::format("#{:02x}{:02x}{:02x}", channel(214), channel(69), channel(65));
      out += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" stroke=\"#bbbbbb\">"
          "<title>expected {}, actual {}: {} of {}</title></rect>\n"
          "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"{}\">{}</text>\n",
          kLabel + a * kCell, y, kCell, kHeight, fill, to_string(expected_rows[r]),
          to_string(all_row_verdicts()[a]), n, total, kLabel + a * kCell + kCell / 2,
          y + kHeight / 2 + 4, share > 0.6 ? "#ffffff" : "#222222", n);
    }
  }
  return out + "</svg>\n";
}

std::string text_of(const Json& record, const char* key) {
  const auto value = record.find(key);
  return value != record.end() && value->is_string() ? value->get<std::string>() : std::string();
}

// What a row's table line says about it: the first counterexample's reason, its error, or its
// first finding.
std::string reason_of(const Json& record) {
  if (const auto reasons = record.find("reasons"); reasons != record.end() && reasons->is_array() &&
                                                   !reasons->empty() &&
                                                   reasons->front().is_string())
    return reasons->front().get<std::string>();
  if (std::string error = text_of(record, "error"); !error.empty()) return error;
  if (const auto findings = record.find("findings");
      findings != record.end() && findings->is_array() && !findings->empty()) {
    const Json& f = findings->front();
    return fmt::format("{} {}: {}", f.value("rule", ""), f.value("severity", ""),
                       f.value("message", ""));
  }
  return {};
}

// Graphviz's SVG without its XML prolog, its ids made unique on the page.
std::string inline_svg(const std::string& svg, std::size_t row) {
  const std::size_t start = svg.find("<svg");
  if (start == std::string::npos) return {};
  std::string out;
  const std::string prefix = fmt::format(" id=\"r{}-", row);
  for (std::size_t i = start; i < svg.size();) {
    const std::size_t next = svg.find(" id=\"", i);
    if (next == std::string::npos) {
      out.append(svg, i, std::string::npos);
      break;
    }
    out.append(svg, i, next - i);
    out += prefix;
    i = next + 5;
  }
  return out;
}

}  // namespace

std::string render_summary_html(const Summary& summary, const std::vector<Json>& records,
                                const std::vector<std::string>& pictures,
                                const HtmlReportOptions& options) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<title>btcheck score: " + xml_escape(options.dataset) + "</title>\n";
  out += "<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  out += "<h1>btcheck score: " + xml_escape(options.dataset) + "</h1>\n";
  out += "<p id=\"headline\">" + xml_escape(summary_tables::headline(summary)) + "</p>\n";
  out += "<h2>Summary</h2>\n" + table_html(summary_tables::group_table(summary), true);
  out += "<h2>Pass rate per group</h2>\n" + bar_chart(summary);
  if (summary.groups.size() > kMaxBars)
    out += fmt::format("<p>The first {} of {} groups are drawn; the table lists them all.</p>\n",
                       kMaxBars, summary.groups.size());
  out += "<h2>Expected against actual verdict</h2>\n";
  if (summary.with_expected == 0) {
    out += "<p>No row has an expected verdict.</p>\n";
  } else {
    out += heat_map(summary);
    out += "<p>" + xml_escape(summary_tables::accuracy_text(summary)) + "</p>\n";
    out += table_html(summary_tables::confusion_table(summary), false);
  }
  if (!summary.mismatches.empty()) {
    out += fmt::format("<h2>Mismatches ({})</h2>\n<ul>\n", summary.mismatches.size());
    for (const Mismatch& m : summary.mismatches)
      out += "<li><code>" + xml_escape(m.id) + "</code>: " + xml_escape(m.detail) + "</li>\n";
    out += "</ul>\n";
  }
  out += fmt::format("<h2 id=\"rows\">Rows ({})</h2>\n", records.size());
  out +=
      "<table "
      "class=\"rows\">\n<tr><th>#</th><th>id</th><th>verdict</th><th>expected</th><th>match</th>"
      "<th>reason</th></tr>\n";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Json& record = records[i];
    const std::string id = text_of(record, "id");
    const bool drawn = i < pictures.size() && !pictures[i].empty();
    const auto verdict = row_verdict_from_string(text_of(record, "verdict"));
    std::string expected;
    if (const auto e = record.find("expected"); e != record.end() && e->is_object())
      expected = e->value("verdict", "");
    std::string match;
    if (const auto m = record.find("match"); m != record.end() && m->is_boolean())
      match = m->get<bool>() ? "<span class=\"yes\">yes</span>" : "<span class=\"no\">no</span>";
    out += fmt::format(
        "<tr><td class=\"n\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td "
        "class=\"reason\">{}</td></tr>\n",
        i + 1,
        drawn ? fmt::format("<a href=\"#row-{}\">{}</a>", i + 1, xml_escape(id)) : xml_escape(id),
        verdict ? badge(*verdict) : xml_escape(text_of(record, "verdict")), xml_escape(expected),
        match, xml_escape(report::shorten_text(reason_of(record), 300)));
  }
  out += "</table>\n";
  bool any = false;
  for (std::size_t i = 0; i < records.size() && i < pictures.size(); ++i) {
    if (pictures[i].empty()) continue;
    if (!any) out += "<h2>Trees</h2>\n";
    any = true;
    const auto verdict = row_verdict_from_string(text_of(records[i], "verdict"));
    out += fmt::format("<section id=\"row-{}\">\n<h3>{}. {} {}</h3>\n", i + 1, i + 1,
                       xml_escape(text_of(records[i], "id")), verdict ? badge(*verdict) : "");
    if (const std::string reason = reason_of(records[i]); !reason.empty())
      out += "<p class=\"reason\">" + xml_escape(reason) + "</p>\n";
    out += "<div class=\"picture\">\n" + inline_svg(pictures[i], i + 1) +
           "</div>\n<p><a href=\"#rows\">back to the rows</a></p>\n</section>\n";
  }
  out += "<footer>btcheck " + xml_escape(options.version) +
         " · one self-contained page: no scripts, no external resources</footer>\n";
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace btcheck::score
