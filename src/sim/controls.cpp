// Control node kinds with BehaviorTree.CPP 4.10's tick and halt behaviour (docs/bt-semantics.md
// states it node by node). Each BT.CPP loop over children is written as a resumable state
// machine: tick() starts, resume() continues after the child it asked for returns; loop
// variables live in slots so the engine can stop between children.
#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

bool active(Status s) {
  return s != Status::idle && s != Status::skipped;
}
Step finish(Status s) {
  return Step::finish(s);
}
constexpr int32_t kIdle = static_cast<int32_t>(Status::idle);

// ---- Sequence, SequenceWithMemory, AsyncSequence, Fallback, AsyncFallback ----
// Slots: [0] current child, [1] skipped children, [2] the current child's status before its
// tick (BT.CPP returns RUNNING after a child that finished synchronously, only when its
// previous status was IDLE).
enum SeqFlags : int32_t { kFallback = 1, kMemory = 2, kAsync = 4 };

// What the loop does once child i (m[0]) returned `child`, its status before that tick being
// `previous` (m[2]): the step to return, or kGoOn when it goes on to child i + 1. (A Step,
// not an optional: returned in a register, it costs no store and reload per child.)
constexpr Step kGoOn = Step::tick_child(-1);

template <int32_t Flags>
Step seq_after_child(NodeContext& ctx, int32_t* m, int32_t i, int32_t previous, Status child) {
  constexpr Status stop = (Flags & kFallback) ? Status::success : Status::failure;
  constexpr Status go_on = (Flags & kFallback) ? Status::failure : Status::success;
  if (child == Status::running) {
    m[2] = 0;
    return finish(Status::running);
  }
  if (child == stop) {
    if (Flags & kMemory) {
      // SequenceWithMemory keeps its index on failure and halts from the failed child on.
      ctx.halt_children(i);
    } else {
      ctx.halt_children();
      m[0] = 0;
    }
    m[2] = 0;
    return finish(stop);
  }
  m[0] = i + 1;
  if (child == go_on) {
    if ((Flags & (kMemory | kAsync)) && previous == kIdle && i + 1 < ctx.child_count()) {
      m[2] = 0;
      ctx.wake_up();
      return finish(Status::running);
    }
    return kGoOn;
  }
  ++m[1];  // SKIPPED
  return kGoOn;
}

// Ticks the children from m[0] on, each in this loop (Engine::tick_child_here) while they
// return at once; a child that does not is left to the engine, which resumes this node with
// its status. The index and the child's previous status stay in registers meanwhile.
template <int32_t Flags>
Step seq_next(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t n = ctx.child_count();
  const int32_t* children = ctx.children();
  Engine& engine = ctx.engine();
  for (int32_t i = m[0]; i < n; ++i) {
    const Status previous = engine.status(children[i]);
    Status returned;
    if (!engine.tick_child_here(children[i], &returned)) {
      m[2] = static_cast<int32_t>(previous);
      return Step::tick_child(i);
    }
    const Step step = seq_after_child<Flags>(ctx, m, i, static_cast<int32_t>(previous), returned);
    if (step.kind != kGoOn.kind) return step;
  }
  const bool all_skipped = m[1] == n;
  if (m[0] == n) {
    ctx.halt_children();
    m[0] = 0;
    m[1] = 0;
  }
  m[2] = 0;
  if (all_skipped) return finish(Status::skipped);
  return finish((Flags & kFallback) ? Status::failure : Status::success);
}

template <int32_t Flags>
Step seq_tick(NodeContext& ctx) {
  if (!active(ctx.status())) ctx.slots()[1] = 0;
  return seq_next<Flags>(ctx);
}

template <int32_t Flags>
Step seq_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  const Step step = seq_after_child<Flags>(ctx, m, m[0], m[2], child);
  return step.kind != kGoOn.kind ? step : seq_next<Flags>(ctx);
}

template <int32_t Flags>
void seq_halt(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (!(Flags & kMemory)) m[0] = 0;  // SequenceWithMemory keeps its index after a halt
  m[1] = 0;
  m[2] = 0;
  ctx.halt_children();
}

void configure_three_slots(ConfigureContext& ctx) {
  ctx.declare_slots(3);
}

