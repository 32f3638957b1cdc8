// The PDDL reader: exact structures for well-formed domains and problems, and the exact message
// and file:line:col of every error path, including hostile input (deep nesting, huge files,
// truncated files, NUL bytes).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"

namespace btcheck::domain {
namespace {

const std::string kFixtures = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/pddl/";

// "file:line:col: message" of the InputError `f` throws, so that one string pins both.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string domain_error(const std::string& text) {
  return error_of([&] { parse_domain_pddl(text, "d.pddl"); });
}

std::string at(const SourceLocation& where) {
  return to_string(where);
}

// A scratch file that is removed when the test ends.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content)
      : path_((std::filesystem::temp_directory_path() /
               ("btcheck_pddl_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    std::ofstream(path_, std::ios::binary) << content;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(PddlReader, ParsesBlocksDomain) {
  const std::string file = kFixtures + "blocks.pddl";
  const Domain d = load_domain_pddl(file);
  EXPECT_EQ(d.name, "blocks");
  EXPECT_EQ(d.source_file, file);
  EXPECT_TRUE(d.predicates_are_conditions);
  EXPECT_TRUE(d.conditions.empty());
  EXPECT_TRUE(d.events.empty());

  ASSERT_EQ(d.types.size(), 3u);
  EXPECT_EQ(d.types[0].name, "block");
  EXPECT_EQ(d.types[0].parent, "surface");
  EXPECT_EQ(at(d.types[0].where), file + ":5:11");
  EXPECT_EQ(d.types[1].name, "table");
  EXPECT_EQ(d.types[1].parent, "surface");
  EXPECT_EQ(d.types[2].name, "surface");
  EXPECT_EQ(d.types[2].parent, "");  // a root type
  EXPECT_EQ(at(d.types[2].where), file + ":6:11");

  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].name, "table1");
  EXPECT_EQ(d.constants[0].type, "table");
  EXPECT_EQ(at(d.constants[0].where), file + ":7:15");

  ASSERT_EQ(d.predicates.size(), 6u);
  const Predicate& on = d.predicates[0];
  EXPECT_EQ(on.name, "on");
  EXPECT_EQ(on.description, "");
  EXPECT_EQ(at(on.where), file + ":8:17");
  ASSERT_EQ(on.params.size(), 2u);
  EXPECT_EQ(on.params[0].name, "b");
  EXPECT_EQ(on.params[0].type, "block");
  EXPECT_EQ(at(on.params[0].where), file + ":8:20");
  EXPECT_EQ(on.params[1].name, "s");
  EXPECT_EQ(on.params[1].type, "surface");
  EXPECT_EQ(at(on.params[1].where), file + ":8:31");
  EXPECT_EQ(d.predicates[3].name, "hand-empty");
  EXPECT_TRUE(d.predicates[3].params.empty());

  ASSERT_EQ(d.actions.size(), 3u);
  const Action& pick = d.actions[0];
  EXPECT_EQ(pick.name, "pick");
  EXPECT_EQ(at(pick.where), file + ":14:12");
  EXPECT_EQ(pick.duration_ticks, 0);
  ASSERT_EQ(pick.params.size(), 2u);
  EXPECT_EQ(pick.params[1].name, "s");
  EXPECT_EQ(pick.params[1].type, "surface");

  const Formula& pre = pick.precondition;
  EXPECT_EQ(pre.kind, Formula::Kind::conjunction);
  EXPECT_EQ(at(pre.where), file + ":16:19");
  ASSERT_EQ(pre.children.size(), 4u);
  EXPECT_EQ(pre.children[0].kind, Formula::Kind::atom);
  EXPECT_EQ(pre.children[0].predicate, "on");
  EXPECT_EQ(at(pre.children[0].where), file + ":16:24");
  ASSERT_EQ(pre.children[0].args.size(), 2u);
  EXPECT_EQ(pre.children[0].args[0].kind, Term::Kind::variable);
  EXPECT_EQ(pre.children[0].args[0].name, "b");
  EXPECT_EQ(at(pre.children[0].args[0].where), file + ":16:28");
  EXPECT_EQ(pre.children[2].predicate, "hand-empty");
  EXPECT_TRUE(pre.children[2].args.empty());
  const Formula& neq = pre.children[3];
  EXPECT_EQ(neq.kind, Formula::Kind::negation);
  ASSERT_EQ(neq.children.size(), 1u);
  EXPECT_EQ(neq.children[0].kind, Formula::Kind::equal);
  EXPECT_EQ(at(neq.children[0].where), file + ":16:64");
  ASSERT_EQ(neq.children[0].args.size(), 2u);
  EXPECT_EQ(neq.children[0].args[1].name, "s");

  // Unconditional literals form one group.
  ASSERT_EQ(pick.effects.size(), 1u);
  const Effect& e = pick.effects[0];
  EXPECT_TRUE(e.forall.empty());
  EXPECT_TRUE(e.condition.is_truth());
  EXPECT_EQ(at(e.where), file + ":17:13");
  ASSERT_EQ(e.add.size(), 2u);
  EXPECT_EQ(e.add[0].predicate, "holding");
  EXPECT_EQ(at(e.add[0].where), file + ":17:18");
  EXPECT_EQ(e.add[1].predicate, "clear");
  ASSERT_EQ(e.del.size(), 2u);
  EXPECT_EQ(e.del[0].predicate, "on");
  EXPECT_EQ(e.del[0].args.size(), 2u);
  EXPECT_EQ(e.del[1].predicate, "hand-empty");

  // Each `when` is its own group, after the unconditional one.
  const Action& place = d.actions[1];
  ASSERT_EQ(place.effects.size(), 3u);
  EXPECT_EQ(place.effects[0].add.size(), 2u);
  EXPECT_EQ(place.effects[0].del.size(), 1u);
  EXPECT_TRUE(place.effects[0].condition.is_truth());
  const Effect& not_table = place.effects[1];
  EXPECT_EQ(at(not_table.where), file + ":22:18");
  EXPECT_EQ(not_table.condition.kind, Formula::Kind::negation);
  EXPECT_EQ(not_table.condition.children[0].kind, Formula::Kind::equal);
  EXPECT_EQ(not_table.condition.children[0].args[1].kind, Term::Kind::constant);
  EXPECT_EQ(not_table.condition.children[0].args[1].name, "table1");
  EXPECT_TRUE(not_table.add.empty());
  ASSERT_EQ(not_table.del.size(), 1u);
  EXPECT_EQ(not_table.del[0].predicate, "clear");
  const Effect& breaks = place.effects[2];
  EXPECT_EQ(at(breaks.where), file + ":23:18");
  EXPECT_EQ(breaks.condition.kind, Formula::Kind::atom);
  EXPECT_EQ(breaks.condition.predicate, "fragile");
  ASSERT_EQ(breaks.add.size(), 1u);
  EXPECT_EQ(breaks.add[0].predicate, "broken");

  // forall + when: one group with the variable and the condition.
  const Action& sweep = d.actions[2];
  EXPECT_TRUE(sweep.params.empty());
  EXPECT_TRUE(sweep.precondition.is_truth());
  ASSERT_EQ(sweep.effects.size(), 1u);
  const Effect& s = sweep.effects[0];
  EXPECT_EQ(at(s.where), file + ":27:15");
  ASSERT_EQ(s.forall.size(), 1u);
  EXPECT_EQ(s.forall[0].name, "b");
  EXPECT_EQ(s.forall[0].type, "block");
  EXPECT_EQ(s.condition.predicate, "broken");
  EXPECT_TRUE(s.add.empty());
  ASSERT_EQ(s.del.size(), 2u);
  EXPECT_EQ(s.del[1].predicate, "on");
  EXPECT_EQ(s.del[1].args[1].kind, Term::Kind::constant);
  EXPECT_EQ(s.del[1].args[1].name, "table1");

  EXPECT_EQ(d.api_names(),
            (std::vector<std::string>{"pick", "place", "sweep", "on", "clear", "holding",
                                      "hand-empty", "fragile", "broken"}));
}

TEST(PddlReader, ParsesBlocksProblem) {
  const Domain d = load_domain_pddl(kFixtures + "blocks.pddl");
  const std::string file = kFixtures + "blocks-problem.pddl";
  const Task t = load_task_pddl(file, d);
  EXPECT_EQ(t.name, "stack-two");
  EXPECT_EQ(t.source_file, file);
  EXPECT_EQ(at(t.where), file + ":1:1");
  ASSERT_EQ(t.objects.size(), 2u);
  EXPECT_EQ(t.objects[0].name, "a");
  EXPECT_EQ(t.objects[0].type, "block");
  EXPECT_EQ(at(t.objects[1].where), file + ":3:15");
  // The negative literal is dropped: the initial state is closed-world.
  ASSERT_EQ(t.init.size(), 6u);
  EXPECT_EQ(to_string(t.init[0]), "(on a table1)");
  EXPECT_EQ(at(t.init[0].where), file + ":4:10");
  EXPECT_EQ(to_string(t.init[5]), "(hand-empty)");
  EXPECT_TRUE(t.unknown.empty());
  EXPECT_TRUE(t.one_of.empty());
  EXPECT_TRUE(t.blackboard.empty());
  ASSERT_EQ(t.goal.kind, Formula::Kind::conjunction);
  ASSERT_EQ(t.goal.children.size(), 2u);
  const Formula& all = t.goal.children[1];
  EXPECT_EQ(all.kind, Formula::Kind::forall);
  ASSERT_EQ(all.variables.size(), 1u);
  EXPECT_EQ(all.variables[0].name, "x");
  EXPECT_EQ(all.variables[0].type, "block");
  EXPECT_EQ(all.children[0].kind, Formula::Kind::negation);
}

TEST(PddlReader, KeywordsInAnyCaseNamesAsWritten) {
  const Domain d = parse_domain_pddl(
      "(DEFINE (DOMAIN Doors)\n"
      " (:REQUIREMENTS :STRIPS :Typing)\n"
      " (:TYPES Door - OBJECT)\n"
      " (:PREDICATES (Door-Open ?D - Door))\n"
      " (:ACTION Open :PARAMETERS (?D - Door) :PRECONDITION (NOT (Door-Open ?D))\n"
      "  :EFFECT (AND (Door-Open ?D))))",
      "up.pddl");
  EXPECT_EQ(d.name, "Doors");
  ASSERT_EQ(d.types.size(), 1u);
  EXPECT_EQ(d.types[0].name, "Door");
  EXPECT_EQ(d.types[0].parent, "");  // `OBJECT` is the built-in root
  EXPECT_EQ(d.predicates[0].name, "Door-Open");
  EXPECT_EQ(d.actions[0].name, "Open");
  EXPECT_EQ(d.actions[0].params[0].name, "D");
  EXPECT_EQ(d.actions[0].precondition.kind, Formula::Kind::negation);
  // Names are case-insensitive too, and every use takes the declaration's spelling.
  const Domain lower = parse_domain_pddl(
      "(define (domain d) (:predicates (Door-Open ?x))\n"
      " (:action a :parameters (?D) :effect (door-open ?d)))",
      "d.pddl");
  EXPECT_EQ(lower.actions[0].effects[0].add[0].predicate, "Door-Open");
  EXPECT_EQ(lower.actions[0].effects[0].add[0].args[0].name, "D");
  // Two declarations that differ only in case are one name declared twice.
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (Door-Open) (door-open)))"),
            "d.pddl:1:46: predicate `door-open` is already declared as `Door-Open` at "
            "d.pddl:1:34; PDDL names are case-insensitive");
  // A misspelling is still one, with the declaration's spelling suggested.
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (Door-Open))\n"
                         " (:action a :effect (door-opn)))"),
            "d.pddl:2:21: unknown predicate `door-opn`; did you mean `Door-Open`?");
}

