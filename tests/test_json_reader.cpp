// The JSON domain/task reader: the parsed model of a full example, the defaults, and every
// error path with its exact message and file:line:col.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::domain {
namespace {

std::string fixture(const std::string& name) {
  return std::string(BTCHECK_SOURCE_DIR) + "/fixtures/json/" + name;
}

// Runs `f`, which must throw InputError at `where` ("file:line:col") with `message`.
template <typename F>
void expect_error(F&& f, const std::string& where, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected " << where << ": " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(to_string(e.where()), where);
    EXPECT_EQ(e.message(), message);
  }
}

std::string at(const SourceLocation& where) {
  return to_string(where);
}

Domain kitchen() {
  return load_domain_json(fixture("kitchen.domain.json"));
}

// A small domain for inline task tests: one predicate, one constant.
const char* kTinyDomain = R"({"domain": "kitchen",
  "types": [{"name": "item"}, {"name": "place"}],
  "constants": [{"name": "table", "type": "place"}],
  "predicates": [{"name": "hand-empty"},
                 {"name": "at", "params": [{"name": "o", "type": "item"},
                                           {"name": "p", "type": "place"}]}]})";

Domain tiny() {
  return parse_domain_json(kTinyDomain, "tiny.json");
}

void expect_domain_error(const std::string& text, const std::string& where,
                         const std::string& message) {
  expect_error([&] { parse_domain_json(text, "d.json"); }, where, message);
}

void expect_task_error(const std::string& text, const std::string& where,
                       const std::string& message) {
  const Domain d = tiny();
  expect_error([&] { parse_task_json(text, "t.json", d); }, where, message);
}

