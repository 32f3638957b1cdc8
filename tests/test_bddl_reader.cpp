// The BDDL reader: exact tasks for the grammar pieces (objects and their synset types, rooms,
// `not` in init, ground objects written `?name`, forn, forpairs, fornpairs), the exact message
// and file:line:col of every error path, JSON overlays, and every BEHAVIOR-1K activity of
// ../shared read in place.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/domain/pddl.hpp"
#include "input_error_text.hpp"
#include "shared_fixtures.hpp"

namespace btcheck::domain {
namespace {

namespace fs = std::filesystem;
using btcheck::testing::input_error_text;

const fs::path kActivities = fs::path(BTCHECK_SOURCE_DIR) / ".." / "shared" / "fixtures" /
                             "external" / "bddl" / "bddl" / "activity_definitions";

// The BEHAVIOR-1K predicates with a few synset categories, as the household domain will
// declare them: `scrub_brush.n.01` is a `cleaning_tool`.
Domain base_domain() {
  return parse_domain_pddl(R"((define (domain omnigibson)
  (:requirements :strips :adl)
  (:types cleaning_tool - object scrub_brush.n.01 - cleaning_tool)
  (:predicates (ontop ?a ?b) (inside ?a ?b) (inroom ?a ?b) (open ?a) (cooked ?a)))
)",
                           "base.pddl");
}

BddlTask read(const std::string& text, const BddlOptions& options = {}) {
  return parse_bddl_task(text, "a.bddl", base_domain(), options);
}

std::string error_of(const std::string& text, const BddlOptions& options = {}) {
  return input_error_text([&] { read(text, options); });
}

// A problem around `goal` with three apples, two baskets and a brush.
std::string problem(const std::string& goal, const std::string& init = "") {
  return "(define (problem p-0)\n"
         "  (:domain omnigibson)\n"
         "  (:objects apple.n.01_1 apple.n.01_2 apple.n.01_3 - apple.n.01\n"
         "            basket.n.01_1 basket.n.01_2 - basket.n.01\n"
         "            scrub_brush.n.01_1 - scrub_brush.n.01)\n"
         "  (:init (ontop apple.n.01_1 basket.n.01_1) (inroom basket.n.01_1 kitchen)" +
         init +
         ")\n"
         "  (:goal " +
         goal + "))\n";
}

// PDDL text of a formula, for comparing shapes exactly.
std::string text(const Formula& f);

std::string vars(const std::vector<Parameter>& vs) {
  std::string out;
  for (const auto& v : vs)
    out += (out.empty() ? "?" : " ?") + v.name + " - " + v.type;
  return "(" + out + ")";
}

std::string text(const Formula& f) {
  auto terms = [&] {
    std::string out;
    for (const auto& t : f.args)
      out += " " + std::string(t.kind == Term::Kind::variable ? "?" : "") + t.name;
    return out;
  };
  auto kids = [&] {
    std::string out;
    for (const auto& c : f.children)
      out += " " + text(c);
    return out;
  };
  switch (f.kind) {
    case Formula::Kind::truth:
      return "()";
    case Formula::Kind::falsity:
      return "(or)";
    case Formula::Kind::atom:
      return "(" + f.predicate + terms() + ")";
    case Formula::Kind::equal:
      return "(=" + terms() + ")";
    case Formula::Kind::negation:
      return "(not" + kids() + ")";
    case Formula::Kind::conjunction:
      return "(and" + kids() + ")";
    case Formula::Kind::disjunction:
      return "(or" + kids() + ")";
    case Formula::Kind::implication:
      return "(imply" + kids() + ")";
    case Formula::Kind::forall:
      return "(forall " + vars(f.variables) + kids() + ")";
    case Formula::Kind::exists:
      return "(exists " + vars(f.variables) + kids() + ")";
    case Formula::Kind::at_most:
      return "(at-most " + std::to_string(f.bound) + " " + vars(f.variables) + kids() + ")";
    case Formula::Kind::at_least:
      return "(at-least " + std::to_string(f.bound) + " " + vars(f.variables) + kids() + ")";
  }
  return "?";
}