TEST(PddlReader, IpcProblemsInUpperCaseReadAgainstLowerCaseDeclarations) {
  const std::string dir = kFixtures + "ipc/";
  const Domain d = load_domain_pddl(dir + "blocksworld-domain.pddl");
  const Task t = load_task_pddl(dir + "blocksworld-4-0.pddl", d);
  ASSERT_EQ(t.init.size(), 9u);
  EXPECT_EQ(to_string(t.init[0]), "(clear C)");  // `(CLEAR C)`: the predicate's spelling
  EXPECT_EQ(to_string(t.init[8]), "(handempty)");
  ASSERT_EQ(t.goal.children.size(), 3u);
  EXPECT_EQ(t.goal.children[0].predicate, "on");
  EXPECT_EQ(t.goal.children[0].args[0].name, "D");

  // Logistics declares `OBJ`; its problems may write `obj`.
  const Domain logistics = load_domain_pddl(dir + "logistics-domain.pddl");
  const Task l = load_task_pddl(dir + "logistics-4-0.pddl", logistics);
  EXPECT_EQ(to_string(l.init[0]), "(OBJ obj11)");
}

TEST(PddlReader, EitherTypes) {
  const std::string dir = kFixtures + "ipc/";
  const Domain d = load_domain_pddl(dir + "zenotravel-domain.pddl");
  // A predicate's parameter takes the members' common supertype.
  const Predicate* at = d.find_predicate("at");
  ASSERT_NE(at, nullptr);
  EXPECT_EQ(at->params[0].type, "object");
  // An action's parameter too, and a type trait in its precondition admits only the members.
  const Action* check_in = d.find_action("check-in");
  ASSERT_NE(check_in, nullptr);
  EXPECT_EQ(check_in->params[0].type, "object");
  ASSERT_EQ(check_in->precondition.kind, Formula::Kind::conjunction);
  EXPECT_EQ(check_in->precondition.children[0].predicate, "either-person-aircraft");
  const Predicate* trait = d.find_predicate("either-person-aircraft");
  ASSERT_NE(trait, nullptr);
  EXPECT_EQ(trait->true_for_types, (std::vector<std::string>{"person", "aircraft"}));
  // Capitalised types and objects in the problem resolve to the declarations.
  const Task t = load_task_pddl(dir + "zenotravel-2.pddl", d);
  EXPECT_EQ(t.objects[0].name, "Plane1");
  EXPECT_EQ(t.objects[0].type, "aircraft");
  EXPECT_EQ(to_string(t.init[0]), "(at Plane1 City0)");

  // A quantified variable of an `either` type: the body holds for the members' objects.
  const Domain q = parse_domain_pddl(
      "(define (domain q) (:types a b c)\n"
      " (:predicates (p ?x))\n"
      " (:action go :precondition (forall (?x - (either a b)) (p ?x)) :effect (and)))",
      "q.pddl");
  EXPECT_EQ(q.actions[0].precondition.children[0].kind, Formula::Kind::implication);
  EXPECT_EQ(domain_error("(define (domain d) (:types a) (:predicates (p ?x - (either a z))))"),
            "d.pddl:1:47: unknown type `z` in `either`; did you mean `a`?");
}

