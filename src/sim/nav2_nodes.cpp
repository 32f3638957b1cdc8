// Nav2's control and decorator nodes (nav2_behavior_tree's plugins), with the tick and halt
// behaviour of their sources as docs/bt-semantics.md section 8 states it node by node, as
// resumable state machines (see controls.cpp). Time is the simulated clock; distance is a
// simulated odometry counter: the robot is taken to drive at kSimulatedSpeed while the tree
// runs, so a distance is a duration (docs/nav2.md says why).
#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {
namespace {

// Metres per second of simulated time: the simulated odometry counter.
constexpr double kSimulatedSpeed = 0.25;

Step finish(Status s) {
  return Step::finish(s);
}

bool active(Status s) {
  return s != Status::idle && s != Status::skipped;
}

// A double port (BT.CPP's convertFromString<double>), as a literal.
double number_port(ConfigureContext& ctx, const std::string& name) {
  const std::string* text = ctx.port(name);
  if (!text) ctx.fail(ctx.node().where, fmt::format("`{}` needs port `{}`", ctx.kind().name, name));
  if (!ConfigureContext::blackboard_key(*text).empty())
    ctx.fail(ctx.port_location(name),
             fmt::format("port `{}` of `{}` reads the blackboard ({}); the simulator needs a "
                         "literal here",
                         name, ctx.kind().name, *text));
  double value = 0;
  const char* begin = text->data();
  const char* end = begin + text->size();
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    ctx.fail(ctx.port_location(name), fmt::format("port `{}` of `{}` must be a number, got `{}`",
                                                  name, ctx.kind().name, *text));
  return value;
}

// Seconds of simulated time as clock ticks, rounded up (at most 2^30).
int32_t ticks_of_seconds(ConfigureContext& ctx, double seconds) {
  const double ms = std::ceil(seconds * 1000.0);
  return ctx.ticks_of_ms(static_cast<int64_t>(std::min(ms, double(int64_t{1} << 40))));
}

PortSpec number(std::string name, std::string default_value, std::string description) {
  return {.name = std::move(name),
          .type = PortType::number,
          .direction = PortDirection::input,
          .required = false,
          .default_value = std::move(default_value),
          .description = std::move(description)};
}

PortSpec text_port(std::string name, std::string default_value, std::string description,
                   PortDirection direction = PortDirection::input) {
  return {.name = std::move(name),
          .type = PortType::text,
          .direction = direction,
          .required = false,
          .default_value = std::move(default_value),
          .description = std::move(description)};
}

// The blackboard slot a port names ("{goal}"), or -1 for a literal or a missing port.
int32_t slot_of_port(ConfigureContext& ctx, const std::string& name) {
  const std::string* text = ctx.port(name);
  if (!text) return -1;
  const std::string key = ConfigureContext::blackboard_key(*text);
  return key.empty() ? -1 : ctx.blackboard_slot(key);
}

int32_t entry(NodeContext& ctx, int32_t slot) {
  return slot < 0 ? -1 : ctx.engine().blackboard()[slot];
}

// ---- PipelineSequence (pipeline_sequence.cpp, PipelineSequence::tick) ----
// Slots: [0] the child being ticked, [1] last_child_ticked_. Nav2's halt() does not reset
// last_child_ticked_, and neither does this one.
Step pipeline_tick(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  return Step::tick_child(0);
}

Step pipeline_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  switch (child) {
    case Status::failure:
      ctx.halt_children();
      m[0] = 0;
      m[1] = 0;
      return finish(Status::failure);
    case Status::running:
      if (m[0] >= m[1]) {
        m[1] = m[0];
        m[0] = 0;
        return finish(Status::running);
      }
      break;
    case Status::success:
      break;
    default:
      ctx.report("PipelineSequence: a child returned SKIPPED; Nav2 throws \"Invalid node status\"");
      return Step::abort();
  }
  if (++m[0] < ctx.child_count()) return Step::tick_child(m[0]);
  ctx.halt_children();
  m[0] = 0;
  m[1] = 0;
  return finish(Status::success);
}

void pipeline_halt(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.halt_children();
}

// ---- RecoveryNode (recovery_node.cpp, RecoveryNode::tick) ----
// Params: [number_of_retries]. Slots: [0] current_child_idx_, [1] retry_count_.
void recovery_reset(NodeContext& ctx) {
  ctx.slots()[0] = 0;
  ctx.slots()[1] = 0;
  ctx.halt_children();
}

