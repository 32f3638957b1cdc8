// BehaviorTree.CPP 4.10's nodes that react to a blackboard entry being written:
// SkipUnlessUpdated and WaitValueUpdate (EntryUpdatedDecorator, src/decorators/
// updated_decorator.cpp) and WasEntryUpdated (EntryUpdatedAction, src/actions/
// updated_action.cpp). BT.CPP compares the entry's sequence id, which every Blackboard::set
// increments, with the one the node saw last (0 at first; an entry created by a port at load
// time has 0, one the application set has 1 or more). The simulator keeps what that
// comparison needs, finite: one memory slot per node, 0 before its first look, 1 when nothing
// was written since, 2 when something was (Engine::note_written sets it), so memoisation
// and stuck detection stay exact (docs/bt-semantics.md section 3.10).
#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

constexpr int32_t kNotLookedYet = 0;
constexpr int32_t kSeen = 1;

// params: [entry slot, 1 when the run starts with the entry set, status when not updated]
void configure_watch(ConfigureContext& ctx, Status if_not_updated, int32_t slots) {
  const std::string* text = ctx.port("entry");
  if (!text || text->empty()) ctx.fail(ctx.node().where, "`entry` is required and not empty");
  std::string key = ConfigureContext::blackboard_key(*text);
  if (key.empty()) key = *text;
  const int32_t entry = ctx.blackboard_slot(key, false);
  ctx.set_params(
      {entry, ctx.entry_initially_set(entry) ? 1 : 0, static_cast<int32_t>(if_not_updated)});
  ctx.declare_slots(slots);
  ctx.watch_entry(entry, 0);
}

// BT.CPP's getEntry(): the entry exists once created at load (declared by a port) or written.
bool entry_exists(NodeContext& ctx, int32_t entry) {
  const int32_t value = ctx.engine().blackboard()[entry];
  if (value == kEntryRemoved) return false;
  return value >= 0 || value == kEntryEmptiedByUntypedWrite ||
         ctx.engine().tree().blackboard_declared[entry] != 0;
}

// One look at the entry: whether its sequence id moved since the last look. A missing entry
// is not updated and leaves the remembered id as it was.
bool look(NodeContext& ctx) {
  const int32_t* p = ctx.params();
  int32_t& seen = ctx.slots()[0];
  if (!entry_exists(ctx, p[0])) return false;
  const bool updated = seen == kEntryUpdated || (seen == kNotLookedYet && p[1] != 0);
  seen = kSeen;
  return updated;
}

// Decorators: slot 1 is BT.CPP's still_executing_child_.
Step updated_decorator_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (m[1] == 0 && !look(ctx)) return Step::finish(static_cast<Status>(ctx.params()[2]));
  return Step::tick_child(0);
}

// The child is not reset when it completes (EntryUpdatedDecorator::tick does not reset it).
Step updated_decorator_resume(NodeContext& ctx, Status child) {
  ctx.slots()[1] = child == Status::running ? 1 : 0;
  return Step::finish(child);
}

// halt(): clear still_executing_child_ and, since 4.9's fix, halt the child as DecoratorNode
// does (docs/bt-semantics.md section 3.10).
void updated_decorator_halt(NodeContext& ctx) {
  ctx.slots()[1] = 0;
  ctx.halt_child(0);
}

Step never_resumed(NodeContext&, Status) {
  return Step::finish(Status::failure);  // a leaf has no child to resume for
}

Step was_entry_updated_tick(NodeContext& ctx) {
  return Step::finish(look(ctx) ? Status::success : Status::failure);
}

PortSpec entry_port() {
  return {.name = "entry",
          .type = PortType::key,
          .direction = PortDirection::input,
          .required = true,
          .default_value = "",
          .description = "the entry watched"};
}

NodeKind updated_decorator(std::string name, std::string description,
                           void (*configure)(ConfigureContext&)) {
  NodeKind kind;
  kind.name = std::move(name);
  kind.category = NodeCategory::decorator;
  kind.min_children = kind.max_children = 1;
  kind.description = std::move(description);
  kind.ports = {entry_port()};
  kind.formats.v3 = false;
  kind.set_behaviour(configure, updated_decorator_tick, updated_decorator_resume,
                     updated_decorator_halt);
  return kind;
}

}  // namespace

void register_entry_updated_nodes(NodeKindRegistry& registry) {
  registry.add(updated_decorator(
      "SkipUnlessUpdated", "ticks its child only when the entry `entry` was updated, else SKIPPED",
      [](ConfigureContext& ctx) { configure_watch(ctx, Status::skipped, 2); }));
  NodeKind wait = updated_decorator(
      "WaitValueUpdate", "RUNNING until the entry `entry` is updated, then ticks its child",
      [](ConfigureContext& ctx) { configure_watch(ctx, Status::running, 2); });
  wait.traits.may_return_running = true;
  registry.add(wait);
  NodeKind was = {};
  was.name = "WasEntryUpdated";
  was.category = NodeCategory::condition;
  was.description = "SUCCESS when the entry `entry` was written since this node last looked";
  was.ports = {entry_port()};
  was.formats.v3 = false;
  was.set_behaviour([](ConfigureContext& ctx) { configure_watch(ctx, Status::failure, 1); },
                    was_entry_updated_tick, never_resumed, nullptr);
  registry.add(was);
}

}  // namespace btcheck::sim