TEST(PddlReader, UntypedNamesAreObjects) {
  const Domain d = parse_domain_pddl(
      "(define (domain plain) (:constants home) (:predicates (at ?x ?y))\n"
      " (:action go :parameters (?from ?to) :precondition (at ?from home)\n"
      "  :effect (and (not (at ?from home)) (at ?to home))))",
      "plain.pddl");
  EXPECT_TRUE(d.types.empty());
  EXPECT_EQ(d.constants[0].type, "object");
  EXPECT_EQ(d.predicates[0].params[1].type, "object");
  EXPECT_EQ(d.actions[0].params[0].type, "object");
}

TEST(PddlReader, AnActionNamedLikeAPredicateIsAnErrorWithBothPlaces) {
  // A predicate is a condition too (PDDL's binding rule): a leaf <open/> would mean either.
  try {
    parse_domain_pddl(
        "(define (domain doors) (:predicates (open))\n (:action open :effect (open)))", "d.pddl");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "d.pddl:2:11: `open` is both an action and a predicate (declared at d.pddl:1:38); "
              "with predicates usable as conditions, a leaf `<open/>` could mean either");
    EXPECT_EQ(e.help(), "rename the action or the predicate, e.g. the action to `do-open`");
  }
}

TEST(PddlReader, EmptyPreconditionAndEffect) {
  const Domain d = parse_domain_pddl(
      "(define (domain e) (:action noop :parameters () :precondition () :effect ()))", "e.pddl");
  EXPECT_TRUE(d.actions[0].precondition.is_truth());
  EXPECT_TRUE(d.actions[0].effects.empty());
  const Domain d2 = parse_domain_pddl("(define (domain e) (:action noop :effect (and)))", "e.pddl");
  EXPECT_TRUE(d2.actions[0].effects.empty());
}

