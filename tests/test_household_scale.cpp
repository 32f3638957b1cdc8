// Issue 10, item 7 on three BEHAVIOR-1K activity definitions read in place: plan, generate in
// the tamp style and simulate, through the CLI, as bench/scale/household_scale.cpp does for all
// of them (docs/household-scale.md); and an activity the library cannot express.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_test_support.hpp"
#include "shared_fixtures.hpp"

namespace btcheck::testing {
namespace {

std::string activity(const std::string& name) {
  return shared_external("bddl/bddl/activity_definitions/" + name + "/problem0.bddl");
}

TEST(HouseholdScale, PlannedGeneratedAndGood) {
  BTCHECK_REQUIRE_SHARED();
  const fs::path out = fs::temp_directory_path() / ("btcheck_scale_" + std::to_string(getpid()));
  for (const std::string name :
       {"bringing_in_mail", "emptying_ashtray", "adding_chemicals_to_pool"}) {
    const auto plan =
        run_cli({"plan", "-d", "domains/household/domain.json", "-t", activity(name)});
    EXPECT_EQ(plan.exit_code, 0) << name << plan.err;
    EXPECT_NE(plan.out.find("; cost 7\n"), std::string::npos) << name << plan.out;
    fs::remove_all(out);
    const auto generated = run_cli({"generate", "-d", "domains/household/domain.json", "-t",
                                    activity(name), "-o", out.string()});
    EXPECT_EQ(generated.exit_code, 0) << name << generated.err;
    const auto simulated =
        run_cli({"simulate", (out / "task_level.xml").string(), "-d",
                 "domains/household/domain.json", "-t", activity(name), "--no-coverage"});
    EXPECT_EQ(simulated.exit_code, 0) << name << simulated.out;
    EXPECT_NE(simulated.out.find(": good in its one initial state\n"), std::string::npos)
        << name << simulated.out;
  }
  fs::remove_all(out);
}

// Activities the library cannot express, proven unsolvable without search, with the reason.
TEST(HouseholdScale, UnsolvableActivitiesSayWhy) {
  BTCHECK_REQUIRE_SHARED();
  struct Case {
    std::string activity, out;
  };
  for (const Case& c : std::vector<Case>{
           // Boiled water is a new object (`future`/`real` in BDDL); no action creates one.
           {"boil_water",
            "; unsolvable: the goal atom (real cooked__water.n.01_1) is unreachable: no sequence "
            "of actions makes it true, even ignoring every delete (relaxed reachability)\n"},
           // The only tool is a tissue, which is no cleaning tool: no ground action that can
           // apply deletes the dirt, which relaxed reachability (adds only) cannot see.
           {"clean_a_watch",
            "; unsolvable: the goal needs (covered watch.n.01_1 dirt.n.02_1) false, but it is "
            "true initially and no action that can ever apply deletes it\n"}}) {
    const auto plan =
        run_cli({"plan", "-d", "domains/household/domain.json", "-t", activity(c.activity)});
    EXPECT_EQ(plan.exit_code, 1) << c.activity;
    EXPECT_EQ(plan.out, c.out);
  }
}

}  // namespace
}  // namespace btcheck::testing
