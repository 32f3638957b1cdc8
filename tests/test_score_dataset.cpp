// The score library: reading dataset rows (every error message, exactly), scoring rows of each
// tree source, the output record, the summary renderers, and reading an earlier output back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>
#include "btcheck/score/score.hpp"

#include <algorithm>

namespace {

namespace fs = std::filesystem;
using namespace btcheck;
using score::RowVerdict;

const std::string kDir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/score";
const std::string kDoor =
    "\"domain\": \"../sim/door/domain.json\", \"task\": \"../sim/door/task.json\"";

// The error of the only row of a one-line JSONL dataset at data/x.jsonl.
std::string row_error(const std::string& line) {
  const score::Dataset dataset = score::parse_dataset(line + "\n", "data/x.jsonl");
  EXPECT_EQ(dataset.rows.size(), 1u);
  if (dataset.rows.empty() || !dataset.rows[0].error) return "(no error)";
  return *dataset.rows[0].error;
}

std::string dataset_error(const std::string& text, const std::string& file = "data/x.jsonl") {
  try {
    score::parse_dataset(text, file);
  } catch (const InputError& e) {
    return to_string(e.where()) + ": " + e.message();
  }
  return "(no error)";
}

TEST(ScoreDataset, ReadsARowWithEveryKey) {
  const score::Dataset dataset = score::parse_dataset(
      "\n{\"id\": \"r1\", \"tree\": \"trees/a.xml\", \"domain\": \"d.json\", \"task\": "
      "\"/abs/t.json\", \"vary\": [\"(door-open)\"], \"oneof\": [\"(at a) (at b)\"], "
      "\"max_ticks\": 7, \"expected\": {\"verdict\": \"stuck\", \"counts\": {\"good\": 1, "
      "\"bad_logic\": 0, \"unreachable\": 0, \"stuck\": 2}, \"reason_contains\": \"loop\"}, "
      "\"why\": \"w\", \"meta\": {\"model\": \"m\", \"n\": 3, \"ok\": true}}\n",
      "data/x.jsonl");
  ASSERT_EQ(dataset.format, score::Dataset::Format::jsonl);
  ASSERT_EQ(dataset.rows.size(), 1u);
  ASSERT_FALSE(dataset.rows[0].error) << *dataset.rows[0].error;
  const score::Row& row = dataset.rows[0].row;
  EXPECT_EQ(row.id, "r1");
  EXPECT_EQ(to_string(row.where), "data/x.jsonl:2:1");
  EXPECT_EQ(row.source_kind, score::SourceKind::tree);
  EXPECT_EQ(row.source, "data/trees/a.xml");
  EXPECT_EQ(row.source_name, "data/trees/a.xml");
  EXPECT_EQ(row.domain, "data/d.json");
  EXPECT_EQ(row.task, "/abs/t.json");
  ASSERT_EQ(row.vary.size(), 1u);
  EXPECT_EQ(domain::to_string(row.vary[0]), "(door-open)");
  EXPECT_EQ(to_string(row.vary[0].where), "data/x.jsonl:2:90");
  ASSERT_EQ(row.oneof.size(), 1u);
  ASSERT_EQ(row.oneof[0].size(), 2u);
  EXPECT_EQ(domain::to_string(row.oneof[0][1]), "(at b)");
  EXPECT_EQ(row.max_ticks, 7);
  ASSERT_TRUE(row.expected);
  EXPECT_EQ(row.expected->verdict, RowVerdict::stuck);
  EXPECT_EQ(row.expected->counts, (std::array<uint64_t, 4>{1, 0, 2, 0}));  // sim::Verdict order
  EXPECT_EQ(row.expected->reason_contains, "loop");
  EXPECT_EQ(row.why, "w");
  EXPECT_EQ(row.meta.dump(), R"({"model":"m","n":3,"ok":true})");
}

TEST(ScoreDataset, JsonlIdsDefaultToTheLineAndInlineSourcesGetAName) {
  const score::Dataset dataset =
      score::parse_dataset("{\"code_text\": \"def f():\\n    return True\\n\", " + kDoor +
                               "}\n\n{\"id\": \"x\", \"response_text\": \"{}\", " + kDoor +
                               "}\n{\"tree_xml\": \"<root/>\", " + kDoor + "}",
                           "d/s.jsonl");
  ASSERT_EQ(dataset.rows.size(), 3u);
  EXPECT_EQ(dataset.rows[0].row.id, "line 1");
  EXPECT_EQ(dataset.rows[0].row.source_kind, score::SourceKind::code_text);
  EXPECT_EQ(dataset.rows[0].row.source, "def f():\n    return True\n");
  EXPECT_EQ(dataset.rows[0].row.source_name, "d/s.jsonl[line 1].py");
  EXPECT_EQ(dataset.rows[1].row.source_name, "d/s.jsonl[x].json");
  EXPECT_EQ(dataset.rows[2].row.id, "line 4");
  EXPECT_EQ(dataset.rows[2].row.source_name, "d/s.jsonl[line 4].xml");
  for (const auto& entry : dataset.rows)
    EXPECT_FALSE(entry.error) << *entry.error;
}

TEST(ScoreDataset, EachRowErrorIsExact) {
  EXPECT_EQ(row_error("{\"id\": \"a\", \"tree\": \"t.xml\", " + kDoor + ", \"expect\": \"good\"}"),
            "data/x.jsonl:1:100: unknown key `expect` in a row; did you mean `expected`? (help: "
            "allowed keys: id, tree, tree_xml, code, code_text, response, response_text, session, "
            "domain, task, vary, oneof, max_ticks, expected, why, meta)");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", \"code\": \"c.py\", " + kDoor + "}"),
            "data/x.jsonl:1:19: a row has one tree source; this one has both `tree` and `code`");
  EXPECT_EQ(row_error("{" + kDoor + "}"),
            "data/x.jsonl:1:1: a row needs one tree source: `tree`, `tree_xml`, `code`, "
            "`code_text`, `response` or `response_text`");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", \"task\": \"t.json\"}"),
            "data/x.jsonl:1:1: missing required key `domain` in a row (help: give the domain file "
            "(a Code-BT row may take it from its `session`))");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", \"domain\": \"d.json\"}"),
            "data/x.jsonl:1:1: missing required key `task` in a row");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"expected\": \"bad-logic\"}"),
            "data/x.jsonl:1:101: unknown verdict `bad-logic`; did you mean `bad_logic`? (help: "
            "verdicts: good, bad_logic, unreachable, stuck, lint_error, error)");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor +
                      ", \"expected\": {\"verdict\": \"error\", \"counts\": {}}}"),
            "data/x.jsonl:1:132: `counts` do not apply to an expected `error` (the row is not "
            "simulated)");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor +
                      ", \"expected\": {\"verdict\": \"good\", \"counts\": {\"good\": 1}}}"),
            "data/x.jsonl:1:131: missing required key `bad_logic` in `counts`");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"expected\": 3}"),
            "data/x.jsonl:1:101: `expected` must be a verdict string or an object "
            "{\"verdict\": ...}");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"meta\": {\"m\": [1]}}"),
            "data/x.jsonl:1:103: `meta` values are strings, numbers or booleans; `m` is array");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"max_ticks\": 0}"),
            "data/x.jsonl:1:102: `max_ticks` must be from 1 to 100000000");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"max_ticks\": -3}"),
            "data/x.jsonl:1:102: `max_ticks` must be a non-negative integer, got -3");
  EXPECT_EQ(row_error("{\"code\": \"c.json\", " + kDoor + "}"),
            "data/x.jsonl:1:10: `code` names a Python file (.py) (help: for an LLM response (JSON "
            "holding the code) use `response`)");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", \"session\": \"s.json\", " + kDoor + "}"),
            "data/x.jsonl:1:30: `session` applies to Code-BT rows (`code`, `code_text`, "
            "`response`, `response_text`), not to a tree");
  EXPECT_EQ(row_error("{\"tree\": \"\", " + kDoor + "}"),
            "data/x.jsonl:1:10: `tree` must not be empty");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"vary\": [\"(door-open\"]}"),
            "data/x.jsonl:1:99: unbalanced parentheses: this `(` is never closed");
  EXPECT_EQ(row_error("{\"tree\": \"t.xml\", " + kDoor + ", \"vary\": \"(door-open)\"}"),
            "data/x.jsonl:1:97: `vary` must be an array, got string");
  EXPECT_EQ(row_error("{\"id\": \"a\", \"tree\": "),
            "data/x.jsonl:1:21: JSON syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal");
}