TEST(PddlReader, FormulaTextLocationsStartAtGivenPosition) {
  const Formula f = parse_formula_text("(at-most 2 (?x ?y - block)\n  (holding ?x))",
                                       SourceLocation{"d.json", 3, 10});
  EXPECT_EQ(f.kind, Formula::Kind::at_most);
  EXPECT_EQ(f.bound, 2);
  EXPECT_EQ(at(f.where), "d.json:3:10");
  ASSERT_EQ(f.variables.size(), 2u);
  EXPECT_EQ(f.variables[0].name, "x");
  EXPECT_EQ(f.variables[0].type, "block");
  EXPECT_EQ(f.variables[1].type, "block");
  EXPECT_EQ(at(f.variables[1].where), "d.json:3:25");
  ASSERT_EQ(f.children.size(), 1u);
  EXPECT_EQ(f.children[0].predicate, "holding");
  EXPECT_EQ(at(f.children[0].where), "d.json:4:3");
  EXPECT_EQ(at(f.children[0].args[0].where), "d.json:4:12");

  const Formula g =
      parse_formula_text("(or (imply (p) (q)) (exists (?z) (at-least 0 () (r ?z))) (not (= a ?z)))",
                         SourceLocation{"d.json", 1, 1});
  ASSERT_EQ(g.kind, Formula::Kind::disjunction);
  ASSERT_EQ(g.children.size(), 3u);
  EXPECT_EQ(g.children[0].kind, Formula::Kind::implication);
  EXPECT_EQ(g.children[0].children.size(), 2u);
  EXPECT_EQ(g.children[1].kind, Formula::Kind::exists);
  EXPECT_EQ(g.children[1].variables[0].type, "object");
  EXPECT_EQ(g.children[1].children[0].kind, Formula::Kind::at_least);
  EXPECT_EQ(g.children[1].children[0].bound, 0);
  EXPECT_TRUE(g.children[1].children[0].variables.empty());
  EXPECT_EQ(g.children[2].children[0].args[0].kind, Term::Kind::constant);
  EXPECT_EQ(g.children[2].children[0].args[1].kind, Term::Kind::variable);

  // Unknown start: locations stay unknown but keep the file.
  const Formula u = parse_formula_text("(p)", SourceLocation{"x.json", 0, 0});
  EXPECT_EQ(at(u.where), "x.json");
}

TEST(PddlReader, EffectTextNestingIsFlattenedIntoGroups) {
  const auto effects = parse_effect_text(
      "(and (a) (forall (?x) (and (b ?x) (when (c ?x) (when (d) (and (e ?x) (not (f)))))))"
      " (not (g)))",
      SourceLocation{"t.json", 1, 1});
  ASSERT_EQ(effects.size(), 3u);
  // The top-level group collects (a) and (not (g)).
  EXPECT_TRUE(effects[0].forall.empty());
  EXPECT_TRUE(effects[0].condition.is_truth());
  ASSERT_EQ(effects[0].add.size(), 1u);
  EXPECT_EQ(effects[0].add[0].predicate, "a");
  ASSERT_EQ(effects[0].del.size(), 1u);
  EXPECT_EQ(effects[0].del[0].predicate, "g");
  EXPECT_EQ(at(effects[0].where), "t.json:1:1");
  // forall ?x: (b ?x)
  ASSERT_EQ(effects[1].forall.size(), 1u);
  EXPECT_EQ(effects[1].forall[0].name, "x");
  EXPECT_TRUE(effects[1].condition.is_truth());
  EXPECT_EQ(effects[1].add[0].predicate, "b");
  EXPECT_EQ(at(effects[1].where), "t.json:1:10");
  // forall ?x, when (c ?x) and (d): the nested conditions are conjoined.
  const Effect& inner = effects[2];
  ASSERT_EQ(inner.forall.size(), 1u);
  ASSERT_EQ(inner.condition.kind, Formula::Kind::conjunction);
  ASSERT_EQ(inner.condition.children.size(), 2u);
  EXPECT_EQ(inner.condition.children[0].predicate, "c");
  EXPECT_EQ(inner.condition.children[1].predicate, "d");
  ASSERT_EQ(inner.add.size(), 1u);
  EXPECT_EQ(inner.add[0].predicate, "e");
  ASSERT_EQ(inner.del.size(), 1u);
  EXPECT_EQ(inner.del[0].predicate, "f");

  const auto single = parse_effect_text("(door-open)", SourceLocation{"t.json", 2, 5});
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0].add[0].predicate, "door-open");
  EXPECT_EQ(at(single[0].where), "t.json:2:5");
}