TEST(BddlReader, ObjectsTypesRoomsAndInit) {
  const BddlTask t = read(problem("(open ?basket.n.01_1)", " (not (open basket.n.01_2))"));
  EXPECT_EQ(t.bddl_domain, "omnigibson");
  EXPECT_EQ(to_string(t.bddl_domain_where), "a.bddl:2:12");
  EXPECT_EQ(t.task.name, "p-0");
  std::vector<std::string> objects;
  for (const auto& o : t.task.objects)
    objects.push_back(o.name + ":" + o.type);
  EXPECT_EQ(objects,
            (std::vector<std::string>{"apple.n.01_1:apple.n.01", "apple.n.01_2:apple.n.01",
                                      "apple.n.01_3:apple.n.01", "basket.n.01_1:basket.n.01",
                                      "basket.n.01_2:basket.n.01",
                                      "scrub_brush.n.01_1:scrub_brush.n.01", "kitchen:room"}));
  EXPECT_EQ(to_string(t.task.objects.back().where), "a.bddl:6:67");
  // New synsets are root types; the base's `scrub_brush.n.01` keeps its parent; `room` is added.
  std::vector<std::string> types;
  for (const auto& ty : t.domain.types)
    types.push_back(ty.name + "<" + ty.parent);
  EXPECT_EQ(types, (std::vector<std::string>{"cleaning_tool<", "scrub_brush.n.01<cleaning_tool",
                                             "apple.n.01<", "basket.n.01<", "room<"}));
  ASSERT_EQ(t.task.init.size(), 2u);
  EXPECT_EQ(to_string(t.task.init[0]), "(ontop apple.n.01_1 basket.n.01_1)");
  EXPECT_EQ(to_string(t.task.init[1]), "(inroom basket.n.01_1 kitchen)");
  EXPECT_EQ(text(t.task.goal), "(open basket.n.01_1)");  // `?basket.n.01_1` is the object
  EXPECT_EQ(t.task.goal.args[0].kind, Term::Kind::constant);
}

TEST(BddlReader, QuantifiersKeepBddlVariableNames) {
  const BddlTask t =
      read(problem("(and (forall (?apple.n.01 - apple.n.01) (not (cooked ?apple.n.01)))"
                   " (exists (?basket.n.01 - basket.n.01) (imply (open ?basket.n.01) (or (cooked "
                   "?apple.n.01_1)))))"));
  EXPECT_EQ(text(t.task.goal),
            "(and (forall (?apple.n.01 - apple.n.01) (not (cooked ?apple.n.01)))"
            " (exists (?basket.n.01 - basket.n.01) (imply (open ?basket.n.01) (or (cooked "
            "apple.n.01_1)))))");
}

TEST(BddlReader, FornIsExactlyN) {
  const BddlTask t =
      read(problem("(forn (2) (?apple.n.01 - apple.n.01) (ontop ?apple.n.01 ?basket.n.01_1))"));
  EXPECT_EQ(text(t.task.goal),
            "(and (at-least 2 (?apple.n.01 - apple.n.01) (ontop ?apple.n.01 basket.n.01_1))"
            " (at-most 2 (?apple.n.01 - apple.n.01) (ontop ?apple.n.01 basket.n.01_1)))");
}

TEST(BddlReader, ForpairsCountsRowsAndColumnsAsBddlDoes) {
  // Two baskets, three apples: L = min(2, 3) = 2.
  const BddlTask t =
      read(problem("(forpairs (?basket.n.01 - basket.n.01) (?apple.n.01 - apple.n.01)"
                   " (inside ?apple.n.01 ?basket.n.01))"));
  EXPECT_EQ(text(t.task.goal),
            "(and (at-least 2 (?basket.n.01 - basket.n.01) (exists (?apple.n.01 - apple.n.01)"
            " (inside ?apple.n.01 ?basket.n.01)))"
            " (at-least 2 (?apple.n.01 - apple.n.01) (exists (?basket.n.01 - basket.n.01)"
            " (inside ?apple.n.01 ?basket.n.01))))");
  EXPECT_EQ(to_string(t.task.goal.where), "a.bddl:7:10");
}