TEST(JsonDomain, ParsesTheKitchenExample) {
  const std::string file = fixture("kitchen.domain.json");
  const Domain d = kitchen();
  EXPECT_EQ(d.name, "kitchen");
  EXPECT_EQ(d.description, "A one-armed robot fetches things in a small kitchen.");
  EXPECT_EQ(d.source_file, file);
  EXPECT_FALSE(d.predicates_are_conditions);

  ASSERT_EQ(d.types.size(), 4u);
  EXPECT_EQ(d.types[0].name, "item");
  EXPECT_EQ(d.types[0].parent, "");
  EXPECT_EQ(d.types[1].name, "cup");
  EXPECT_EQ(d.types[1].parent, "item");
  EXPECT_EQ(at(d.types[1].where), file + ":6:14");
  EXPECT_EQ(d.types[3].name, "agent");

  ASSERT_EQ(d.constants.size(), 3u);
  EXPECT_EQ(d.constants[0].name, "robot");
  EXPECT_EQ(d.constants[0].type, "agent");
  EXPECT_EQ(at(d.constants[0].where), file + ":11:14");
  EXPECT_EQ(d.constants[2].name, "shelf");

  ASSERT_EQ(d.predicates.size(), 4u);
  const Predicate& pred_at = d.predicates[0];
  EXPECT_EQ(pred_at.name, "at");
  EXPECT_EQ(pred_at.description, "obj lies at place.");
  EXPECT_EQ(at(pred_at.where), file + ":16:14");
  ASSERT_EQ(pred_at.params.size(), 2u);
  EXPECT_EQ(pred_at.params[0].name, "obj");
  EXPECT_EQ(pred_at.params[0].type, "item");
  EXPECT_EQ(at(pred_at.params[0].where), file + ":16:40");
  EXPECT_EQ(pred_at.params[1].name, "place");
  EXPECT_EQ(pred_at.params[1].type, "place");
  EXPECT_EQ(d.predicates[2].name, "hand-empty");
  EXPECT_TRUE(d.predicates[2].params.empty());
  EXPECT_EQ(d.predicates[3].description, "");

  ASSERT_EQ(d.conditions.size(), 2u);
  const Condition& holding = d.conditions[0];
  EXPECT_EQ(holding.name, "is_holding");
  EXPECT_EQ(holding.description, "True when the robot holds obj.");
  ASSERT_EQ(holding.params.size(), 1u);
  EXPECT_EQ(holding.params[0].type, "item");
  EXPECT_EQ(holding.formula.kind, Formula::Kind::atom);
  EXPECT_EQ(holding.formula.predicate, "holding");
  // The formula's locations point into the JSON file: the string starts at 24:63.
  EXPECT_EQ(at(holding.formula.where), file + ":24:63");
  ASSERT_EQ(holding.formula.args.size(), 1u);
  EXPECT_EQ(holding.formula.args[0].kind, Term::Kind::variable);
  EXPECT_EQ(holding.formula.args[0].name, "obj");
  EXPECT_EQ(at(holding.formula.args[0].where), file + ":24:72");
  EXPECT_EQ(d.conditions[1].name, "door_is_open");
  EXPECT_EQ(d.conditions[1].description, "");

  ASSERT_EQ(d.actions.size(), 2u);
  const Action& pick = d.actions[0];
  EXPECT_EQ(pick.name, "pick");
  EXPECT_EQ(at(pick.where), file + ":28:14");
  EXPECT_EQ(pick.description, "Picks obj up from place.");
  ASSERT_EQ(pick.params.size(), 2u);
  EXPECT_EQ(pick.params[1].name, "place");
  EXPECT_EQ(at(pick.params[1].where), file + ":29:59");
  EXPECT_EQ(pick.duration_ticks, 2);

  const Formula& pre = pick.precondition;
  EXPECT_EQ(pre.kind, Formula::Kind::conjunction);
  EXPECT_EQ(at(pre.where), file + ":30:23");
  ASSERT_EQ(pre.children.size(), 2u);
  EXPECT_EQ(pre.children[0].kind, Formula::Kind::atom);
  EXPECT_EQ(pre.children[0].predicate, "hand-empty");
  EXPECT_EQ(at(pre.children[0].where), file + ":30:28");
  EXPECT_EQ(pre.children[1].predicate, "at");
  ASSERT_EQ(pre.children[1].args.size(), 2u);
  EXPECT_EQ(pre.children[1].args[1].name, "place");
  EXPECT_EQ(at(pre.children[1].args[1].where), file + ":30:50");

  ASSERT_EQ(pick.effects.size(), 1u);
  const Effect& eff = pick.effects[0];
  EXPECT_TRUE(eff.forall.empty());
  EXPECT_TRUE(eff.condition.is_truth());
  ASSERT_EQ(eff.add.size(), 1u);
  EXPECT_EQ(eff.add[0].predicate, "holding");
  EXPECT_EQ(at(eff.add[0].where), file + ":31:22");
  ASSERT_EQ(eff.del.size(), 2u);
  EXPECT_EQ(eff.del[0].predicate, "hand-empty");
  EXPECT_EQ(eff.del[1].predicate, "at");
  ASSERT_EQ(eff.del[1].args.size(), 2u);
  EXPECT_EQ(eff.del[1].args[0].name, "obj");

  ASSERT_EQ(pick.failure_outcomes.size(), 1u);
  EXPECT_EQ(pick.failure_outcomes[0].name, "slip");
  EXPECT_EQ(pick.failure_outcomes[0].description, "the object slips");
  EXPECT_EQ(at(pick.failure_outcomes[0].where), file + ":33:36");
  EXPECT_TRUE(pick.failure_outcomes[0].effects.empty());

  const Action& open_door = d.actions[1];
  EXPECT_EQ(open_door.name, "open_door");
  EXPECT_TRUE(open_door.precondition.is_truth());
  ASSERT_EQ(open_door.effects.size(), 1u);
  ASSERT_EQ(open_door.effects[0].add.size(), 1u);
  EXPECT_EQ(open_door.effects[0].add[0].predicate, "door-open");
  EXPECT_EQ(open_door.duration_ticks, 0);

  ASSERT_EQ(d.events.size(), 1u);
  const ExogenousEvent& closes = d.events[0];
  EXPECT_EQ(closes.name, "door_closes");
  EXPECT_EQ(closes.description, "The door swings shut.");
  EXPECT_TRUE(closes.params.empty());
  EXPECT_EQ(closes.guard.kind, Formula::Kind::atom);
  EXPECT_EQ(closes.guard.predicate, "door-open");
  EXPECT_EQ(at(closes.guard.where), file + ":38:16");
  ASSERT_EQ(closes.effects.size(), 1u);
  ASSERT_EQ(closes.effects[0].del.size(), 1u);
  EXPECT_EQ(closes.effects[0].del[0].predicate, "door-open");
  EXPECT_EQ(closes.max_occurrences, 1);
}