TEST(PddlReader, ConformantInitForms) {
  const Domain d = load_domain_pddl(kFixtures + "blocks.pddl");
  const Task t = parse_task_pddl(
      "(define (problem p) (:domain blocks) (:objects a b - block)\n"
      " (:init (hand-empty) (unknown (fragile a))\n"
      "        (oneof (on a table1) (on a b)))\n"
      " (:goal (holding a)))",
      "p.pddl", d);
  ASSERT_EQ(t.unknown.size(), 1u);
  EXPECT_EQ(to_string(t.unknown[0]), "(fragile a)");
  EXPECT_EQ(at(t.unknown[0].where), "p.pddl:2:31");
  ASSERT_EQ(t.one_of.size(), 1u);
  ASSERT_EQ(t.one_of[0].size(), 2u);
  EXPECT_EQ(to_string(t.one_of[0][1]), "(on a b)");
  EXPECT_EQ(t.init.size(), 1u);

  // A domain that has a predicate called `unknown` keeps it an ordinary atom.
  const Domain u =
      parse_domain_pddl("(define (domain u) (:predicates (unknown ?x)) (:constants c))", "u.pddl");
  const Task tu = parse_task_pddl(
      "(define (problem p) (:domain u) (:init (unknown c)) (:goal (unknown c)))", "p.pddl", u);
  ASSERT_EQ(tu.init.size(), 1u);
  EXPECT_EQ(to_string(tu.init[0]), "(unknown c)");
  EXPECT_TRUE(tu.unknown.empty());
}

TEST(PddlReader, ColumnsCountCharactersNotBytes) {
  EXPECT_EQ(domain_error("(define (domain ü) foo)"),
            "d.pddl:1:20: expected `(` to start a section such as `(:predicates ...)`, or `)` "
            "to end the domain, found `foo`");
}

TEST(PddlReader, CommentsAndLineEndings) {
  const Domain d = parse_domain_pddl(
      "; header\r\n(define ; here\r\n (domain c) ;; (:action fake)\r\n (:predicates (p)))\r\n",
      "c.pddl");
  EXPECT_EQ(d.name, "c");
  EXPECT_EQ(at(d.predicates[0].where), "c.pddl:4:16");
}

TEST(PddlReader, ParseGroundAtom) {
  const GroundAtom a = parse_ground_atom("  (at robot kitchen)", SourceLocation{"cli", 1, 1});
  EXPECT_EQ(a.predicate, "at");
  EXPECT_EQ(a.args, (std::vector<std::string>{"robot", "kitchen"}));
  EXPECT_EQ(at(a.where), "cli:1:3");
  EXPECT_EQ(to_string(parse_ground_atom("(door-open)", {})), "(door-open)");
  EXPECT_EQ(error_of([] {
              parse_ground_atom("(at ?r kitchen)", SourceLocation{"cli", 1, 1});
            }),
            "cli:1:5: a ground atom cannot contain the variable `?r`");
  EXPECT_EQ(error_of([] {
              parse_ground_atom("(not (p))", SourceLocation{"cli", 1, 1});
            }),
            "cli:1:1: expected a ground atom such as `(door-open)` or `(at robot kitchen)`");
  EXPECT_EQ(error_of([] {
              parse_ground_atom("door-open", SourceLocation{"cli", 1, 1});
            }),
            "cli:1:1: expected `(` to start a formula, found `door-open`");
  EXPECT_EQ(error_of([] {
              parse_ground_atom("(p) (q)", SourceLocation{"cli", 1, 1});
            }),
            "cli:1:5: unexpected `(` after the formula");
}

TEST(PddlReader, LoadDomainDispatchesByExtensionThenContent) {
  const Domain d = load_domain(kFixtures + "blocks.pddl");
  EXPECT_EQ(d.name, "blocks");
  const Task t = load_task(kFixtures + "blocks-problem.pddl", d);
  EXPECT_EQ(t.name, "stack-two");

  TempFile sniffed("sniffed.txt", "\xEF\xBB\xBF  ; a comment first\n(define (domain s))");
  EXPECT_EQ(load_domain(sniffed.path()).name, "s");

  TempFile neither("neither.txt", "\n  domain: x\n");
  EXPECT_EQ(error_of([&] { load_domain(neither.path()); }),
            neither.path() + ":2:3: cannot tell whether `" + neither.path() +
                "` is JSON or PDDL: it starts with `d`, expected `{` or `(` (or name the file "
                ".json or .pddl)");
  TempFile empty("empty.txt", "  \n");
  EXPECT_EQ(error_of([&] { load_domain(empty.path()); }),
            empty.path() + ": `" + empty.path() + "` is empty: expected a JSON or PDDL domain");
  EXPECT_EQ(error_of([] { load_domain("/nonexistent/x.dom"); }),
            "/nonexistent/x.dom: cannot open `/nonexistent/x.dom`: No such file or directory");
  EXPECT_EQ(error_of([] { load_domain_pddl("/nonexistent/x.pddl"); }),
            "/nonexistent/x.pddl: cannot open `/nonexistent/x.pddl`: No such file or directory");
}

// ---- Error paths --------------------------------------------------------------------------