TEST(BddlReader, ForpairsOverOneTypeLeavesTheRowsOwnObjectOut) {
  // Three apples paired with apples: a row has two columns, so L = min(3, 2) = 2.
  const BddlTask t = read(problem("(forpairs (?a - apple.n.01) (?b - apple.n.01) (ontop ?a ?b))"));
  EXPECT_EQ(text(t.task.goal),
            "(and (at-least 2 (?a - apple.n.01) (exists (?b - apple.n.01)"
            " (and (not (= ?a ?b)) (ontop ?a ?b))))"
            " (at-least 2 (?b - apple.n.01) (exists (?a - apple.n.01)"
            " (and (not (= ?a ?b)) (ontop ?a ?b)))))");
}

TEST(BddlReader, FornpairsUsesItsCount) {
  const BddlTask t =
      read(problem("(fornpairs (1) (?basket.n.01 - basket.n.01) (?apple.n.01 - apple.n.01)"
                   " (inside ?apple.n.01 ?basket.n.01))"));
  EXPECT_EQ(t.task.goal.children.size(), 2u);
  EXPECT_EQ(t.task.goal.children[0].kind, Formula::Kind::at_least);
  EXPECT_EQ(t.task.goal.children[0].bound, 1);
  EXPECT_EQ(t.task.goal.children[1].bound, 1);
}

// Truth of `f` in `state` over the task's objects: a direct reading of domain.hpp's
// semantics, to evaluate the forpairs encoding on small states.
bool holds(const Formula& f, const BddlTask& t, const std::set<GroundAtom>& state,
           std::map<std::string, std::string>& binding) {
  auto value = [&](const Term& term) {
    return term.kind == Term::Kind::variable ? binding.at(term.name) : term.name;
  };
  auto count = [&](const Formula& body, std::size_t i, auto&& self) -> int {
    if (i == body.variables.size()) return holds(body.children[0], t, state, binding) ? 1 : 0;
    int n = 0;
    for (const auto& o : t.task.objects) {
      if (!t.domain.is_subtype(o.type, body.variables[i].type)) continue;
      binding[body.variables[i].name] = o.name;
      n += self(body, i + 1, self);
    }
    binding.erase(body.variables[i].name);
    return n;
  };
  switch (f.kind) {
    case Formula::Kind::atom: {
      GroundAtom a{f.predicate, {}, {}};
      for (const auto& term : f.args)
        a.args.push_back(value(term));
      return state.count(a) != 0;
    }
    case Formula::Kind::equal:
      return value(f.args[0]) == value(f.args[1]);
    case Formula::Kind::negation:
      return !holds(f.children[0], t, state, binding);
    case Formula::Kind::conjunction:
      return std::all_of(f.children.begin(), f.children.end(),
                         [&](const Formula& c) { return holds(c, t, state, binding); });
    case Formula::Kind::exists:
      return count(f, 0, count) > 0;
    case Formula::Kind::at_least:
      return count(f, 0, count) >= f.bound;
    default:
      ADD_FAILURE() << "not used by the encoding: " << text(f);
      return false;
  }
}

