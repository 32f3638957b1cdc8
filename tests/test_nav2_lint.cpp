// The 15 stock Nav2 navigator trees lint with no error against the shipped Nav2 domain: its
// leaves' free ports (planner ids, error codes) are parameters the verifier accepts, as the
// simulator does (docs/domain-format.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_test_support.hpp"
#include "shared_fixtures.hpp"

namespace btcheck::testing {
namespace {

TEST(Nav2Lint, StockTreesHaveNoErrorsAgainstTheNav2Domain) {
  BTCHECK_REQUIRE_SHARED();
  const std::string dir = "../shared/fixtures/external/nav2/nav2_bt_navigator/behavior_trees";
  int trees = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(BTCHECK_SOURCE_DIR) + "/" + dir)) {
    if (entry.path().extension() != ".xml") continue;
    const std::string tree = dir + "/" + entry.path().filename().string();
    const CliRun run =
        run_cli({"lint", tree, "--domain", "domains/nav2/domain.json", "--fail-on", "error"});
    EXPECT_EQ(run.exit_code, 0) << tree << "\n" << run.out << run.err;
    EXPECT_NE(run.out.find("0 errors"), std::string::npos) << tree << "\n" << run.out;
    ++trees;
  }
  EXPECT_EQ(trees, 15);
}

}  // namespace
}  // namespace btcheck::testing
