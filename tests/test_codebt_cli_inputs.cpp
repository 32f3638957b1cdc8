// Code-BT input end to end through `btcheck`: encodings of .py files and of responses, the
// capped reader for code, context and responses, and a 50,000-line function through lint,
// convert and simulate.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_test_support.hpp"
#include "codebt_long_code.hpp"

namespace {

using btcheck::testing::CliRun;
using btcheck::testing::run_cli;
namespace fs = std::filesystem;

const std::string kDomain = "fixtures/codebt/serve/domain.json";
const std::string kTask = "fixtures/codebt/serve/task.json";
const std::string kEncoding = "fixtures/codebt/encoding/";

// A folder of its own under the temporary directory, removed afterwards.
class CodeBtCliInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("btcheck_codebt_inputs_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string put(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }

  fs::path dir_;
};

// A latin-1 file is decoded as its cookie says: the finding's column counts its characters and
// the line is quoted in UTF-8.
TEST_F(CodeBtCliInputs, Latin1FileIsDecoded) {
  const CliRun run = run_cli({"lint", kEncoding + "latin1.py", "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.out,
            "fixtures/codebt/encoding/latin1.py:4:22: error[CB015]: `go_to` takes 1 argument, 2 "
            "given\n"
            "    if go_to(\"caf\xc3\xa9\", vite):\n"
            "                     ^~~~\n"
            "  help: call it as `go_to(target)`\n"
            "1 error, 0 warnings\n");
}

TEST_F(CodeBtCliInputs, ByteOrderMarkIsAccepted) {
  const CliRun run = run_cli({"lint", kEncoding + "bom.py", "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(run.out, "0 errors, 0 warnings\n");
}

TEST_F(CodeBtCliInputs, UnknownCookieIsAnErrorAtTheCookie) {
  const CliRun run = run_cli({"lint", kEncoding + "unknown_cookie.py", "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out,
            "fixtures/codebt/encoding/unknown_cookie.py:1:15: error[CB001]: unknown encoding: "
            "klingon\n"
            "# -*- coding: klingon -*-\n"
            "              ^~~~~~~\n"
            "  help: save the code as UTF-8, or name its encoding on line 1 or 2: `# -*- coding: "
            "latin-1 -*-` (PEP 263)\n"
            "1 error, 0 warnings\n");
}

// A response's code is a JSON string, Unicode already: its cookie is a comment.
TEST_F(CodeBtCliInputs, CookieInAResponseIsAComment) {
  const CliRun run = run_cli({"lint", kEncoding + "cookie_response.json", "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(run.out, "0 errors, 0 warnings\n");
}

// Code, context rounds and responses go through the capped reader: a device is read up to the
// cap, not for ever; a folder is refused by name.
TEST_F(CodeBtCliInputs, CodeIsReadWithTheCappedReader) {
  fs::create_symlink("/dev/zero", dir_ / "zero.py");
  const std::string zero = (dir_ / "zero.py").string();
  CliRun run = run_cli({"lint", zero, "--domain", kDomain});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, zero + ": error: `" + zero +
                         "` does not end: more than 64 MiB read from a pipe or device, the input "
                         "size limit\n");
  run = run_cli({"lint", "fixtures/codebt/serve/serve.py", "--domain", kDomain, "--context",
                 "fixtures/codebt"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "fixtures/codebt: error: `fixtures/codebt` is a directory, not a code file\n");
  run = run_cli({"api", kDomain, "--selection", "fixtures/codebt"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "fixtures/codebt: error: `fixtures/codebt` is a directory, not a response file\n");
}

// `convert -o` writes through the atomic writer, which refuses to write over an input.
TEST_F(CodeBtCliInputs, ConvertNeverWritesOverItsInput) {
  const std::string code =
      btcheck::testing::slurp(BTCHECK_SOURCE_DIR "/fixtures/codebt/serve/serve.py");
  const std::string plan = put("plan.py", code);
  CliRun run = run_cli({"convert", plan, "--domain", kDomain, "-o", plan});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, plan + ": error: --output `" + plan +
                         "` would overwrite an input: it is an input of this run\n"
                         "  help: write the output to a new file\n");
  EXPECT_EQ(btcheck::testing::slurp(plan), code);
  const std::string xml = (dir_ / "tree.xml").string();
  run = run_cli({"convert", plan, "--domain", kDomain, "-o", xml});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(btcheck::testing::slurp(xml).find("<BehaviorTree ID=\"serve_cup\">"),
            std::string::npos);
}

// The embedded interpreter prints nothing of its own: compiling code with 21 nested loops (to
// find "too many statically nested blocks") warns about `x = 1 is 1`, silently.
TEST_F(CodeBtCliInputs, PythonWarningsAreNotPrinted) {
  std::string code = "def f():\n    x = 1 is 1\n";
  for (int i = 1; i <= 21; ++i)
    code += std::string(static_cast<std::size_t>(4 * i), ' ') + "for x in y():\n";
  code += std::string(88, ' ') + "pass\n";
  const std::string plan = put("warn.py", code);
  const CliRun run = run_cli({"lint", plan, "--domain", kDomain, "--format", "github"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("line=23,col=85,endLine=24,endColumn=93,title=CB001::too many "
                         "statically nested blocks"),
            std::string::npos)
      << run.out;
}

// The tree of a 50,000-line function converts (one Sequence of 50,001 leaves) and simulates.
TEST_F(CodeBtCliInputs, FiftyThousandLinesConvertAndSimulate) {
  const std::string plan = put(
      "plan.py",
      btcheck::codebt::testing::long_code(btcheck::codebt::testing::LongCode::and_chain, 50000));
  const std::string xml = (dir_ / "tree.xml").string();
  CliRun run = run_cli({"convert", plan, "--domain", kDomain, "--allow-and-or", "-o", xml});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const std::string tree = btcheck::testing::slurp(xml);
  std::size_t leaves = 0;
  for (std::size_t at = tree.find("<Condition"); at != std::string::npos;
       at = tree.find("<Condition", at + 1))
    ++leaves;
  EXPECT_EQ(leaves, 50000u);
  run = run_cli({"simulate", plan, "--domain", kDomain, "--task", kTask, "--allow-and-or"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.out.find("coverage: 50002 of 50002 nodes ticked"), std::string::npos) << run.out;
}

// A chain of 2,000 functions, each calling the one before, converts; simulating it expands the
// SubTrees past the simulator's depth limit, which is a clear error (exit 2), not a hang.
TEST_F(CodeBtCliInputs, DeepSubTreeChainIsAClearError) {
  std::string code = "def f0():\n    \"\"\"The first.\"\"\"\n    return True\n";
  for (int i = 1; i < 2000; ++i)
    code += "def f" + std::to_string(i) + "():\n    \"\"\"Next.\"\"\"\n    if f" +
            std::to_string(i - 1) + "():\n        return True\n    else:\n        return False\n";
  const std::string plan = put("chain.py", code);
  CliRun run = run_cli({"convert", plan, "--domain", kDomain, "-o", (dir_ / "t.xml").string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  run = run_cli({"simulate", plan, "--domain", kDomain, "--task", kTask});
  EXPECT_EQ(run.exit_code, 2);
  // Counted before anything is built, and reported at the main function (`def f1999`).
  EXPECT_EQ(run.err, plan +
                         ":11992:1: error: the tree is deeper than 1024 levels once its SubTrees "
                         "are expanded (2000)\n");
}

}  // namespace