TEST(JsonDomain, AppliesTheDocumentedDefaults) {
  const Domain d = parse_domain_json(R"json({"domain": "d",
    "types": [{"name": "thing"}],
    "constants": [{"name": "c"}],
    "predicates": [{"name": "p", "params": [{"name": "x"}]}],
    "conditions": [{"name": "test", "params": [{"name": "x"}], "formula": "(p ?x)"}],
    "actions": [{"name": "noop"}],
    "events": [{"name": "tick"}]})json",
                                     "d.json");
  EXPECT_EQ(d.description, "");
  EXPECT_EQ(d.types[0].parent, "");
  EXPECT_EQ(d.constants[0].type, "object");
  EXPECT_EQ(d.predicates[0].params[0].type, "object");
  EXPECT_EQ(d.predicates[0].description, "");
  EXPECT_EQ(d.conditions[0].description, "");
  const Action& noop = d.actions[0];
  EXPECT_EQ(noop.description, "");
  EXPECT_TRUE(noop.params.empty());
  EXPECT_TRUE(noop.precondition.is_truth());
  EXPECT_TRUE(noop.effects.empty());
  EXPECT_EQ(noop.duration_ticks, 0);
  EXPECT_TRUE(noop.failure_outcomes.empty());
  const ExogenousEvent& tick = d.events[0];
  EXPECT_TRUE(tick.guard.is_truth());
  EXPECT_TRUE(tick.effects.empty());
  EXPECT_EQ(tick.max_occurrences, 1);
  EXPECT_FALSE(d.predicates_are_conditions);
  EXPECT_EQ(d.source_file, "d.json");

  const Domain pddlish =
      parse_domain_json(R"({"domain": "d", "predicates_are_conditions": true})", "d.json");
  EXPECT_TRUE(pddlish.predicates_are_conditions);
}

TEST(JsonDomain, MapsFormulaLocationsAcrossEscapes) {
  // "\n" in the JSON string is one character of the formula but two in the file, and the
  // formula's second line is still line 1 of the file.
  const std::string text =
      R"({"domain": "d", "predicates": [{"name": "p"}], "conditions": [{"name": "c", )"
      R"json("formula": "(and\n  (p))"}]})json";
  const Domain d = parse_domain_json(text, "d.json");
  const Formula& f = d.conditions[0].formula;
  EXPECT_EQ(at(f.where), "d.json:1:89");
  ASSERT_EQ(f.children.size(), 1u);
  EXPECT_EQ(at(f.children[0].where), "d.json:1:97");  // after "(and", "\n" and two spaces
}

TEST(JsonTask, ParsesTheFetchCupExample) {
  const Domain d = kitchen();
  const std::string file = fixture("fetch_cup.task.json");
  const Task t = load_task_json(file, d);
  EXPECT_EQ(t.name, "fetch_cup");
  EXPECT_EQ(at(t.where), file + ":2:11");
  EXPECT_EQ(t.description, "Bring the cup; the mug may be on the table or the shelf.");
  EXPECT_EQ(t.source_file, file);
  ASSERT_EQ(t.objects.size(), 2u);
  EXPECT_EQ(t.objects[0].name, "cup");
  EXPECT_EQ(t.objects[0].type, "cup");
  EXPECT_EQ(at(t.objects[1].where), file + ":7:14");

  const std::vector<GroundAtom> init = {{"at", {"cup", "table"}, {}}, {"hand-empty", {}, {}}};
  EXPECT_EQ(t.init, init);
  EXPECT_EQ(at(t.init[0].where), file + ":9:13");
  EXPECT_EQ(at(t.init[1].where), file + ":9:31");
  ASSERT_EQ(t.unknown.size(), 1u);
  EXPECT_EQ(t.unknown[0], (GroundAtom{"door-open", {}, {}}));
  EXPECT_EQ(at(t.unknown[0].where), file + ":10:16");
  ASSERT_EQ(t.one_of.size(), 1u);
  const std::vector<GroundAtom> group = {{"at", {"mug", "table"}, {}},
                                         {"at", {"mug", "shelf"}, {}}};
  EXPECT_EQ(t.one_of[0], group);
  EXPECT_EQ(at(t.one_of[0][1].where), file + ":11:34");

  EXPECT_EQ(t.goal.kind, Formula::Kind::atom);
  EXPECT_EQ(t.goal.predicate, "holding");
  ASSERT_EQ(t.goal.args.size(), 1u);
  EXPECT_EQ(t.goal.args[0].kind, Term::Kind::constant);
  EXPECT_EQ(t.goal.args[0].name, "cup");
  EXPECT_EQ(at(t.goal.where), file + ":12:12");

  // Numbers keep the text they were written with; booleans become "true"/"false".
  const std::map<std::string, std::string> blackboard = {
      {"attempts", "3"}, {"careful", "true"}, {"speed", "0.50"}, {"target", "cup"}};
  EXPECT_EQ(t.blackboard, blackboard);
}

