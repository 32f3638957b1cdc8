// Decorator node kinds with BehaviorTree.CPP 4.10's tick and halt behaviour, as resumable state
// machines (see controls.cpp), and the SubTree node that SubTree expansion compiles to.
#include <algorithm>
#include <charconv>
#include <climits>
#include <optional>

#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

Step finish(Status s) {
  return Step::finish(s);
}
bool completed(Status s) {
  return s == Status::success || s == Status::failure;
}
constexpr int32_t kIdle = static_cast<int32_t>(Status::idle);

Step tick_only_child(NodeContext&) {
  return Step::tick_child(0);
}
void halt_child(NodeContext& ctx) {
  ctx.halt_child(0);
}

// Inverter, ForceSuccess, ForceFailure: map a completed child's result, reset the child.
template <Status OnSuccess, Status OnFailure>
Step map_resume(NodeContext& ctx, Status child) {
  if (child == Status::success) {
    ctx.halt_child(0);
    return finish(OnSuccess);
  }
  if (child == Status::failure) {
    ctx.halt_child(0);
    return finish(OnFailure);
  }
  return finish(child);  // RUNNING, SKIPPED
}

// SubTree: passes its child's status through.
Step subtree_resume(NodeContext& ctx, Status child) {
  if (completed(child)) ctx.halt_child(0);
  return finish(child);
}

// KeepRunningUntilFailure: a success becomes RUNNING (and the child starts over).
Step keep_running_resume(NodeContext& ctx, Status child) {
  if (child == Status::failure) {
    ctx.halt_child(0);
    return finish(Status::failure);
  }
  if (child == Status::success) {
    ctx.halt_child(0);
    return finish(Status::running);
  }
  return finish(Status::running);  // RUNNING; SKIPPED also leaves it RUNNING (its own status)
}

// Repeat (params [num_cycles]) and RetryUntilSuccessful (params [num_attempts]).
// Slots: [0] cycles / attempts done, [1] child's status before this tick.
template <bool Retry>
bool loop_goes_on(NodeContext& ctx) {
  const int32_t limit = ctx.params()[0];
  return ctx.slots()[0] < limit || limit == -1;
}

template <bool Retry>
Step loop_next(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (loop_goes_on<Retry>(ctx)) {
    m[1] = static_cast<int32_t>(ctx.child_status(0));
    return Step::tick_child(0);
  }
  m[0] = 0;
  m[1] = 0;
  return finish(Retry ? Status::failure : Status::success);
}

template <bool Retry>
Step loop_tick(NodeContext& ctx) {
  return loop_next<Retry>(ctx);
}

template <bool Retry>
Step loop_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  const int32_t previous = m[1];
  m[1] = 0;
  constexpr Status again = Retry ? Status::failure : Status::success;  // counts a cycle
  constexpr Status done = Retry ? Status::success : Status::failure;   // ends the loop
  if (child == again) {
    // With -1 (forever) the count is never compared; not counting keeps a loop's
    // configuration finite, so the explorer sees it repeat.
    if (ctx.params()[0] != -1) ++m[0];
    ctx.halt_child(0);
    if (previous == kIdle && loop_goes_on<Retry>(ctx)) {
      ctx.wake_up();
      return finish(Status::running);
    }
    return loop_next<Retry>(ctx);
  }
  if (child == done) {
    m[0] = 0;
    ctx.halt_child(0);
    return finish(done);
  }
  if (child == Status::skipped) ctx.halt_child(0);  // the counter is kept
  return finish(child);
}

void loop_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
  ctx.halt_child(0);
}

template <bool Retry>
void configure_loop(ConfigureContext& ctx) {
  const char* port = Retry ? "num_attempts" : "num_cycles";
  const int64_t n = ctx.integer_port(port);
  if (n < -1 || n > (int64_t{1} << 30))
    ctx.fail(ctx.port_location(port),
             fmt::format("`{}` must be -1 (forever) or between 0 and 2^30, got {}", port, n));
  ctx.set_params({static_cast<int32_t>(n)});
  ctx.declare_slots(2);
}

// RunOnce (params [then_skip]). Slots: [0] already ticked, [1] the status it returned.
void configure_run_once(ConfigureContext& ctx) {
  ctx.set_params({ctx.boolean_port("then_skip") ? 1 : 0});
  ctx.declare_slots(2);
}

Step run_once_tick(NodeContext& ctx) {
  const int32_t* m = ctx.slots();
  if (m[0]) return finish(ctx.params()[0] ? Status::skipped : static_cast<Status>(m[1]));
  ctx.set_running();  // only the first run marks it RUNNING
  return Step::tick_child(0);
}