Step recovery_next(NodeContext& ctx) {
  const int32_t* m = ctx.slots();
  if (m[0] < 2 && m[1] <= ctx.params()[0]) return Step::tick_child(m[0]);
  recovery_reset(ctx);
  return finish(Status::failure);
}

Step recovery_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  if (child == Status::running) return finish(Status::running);
  if (child != Status::success && child != Status::failure) {
    ctx.report(
        "RecoveryNode: a child returned SKIPPED; Nav2 throws \"A child node must never "
        "return IDLE\"");
    return Step::abort();
  }
  if (m[0] == 0) {
    if (child == Status::success) {
      recovery_reset(ctx);
      return finish(Status::success);
    }
    if (m[1] >= ctx.params()[0]) {
      recovery_reset(ctx);
      return finish(Status::failure);
    }
    ctx.halt_child(0);
    m[0] = 1;
    return recovery_next(ctx);
  }
  if (child == Status::failure) {
    recovery_reset(ctx);
    return finish(Status::failure);
  }
  ctx.halt_child(1);
  ++m[1];
  m[0] = 0;
  return recovery_next(ctx);
}

void configure_recovery(ConfigureContext& ctx) {
  const int64_t n = ctx.integer_port("number_of_retries");
  if (n < 0 || n > (int64_t{1} << 30))
    ctx.fail(ctx.port_location("number_of_retries"),
             fmt::format("`number_of_retries` must be between 0 and 2^30, got {}", n));
  ctx.set_params({static_cast<int32_t>(n)});
  ctx.declare_slots(2);
}

// ---- RoundRobin (round_robin_node.cpp, RoundRobinNode::tick) ----
// Slots: [0] current_child_idx_, [1] num_failed_children_.
Step round_robin_tick(NodeContext& ctx) {
  const int32_t* m = ctx.slots();
  if (m[1] < ctx.child_count()) return Step::tick_child(m[0]);
  recovery_reset(ctx);  // the same reset: both counters and the children
  return finish(Status::failure);
}

Step round_robin_resume(NodeContext& ctx, Status child) {
  int32_t* m = ctx.slots();
  const int32_t n = ctx.child_count();
  if (child == Status::running) return finish(Status::running);
  if (child != Status::success && child != Status::failure) {
    ctx.report(
        "RoundRobin: a child returned SKIPPED; Nav2 throws \"Invalid status return from "
        "BT node\"");
    return Step::abort();
  }
  m[0] = (m[0] + 1) % n;
  if (child == Status::success) {
    m[1] = 0;
    ctx.halt_children();
    return finish(Status::success);
  }
  ++m[1];
  return round_robin_tick(ctx);
}

void configure_two_slots(ConfigureContext& ctx) {
  ctx.declare_slots(2);
}

// ---- RateController, DistanceController (rate_controller.cpp, distance_controller.cpp) ----
// Params: [period in ticks]. Slots: [0] first_time_, [1] ticks until the period has passed
// (a timer). Both return their own status, RUNNING, while they wait.
template <bool Distance>
void configure_periodic(ConfigureContext& ctx) {
  const double value = number_port(ctx, Distance ? "distance" : "hz");
  if (Distance ? value < 0 : value <= 0)
    ctx.fail(ctx.port_location(Distance ? "distance" : "hz"),
             Distance ? "`distance` must not be negative" : "`hz` must be more than 0");
  const double seconds = Distance ? value / kSimulatedSpeed : 1.0 / value;
  ctx.set_params({ticks_of_seconds(ctx, seconds)});
  ctx.declare_slots(2, {1});
}

template <bool Distance>
Step periodic_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const Status own = ctx.status();
  if (Distance ? !active(own) : own == Status::idle) {
    m[0] = 1;
    m[1] = ctx.params()[0];
  }
  if (m[0] || ctx.child_status(0) == Status::running || m[1] == 0) {
    m[0] = 0;
    return Step::tick_child(0);
  }
  return finish(Status::running);
}

template <bool Distance>
Step periodic_resume(NodeContext& ctx, Status child) {
  switch (child) {
    case Status::running:
      return finish(Status::running);
    case Status::success:
      ctx.slots()[1] = ctx.params()[0];  // the period starts again
      return finish(Status::success);
    case Status::skipped:
      return finish(Distance ? Status::skipped : Status::failure);
    default:
      return finish(Status::failure);
  }
}

void reset_slots_and_halt(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  std::fill(m, m + ctx.engine().compiled(ctx.node()).slot_count, 0);
  ctx.halt_child(0);
}

// A completed child's result, as the goal- and speed-driven controllers return it.
Step pass_or_fail(NodeContext&, Status child) {
  if (child == Status::running || child == Status::success) return finish(child);
  return finish(Status::failure);
}