TEST(ScoreDataset, ErrorsOfLaterJsonlLinesNameTheirLine) {
  const score::Dataset dataset =
      score::parse_dataset("{\"tree\": \"t.xml\", " + kDoor + "}\n{\"tree\": \"t.xml\", " + kDoor +
                               ", \"why\": 1}\n{oops\n[1]\n",
                           "x.jsonl");
  ASSERT_EQ(dataset.rows.size(), 4u);
  EXPECT_FALSE(dataset.rows[0].error);
  EXPECT_EQ(dataset.rows[3].error, "x.jsonl:4:1: a row must be a JSON object, got array");
  EXPECT_EQ(dataset.rows[1].row.id, "line 2");
  EXPECT_EQ(dataset.rows[1].error, "x.jsonl:2:96: `why` must be a string, got number");
  EXPECT_EQ(dataset.rows[2].row.id, "line 3");
  EXPECT_EQ(to_string(dataset.rows[2].row.where), "x.jsonl:3:1");
  EXPECT_EQ(dataset.rows[2].error,
            "x.jsonl:3:2: JSON syntax error while parsing object key - invalid literal; "
            "expected string literal");
}

TEST(ScoreDataset, ManifestRowsNeedAnIdAndIdsAreUnique) {
  const score::Dataset dataset = score::parse_dataset(
      "[\n  {\"tree\": \"t.xml\", " + kDoor + "},\n  {\"id\": \"a\", \"tree\": \"t.xml\", " +
          kDoor + "},\n  {\"id\": \"a\", \"tree\": \"u.xml\", " + kDoor + "}\n]\n",
      "m/manifest.json");
  ASSERT_EQ(dataset.format, score::Dataset::Format::manifest);
  ASSERT_EQ(dataset.rows.size(), 3u);
  EXPECT_EQ(dataset.rows[0].row.id, "row 1");
  EXPECT_EQ(dataset.rows[0].error,
            "m/manifest.json:2:3: missing required key `id` in a row (help: every row of a "
            "manifest has a unique string `id`)");
  EXPECT_FALSE(dataset.rows[1].error);
  EXPECT_EQ(dataset.rows[1].row.source, "m/t.xml");
  EXPECT_EQ(dataset.rows[2].error, "m/manifest.json:4:3: duplicate id `a` (first at line 3)");
}

