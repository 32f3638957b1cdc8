// Query APIs in the JSON domain format (Code-BT's `locate("table")`): what the reader makes of a
// good declaration, and every error of the reader, of validate(domain) and of
// validate(task, domain), each with its exact message and file:line:col.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "input_error_text.hpp"

namespace btcheck::domain {
namespace {

// Line 1 is the opening brace; each declaration sits on a line of its own so that the
// expected locations below can be read off the text.
std::string domain_with(const std::string& queries, const std::string& extra = "") {
  return "{\"domain\": \"house\",\n"                                                // 1
         " \"types\": [{\"name\": \"place\"}, {\"name\": \"item\"}],\n"             // 2
         " \"constants\": [{\"name\": \"table\", \"type\": \"place\"},\n"           // 3
         "               {\"name\": \"cup\", \"type\": \"item\"}],\n"               // 4
         " \"predicates\": [{\"name\": \"at\", \"params\": [{\"name\": \"p\", "     // 5
         "\"type\": \"place\"}]}],\n"                                               //
         " \"conditions\": [{\"name\": \"is_at\", \"params\": [{\"name\": \"p\", "  // 6
         "\"type\": \"place\"}], \"formula\": \"(at ?p)\"}],\n"                     //
         " \"actions\": [{\"name\": \"go_to\", \"params\": [{\"name\": \"p\", "     // 7
         "\"type\": \"place\"}], \"effect\": \"(at ?p)\"}],\n" +                    //
         extra +                                                                    //
         " \"queries\": [\n" +                                                      // 8
         queries +
         "]}\n";
}

const char* kLocate = R"(  {"name": "locate", "description": "The place where `what` is.",)"
                      "\n"
                      R"(   "params": [{"name": "what"}], "returns": "place",)"
                      "\n"
                      R"(   "answers": {"the table": "table", "kitchen table": "table"}})";

void expect_domain_error(const std::string& text, const std::string& where,
                         const std::string& message) {
  EXPECT_EQ(testing::input_error_text([&] { parse_domain_json(text, "d.json"); }),
            where + ": " + message);
}

TEST(DomainQueries, ReadsAQueryWithItsParametersReturnTypeAndAnswers) {
  const Domain d = parse_domain_json(domain_with(kLocate), "d.json");
  ASSERT_EQ(d.queries.size(), 1u);
  const Query& q = d.queries[0];
  EXPECT_EQ(q.name, "locate");
  EXPECT_EQ(q.description, "The place where `what` is.");
  EXPECT_EQ(to_string(q.where), "d.json:9:12");
  ASSERT_EQ(q.params.size(), 1u);
  EXPECT_EQ(q.params[0].name, "what");
  EXPECT_EQ(q.params[0].type, "string");  // untyped query parameters are strings
  EXPECT_EQ(to_string(q.params[0].where), "d.json:10:24");
  EXPECT_EQ(q.returns, "place");
  ASSERT_EQ(q.answers.size(), 2u);
  EXPECT_EQ(q.answers.at("the table"), "table");
  EXPECT_EQ(q.answers.at("kitchen table"), "table");
  EXPECT_EQ(d.find_query("locate"), &d.queries[0]);
  EXPECT_EQ(d.find_query("go_to"), nullptr);
}

TEST(DomainQueries, DefaultsAreObjectReturnAndNoAnswers) {
  const Domain d = parse_domain_json(
      domain_with(R"(  {"name": "find", "params": [{"name": "n", "type": "string"}]})"), "d.json");
  ASSERT_EQ(d.queries.size(), 1u);
  EXPECT_EQ(d.queries[0].returns, "object");
  EXPECT_EQ(d.queries[0].params[0].type, "string");
  EXPECT_TRUE(d.queries[0].answers.empty());
  EXPECT_EQ(d.queries[0].description, "");
}

TEST(DomainQueries, ADomainWithoutQueriesHasNone) {
  const Domain d = parse_domain_json(R"({"domain": "empty"})", "d.json");
  EXPECT_TRUE(d.queries.empty());
}

TEST(DomainQueries, ReaderErrors) {
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}], "return": "place"})"),
      "d.json:9:49", "unknown key `return` in a query; did you mean `returns`?");
  expect_domain_error(domain_with(R"(  {"params": [{"name": "w"}]})"), "d.json:9:3",
                      "missing required key `name` in a query");
  expect_domain_error(domain_with(R"(  "locate")"), "d.json:9:3",
                      "a query must be a JSON object, got string");
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}], "answers": ["table"]})"),
      "d.json:9:60", "`answers` must be an object, got array");
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}], "answers": {"t": 3}})"),
      "d.json:9:66", "answer `t` must be an object name (a string), got number");
  expect_domain_error(
      domain_with(
          R"(  {"name": "locate", "params": [{"name": "w"}], "answers": {"t": "table", "t": "cup"}})"),
      "d.json:9:75", "duplicate key `t` (first at 9:61)");
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}], "returns": 1})"),
      "d.json:9:60", "`returns` must be a string, got number");
  // The root key itself, misspelt.
  std::string text = domain_with(kLocate);
  text.replace(text.find("\"queries\""), 9, "\"querys\"");
  expect_domain_error(text, "d.json:8:2",
                      "unknown key `querys` in a domain file; did you mean `queries`?");
}