// ---- ReactiveSequence, ReactiveFallback ----
// Slots: [0] the child being ticked, [1] all children skipped so far (1/0).
template <bool Fallback>
Step reactive_next(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (m[0] < ctx.child_count()) return Step::tick_child(m[0]);
  const bool all_skipped = m[1] != 0;
  m[0] = 0;
  m[1] = 0;
  ctx.halt_children();
  if (all_skipped) return finish(Status::skipped);
  return finish(Fallback ? Status::failure : Status::success);
}

template <bool Fallback>
Step reactive_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  m[0] = 0;
  m[1] = 1;
  return reactive_next<Fallback>(ctx);
}

template <bool Fallback>
Step reactive_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  const int32_t index = m[0];
  if (child != Status::skipped) m[1] = 0;
  constexpr Status stop = Fallback ? Status::success : Status::failure;
  if (child == Status::running) {
    // Halt every other child so that they start afresh next time.
    for (int32_t i = 0; i < ctx.child_count(); ++i)
      if (i != index) ctx.halt_child(i);
    m[0] = 0;
    m[1] = 0;
    return finish(Status::running);
  }
  if (child == stop) {
    ctx.halt_children();
    m[0] = 0;
    m[1] = 0;
    return finish(stop);
  }
  if (child == Status::skipped) ctx.halt_child(index);
  ++m[0];
  return reactive_next<Fallback>(ctx);
}

void reactive_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
  ctx.halt_children();
}

void configure_two_slots(ConfigureContext& ctx) {
  ctx.declare_slots(2);
}

// BehaviorTree.CPP 4.10's VerifyXML refuses a ReactiveSequence with two or more AsyncSequence
// children ("A ReactiveSequence cannot have more than one async child"); docs/bt-semantics.md
// section 2.4. ReactiveFallback has no such check.
void configure_reactive_sequence(ConfigureContext& ctx) {
  const std::vector<tree::Node>& children = ctx.node().children;
  const tree::Node* first = nullptr;
  for (const tree::Node& child : children) {
    if (child.type != "AsyncSequence") continue;
    if (first)
      ctx.fail(child.where,
               fmt::format("a ReactiveSequence cannot have more than one async child: this "
                           "AsyncSequence is its second (the first is at line {}); "
                           "BehaviorTree.CPP 4.10 refuses to load the tree",
                           first->where.line));
    first = &child;
  }
  ctx.declare_slots(2);
}

// ---- Parallel ----
// Params: [success_count, failure_count] as written (negative: relative to the child count).
// Slots: [0] successes, [1] failures, [2] child being ticked, [3] skipped this tick,
// [4...] completed children as a bitmask.
void configure_parallel(ConfigureContext& ctx) {
  const int64_t n = ctx.child_count();
  const int64_t success = ctx.integer_port("success_count");
  const int64_t failure = ctx.integer_port("failure_count");
  auto threshold = [&](int64_t t) { return t < 0 ? std::max<int64_t>(n + t + 1, 0) : t; };
  if (threshold(success) > n)
    ctx.fail(ctx.port_location("success_count"),
             fmt::format("Parallel: success_count {} is more than its {} children; it can never "
                         "succeed",
                         success, n));
  if (threshold(failure) > n)
    ctx.fail(ctx.port_location("failure_count"),
             fmt::format("Parallel: failure_count {} is more than its {} children; it can never "
                         "fail",
                         failure, n));
  ctx.set_params({static_cast<int32_t>(success), static_cast<int32_t>(failure)});
  ctx.declare_slots(4 + static_cast<int32_t>((n + 31) / 32));
}

bool completed(const int32_t* m, int32_t i) {
  return (m[4 + i / 32] >> (i % 32)) & 1;
}
void mark_completed(int32_t* m, int32_t i) {
  m[4 + i / 32] |= int32_t(1u << (i % 32));
}

void parallel_clear(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t words = 4 + (ctx.child_count() + 31) / 32;
  std::fill(m, m + words, 0);
}

int32_t relative(int32_t t, int32_t n) {
  return t < 0 ? std::max(n + t + 1, 0) : t;
}

Step parallel_check(NodeContext& ctx);