TEST(BddlReader, ForpairsEvaluatesLikeBddlsMatrix) {
  const BddlTask t =
      read(problem("(forpairs (?basket.n.01 - basket.n.01) (?apple.n.01 - apple.n.01)"
                   " (inside ?apple.n.01 ?basket.n.01))"));
  auto goal = [&](const std::vector<std::pair<std::string, std::string>>& inside) {
    std::set<GroundAtom> state;
    for (const auto& [apple, basket] : inside)
      state.insert({"inside", {apple, basket}, {}});
    std::map<std::string, std::string> binding;
    return holds(t.task.goal, t, state, binding);
  };
  // Each basket has an apple, and two distinct apples are in baskets.
  EXPECT_TRUE(goal({{"apple.n.01_1", "basket.n.01_1"}, {"apple.n.01_2", "basket.n.01_2"}}));
  EXPECT_TRUE(goal({{"apple.n.01_1", "basket.n.01_1"},
                    {"apple.n.01_2", "basket.n.01_2"},
                    {"apple.n.01_3", "basket.n.01_2"}}));
  // One apple in both baskets: both rows have a true entry, but only one column.
  EXPECT_FALSE(goal({{"apple.n.01_1", "basket.n.01_1"}, {"apple.n.01_1", "basket.n.01_2"}}));
  // Two apples in one basket: two columns, one row.
  EXPECT_FALSE(goal({{"apple.n.01_1", "basket.n.01_1"}, {"apple.n.01_2", "basket.n.01_1"}}));
  EXPECT_FALSE(goal({}));
}

TEST(BddlReader, Errors) {
  EXPECT_EQ(error_of(problem("(ontopp ?apple.n.01_1 ?basket.n.01_1)")),
            "a.bddl:7:10: unknown predicate `ontopp`; did you mean `ontop`?");
  EXPECT_EQ(error_of(problem("(ontop ?apple.n.01_1)")),
            "a.bddl:7:10: `ontop` takes 2 arguments, but 1 is given");
  EXPECT_EQ(error_of(problem("(open ?basket.n.01_9)")),
            "a.bddl:7:16: `?basket.n.01_9` is neither a variable bound here nor an object of the "
            "activity; did you mean `?basket.n.01_1` or `?basket.n.01_2`?");
  EXPECT_EQ(error_of(problem("(open basket.n.01_1)", " (open appel.n.01_1)")),
            "a.bddl:6:76: unknown object `appel.n.01_1` in (open appel.n.01_1); did you mean "
            "`apple.n.01_1`, `apple.n.01_2` or `apple.n.01_3`?");
  EXPECT_EQ(error_of(problem("(open ?basket.n.01_1)", " (not (ontop apple.n.01_1 basket.n.01_1))")),
            "a.bddl:6:76: `(not (ontop apple.n.01_1 basket.n.01_1))` contradicts (ontop "
            "apple.n.01_1 basket.n.01_1) at a.bddl:6:10");
  EXPECT_EQ(error_of(problem("(forall (?x - appel.n.01) (open ?x))")),
            "a.bddl:7:19: unknown type `appel.n.01`; did you mean `apple.n.01`?");
  EXPECT_EQ(error_of(problem("(forall (?x ?y - apple.n.01) (open ?x))")),
            "a.bddl:7:18: `forall` binds exactly one typed variable, written `(?x - type)`");
  EXPECT_EQ(error_of(problem("(forn (two) (?x - apple.n.01) (open ?x))")),
            "a.bddl:7:17: the count of `forn` must be a non-negative integer, found `two`");
  EXPECT_EQ(error_of(problem("(forpairs (?x - apple.n.01) (?x - apple.n.01) (open ?x))")),
            "a.bddl:7:39: `forpairs` binds `?x` twice; its two variables need different names");
  EXPECT_EQ(error_of(problem("(open ?basket.n.01_1)") + ")"),
            "a.bddl:8:1: unbalanced parentheses: this `)` has no matching `(`");
  EXPECT_EQ(error_of("(define (problem p) (:goal (open ?a))"),
            "a.bddl:1:1: unbalanced parentheses: this `(` is never closed");
  EXPECT_EQ(error_of("(define (problem p) (:objects a - t))"),
            "a.bddl:1:1: the BDDL problem has no `:goal`");
  EXPECT_EQ(error_of("(define (problem p) (:goals (open a)))"),
            "a.bddl:1:22: unknown BDDL problem section `:goals`; did you mean `:goal`?");
  EXPECT_EQ(error_of(std::string("(define (problem p)\n (:goal (open\0 a)))", 38)),
            "a.bddl:2:14: NUL byte in the input");
}