TEST(DomainQueries, ValidationErrors) {
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}], "returns": "plaec"})"),
      "d.json:9:12", "unknown type `plaec`; did you mean `place`?");
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w", "type": "place"}]})"),
      "d.json:9:42",
      "parameter `w` of query `locate` has type `place`: a query's parameters "
      "are strings (leave the type out or write \"string\")");
  expect_domain_error(domain_with(R"(  {"name": "locate"})"), "d.json:9:12",
                      "query `locate` has no parameter: its first argument selects the object it "
                      "names");
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}, {"name": "w"}]})"),
      "d.json:9:57", "duplicate parameter `?w` of `locate`");
  expect_domain_error(domain_with(R"(  {"name": "is_at", "params": [{"name": "w"}]})"),
                      "d.json:9:12",
                      "`is_at` is both a query and a condition; API names must be unique");
  expect_domain_error(domain_with(R"(  {"name": "go_to", "params": [{"name": "w"}]})"),
                      "d.json:9:12",
                      "`go_to` is both a query and an action; API names must be unique");
  expect_domain_error(domain_with(R"(  {"name": "at", "params": [{"name": "w"}]})"), "d.json:9:12",
                      "`at` is both a query and a predicate; API names must be unique");
  expect_domain_error(domain_with(std::string(kLocate) + ",\n" +
                                  R"(  {"name": "locate", "params": [{"name": "x"}]})"),
                      "d.json:12:12", "duplicate query `locate`; first declared at d.json:9:12");
  expect_domain_error(domain_with(R"(  {"name": "loc ate", "params": [{"name": "w"}]})"),
                      "d.json:9:12",
                      "invalid query name `loc ate`: names must be non-empty and cannot contain "
                      "spaces, parentheses or `;`");
  // An answer naming a constant of the wrong type is known to be wrong without a task.
  expect_domain_error(
      domain_with(
          R"(  {"name": "locate", "params": [{"name": "w"}], "returns": "place", "answers": {"mug": "cup"}})"),
      "d.json:9:12",
      "query `locate` answers `mug` with `cup` of type `item`, but it returns `place`");
  expect_domain_error(
      domain_with(R"(  {"name": "locate", "params": [{"name": "w"}], "answers": {"x": "a b"}})"),
      "d.json:9:12",
      "invalid object name `a b`: names must be non-empty and cannot contain spaces, "
      "parentheses or `;`");
}

TEST(DomainQueries, AnswersNamingTaskObjectsAreCheckedWithTheTask) {
  const std::string queries =
      R"(  {"name": "locate", "params": [{"name": "w"}], "returns": "place", "answers": {"sink": "sink1"}})";
  const Domain d = parse_domain_json(domain_with(queries), "d.json");
  // Without the task the answer is unknown, not wrong.
  const Task good = parse_task_json(
      R"({"task": "t", "objects": [{"name": "sink1", "type": "place"}]})", "t.json", d);
  EXPECT_EQ(good.objects.size(), 1u);
  EXPECT_EQ(
      testing::input_error_text([&] {
        parse_task_json(R"({"task": "t", "objects": [{"name": "sink2", "type": "place"}]})",
                        "t.json", d);
      }),
      "d.json:9:12: "
      "query `locate` answers `sink` with `sink1`, which is neither an object of task `t` nor "
      "a constant; did you mean `sink2`?");
  EXPECT_EQ(testing::input_error_text([&] {
              parse_task_json(R"({"task": "t", "objects": [{"name": "sink1", "type": "item"}]})",
                              "t.json", d);
            }),
            "d.json:9:12: "
            "query `locate` answers `sink` with `sink1` of type `item`, but it returns `place`");
}

TEST(DomainQueries, AnswersMayNameSubtypesOfTheReturnType) {
  const std::string extra = " \"events\": [],\n";
  std::string text = domain_with(
      R"(  {"name": "find", "params": [{"name": "w"}], "returns": "item", "answers": {"my cup": "mug"}})",
      extra);
  text.replace(text.find("{\"name\": \"item\"}"), 16,
               "{\"name\": \"item\"}, {\"name\": \"cup\", \"parent\": \"item\"}");
  const Domain d = parse_domain_json(text, "d.json");
  const Task t =
      parse_task_json(R"({"task": "t", "objects": [{"name": "mug", "type": "cup"}]})", "t.json", d);
  EXPECT_EQ(t.objects[0].type, "cup");
}

TEST(DomainQueries, PddlDomainsHaveNoQueries) {
  const Domain d = parse_domain_pddl(
      "(define (domain lamp) (:predicates (on)) (:action toggle :effect (on)))", "d.pddl");
  EXPECT_TRUE(d.queries.empty());
}

}  // namespace
}  // namespace btcheck::domain
