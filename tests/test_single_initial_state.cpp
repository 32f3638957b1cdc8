// The paper's conditions (DomainOptions::single_initial_state, `--single-initial-state`): each
// task keeps the one initial state its source writes, and a tree that fails only in the
// uncertainty this project adds passes there.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "btcheck/domain/load.hpp"
#include "cli_test_support.hpp"

namespace btcheck {
namespace {

const std::string kHousehold = BTCHECK_SOURCE_DIR "/domains/household/";
const std::string kFridge = kHousehold + "activities/clearing_food_from_table_into_fridge/";

bool holds_initially(const domain::Task& task, const std::string& atom) {
  return std::any_of(task.init.begin(), task.init.end(),
                     [&](const domain::GroundAtom& a) { return to_string(a) == atom; });
}

TEST(SingleInitialState, AnActivityKeepsItsOwnInit) {
  const domain::DomainAndTask strict =
      domain::load_domain_and_task(kHousehold + "domain.json", kFridge + "task.json");
  ASSERT_EQ(strict.task.unknown.size(), 1u);
  EXPECT_EQ(to_string(strict.task.unknown[0]), "(open electric_refrigerator.n.01_1)");
  const domain::DomainAndTask paper =
      domain::load_domain_and_task(kHousehold + "domain.json", kFridge + "task.json",
                                   {.annotates = {}, .single_initial_state = true});
  EXPECT_TRUE(paper.task.unknown.empty());
  EXPECT_TRUE(paper.task.one_of.empty());
  // The activity's :init does not open the fridge; its other facts are all there.
  EXPECT_FALSE(holds_initially(paper.task, "(open electric_refrigerator.n.01_1)"));
  EXPECT_EQ(paper.task.init.size(), strict.task.init.size());
}

TEST(SingleInitialState, AnExactlyOneGroupKeepsItsFirstAtom) {
  const std::string dir = BTCHECK_SOURCE_DIR "/domains/household/activities/emptying_ashtray/";
  const domain::DomainAndTask strict =
      domain::load_domain_and_task(kHousehold + "domain.json", dir + "task.json");
  ASSERT_EQ(strict.task.one_of.size(), 1u);
  const domain::DomainAndTask paper =
      domain::load_domain_and_task(kHousehold + "domain.json", dir + "task.json",
                                   {.annotates = {}, .single_initial_state = true});
  EXPECT_TRUE(paper.task.one_of.empty());
  // A BDDL overlay's group is the overlay's: the activity's own :init decides.
  EXPECT_TRUE(holds_initially(paper.task, "(inside cigarette.n.01_1 ashtray.n.01_1)"));
  EXPECT_FALSE(holds_initially(paper.task, "(ontop cigarette.n.01_1 breakfast_table.n.01_1)"));

  const std::string door = BTCHECK_SOURCE_DIR "/fixtures/sim/door/";
  const domain::DomainAndTask plain = domain::load_domain_and_task(
      door + "domain.json", door + "task.json", {.annotates = {}, .single_initial_state = true});
  EXPECT_TRUE(plain.task.unknown.empty());
  EXPECT_FALSE(holds_initially(plain.task, "(door-open)"));  // unknown atoms are false
}

TEST(SingleInitialState, AMutantThatFailsOnlyInAddedUncertaintyPassesInPaperMode) {
  const std::string tree =
      "domains/household/activities/clearing_food_from_table_into_fridge/partial_no_open_guard.xml";
  const std::string domain = "domains/household/domain.json";
  const std::string task =
      "domains/household/activities/clearing_food_from_table_into_fridge/"
      "task.json";
  const testing::CliRun strict = testing::run_cli({"simulate", tree, "-d", domain, "-t", task});
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_EQ(strict.out.substr(0, strict.out.find('\n')),
            tree + ": bad_logic in 1 of 2 initial states");
  const testing::CliRun paper =
      testing::run_cli({"simulate", tree, "-d", domain, "-t", task, "--single-initial-state"});
  EXPECT_EQ(paper.exit_code, 0) << paper.out;
  EXPECT_EQ(paper.out.substr(0, paper.out.find('\n')), tree + ": good in its one initial state");
}

}  // namespace
}  // namespace btcheck
