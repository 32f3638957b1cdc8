// The domain model's lookups and validate(): every check's exact message and location, on
// domains built in code (the shape the JSON reader produces) and on small PDDL texts.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"

namespace btcheck::domain {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

SourceLocation L(int line, int column) {
  return {"robot.json", line, column};
}

Parameter param(std::string name, std::string type, SourceLocation where = {}) {
  return {std::move(name), std::move(type), std::move(where)};
}

Formula atom(std::string predicate, std::vector<Term> args, SourceLocation where = {}) {
  Formula f;
  f.kind = Formula::Kind::atom;
  f.predicate = std::move(predicate);
  f.args = std::move(args);
  f.where = std::move(where);
  return f;
}

Formula negation(Formula child, SourceLocation where = {}) {
  Formula f;
  f.kind = Formula::Kind::negation;
  f.children.push_back(std::move(child));
  f.where = std::move(where);
  return f;
}

AtomTemplate templ(std::string predicate, std::vector<Term> args, SourceLocation where = {}) {
  return {std::move(predicate), std::move(args), std::move(where)};
}

Term var(std::string name, SourceLocation where = {}) {
  return Term::variable(std::move(name), std::move(where));
}
Term obj(std::string name, SourceLocation where = {}) {
  return Term::constant(std::move(name), std::move(where));
}

// A JSON-style domain: a robot that carries items between locations.
Domain robot() {
  Domain d;
  d.name = "robot";
  d.source_file = "robot.json";
  d.types = {{"location", "", L(2, 3)}, {"item", "", L(3, 3)}, {"cup", "item", L(4, 3)}};
  d.constants = {{"kitchen", "location", L(5, 3)}};
  d.predicates = {{"at",
                   {param("x", "item", L(6, 9)), param("l", "location", L(6, 15))},
                   "item at",
                   L(6, 3),
                   {}},
                  {"holding", {param("x", "item", L(7, 9))}, "robot holds", L(7, 3), {}},
                  {"door-open", {}, "", L(8, 3), {}}};

  Condition is_holding;
  is_holding.name = "is_holding";
  is_holding.params = {param("x", "item", L(9, 9))};
  is_holding.formula = atom("holding", {var("x", L(9, 30))}, L(9, 20));
  is_holding.where = L(9, 3);
  d.conditions.push_back(is_holding);

  Action pick;
  pick.name = "pick";
  pick.params = {param("x", "item", L(10, 9)), param("l", "location", L(10, 15))};
  pick.precondition = atom("at", {var("x", L(10, 40)), var("l", L(10, 43))}, L(10, 35));
  Effect e;
  e.add = {templ("holding", {var("x", L(11, 30))}, L(11, 20))};
  e.del = {templ("at", {var("x", L(11, 50)), var("l", L(11, 53))}, L(11, 45))};
  e.where = L(11, 10);
  pick.effects = {e};
  pick.duration_ticks = 2;
  FailureOutcome slip;
  slip.name = "slip";
  slip.where = L(12, 10);
  pick.failure_outcomes = {slip};
  pick.where = L(10, 3);
  d.actions.push_back(pick);

  ExogenousEvent closes;
  closes.name = "door-closes";
  closes.guard = atom("door-open", {}, L(13, 20));
  Effect shut;
  shut.del = {templ("door-open", {}, L(13, 40))};
  closes.effects = {shut};
  closes.where = L(13, 3);
  d.events.push_back(closes);
  return d;
}

std::string validate_error(const Domain& d) {
  return error_of([&] { validate(d); });
}

std::string pddl_error(const std::string& text) {
  return error_of([&] { parse_domain_pddl(text, "d.pddl"); });
}

// ---- Domain model -------------------------------------------------------------------------

TEST(DomainValidateModel, Lookups) {
  const Domain d = robot();
  ASSERT_NE(d.find_predicate("at"), nullptr);
  EXPECT_EQ(d.find_predicate("at")->description, "item at");
  EXPECT_EQ(d.find_predicate("At"), nullptr);  // names compare exactly
  ASSERT_NE(d.find_condition("is_holding"), nullptr);
  EXPECT_EQ(d.find_condition("pick"), nullptr);
  ASSERT_NE(d.find_action("pick"), nullptr);
  EXPECT_EQ(d.find_action("pick")->duration_ticks, 2);
  ASSERT_NE(d.find_type("cup"), nullptr);
  EXPECT_EQ(d.find_type("cup")->parent, "item");
  EXPECT_EQ(d.find_type("object"), nullptr);  // implicit, not declared
  // JSON domains: conditions then actions; predicates are not API names.
  EXPECT_EQ(d.api_names(), (std::vector<std::string>{"is_holding", "pick"}));
}

TEST(DomainValidateModel, IsSubtype) {
  Domain d = robot();
  EXPECT_TRUE(d.is_subtype("cup", "cup"));
  EXPECT_TRUE(d.is_subtype("cup", "item"));
  EXPECT_TRUE(d.is_subtype("cup", "object"));
  EXPECT_TRUE(d.is_subtype("object", "object"));
  EXPECT_TRUE(d.is_subtype("undeclared", "object"));
  EXPECT_FALSE(d.is_subtype("item", "cup"));
  EXPECT_FALSE(d.is_subtype("cup", "location"));
  EXPECT_FALSE(d.is_subtype("object", "item"));
  EXPECT_FALSE(d.is_subtype("undeclared", "item"));
  // A cycle (which validate refuses) does not hang the lookup.
  d.types = {{"a", "b", {}}, {"b", "c", {}}, {"c", "a", {}}};
  EXPECT_TRUE(d.is_subtype("a", "c"));
  EXPECT_FALSE(d.is_subtype("a", "location"));
}

TEST(DomainValidateModel, GroundAtomToString) {
  EXPECT_EQ(to_string(GroundAtom{"at", {"robot", "kitchen"}, {}}), "(at robot kitchen)");
  EXPECT_EQ(to_string(GroundAtom{"door-open", {}, {}}), "(door-open)");
}

// ---- validate(Domain) ---------------------------------------------------------------------

TEST(DomainValidate, AcceptsWellFormedDomains) {
  EXPECT_NO_THROW(validate(robot()));
  // A `?i - item` variable may fill a `cup` parameter: the types overlap.
  Domain d = robot();
  d.predicates.push_back({"full", {param("c", "cup")}, "", L(14, 3), {}});
  d.actions[0].precondition = atom("full", {var("x")}, L(10, 35));
  EXPECT_NO_THROW(validate(d));
}

TEST(DomainValidate, Types) {
  Domain d = robot();
  d.types.push_back({"mug", "itme", L(14, 3)});
  EXPECT_EQ(validate_error(d), "robot.json:14:3: unknown type `itme`; did you mean `item`?");
  d = robot();
  d.types.push_back({"cup", "item", L(14, 3)});
  EXPECT_EQ(validate_error(d),
            "robot.json:14:3: duplicate type `cup`; first declared at robot.json:4:3");
  d = robot();
  d.types.push_back({"object", "item", L(14, 3)});
  EXPECT_EQ(validate_error(d),
            "robot.json:14:3: the built-in type `object` cannot have a parent type");
  EXPECT_EQ(pddl_error("(define (domain d) (:types a - b b - c c - a))"),
            "d.pddl:1:28: type `a` is its own ancestor: a -> b -> c -> a");
  EXPECT_EQ(pddl_error("(define (domain d) (:types x - a a - b b - a))"),
            "d.pddl:1:34: type `a` is its own ancestor: a -> b -> a");
  EXPECT_EQ(pddl_error("(define (domain d) (:types block) (:predicates (on ?x - blok)))"),
            "d.pddl:1:52: unknown type `blok`; did you mean `block`?");
}

TEST(DomainValidate, Names) {
  Domain d = robot();
  d.predicates[2].name = "door open";
  EXPECT_EQ(validate_error(d),
            "robot.json:8:3: invalid predicate name `door open`: names must be non-empty and "
            "cannot contain spaces, parentheses or `;`");
  d = robot();
  d.actions[0].name = "";
  EXPECT_EQ(validate_error(d),
            "robot.json:10:3: invalid action name ``: names must be non-empty and cannot "
            "contain spaces, parentheses or `;`");
  d = robot();
  d.predicates[2].name = "Or";
  EXPECT_EQ(validate_error(d),
            "robot.json:8:3: `Or` cannot be a predicate name: it is a formula keyword");
  d = robot();
  d.actions[0].params[0].name = "?x";
  EXPECT_EQ(validate_error(d),
            "robot.json:10:9: invalid parameter name `?x` of `pick`: write it without the "
            "leading `?`");
  d = robot();
  d.constants[0].name = "?kitchen";
  EXPECT_EQ(validate_error(d), "robot.json:5:3: invalid constant name `?kitchen`");
}

TEST(DomainValidate, Duplicates) {
  Domain d = robot();
  d.constants.push_back({"kitchen", "location", L(14, 3)});
  EXPECT_EQ(validate_error(d),
            "robot.json:14:3: duplicate constant `kitchen`; first declared at robot.json:5:3");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p) (p)))"),
            "d.pddl:1:38: duplicate predicate `p`; first declared at d.pddl:1:34");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p ?x ?x)))"),
            "d.pddl:1:39: duplicate parameter `?x` of `p`");
  EXPECT_EQ(pddl_error("(define (domain d) (:action a) (:action a))"),
            "d.pddl:1:41: duplicate action `a`; first declared at d.pddl:1:29");
  d = robot();
  d.conditions.push_back(d.conditions[0]);
  d.conditions[1].where = L(14, 3);
  EXPECT_EQ(validate_error(d),
            "robot.json:14:3: duplicate condition `is_holding`; first declared at "
            "robot.json:9:3");
  d = robot();
  d.events.push_back(d.events[0]);
  d.events[1].where = L(14, 3);
  EXPECT_EQ(validate_error(d),
            "robot.json:14:3: duplicate event `door-closes`; first declared at robot.json:13:3");
  d = robot();
  d.actions[0].failure_outcomes.push_back(d.actions[0].failure_outcomes[0]);
  d.actions[0].failure_outcomes[1].where = L(12, 30);
  EXPECT_EQ(validate_error(d),
            "robot.json:12:30: duplicate failure outcome `slip`; first declared at "
            "robot.json:12:10");
}