Step run_once_resume(NodeContext& ctx, Status child) {
  if (completed(child)) {
    int32_t* m = ctx.slots();
    m[0] = 1;
    m[1] = static_cast<int32_t>(child);
    ctx.halt_child(0);
  }
  return finish(child);
}

// Timeout (params [ticks]). Slots: [0] started, [1] ticks left (timer).
// BT.CPP's timer halts a still-running child when it fires; in simulated time the deadline
// is checked when the node is ticked: past it, a RUNNING child is halted and the node fails.
// Timeout and Delay share their memory layout, their reset on completion and their halt.
template <const char* Port>
void configure_timer_decorator(ConfigureContext& ctx) {
  ctx.set_params({ctx.duration_port_ticks(Port)});
  ctx.declare_slots(2, {1});
}
constexpr char kMsec[] = "msec";
constexpr char kDelayMsec[] = "delay_msec";

Step timeout_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (!m[0]) {
    m[0] = 1;
    m[1] = ctx.params()[0];
  } else if (ctx.params()[0] > 0 && m[1] == 0 && ctx.child_status(0) == Status::running) {
    ctx.halt_child(0);
    m[0] = 0;
    return finish(Status::failure);
  }
  return Step::tick_child(0);
}

Step timer_decorator_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  if (completed(child)) {
    m[0] = 0;
    m[1] = 0;
    ctx.halt_child(0);
  }
  return finish(child);
}

void timer_decorator_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
  ctx.halt_child(0);
}

// Delay (params [ticks]). Slots: [0] started, [1] ticks left (timer).

// The first tick of an activation always returns RUNNING (with delay_msec=0 BT.CPP's timer
// fires at once and its wake-up re-ticks within the same tickOnce).
Step delay_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (!m[0]) {
    m[0] = 1;
    m[1] = ctx.params()[0];
    if (m[1] == 0) ctx.wake_up();
    return finish(Status::running);
  }
  if (m[1] > 0) return finish(Status::running);
  return Step::tick_child(0);
}

// ---- LoopInt, LoopDouble, LoopString, LoopBool (loop_node.h, LoopNode<T>::tick) ----
// Params: [value slot or -1, if_empty status, n, the n elements' value ids]. Slots: [0]
// child_running_, [1] the next element of the node's copy of the queue. Only a literal queue
// ("1;2;3", split at `;`, each part converted as BT.CPP's convertFromString<T>) is simulated.
enum class LoopType { integer, real, text, boolean };

template <LoopType Type>
void configure_loop(ConfigureContext& ctx) {
  const std::string* queue = ctx.port("queue");
  if (const std::string key = ConfigureContext::blackboard_key(*queue); !key.empty())
    ctx.fail(ctx.port_location("queue"),
             fmt::format("`{}`: a queue read from the blackboard entry `{}` is not simulated "
                         "(the entry would hold a std::deque); write the elements, e.g. "
                         "queue=\"1;2;3\"",
                         ctx.kind().name, key));
  std::vector<int32_t> params;
  const std::string* value = ctx.port("value");
  if (value) {
    const std::string key = ConfigureContext::blackboard_key(*value);
    if (key.empty())
      ctx.fail(ctx.port_location("value"),
               fmt::format("output port `value` of `{}` must name a blackboard entry, e.g. "
                           "value=\"{{{}}}\"",
                           ctx.kind().name, *value));
    params.push_back(ctx.blackboard_slot(key));
  } else {
    params.push_back(-1);
  }
  params.push_back(static_cast<int32_t>(ctx.status_port("if_empty")));
  std::vector<int32_t> elements;
  std::size_t start = 0;
  while (!queue->empty() && start <= queue->size()) {
    const std::size_t end = std::min(queue->find(';', start), queue->size());
    const std::string part = queue->substr(start, end - start);
    start = end + 1;
    ScriptValue element;
    const auto bad = [&](const char* what) {
      ctx.fail(ctx.port_location("queue"),
               fmt::format("`{}`: element `{}` of `queue` is not {}", ctx.kind().name, part, what));
    };
    if constexpr (Type == LoopType::integer) {
      int64_t v = 0;
      const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
      if (ec != std::errc() || ptr != part.data() + part.size() || v < INT32_MIN || v > INT32_MAX)
        bad("an int");
      element = ScriptValue::of_integer(v);
    } else if constexpr (Type == LoopType::real) {
      double v = 0;
      const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
      if (ec != std::errc() || ptr != part.data() + part.size() || part.empty()) bad("a number");
      element = ScriptValue::of_real(v);
    } else if constexpr (Type == LoopType::boolean) {
      const std::optional<bool> v = tree::parse_btcpp_bool(part);
      if (!v) bad("true or false");
      element = ScriptValue::of_integer(*v ? 1 : 0);
    } else {
      element = ScriptValue::of_string(part);
    }
    elements.push_back(ctx.typed_value_id(element));
  }
  params.push_back(static_cast<int32_t>(elements.size()));
  params.insert(params.end(), elements.begin(), elements.end());
  ctx.set_params(std::move(params));
  ctx.declare_slots(2);
}