TEST(BddlReader, HugeAndDeepInput) {
  std::string deep = "(define (problem p) (:objects a - t) (:init) (:goal ";
  for (int i = 0; i < 100000; ++i)
    deep += "(not ";
  EXPECT_EQ(error_of(deep),
            "a.bddl:1:2543: nesting deeper than 500 levels; btcheck refuses such "
            "input");
  const std::string huge(std::size_t{65} << 20, ' ');
  EXPECT_EQ(error_of(huge),
            "a.bddl: input is larger than 64 MiB; btcheck does not read BDDL that big");
}

TEST(BddlReader, NestedCountingQuantifiersHaveABudget) {
  // Each forn repeats its formula (at-least and at-most), so 40 nested ones would be 2^40.
  std::string goal;
  for (int i = 0; i < 40; ++i)
    goal += "(forn (1) (?v" + std::to_string(i) + " - apple.n.01) ";
  goal += "(open ?v0)" + std::string(40, ')');
  const std::string message = error_of(problem(goal));
  EXPECT_EQ(message, "a.bddl:7:" + std::to_string(300 + 30 * 12) +
                         ": `forn` repeats its formula, and the goal grows past 1000000 repeated "
                         "nodes; btcheck refuses such nesting of counting quantifiers");
}

TEST(BddlReader, MissingPredicatesDeclaredFromUse) {
  BddlOptions options;
  options.declare_missing_predicates = true;
  const BddlTask t = read(problem("(stained ?basket.n.01_1)", " (dusty apple.n.01_2)"), options);
  const Predicate* dusty = t.domain.find_predicate("dusty");
  ASSERT_NE(dusty, nullptr);
  ASSERT_EQ(dusty->params.size(), 1u);
  EXPECT_EQ(dusty->params[0].type, "object");
  EXPECT_EQ(to_string(dusty->where), "a.bddl:6:76");
  ASSERT_NE(t.domain.find_predicate("stained"), nullptr);
  EXPECT_EQ(
      error_of(problem("(dusty ?basket.n.01_1 ?apple.n.01_1)", " (dusty apple.n.01_2)"), options),
      "a.bddl:7:10: `dusty` is used with 2 arguments here, but with 1 argument at "
      "a.bddl:6:76, its first use");
}

// A scratch directory with files, removed when the test ends.
class ScratchDir {
 public:
  ScratchDir() : dir_(fs::temp_directory_path() / ("btcheck-bddl-" + std::to_string(getpid()))) {
    fs::create_directories(dir_);
  }
  ~ScratchDir() { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(dir_ / name, std::ios::binary) << content;
    return (dir_ / name).string();
  }

 private:
  fs::path dir_;
};

