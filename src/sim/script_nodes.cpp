// BehaviorTree.CPP's scripting nodes: Script and ScriptCondition (script_node.h,
// script_condition.h), the Precondition decorator (script_precondition.h), and `@scripted`,
// the hidden decorator the compiler puts around a node with pre/post-condition attributes to
// do what TreeNode::executeTick, checkPreConditions, checkPostConditions and haltNode do
// (tree_node.cpp). docs/bt-semantics.md sections 1.1-1.3 and 9.
#include <algorithm>

#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

// The blackboard as a script sees it: the slots its names were bound to when it compiled.
class BlackboardEnvironment final : public ScriptEnvironment {
 public:
  BlackboardEnvironment(Engine& engine, const CompiledScript& script)
      : engine_(engine), tree_(engine.tree()), bb_(engine.blackboard()), script_(script) {}

  bool read(int32_t name, ScriptValue* value) override {
    const int32_t slot = script_.slots[name];
    const int32_t id = bb_[slot];
    if (id >= 0) {
      *value = tree_.values->at(id).value;
      return true;
    }
    *value = {};
    if (id == kEntryEmptiedByUntypedWrite) return true;
    if (id == kEntryRemoved) return false;
    return tree_.blackboard_declared[slot] != 0;
  }

  void write(int32_t name, const ScriptValue& value) override {
    const int32_t id = tree_.values->intern(value);
    if (id < 0)
      throw ScriptRuntimeError(
          fmt::format("the simulator's table of blackboard values is full "
                      "({} values)",
                      ValueTable::kMaxValues));
    engine_.write_entry(script_.slots[name], id);
  }

 private:
  Engine& engine_;
  const CompiledTree& tree_;
  int32_t* bb_;
  const CompiledScript& script_;
};

// Runs script `index` of the tree; false (and the reason reported) when BT.CPP would throw.
bool run_script(NodeContext& ctx, int32_t index, const char* what, ScriptValue* result) {
  const CompiledScript& script = ctx.engine().tree().scripts[index];
  BlackboardEnvironment env(ctx.engine(), script);
  try {
    *result = script.program.run(env);
    return true;
  } catch (const ScriptRuntimeError& e) {
    // BT.CPP's messages may hold a newline ("doesn't exist, yet.\nIf you want ..."): a reason
    // is one line.
    std::string reason = e.what();
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    ctx.report(fmt::format("{} `{}` throws: {}", what, script.text, reason));
    return false;
  }
}

// A script whose value is a condition; -1 when it throws (reported).
int script_condition(NodeContext& ctx, int32_t index, const char* what) {
  ScriptValue value;
  if (!run_script(ctx, index, what, &value)) return -1;
  try {
    return script_truth(value) ? 1 : 0;
  } catch (const ScriptRuntimeError& e) {
    ctx.report(fmt::format("{} `{}` gives {}, which is no boolean: {}", what,
                           ctx.engine().tree().scripts[index].text, value.shown(), e.what()));
    return -1;
  }
}

// ---- Script, ScriptCondition: params [script] ----

void configure_script(ConfigureContext& ctx) {
  ctx.set_params({ctx.script("code")});
}

Step script_tick(NodeContext& ctx) {
  ScriptValue ignored;
  if (!run_script(ctx, ctx.params()[0], "the script", &ignored)) return Step::abort();
  return Step::finish(Status::success);
}

Step script_condition_tick(NodeContext& ctx) {
  const int truth = script_condition(ctx, ctx.params()[0], "the script");
  if (truth < 0) return Step::abort();
  return Step::finish(truth ? Status::success : Status::failure);
}

Step no_resume(NodeContext&, Status) {
  return Step::finish(Status::failure);
}

// ---- Precondition: params [if script, else status]; slots [0] _children_running ----

void configure_precondition(ConfigureContext& ctx) {
  const Status status = ctx.status_port("else");
  ctx.set_params({ctx.script("if"), static_cast<int32_t>(status)});
  ctx.declare_slots(1);
}

// The `if` script is evaluated until the child is started; a child that completes is reset
// and the next tick evaluates it again. A halt does not clear _children_running (BT.CPP's
// PreconditionNode keeps it), nor does a SKIPPED child.
Step precondition_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (!m[0]) {
    const int truth = script_condition(ctx, ctx.params()[0], "Precondition's `if`");
    if (truth < 0) return Step::abort();
    if (!truth) return Step::finish(static_cast<Status>(ctx.params()[1]));
    m[0] = 1;
  }
  return Step::tick_child(0);
}

Step precondition_resume(NodeContext& ctx, Status child) {
  if (child == Status::success || child == Status::failure) {
    ctx.halt_child(0);
    ctx.slots()[0] = 0;
  }
  return Step::finish(child);
}

void precondition_halt(NodeContext& ctx) {
  ctx.halt_child(0);
}

// ---- @scripted: params [the eight attributes' scripts, -1 where absent] ----
// In the order of compile.cpp's kScriptingAttributes.
enum Attribute : int32_t {
  kFailureIf,
  kSuccessIf,
  kSkipIf,
  kWhile,
  kOnSuccess,
  kOnFailure,
  kOnHalted,
  kPost
};
constexpr const char* kAttributeText[] = {"_failureIf", "_successIf", "_skipIf",   "_while",
                                          "_onSuccess", "_onFailure", "_onHalted", "_post"};