TEST(PddlReaderErrors, FixtureFiles) {
  const std::string f = kFixtures;
  EXPECT_EQ(error_of([&] { load_domain_pddl(f + "broken-typo-keyword.pddl"); }),
            f + "broken-typo-keyword.pddl:5:5: unknown keyword `:precondtion` in action "
                "`open-door`; did you mean `:precondition`?");
  EXPECT_EQ(error_of([&] { load_domain_pddl(f + "broken-unbalanced.pddl"); }),
            f + "broken-unbalanced.pddl:1:1: unbalanced parentheses: this `(` is never closed");
  EXPECT_EQ(error_of([&] { load_domain_pddl(f + "broken-durative.pddl"); }),
            f + "broken-durative.pddl:2:26: requirement `:durative-actions` is not supported; "
                "btcheck reads PDDL without time, numbers, derived predicates, preferences or "
                "constraints");
  EXPECT_EQ(error_of([&] { load_domain_pddl(f + "broken-unknown-predicate.pddl"); }),
            f + "broken-unknown-predicate.pddl:7:19: unknown predicate `hold`; did you mean "
                "`holding`?");
  const Domain blocks = load_domain_pddl(f + "blocks.pddl");
  EXPECT_EQ(error_of([&] { load_task_pddl(f + "broken-wrong-domain-problem.pddl", blocks); }),
            f + "broken-wrong-domain-problem.pddl:2:12: problem `p1` is for domain `logistics`, "
                "but the domain given is `blocks`");
}

TEST(PddlReaderErrors, Structure) {
  EXPECT_EQ(domain_error(""),
            "d.pddl:1:1: unexpected end of input; expected `(define (domain "
            "NAME) ...)`");
  EXPECT_EQ(domain_error("  \n  "),
            "d.pddl:2:3: unexpected end of input; expected `(define "
            "(domain NAME) ...)`");
  EXPECT_EQ(domain_error("(defne (domain d))"), "d.pddl:1:2: expected `define`, found `defne`");
  EXPECT_EQ(domain_error("(define (problem p))"),
            "d.pddl:1:10: this is a PDDL problem, but a domain is expected here");
  EXPECT_EQ(domain_error("(define (domain))"),
            "d.pddl:1:16: expected the domain's name, found `)`");
  EXPECT_EQ(domain_error("(define (domain a b))"),
            "d.pddl:1:19: `(domain NAME)` takes one name; found `b` instead of `)`");
  EXPECT_EQ(domain_error("(define (domain d)))"),
            "d.pddl:1:20: unbalanced parentheses: this `)` has no matching `(`");
  EXPECT_EQ(domain_error("(define (domain d)) (extra)"),
            "d.pddl:1:21: unexpected `(` after the end of the domain");
  EXPECT_EQ(domain_error("(define (domain d)\n  (:predicates (p ?x"),
            "d.pddl:2:16: unbalanced parentheses: this `(` is never closed");
  EXPECT_EQ(domain_error("(define (domain d) (:predicate (p)))"),
            "d.pddl:1:21: unknown domain section `:predicate`; did you mean `:predicates`?");
  EXPECT_EQ(domain_error("(define (domain d) (:types a) (:types b))"),
            "d.pddl:1:32: duplicate `:types` section; the first is at d.pddl:1:21");
  EXPECT_EQ(domain_error("(define (domain d) (:requirements :typng))"),
            "d.pddl:1:35: unknown requirement `:typng`; did you mean `:typing`?");
  EXPECT_EQ(domain_error("(define (domain d) (:requirements :numeric-fluents))"),
            "d.pddl:1:35: requirement `:numeric-fluents` is not supported; btcheck reads PDDL "
            "without time, numbers, derived predicates, preferences or constraints");
  EXPECT_EQ(domain_error("(define (domain d) (:functions (f)))"),
            "d.pddl:1:21: `:functions` (numeric fluents) are not supported");
  EXPECT_EQ(domain_error("(define (domain d) (:derived (p) (q)))"),
            "d.pddl:1:21: `:derived` predicates are not supported");
  EXPECT_EQ(domain_error("(define (domain d) (:durative-action a))"),
            "d.pddl:1:21: durative actions are not supported");
}

TEST(PddlReaderErrors, TypedLists) {
  EXPECT_EQ(domain_error("(define (domain d) (:types a - (either b c)))"),
            "d.pddl:1:32: `either` types are not supported in `:types`; declare a common "
            "supertype instead");
  EXPECT_EQ(domain_error("(define (domain d) (:types a b) (:constants k - (either a b)))"),
            "d.pddl:1:49: `either` types are not supported in `:constants`; declare a common "
            "supertype instead");
  EXPECT_EQ(domain_error("(define (domain d) (:types - a))"),
            "d.pddl:1:28: `-` must follow the names it gives a type to, in `:types`");
  EXPECT_EQ(domain_error("(define (domain d) (:types a -))"),
            "d.pddl:1:31: expected a type name after `-`, found `)`");
  EXPECT_EQ(domain_error("(define (domain d) (:types object - a))"),
            "d.pddl:1:28: the built-in type `object` cannot have a parent type");
  EXPECT_EQ(domain_error("(define (domain d) (:constants ?c))"),
            "d.pddl:1:32: expected a name, found the variable `?c` in `:constants`");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p x)))"),
            "d.pddl:1:36: expected a variable such as `?x`, found `x`");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p ?)))"),
            "d.pddl:1:36: a variable needs a name after `?`");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p (?x))))"),
            "d.pddl:1:36: expected a variable such as `?x`, `- type` or `)` in the parameters "
            "of `p`, found `(`");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates p))"),
            "d.pddl:1:33: expected `(` to start a predicate such as `(on ?x ?y)`, found `p`");
}