Step queue_loop_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t* p = ctx.params();
  if (ctx.status() == Status::idle) {  // a fresh copy of the queue
    m[0] = 0;
    m[1] = 0;
  }
  bool popped = false;
  if (!m[0] && m[1] < p[2]) {
    if (p[0] >= 0) ctx.engine().write_entry(p[0], p[3 + m[1]]);
    ++m[1];
    popped = true;
  }
  if (!popped && !m[0]) return finish(static_cast<Status>(p[1]));
  if (ctx.status() == Status::idle) ctx.set_running();
  return Step::tick_child(0);
}

Step queue_loop_resume(NodeContext& ctx, Status child) {
  ctx.slots()[0] = child == Status::running ? 1 : 0;
  if (completed(child)) ctx.halt_child(0);
  return finish(child == Status::failure ? Status::failure : Status::running);
}

void queue_loop_halt(NodeContext& ctx) {
  ctx.halt_child(0);
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
}

NodeKind decorator(std::string name, Step (*resume)(NodeContext&, Status),
                   std::string description) {
  NodeKind kind;
  kind.name = std::move(name);
  kind.category = NodeCategory::decorator;
  kind.min_children = 1;
  kind.max_children = 1;
  kind.traits.marks_running_on_tick = true;
  kind.tick = tick_only_child;
  kind.resume = resume;
  kind.halt = halt_child;
  kind.description = std::move(description);
  return kind;
}

PortSpec input_port(std::string name, PortType type, bool required, std::string default_value,
                    std::string description) {
  return {.name = std::move(name),
          .type = type,
          .direction = PortDirection::input,
          .required = required,
          .default_value = std::move(default_value),
          .description = std::move(description)};
}

// A decorator of BT.CPP that the verifier checks but the simulator does not run.
NodeKind unsimulated_decorator(std::string name, std::string description,
                               std::vector<PortSpec> ports) {
  NodeKind kind;
  kind.name = std::move(name);
  kind.category = NodeCategory::decorator;
  kind.min_children = 1;
  kind.max_children = 1;
  kind.description = std::move(description);
  kind.ports = std::move(ports);
  kind.formats.v3 = false;
  return kind;
}

void register_unsimulated_decorators(NodeKindRegistry& registry) {
  // Format 3 only (docs/bt-semantics.md section 5: not registered in 4.10).
  for (const char* type : {"Int", "Double", "String", "Bool"}) {
    NodeKind check = unsimulated_decorator(
        fmt::format("BlackboardCheck{}", type),
        "ticks its child when `value_A` equals `value_B`, else returns `return_on_mismatch`",
        {input_port("value_A", PortType::text, true, "", "the first value"),
         input_port("value_B", PortType::text, true, "", "the second value"),
         input_port("return_on_mismatch", PortType::status, false, "",
                    "the status when they differ")});
    check.formats = {.v3 = true,
                     .v4 = false,
                     .v3_names = {},
                     .v4_instead = "Precondition",
                     .why_not_v4 = "the BlackboardCheck nodes were removed in BT.CPP 4"};
    registry.add(check);
  }
}

}  // namespace