TEST(BddlReader, OverlayMovesInitAtomsIntoOneOf) {
  ScratchDir dir;
  const std::string domain = dir.write(
      "d.pddl",
      "(define (domain omnigibson) (:predicates (ontop ?a ?b) (inside ?a ?b) (inroom ?a ?b)))");
  dir.write("problem0.bddl", problem("(inside ?apple.n.01_1 ?basket.n.01_2)"));
  const std::string overlay = dir.write("task.json", R"J({
  "task": "apple somewhere",
  "bddl": "problem0.bddl",
  "one_of": [["(ontop apple.n.01_1 basket.n.01_1)", "(inside apple.n.01_1 basket.n.01_1)"]],
  "blackboard": {
    "target" : "basket.n.01_2"}
})J");
  const DomainAndTask loaded = load_domain_and_task(domain, overlay);
  EXPECT_EQ(loaded.task.name, "apple somewhere");
  ASSERT_EQ(loaded.task.init.size(), 1u);
  EXPECT_EQ(to_string(loaded.task.init[0]), "(inroom basket.n.01_1 kitchen)");
  ASSERT_EQ(loaded.task.one_of.size(), 1u);
  EXPECT_EQ(to_string(loaded.task.one_of[0][1]), "(inside apple.n.01_1 basket.n.01_1)");
  EXPECT_EQ(to_string(loaded.task.one_of[0][1].where), overlay + ":4:54");
  EXPECT_EQ(loaded.task.blackboard.at("target"), "basket.n.01_2");
  EXPECT_EQ(text(loaded.task.goal), "(inside apple.n.01_1 basket.n.01_2)");

  const std::string bad = dir.write("bad.json", R"J({"task": "t", "bddl": "problem0.bddl",
 "unknown": ["(ontop apple.n.01_1 basket.n.01_7)"], "gaol": "(open a)"
  })J");
  EXPECT_EQ(input_error_text([&] { load_domain_and_task(domain, bad); }),
            bad + ":2:53: unknown key `gaol` in a BDDL overlay task; did you mean `goal`?");
  const std::string missing = dir.write("missing.json", R"J({"task": "t", "bddl": "nope.bddl"})J");
  EXPECT_EQ(input_error_text([&] { load_domain_and_task(domain, missing); }),
            missing + ":1:23: cannot open `" + dir.write("x", "").substr(0, 0) +
                (fs::path(missing).parent_path() / "nope.bddl").string() +
                "`: No such file or directory");
  const std::string unknown_object =
      dir.write("obj.json", R"J({"task": "t", "bddl": "problem0.bddl",
 "unknown": ["(ontop apple.n.01_1 basket.n.01_7)"]
  })J");
  EXPECT_EQ(input_error_text([&] { load_domain_and_task(domain, unknown_object); }),
            unknown_object +
                ":2:15: unknown object `basket.n.01_7` in (ontop apple.n.01_1 basket.n.01_7); "
                "did you mean `basket.n.01_1` or `basket.n.01_2`?");
  EXPECT_EQ(input_error_text([&] { load_task(dir.write("p.bddl", "x"), loaded.domain); }),
            dir.write("p.bddl", "x") + ": `" + dir.write("p.bddl", "x") +
                "` is a BDDL activity, which extends its domain with its object types; load it "
                "together with its domain (load_domain_and_task), as `--task` does");
}

// Every BEHAVIOR-1K activity: it loads, or fails at file:line:col naming what is wrong. The
// counts are pinned (docs/bddl-import.md has the report).
class BddlExternal : public ::testing::Test {
 protected:
  void SetUp() override { BTCHECK_REQUIRE_SHARED(); }