TEST(ScoreDataset, AFileThatIsNoDatasetIsAnInputError) {
  EXPECT_EQ(dataset_error(""),
            "data/x.jsonl:1:1: `data/x.jsonl` is empty: a dataset has at least one row");
  EXPECT_EQ(dataset_error("\n  \n"),
            "data/x.jsonl:1:1: `data/x.jsonl` is empty: a dataset has at least one row");
  EXPECT_EQ(dataset_error("\n  id,tree\n"),
            "data/x.jsonl:2:3: not a dataset: expected JSON Lines (one row object per line) or a "
            "JSON array of rows");
  EXPECT_EQ(dataset_error("[{\"id\": 1,]", "m.json"),
            "m.json:1:11: JSON syntax error while parsing object key - unexpected ']'; expected "
            "string literal");
  EXPECT_EQ(dataset_error("[]", "m.json"), "m.json:1:1: `m.json` holds no rows");
  EXPECT_EQ(dataset_error("\xEF\xBB\xBF  \n"),
            "data/x.jsonl:1:1: `data/x.jsonl` is empty: a dataset has at least one row");
  try {
    score::load_dataset("fixtures/score/no_such.jsonl");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "cannot open `fixtures/score/no_such.jsonl`: No such file or directory");
  }
}

TEST(ScoreDataset, ABomIsSkipped) {
  const score::Dataset dataset =
      score::parse_dataset("\xEF\xBB\xBF{\"tree\": \"t.xml\", " + kDoor + "}\n", "x.jsonl");
  ASSERT_EQ(dataset.rows.size(), 1u);
  EXPECT_FALSE(dataset.rows[0].error);
}