void register_decorator_nodes(NodeKindRegistry& registry) {
  NodeKind inverter = decorator("Inverter", map_resume<Status::failure, Status::success>,
                                "swaps SUCCESS and FAILURE");
  inverter.traits.result = ResultRule::inverts_child;
  registry.add(inverter);
  NodeKind force_success = decorator("ForceSuccess", map_resume<Status::success, Status::success>,
                                     "a finished child's result becomes SUCCESS");
  force_success.traits.result = ResultRule::always_success;
  registry.add(force_success);
  NodeKind force_failure = decorator("ForceFailure", map_resume<Status::failure, Status::failure>,
                                     "a finished child's result becomes FAILURE");
  force_failure.traits.result = ResultRule::always_failure;
  registry.add(force_failure);
  NodeKind keep_running = decorator("KeepRunningUntilFailure", keep_running_resume,
                                    "RUNNING while the child succeeds; FAILURE when it fails");
  keep_running.traits.may_return_running = true;
  registry.add(keep_running);

  // Written without children: the compiler expands the tree it names as its one child.
  NodeKind subtree = decorator("SubTree", subtree_resume, "runs another BehaviorTree");
  subtree.category = NodeCategory::subtree;
  subtree.min_children = subtree.max_children = 0;
  subtree.formats.v3_names = {
      {"SubTreePlus", "`SubTreePlus` is the format-3 name (use `_autoremap`)", true}};
  registry.add(subtree);

  NodeKind repeat = decorator("Repeat", loop_resume<false>,
                              "repeats a successful child `num_cycles` times (-1: forever)");
  repeat.ports = {input_port("num_cycles", PortType::integer, true, "", "cycles (-1: forever)")};
  repeat.configure = configure_loop<false>;
  repeat.tick = loop_tick<false>;
  repeat.halt = loop_halt;
  registry.add(repeat);

  NodeKind retry = decorator("RetryUntilSuccessful", loop_resume<true>,
                             "ticks a failing child again, up to `num_attempts` times");
  retry.ports = {input_port("num_attempts", PortType::integer, true, "", "attempts (-1: forever)")};
  // Format 3 registered the typo besides the correct name, which its writer keeps.
  retry.formats.v3_names = {{"RetryUntilSuccesful",
                             "`RetryUntilSuccesful` is format 3's misspelt name; BT.CPP 4 "
                             "registers only the correct spelling",
                             false}};
  retry.configure = configure_loop<true>;
  retry.tick = loop_tick<true>;
  retry.halt = loop_halt;
  registry.add(retry);

  NodeKind run_once = decorator("RunOnce", run_once_resume,
                                "ticks its child until it finishes once, then returns SKIPPED (or "
                                "the same result, with then_skip=false)");
  run_once.ports = {input_port("then_skip", PortType::boolean, false, "true",
                               "after the first run: SKIPPED (true) or the first result (false)")};
  run_once.formats.v3 = false;
  run_once.configure = configure_run_once;
  run_once.traits.marks_running_on_tick = false;
  run_once.tick = run_once_tick;
  registry.add(run_once);

  NodeKind timeout = decorator("Timeout", timer_decorator_resume,
                               "halts a child still RUNNING after `msec` and fails");
  timeout.ports = {
      input_port("msec", PortType::unsigned_integer, true, "", "milliseconds allowed")};
  timeout.configure = configure_timer_decorator<kMsec>;
  timeout.tick = timeout_tick;
  timeout.halt = timer_decorator_halt;
  registry.add(timeout);

  NodeKind delay =
      decorator("Delay", timer_decorator_resume, "waits `delay_msec`, then ticks its child");
  delay.ports = {
      input_port("delay_msec", PortType::unsigned_integer, true, "", "milliseconds to wait")};
  delay.traits.may_return_running = true;
  delay.configure = configure_timer_decorator<kDelayMsec>;
  delay.tick = delay_tick;
  delay.halt = timer_decorator_halt;
  registry.add(delay);

  const auto loop = [&](const char* type, void (*configure)(ConfigureContext&)) {
    NodeKind kind;
    kind.name = fmt::format("Loop{}", type);
    kind.category = NodeCategory::decorator;
    kind.min_children = 1;
    kind.max_children = 1;
    kind.description = "pops each element of `queue` into `value` and ticks its child with it";
    kind.ports = {input_port("queue", PortType::text, true, "", "the elements, separated by `;`"),
                  input_port("if_empty", PortType::status, false, "SUCCESS",
                             "the status once the queue is empty"),
                  {.name = "value",
                   .type = PortType::text,
                   .direction = PortDirection::output,
                   .required = false,
                   .default_value = "",
                   .description = "the current element"}};
    kind.formats.v3 = false;
    kind.traits.may_return_running = true;
    kind.set_behaviour(configure, queue_loop_tick, queue_loop_resume, queue_loop_halt);
    registry.add(std::move(kind));
  };
  loop("Int", configure_loop<LoopType::integer>);
  loop("Double", configure_loop<LoopType::real>);
  loop("String", configure_loop<LoopType::text>);
  loop("Bool", configure_loop<LoopType::boolean>);
  register_unsimulated_decorators(registry);
}

}  // namespace btcheck::sim
