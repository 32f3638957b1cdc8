// Leaf node kinds: the two domain leaves that API calls compile to, and BehaviorTree.CPP's
// built-in actions (AlwaysSuccess, AlwaysFailure, Sleep, SetBlackboard, UnsetBlackboard).
#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

// Domain leaf parameters: [ground id or -1, dynamic call index or -1, single atom or -1,
// negated] (the last two for conditions that test one literal).
// Resolves the ground action/condition a leaf calls now; -1 (and a reason) when its
// blackboard arguments do not name suitable objects.
int resolve_call(NodeContext& ctx, std::string* reason) {
  const int32_t* p = ctx.params();
  if (p[0] >= 0) return p[0];
  Engine& engine = ctx.engine();
  const CompiledTree& tree = engine.tree();
  const DynamicCall& call = tree.dynamic_calls[p[1]];
  std::vector<int> args(call.arg_slot.size());
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (call.arg_slot[i] < 0) {
      args[i] = call.arg_object[i];
      continue;
    }
    const int32_t v = engine.blackboard()[call.arg_slot[i]];
    if (v < 0) {
      *reason = fmt::format("blackboard entry `{}` has no value",
                            tree.blackboard_names[call.arg_slot[i]]);
      return -1;
    }
    args[i] = tree.values->at(v).object;
    if (args[i] < 0) {
      *reason = fmt::format("blackboard entry `{}` holds `{}`, which is not an object",
                            tree.blackboard_names[call.arg_slot[i]], tree.values->at(v).text);
      return -1;
    }
  }
  auto it = call.ground.find(args);
  if (it == call.ground.end()) {
    *reason = fmt::format("blackboard arguments do not fit the parameter types ({})",
                          fmt::join(call.param_types, ", "));
    return -1;
  }
  return it->second;
}

Step fail_with(NodeContext& ctx, const std::string& reason) {
  if (ctx.engine().explaining()) ctx.engine().observer->on_failure_reason(ctx.node(), reason);
  return Step::finish(Status::failure);
}

Step split_on(NodeContext& ctx, AtomId atom) {
  return Step::split(ctx.engine().problem().variable_of_atom(atom));
}

Step condition_tick(NodeContext& ctx) {
  // params[2] >= 0: the condition tests that single atom (params[3]: negated), the common case.
  const int32_t* p = ctx.params();
  Engine& e = ctx.engine();
  if (p[2] >= 0 && !e.explaining()) {
    if (!e.known(p[2])) return split_on(ctx, p[2]);
    return Step::finish(e.value(p[2]) != (p[3] != 0) ? Status::success : Status::failure);
  }
  std::string reason;
  const int g = resolve_call(ctx, &reason);
  if (g < 0) return fail_with(ctx, reason);
  Engine& engine = ctx.engine();
  const GroundCondition& condition = engine.problem().conditions()[g];
  AtomId unknown = -1;
  switch (engine.evaluate(condition.formula, &unknown)) {
    case Truth::true_:
      return Step::finish(Status::success);
    case Truth::unknown:
      return split_on(ctx, unknown);
    case Truth::false_:
      break;
  }
  if (engine.explaining()) return fail_with(ctx, engine.explain_false(condition.formula));
  return Step::finish(Status::failure);
}

// The output writes of an action node (params[4], CompiledTree::output_writes), or null.
const std::vector<OutputWrite>* writes_of(NodeContext& ctx) {
  const int32_t index = ctx.params()[4];
  return index < 0 ? nullptr : &ctx.engine().tree().output_writes[index];
}

// How many ways the environment can fill the action's output ports: the product of the ports'
// value counts (1 when it writes nothing or one value each).
int32_t write_combinations(const std::vector<OutputWrite>* writes) {
  int32_t n = 1;
  if (writes)
    for (const OutputWrite& w : *writes)
      n *= static_cast<int32_t>(w.values.size());
  return n;
}

