// `btcheck score` end to end: the exact summary bytes of each format over fixtures/score, the
// records (byte-identical for any --jobs with --no-time), --resume after an interrupted run,
// and the exit codes (0 all expectations met, 1 some not, 2 unusable input or options).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using btcheck::testing::CliRun;
using btcheck::testing::run_cli;
using btcheck::testing::slurp;

const std::string kDataset = "fixtures/score/dataset.jsonl";
const std::string kClean = "fixtures/score/clean.json";

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("btcheck_score_" + std::to_string(::getpid()) + "_" + name);
}

TEST(CliScore, CleanManifestExitsZeroWithTheTextSummary) {
  const CliRun run = run_cli({"score", kClean, "--group-by", "meta.kind"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out,
            "4 rows · pass rate 50.0% (2 good)\n"
            "\n"
            "meta.kind  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate\n"
            "mutant        2     0          1            1      0           0      0       0.0%\n"
            "reference     2     2          0            0      0           0      0     100.0%\n"
            "all           4     2          1            1      0           0      0      50.0%\n"
            "\n"
            "expected × actual (4 rows with an expected verdict):\n"
            "expected \\ actual  good  bad_logic  unreachable  stuck  lint_error  error  rows  "
            "matched\n"
            "good                  2          0            0      0           0      0     2   "
            "100.0%\n"
            "bad_logic             0          1            0      0           0      0     1   "
            "100.0%\n"
            "unreachable           0          0            1      0           0      0     1   "
            "100.0%\n"
            "verdict accuracy 4/4 (100.0%) · full match (verdict, counts, reason) 4/4 (100.0%)\n");
}

const std::string kDatasetText =
    "11 rows · pass rate 18.2% (2 good)\n"
    "\n"
    "meta.model  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate\n"
    "(none)         2     0          0            0      0           0      2       0.0%\n"
    "alpha          5     2          1            0      1           0      1      40.0%\n"
    "beta           4     0          3            0      0           1      0       0.0%\n"
    "all           11     2          4            0      1           1      3      18.2%\n"
    "\n"
    "expected × actual (8 rows with an expected verdict):\n"
    "expected \\ actual  good  bad_logic  unreachable  stuck  lint_error  error  rows  matched\n"
    "good                  2          1            0      0           0      0     3    66.7%\n"
    "bad_logic             0          3            0      0           0      1     4    75.0%\n"
    "lint_error            0          0            0      0           1      0     1   100.0%\n"
    "verdict accuracy 6/8 (75.0%) · full match (verdict, counts, reason) 6/8 (75.0%)\n"
    "\n"
    "mismatches (4):\n"
    "  xml-race: expected good, got bad_logic\n"
    "  missing-tree: expected bad_logic, got error: fixtures/score/dataset.jsonl:9:1: cannot "
    "open the tree file `fixtures/score/no_such_tree.xml`: no such file\n"
    "  bad-key: the row cannot be read: fixtures/score/dataset.jsonl:10:128: unknown key "
    "`expect` in a row; did you mean `expected`? (help: allowed keys: id, tree, tree_xml, code, "
    "code_text, response, response_text, session, domain, task, vary, oneof, max_ticks, "
    "expected, why, meta)\n"
    "  line 12: the row cannot be read: fixtures/score/dataset.jsonl:12:24: JSON syntax error "
    "while "
    "parsing value - unexpected end of input; expected '[', '{', or a literal\n";

TEST(CliScore, MixedDatasetExitsOneWithEveryFormat) {
  CliRun run = run_cli({"score", kDataset, "--group-by", "meta.model", "-q"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, kDatasetText);

  run = run_cli({"score", kDataset, "--group-by", "meta.model,meta.method", "--summary", "csv"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "table,key,rows,good,bad_logic,unreachable,stuck,lint_error,error,rate\n"
            "group,meta.model=(none);meta.method=(none),2,0,0,0,0,0,2,0.0000\n"
            "group,meta.model=alpha;meta.method=code,1,1,0,0,0,0,0,1.0000\n"
            "group,meta.model=alpha;meta.method=xml,4,1,1,0,1,0,1,0.2500\n"
            "group,meta.model=beta;meta.method=code,2,0,1,0,0,1,0,0.0000\n"
            "group,meta.model=beta;meta.method=xml,2,0,2,0,0,0,0,0.0000\n"
            "group,all,11,2,4,0,1,1,3,0.1818\n"
            "expected,good,3,2,1,0,0,0,0,0.6667\n"
            "expected,bad_logic,4,0,3,0,0,0,1,0.7500\n"
            "expected,lint_error,1,0,0,0,0,1,0,1.0000\n"
            "expected,all,8,2,4,0,0,1,1,0.7500\n");

  run = run_cli({"score", kDataset, "--group-by", "expected", "--summary", "markdown"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.out,
      "11 rows · pass rate 18.2% (2 good)\n"
      "\n"
      "| expected | rows | good | bad_logic | unreachable | stuck | lint_error | error | pass rate "
      "|\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
      "| (none) | 3 | 0 | 0 | 0 | 1 | 0 | 2 | 0.0% |\n"
      "| bad_logic | 4 | 0 | 3 | 0 | 0 | 0 | 1 | 0.0% |\n"
      "| good | 3 | 2 | 1 | 0 | 0 | 0 | 0 | 66.7% |\n"
      "| lint_error | 1 | 0 | 0 | 0 | 0 | 1 | 0 | 0.0% |\n"
      "| all | 11 | 2 | 4 | 0 | 1 | 1 | 3 | 18.2% |\n"
      "\n"
      "Expected × actual (8 rows with an expected verdict):\n"
      "\n"
      "| expected \\ actual | good | bad_logic | unreachable | stuck | lint_error | error | rows | "
      "matched |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
      "| good | 2 | 1 | 0 | 0 | 0 | 0 | 3 | 66.7% |\n"
      "| bad_logic | 0 | 3 | 0 | 0 | 0 | 1 | 4 | 75.0% |\n"
      "| lint_error | 0 | 0 | 0 | 0 | 1 | 0 | 1 | 100.0% |\n"
      "\n"
      "verdict accuracy 6/8 (75.0%) · full match (verdict, counts, reason) 6/8 (75.0%)\n"
      "\n"
      "Mismatches (4):\n"
      "\n"
      "- `xml-race`: expected good, got bad_logic\n"
      "- `missing-tree`: expected bad_logic, got error: fixtures/score/dataset.jsonl:9:1: cannot "
      "open the tree file `fixtures/score/no_such_tree.xml`: no such file\n"
      "- `bad-key`: the row cannot be read: fixtures/score/dataset.jsonl:10:128: unknown key "
      "`expect` in a row; did you mean `expected`? (help: allowed keys: id, tree, tree_xml, code, "
      "code_text, response, response_text, session, domain, task, vary, oneof, max_ticks, "
      "expected, why, meta)\n"
      "- `line 12`: the row cannot be read: fixtures/score/dataset.jsonl:12:24: JSON syntax error "
      "while parsing value - unexpected end of input; expected '[', '{', or a literal\n");

  run = run_cli({"score", kDataset, "--summary", "json"});
  EXPECT_EQ(run.exit_code, 1);
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["total"]["rows"], 11);
  EXPECT_EQ(summary["total"]["counts"]["lint_error"], 1);
  EXPECT_EQ(summary["confusion"]["matrix"]["good"]["bad_logic"], 1);
  EXPECT_EQ(summary["confusion"]["verdict_matches"], 6);
  EXPECT_EQ(summary["confusion"]["verdict_accuracy"], 0.75);
  EXPECT_EQ(summary["mismatches"].size(), 4u);
  EXPECT_EQ(summary["mismatches"][0]["id"], "xml-race");
  EXPECT_EQ(summary["groups"], nlohmann::json::array());
}

TEST(CliScore, RecordsAreTheSameBytesForAnyJobs) {
  const fs::path one = temp_file("j1.jsonl"), four = temp_file("j4.jsonl");
  const CliRun a =
      run_cli({"score", kDataset, "-o", one.string(), "--no-time", "-j", "1", "--summary", "none"});
  const CliRun b = run_cli(
      {"score", kDataset, "-o", four.string(), "--no-time", "-j", "4", "--summary", "none"});
  EXPECT_EQ(a.exit_code, 1) << a.err;
  EXPECT_EQ(b.exit_code, 1) << b.err;
  EXPECT_EQ(a.out, "");
  const std::string records = slurp(one);
  EXPECT_EQ(slurp(four), records);
  std::vector<nlohmann::json> lines;
  std::istringstream in(records);
  for (std::string line; std::getline(in, line);)
    lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_EQ(lines[0]["id"], "xml-good");
  EXPECT_FALSE(lines[0].contains("time_ms"));
  // The key --resume matches records by: 16 hex digits, its value tested in the library tests.
  const std::string hash = lines[0].at("input_hash").get<std::string>();
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos) << hash;
  lines[0].erase("input_hash");
  EXPECT_EQ(
      lines[0].dump(),
      R"({"counts":{"bad_logic":0,"good":2,"stuck":0,"unreachable":0},"domain":"fixtures/sim/door/domain.json","error":null,"expected":{"verdict":"good"},"findings":[],"id":"xml-good","initial_states":2,"match":true,"meta":{"method":"xml","model":"alpha"},"mismatch":null,"reasons":[],"source":"tree","task":"fixtures/sim/door/task.json","verdict":"good"})");
  EXPECT_EQ(lines[5]["verdict"], "lint_error");
  EXPECT_EQ(lines[5]["findings"][0]["file"], "fixtures/score/dataset.jsonl[code-unknown-api].py");
  EXPECT_EQ(lines[6]["verdict"], "bad_logic");
  EXPECT_EQ(lines[6]["source"], "response_text");
  EXPECT_EQ(lines[7]["verdict"], "stuck");
  EXPECT_EQ(lines[7]["counts"]["stuck"], 1);
  EXPECT_EQ(lines[10]["id"], "line 12");
  // Timed records carry time_ms.
  const CliRun timed = run_cli({"score", kClean, "-o", "-", "--summary", "none"});
  EXPECT_EQ(timed.exit_code, 0) << timed.err;
  EXPECT_TRUE(
      nlohmann::json::parse(timed.out.substr(0, timed.out.find('\n'))).at("time_ms").is_number());
  fs::remove(one);
  fs::remove(four);
}

TEST(CliScore, ResumeSkipsDoneRowsAndRedoesATornLine) {
  const fs::path full = temp_file("full.jsonl"), part = temp_file("part.jsonl");
  ASSERT_EQ(
      run_cli({"score", kDataset, "-o", full.string(), "--no-time", "--summary", "none"}).exit_code,
      1);
  const std::string records = slurp(full);
  // An interrupted run: four whole records and half of the fifth.
  std::size_t cut = 0;
  for (int i = 0; i < 4; ++i)
    cut = records.find('\n', cut) + 1;
  const std::size_t fifth_end = records.find('\n', cut);
  std::ofstream(part, std::ios::binary) << records.substr(0, cut + (fifth_end - cut) / 2);
  const CliRun resumed = run_cli({"score", kDataset, "-o", part.string(), "--no-time", "--resume",
                                  "--group-by", "meta.model"});
  EXPECT_EQ(resumed.exit_code, 1) << resumed.err;
  EXPECT_EQ(slurp(part), records);
  EXPECT_EQ(resumed.out, kDatasetText);  // the summary covers the earlier rows too
  // Nothing left to do: the same summary, the same file.
  const CliRun again = run_cli({"score", kDataset, "-o", part.string(), "--no-time", "--resume",
                                "--group-by", "meta.model"});
  EXPECT_EQ(again.out, kDatasetText);
  EXPECT_EQ(slurp(part), records);
  // A file that is not an earlier output is refused, and left alone.
  std::ofstream(part, std::ios::binary) << "{\"id\": \"x\"}\n";
  const CliRun refused = run_cli({"score", kDataset, "-o", part.string(), "--resume"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err,
            part.string() +
                ":1:1: error: not a `btcheck score` record (an object with `id` and `verdict`); "
                "refusing to resume into this file\n"
                "  help: give --output a new file, or leave out --resume to overwrite it\n");
  EXPECT_EQ(slurp(part), "{\"id\": \"x\"}\n");
  fs::remove(full);
  fs::remove(part);
}

TEST(CliScore, UnusableInputExitsTwo) {
  CliRun run = run_cli({"score", "fixtures/score/no_such.jsonl"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "fixtures/score/no_such.jsonl: error: cannot open `fixtures/score/no_such.jsonl`: no "
            "such file\n");
  run = run_cli({"score", "fixtures/score/enter.py"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "fixtures/score/enter.py:1:1: error: not a dataset: expected JSON Lines (one row "
            "object per line) or a JSON array of rows\n"
            "  help: see docs/score.md for the row format\n");
  run = run_cli({"score", kClean, "--resume"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "--resume: error: --resume needs the output file: give -o FILE\n"
            "  help: the records already in FILE are kept and their rows skipped\n");
  run = run_cli({"score", kClean, "--group-by", "model"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.substr(0, run.err.find('\n')),
            "--group-by: error: unknown group-by field `model`; did you mean `meta.model`?");
  run = run_cli({"score", kClean, "-o", "-"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.substr(0, run.err.find('\n')),
            "--output: error: the records (-o -) and the summary would both go to stdout");
  run = run_cli({"score", kClean, "--summary", "html"});
  EXPECT_EQ(run.exit_code, 2);
}

TEST(CliScore, SummaryOutWritesTheFile) {
  const fs::path out = temp_file("summary.md");
  const CliRun run =
      run_cli({"score", kClean, "--summary", "markdown", "--summary-out", out.string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(slurp(out).rfind("4 rows · pass rate 50.0% (2 good)\n\n| group | rows |", 0), 0u)
      << slurp(out);
  fs::remove(out);
}

}  // namespace