TEST(JsonTask, AppliesTheDocumentedDefaults) {
  const Domain d = tiny();
  const Task t = parse_task_json(R"({"task": "nothing"})", "t.json", d);
  EXPECT_EQ(t.name, "nothing");
  EXPECT_EQ(t.description, "");
  EXPECT_TRUE(t.objects.empty());
  EXPECT_TRUE(t.init.empty());
  EXPECT_TRUE(t.unknown.empty());
  EXPECT_TRUE(t.one_of.empty());
  EXPECT_TRUE(t.goal.is_truth());
  EXPECT_TRUE(t.blackboard.empty());
  EXPECT_EQ(at(t.where), "t.json:1:10");
}

// ---- error paths, from fixtures --------------------------------------------------------------

TEST(JsonErrors, SyntaxErrorPointsAtTheOffendingToken) {
  const std::string file = fixture("broken_syntax.domain.json");
  expect_error([&] { load_domain_json(file); }, file + ":4:21",
               "JSON syntax error while parsing object - unexpected string literal; "
               "expected '}'");
}

TEST(JsonErrors, DuplicateKeyNamesBothPlaces) {
  const std::string file = fixture("broken_duplicate_key.domain.json");
  expect_error([&] { load_domain_json(file); }, file + ":5:6",
               "duplicate key `name` (first at 4:6)");
}

TEST(JsonErrors, DuplicatesAreReportedInDocumentOrderInNestedObjectsToo) {
  // `b` repeats before `a` does: the first duplicate written is reported, at its key.
  expect_error(
      [] {
        parse_domain_json(
            "{\"domain\": \"d\", \"x\": {\"a\": 1, \"b\": 2,\n"
            "\"b\": 3, \"a\": 4}}",
            "d.json");
      },
      "d.json:2:1", "duplicate key `b` (first at 1:31)");
  expect_error([] { parse_domain_json("{\"domain\": \"d\", \"domain\": \"e\"}", "d.json"); },
               "d.json:1:17", "duplicate key `domain` (first at 1:2)");
}

TEST(JsonErrors, AValueCountOverTheLimitIsRefusedBeforeMemoryGrows) {
  // 2^22 values: the array itself and 2^22 - 1 zeros read; one more is refused at its place.
  const std::size_t limit = std::size_t{1} << 22;
  std::string text = "[0";
  text.reserve(2 * limit + 4);
  for (std::size_t i = 2; i < limit; ++i)
    text += ",0";
  expect_error([&] { parse_domain_json(text + "]", "big.json"); }, "big.json:1:1",
               "a domain file must be a JSON object, got array");
  expect_error([&] { parse_domain_json(text + ",0]", "big.json"); },
               "big.json:1:" + std::to_string(2 * limit),
               "the document has more than 4194304 values, the JSON size limit (docs/limits.md)");
}

TEST(JsonErrors, UnknownKeySuggestsTheClosestKey) {
  const std::string file = fixture("broken_unknown_key.domain.json");
  expect_error([&] { load_domain_json(file); }, file + ":6:6",
               "unknown key `precondtion` in an action; did you mean `precondition`?");
}

TEST(JsonErrors, WrongTypeNamesWhatWasFound) {
  const std::string file = fixture("broken_wrong_type.domain.json");
  expect_error([&] { load_domain_json(file); }, file + ":4:34",
               "`duration` must be a non-negative integer, got string");
}

TEST(JsonErrors, TooDeepNestingIsRefused) {
  const std::string file = fixture("broken_too_deep.domain.json");
  // The outer object is level 1 and the first `[` (column 38) level 2, so the 64th `[`
  // (column 101) would open level 65.
  expect_error([&] { load_domain_json(file); }, file + ":1:101",
               "JSON nesting is too deep (the limit is 64 levels)");
}

TEST(JsonErrors, FormulaErrorPointsIntoTheString) {
  const std::string file = fixture("broken_formula.domain.json");
  // The string starts at 5:39; the third `)` is its 24th character.
  expect_error([&] { load_domain_json(file); }, file + ":5:62",
               "unbalanced parentheses: this `)` has no matching `(`");
}

TEST(JsonErrors, TaskForAnotherDomainPointsAtItsDomainKey) {
  const std::string file = fixture("other_domain.task.json");
  const Domain d = kitchen();
  expect_error([&] { load_task_json(file, d); }, file + ":3:13",
               "task `fetch_cup` is for domain `pantry`, but the domain given is `kitchen`");
}