  static std::vector<fs::path> activities() {
    std::vector<fs::path> out;
    for (const auto& entry : fs::recursive_directory_iterator(kActivities)) {
      if (entry.path().filename().string().rfind("problem", 0) == 0 &&
          entry.path().extension() == ".bddl")
        out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // Loads every activity against `base`; returns each failure as
  // "activity/problemN.bddl:line:col: message", the activities' directory left out (also inside
  // messages).
  static std::vector<std::string> failures(const Domain& base, int& loaded, int& total) {
    std::vector<std::string> out;
    loaded = 0;
    total = 0;
    const std::string prefix = kActivities.string() + "/";
    for (const auto& path : activities()) {
      ++total;
      try {
        load_bddl_task(path.string(), base);
        ++loaded;
      } catch (const InputError& e) {
        std::string text = e.what();
        EXPECT_EQ(text.rfind(path.string() + ":", 0), 0u) << text;
        EXPECT_GT(e.where().line, 0) << text;
        EXPECT_GT(e.where().column, 0) << text;
        for (std::size_t at = text.find(prefix); at != std::string::npos; at = text.find(prefix))
          text.erase(at, prefix.size());
        out.push_back(text);
      }
    }
    return out;
  }
};

// The household benchmark ships the BEHAVIOR-1K files its tasks name (domains/household/bddl,
// with BEHAVIOR-1K's MIT licence): every task names one of them, never ../shared ...
TEST(BddlVendored, EveryHouseholdTaskNamesAVendoredActivity) {
  const fs::path household = fs::path(BTCHECK_SOURCE_DIR) / "domains" / "household";
  int tasks = 0;
  for (const auto& entry : fs::directory_iterator(household / "activities")) {
    std::ifstream in(entry.path() / "task.json");
    const auto task = nlohmann::json::parse(in);
    const fs::path bddl = fs::weakly_canonical(entry.path() / task.at("bddl").get<std::string>());
    EXPECT_EQ(bddl,
              fs::weakly_canonical(household / "bddl" / entry.path().filename() / "problem0.bddl"));
    EXPECT_TRUE(fs::is_regular_file(bddl)) << bddl;
    ++tasks;
  }
  EXPECT_EQ(tasks, 24);
  EXPECT_TRUE(fs::is_regular_file(household / "bddl" / "LICENSE"));
}

// ... and each is the activity file itself, unchanged.
TEST(BddlVendored, VendoredActivitiesAreTheOriginals) {
  BTCHECK_REQUIRE_SHARED();
  const fs::path vendored = fs::path(BTCHECK_SOURCE_DIR) / "domains" / "household" / "bddl";
  const auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const fs::path original = ::btcheck::testing::shared_external() / "bddl";
  EXPECT_EQ(slurp(vendored / "LICENSE"), slurp(original / "LICENSE"));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(vendored)) {
    if (!entry.is_directory()) continue;
    const fs::path name = entry.path().filename();
    EXPECT_EQ(slurp(entry.path() / "problem0.bddl"),
              slurp(original / "bddl" / "activity_definitions" / name / "problem0.bddl"))
        << name;
    ++files;
  }
  EXPECT_EQ(files, 24);
}

// The activities that fail have mistakes of their own (docs/bddl-import.md).
const std::vector<std::string> kFailingActivities = {
    // (forall (?pea_pod.n.01 - pea_pod.n.01) ... (forall (?pea_pod.n.01 - pea_pod.n.01) ...))
    "clean_snap_peas/problem0.bddl:43:22: variable `?pea_pod.n.01` is already bound",
    // a second formula after the goal's `(and ...)` closed
    "loading_the_car/problem0.bddl:31:9: `:goal` takes exactly one formula; found `(` instead of "
    "`)`",
    "passing_out_drinks/problem0.bddl:6:28: duplicate object `beer_bottle.n.01_1`; first "
    "declared at passing_out_drinks/problem0.bddl:6:9",
    // a stray backslash after `:objects`
    "wash_a_baseball_cap/problem0.bddl:22:6: expected `(` to start a section such as `(:init "
    "...)`, or `)` to end the problem, found `\\`",
};

TEST_F(BddlExternal, EveryActivityLoadsOrFailsAtItsMistakeWithTheOmnigibsonDomainFile) {
  const Domain base = load_domain((kActivities / "domain_omnigibson.bddl").string());
  int loaded = 0, total = 0;
  const std::vector<std::string> failed = failures(base, loaded, total);
  EXPECT_EQ(total, 1016);
  EXPECT_EQ(loaded, 1012);
  EXPECT_EQ(failed, kFailingActivities);
}

TEST_F(BddlExternal, EveryActivityLoadsOrFailsAtItsMistakeWithTheHouseholdDomain) {
  const fs::path household = fs::path(BTCHECK_SOURCE_DIR) / "domains" / "household" / "domain.json";
  const Domain base = load_domain(household.string());
  int loaded = 0, total = 0;
  const std::vector<std::string> failed = failures(base, loaded, total);
  EXPECT_EQ(total, 1016);
  EXPECT_EQ(loaded, 1012);
  EXPECT_EQ(failed, kFailingActivities);
}

}  // namespace
}  // namespace btcheck::domain