Step parallel_next(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t n = ctx.child_count();
  while (m[2] < n) {
    if (!completed(m, m[2])) return Step::tick_child(m[2]);
    // An already completed child is not ticked, but the thresholds are still checked.
    const Step verdict = parallel_check(ctx);
    if (verdict.kind == Step::Kind::finish) return verdict;
    ++m[2];
  }
  const bool all_skipped = m[3] == n;
  m[2] = 0;
  m[3] = 0;
  return finish(all_skipped ? Status::skipped : Status::running);
}

// Returns a finish step when a threshold is reached, else a tick_child placeholder.
Step parallel_check(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t n = ctx.child_count();
  const int32_t raw_success = ctx.params()[0];
  const int32_t success_needed = relative(raw_success, n);
  const int32_t failure_needed = relative(ctx.params()[1], n);
  if (m[0] >= success_needed || (raw_success < 0 && m[0] + m[3] >= success_needed)) {
    parallel_clear(ctx);
    ctx.halt_children();
    return finish(Status::success);
  }
  if (n - m[1] < success_needed || m[1] == failure_needed) {
    parallel_clear(ctx);
    ctx.halt_children();
    return finish(Status::failure);
  }
  return Step::tick_child(0);
}

Step parallel_tick(NodeContext& ctx) {
  ctx.slots()[2] = 0;
  ctx.slots()[3] = 0;
  return parallel_next(ctx);
}

Step parallel_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  const int32_t i = m[2];
  switch (child) {
    case Status::skipped:
      ++m[3];
      break;
    case Status::success:
      mark_completed(m, i);
      ++m[0];
      break;
    case Status::failure:
      mark_completed(m, i);
      ++m[1];
      break;
    default:
      break;
  }
  const Step verdict = parallel_check(ctx);
  if (verdict.kind == Step::Kind::finish) return verdict;
  ++m[2];
  return parallel_next(ctx);
}

void parallel_halt(NodeContext& ctx) {
  parallel_clear(ctx);
  ctx.halt_children();
}

// ---- ParallelAll ----
// Params: [max_failures]. Slots: [0] failures, [1] child being ticked, [2] skipped this tick,
// [3] completed count, [4...] completed bitmask.
void configure_parallel_all(ConfigureContext& ctx) {
  const int64_t n = ctx.child_count();
  const int64_t max_failures = ctx.integer_port("max_failures");
  const int64_t threshold =
      max_failures < 0 ? std::max<int64_t>(n + max_failures + 1, 0) : max_failures;
  if (threshold > n)
    ctx.fail(
        ctx.port_location("max_failures"),
        fmt::format("ParallelAll: max_failures {} is more than its {} children", max_failures, n));
  ctx.set_params({static_cast<int32_t>(max_failures)});
  ctx.declare_slots(4 + static_cast<int32_t>((n + 31) / 32));
}

Step parallel_all_next(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t n = ctx.child_count();
  while (m[1] < n && completed(m, m[1]))
    ++m[1];
  if (m[1] < n) return Step::tick_child(m[1]);
  const int32_t skipped = m[2];
  m[1] = 0;
  m[2] = 0;
  if (skipped == n) return finish(Status::skipped);
  if (skipped + m[3] >= n) {
    const bool failed = m[0] >= relative(ctx.params()[0], n);
    parallel_clear(ctx);
    ctx.halt_children();
    return finish(failed ? Status::failure : Status::success);
  }
  return finish(Status::running);
}

Step parallel_all_tick(NodeContext& ctx) {
  ctx.slots()[1] = 0;
  ctx.slots()[2] = 0;
  return parallel_all_next(ctx);
}

Step parallel_all_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  const int32_t i = m[1];
  if (child == Status::success || child == Status::failure) {
    mark_completed(m, i);
    ++m[3];
    if (child == Status::failure) ++m[0];
  } else if (child == Status::skipped) {
    ++m[2];
  }
  ++m[1];
  return parallel_all_next(ctx);
}

// ---- IfThenElse ----
// Slots: [0] the branch chosen (0: still evaluating the condition).
Step if_then_else_tick(NodeContext& ctx) {
  const int32_t branch = ctx.slots()[0];
  return Step::tick_child(branch);
}

Step if_then_else_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  if (child == Status::running) return finish(Status::running);
  if (m[0] == 0) {
    if (child == Status::success) {
      m[0] = 1;
    } else if (child == Status::failure) {
      if (ctx.child_count() == 3)
        m[0] = 2;
      else
        return finish(Status::failure);
    } else {
      ctx.report(
          "IfThenElse: the condition returned SKIPPED; BehaviorTree.CPP throws "
          "\"Something unexpected happened in IfThenElseNode\"");
      return Step::abort();
    }
    return Step::tick_child(m[0]);
  }
  ctx.halt_children();
  m[0] = 0;
  return finish(child);
}

