// `btcheck score` end to end: the exact summary bytes of each format over fixtures/score, the
// records (byte-identical for any --jobs with --no-time), --resume after an interrupted run,
// and the exit codes (0 all expectations met, 1 some not, 2 unusable input or options).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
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
  EXPECT_EQ(
      run.out,
      "4 rows · pass rate 50.0% (2 good)\n"
      "\n"
      "meta.kind  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate  "
      "quality\n"
      "mutant        2     0          1            1      0           0      0       0.0%     "
      "75.0\n"
      "reference     2     2          0            0      0           0      0     100.0%    "
      "100.0\n"
      "all           4     2          1            1      0           0      0      50.0%     "
      "87.5\n"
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
    "meta.model  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate  quality\n"
    "(none)         2     0          0            0      0           0      2       0.0%        -\n"
    "alpha          5     2          1            0      1           0      1      40.0%     88.3\n"
    "beta           4     0          3            0      0           1      0       0.0%     66.7\n"
    "all           11     2          4            0      1           1      3      18.2%     79.0\n"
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
            "table,key,rows,good,bad_logic,unreachable,stuck,lint_error,error,rate,quality\n"
            "group,meta.model=(none);meta.method=(none),2,0,0,0,0,0,2,0.0000,\n"
            "group,meta.model=alpha;meta.method=code,1,1,0,0,0,0,0,1.0000,100.0\n"
            "group,meta.model=alpha;meta.method=xml,4,1,1,0,1,0,1,0.2500,84.4\n"
            "group,meta.model=beta;meta.method=code,2,0,1,0,0,1,0,0.0000,60.0\n"
            "group,meta.model=beta;meta.method=xml,2,0,2,0,0,0,0,0.0000,70.0\n"
            "group,all,11,2,4,0,1,1,3,0.1818,79.0\n"
            "expected,good,3,2,1,0,0,0,0,0.6667,\n"
            "expected,bad_logic,4,0,3,0,0,0,1,0.7500,\n"
            "expected,lint_error,1,0,0,0,0,1,0,1.0000,\n"
            "expected,all,8,2,4,0,0,1,1,0.7500,\n");

  run = run_cli({"score", kDataset, "--group-by", "expected", "--summary", "markdown"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.out,
      "11 rows · pass rate 18.2% (2 good)\n"
      "\n"
      "| expected | rows | good | bad_logic | unreachable | stuck | lint_error | error | pass rate "
      "| quality |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
      "| (none) | 3 | 0 | 0 | 0 | 1 | 0 | 2 | 0.0% | 80.0 |\n"
      "| bad_logic | 4 | 0 | 3 | 0 | 0 | 0 | 1 | 0.0% | 66.7 |\n"
      "| good | 3 | 2 | 1 | 0 | 0 | 0 | 0 | 66.7% | 91.1 |\n"
      "| lint_error | 1 | 0 | 0 | 0 | 0 | 1 | 0 | 0.0% | - |\n"
      "| all | 11 | 2 | 4 | 0 | 1 | 1 | 3 | 18.2% | 79.0 |\n"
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
  // The quality score (check/quality.hpp, tested there): its total and five dimensions.
  EXPECT_EQ(lines[0]["quality"]["total"], 100.0);
  EXPECT_EQ(lines[0]["quality"]["dimensions"].size(), 5u);
  EXPECT_TRUE(lines[5]["quality"].is_null());  // not simulated
  lines[0].erase("quality");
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
            "fixtures/score/no_such.jsonl: error: cannot open `fixtures/score/no_such.jsonl`: No "
            "such file or directory\n");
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

// ------------------------------------------------------------------------------------------
// Resume, output files, write errors (issue 13)

// A scratch folder with a dataset of door rows (absolute paths, so the dataset can live here),
// removed when the test ends.
class ScoreScratch {
 public:
  explicit ScoreScratch(const std::string& name) : dir_(temp_file(name)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~ScoreScratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  ScoreScratch(const ScoreScratch&) = delete;
  ScoreScratch& operator=(const ScoreScratch&) = delete;

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }

 private:
  fs::path dir_;
};

const std::string kDoorDir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/sim/door/";

// A JSONL row of the door domain; `dir` holds domain.json and task.json.
std::string door_row(const std::string& id, const std::string& tree,
                     const std::string& expected = "good", const std::string& dir = kDoorDir) {
  return "{\"id\": \"" + id + "\", \"tree\": \"" + tree + "\", \"domain\": \"" + dir +
         "domain.json\", \"task\": \"" + dir + "task.json\", \"expected\": \"" + expected + "\"}\n";
}

std::string five_rows() {
  std::string text;
  for (int i = 1; i <= 5; ++i)
    text += door_row("r" + std::to_string(i), kDoorDir + "jam_handled.xml");
  return text;
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The records a fresh run writes for the dataset, to compare a resumed output with.
std::string fresh_records(const ScoreScratch& scratch, const std::string& dataset) {
  const std::string out = scratch.path("fresh.jsonl");
  run_cli({"score", dataset, "-o", out, "--no-time", "--summary", "none"});
  const std::string records = slurp(out);
  fs::remove(out);
  return records;
}

const std::string kFiveGood =
    "5 rows · pass rate 100.0% (5 good)\n"
    "\n"
    "group  rows  good  bad_logic  unreachable  stuck  lint_error  error  pass rate  quality\n"
    "all       5     5          0            0      0           0      0     100.0%    100.0\n"
    "\n"
    "expected × actual (5 rows with an expected verdict):\n"
    "expected \\ actual  good  bad_logic  unreachable  stuck  lint_error  error  rows  matched\n"
    "good                  5          0            0      0           0      0     5   100.0%\n"
    "verdict accuracy 5/5 (100.0%) · full match (verdict, counts, reason) 5/5 (100.0%)\n";

TEST(CliScore, ResumeDropsTheRecordsOfRowsThatLeftTheDataset) {
  const ScoreScratch scratch("left");
  const std::string dataset = scratch.path("d.jsonl"), out = scratch.path("out.jsonl");
  scratch.write("d.jsonl", five_rows() + "{broken\n");
  CliRun run = run_cli({"score", dataset, "-o", out, "--no-time", "--summary", "none"});
  EXPECT_EQ(run.exit_code, 1) << run.err;  // the unreadable line never passes
  EXPECT_EQ(line_count(slurp(out)), 6u);
  scratch.write("d.jsonl", five_rows());  // the broken line is gone
  run = run_cli({"score", dataset, "-o", out, "--no-time", "--resume"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, kFiveGood);
  EXPECT_EQ(run.err, "note: `" + out +
                         "`: 1 record of rows no longer in the dataset left out of the output "
                         "and the summary: `line 6`\n");
  EXPECT_EQ(slurp(out), fresh_records(scratch, dataset));
  EXPECT_EQ(line_count(slurp(out)), 5u);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(CliScore, ResumeScoresAgainTheRowsWhoseContentOrFilesChanged) {
  const ScoreScratch scratch("changed");
  const std::string dataset = scratch.path("d.jsonl"), out = scratch.path("out.jsonl");
  const std::string tree = scratch.path("t.xml");
  fs::copy_file(kDoorDir + "jam_handled.xml", tree);
  const auto rows = [&](const std::string& second_expected) {
    return door_row("r1", kDoorDir + "jam_handled.xml") +
           door_row("r2", kDoorDir + "jam_handled.xml", second_expected) + door_row("r3", tree);
  };
  scratch.write("d.jsonl", rows("good"));
  ASSERT_EQ(run_cli({"score", dataset, "-o", out, "--no-time", "-q"}).exit_code, 0);
  // r2's row changes (its expectation), r3's tree changes on disk: both are scored again.
  scratch.write("d.jsonl", rows("bad_logic"));
  fs::copy_file(kDoorDir + "jam_unhandled.xml", tree, fs::copy_options::overwrite_existing);
  const CliRun run =
      run_cli({"score", dataset, "-o", out, "--no-time", "--resume", "--summary", "none"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "note: `" + out +
                         "`: 2 rows changed since they were scored (the row, a file it reads, or "
                         "an option), scored again: `r2`, `r3`\n");
  const std::string records = slurp(out);
  EXPECT_EQ(records, fresh_records(scratch, dataset));
  std::istringstream in(records);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1]["expected"]["verdict"], "bad_logic");
  EXPECT_EQ(lines[1]["mismatch"], "expected bad_logic, got good");
  EXPECT_EQ(lines[2]["verdict"], "bad_logic");
  // An option that changes records (here the tick bound) is part of the key too.
  const CliRun ticks = run_cli({"score", dataset, "-o", out, "--no-time", "--resume", "--max-ticks",
                                "50", "--summary", "none"});
  EXPECT_EQ(ticks.err, "note: `" + out +
                           "`: 3 rows changed since they were scored (the row, a file it reads, "
                           "or an option), scored again: `r1`, `r2`, `r3`\n");
}

TEST(CliScore, ResumeContinuesFromThePartialFileOfAKilledRun) {
  const ScoreScratch scratch("killed");
  const std::string dataset = scratch.path("d.jsonl"), out = scratch.path("out.jsonl");
  scratch.write("d.jsonl", five_rows());
  const std::string records = fresh_records(scratch, dataset);
  // A killed run: the output as an earlier run left it, and two records and a half in the
  // partial file.
  scratch.write("out.jsonl", "{\"id\":\"old\",\"verdict\":\"good\"}\n");
  std::size_t cut = records.find('\n', records.find('\n') + 1) + 1;
  scratch.write("out.jsonl.partial", records.substr(0, cut + 40));
  const CliRun run = run_cli({"score", dataset, "-o", out, "--no-time", "--resume"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, kFiveGood);
  EXPECT_EQ(run.err, "note: resuming from `" + out + ".partial`, left by an interrupted run\n");
  EXPECT_EQ(slurp(out), records);
  EXPECT_FALSE(fs::exists(out + ".partial"));
  // Without --resume a partial file is replaced, and said so.
  scratch.write("out.jsonl.partial", records.substr(0, cut));
  const CliRun fresh = run_cli({"score", dataset, "-o", out, "--no-time", "--summary", "none"});
  EXPECT_EQ(fresh.exit_code, 0);
  EXPECT_EQ(fresh.err, "note: replacing `" + out +
                           ".partial`, left by an interrupted run (--resume would continue it)\n");
  EXPECT_EQ(slurp(out), records);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(CliScore, AFailedRunLeavesTheOutputAsItWas) {
  const ScoreScratch scratch("failed");
  const std::string dataset = scratch.path("d.jsonl"), out = scratch.path("out.jsonl");
  scratch.write("d.jsonl", five_rows());
  scratch.write("out.jsonl", "earlier\n");
  // The partial file on a full disk: the first record cannot be written.
  fs::create_symlink("/dev/full", out + ".partial");
  const CliRun run = run_cli({"score", dataset, "-o", out, "--summary", "none"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "note: replacing `" + out +
                         ".partial`, left by an interrupted run (--resume would continue it)\n" +
                         out + ".partial: error: cannot write `" + out +
                         ".partial`: No space left on device\n");
  EXPECT_EQ(slurp(out), "earlier\n");
}

TEST(CliScore, WriteErrorsExitTwo) {
  CliRun run = run_cli({"score", kClean, "-o", "/dev/full", "--summary", "none"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "/dev/full: error: cannot write `/dev/full`: No space left on device\n");
  run = run_cli({"score", kClean, "--summary-out", "/dev/full"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "/dev/full: error: cannot write `/dev/full`: No space left on device\n");
  // stdout on a full disk: the summary, and the records of -o -.
  for (const std::string options : {"", " -o - --summary none"}) {
    const std::string err = temp_file("full.err").string();
    const std::string command = "cd " + btcheck::testing::shell_quote(BTCHECK_SOURCE_DIR) + " && " +
                                btcheck::testing::shell_quote(BTCHECK_BINARY) + " score " + kClean +
                                options + " >/dev/full 2>" + err;
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << options;
    EXPECT_EQ(slurp(err), "<stdout>: error: cannot write the output: No space left on device\n");
    fs::remove(err);
  }
  // --resume into a device is refused: there is nothing to read back, nothing to replace.
  run = run_cli({"score", kClean, "-o", "/dev/null", "--resume"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "/dev/null: error: --resume needs a regular file to resume into; `/dev/null` is not "
            "one\n");
}

TEST(CliScore, OutputsThatAreInputsAreRefused) {
  const ScoreScratch scratch("inputs");
  const std::string dataset = scratch.path("d.jsonl");
  const std::string tree = scratch.path("t.xml");
  // Copies: were a refusal to fail, the test must not destroy the fixtures.
  fs::copy_file(kDoorDir + "jam_handled.xml", tree);
  fs::copy_file(kDoorDir + "domain.json", scratch.path("domain.json"));
  fs::copy_file(kDoorDir + "task.json", scratch.path("task.json"));
  const std::string rows = door_row("r1", tree, "good", scratch.path(""));
  scratch.write("d.jsonl", rows);
  fs::create_symlink("d.jsonl", scratch.path("link.jsonl"));
  fs::create_hard_link(tree, scratch.path("hard.xml"));
  const auto refused = [&](std::vector<std::string> args, const std::string& message) {
    args.insert(args.begin(), {"score", dataset});
    const CliRun run = run_cli(args);
    EXPECT_EQ(run.exit_code, 2) << message;
    EXPECT_EQ(run.err, message + "\n  help: write the output to a new file\n");
    EXPECT_EQ(slurp(dataset), rows);
  };
  const std::string same = " would overwrite an input: it is the same file as `";
  refused({"-o", dataset}, dataset + ": error: --output `" + dataset +
                               "` would overwrite an input: it is an input of this run");
  const std::string other_spelling = scratch.path("./d.jsonl");
  refused({"-o", other_spelling}, other_spelling + ": error: --output `" + other_spelling + "`" +
                                      same + dataset + "`, an input of this run");
  const std::string link = scratch.path("link.jsonl");
  refused({"-o", link},
          link + ": error: --output `" + link + "`" + same + dataset + "`, an input of this run");
  const std::string hard = scratch.path("hard.xml");
  refused({"-o", hard},
          hard + ": error: --output `" + hard + "`" + same + tree + "`, an input of this run");
  const std::string task = scratch.path("task.json"), domain = scratch.path("domain.json");
  refused({"-o", task}, task + ": error: --output `" + task +
                            "` would overwrite an input: it is an input of this run");
  refused({"--summary-out", domain}, domain + ": error: --summary-out `" + domain +
                                         "` would overwrite an input: it is an input of this run");
  EXPECT_EQ(slurp(task), slurp(kDoorDir + "task.json"));
  EXPECT_EQ(slurp(domain), slurp(kDoorDir + "domain.json"));
  // The partial file beside the output is written too.
  scratch.write("out.jsonl.partial", rows);
  const std::string partial_dataset = scratch.path("out.jsonl.partial");
  CliRun run = run_cli({"score", partial_dataset, "-o", scratch.path("out.jsonl")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.substr(0, run.err.find('\n')),
            partial_dataset + ": error: --output `" + partial_dataset +
                "` would overwrite an input: it is an input of this run");
  EXPECT_EQ(slurp(partial_dataset), rows);
  // The two outputs are not one file, also before either exists.
  const std::string out = scratch.path("out.jsonl");
  run = run_cli({"score", dataset, "-o", out, "--summary-out", scratch.path("./out.jsonl")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, scratch.path("./out.jsonl") + ": error: --summary-out `" +
                         scratch.path("./out.jsonl") + "` is the same file as `" + out +
                         "`, which --output writes: one would overwrite the other\n"
                         "  help: give each output its own file\n");
  EXPECT_FALSE(fs::exists(out));
  // Nor is the HTML report (docs/pictures.md).
  run = run_cli({"score", dataset, "-o", out, "--html", scratch.path("./out.jsonl")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, scratch.path("./out.jsonl") + ": error: --html `" +
                         scratch.path("./out.jsonl") + "` is the same file as `" + out +
                         "`, which --output writes: one would overwrite the other\n"
                         "  help: give each output its own file\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliScore, AGroupByFieldNoRowHasIsAnError) {
  const CliRun run = run_cli({"score", kDataset, "--group-by", "meta.modle"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "--group-by: error: no row of `fixtures/score/dataset.jsonl` has the group-by field "
            "`meta.modle`; did you mean `meta.model`?\n"
            "  help: the rows' meta fields: meta.method, meta.model\n");
}

TEST(CliScore, PrettyPrintedJsonlGetsOneMessage) {
  const ScoreScratch scratch("pretty");
  scratch.write("p.jsonl", "{\n  \"id\": \"a\",\n  \"tree\": \"t.xml\"\n}\n");
  const std::string dataset = scratch.path("p.jsonl");
  const CliRun run = run_cli({"score", dataset});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, dataset + ":1:1: error: `" + dataset +
                         "` holds one JSON object spread over lines 1 to 4, not JSON Lines (one "
                         "row object per line)\n"
                         "  help: write each row on one line (`jq -c . FILE` does), or make the "
                         "file a manifest: a JSON array of rows\n");
}

}  // namespace
