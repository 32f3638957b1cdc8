// Step-by-step execution of a compiled tree from one concrete initial state, the way an
// application drives BehaviorTree.CPP: tick_once() is Tree::tickOnce (re-ticks the root while a
// node signalled a wake-up), tick_exactly_once() is Tree::tickExactlyOnce. Time advances one
// tick period after each call. Used by the node-kind tests and for interactive runs.
#pragma once

#include <string>
#include <vector>

#include "btcheck/sim/engine.hpp"

namespace btcheck::sim {

class TickRunner {
 public:
  // `assignment[v]` is the value of enumeration variable v (default: all 0 = false / first).
  explicit TickRunner(const CompiledTree& tree, std::vector<int32_t> assignment = {});

  Status tick_once();
  Status tick_exactly_once();

  // The status each node returned during the last call, in the order they returned
  // (a node ticked twice appears twice).
  struct Returned {
    int32_t node;
    Status status;
  };
  const std::vector<Returned>& returned() const { return returned_; }
  // The statuses `node` returned during the last call, in order.
  std::vector<Status> returned_by(int32_t node) const;
  // Nodes by the label/type shown in reports (first match in pre-order), -1 if none.
  int32_t find_node(const std::string& label) const;
  Status stored_status(int32_t node);  // the node's status as BT.CPP stores it
  bool holds(const std::string& atom_text);
  int root_ticks() const { return root_ticks_; }  // root ticks in the last call
  // Environment choice for actions with failure outcomes: the next ones to use (default 0).
  void script_choices(std::vector<int32_t> choices) { choices_ = std::move(choices); }
  void fire_event(const std::string& label);  // applies an exogenous event now
  // A blackboard slot's value ("Main:x"), as "long 3", "double 1.500000", "std::string 'a'",
  // or "(no value)".
  std::string entry(const std::string& slot_name);
  // Ask the nodes for failure reasons (as traces do): an abort's message then gives the
  // reason. Off by default: the engine's fast paths run only without it.
  bool explain_reasons = false;

 private:
  Status tick(bool exactly_once);

  const CompiledTree& tree_;
  Engine engine_;
  Config config_;
  std::vector<Returned> returned_;
  std::vector<int32_t> choices_;
  int root_ticks_ = 0;
};

}  // namespace btcheck::sim
