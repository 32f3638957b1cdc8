// The summary's table model and the texts every rendering shares (text, CSV, Markdown, HTML),
// so that they always agree. Private to src/score.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "btcheck/score/score.hpp"

namespace btcheck::score::summary_tables {

// A table of text cells: the first `label_columns` columns are labels (left-aligned), the
// others numbers (right-aligned).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t label_columns = 1;
};

// "42.9%", or "-" for nothing out of nothing.
std::string percent(uint64_t part, uint64_t whole);
// One row per group (key columns, rows, counts per verdict, pass rate, quality), then `all`.
Table group_table(const Summary& summary);
// One row per expected verdict that occurs: actual verdict counts, rows, verdict matches.
Table confusion_table(const Summary& summary);
// "verdict accuracy 5/7 (71.4%) · full match (verdict, counts, reason) 4/7 (57.1%)".
std::string accuracy_text(const Summary& summary);
// "84 rows · pass rate 60.7% (51 good)".
std::string headline(const Summary& summary);

}  // namespace btcheck::score::summary_tables
