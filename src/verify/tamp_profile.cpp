// `btcheck lint --profile tamp`: the structure of the TAMP paper ("Automatic generation of
// behavior trees for the execution of robotic manipulation tasks", Sec. IV, Figs. 3-6), as
// `btcheck generate --style tamp` writes it (docs/generate.md). The `TP` rules, documented in
// docs/rules.md.
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "verify/lint_context.hpp"

namespace btcheck::verify {
namespace rules {

inline constexpr Rule no_task_level{
    .code = "TP001",
    .name = "No Task Level behaviour",
    .summary =
        "The main tree does not run the subtree with the fixed ID `TaskLevelBehavior`, or "
        "no tree has that ID (the paper's Fig. 4).",
    .fix = "Make the main tree `<SubTree ID=\"TaskLevelBehavior\"/>` and define that tree.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule task_level_shape{
    .code = "TP002",
    .name = "Task Level behaviour not in the shape of Fig. 3",
    .summary =
        "`TaskLevelBehavior` must be a Sequence of two Fallbacks: first the pre-condition "
        "(the state is the one the plan was computed from) or `ReplanTasks`, then the "
        "post-condition (the goal holds) or the `ExecuteActionPlan` subtree.",
    .fix =
        "Write Sequence(Fallback(pre-condition, ReplanTasks), Fallback(goal, SubTree "
        "ExecuteActionPlan)), in this order.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule action_plan_not_indexed{
    .code = "TP003",
    .name = "Execute ActionPlan is not a Sequence of indexed actions",
    .summary =
        "`ExecuteActionPlan` must be a Sequence whose children are SubTree nodes named "
        "by action and position, `move_arm_1`, `pick_2`, ... (the paper's Fig. 5).",
    .fix = "Name the k-th child `<action>_k` and make it a SubTree of `<action>_behavior`.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule action_level_shape{
    .code = "TP004",
    .name = "Action Level behaviour not in the shape of Fig. 3",
    .summary =
        "An Action Level behaviour must be a Sequence of the pre-condition (a Fallback "
        "with its recovery, or the check alone) and then a Fallback of the "
        "post-condition and the behaviour (the action, or the Sequence of its primitive "
        "actions); a behaviour before its pre-condition is the wrong order.",
    .fix =
        "Write Sequence(Fallback(pre-condition, recovery), Fallback(post-condition, "
        "action)).",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule not_one_behaviour_per_type{
    .code = "TP005",
    .name = "Not one Action Level behaviour per action type",
    .summary =
        "Every indexed action of a type must run that type's one Action Level behaviour, "
        "`<action>_behavior`: `pick_2` runs `pick_behavior`.",
    .fix = "Point the indexed action at its type's behaviour.",
    .severity = Severity::error,
    .docs = kRulesPage};

}  // namespace rules

const RuleCatalogue& tamp_rule_catalogue() {
  static const RuleCatalogue catalogue({&rules::no_task_level, &rules::task_level_shape,
                                        &rules::action_plan_not_indexed, &rules::action_level_shape,
                                        &rules::not_one_behaviour_per_type});
  return catalogue;
}

const std::vector<RuleInfo>& tamp_rules() {
  return tamp_rule_catalogue().infos();
}

namespace detail {
namespace {

constexpr std::string_view kTaskLevel = "TaskLevelBehavior";
constexpr std::string_view kExecute = "ExecuteActionPlan";
constexpr std::string_view kSuffix = "_behavior";

bool is_subtree_of(const tree::Node& node, std::string_view id) {
  return node.category == tree::CategoryTag::subtree && node.subtree_id == id;
}

bool runs(const tree::Node& node, std::string_view id) {
  if (is_subtree_of(node, id)) return true;
  for (const auto& child : node.children)
    if (runs(child, id)) return true;
  return false;
}

// Whether `node` is, or holds, a leaf of type `type`.
bool holds_leaf(const tree::Node& node, const std::string& type) {
  if (node.children.empty() && node.category != tree::CategoryTag::subtree && node.type == type)
    return true;
  for (const auto& child : node.children)
    if (holds_leaf(child, type)) return true;
  return false;
}

class TampChecks {
 public:
  explicit TampChecks(TreeLintContext& context)
      : context_(context), document_(context.document()) {}

  void run() {
    const tree::BehaviorTree* main = document_.find_tree(document_.main_tree);
    const tree::BehaviorTree* task_level = document_.find_tree(std::string(kTaskLevel));
    const SourceLocation at_main = main != nullptr ? main->where : document_.where;
    if (main == nullptr || !runs(main->root, kTaskLevel)) {
      context_.add(rules::no_task_level, at_main,
                   fmt::format("the main tree{} does not run `{}`",
                               main != nullptr ? " `" + main->id + "`" : "", kTaskLevel));
    }
    if (task_level == nullptr) {
      context_.add(rules::no_task_level, at_main,
                   fmt::format("no tree has the Task Level behaviour's ID `{}`", kTaskLevel));
      return;
    }
    check_task_level(*task_level);
    const tree::BehaviorTree* execute = document_.find_tree(std::string(kExecute));
    if (execute == nullptr) {
      context_.add(rules::action_plan_not_indexed, task_level->where,
                   fmt::format("no tree has the ID `{}`", kExecute));
      return;
    }
    check_action_plan(*execute);
  }

