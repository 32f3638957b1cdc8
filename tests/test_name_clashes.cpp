// A domain name that a tree leaf could read two ways is an error, never a silent choice: an
// action named like a node type (compared ignoring case, as PDDL compares names), and (in the
// PDDL reader's tests) an action named like a predicate.
#include <gtest/gtest.h>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/node_kind.hpp"
#include "cli_test_support.hpp"

namespace btcheck {
namespace {

std::string clash_of(const std::string& pddl) {
  const domain::Domain d = domain::parse_domain_pddl(pddl, "d.pddl");
  try {
    sim::check_api_names_against_node_kinds(d, sim::NodeKindRegistry::builtin());
  } catch (const InputError& e) {
    return std::string(e.what()) + " | " + e.help();
  }
  return "(none)";
}

TEST(NameClashes, AnApiNamedLikeANodeTypeIsRefusedAtItsDeclaration) {
  EXPECT_EQ(clash_of("(define (domain d)\n (:action sequence :effect (and)))"),
            "d.pddl:2:11: action `sequence` is named like the node type `Sequence` (names are "
            "compared ignoring case): a leaf <sequence/> would be that node, not the action | "
            "rename the action, e.g. to `sequence_api`");
  // A predicate is a condition in PDDL, so it may not be named like a node type either.
  EXPECT_EQ(clash_of("(define (domain d) (:predicates (Inverter)))"),
            "d.pddl:1:34: predicate `Inverter` is named like the node type `Inverter`: a leaf "
            "<Inverter/> would be that node, not the predicate | rename the predicate, e.g. to "
            "`Inverter_api`");
  EXPECT_EQ(clash_of("(define (domain d) (:predicates (open)) (:action close :effect (open)))"),
            "(none)");
}

TEST(NameClashes, SimulateAndLintRefuseTheDomain) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("btcheck_clash_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "d.pddl") << "(define (domain d) (:predicates (done))\n"
                                   "  (:action fallback :effect (done)))\n";
  std::ofstream(dir / "t.pddl") << "(define (problem p) (:domain d) (:init) (:goal (done)))\n";
  std::ofstream(dir / "t.xml") << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">"
                                  "<fallback/></BehaviorTree></root>\n";
  const std::string message = (dir / "d.pddl").string() +
                              ":2:12: error: action `fallback` is named like the node type "
                              "`Fallback` (names are compared ignoring case): a leaf "
                              "<fallback/> would be that node, not the action\n"
                              "  help: rename the action, e.g. to `fallback_api`\n";
  const auto simulate =
      testing::run_cli({"simulate", (dir / "t.xml").string(), "--domain", (dir / "d.pddl").string(),
                        "--task", (dir / "t.pddl").string()});
  EXPECT_EQ(simulate.exit_code, 2);
  EXPECT_EQ(simulate.err, message);
  const auto lint =
      testing::run_cli({"lint", (dir / "t.xml").string(), "--domain", (dir / "d.pddl").string()});
  EXPECT_EQ(lint.exit_code, 2);
  EXPECT_EQ(lint.err, message);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace btcheck