TEST(DomainValidate, ApiNameClashes) {
  Domain d = robot();
  d.actions[0].name = "is_holding";
  EXPECT_EQ(validate_error(d),
            "robot.json:10:3: `is_holding` is both a condition and an "
            "action; API names must be unique");
  d = robot();
  d.predicates_are_conditions = true;
  d.predicates[1].name = "is_holding";
  d.conditions[0].formula = atom("is_holding", {var("x")}, L(9, 20));
  d.actions[0].effects.clear();
  EXPECT_EQ(validate_error(d),
            "robot.json:7:3: `is_holding` is both a predicate and a condition; with predicates "
            "usable as conditions, their names must differ");
}

TEST(DomainValidate, AtomsInFormulas) {
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (holding ?x))\n"
                       "  (:action a :parameters (?x) :precondition (hold ?x)))"),
            "d.pddl:2:45: unknown predicate `hold`; did you mean `holding`?");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (on ?x ?y))\n"
                       "  (:action a :parameters (?x) :precondition (on ?x)))"),
            "d.pddl:2:45: `on` takes 2 arguments, but 1 is given");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (free))\n"
                       "  (:action a :parameters (?x) :precondition (free ?x ?x)))"),
            "d.pddl:2:45: `free` takes no arguments, but 2 are given");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (holding ?x))\n"
                       "  (:action a :parameters (?x) :effect (holding ?y)))"),
            "d.pddl:2:48: unbound variable `?y`; did you mean `?x`?");
  EXPECT_EQ(
      pddl_error("(define (domain d) (:types block place) (:predicates (holding ?b - block))\n"
                 "  (:action a :parameters (?p - place) :effect (holding ?p)))"),
      "d.pddl:2:56: argument 1 of `holding` must be of type `block`, but `?p` is of type "
      "`place`");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (holding ?x))\n"
                       "  (:action a :effect (holding tabel)))"),
            "d.pddl:2:31: unknown object `tabel`");
  EXPECT_EQ(pddl_error("(define (domain d) (:types block place) (:constants table - place)\n"
                       "  (:predicates (holding ?b - block)) (:action a :effect (holding tabel)))"),
            "d.pddl:2:66: unknown object `tabel`; did you mean `table`?");
  EXPECT_EQ(pddl_error("(define (domain d) (:types block place) (:constants table - place)\n"
                       "  (:predicates (holding ?b - block)) (:action a :effect (holding table)))"),
            "d.pddl:2:66: argument 1 of `holding` must be of type `block`, but `table` is of "
            "type `place`");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p ?x))\n"
                       "  (:action a :precondition (= ?x c)))"),
            "d.pddl:2:31: unbound variable `?x`");
}