 private:
  void check_task_level(const tree::BehaviorTree& t) {
    const tree::Node& root = t.root;
    const auto last_is = [](const tree::Node& fallback, auto&& test) {
      return fallback.type == "Fallback" && fallback.children.size() == 2 &&
             test(fallback.children.back());
    };
    const auto replan = [](const tree::Node& n) { return n.type == "ReplanTasks"; };
    const auto execute = [](const tree::Node& n) { return is_subtree_of(n, kExecute); };
    if (root.type != "Sequence" || root.children.size() != 2) {
      context_.add(rules::task_level_shape, root.where,
                   fmt::format("`{}` is a `{}` of {} children, not a Sequence of two Fallbacks",
                               kTaskLevel, root.type, root.children.size()));
      return;
    }
    const tree::Node& first = root.children[0];
    const tree::Node& second = root.children[1];
    if (last_is(first, execute) && last_is(second, replan)) {
      context_.add(rules::task_level_shape, first.where,
                   "the post-condition and `ExecuteActionPlan` come before the pre-condition and "
                   "`ReplanTasks`: Fig. 3 checks the pre-condition first");
      return;
    }
    if (!last_is(first, replan)) {
      context_.add(rules::task_level_shape, first.where,
                   "the first step is not a Fallback of the pre-condition and `ReplanTasks`");
    }
    if (!last_is(second, execute)) {
      context_.add(
          rules::task_level_shape, second.where,
          fmt::format("the second step is not a Fallback of the goal and SubTree `{}`", kExecute));
    }
  }

  void check_action_plan(const tree::BehaviorTree& t) {
    const tree::Node& root = t.root;
    if (root.type != "Sequence") {
      context_.add(rules::action_plan_not_indexed, root.where,
                   fmt::format("`{}` is a `{}`, not a Sequence", kExecute, root.type));
      return;
    }
    std::map<std::string, std::string> behaviour_of_type;
    for (std::size_t i = 0; i < root.children.size(); ++i) {
      const tree::Node& child = root.children[i];
      const std::string suffix = fmt::format("_{}", i + 1);
      if (child.category != tree::CategoryTag::subtree || child.name.size() <= suffix.size() ||
          !child.name.ends_with(suffix)) {
        context_.add(rules::action_plan_not_indexed, child.where,
                     fmt::format("child {} of `{}` is not a SubTree named `<action>{}`", i + 1,
                                 kExecute, suffix));
        continue;
      }
      const std::string type = child.name.substr(0, child.name.size() - suffix.size());
      const std::string wanted = type + std::string(kSuffix);
      const auto [it, fresh] = behaviour_of_type.emplace(type, child.subtree_id);
      if (child.subtree_id != wanted) {
        context_.add(rules::not_one_behaviour_per_type, child.where,
                     fmt::format("`{}` runs `{}`, not its type's behaviour `{}`", child.name,
                                 child.subtree_id, wanted));
      } else if (fresh) {
        if (const auto* behaviour = document_.find_tree(wanted))
          check_action_level(*behaviour, type);
      }
    }
  }

  void check_action_level(const tree::BehaviorTree& t, const std::string& action) {
    const tree::Node& root = t.root;
    const bool sequence = root.type == "Sequence";
    const std::vector<tree::Node> single{root};
    const std::vector<tree::Node>& steps = sequence ? root.children : single;
    if (steps.empty() || steps.size() > 2) {
      context_.add(rules::action_level_shape, root.where,
                   fmt::format("`{}` has {} steps, not a pre-condition and a "
                               "post-condition-or-behaviour Fallback",
                               t.id, steps.size()));
      return;
    }
    const tree::Node& last = steps.back();
    const bool behaviour_last = last.type == "Fallback" && last.children.size() == 2 &&
                                holds_leaf(last.children.back(), action) == true;
    const bool decomposed = last.type == "Fallback" && last.children.size() == 2 &&
                            last.children.back().type == "Sequence";
    if (steps.size() == 2 && holds_leaf(steps.front(), action)) {
      context_.add(rules::action_level_shape, steps.front().where,
                   fmt::format("`{}` runs `{}` before its last step: Fig. 3 checks the "
                               "pre-condition (or recovers) first, then the post-condition, and "
                               "only then acts",
                               t.id, action));
      return;
    }
    // An action whose add effects are all conditional has no post-condition its type can state:
    // its behaviour alone is the last step (docs/generate.md).
    const domain::Domain* d = context_.options().domain;
    const domain::Action* a = d != nullptr ? d->find_action(action) : nullptr;
    bool states_post = a == nullptr;
    for (const auto& e : a != nullptr ? a->effects : std::vector<domain::Effect>{})
      states_post = states_post || (e.forall.empty() && e.condition.is_truth() && !e.add.empty());
    const bool bare = !states_post && last.children.empty() && last.type == action;
    if (!behaviour_last && !decomposed && !bare) {
      context_.add(rules::action_level_shape, last.where,
                   fmt::format("the last step of `{}` is not a Fallback of the post-condition "
                               "and the behaviour (`{}`, or a Sequence of primitive actions)",
                               t.id, action));
    }
  }

  TreeLintContext& context_;
  const tree::TreeDocument& document_;
};

}  // namespace

void check_tamp_profile(TreeLintContext& context) {
  TampChecks(context).run();
}

}  // namespace detail
}  // namespace btcheck::verify