TEST(ScoreDataset, PrettyPrintedJsonlIsOneError) {
  const std::string help_free =
      "data/x.jsonl:2:1: `data/x.jsonl` holds one JSON object spread over lines 2 to 5, not "
      "JSON Lines (one row object per line)";
  EXPECT_EQ(dataset_error("\n{\n  \"id\": \"a\",\n  \"why\": \"{ \\\" }\"\n}\n"), help_free);
  EXPECT_EQ(dataset_error("{\n  \"id\": \"a\"\n}\n{\"id\": \"b\"}\n{\n\"id\": \"c\"}"),
            "data/x.jsonl:1:1: `data/x.jsonl` holds 3 JSON objects spread over several lines "
            "each, the first over lines 1 to 3, not JSON Lines (one row object per line)");
  try {
    score::parse_dataset("{\n}\n", "p.jsonl");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.help(),
              "write each row on one line (`jq -c . FILE` does), or make the file a manifest: a "
              "JSON array of rows");
  }
  // Not pretty-printed: a first line that is JSON, or text that is not a run of objects, keeps
  // its per-row errors.
  EXPECT_EQ(score::parse_dataset("{\"id\": 1}\n{\n}\n", "x.jsonl").rows.size(), 3u);
  EXPECT_EQ(score::parse_dataset("{\n  \"id\": \"a\"\n} junk\n", "x.jsonl").rows.size(), 3u);
  EXPECT_EQ(score::parse_dataset("{\"a\": 1} {\n}\n", "x.jsonl").rows.size(), 2u);
}

TEST(ScoreDataset, LoadReadsThroughTheCappedReader) {
  try {
    score::load_dataset(kDir);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "`" + kDir + "` is a directory, not a dataset");
  }
  try {
    score::load_dataset("/dev/null");  // a device: read until it ends, as a file
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "`/dev/null` is empty: a dataset has at least one row");
  }
}

// ------------------------------------------------------------------------------------------
// Scoring

score::RowResult score_line(const std::string& line, const score::Scorer& scorer) {
  const score::Dataset dataset = score::parse_dataset(line + "\n", kDir + "/inline.jsonl");
  EXPECT_EQ(dataset.rows.size(), 1u);
  return scorer.score(dataset.rows.at(0));
}

