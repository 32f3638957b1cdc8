// docs/simulation.md, "Replanning".
#include "replan.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "btcheck/plan/generate.hpp"
#include "btcheck/plan/planner.hpp"

namespace btcheck::check {
namespace {

bool has_node(const tree::Node& node, const std::string& type) {
  if (node.type == type) return true;
  for (const auto& c : node.children)
    if (has_node(c, type)) return true;
  return false;
}

// The trees a replanned plan replaces: they depend on the plan (the generator writes them into
// execute_action_plan.xml); the Task Level behaviour and the goal's check do not.
const char* const kPlanTrees[] = {plan::kExecuteActionPlanId, plan::kInitialStateId};

std::string variant_id(const std::string& id, std::size_t k) {
  return fmt::format("{}~{}", id, k);
}

void rename_subtrees(tree::Node& node, const std::set<std::string>& ids, std::size_t k) {
  if (!node.subtree_id.empty() && ids.count(node.subtree_id))
    node.subtree_id = variant_id(node.subtree_id, k);
  for (auto& c : node.children)
    rename_subtrees(c, ids, k);
}

// The tamp files of a plan as trees, every ID renamed `ID~k` (the Action Level behaviours too:
// their post-conditions depend on the plan). The Task Level file is the tree's own.
std::vector<tree::BehaviorTree> variant_trees(const plan::GeneratedTrees& generated,
                                              std::size_t k) {
  std::vector<tree::BehaviorTree> trees;
  for (const auto& file : generated.files) {
    if (file.name == plan::kTaskLevelFile) continue;
    // The files are joined by <include>s; here they are read one by one.
    std::string text = file.text;
    for (std::size_t at; (at = text.find("<include ")) != std::string::npos;)
      text.erase(at, text.find("/>", at) + 2 - at);
    tree::TreeDocument doc =
        tree::parse_tree_string(text, fmt::format("<replanned plan {}>/{}", k, file.name));
    for (auto& t : doc.trees)
      trees.push_back(std::move(t));
  }
  std::set<std::string> ids;
  for (const auto& t : trees)
    ids.insert(t.id);
  for (auto& t : trees) {
    t.id = variant_id(t.id, k);
    rename_subtrees(t.root, ids, k);
  }
  return trees;
}

tree::Node subtree_node(const std::string& id, const SourceLocation& where) {
  tree::Node n;
  n.tag = "SubTree";
  n.type = "SubTree";
  n.category = tree::CategoryTag::subtree;
  n.subtree_id = id;
  n.where = where;
  return n;
}

// The document with each plan-dependent tree `T` replaced by `@plan_variants` over `T~0` (the
// tree's own) and the variants' `T~k`.
tree::TreeDocument with_variants(const tree::TreeDocument& document,
                                 const std::vector<std::vector<tree::BehaviorTree>>& variants) {
  tree::TreeDocument doc = document;
  std::vector<tree::BehaviorTree> switches;
  for (auto& t : doc.trees) {
    const bool replaced =
        std::find(std::begin(kPlanTrees), std::end(kPlanTrees), t.id) != std::end(kPlanTrees);
    if (!replaced) continue;
    tree::BehaviorTree s;
    s.id = t.id;
    s.where = t.where;
    s.root.tag = s.root.type = "@plan_variants";
    s.root.name = t.id;
    s.root.where = t.where;
    for (std::size_t k = 0; k <= variants.size(); ++k)
      s.root.children.push_back(subtree_node(variant_id(t.id, k), t.where));
    t.id = variant_id(t.id, 0);
    switches.push_back(std::move(s));
  }
  for (auto& s : switches)
    doc.trees.push_back(std::move(s));
  for (const auto& trees : variants)
    doc.trees.insert(doc.trees.end(), trees.begin(), trees.end());
  return doc;
}

// The state `ReplanTasks` plans from: the perceived one (`key`), with every atom of a geometric
// predicate true. Replanning plans the motions anew (Sec. IV-A: at task and motion level), so the
// plan assumes they fit, as the first plan did (plan::nominal_initial_state); whether they still
// do when an action runs is its Action Level behaviour's check, and its recovery's to restore.
std::vector<domain::GroundAtom> planning_state(const sim::GroundProblem& problem,
                                               const std::vector<uint64_t>& key) {
  std::vector<domain::GroundAtom> atoms;
  const auto& predicates = problem.domain().predicates;
  for (sim::AtomId a = 0; a < problem.atom_count(); ++a) {
    const bool geometric =
        predicates[static_cast<std::size_t>(problem.atom_predicate(a))].geometric;
    if (geometric || ((key[static_cast<std::size_t>(a >> 6)] >> (a & 63)) & 1u))
      atoms.push_back(domain::parse_ground_atom(problem.atom_text(a), {}));
  }
  return atoms;
}

}  // namespace

bool is_tamp_style(const tree::TreeDocument& document) {
  return document.find_tree(plan::kTaskLevelId) != nullptr;
}

bool can_replan(const tree::TreeDocument& document) {
  if (document.find_tree(plan::kExecuteActionPlanId) == nullptr) return false;
  for (const auto& t : document.trees)
    if (has_node(t.root, plan::kReplanTasks)) return true;
  return false;
}

sim::TreeSimulation simulate_replanning(ReplanState& state, const domain::DomainAndTask& task,
                                        const tree::TreeDocument& document,
                                        sim::GroundProblem& problem,
                                        sim::CompileOptions compile_options,
                                        const sim::SimulationOptions& options,
                                        const ReplanOptions& replan) {
  sim::ReplanTable* table = state.table.get();
  compile_options.replan = state.table;
  auto& variants = state.variants;
  auto& variant_of_text = state.variant_of_text;
  for (;;) {
    table->variants = static_cast<int32_t>(variants.size() + 1);
    sim::TreeSimulation simulation =
        variants.empty() ? sim::simulate_tree(document, problem, compile_options, options)
                         : sim::simulate_tree(with_variants(document, variants), problem,
                                              compile_options, options);
    std::set<std::vector<uint64_t>> requested;
    requested.swap(table->requested);
    if (requested.empty()) return simulation;
    if (table->plans.size() + requested.size() > replan.max_plans)
      throw InputError(
          {task.task.source_file, 0, 0},
          fmt::format("`ReplanTasks` would plan from more than {} states", replan.max_plans));
    for (const auto& key : requested) {
      const std::vector<domain::GroundAtom> state = planning_state(problem, key);
      plan::PlanOptions plan_options;
      plan_options.max_seconds = 0;
      plan_options.max_states = replan.max_search_states;
      plan_options.initial_state = state;
      sim::ReplanTable::Entry entry;
      plan::PlanResult found;
      try {
        found = plan::find_plan(task.domain, task.task, plan_options);
      } catch (const InputError& e) {
        // Over the planner's grounding bounds: no plan, and why.
        found.status = plan::PlanStatus::state_limit;
        found.reason = e.message();
      }
      if (found.status != plan::PlanStatus::solved) {
        entry.reason = found.reason;
      } else {
        try {
          const plan::GeneratedTrees generated = plan::generate_trees(
              task.domain, task.task, state, found.steps, plan::TreeStyle::tamp);
          // States that give the same trees share them (memoised by their text).
          std::string text;
          for (const auto& file : generated.files)
            text += file.name + '\n' + file.text;
          const auto [known, added] =
              variant_of_text.emplace(std::move(text), static_cast<int32_t>(variants.size() + 1));
          if (added) variants.push_back(variant_trees(generated, variants.size() + 1));
          entry.variant = known->second;
        } catch (const InputError& e) {
          entry.reason = fmt::format("the plan has no tree: {}", e.message());
        }
      }
      table->plans.emplace(key, std::move(entry));
    }
  }
}

}  // namespace btcheck::check