// Writes combination `combination` (mixed radix over the ports, first port fastest).
void apply_writes(NodeContext& ctx, const std::vector<OutputWrite>* writes, int32_t combination) {
  if (!writes) return;
  for (const OutputWrite& w : *writes) {
    const auto n = static_cast<int32_t>(w.values.size());
    ctx.engine().write_entry(w.slot, w.values[combination % n]);
    combination /= n;
  }
}

// Action memory: slot 0 counts down the remaining duration (a timer); slot 1 is the ground
// action started (+1), fixed when it started even if the blackboard changes meanwhile, and
// also set while the environment chooses its outcome.
//
// The environment's options when the action finishes: 0 .. W-1 succeed, writing the W
// combinations of output values; W + k - 1 is failure outcome k (k >= 1).
Step action_tick(NodeContext& ctx) {
  Engine& engine = ctx.engine();
  int32_t* mem = ctx.slots();
  int g;
  if (ctx.status() != Status::running) {
    std::string reason;
    g = resolve_call(ctx, &reason);
    if (g < 0) return fail_with(ctx, reason);
    const GroundAction& action = engine.problem().actions()[g];
    // A durative action is a StatefulActionNode: one that completed and that its parent has
    // not reset returns its stored status without calling onStart() again (docs/simulation.md).
    const Status stored = ctx.status();
    if (action.duration_ticks > 0 && (stored == Status::success || stored == Status::failure))
      return Step::finish(stored);
    AtomId unknown = -1;
    switch (engine.evaluate(action.precondition, &unknown)) {
      case Truth::unknown:
        return split_on(ctx, unknown);
      case Truth::false_:
        if (engine.explaining())
          return fail_with(
              ctx, "precondition does not hold: " + engine.explain_false(action.precondition));
        return Step::finish(Status::failure);
      case Truth::true_:
        break;
    }
    if (action.duration_ticks > 0) {
      mem[0] = action.duration_ticks;
      mem[1] = g + 1;
      return Step::finish(Status::running);
    }
  } else {
    if (mem[0] > 0) return Step::finish(Status::running);
    g = mem[1] - 1;
  }
  const GroundAction& action = engine.problem().actions()[g];
  // Every effect condition that any outcome may read must be known before the choice.
  AtomId unknown = -1;
  if (!engine.effects_decidable(action.effects, &unknown)) return split_on(ctx, unknown);
  for (const auto& outcome : action.failure_outcomes)
    if (!engine.effects_decidable(outcome.effects, &unknown)) return split_on(ctx, unknown);
  const std::vector<OutputWrite>* writes = writes_of(ctx);
  const int32_t successes = write_combinations(writes);
  int32_t choice = 0;   // 0: success; k >= 1: failure outcome k
  int32_t written = 0;  // the combination of output values a success writes
  // Outcomes whose `when` is false now leave the environment nothing to choose (a choice
  // between identical successes would only multiply the runs).
  bool choosable = successes > 1;
  for (const auto& outcome : action.failure_outcomes)
    if (outcome.when < 0 || engine.evaluate(outcome.when, &unknown) != Truth::false_) {
      choosable = true;
      break;
    }
  if (choosable) {
    const int32_t option = engine.take_pending_choice();
    if (option < 0) {
      mem[1] = g + 1;  // so that reports can name the action the environment decides for
      return Step::choose(successes + static_cast<int32_t>(action.failure_outcomes.size()));
    }
    if (option < successes)
      written = option;
    else
      choice = option - successes + 1;
  }
  // An outcome whose `when` does not hold is not the environment's to choose: the action
  // succeeds, as with choice 0.
  if (choice > 0) {
    const FormulaId when = action.failure_outcomes[choice - 1].when;
    if (when >= 0) {
      switch (engine.evaluate(when, &unknown)) {
        case Truth::unknown:
          engine.set_pending_choice(successes + choice - 1);  // taken again after the split
          return split_on(ctx, unknown);
        case Truth::false_:
          choice = 0;
          break;
        case Truth::true_:
          break;
      }
    }
  }
  mem[0] = 0;
  mem[1] = 0;
  if (choice == 0) {
    if (action.unconditional && !engine.explaining())
      engine.apply_edits(action.edits);
    else
      engine.apply_effects(ctx.node(), action.effects);
    apply_writes(ctx, writes, written);
    return Step::finish(Status::success);
  }
  const GroundOutcome& outcome = action.failure_outcomes[choice - 1];
  if (engine.explaining()) {
    engine.observer->on_outcome(ctx.node(), outcome.name);
    engine.observer->on_failure_reason(
        ctx.node(), fmt::format("the environment chose outcome `{}`", outcome.name));
  }
  engine.apply_effects(ctx.node(), outcome.effects);
  return Step::finish(Status::failure);
}