void if_then_else_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.halt_children();
}

void configure_one_slot(ConfigureContext& ctx) {
  ctx.declare_slots(1);
}

// ---- WhileDoElse ----
// Slots: [0] the child being ticked (0: condition).
Step while_do_else_tick(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  return Step::tick_child(0);
}

Step while_do_else_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  if (m[0] == 0) {
    if (child == Status::running) return finish(Status::running);
    if (child == Status::success) {
      if (ctx.child_count() == 3) ctx.halt_child(2);
      m[0] = 1;
      return Step::tick_child(1);
    }
    if (child == Status::failure) {
      if (ctx.child_count() == 3) {
        ctx.halt_child(1);
        m[0] = 2;
        return Step::tick_child(2);
      }
      ctx.halt_children();
      return finish(Status::failure);
    }
    // A SKIPPED condition: BT.CPP then returns IDLE, and executeTick throws.
    ctx.report(
        "WhileDoElse: the condition returned SKIPPED; BehaviorTree.CPP returns IDLE and "
        "throws");
    return Step::abort();
  }
  m[0] = 0;
  if (child == Status::running) return finish(Status::running);
  ctx.halt_children();
  return finish(child);
}

void while_do_else_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.halt_children();
}

// ---- TryCatch (BT.CPP 4.9+) ----
// Children 0..n-2 are the try block, a Sequence that resumes at its RUNNING child; the last
// child is the catch, ticked at once when a try child fails, after which the node fails.
// Slots: [0] the current try child, [1] try children skipped, [2] in the catch (1/0).
int32_t catch_child(const NodeContext& ctx) {
  return ctx.child_count() - 1;
}

Step try_next(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t try_children = catch_child(ctx);
  if (m[0] < try_children) return Step::tick_child(m[0]);
  const bool all_skipped = m[1] == try_children;
  ctx.halt_children();
  m[0] = 0;
  m[1] = 0;
  return finish(all_skipped ? Status::skipped : Status::success);
}

Step try_catch_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (!active(ctx.status())) {
    m[1] = 0;
    m[2] = 0;
  }
  if (m[2]) return Step::tick_child(catch_child(ctx));
  return try_next(ctx);
}

Step try_catch_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  if (child == Status::running) return finish(Status::running);
  if (m[2]) {
    // The catch finished, whatever it returned: the node fails.
    ctx.halt_children();
    m[0] = 0;
    m[2] = 0;
    return finish(Status::failure);
  }
  if (child == Status::failure) {
    ctx.halt_children();
    m[0] = 0;
    m[2] = 1;
    return Step::tick_child(catch_child(ctx));
  }
  ++m[0];
  if (child == Status::skipped) ++m[1];
  return try_next(ctx);
}

void try_catch_halt(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  m[0] = 0;
  m[1] = 0;
  m[2] = 0;
  ctx.halt_children();
}

void configure_try_catch(ConfigureContext& ctx) {
  // With catch_on_halt BT.CPP ticks the catch child inside halt(), where the engine cannot
  // stop (halts are not resumable steps).
  if (ctx.boolean_port("catch_on_halt"))
    ctx.fail(ctx.port_location("catch_on_halt"),
             "TryCatch: catch_on_halt=\"true\" ticks the catch child while the node is halted, "
             "which the simulator does not support");
  ctx.declare_slots(3);
}

// ---- Switch2 ... Switch6 ----
// Params: [variable slot, variable literal, then per case: slot, literal] (slot -1: a
// literal, whose value id or -1 follows). Slots: [0] the running child + 1 (0: none), [1] the
// child selected by this tick.
void configure_switch(ConfigureContext& ctx) {
  std::vector<int32_t> params;
  const auto add = [&](const std::string& port) {
    const std::string* text = ctx.port(port);
    const std::string key = text ? ConfigureContext::blackboard_key(*text) : std::string();
    params.push_back(key.empty() ? -1 : ctx.blackboard_slot(key));
    params.push_back(text && key.empty() ? ctx.value_id(*text) : -1);
  };
  add("variable");
  for (int i = 1; i < ctx.child_count(); ++i)
    add(fmt::format("case_{}", i));
  ctx.set_params(std::move(params));
  ctx.declare_slots(2);
}