TEST(PddlReaderErrors, Actions) {
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n"
                         "  (:action a :effect (p) :effect (p)))"),
            "d.pddl:2:26: duplicate `:effect` in action `a`; the first is at d.pddl:2:14");
  EXPECT_EQ(domain_error("(define (domain d) (:action a :duration (= ?duration 1)))"),
            "d.pddl:1:31: `:duration` belongs to durative actions, which are not supported");
  EXPECT_EQ(domain_error("(define (domain d) (:action a (p)))"),
            "d.pddl:1:31: expected a keyword such as `:parameters`, `:precondition` or "
            "`:effect`, or `)` to end action `a`, found `(`");
  EXPECT_EQ(domain_error("(define (domain d) (:action a :parameters ?x))"),
            "d.pddl:1:43: expected `(` to start the parameter list of `a`, found `?x`");
  EXPECT_EQ(domain_error("(define (domain d) (:action a :precondition))"),
            "d.pddl:1:44: expected `(` to start a formula, found `)`");
  EXPECT_EQ(domain_error("(define (domain d) (:action a :precondition"),
            "d.pddl:1:20: unbalanced parentheses: this `(` is never closed");
}

TEST(PddlReaderErrors, Formulas) {
  auto formula_error = [](const std::string& text) {
    return error_of([&] { parse_formula_text(text, SourceLocation{"f", 1, 1}); });
  };
  EXPECT_EQ(formula_error(""), "f:1:1: unexpected end of input; expected `(` to start a formula");
  EXPECT_EQ(formula_error("(not (p) (q))"),
            "f:1:10: `not` takes exactly one formula; found `(` instead of `)`");
  EXPECT_EQ(formula_error("(imply (p))"), "f:1:11: expected `(` to start a formula, found `)`");
  EXPECT_EQ(formula_error("(= ?a)"), "f:1:2: `=` takes exactly two terms, but 1 is given");
  EXPECT_EQ(formula_error("(p (f ?x))"),
            "f:1:4: expected a term (a `?variable` or an object name), found `(`; function "
            "terms are not supported");
  EXPECT_EQ(formula_error("((p))"),
            "f:1:2: expected a predicate name or a connective such as `and` after `(`, found "
            "`(`");
  EXPECT_EQ(formula_error("(?x)"), "f:1:2: expected a predicate name, found the variable `?x`");
  EXPECT_EQ(formula_error("(at-most x (?v) (p ?v))"),
            "f:1:10: the bound of `at-most` must be a non-negative integer, found `x`");
  EXPECT_EQ(formula_error("(at-least -1 (?v) (p ?v))"),
            "f:1:11: the bound of `at-least` must be a non-negative integer, found `-1`");
  EXPECT_EQ(formula_error("(at-most 99999999999 (?v) (p ?v))"),
            "f:1:10: the bound of `at-most` is too large");
  EXPECT_EQ(formula_error("(forall ?x (p ?x))"),
            "f:1:9: expected `(` to start the variable list of `forall`, found `?x`");
  EXPECT_EQ(formula_error("(exists (?x) (p ?x) (q))"),
            "f:1:21: `exists` takes a variable list and exactly one formula; found `(` instead "
            "of `)`");
  EXPECT_EQ(formula_error("(< (f) 3)"), "f:1:2: numeric comparisons (`<`) are not supported");
  EXPECT_EQ(formula_error("(when (p) (q))"),
            "f:1:2: `when` is an effect and cannot appear in a formula");
  EXPECT_EQ(formula_error("(p) x"), "f:1:5: unexpected `x` after the formula");
  EXPECT_EQ(formula_error("(and (p)"), "f:1:1: unbalanced parentheses: this `(` is never closed");
}

TEST(PddlReaderErrors, Effects) {
  auto effect_error = [](const std::string& text) {
    return error_of([&] { parse_effect_text(text, SourceLocation{"e", 1, 1}); });
  };
  EXPECT_EQ(effect_error("(or (p) (q))"),
            "e:1:2: `or` cannot appear in an effect; effects are atoms, `not`, `and`, `when` and "
            "`forall`");
  EXPECT_EQ(effect_error("(increase (total-cost) 1)"),
            "e:1:2: numeric effects (`increase`) are not supported");
  EXPECT_EQ(effect_error("(not (= ?a ?b))"), "e:1:7: equality cannot be an effect");
  EXPECT_EQ(effect_error("(not (and (p)))"),
            "e:1:7: `not` in an effect takes one atom, found `and`");
  EXPECT_EQ(effect_error("(not (p) (q))"),
            "e:1:10: `not` in an effect takes exactly one atom; found `(` instead of `)`");
  EXPECT_EQ(effect_error("(when (p))"), "e:1:10: expected `(` to start an effect, found `)`");
  EXPECT_EQ(effect_error("(when (p) (q) (r))"),
            "e:1:15: `when` takes exactly one condition and one effect; found `(` instead of `)`");
  EXPECT_EQ(effect_error("(forall (?x) (p ?x) (q))"),
            "e:1:21: `forall` takes a variable list and exactly one effect; found `(` instead of "
            "`)`");
  EXPECT_EQ(effect_error("p"), "e:1:1: expected `(` to start an effect, found `p`");
}