// ---- SpeedController (speed_controller.cpp, SpeedController::tick and updatePeriod) ----
// Params: [first period, period at the simulated speed, slot of `goal`, slot of `goals`].
// Slots: [0] first_tick_, [1] timer, [2] goal seen, [3] goals seen, [4] current period.
void configure_speed(ConfigureContext& ctx) {
  const double min_rate = number_port(ctx, "min_rate");
  const double max_rate = number_port(ctx, "max_rate");
  const double min_speed = number_port(ctx, "min_speed");
  const double max_speed = number_port(ctx, "max_speed");
  if (min_rate <= 0.0 || max_rate <= 0.0)
    ctx.fail(ctx.node().where,
             "SpeedController: min_rate and max_rate must be more than 0 "
             "(Nav2 throws \"SpeedController node cannot have rate <= 0.0\")");
  double fraction =
      max_speed == min_speed ? 1.0 : (kSimulatedSpeed - min_speed) / (max_speed - min_speed);
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double rate = min_rate + (max_rate - min_rate) * fraction;
  ctx.set_params({ticks_of_seconds(ctx, 1.0 / max_rate), ticks_of_seconds(ctx, 1.0 / rate),
                  slot_of_port(ctx, "goal"), slot_of_port(ctx, "goals")});
  ctx.declare_slots(5, {1});
}

Step speed_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t* p = ctx.params();
  const int32_t goal = entry(ctx, p[2]), goals = entry(ctx, p[3]);
  if (ctx.status() == Status::idle || goal != m[2] || goals != m[3]) {
    m[2] = goal;
    m[3] = goals;
    m[4] = p[0];
    m[1] = p[0];
    m[0] = 1;
  }
  const bool expired = m[1] == 0;
  if (m[0] || ctx.child_status(0) == Status::running || expired) {
    m[0] = 0;
    if (expired) {
      m[4] = p[1];
      m[1] = p[1];
    }
    return Step::tick_child(0);
  }
  return finish(Status::running);
}

// ---- GoalUpdatedController (goal_updated_controller.cpp) ----
// Params: [slot of `goal`, slot of `goals`]. Slots: [0] goal seen, [1] goals seen,
// [2] goal_was_updated_.
void configure_goal_updated_controller(ConfigureContext& ctx) {
  ctx.set_params({slot_of_port(ctx, "goal"), slot_of_port(ctx, "goals")});
  ctx.declare_slots(3);
}

Step goal_updated_controller_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t goal = entry(ctx, ctx.params()[0]), goals = entry(ctx, ctx.params()[1]);
  if (ctx.status() == Status::idle || goal != m[0] || goals != m[1]) {
    m[0] = goal;
    m[1] = goals;
    m[2] = 1;
  }
  if (ctx.child_status(0) == Status::running || m[2]) {
    m[2] = 0;
    return Step::tick_child(0);
  }
  return finish(Status::running);
}

// ---- GoalUpdater (goal_updater_node.cpp, GoalUpdater::tick) ----
// Params: [input_goal slot, its literal value, output_goal slot, input_goals slot, its literal,
// output_goals slot]. No goal arrives on the goal_update topic in simulation, so the outputs
// get the inputs.
void configure_goal_updater(ConfigureContext& ctx) {
  std::vector<int32_t> params;
  for (const auto& [in, out] :
       {std::pair{"input_goal", "output_goal"}, std::pair{"input_goals", "output_goals"}}) {
    const std::string* text = ctx.port(in);
    const int32_t slot = slot_of_port(ctx, in);
    params.push_back(slot);
    params.push_back(text && slot < 0 ? ctx.value_id(*text) : -1);
    params.push_back(slot_of_port(ctx, out));
  }
  ctx.set_params(std::move(params));
}

Step goal_updater_tick(NodeContext& ctx) {
  const int32_t* p = ctx.params();
  int32_t* bb = ctx.engine().blackboard();
  for (int i = 0; i < 6; i += 3)
    if (p[i + 2] >= 0) ctx.engine().write_entry(p[i + 2], p[i] >= 0 ? bb[p[i]] : p[i + 1]);
  return Step::tick_child(0);
}

Step pass_child(NodeContext&, Status child) {
  return finish(child);
}

void halt_only_child(NodeContext& ctx) {
  ctx.halt_child(0);
}

