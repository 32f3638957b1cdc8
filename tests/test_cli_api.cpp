// `btcheck api`: output on stdout matching the library renderers, exit codes and the exact
// messages of its error paths.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "cli_test_support.hpp"

namespace btcheck::codebt {
namespace {

using testing::run_cli;

const std::string kHouse = "fixtures/codebt/api/house.domain.json";
const std::string kHouseTask = "fixtures/codebt/api/house.task.json";

domain::Domain house() {
  return domain::load_domain(std::string(BTCHECK_SOURCE_DIR) + "/" + kHouse);
}

TEST(CliApi, PrintsPythonStubsByDefault) {
  const auto run = run_cli({"api", kHouse});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, render_api_python(house(), {}));
  EXPECT_EQ(run.out.substr(0, 33), "# API library of domain `house`.\n");
}

TEST(CliApi, MarkdownWithTaskAndOnly) {
  const auto run = run_cli(
      {"api", kHouse, "--format", "markdown", "--task", kHouseTask, "--only", "grasp,is_holding"});
  EXPECT_EQ(run.exit_code, 0);
  const domain::Domain d = house();
  const domain::Task t = domain::load_task(std::string(BTCHECK_SOURCE_DIR) + "/" + kHouseTask, d);
  ApiRenderOptions options;
  options.task = &t;
  options.only = {"is_holding", "grasp"};
  EXPECT_EQ(run.out, render_api_markdown(d, options));
  EXPECT_NE(run.out.find("| `grasp(obj, from_)` |"), std::string::npos);
  EXPECT_EQ(run.out.find("go_to"), std::string::npos);
}

TEST(CliApi, RepeatedOnlyOptionsAddUp) {
  const auto run = run_cli({"api", kHouse, "--only", "go_to", "--only", "locate"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("def go_to(place: str) -> bool:"), std::string::npos);
  EXPECT_NE(run.out.find("def locate(what: str) -> str:"), std::string::npos);
  EXPECT_EQ(run.out.find("def grasp"), std::string::npos);
}

TEST(CliApi, PddlDomain) {
  const auto run = run_cli({"api", "fixtures/sim/lamp/domain.pddl", "--only", "plug-in"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("def plug_in() -> bool:\n    \"\"\"Action execution.\n"),
            std::string::npos);
}

TEST(CliApi, UnknownOnlyNameIsUnusableInputWithASuggestion) {
  const auto run = run_cli({"api", kHouse, "--only", "go_to,is_holdin"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "--only: error: `is_holdin` is not an API of domain `house`; did you mean "
            "`is_holding`?\n");
}

TEST(CliApi, BadInputsExitTwo) {
  auto run = run_cli({"api", "fixtures/codebt/api/missing.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("fixtures/codebt/api/missing.json: error: cannot open"), std::string::npos)
      << run.err;
  run = run_cli({"api", kHouse, "--format", "yaml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--format"), std::string::npos) << run.err;
  run = run_cli({"api"});
  EXPECT_EQ(run.exit_code, 2);
  run = run_cli({"api", kHouse, "--task", "fixtures/json/fetch_cup.task.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.substr(0, 39), "fixtures/json/fetch_cup.task.json:3:13:") << run.err;
}

}  // namespace
}  // namespace btcheck::codebt

namespace btcheck::codebt {
namespace {

TEST(CliApiSelection, PrintsTheSelectedApisAndTheQueries) {
  const auto run =
      run_cli({"api", kHouse, "--selection", "fixtures/codebt/responses/selection.json"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  ApiRenderOptions options;
  options.only = {"is_holding", "hand_empty", "go_to", "grasp", "locate"};
  EXPECT_EQ(run.out, render_api_python(house(), options));
}

TEST(CliApiSelection, WithOnlyBothApply) {
  auto run = run_cli({"api", kHouse, "--selection", "fixtures/codebt/responses/selection.json",
                      "--only", "grasp,locate"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  ApiRenderOptions options;
  options.only = {"grasp", "locate"};
  EXPECT_EQ(run.out, render_api_python(house(), options));
  // hand_empty is selected, is_holding too, but neither is in --only: nothing in both.
  run = run_cli(
      {"api", kHouse, "--selection", "fixtures/codebt/api/only_go_to.json", "--only", "grasp"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "--only: error: none of the --only names is among the APIs of "
            "fixtures/codebt/api/only_go_to.json\n");
}

TEST(CliApiSelection, AResponseWithErrorsOrNoSelectionIsUnusable) {
  auto run =
      run_cli({"api", kHouse, "--selection", "fixtures/codebt/responses/selection_errors.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "fixtures/codebt/responses/selection_errors.json:2:18: error: `is_holdin` is not an "
            "API of domain `house`; did you mean `is_holding`? [CB105]\n"
            "  help: choose conditions from the API library, named exactly as it lists them\n");
  run = run_cli({"api", kHouse, "--selection", "fixtures/codebt/responses/good.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "fixtures/codebt/responses/good.json: error: the response holds no API selection "
            "(`conditions` and `actions`)\n");
  run = run_cli({"api", kHouse, "--selection", "fixtures/codebt/responses/nothing.json"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "fixtures/codebt/responses/nothing.json: error: cannot open "
            "`fixtures/codebt/responses/nothing.json`: No such file or directory\n");
}

}  // namespace
}  // namespace btcheck::codebt