TEST(PddlReaderErrors, Problems) {
  const Domain d = load_domain_pddl(kFixtures + "blocks.pddl");
  auto task_error = [&](const std::string& text) {
    return error_of([&] { parse_task_pddl(text, "p.pddl", d); });
  };
  EXPECT_EQ(task_error("(define (domain blocks))"),
            "p.pddl:1:10: this is a PDDL domain, but a problem is expected here");
  EXPECT_EQ(task_error("(define (problem p) (:init (holding ?x)) (:goal (and)))"),
            "p.pddl:1:37: variables are not allowed in `:init`, found `?x`");
  EXPECT_EQ(task_error("(define (problem p) (:init (= (cost) 1)) (:goal (and)))"),
            "p.pddl:1:29: numeric fluents (`=` in `:init`) are not supported");
  EXPECT_EQ(task_error("(define (problem p) (:init (oneof)) (:goal (and)))"),
            "p.pddl:1:29: empty `oneof` group");
  EXPECT_EQ(task_error("(define (problem p) (:init (hand-empty (x))) (:goal (and)))"),
            "p.pddl:1:40: expected an object name or `)`, found `(`");
  EXPECT_EQ(task_error("(define (problem p) (:objects a - block))"),
            "p.pddl:1:1: the problem has no `:goal`");
  EXPECT_EQ(task_error("(define (problem p) (:goal (and)) (:goal (and)))"),
            "p.pddl:1:36: duplicate `:goal` section; the first is at p.pddl:1:22");
  EXPECT_EQ(task_error("(define (problem p) (:goals (and)))"),
            "p.pddl:1:22: unknown problem section `:goals`; did you mean `:goal`?");
  EXPECT_EQ(task_error("(define (problem p) (:goal (and)) (:metric minimize (total-cost)))"),
            "p.pddl:1:36: `:metric` is not supported (btcheck has no numbers or costs)");
  EXPECT_EQ(task_error("(define (problem p) (:goal (on a b) (on b a)))"),
            "p.pddl:1:37: `:goal` takes exactly one formula; found `(` instead of `)`");
  // Validation runs on the parsed problem.
  EXPECT_EQ(task_error("(define (problem p) (:objects a - block) (:init (on a tabel1))\n"
                       " (:goal (and)))"),
            "p.pddl:1:49: unknown object `tabel1` in (on a tabel1); did you mean `table1`?");
}

TEST(PddlReaderErrors, ControlCharacters) {
  EXPECT_EQ(domain_error(std::string("(define (domain d)\n  (:predicates (p") +
                         std::string(1, '\0') + "))))"),
            "d.pddl:2:18: NUL byte in the input");
  EXPECT_EQ(domain_error("(define (domain d\x01))"),
            "d.pddl:1:18: unexpected control character U+0001");
  // Inside comments, only NUL is refused.
  EXPECT_EQ(parse_domain_pddl("; \x01 odd\n(define (domain d))", "d.pddl").name, "d");
}

// ---- Hostile input ------------------------------------------------------------------------

TEST(PddlReaderErrors, NestingDepthIsBounded) {
  // 500 levels are fine (the formula's `(` is level 1) ...
  std::string ok;
  for (int i = 0; i < 499; ++i)
    ok += "(not ";
  ok += "(p)" + std::string(499, ')');
  EXPECT_EQ(parse_formula_text(ok, SourceLocation{"f", 1, 1}).kind, Formula::Kind::negation);
  // ... the 501st is refused where it opens ...
  const std::string deeper = "(not " + ok + ")";
  EXPECT_EQ(error_of([&] {
              parse_formula_text(deeper, SourceLocation{"f", 1, 1});
            }),
            "f:1:2501: nesting deeper than 500 levels; btcheck refuses such input");
  // ... and 200,000 levels do not overflow the stack.
  std::string huge = "(define (domain d) (:action a :precondition ";
  for (int i = 0; i < 200000; ++i)
    huge += "(and ";
  EXPECT_EQ(domain_error(huge),
            "d.pddl:1:2535: nesting deeper than 500 levels; btcheck "
            "refuses such input");
  EXPECT_EQ(domain_error(std::string(100000, '(')), "d.pddl:1:2: expected `define`, found `(`");
}

TEST(PddlReaderErrors, InputSizeIsCapped) {
  std::string big = "(define (domain d))";
  big.resize((std::size_t{64} << 20) + 1, ' ');
  EXPECT_EQ(domain_error(big),
            "d.pddl: input is larger than 64 MiB; btcheck does not read PDDL "
            "that big");
}

TEST(PddlReaderErrors, EveryTruncationIsAnInputError) {
  // Every prefix of a valid domain and problem either parses or throws InputError with a
  // known location; nothing crashes, hangs or throws anything else.
  std::ifstream dom_in(kFixtures + "blocks.pddl"), task_in(kFixtures + "blocks-problem.pddl");
  const std::string dom((std::istreambuf_iterator<char>(dom_in)), {});
  const std::string task((std::istreambuf_iterator<char>(task_in)), {});
  const Domain d = parse_domain_pddl(dom, "d.pddl");
  for (std::size_t n = 0; n < dom.size(); ++n) {
    try {
      parse_domain_pddl(dom.substr(0, n), "d.pddl");
    } catch (const InputError& e) {
      EXPECT_TRUE(e.where().known()) << n << ": " << e.what();
    }
  }
  for (std::size_t n = 0; n < task.size(); ++n) {
    try {
      parse_task_pddl(task.substr(0, n), "p.pddl", d);
    } catch (const InputError& e) {
      EXPECT_TRUE(e.where().known()) << n << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace btcheck::domain