// The outcome the environment chooses for an action at a Step::choose (slot 1 names it).
std::string describe_action_outcome(NodeContext& ctx, int32_t option) {
  const CompiledTree& tree = ctx.engine().tree();
  const std::string& label = tree.info[ctx.node()].label;
  const GroundAction& action = ctx.engine().problem().actions()[ctx.slots()[1] - 1];
  const std::vector<OutputWrite>* writes = writes_of(ctx);
  const int32_t successes = write_combinations(writes);
  if (option >= successes)
    return fmt::format("`{}` fails with outcome `{}`", label,
                       action.failure_outcomes[option - successes].name);
  if (!writes) return fmt::format("`{}` succeeds", label);
  std::vector<std::string> values;
  for (const OutputWrite& w : *writes) {
    const auto n = static_cast<int32_t>(w.values.size());
    const std::string& name = tree.blackboard_names[w.slot];
    values.push_back(fmt::format("`{}` = `{}`", name.substr(name.find(':') + 1),
                                 tree.values->at(w.values[option % n]).text));
    option /= n;
  }
  return fmt::format("`{}` succeeds, writing {}", label, fmt::join(values, ", "));
}

// Domain leaves get the call the compiler bound them to (see the parameters above).
void configure_action(ConfigureContext& ctx) {
  const ConfigureContext::BoundCall call = ctx.bound_call();
  ctx.set_params({call.ground, call.dynamic_call, -1, 0, call.output_writes});
  ctx.declare_slots(2, {0});  // slot 0 counts down the duration
  if (call.ground < 0 || call.output_writes >= 0) return;
  // An action bound statically that takes no time, cannot fail by the environment's choice and
  // has no conditional effect is, for action_tick, its precondition's test and its effects.
  const GroundAction& action = ctx.problem().actions()[call.ground];
  if (action.duration_ticks == 0 && action.failure_outcomes.empty() && action.unconditional)
    ctx.set_immediate({.formula = action.precondition, .action = call.ground});
}

void configure_condition(ConfigureContext& ctx) {
  const ConfigureContext::BoundCall call = ctx.bound_call();
  if (call.ground < 0) {
    ctx.set_params({-1, call.dynamic_call, -1, 0});
    return;
  }
  // A condition that tests one literal gets it as a parameter: no formula evaluation.
  const auto& nodes = ctx.problem().formula_nodes();
  const FormulaId f = ctx.problem().conditions()[call.ground].formula;
  if (nodes[f].op == FormulaNode::Op::atom) {
    ctx.set_params({call.ground, -1, nodes[f].arg, 0});
    ctx.set_immediate({.atom = nodes[f].arg});
  } else if (nodes[f].op == FormulaNode::Op::negation && nodes[f + 1].op == FormulaNode::Op::atom) {
    ctx.set_params({call.ground, -1, nodes[f + 1].arg, 1});
    ctx.set_immediate({.atom = nodes[f + 1].arg, .negated = true});
  } else {
    ctx.set_params({call.ground, -1, -1, 0});
    ctx.set_immediate({.formula = f});  // condition_tick: SUCCESS when the formula holds
  }
}

void action_halt(NodeContext& ctx) {
  // Halting a running action applies none of its effects.
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
}

Step no_resume(NodeContext&, Status) {
  return Step::finish(Status::failure);
}