// ---- error paths, inline -----------------------------------------------------------------------

TEST(JsonErrors, SyntaxErrorsOfEachKind) {
  expect_domain_error("{\"domain\": \"d\",\n  \"actions\": [1,]}", "d.json:2:17",
                      "JSON syntax error while parsing value - unexpected ']'; expected '[', "
                      "'{', or a literal");
  expect_domain_error("{\"domain\": tru}", "d.json:1:12",
                      "JSON syntax error while parsing value - invalid literal");
  expect_domain_error("{\"domain\": \"d\"", "d.json:1:15",
                      "JSON syntax error while parsing object - unexpected end of input; "
                      "expected '}'");
  expect_domain_error("", "d.json:1:1",
                      "JSON syntax error while parsing value - unexpected end of input; "
                      "expected '[', '{', or a literal");
  expect_domain_error("{\"domain\": \"d\"} {}", "d.json:1:17",
                      "JSON syntax error while parsing value - unexpected '{'; expected end "
                      "of input");
  expect_domain_error("{\"domain\": \"d\xff\"}", "d.json:1:14",
                      "JSON syntax error while parsing value - invalid string: ill-formed "
                      "UTF-8 byte");
  expect_domain_error("{\"domain\": 1e999}", "d.json:1:12", "number `1e999` is out of range");
}

TEST(JsonErrors, NulByteIsRefusedRatherThanTakenForTheEnd) {
  // nlohmann's lexer would stop at the NUL and accept the file.
  expect_domain_error(std::string("{\"domain\": \"d\"}\n\0garbage", 24), "d.json:2:1",
                      "the file contains a NUL byte, which JSON does not allow");
}

TEST(JsonErrors, DepthIsCappedForObjectsToo) {
  std::string text = "{\"domain\": \"d\", \"x\": ";
  for (int i = 0; i < 100000; ++i)
    text += "{\"a\": ";
  expect_domain_error(text, "d.json:1:400", "JSON nesting is too deep (the limit is 64 levels)");
}

TEST(JsonErrors, OversizedInputIsRefusedBeforeParsing) {
  const std::string text((std::size_t{64} << 20) + 1, ' ');
  expect_domain_error(text, "d.json", "file is too large (67108865 bytes; the limit is 64 MiB)");
}

TEST(JsonErrors, MissingFileAndDirectory) {
  const std::string missing = fixture("no_such_file.json");
  expect_error([&] { load_domain_json(missing); }, missing,
               "cannot open `" + missing + "`: No such file or directory");
  const std::string dir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/json";
  expect_error([&] { load_domain_json(dir); }, dir,
               "`" + dir + "` is a directory, not a domain or task file");
}

TEST(JsonErrors, RequiredKeysAndRootType) {
  expect_domain_error("[1]", "d.json:1:1", "a domain file must be a JSON object, got array");
  expect_domain_error("{\"description\": \"x\"}", "d.json:1:1",
                      "missing required key `domain` in a domain file");
  expect_domain_error("{\"domain\": \"d\", \"actions\": [{\"duration\": 1}]}", "d.json:1:29",
                      "missing required key `name` in an action");
  expect_domain_error("{\"domain\": \"d\", \"conditions\": [{\"name\": \"c\"}]}", "d.json:1:32",
                      "missing required key `formula` in a condition");
  expect_domain_error("{\"domain\": \"\"}", "d.json:1:12", "`domain` must not be empty");
  expect_task_error("{\"domain\": \"kitchen\"}", "t.json:1:1",
                    "missing required key `task` in a task file");
}

TEST(JsonErrors, WrongTypesOfEveryKind) {
  expect_domain_error("{\"domain\": 5}", "d.json:1:12", "`domain` must be a string, got number");
  expect_domain_error("{\"domain\": \"d\", \"actions\": {}}", "d.json:1:28",
                      "`actions` must be an array, got object");
  expect_domain_error("{\"domain\": \"d\", \"actions\": [\"pick\"]}", "d.json:1:29",
                      "an action must be a JSON object, got string");
  expect_domain_error("{\"domain\": \"d\", \"actions\": [{\"name\": \"a\", \"duration\": -1}]}",
                      "d.json:1:55", "`duration` must be a non-negative integer, got -1");
  expect_domain_error("{\"domain\": \"d\", \"actions\": [{\"name\": \"a\", \"duration\": 1.5}]}",
                      "d.json:1:55", "`duration` must be a non-negative integer, got 1.5");
  expect_domain_error(
      "{\"domain\": \"d\", \"actions\": [{\"name\": \"a\", \"duration\": 3000000000}]}",
      "d.json:1:55", "`duration` is too large (at most 2147483647)");
  expect_domain_error(
      "{\"domain\": \"d\", \"events\": [{\"name\": \"e\", \"max_occurrences\": null}]}",
      "d.json:1:61", "`max_occurrences` must be a non-negative integer, got null");
  expect_domain_error("{\"domain\": \"d\", \"predicates_are_conditions\": \"yes\"}", "d.json:1:46",
                      "`predicates_are_conditions` must be true or false, got string");
  expect_domain_error(
      "{\"domain\": \"d\", \"conditions\": [{\"name\": \"c\", \"formula\": [\"(p)\"]}]}",
      "d.json:1:57", "`formula` must be a string, got array");
}