TEST(DomainValidate, Quantifiers) {
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p ?x))\n"
                       "  (:action a :parameters (?x) :precondition (exists (?x) (p ?x))))"),
            "d.pddl:2:54: variable `?x` is already bound");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p ?x))\n"
                       "  (:action a :precondition (forall (?y - thing) (p ?y))))"),
            "d.pddl:2:37: unknown type `thing`");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p ?x))\n"
                       "  (:action a :effect (forall (?y) (when (p ?z) (p ?y)))))"),
            "d.pddl:2:44: unbound variable `?z`; did you mean `?y`?");
  EXPECT_EQ(pddl_error("(define (domain d) (:predicates (p ?x))\n"
                       "  (:action a :precondition (forall (?y) (p ?y))\n"
                       "   :effect (p ?y)))"),
            "d.pddl:3:15: unbound variable `?y`");
  Domain d = robot();
  Formula count;
  count.kind = Formula::Kind::at_most;
  count.bound = -1;
  count.variables = {param("y", "item", L(10, 50))};
  count.children = {atom("holding", {var("y")})};
  count.where = L(10, 35);
  d.actions[0].precondition = count;
  EXPECT_EQ(validate_error(d), "robot.json:10:35: negative bound -1 in `at-most`");
}

TEST(DomainValidate, MalformedFormulaStructures) {
  Domain d = robot();
  Formula bad = negation(atom("door-open", {}), L(10, 35));
  bad.children.push_back(atom("door-open", {}));
  d.actions[0].precondition = bad;
  EXPECT_EQ(validate_error(d),
            "robot.json:10:35: `not` takes exactly one formula, but 2 are "
            "given");
  Formula eq;
  eq.kind = Formula::Kind::equal;
  eq.args = {var("x")};
  eq.where = L(10, 35);
  d.actions[0].precondition = eq;
  EXPECT_EQ(validate_error(d), "robot.json:10:35: `=` takes exactly two terms, but 1 is given");
  Formula imp;
  imp.kind = Formula::Kind::implication;
  imp.children = {atom("door-open", {})};
  imp.where = L(10, 35);
  d.actions[0].precondition = imp;
  EXPECT_EQ(validate_error(d),
            "robot.json:10:35: `imply` takes exactly two formulas, but 1 are given");
}