Step always_success_tick(NodeContext&) {
  return Step::finish(Status::success);
}
Step always_failure_tick(NodeContext&) {
  return Step::finish(Status::failure);
}
void configure_always_success(ConfigureContext& ctx) {
  ctx.set_immediate({});  // a test that always holds: SUCCESS
}
void configure_always_failure(ConfigureContext& ctx) {
  ctx.set_immediate({.if_true = Status::failure});
}

void configure_sleep(ConfigureContext& ctx) {
  ctx.set_params({ctx.duration_port_ticks("msec")});
  ctx.declare_slots(1, {0});
}

// BT.CPP's SleepNode: RUNNING until its timer fires, then SUCCESS; msec <= 0 succeeds at once.
// It is a StatefulActionNode: ticked again while its SUCCESS is not yet reset (a WhileDoElse
// condition), it returns SUCCESS without starting over.
Step sleep_tick(NodeContext& ctx) {
  int32_t* mem = ctx.slots();
  if (ctx.status() == Status::success) return Step::finish(Status::success);
  if (ctx.status() != Status::running) {
    if (ctx.params()[0] <= 0) return Step::finish(Status::success);
    mem[0] = ctx.params()[0];
    return Step::finish(Status::running);
  }
  return Step::finish(mem[0] > 0 ? Status::running : Status::success);
}

void sleep_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
}

// SetBlackboard params: [output slot, value id or -1, source slot or -1].
void configure_set_blackboard(ConfigureContext& ctx) {
  const std::string* key = ctx.port("output_key");
  const std::string* value = ctx.port("value");
  // BT.CPP reads output_key as an input port: `{k}` would name the entry through the value of
  // entry k, which is only known at run time. The simulator needs the entry name itself.
  if (!ConfigureContext::blackboard_key(*key).empty())
    ctx.fail(ctx.port_location("output_key"),
             fmt::format("SetBlackboard: output_key `{}` takes the entry's name from the "
                         "blackboard, which the simulator does not support; write the entry "
                         "name itself, e.g. output_key=\"{}\"",
                         *key, ConfigureContext::blackboard_key(*key)));
  const int32_t slot = ctx.blackboard_slot(*key);
  const std::string source = ConfigureContext::blackboard_key(*value);
  if (!source.empty())
    ctx.set_params({slot, -1, ctx.blackboard_slot(source)});
  else
    ctx.set_params({slot, ctx.value_id(*value), -1});
}

// Entry values below 0 hold no value (every reader checks < 0). -1: never written since the
// tree was loaded; -2: a literal was written into it while it was untyped (stored nothing; the
// next literal write throws); -3: removed by UnsetBlackboard (a later literal creates a new,
// typed entry).
constexpr int32_t kNeverWritten = kEntryNeverWritten;
constexpr int32_t kEmptiedByUntypedWrite = kEntryEmptiedByUntypedWrite;
constexpr int32_t kRemoved = kEntryRemoved;

// Whether BT.CPP 4.10 creates the entry `slot` untyped when it loads the tree: a SetBlackboard
// copies from it (`value="{k}"`: its `value` port is AnyTypeAllowed). docs/bt-semantics.md.
bool created_untyped(NodeContext& ctx, int32_t slot) {
  const CompiledTree& tree = ctx.engine().tree();
  for (const CompiledNode& node : tree.nodes)
    if (node.kind->name == "SetBlackboard" && tree.params[node.params_begin + 2] == slot)
      return true;
  return false;
}