TEST(ScoreRows, EverySourceKindAndErrorIsScored) {
  const score::Scorer scorer;
  score::RowResult r = score_line(
      "{\"tree\": \"../sim/door/jam_unhandled.xml\", " + kDoor + ", \"expected\": \"bad_logic\"}",
      scorer);
  EXPECT_EQ(r.verdict, RowVerdict::bad_logic);
  EXPECT_TRUE(r.simulated);
  EXPECT_EQ(r.counts, (std::array<uint64_t, 4>{1, 0, 0, 1}));
  EXPECT_EQ(r.initial_states, 2u);
  EXPECT_EQ(r.match, true);
  ASSERT_EQ(r.reasons.size(), 1u);

  r = score_line("{\"code\": \"enter.py\", " + kDoor + "}", scorer);
  EXPECT_EQ(r.verdict, RowVerdict::good) << r.error;
  EXPECT_EQ(r.match, std::nullopt);

  r = score_line(
      "{\"code_text\": \"def f():\\n    \\\"\\\"\\\"Go.\\\"\\\"\\\"\\n    if "
      "fly():\\n        return True\\n    else:\\n        return False\\n\", " +
          kDoor + ", \"expected\": \"good\"}",
      scorer);
  EXPECT_EQ(r.verdict, RowVerdict::lint_error);
  EXPECT_FALSE(r.simulated);
  ASSERT_FALSE(r.findings.empty());
  EXPECT_EQ(r.findings[0].begin.file, kDir + "/inline.jsonl[line 1].py");
  EXPECT_EQ(r.match, false);
  EXPECT_EQ(r.mismatch, "expected good, got lint_error");

  r = score_line("{\"tree\": \"nope.xml\", " + kDoor + ", \"expected\": \"good\"}", scorer);
  EXPECT_EQ(r.verdict, RowVerdict::error);
  EXPECT_EQ(r.error, kDir + "/inline.jsonl:1:1: cannot open the tree file `" + kDir +
                         "/nope.xml`: no such file");
  EXPECT_EQ(r.mismatch, "expected good, got error: " + r.error);

  r = score_line(
      "{\"tree\": \"../sim/door/jam_handled.xml\", \"domain\": \"nope.json\", "
      "\"task\": \"../sim/door/task.json\"}",
      scorer);
  EXPECT_EQ(r.verdict, RowVerdict::error);
  EXPECT_EQ(r.error,
            kDir + "/nope.json: cannot open `" + kDir + "/nope.json`: No such file or directory");

  r = score_line(
      "{\"tree\": \"../sim/door/jam_handled.xml\", " + kDoor + ", \"vary\": [\"(door-opn)\"]}",
      scorer);
  EXPECT_EQ(r.verdict, RowVerdict::error);
  EXPECT_EQ(r.error.rfind(kDir + "/inline.jsonl:1:", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("door-opn"), std::string::npos) << r.error;

  r = score_line(
      "{\"tree_xml\": \"<root BTCPP_format=\\\"4\\\"><BehaviorTree ID=\\\"M\\\">"
      "<fly/></BehaviorTree></root>\", " +
          kDoor + "}",
      scorer);
  EXPECT_EQ(r.verdict, RowVerdict::error);
  EXPECT_EQ(r.error.rfind(kDir + "/inline.jsonl[line 1].xml:1:", 0), 0u) << r.error;
}

TEST(ScoreRows, AnUnreadableRowNeverMatches) {
  const score::Scorer scorer;
  const score::RowResult r = score_line("{\"tre\": 1}", scorer);
  EXPECT_EQ(r.verdict, RowVerdict::error);
  EXPECT_EQ(r.match, false);
  const std::string error =
      kDir +
      "/inline.jsonl:1:2: unknown key `tre` in a row; did you mean `tree` or `tree_xml`? (help: "
      "allowed keys: "
      "id, tree, tree_xml, code, code_text, response, response_text, session, domain, task, vary, "
      "oneof, max_ticks, expected, why, meta)";
  EXPECT_EQ(
      score::record_json(r, false).dump(),
      "{\"id\":\"line 1\",\"verdict\":\"error\",\"counts\":null,\"initial_states\":null,"
      "\"reasons\":null,\"findings\":[],\"quality\":null,\"error\":\"" +
          error +
          "\",\"expected\":null,\"match\":false,\"mismatch\":\"the row cannot be read: " + error +
          "\",\"source\":null,\"domain\":null,\"task\":null,\"meta\":{},"
          "\"input_hash\":null}");
}

TEST(ScoreRows, ResultsComeInInputOrderWhateverTheJobs) {
  const score::Dataset dataset = score::load_dataset(kDir + "/dataset.jsonl");
  std::vector<const score::DatasetRow*> rows;
  for (const auto& entry : dataset.rows)
    rows.push_back(&entry);
  const auto run = [&](int jobs) {
    const score::Scorer scorer;
    std::string out;
    std::size_t last_done = 0;
    score::score_rows(
        scorer, rows, jobs,
        [&](const score::RowResult& r) { out += score::record_json(r, false).dump() + "\n"; },
        [&](std::size_t done, std::size_t total) {
          EXPECT_GT(done, last_done);
          EXPECT_EQ(total, rows.size());
          last_done = done;
        });
    EXPECT_EQ(last_done, rows.size());
    return out;
  };
  const std::string one = run(1);
  EXPECT_EQ(run(3), one);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 11);
}

// ------------------------------------------------------------------------------------------
// Summary

nlohmann::ordered_json record(const std::string& id, const std::string& verdict,
                              const std::string& expected, const std::string& model,
                              std::optional<bool> match) {
  nlohmann::ordered_json r{{"id", id}, {"verdict", verdict}};
  r["expected"] = expected.empty() ? nlohmann::ordered_json(nullptr)
                                   : nlohmann::ordered_json{{"verdict", expected}};
  r["match"] = match ? nlohmann::ordered_json(*match) : nlohmann::ordered_json(nullptr);
  r["mismatch"] = match == false
                      ? nlohmann::ordered_json("expected " + expected + ", got " + verdict)
                      : nlohmann::ordered_json(nullptr);
  r["meta"] =
      model.empty() ? nlohmann::ordered_json::object() : nlohmann::ordered_json{{"model", model}};
  return r;
}

std::vector<nlohmann::ordered_json> sample_records() {
  return {record("a", "good", "good", "m1", true), record("b", "bad_logic", "good", "m1", false),
          record("c", "good", "", "m2", std::nullopt), record("d", "stuck", "stuck", "", true)};
}

