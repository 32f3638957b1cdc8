// Outputs never destroy inputs, write errors are exit 2, and <include>s stay inside the tree's
// folder: the CLI end of btcheck/diagnostics/files.hpp and tree::ReadOptions::include_roots.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_test_support.hpp"

namespace btcheck::testing {
namespace {

// A scratch copy of the kitchen fixture, so that a refusal that ever failed destroys nothing.
class CliOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("btcheck_outputs_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* name : {"good.xml", "bad_logic.xml", "domain.pddl", "task.pddl"})
      fs::copy_file(fs::path(BTCHECK_SOURCE_DIR) / "fixtures/sim/kitchen" / name, dir_ / name);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  std::string kitchen(const std::string& name) const {
    return slurp(fs::path(BTCHECK_SOURCE_DIR) / "fixtures/sim/kitchen" / name);
  }

  fs::path dir_;
};

TEST_F(CliOutputs, LintRefusesToOverwriteAnyInputWhateverItsSpelling) {
  fs::create_symlink(at("good.xml"), at("link.xml"));
  fs::create_hard_link(at("domain.pddl"), at("hard.pddl"));
  const std::vector<std::pair<std::string, std::string>> outputs{
      {at("good.xml"), at("good.xml")},       {(dir_ / "." / "good.xml").string(), at("good.xml")},
      {at("link.xml"), at("good.xml")},       {at("hard.pddl"), at("domain.pddl")},
      {at("domain.pddl"), at("domain.pddl")}, {at("task.pddl"), at("task.pddl")},
  };
  for (const auto& [output, victim] : outputs) {
    const std::string before = slurp(victim);
    const CliRun run = run_cli({"lint", at("good.xml"), "--domain", at("domain.pddl"), "--task",
                                at("task.pddl"), "-o", output});
    EXPECT_EQ(run.exit_code, 2) << output;
    EXPECT_NE(run.err.find("would overwrite an input"), std::string::npos) << run.err;
    EXPECT_EQ(slurp(victim), before) << output;
  }
  const CliRun run = run_cli({"lint", at("good.xml"), "-o", at("good.xml")});
  EXPECT_EQ(run.err, at("good.xml") + ": error: --output `" + at("good.xml") +
                         "` would overwrite an input: it is an input of this run\n"
                         "  help: write the output to a new file\n");
}

TEST_F(CliOutputs, ConvertRefusesToOverwriteItsInputAndWritesNewFilesWhole) {
  const CliRun refused = run_cli({"convert", at("good.xml"), "-o", at("good.xml")});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(slurp(at("good.xml")), kitchen("good.xml"));
  const CliRun written =
      run_cli({"convert", at("good.xml"), "--domain", at("domain.pddl"), "-o", at("good.py")});
  EXPECT_EQ(written.exit_code, 0) << written.err;
  EXPECT_NE(slurp(at("good.py")).find("def "), std::string::npos);
  // No temporary file is left beside the output.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_))
    ++entries;
  EXPECT_EQ(entries, 5u);
}

TEST_F(CliOutputs, WriteErrorsAreExitTwo) {
  const CliRun file = run_cli({"lint", at("good.xml"), "-o", "/dev/full"});
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_EQ(file.err, "/dev/full: error: cannot write `/dev/full`: No space left on device\n");
  // Standard output on a full disk.
  const std::string command =
      "cd " + shell_quote(BTCHECK_SOURCE_DIR) + " && " + shell_quote(BTCHECK_BINARY) +
      " simulate " + shell_quote(at("good.xml")) + " --domain " + shell_quote(at("domain.pddl")) +
      " --task " + shell_quote(at("task.pddl")) + " >/dev/full 2>" + shell_quote(at("err.txt"));
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(slurp(at("err.txt")),
            "<stdout>: error: cannot write the output: No space left on device\n");
}

// The include tests: a tree in `trees/` including files elsewhere.
class CliIncludes : public CliOutputs {
 protected:
  void SetUp() override {
    CliOutputs::SetUp();
    fs::create_directories(dir_ / "trees");
    fs::create_directories(dir_ / "common");
    std::ofstream(dir_ / "common" / "sub.xml")
        << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Sub\"><AlwaysSuccess/></BehaviorTree>"
           "</root>\n";
    std::ofstream(dir_ / "secret.txt") << "password=hunter2\n";
  }
  void write_tree(const std::string& include_path) {
    std::ofstream(dir_ / "trees" / "main.xml")
        << "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
           "  <include path=\""
        << include_path
        << "\"/>\n"
           "  <BehaviorTree ID=\"Main\"><SubTree ID=\"Sub\"/></BehaviorTree>\n"
           "</root>\n";
  }
};

TEST_F(CliIncludes, AnIncludeOutsideTheTreesFolderIsRefusedAtTheInclude) {
  write_tree("../common/sub.xml");
  const CliRun run = run_cli(
      {"simulate", at("trees/main.xml"), "--domain", at("domain.pddl"), "--task", at("task.pddl")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind(at("trees/main.xml") +
                              ":2:3: error: <include> of `../common/sub.xml` "
                              "resolves to `" +
                              fs::weakly_canonical(dir_ / "common/sub.xml").string() +
                              "`, outside the tree's folder",
                          0),
            0u)
      << run.err;
  // Allowed with --include-root.
  const CliRun lint = run_cli({"lint", at("trees/main.xml"), "--include-root", at("common")});
  EXPECT_EQ(lint.err, "");
  EXPECT_EQ(lint.out.find("BT015"), std::string::npos) << lint.out;
}

TEST_F(CliIncludes, ASymbolicLinkDoesNotLeadOutOfTheFolder) {
  fs::create_symlink(dir_ / "common" / "sub.xml", dir_ / "trees" / "sub.xml");
  write_tree("sub.xml");
  const CliRun run = run_cli({"lint", at("trees/main.xml")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("main.xml:2:3: error[BT015]: <include> of `sub.xml` resolves to"),
            std::string::npos)
      << run.out;
}

TEST_F(CliIncludes, AnAbsoluteIncludeIsRefusedAndNoLineOfItIsQuoted) {
  write_tree(at("secret.txt"));
  const CliRun run = run_cli({"lint", at("trees/main.xml")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out.find("hunter2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("outside the tree's folder"), std::string::npos) << run.out;
}

TEST_F(CliIncludes, AnIncludedFileThatIsNotATreeIsNeverQuoted) {
  // Inside the folder, so it is read, but it is not XML: a finding, without its text.
  std::ofstream(dir_ / "trees" / "notes.xml") << "password=hunter2\n";
  write_tree("notes.xml");
  const CliRun run = run_cli({"lint", at("trees/main.xml")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out.find("hunter2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("notes.xml:1: error[BT001]: malformed XML: bad text"), std::string::npos)
      << run.out;
}

}  // namespace
}  // namespace btcheck::testing

namespace btcheck::testing {
namespace {

TEST(CliCommands, AnUnknownCommandIsNamedWithADidYouMean) {
  const CliRun run = run_cli({"simulat", "x.xml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "btcheck: error: unknown command `simulat`; did you mean `simulate`?\n"
            "  help: the commands are simulate, api, lint, convert, score, check, plan, generate, "
            "loop, init; see btcheck --help\n");
  const CliRun other = run_cli({"frobnicate"});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_EQ(other.err.rfind("btcheck: error: unknown command `frobnicate`\n", 0), 0u) << other.err;
}

}  // namespace
}  // namespace btcheck::testing