TEST(DomainValidate, LocationsFallBackToTheEnclosingElement) {
  Domain d = robot();
  d.actions[0].effects[0].add[0] = templ("holding", {var("q")});  // no locations at all
  EXPECT_EQ(validate_error(d),
            "robot.json:11:10: unbound variable `?q`; did you mean `?l` or `?x`?");
  d = robot();
  d.source_file = "r.json";
  d.types[2].parent = "nothing";
  d.types[2].where = {};
  EXPECT_EQ(validate_error(d), "r.json: unknown type `nothing`");
}

TEST(DomainValidate, ConditionsEventsAndOutcomes) {
  Domain d = robot();
  d.conditions[0].formula = atom("holding", {var("y", L(9, 30))}, L(9, 20));
  EXPECT_EQ(validate_error(d), "robot.json:9:30: unbound variable `?y`; did you mean `?x`?");
  d = robot();
  d.events[0].guard = atom("door-opn", {}, L(13, 20));
  EXPECT_EQ(validate_error(d),
            "robot.json:13:20: unknown predicate `door-opn`; did you mean `door-open`?");
  d = robot();
  d.events[0].max_occurrences = -1;
  EXPECT_EQ(validate_error(d),
            "robot.json:13:3: negative max_occurrences -1 of event `door-closes`");
  d = robot();
  d.actions[0].duration_ticks = -3;
  EXPECT_EQ(validate_error(d), "robot.json:10:3: negative duration -3 of action `pick`");
  d = robot();
  Effect drop;
  drop.del = {templ("holding", {var("x")}, L(12, 40))};
  drop.add = {templ("at", {var("x"), obj("kitchn", L(12, 60))}, L(12, 50))};
  d.actions[0].failure_outcomes[0].effects = {drop};
  EXPECT_EQ(validate_error(d),
            "robot.json:12:60: unknown object `kitchn`; did you mean `kitchen`?");
  d = robot();
  d.actions[0].effects[0].forall = {param("x", "item", L(11, 12))};
  EXPECT_EQ(validate_error(d), "robot.json:11:12: variable `?x` is already bound");
}