TEST(ScoreSummary, CountsGroupsAndTheConfusionMatrix) {
  const score::Summary s = score::summarize(sample_records(), {"meta.model", "expected"});
  EXPECT_EQ(s.total.rows, 4u);
  EXPECT_EQ(s.total.pass_rate(), 0.5);
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.groups[0].key, (std::vector<std::string>{"(none)", "stuck"}));
  EXPECT_EQ(s.groups[1].key, (std::vector<std::string>{"m1", "good"}));
  EXPECT_EQ(s.groups[1].counts.rows, 2u);
  EXPECT_EQ(s.groups[2].key, (std::vector<std::string>{"m2", "(none)"}));
  EXPECT_EQ(s.with_expected, 3u);
  EXPECT_EQ(s.verdict_matches, 2u);
  EXPECT_EQ(s.full_matches, 2u);
  EXPECT_EQ(s.confusion[0][1], 1u);  // expected good, got bad_logic
  ASSERT_EQ(s.mismatches.size(), 1u);
  EXPECT_EQ(s.mismatches[0].id, "b");
  EXPECT_EQ(score::summary_exit_code(s), 1);
  EXPECT_EQ(score::summary_exit_code(score::summarize({sample_records()[0]}, {})), 0);
}

TEST(ScoreSummary, TextIsExact) {
  EXPECT_EQ(
      score::render_summary_text(score::summarize(sample_records(), {"meta.model"})),
      "4 rows · pass rate 50.0% (2 good)\n"
      "\n"
      "meta.model  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate  "
      "quality\n"
      "(none)         1     0          0            0      1           0      0       0.0%        "
      "-\n"
      "m1             2     1          1            0      0           0      0      50.0%        "
      "-\n"
      "m2             1     1          0            0      0           0      0     100.0%        "
      "-\n"
      "all            4     2          1            0      1           0      0      50.0%        "
      "-\n"
      "\n"
      "expected × actual (3 rows with an expected verdict):\n"
      "expected \\ actual  good  bad_logic  unreachable  stuck  lint_error  error  rows  "
      "matched\n"
      "good                  1          1            0      0           0      0     2    "
      "50.0%\n"
      "stuck                 0          0            0      1           0      0     1   "
      "100.0%\n"
      "verdict accuracy 2/3 (66.7%) · full match (verdict, counts, reason) 2/3 (66.7%)\n"
      "\n"
      "mismatches (1):\n"
      "  b: expected good, got bad_logic\n");
  EXPECT_EQ(score::render_summary_text(score::summarize({sample_records()[2]}, {})),
            "1 rows · pass rate 100.0% (1 good)\n"
            "\n"
            "group  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate  "
            "quality\n"
            "all       1     1          0            0      0           0      0     100.0%        "
            "-\n"
            "\n"
            "no row has an expected verdict\n");
}

TEST(ScoreSummary, CsvQuotesAndHasOneTable) {
  auto records = sample_records();
  records[0]["meta"]["model"] = "m,1 \"x\"";
  EXPECT_EQ(score::render_summary_csv(score::summarize(records, {"meta.model"})),
            "table,key,rows,good,bad_logic,unreachable,stuck,lint_error,error,rate,quality\n"
            "group,meta.model=(none),1,0,0,0,1,0,0,0.0000,\n"
            "group,\"meta.model=m,1 \"\"x\"\"\",1,1,0,0,0,0,0,1.0000,\n"
            "group,meta.model=m1,1,0,1,0,0,0,0,0.0000,\n"
            "group,meta.model=m2,1,1,0,0,0,0,0,1.0000,\n"
            "group,all,4,2,1,0,1,0,0,0.5000,\n"
            "expected,good,2,1,1,0,0,0,0,0.5000,\n"
            "expected,stuck,1,0,0,0,1,0,0,1.0000,\n"
            "expected,all,3,1,1,0,1,0,0,0.6667,\n");
}

TEST(ScoreSummary, CheckGroupByNamesTheField) {
  try {
    score::check_group_by({"meta.model", "model"}, "--group-by");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "unknown group-by field `model`; did you mean `meta.model`?");
  }
  EXPECT_NO_THROW(score::check_group_by({"meta.x", "expected", "source", "domain", "task"}, "g"));
  EXPECT_THROW(score::check_group_by({"meta."}, "g"), InputError);
}