// checkPostConditions: `_onSuccess` or `_onFailure`, then `_post`; false when one throws.
bool post_conditions(NodeContext& ctx, Status status) {
  const int32_t* p = ctx.params();
  ScriptValue ignored;
  const Attribute first = status == Status::success ? kOnSuccess : kOnFailure;
  for (const Attribute a : {first, kPost})
    if (p[a] >= 0 && !run_script(ctx, p[a], kAttributeText[a], &ignored)) return false;
  return true;
}

Step finish_node(NodeContext& ctx, Status status) {
  if ((status == Status::success || status == Status::failure) && !post_conditions(ctx, status))
    return Step::abort();
  return Step::finish(status);
}

Step scripted_tick(NodeContext& ctx) {
  Engine& engine = ctx.engine();
  const int32_t* p = ctx.params();
  const Status own = ctx.status();  // the node's status, as its parent left it
  // The parent reset the node (a completed node is reset without halt): the node is one, so
  // its inner half is IDLE too.
  if (own == Status::idle) engine.reset_status(ctx.child(0));
  if (own == Status::idle) {
    static constexpr Status kFires[] = {Status::failure, Status::success, Status::skipped};
    for (const Attribute a : {kFailureIf, kSuccessIf, kSkipIf}) {
      if (p[a] < 0) continue;
      const int truth = script_condition(ctx, p[a], kAttributeText[a]);
      if (truth < 0) return Step::abort();
      if (truth) return finish_node(ctx, kFires[a]);
    }
    if (p[kWhile] >= 0) {
      const int truth = script_condition(ctx, p[kWhile], "_while");
      if (truth < 0) return Step::abort();
      if (!truth) return Step::finish(Status::skipped);
    }
  } else if (own == Status::running && p[kWhile] >= 0) {
    const int truth = script_condition(ctx, p[kWhile], "_while");
    if (truth < 0) return Step::abort();
    if (!truth) {
      // haltNode(): halt() and `_onHalted`; the status ends IDLE; SKIPPED is returned.
      ctx.halt_child(0);
      ScriptValue ignored;
      if (p[kOnHalted] >= 0 && !run_script(ctx, p[kOnHalted], "_onHalted", &ignored))
        return Step::abort();
      engine.reset_status(ctx.node());
      return Step::finish(Status::skipped);
    }
  }
  return Step::tick_child(0);
}

Step scripted_resume(NodeContext& ctx, Status child) {
  // A node that returns SKIPPED after setting itself RUNNING stays RUNNING (section 1.6).
  if (child == Status::skipped && ctx.child_status(0) == Status::running) ctx.set_running();
  return finish_node(ctx, child);
}

// haltNode() of a RUNNING node: its halt(), then `_onHalted` (a script that throws there is
// not followed: halt cannot end the run; docs/bt-semantics.md 9.5).
void scripted_halt(NodeContext& ctx) {
  ctx.halt_child(0);
  const int32_t script = ctx.params()[kOnHalted];
  ScriptValue ignored;
  if (script >= 0) run_script(ctx, script, "_onHalted", &ignored);
}

PortSpec script_port(std::string name, std::string description) {
  return {.name = std::move(name),
          .type = PortType::text,
          .direction = PortDirection::input,
          .required = true,
          .default_value = "",
          .description = std::move(description)};
}

}  // namespace

void register_script_nodes(NodeKindRegistry& registry) {
  const auto script_leaf = [&](std::string name, NodeCategory category, std::string description,
                               Step (*tick)(NodeContext&)) {
    NodeKind kind;
    kind.name = std::move(name);
    kind.category = category;
    kind.description = std::move(description);
    kind.ports = {script_port("code", "the script")};
    kind.formats.v3 = false;
    if (category == NodeCategory::action) kind.traits.result = ResultRule::always_success;
    kind.set_behaviour(configure_script, tick, no_resume, nullptr);
    registry.add(std::move(kind));
  };
  script_leaf("Script", NodeCategory::action, "runs the script `code`, then returns SUCCESS",
              script_tick);
  script_leaf("ScriptCondition", NodeCategory::condition,
              "SUCCESS when the script `code` is true, else FAILURE", script_condition_tick);

  NodeKind precondition;
  precondition.name = "Precondition";
  precondition.category = NodeCategory::decorator;
  precondition.min_children = 1;
  precondition.max_children = 1;
  precondition.description = "ticks its child while the script `if` holds, else returns `else`";
  precondition.ports = {script_port("if", "a script condition"),
                        {.name = "else",
                         .type = PortType::status,
                         .direction = PortDirection::input,
                         .required = false,
                         .default_value = "FAILURE",
                         .description = "the status when `if` is false"}};
  precondition.formats.v3 = false;
  precondition.set_behaviour(configure_precondition, precondition_tick, precondition_resume,
                             precondition_halt);
  registry.add(precondition);

  NodeKind scripted;
  scripted.name = "@scripted";
  scripted.category = NodeCategory::decorator;
  scripted.min_children = 1;
  scripted.max_children = 1;
  scripted.description = "a node's pre/post-condition attributes (_skipIf ... _post)";
  scripted.formats.v3 = false;
  scripted.set_behaviour(nullptr, scripted_tick, scripted_resume, scripted_halt);
  registry.add(scripted);
}

}  // namespace btcheck::sim
