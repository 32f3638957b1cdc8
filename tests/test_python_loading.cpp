// libpython is opened at first use, not linked (docs/codebt.md, "Loading Python"): the CLI has
// no DT_NEEDED entry for it, XML commands run without it, and Code-BT input without it is an
// unusable input (exit 2) that says what to install. BTCHECK_LIBPYTHON, which the loader opens
// instead of the library btcheck was built against, makes Python unloadable here.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "cli_test_support.hpp"

namespace {

using btcheck::testing::CliRun;
using btcheck::testing::run_cli;

const std::string kNoPython = "BTCHECK_LIBPYTHON=/nonexistent/libpython3.11.so.1.0";

// `command`'s standard output.
std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0;)
    out.append(buffer, n);
  return out;
}

TEST(PythonLoading, TheCliIsNotLinkedWithLibpython) {
  const std::string dynamic =
      output_of("readelf -d " + btcheck::testing::shell_quote(BTCHECK_BINARY));
  ASSERT_NE(dynamic.find("(NEEDED)"), std::string::npos) << "readelf did not run:\n" << dynamic;
  EXPECT_EQ(dynamic.find("libpython"), std::string::npos) << dynamic;
}

TEST(PythonLoading, XmlSimulateRunsWithoutLibpython) {
  const std::vector<std::string> args{"simulate", "fixtures/sim/door/jam_handled.xml",
                                      "--domain", "fixtures/sim/door/domain.json",
                                      "--task",   "fixtures/sim/door/task.json"};
  const CliRun with = run_cli(args);
  const CliRun without = run_cli(args, kNoPython);
  EXPECT_EQ(without.exit_code, 0) << without.err;
  EXPECT_EQ(without.err, "");
  EXPECT_EQ(without.out, with.out);
}

TEST(PythonLoading, CodeWithoutLibpythonIsUnusableInputNamingThePackage) {
  const CliRun run = run_cli(
      {"lint", "fixtures/codebt/serve/serve.py", "--domain", "fixtures/codebt/serve/domain.json"},
      kNoPython);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "fixtures/codebt/serve/serve.py: error: the Code-BT parser needs Python 3.11's shared "
            "library, and /nonexistent/libpython3.11.so.1.0 cannot be loaded "
            "(/nonexistent/libpython3.11.so.1.0: cannot open shared object file: No such file or "
            "directory)\n"
            "  help: install it (Debian, Ubuntu: `apt install libpython3.11`; elsewhere the "
            "package that holds libpython3.11.so), or set BTCHECK_LIBPYTHON to its path; XML "
            "trees need no Python\n");
}

TEST(PythonLoading, ALibraryThatIsNotPythonIsRefused) {
  const CliRun run =
      run_cli({"simulate", "fixtures/codebt/serve/serve.py", "--domain",
               "fixtures/codebt/serve/domain.json", "--task", "fixtures/codebt/serve/task.json"},
              "BTCHECK_LIBPYTHON=libm.so.6");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("fixtures/codebt/serve/serve.py: error: libm.so.6 has no "
                          "`Py_IsInitialized`: it is not Python 3.11's library\n",
                          0),
            0u)
      << run.err;
}

// Python's extension modules (here the codec of a `# coding: euc_jp` cookie, from lib-dynload)
// find libpython's symbols in the global scope: the library is opened RTLD_GLOBAL.
TEST(PythonLoading, ExtensionCodecsLoadInTheOpenedInterpreter) {
  const std::string path = ::testing::TempDir() + "btcheck_euc_jp.py";
  std::ofstream(path, std::ios::binary)
      << "# coding: euc_jp\ndef main():\n"
         "    \"\"\"Goes.\"\"\"\n    return go_to(\"\xa4\xa2\")\n";
  const CliRun run = run_cli({"lint", path, "--domain", "fixtures/codebt/serve/domain.json"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.out.find("return go_to(\"\xe3\x81\x82\")"), std::string::npos) << run.out;
  std::remove(path.c_str());
}

}  // namespace