TEST(ScoreSummary, AGroupByFieldNoRowHasIsRefused) {
  const score::Dataset dataset = score::parse_dataset(
      "{\"tree\": \"t.xml\", " + kDoor + ", \"meta\": {\"model\": \"m\", \"method\": \"x\"}}\n" +
          "{\"tree\": \"t.xml\", " + kDoor +
          ", \"meta\": {\"seed\": 3}}\n{\"meta\": {\"modle\": 1}}\n",
      "d.jsonl");
  EXPECT_NO_THROW(score::check_group_by_rows({"meta.model", "meta.seed", "expected", "task"},
                                             dataset, "--group-by"));
  try {
    // The unreadable third row's meta does not count: it is not read.
    score::check_group_by_rows({"meta.seed", "meta.modle"}, dataset, "--group-by");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(to_string(e.where()), "--group-by");
    EXPECT_EQ(e.message(),
              "no row of `d.jsonl` has the group-by field `meta.modle`; did you mean "
              "`meta.model`?");
    EXPECT_EQ(e.help(), "the rows' meta fields: meta.method, meta.model, meta.seed");
  }
  const score::Dataset bare = score::parse_dataset("{\"tree\": \"t.xml\", " + kDoor + "}\n", "b");
  try {
    score::check_group_by_rows({"meta.model"}, bare, "--group-by");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "no row of `b` has the group-by field `meta.model`");
    EXPECT_EQ(e.help(), "the rows have no `meta`");
  }
}

// ------------------------------------------------------------------------------------------
// Reading an earlier output