// ---- SingleTrigger (single_trigger_node.cpp, SingleTrigger::tick) ----
// Slots: [0] the child has completed once in this activation.
Step single_trigger_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  if (!active(ctx.status())) m[0] = 0;
  if (!m[0]) return Step::tick_child(0);
  return finish(Status::failure);
}

Step single_trigger_resume(NodeContext& ctx, Status child) {
  if (child == Status::success || child == Status::failure) ctx.slots()[0] = 1;
  return finish(child);
}

void configure_one_slot(ConfigureContext& ctx) {
  ctx.declare_slots(1);
}

// ---- PathExpiringTimer (path_expiring_timer_condition.cpp, a condition) ----
// Params: [period in ticks, slot of `path`]. Slots: [0] ticked before, [1] timer, [2] path
// seen. Nav2 never resets first_time_ (the node has no halt).
void configure_path_expiring_timer(ConfigureContext& ctx) {
  const double seconds = number_port(ctx, "seconds");
  if (seconds < 0) ctx.fail(ctx.port_location("seconds"), "`seconds` must not be negative");
  ctx.set_params({ticks_of_seconds(ctx, seconds), slot_of_port(ctx, "path")});
  ctx.declare_slots(3, {1});
}

Step path_expiring_timer_tick(NodeContext& ctx) {
  int32_t* m = ctx.slots();
  const int32_t* p = ctx.params();
  const int32_t path = entry(ctx, p[1]);
  if (!m[0]) {
    m[0] = 1;
    m[2] = path;
    m[1] = p[0];
    return finish(Status::failure);
  }
  if (path != m[2]) {
    m[2] = path;
    m[1] = p[0];
  }
  if (m[1] > 0) return finish(Status::failure);
  m[1] = p[0];
  return finish(Status::success);
}

// ---- PathLongerOnApproach (path_longer_on_approach.cpp) ----
// Ticks its child only when a new path is longer than the old one near the goal; a simulated
// path has no length, so it is never longer and the node succeeds without its child.
Step path_longer_tick(NodeContext&) {
  return finish(Status::success);
}

void keep_memory(NodeContext&) {}

NodeKind nav2_kind(std::string name, NodeCategory category, std::string description) {
  NodeKind kind;
  kind.name = std::move(name);
  kind.category = category;
  kind.min_children = category == NodeCategory::control ? 1 : category == NodeCategory::decorator;
  kind.max_children = category == NodeCategory::control ? -1 : kind.min_children;
  kind.description = std::move(description);
  kind.traits.marks_running_on_tick = category != NodeCategory::condition;
  return kind;
}

PortSpec goal_port(const char* name, const char* what) {
  return text_port(name, fmt::format("{{{}}}", name), what);
}

}  // namespace

