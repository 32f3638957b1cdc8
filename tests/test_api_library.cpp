// The API library as prompt material (`btcheck api`): the exact Python stubs and markdown for a
// small fixture domain, with and without a task, --only, PDDL domains, escaping, and the
// library's order and identifiers.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "input_error_text.hpp"

namespace btcheck::codebt {
namespace {

std::string fixture(const std::string& name) {
  return std::string(BTCHECK_SOURCE_DIR) + "/fixtures/" + name;
}

domain::Domain house() {
  return domain::load_domain(fixture("codebt/api/house.domain.json"));
}

const char* kHousePython = R"(# API library of domain `house`.


def is_holding(obj: str) -> bool:
    """Condition check. True when the robot holds "obj".

    Args:
        obj: the name of an object of type `item`.

    Returns:
        True if the condition holds, False otherwise.
    """
    ...


def hand_empty() -> bool:
    """Condition check.

    Returns:
        True if the condition holds, False otherwise.
    """
    ...


def go_to(place: str) -> bool:
    """Action execution. Drives to place.
    Stops at the door if it is shut.

    Args:
        place: the name of an object of type `place`.

    Returns:
        True if the action succeeded, False if it failed.
    """
    ...


def grasp(obj: str, from_: str) -> bool:
    """Action execution.

    Args:
        obj: the name of an object of type `item`.
        from_: the name of an object of type `place`.

    Returns:
        True if the action succeeded, False if it failed.
    """
    ...


def locate(what: str) -> str:
    """Query. The place where `what` is | can be found.

    Args:
        what: a string.

    Returns:
        The name of an object of type `place`. Call it only as an argument of a condition or action.
    """
    ...
)";

TEST(ApiLibraryPython, RendersEveryApiOfTheFixtureAsStubs) {
  EXPECT_EQ(render_api_python(house(), {}), kHousePython);
}

TEST(ApiLibraryPython, WithATaskEachParameterListsTheObjectsOfItsType) {
  const domain::Domain d = house();
  const domain::Task t = domain::load_task(fixture("codebt/api/house.task.json"), d);
  ApiRenderOptions options;
  options.task = &t;
  options.only = {"grasp", "locate"};
  // Constants first, then task objects; a `cup` is an `item`.
  EXPECT_EQ(render_api_python(d, options), R"(# API library of domain `house`, task `serve`.


def grasp(obj: str, from_: str) -> bool:
    """Action execution.

    Args:
        obj: the name of an object of type `item`: cup1, spoon.
        from_: the name of an object of type `place`: table, sink.

    Returns:
        True if the action succeeded, False if it failed.
    """
    ...


def locate(what: str) -> str:
    """Query. The place where `what` is | can be found.

    Args:
        what: a string.

    Returns:
        The name of an object of type `place`: table, sink. Call it only as an argument of a condition or action.
    """
    ...
)");
}

TEST(ApiLibraryPython, OnlyKeepsLibraryOrderAndRejectsUnknownNames) {
  const domain::Domain d = house();
  ApiRenderOptions options;
  options.only = {"go_to", "hand_empty"};  // given out of order
  const std::string out = render_api_python(d, options);
  const auto hand = out.find("def hand_empty");
  const auto go = out.find("def go_to");
  ASSERT_NE(hand, std::string::npos);
  ASSERT_NE(go, std::string::npos);
  EXPECT_LT(hand, go);
  EXPECT_EQ(out.find("def is_holding"), std::string::npos);

  options.only = {"go_to", "grap"};
  options.only_where = SourceLocation{"--only", 0, 0};
  EXPECT_EQ(testing::input_error_text([&] { render_api_python(d, options); }),
            "--only: `grap` is not an API of domain `house`; did you mean `grasp`?");
  EXPECT_EQ(testing::input_error_text([&] { render_api_markdown(d, options); }),
            "--only: `grap` is not an API of domain `house`; did you mean `grasp`?");
}

TEST(ApiLibraryMarkdown, GroupsByKindInTables) {
  const domain::Domain d = house();
  const domain::Task t = domain::load_task(fixture("codebt/api/house.task.json"), d);
  ApiRenderOptions options;
  options.task = &t;
  EXPECT_EQ(render_api_markdown(d, options), R"(# API library of domain `house`, task `serve`

## Condition checks

| Function | Parameters | Description |
|---|---|---|
| `is_holding(obj)` | `obj`: the name of an object of type `item`: cup1, spoon | True when the robot holds "obj". |
| `hand_empty()` | none |  |

## Action executions

| Function | Parameters | Description |
|---|---|---|
| `go_to(place)` | `place`: the name of an object of type `place`: table, sink | Drives to place.<br>Stops at the door if it is shut. |
| `grasp(obj, from_)` | `obj`: the name of an object of type `item`: cup1, spoon; `from_`: the name of an object of type `place`: table, sink |  |

## Queries

| Query | Parameters | Returns | Description |
|---|---|---|---|
| `locate(what)` | `what`: a string | The name of an object of type `place`: table, sink. | The place where `what` is \| can be found. |
)");
}

TEST(ApiLibraryMarkdown, LeavesOutSectionsWithoutFunctions) {
  ApiRenderOptions options;
  options.only = {"go_to"};
  EXPECT_EQ(render_api_markdown(house(), options), R"(# API library of domain `house`

## Action executions

| Function | Parameters | Description |
|---|---|---|
| `go_to(place)` | `place`: the name of an object of type `place` | Drives to place.<br>Stops at the door if it is shut. |
)");
}

TEST(ApiLibraryPddl, PredicatesAreConditionsAndActionsAreActions) {
  const domain::Domain d = domain::load_domain(fixture("sim/lamp/domain.pddl"));
  const std::vector<ApiFunction> functions = api_functions(d);
  ASSERT_EQ(functions.size(), 4u);
  EXPECT_EQ(functions[0].name, "light-on");
  EXPECT_EQ(functions[0].kind, ApiKind::condition);
  EXPECT_EQ(functions[1].name, "power");
  EXPECT_EQ(functions[1].kind, ApiKind::condition);
  EXPECT_EQ(functions[2].name, "toggle");
  EXPECT_EQ(functions[2].kind, ApiKind::action);
  EXPECT_EQ(functions[3].name, "plug-in");
  EXPECT_EQ(functions[3].kind, ApiKind::action);
  ApiRenderOptions options;
  options.only = {"light-on", "plug-in"};  // --only takes the domain's names
  EXPECT_EQ(render_api_python(d, options), R"(# API library of domain `lamp`.


def light_on() -> bool:
    """Condition check.

    Returns:
        True if the condition holds, False otherwise.
    """
    ...


def plug_in() -> bool:
    """Action execution.

    Returns:
        True if the action succeeded, False if it failed.
    """
    ...
)");
}

TEST(ApiLibraryPython, EscapesWhatWouldEndOrAlterTheDocstring) {
  const domain::Domain d = domain::parse_domain_json(
      R"({"domain": "odd", "actions": [
           {"name": "say", "description": "Says \"\"\"hi\"\"\" or \"yo\" \\n\r\n\nDone."}]})",
      "odd.json");
  EXPECT_EQ(render_api_python(d, {}), R"(# API library of domain `odd`.


def say() -> bool:
    """Action execution. Says \"\"\"hi\"\"\" or "yo" \\n

    Done.

    Returns:
        True if the action succeeded, False if it failed.
    """
    ...
)");
}

TEST(ApiLibraryIdentifiers, MapsNamesToPythonIdentifiers) {
  EXPECT_EQ(python_identifier("go_to"), "go_to");
  EXPECT_EQ(python_identifier("pick-up"), "pick_up");
  EXPECT_EQ(python_identifier("robot.at"), "robot_at");
  EXPECT_EQ(python_identifier("2nd"), "_2nd");
  EXPECT_EQ(python_identifier("not"), "not_");
  EXPECT_EQ(python_identifier("from"), "from_");
  EXPECT_EQ(python_identifier("True"), "True_");
  EXPECT_EQ(python_identifier("match"), "match");  // a soft keyword is a valid name
  EXPECT_EQ(python_identifier("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(python_identifier(""), "_");
}

TEST(ApiLibraryKinds, NamesEachKind) {
  EXPECT_EQ(to_string(ApiKind::condition), "condition check");
  EXPECT_EQ(to_string(ApiKind::action), "action execution");
  EXPECT_EQ(to_string(ApiKind::query), "query");
}

}  // namespace
}  // namespace btcheck::codebt