TEST(ScorePriorOutput, DropsATornLastLineAndRefusesAForeignFile) {
  const fs::path path = fs::temp_directory_path() / ("btcheck_prior_" + std::to_string(::getpid()));
  const auto write = [&](const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  };
  const std::string line1 = R"({"id":"a","verdict":"good","meta":{}})";
  write(line1 + "\n" + R"({"id":"b","verd)");
  score::PriorOutput prior = score::read_prior_output(path.string());
  ASSERT_EQ(prior.records.size(), 1u);
  EXPECT_EQ(prior.records[0]["id"], "a");
  EXPECT_EQ(prior.complete_bytes, line1.size() + 1);

  write(line1 + "\n{\"id\": 3}\n");
  try {
    score::read_prior_output(path.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(to_string(e.where()), path.string() + ":2:1");
    EXPECT_EQ(e.message(),
              "not a `btcheck score` record (an object with `id` and `verdict`); refusing to "
              "resume into this file");
  }
  write(line1 + "\n{x\n");
  EXPECT_THROW(score::read_prior_output(path.string()), InputError);
  fs::remove(path);
  EXPECT_TRUE(score::read_prior_output(path.string()).records.empty());
}

// ------------------------------------------------------------------------------------------
// The input hash and resuming

// A scratch copy of the door domain, task and a tree, removed when the test ends.
class DoorCopy {
 public:
  DoorCopy() : dir_(fs::temp_directory_path() / ("btcheck_hash_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path door = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/sim/door";
    for (const char* name : {"domain.json", "task.json", "jam_handled.xml"})
      fs::copy_file(door / name, dir_ / name);
  }
  ~DoorCopy() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  DoorCopy(const DoorCopy&) = delete;
  DoorCopy& operator=(const DoorCopy&) = delete;

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The input_hash of each row of `text`, a JSONL dataset in the copy's folder.
  std::vector<std::string> hashes(const std::string& text,
                                  const score::ScoreOptions& options = {}) const {
    score::Dataset dataset = score::parse_dataset(text, path("d.jsonl"));
    score::hash_inputs(dataset, options);
    std::vector<std::string> out;
    for (const auto& entry : dataset.rows)
      out.push_back(entry.input_hash);
    return out;
  }

 private:
  fs::path dir_;
};

const std::string kCopyRow =
    R"({"id": "a", "tree": "jam_handled.xml", "domain": "domain.json", "task": "task.json"})";

TEST(ScoreInputs, TheHashFollowsTheRowAndEveryFileItReads) {
  const DoorCopy copy;
  const std::string other = R"({"id": "b", "tree": "other.xml", "domain": "domain.json", )"
                            R"("task": "task.json"})";
  const std::string text = kCopyRow + "\n" + other + "\n";
  const std::vector<std::string> before = copy.hashes(text);
  ASSERT_EQ(before.size(), 2u);
  EXPECT_EQ(before[0].size(), 16u);
  EXPECT_NE(before[0], before[1]);
  EXPECT_EQ(copy.hashes(text), before);  // deterministic
  // A tree changes on disk: only its row's hash changes. A missing file that appears counts.
  std::ofstream(copy.path("jam_handled.xml"), std::ios::app) << "<!-- edited -->\n";
  std::vector<std::string> after = copy.hashes(text);
  EXPECT_NE(after[0], before[0]);
  EXPECT_EQ(after[1], before[1]);
  std::ofstream(copy.path("other.xml")) << "<root/>\n";
  EXPECT_NE(copy.hashes(text)[1], before[1]);
  // The domain and the task are read by both rows.
  const std::vector<std::string> base = copy.hashes(text);
  std::ofstream(copy.path("task.json"), std::ios::app) << "\n";
  after = copy.hashes(text);
  EXPECT_NE(after[0], base[0]);
  EXPECT_NE(after[1], base[1]);
  // The row's text, and its place (its records' messages name its line).
  const std::vector<std::string> now = copy.hashes(text);
  EXPECT_NE(copy.hashes(kCopyRow.substr(0, kCopyRow.size() - 1) + R"(, "why": "w"})" + "\n")[0],
            now[0]);
  EXPECT_NE(copy.hashes("\n" + text)[0], now[0]);
  // Options that change records count; the memo budget, which changes only the speed, not.
  score::ScoreOptions options;
  options.max_ticks = 7;
  EXPECT_NE(copy.hashes(text, options)[0], now[0]);
  options = {};
  options.lint_trees = false;
  EXPECT_NE(copy.hashes(text, options)[0], now[0]);
  options = {};
  options.memo_bytes = 1;
  EXPECT_EQ(copy.hashes(text, options)[0], now[0]);
}

TEST(ScoreInputs, TheInputsAreEveryFileRowsReadTransitively) {
  // A Code-BT row with a session (its rounds) and a task overlay naming a BDDL activity.
  const std::string dir = std::string(BTCHECK_SOURCE_DIR) + "/domains/household";
  score::Dataset dataset = score::parse_dataset(
      R"({"code": "activities/store_a_quilt/round2.py", )"
      R"("session": "activities/store_a_quilt/session.json", "domain": "domain.json", )"
      R"("task": "activities/store_a_quilt/task.json"})"
      "\n{\"broken\n",
      dir + "/d.jsonl");
  const std::vector<std::string> files = score::hash_inputs(dataset, {});
  const std::string activity =
      fs::path(dir + "/activities/store_a_quilt/../../bddl/store_a_quilt/problem0.bddl")
          .lexically_normal()
          .string();
  std::vector<std::string> expected{dir + "/d.jsonl",
                                    dir + "/activities/store_a_quilt/round2.py",
                                    dir + "/activities/store_a_quilt/session.json",
                                    dir + "/activities/store_a_quilt/round1.py",
                                    dir + "/domain.json",
                                    dir + "/activities/store_a_quilt/task.json",
                                    activity};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(files, expected);
  EXPECT_EQ(dataset.rows[1].input_hash.size(), 16u);  // unreadable rows are keyed too
}

TEST(ScoreResume, APlanKeepsOnlyTheRecordsThatStillHold) {
  const DoorCopy copy;
  score::Dataset dataset = score::parse_dataset(
      kCopyRow + "\n" + R"({"id": "b", "tree_xml": "<root/>", "domain": "domain.json", )" +
          R"("task": "task.json"})" +
          "\n{\"id\": \"c\", \"tree_xml\": \"<x/>\", \"task\": \"t\"}\n",
      copy.path("d.jsonl"));
  score::hash_inputs(dataset, {});
  const auto record = [](const std::string& id, const std::string& hash) {
    nlohmann::ordered_json r{{"id", id}, {"verdict", "good"}};
    if (!hash.empty()) r["input_hash"] = hash;
    return r;
  };
  const score::ResumePlan plan =
      score::plan_resume(dataset, {record("gone", "1"), record("b", dataset.rows[1].input_hash),
                                   record("a", "0000000000000000"), record("c", ""),
                                   record("gone", "2"), record("b", dataset.rows[1].input_hash)});
  ASSERT_EQ(plan.kept.size(), 3u);
  EXPECT_FALSE(plan.kept[0]);  // its key is out of date
  ASSERT_TRUE(plan.kept[1]);
  EXPECT_EQ((*plan.kept[1])["id"], "b");
  EXPECT_FALSE(plan.kept[2]);  // written without a key (an older btcheck)
  EXPECT_EQ(plan.changed, (std::vector<std::string>{"a", "c"}));  // in dataset order
  EXPECT_EQ(plan.dropped, (std::vector<std::string>{"gone", "gone"}));
}

}  // namespace