// BT.CPP's comparison: the same string, or both integers and equal, or both numbers within
// float epsilon (scripting enum names are not simulated).
bool switch_equal(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto integer = [](const std::string& t, long long* out) {
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), *out);
    return ec == std::errc() && ptr == t.data() + t.size() && !t.empty();
  };
  long long x = 0, y = 0;
  if (integer(a, &x) && integer(b, &y)) return x == y;
  const auto number = [](const std::string& t, double* out) {
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), *out);
    return ec == std::errc() && ptr == t.data() + t.size() && !t.empty();
  };
  double u = 0, v = 0;
  return number(a, &u) && number(b, &v) && std::fabs(u - v) <= FLT_EPSILON;
}

int32_t switch_value(NodeContext& ctx, int32_t param) {
  const int32_t slot = ctx.params()[param];
  return slot >= 0 ? ctx.engine().blackboard()[slot] : ctx.params()[param + 1];
}

Step switch_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t cases = ctx.child_count() - 1;
  int32_t match = cases;
  const int32_t variable = switch_value(ctx, 0);
  if (variable >= 0) {
    const ValueTable& values = *ctx.engine().tree().values;
    for (int32_t i = 0; i < cases; ++i) {
      const int32_t value = switch_value(ctx, 2 + 2 * i);
      if (value >= 0 && switch_equal(values.at(variable).text, values.at(value).text)) {
        match = i;
        break;
      }
    }
  }
  if (m[0] != 0 && m[0] - 1 != match) ctx.halt_child(m[0] - 1);
  m[1] = match;
  return Step::tick_child(match);
}

Step switch_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  if (child == Status::running) {
    m[0] = m[1] + 1;
    return finish(Status::running);
  }
  if (child != Status::skipped) ctx.halt_children();
  m[0] = 0;
  return finish(child);
}

void switch_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
  ctx.halt_children();
}

NodeKind control(std::string name, std::string description) {
  NodeKind kind;
  kind.name = std::move(name);
  kind.category = NodeCategory::control;
  kind.min_children = 1;
  kind.max_children = -1;
  kind.traits.marks_running_on_tick = true;
  kind.description = std::move(description);
  return kind;
}

// The four functions of a simulated control, each of its own type.
void set_behaviour(NodeKind& kind, void (*configure)(ConfigureContext&), Step (*tick)(NodeContext&),
                   Step (*resume)(NodeContext&, Status), void (*halt)(NodeContext&)) {
  kind.set_behaviour(configure, tick, resume, halt);
}

template <int32_t Flags>
NodeKind sequence_like(std::string name, std::string description) {
  NodeKind kind = control(std::move(name), std::move(description));
  kind.traits.result = (Flags & kFallback) ? ResultRule::fallback : ResultRule::sequence;
  kind.traits.memory = (Flags & kMemory) != 0;
  kind.traits.may_return_running = (Flags & kAsync) != 0;
  if (Flags & kAsync) kind.formats.v3 = false;
  set_behaviour(kind, configure_three_slots, seq_tick<Flags>, seq_resume<Flags>, seq_halt<Flags>);
  return kind;
}

template <bool Fallback>
NodeKind reactive(std::string name, std::string description) {
  NodeKind kind = control(std::move(name), std::move(description));
  kind.traits.result = Fallback ? ResultRule::fallback : ResultRule::sequence;
  kind.traits.reactive = true;
  set_behaviour(kind, Fallback ? configure_two_slots : configure_reactive_sequence,
                reactive_tick<Fallback>, reactive_resume<Fallback>, reactive_halt);
  return kind;
}

PortSpec threshold_port(std::string name, std::string default_value, std::string description) {
  return {.name = std::move(name),
          .type = PortType::integer,
          .direction = PortDirection::input,
          .required = false,
          .default_value = std::move(default_value),
          .description = std::move(description)};
}