// Copying an entry that holds no value writes nothing and fails (BT.CPP: empty value). A
// literal into an entry created untyped stores nothing (TypeInfo::parseString has no
// converter) and succeeds; the next literal write into it throws.
Step set_blackboard_tick(NodeContext& ctx) {
  const int32_t* p = ctx.params();
  int32_t* bb = ctx.engine().blackboard();
  // Untyped until something gives it a value (the task's blackboard, a copy: the entry takes
  // that value's type) or removes it.
  if (p[2] < 0 && bb[p[0]] < 0 && bb[p[0]] != kRemoved && created_untyped(ctx, p[0])) {
    const std::string& name = ctx.engine().tree().blackboard_names[p[0]];
    if (bb[p[0]] == kEmptiedByUntypedWrite) {
      ctx.report(
          fmt::format("SetBlackboard: a second literal written into the entry `{}`, which "
                      "was created untyped; BehaviorTree.CPP throws",
                      name));
      return Step::abort();
    }
    static_assert(kNeverWritten == -1);  // the compiler's initial value of an entry
    bb[p[0]] = kEmptiedByUntypedWrite;
    ctx.engine().note_written(p[0]);  // Blackboard::set ran, though it stored nothing
    return Step::finish(Status::success);
  }
  const int32_t value = p[2] >= 0 ? bb[p[2]] : p[1];
  if (value < 0)
    return fail_with(ctx, fmt::format("blackboard entry `{}` has no value",
                                      ctx.engine().tree().blackboard_names[p[2]]));
  ctx.engine().write_entry(p[0], value);
  return Step::finish(Status::success);
}

void configure_unset_blackboard(ConfigureContext& ctx) {
  const std::string* key = ctx.port("key");
  std::string name = ConfigureContext::blackboard_key(*key);
  ctx.set_params({ctx.blackboard_slot(name.empty() ? *key : name)});
}

Step unset_blackboard_tick(NodeContext& ctx) {
  ctx.engine().blackboard()[ctx.params()[0]] = kRemoved;
  return Step::finish(Status::success);
}

NodeKind leaf(std::string name, Step (*tick)(NodeContext&), std::string description) {
  NodeKind kind;
  kind.name = std::move(name);
  kind.category = NodeCategory::action;
  kind.tick = tick;
  kind.resume = no_resume;
  kind.description = std::move(description);
  return kind;
}

PortSpec port(std::string name, PortType type, PortDirection direction, std::string description) {
  return {.name = std::move(name),
          .type = type,
          .direction = direction,
          .required = true,
          .default_value = "",
          .description = std::move(description)};
}

}  // namespace

void register_leaf_nodes(NodeKindRegistry& registry) {
  NodeKind action = leaf("@action", action_tick, "an action of the domain");
  action.configure = configure_action;
  action.halt = action_halt;
  action.describe_choice = describe_action_outcome;
  registry.add(action);
  NodeKind condition = leaf("@condition", condition_tick, "a condition of the domain");
  condition.category = NodeCategory::condition;
  condition.configure = configure_condition;
  registry.add(condition);

  NodeKind always_success = leaf("AlwaysSuccess", always_success_tick, "returns SUCCESS");
  always_success.traits.result = ResultRule::always_success;
  always_success.configure = configure_always_success;
  registry.add(always_success);
  NodeKind always_failure = leaf("AlwaysFailure", always_failure_tick, "returns FAILURE");
  always_failure.traits.result = ResultRule::always_failure;
  always_failure.configure = configure_always_failure;
  registry.add(always_failure);

  NodeKind sleep = leaf("Sleep", sleep_tick, "RUNNING for `msec` milliseconds, then SUCCESS");
  sleep.ports = {
      port("msec", PortType::unsigned_integer, PortDirection::input, "milliseconds to wait")};
  sleep.traits.result = ResultRule::always_success;
  sleep.traits.may_return_running = true;
  sleep.configure = configure_sleep;
  sleep.halt = sleep_halt;
  registry.add(sleep);

  NodeKind set = leaf("SetBlackboard", set_blackboard_tick,
                      "writes `value` (a literal or {key}) into the entry `output_key`");
  set.ports = {port("value", PortType::text, PortDirection::input, "the value to write"),
               port("output_key", PortType::key, PortDirection::inout, "the entry to write")};
  set.traits.result = ResultRule::always_success;
  set.configure = configure_set_blackboard;
  registry.add(set);

  NodeKind unset = leaf("UnsetBlackboard", unset_blackboard_tick, "removes the entry `key`");
  unset.ports = {port("key", PortType::key, PortDirection::input, "the entry to remove")};
  unset.traits.result = ResultRule::always_success;
  unset.formats.v3 = false;
  unset.configure = configure_unset_blackboard;
  registry.add(unset);
}

}  // namespace btcheck::sim
