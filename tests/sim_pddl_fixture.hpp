// A small PDDL domain and generated tasks and trees for the engine's own tests (fast paths,
// allocations): objects o0..oN, a condition `ok ?x`, an action `fix ?x` that makes it true.
// Everything goes through the same readers and compiler as the CLI.
#pragma once

#include <memory>
#include <string>

#include <fmt/format.h>

#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/pddl.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::sim_test {

inline const char* const kFixDomain = R"((define (domain fix)
  (:requirements :strips :typing)
  (:types thing)
  (:predicates (ok ?x - thing))
  (:action fix :parameters (?x - thing) :effect (ok ?x)))
)";

// Objects o0..o<objects-1>; `(ok oI)` unknown for I < unknown; the goal is `goal` (PDDL).
inline std::string fix_task(int objects, int unknown, const std::string& goal) {
  std::string objs, init;
  for (int i = 0; i < objects; ++i) {
    objs += fmt::format(" o{}", i);
    if (i < unknown) init += fmt::format(" (unknown (ok o{}))", i);
  }
  return fmt::format("(define (problem p) (:domain fix) (:objects{} - thing) (:init{}) (:goal {}))",
                     objs, init, goal);
}

inline std::string main_tree(const std::string& body) {
  return R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + body +
         "</BehaviorTree></root>";
}

// <Sequence> of `n` guards Fallback(ok oI, fix oI).
inline std::string guards(int n) {
  std::string s = "<Sequence>";
  for (int i = 0; i < n; ++i)
    s += fmt::format(R"(<Fallback><ok x="o{0}"/><fix x="o{0}"/></Fallback>)", i);
  return s + "</Sequence>";
}

// The domain, task, ground problem and compiled tree, kept alive together.
struct FixFixture {
  std::unique_ptr<domain::Domain> domain;
  std::unique_ptr<domain::Task> task;
  std::unique_ptr<sim::GroundProblem> problem;
  sim::CompiledTree tree;

  FixFixture(const std::string& task_text, const std::string& tree_text) {
    domain = std::make_unique<domain::Domain>(domain::parse_domain_pddl(kFixDomain, "fix.pddl"));
    task = std::make_unique<domain::Task>(
        domain::parse_task_pddl(task_text, "fix-task.pddl", *domain));
    problem = std::make_unique<sim::GroundProblem>(*domain, *task);
    tree = sim::compile_tree(tree::parse_tree_string(tree_text, "fix.xml"), *problem,
                             sim::builtin_node_kinds());
  }
};

}  // namespace btcheck::sim_test