void register_nav2_nodes(NodeKindRegistry& registry) {
  NodeKind pipeline = nav2_kind("PipelineSequence", NodeCategory::control,
                                "Nav2: a Sequence that re-ticks earlier children while a later one "
                                "runs");
  pipeline.traits.result = ResultRule::sequence;
  pipeline.traits.marks_running_on_tick = false;  // its tick() never calls setStatus
  pipeline.set_behaviour(configure_two_slots, pipeline_tick, pipeline_resume, pipeline_halt);
  registry.add(pipeline);

  NodeKind recovery = nav2_kind("RecoveryNode", NodeCategory::control,
                                "Nav2: ticks child 1; when it fails, child 2 (the recovery) and "
                                "child 1 again, up to number_of_retries times");
  recovery.min_children = recovery.max_children = 2;
  recovery.ports = {{.name = "number_of_retries",
                     .type = PortType::integer,
                     .direction = PortDirection::input,
                     .required = false,
                     .default_value = "1",
                     .description = "recoveries before the node fails"}};
  recovery.set_behaviour(configure_recovery, recovery_next, recovery_resume, recovery_reset);
  registry.add(recovery);

  NodeKind round_robin = nav2_kind("RoundRobin", NodeCategory::control,
                                   "Nav2: ticks the next child in turn until one succeeds; fails "
                                   "when all have failed");
  round_robin.ports = {{.name = "wrap_around",
                        .type = PortType::boolean,
                        .direction = PortDirection::input,
                        .required = false,
                        .default_value = "false",
                        .description = "not read: the simulated RoundRobin always wraps"}};
  round_robin.set_behaviour(configure_two_slots, round_robin_tick, round_robin_resume,
                            recovery_reset);
  registry.add(round_robin);

  NodeKind rate = nav2_kind("RateController", NodeCategory::decorator,
                            "Nav2: ticks its child at most hz times a second of simulated time");
  rate.ports = {number("hz", "10.0", "rate of the child's ticks")};
  rate.traits.may_return_running = true;
  rate.set_behaviour(configure_periodic<false>, periodic_tick<false>, periodic_resume<false>,
                     reset_slots_and_halt);
  registry.add(rate);

  NodeKind distance = nav2_kind("DistanceController", NodeCategory::decorator,
                                "Nav2: ticks its child again after each `distance` metres of "
                                "simulated odometry");
  distance.ports = {number("distance", "1.0", "metres between two ticks of the child"),
                    text_port("global_frame", "", "not read by the simulator"),
                    text_port("robot_base_frame", "", "not read by the simulator")};
  distance.traits.may_return_running = true;
  distance.set_behaviour(configure_periodic<true>, periodic_tick<true>, periodic_resume<true>,
                         reset_slots_and_halt);
  registry.add(distance);

  NodeKind speed = nav2_kind("SpeedController", NodeCategory::decorator,
                             "Nav2: ticks its child at a rate set by the robot's simulated "
                             "speed, at once on a new goal");
  speed.ports = {number("min_rate", "0.1", "rate at min_speed (Hz)"),
                 number("max_rate", "1.0", "rate at max_speed (Hz)"),
                 number("min_speed", "0.0", "speed of min_rate (m/s)"),
                 number("max_speed", "0.5", "speed of max_rate (m/s)"),
                 number("filter_duration", "0.3", "older Nav2's odometry filter (s); not read"),
                 goal_port("goal", "the goal it watches"),
                 goal_port("goals", "the goals it watches")};
  speed.traits.may_return_running = true;
  speed.set_behaviour(configure_speed, speed_tick, pass_or_fail, reset_slots_and_halt);
  registry.add(speed);

  NodeKind goal_updated = nav2_kind("GoalUpdatedController", NodeCategory::decorator,
                                    "Nav2: ticks its child the first time and when the goal "
                                    "entry changes");
  goal_updated.ports = {goal_port("goal", "the goal it watches"),
                        goal_port("goals", "the goals it watches")};
  goal_updated.traits.may_return_running = true;
  goal_updated.set_behaviour(configure_goal_updated_controller, goal_updated_controller_tick,
                             pass_or_fail, reset_slots_and_halt);
  registry.add(goal_updated);

  NodeKind goal_updater = nav2_kind("GoalUpdater", NodeCategory::decorator,
                                    "Nav2: copies the goal to output_goal, then ticks its child");
  goal_updater.ports = {text_port("input_goal", "", "the original goal"),
                        text_port("input_goals", "", "the original goals"),
                        {.name = "output_goal",
                         .type = PortType::text,
                         .direction = PortDirection::output,
                         .required = false,
                         .default_value = "",
                         .description = "the goal, updated"},
                        {.name = "output_goals",
                         .type = PortType::text,
                         .direction = PortDirection::output,
                         .required = false,
                         .default_value = "",
                         .description = "the goals, updated"}};
  goal_updater.traits.marks_running_on_tick = false;  // its tick() returns the child's status
  goal_updater.set_behaviour(configure_goal_updater, goal_updater_tick, pass_child,
                             halt_only_child);
  registry.add(goal_updater);

  NodeKind single = nav2_kind("SingleTrigger", NodeCategory::decorator,
                              "Nav2: ticks its child until it completes once, then fails");
  single.set_behaviour(configure_one_slot, single_trigger_tick, single_trigger_resume,
                       halt_only_child);
  registry.add(single);

  NodeKind longer = nav2_kind("PathLongerOnApproach", NodeCategory::decorator,
                              "Nav2: ticks its child when a new path is longer near the goal; "
                              "simulated paths never are, so SUCCESS");
  longer.ports = {text_port("path", "", "the path"),
                  number("prox_len", "3.0", "proximity length (m)"),
                  number("length_factor", "2.0", "how much longer counts")};
  longer.traits.result = ResultRule::always_success;
  longer.traits.marks_running_on_tick = false;
  longer.set_behaviour(nullptr, path_longer_tick, pass_child, halt_only_child);
  registry.add(longer);

  NodeKind expiring = nav2_kind("PathExpiringTimer", NodeCategory::condition,
                                "Nav2: succeeds each time `seconds` pass without a new path");
  expiring.ports = {number("seconds", "1.0", "the period (s)"),
                    text_port("path", "", "the path whose change restarts the timer")};
  expiring.set_behaviour(configure_path_expiring_timer, path_expiring_timer_tick, pass_child,
                         keep_memory);
  registry.add(expiring);
}

}  // namespace btcheck::sim