// Switch2 ... Switch6.
void register_switch_nodes(NodeKindRegistry& registry) {
  // Switch2..Switch6: `variable`, case_1..case_N, exactly N+1 children (the last the default).
  for (int cases = 2; cases <= 6; ++cases) {
    NodeKind switch_node = control(
        fmt::format("Switch{}", cases),
        fmt::format("ticks the child of the first case_i equal to `variable`, else child {}",
                    cases + 1));
    switch_node.min_children = switch_node.max_children = cases + 1;
    switch_node.ports.push_back({.name = "variable",
                                 .type = PortType::text,
                                 .direction = PortDirection::input,
                                 .required = true,
                                 .default_value = "",
                                 .description = "the value compared with the cases"});
    for (int i = 1; i <= cases; ++i)
      switch_node.ports.push_back({.name = fmt::format("case_{}", i),
                                   .type = PortType::text,
                                   .direction = PortDirection::input,
                                   .required = false,
                                   .default_value = "",
                                   .description = fmt::format("the value of child {}", i)});
    switch_node.traits.marks_running_on_tick = false;
    set_behaviour(switch_node, configure_switch, switch_tick, switch_resume, switch_halt);
    registry.add(switch_node);
  }
}

}  // namespace

void register_control_nodes(NodeKindRegistry& registry) {
  registry.add(sequence_like<0>("Sequence", "ticks children in order until one fails"));
  NodeKind with_memory = sequence_like<kMemory>(
      "SequenceWithMemory", "a Sequence that resumes at the failed child instead of restarting");
  with_memory.formats.v3_names = {{"SequenceStar", "`SequenceStar` is the format-3 name", true}};
  registry.add(with_memory);
  registry.add(sequence_like<kAsync>(
      "AsyncSequence", "a Sequence that yields (RUNNING) after each synchronous child"));
  registry.add(sequence_like<kFallback>("Fallback", "ticks children in order until one succeeds"));
  registry.add(sequence_like<kFallback | kAsync>(
      "AsyncFallback", "a Fallback that yields (RUNNING) after each synchronous child"));
  registry.add(reactive<false>("ReactiveSequence",
                               "a Sequence that re-ticks its children from the first every tick"));
  registry.add(reactive<true>("ReactiveFallback",
                              "a Fallback that re-ticks its children from the first every tick"));

  NodeKind parallel = control("Parallel", "ticks all children; thresholds decide the result");
  parallel.ports = {
      threshold_port("success_count", "-1",
                     "successes needed (negative: relative to the child count)"),
      threshold_port("failure_count", "1",
                     "failures that make it fail (negative: relative to the child count)")};
  set_behaviour(parallel, configure_parallel, parallel_tick, parallel_resume, parallel_halt);
  registry.add(parallel);

  NodeKind parallel_all = control("ParallelAll", "ticks all children until all have finished");
  parallel_all.ports = {threshold_port(
      "max_failures", "1", "failures that make it fail (negative: relative to the child count)")};
  parallel_all.formats.v3 = false;
  set_behaviour(parallel_all, configure_parallel_all, parallel_all_tick, parallel_all_resume,
                parallel_halt);
  registry.add(parallel_all);

  NodeKind if_then_else = control("IfThenElse", "if child 1 succeeds tick child 2, else child 3");
  if_then_else.min_children = 2;
  if_then_else.max_children = 3;
  set_behaviour(if_then_else, configure_one_slot, if_then_else_tick, if_then_else_resume,
                if_then_else_halt);
  registry.add(if_then_else);

  NodeKind while_do_else =
      control("WhileDoElse", "a reactive IfThenElse: the condition is re-checked every tick");
  while_do_else.min_children = 2;
  while_do_else.max_children = 3;
  set_behaviour(while_do_else, configure_one_slot, while_do_else_tick, while_do_else_resume,
                while_do_else_halt);
  registry.add(while_do_else);

  NodeKind try_catch =
      control("TryCatch",
              "ticks its children but the last like a Sequence; if one fails, ticks "
              "the last (the catch) and returns FAILURE");
  try_catch.min_children = 2;
  try_catch.ports = {{.name = "catch_on_halt",
                      .type = PortType::boolean,
                      .direction = PortDirection::input,
                      .required = false,
                      .default_value = "false",
                      .description = "also run the catch child when halted"}};
  try_catch.formats.v3 = false;
  set_behaviour(try_catch, configure_try_catch, try_catch_tick, try_catch_resume, try_catch_halt);
  registry.add(try_catch);

  register_switch_nodes(registry);
}

}  // namespace btcheck::sim