// ---- validate(Task, Domain) ---------------------------------------------------------------

Task kitchen_task() {
  Task t;
  t.name = "fetch";
  t.source_file = "fetch.json";
  t.where = {"fetch.json", 1, 1};
  t.objects = {{"mug", "cup", {"fetch.json", 2, 3}}, {"hall", "location", {"fetch.json", 3, 3}}};
  t.init = {{"at", {"mug", "kitchen"}, {"fetch.json", 4, 3}}};
  t.unknown = {{"door-open", {}, {"fetch.json", 5, 3}}};
  t.one_of = {
      {{"holding", {"mug"}, {"fetch.json", 6, 4}}, {"at", {"mug", "hall"}, {"fetch.json", 6, 20}}}};
  t.goal = atom("at", {obj("mug"), obj("hall")}, {"fetch.json", 7, 3});
  return t;
}

std::string task_error(const Task& t) {
  return error_of([&] { validate(t, robot()); });
}

TEST(DomainValidateTask, AcceptsWellFormedTask) {
  Task t = kitchen_task();
  EXPECT_NO_THROW(validate(t, robot()));
}

TEST(DomainValidateTask, Objects) {
  Task t = kitchen_task();
  t.objects.push_back({"mug", "cup", {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t),
            "fetch.json:8:3: duplicate object `mug`; first declared at fetch.json:2:3");
  t = kitchen_task();
  t.objects.push_back({"kitchen", "location", {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t), "fetch.json:8:3: object `kitchen` is already a constant of the domain");
  t = kitchen_task();
  t.objects.push_back({"plate", "dish", {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t), "fetch.json:8:3: unknown type `dish`");
  t = kitchen_task();
  t.objects.push_back({"big mug", "cup", {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t),
            "fetch.json:8:3: invalid object name `big mug`: names must be non-empty and cannot "
            "contain spaces, parentheses or `;`");
}

TEST(DomainValidateTask, GroundAtoms) {
  Task t = kitchen_task();
  t.init.push_back({"hold", {"mug"}, {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t), "fetch.json:8:3: unknown predicate `hold`; did you mean `holding`?");
  t = kitchen_task();
  t.init.push_back({"holding", {}, {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t), "fetch.json:8:3: `holding` takes 1 argument, but 0 are given");
  t = kitchen_task();
  t.init.push_back({"holding", {"mugg"}, {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t),
            "fetch.json:8:3: unknown object `mugg` in (holding mugg); did you mean `mug`?");
  t = kitchen_task();
  t.init.push_back({"holding", {"hall"}, {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t),
            "fetch.json:8:3: argument 1 of `holding` must be of type `item`, but "
            "`hall` is of type `location`");
  t = kitchen_task();
  t.unknown.push_back({"holding", {"hall"}, {}});  // falls back to the task's location
  EXPECT_EQ(task_error(t),
            "fetch.json:1:1: argument 1 of `holding` must be of type `item`, but "
            "`hall` is of type `location`");
}

TEST(DomainValidateTask, UncertaintyIsConsistent) {
  Task t = kitchen_task();
  t.unknown.push_back({"at", {"mug", "kitchen"}, {"fetch.json", 8, 3}});
  EXPECT_EQ(task_error(t), "fetch.json:8:3: atom `(at mug kitchen)` is both in init and unknown");
  t = kitchen_task();
  t.one_of.push_back({{"door-open", {}, {"fetch.json", 8, 4}}});
  EXPECT_EQ(task_error(t),
            "fetch.json:8:4: atom `(door-open)` is both unknown and in a one-of group");
  t = kitchen_task();
  t.one_of.push_back({{"at", {"mug", "kitchen"}, {"fetch.json", 8, 4}}});
  EXPECT_EQ(task_error(t),
            "fetch.json:8:4: atom `(at mug kitchen)` is both in init and in a "
            "one-of group (the group decides its value)");
  t = kitchen_task();
  t.one_of.push_back({{"holding", {"mug"}, {"fetch.json", 8, 4}}});
  EXPECT_EQ(task_error(t), "fetch.json:8:4: atom `(holding mug)` is in two one-of groups");
  t = kitchen_task();
  t.one_of[0].push_back({"holding", {"mug"}, {"fetch.json", 6, 40}});
  EXPECT_EQ(task_error(t),
            "fetch.json:6:40: atom `(holding mug)` appears twice in one one-of group");
  t = kitchen_task();
  t.one_of.push_back({});
  EXPECT_EQ(task_error(t), "fetch.json:1:1: one-of group 2 is empty");
}

TEST(DomainValidateTask, Goal) {
  Task t = kitchen_task();
  t.goal = atom("holding", {var("x", {"fetch.json", 7, 12})}, {"fetch.json", 7, 3});
  EXPECT_EQ(task_error(t), "fetch.json:7:12: unbound variable `?x`");
  t = kitchen_task();
  t.goal = atom("at", {obj("mug"), obj("kitchen")}, {"fetch.json", 7, 3});  // a constant
  EXPECT_NO_THROW(validate(t, robot()));
  t.goal = atom("at", {obj("mug"), obj("hal")}, {"fetch.json", 7, 3});
  EXPECT_EQ(task_error(t), "fetch.json:7:3: unknown object `hal`; did you mean `hall`?");
  Formula all;
  all.kind = Formula::Kind::forall;
  all.variables = {param("c", "cup", {"fetch.json", 7, 20})};
  all.children = {negation(atom("holding", {var("c")}))};
  all.where = {"fetch.json", 7, 3};
  t.goal = all;
  EXPECT_NO_THROW(validate(t, robot()));
}

TEST(DomainValidateTask, PddlProblemAgainstPddlDomain) {
  const Domain d = parse_domain_pddl(
      "(define (domain b) (:types block) (:predicates (on ?x ?y - block) (clear ?x - block)))",
      "b.pddl");
  EXPECT_EQ(error_of([&] {
              parse_task_pddl(
                  "(define (problem p) (:domain b) (:objects a c - block)\n"
                  " (:init (on a c) (clear a b)) (:goal (on c a)))",
                  "p.pddl", d);
            }),
            "p.pddl:2:18: `clear` takes 1 argument, but 2 are given");
  EXPECT_EQ(error_of([&] {
              parse_task_pddl(
                  "(define (problem p) (:domain b) (:objects a a - block)\n"
                  " (:goal (on a a)))",
                  "p.pddl", d);
            }),
            "p.pddl:1:45: duplicate object `a`; first declared at p.pddl:1:43");
}

}  // namespace
}  // namespace btcheck::domain