TEST(JsonErrors, UnknownKeysEverywhere) {
  expect_domain_error("{\"domian\": \"d\"}", "d.json:1:2",
                      "unknown key `domian` in a domain file; did you mean `domain`?");
  expect_domain_error("{\"domain\": \"d\", \"events\": [{\"name\": \"e\", \"gaurd\": \"(and)\"}]}",
                      "d.json:1:42", "unknown key `gaurd` in an event; did you mean `guard`?");
  expect_domain_error("{\"domain\": \"d\", \"types\": [{\"name\": \"t\", \"colour\": \"red\"}]}",
                      "d.json:1:41", "unknown key `colour` in a type");
  expect_task_error("{\"task\": \"t\", \"inti\": []}", "t.json:1:15",
                    "unknown key `inti` in a task file; did you mean `init`?");
}

TEST(JsonErrors, ValidationErrorsPointAtTheDeclaration) {
  // validate() reports at the `where` the reader set: the declaration's "name" value.
  expect_domain_error(
      "{\"domain\": \"d\",\n \"actions\": [{\"name\": \"a\", \"params\": [{\"name\": \"x\", "
      "\"type\": \"itme\"}]}]}",
      "d.json:2:48", "unknown type `itme`");
}

TEST(JsonErrors, FormulaErrorAfterAnEscapePointsAtTheRawColumn) {
  // Decoded, the stray `)` is on the formula's third line; in the file it is on line 1.
  const std::string text =
      R"({"domain": "d", "predicates": [{"name": "p"}], "conditions": [{"name": "c", )"
      R"json("formula": "(and\n (p))\n)"}]})json";
  expect_domain_error(text, "d.json:1:102", "unbalanced parentheses: this `)` has no matching `(`");
}

TEST(JsonErrors, TaskAtomsAndBlackboard) {
  expect_task_error("{\"task\": \"t\", \"init\": [\"(hand-empty)\", 7]}", "t.json:1:40",
                    "each entry of `init` must be a string, got number");
  expect_task_error("{\"task\": \"t\", \"init\": [\"(hand-empty\"]}", "t.json:1:25",
                    "unbalanced parentheses: this `(` is never closed");
  expect_task_error("{\"task\": \"t\", \"unknown\": [\"(nope)\"]}", "t.json:1:28",
                    "unknown predicate `nope`");
  expect_task_error("{\"task\": \"t\", \"one_of\": [\"(hand-empty)\"]}", "t.json:1:26",
                    "each entry of `one_of` must be an array of atoms, got string");
  expect_task_error("{\"task\": \"t\", \"one_of\": [[]]}", "t.json:1:26",
                    "a `one_of` group must list at least one atom");
  expect_task_error("{\"task\": \"t\", \"goal\": \"(and (hand-empty) (x\"}", "t.json:1:42",
                    "unbalanced parentheses: this `(` is never closed");
  expect_task_error("{\"task\": \"t\", \"blackboard\": {\"a\": \"1\", \"b\": [1]}}", "t.json:1:45",
                    "blackboard value `b` must be a string, number or boolean, got array");
  expect_task_error("{\"task\": \"t\", \"blackboard\": {\"a\": null}}", "t.json:1:35",
                    "blackboard value `a` must be a string, number or boolean, got null");
  expect_task_error("{\"task\": \"t\", \"blackboard\": [\"a\"]}", "t.json:1:29",
                    "`blackboard` must be an object, got array");
  expect_task_error("{\"task\": \"t\", \"domain\": \"kitchen\", \"domain\": \"pantry\"}",
                    "t.json:1:36", "duplicate key `domain` (first at 1:15)");
}

}  // namespace
}  // namespace btcheck::domain
