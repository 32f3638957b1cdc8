// The tick engine. A run's whole configuration — world state bits (values and which atoms are
// still unknown), node statuses and memory, blackboard, event counters, the engine's stack —
// lives in one flat Config, so the explorer can copy it at a fork, hash it for memoisation and
// compare it to detect a run that repeats itself. The engine ticks with BehaviorTree.CPP
// semantics (the node kinds implement them) and stops when the root returns, or when a leaf
// needs an unknown atom (split) or an environment choice (choose).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "btcheck/sim/compiled_tree.hpp"

namespace btcheck::sim {

struct ConfigLayout {
  int32_t world_words = 0;  // 64-bit words of atom values (and as many of "known" bits)
  int32_t nodes = 0, slots = 0, blackboard = 0, events = 0, max_stack = 0;
  // Offsets in 32-bit units after the world words.
  int32_t status_off = 0, slots_off = 0, bb_off = 0, events_off = 0, stack_off = 0, misc_off = 0;
  int32_t total_words = 0;  // 64-bit words in all

  explicit ConfigLayout(const CompiledTree& tree);
  ConfigLayout() = default;
};

// Miscellaneous engine registers, stored in the config after the stack.
enum Misc : int32_t {
  kStackLen = 0,
  kWakeUp,         // a node emitted a wake-up signal during this root tick
  kPendingChoice,  // the environment's choice for the leaf at the top of the stack, or -1
  kPhase,          // 0: next is a tick; 1: at a boundary, events not yet decided
  kFinished,       // root's final status (a Status value), 0 while the run goes on
  kPerturbation,   // SimulationOptions::perturb_atom: tickOnces to go + 1; 1: due; 0: none/done
  kMiscCount
};

class Config {
 public:
  Config() = default;
  explicit Config(const ConfigLayout& layout) : words_(layout.total_words, 0) {}

  uint64_t* words() { return words_.data(); }
  const uint64_t* words() const { return words_.data(); }
  std::size_t size_words() const { return words_.size(); }
  bool operator==(const Config& o) const { return words_ == o.words_; }
  // Gives up the words (the memo keeps them as a key); the config is empty afterwards.
  std::vector<uint64_t> release() { return std::move(words_); }
  uint64_t hash() const;

 private:
  std::vector<uint64_t> words_;
};

// Receives what happens in a run, for traces (the explorer passes none).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_status(int32_t node, Status status) = 0;
  virtual void on_effects(int32_t node, const std::vector<AtomId>& added,
                          const std::vector<AtomId>& deleted) = 0;
  // A leaf failed; `reason` says why ("`(hand-empty)` is false").
  virtual void on_failure_reason(int32_t node, const std::string& reason) = 0;
  virtual void on_outcome(int32_t node, const std::string& outcome) = 0;
  virtual void on_halt(int32_t node) = 0;
};

// A node's coverage byte, as the engine writes it (see Engine::coverage).
enum class CoverageBits : uint8_t {};

struct EngineStop {
  enum class Kind : uint8_t { root_returned, split, choose, abort };
  Kind kind = Kind::root_returned;
  Status status = Status::idle;  // root_returned
  int32_t value = 0;             // split: variable; choose: options
};

class Engine {
 public:
  explicit Engine(const CompiledTree& tree);

  const CompiledTree& tree() const { return *tree_; }
  const GroundProblem& problem() const { return *tree_->problem; }
  const ConfigLayout& layout() const { return layout_; }

  // A fresh configuration: nothing ticked yet, the task's initial state with every variable
  // unknown, the initial blackboard.
  Config initial_config() const;

  // Ticks the root once (or resumes the tick that stopped at a split or choice).
  void attach(Config& config);
  EngineStop run();

  // Assigns an enumeration variable: every still-unknown atom of it gets its value.
  void assign(int32_t variable, int32_t value);
  // Counts the simulated clock one tick forward: timers and running actions' durations.
  void advance_clock();

  // --- world state ---
  bool known(AtomId a) const { return (known_[a >> 6] >> (a & 63)) & 1u; }
  bool value(AtomId a) const { return (values_[a >> 6] >> (a & 63)) & 1u; }
  void set_atom(AtomId a, bool v) {
    known_[a >> 6] |= uint64_t{1} << (a & 63);
    if (v)
      values_[a >> 6] |= uint64_t{1} << (a & 63);
    else
      values_[a >> 6] &= ~(uint64_t{1} << (a & 63));
  }
  // An atom's truth; on unknown, *unknown is set to it.
  Truth atom_truth(AtomId a, AtomId* unknown) const {
    if (known(a)) return value(a) ? Truth::true_ : Truth::false_;
    *unknown = a;
    return Truth::unknown;
  }
  // Kleene evaluation; on unknown, *first_unknown is the first unknown atom that mattered.
  Truth evaluate(FormulaId formula, AtomId* first_unknown) const;
  // Why `formula` is false in the current state, e.g. "`(hand-empty)` is false".
  std::string explain_false(FormulaId formula) const;
  // The same, but a false conjunction names every false conjunct rather than the first that
  // decides it: for the goal, where each one is still to be done.
  std::string explain_every_false(FormulaId formula) const;
  // Evaluates effect conditions; false when one is unknown (then *unknown is set).
  bool effects_decidable(const std::vector<GroundEffect>& effects, AtomId* unknown) const;
  void apply_effects(int32_t node, const std::vector<GroundEffect>& effects);
  // Unconditional effects as word edits (GroundAction::edits): what apply_effects does for
  // them when no trace records effects.
  void apply_edits(const std::vector<WordEdit>& edits) {
    for (const WordEdit& e : edits) {
      values_[e.word] = (values_[e.word] & ~e.del) | e.add;
      known_[e.word] |= e.del | e.add;
    }
  }

  // --- node state ---
  Status status(int32_t node) const { return status_[node]; }
  int32_t* slots(int32_t node) { return slots_ + nodes_[node].slots_begin; }
  const int32_t* params(int32_t node) const { return params_ + nodes_[node].params_begin; }
  int32_t child(int32_t node, int32_t position) const {
    return child_nodes_[nodes_[node].children_begin + position];
  }
  const int32_t* children(int32_t node) const { return child_nodes_ + nodes_[node].children_begin; }
  const CompiledNode& compiled(int32_t node) const { return nodes_[node]; }
  // BehaviorTree.CPP's haltNode + resetStatus: halts a RUNNING node (and its running
  // descendants); any node's status becomes IDLE.
  void halt(int32_t node) {
    if (status_[node] == Status::running) halt_running(node);
    status_[node] = Status::idle;
  }
  // Ticks an immediate leaf (CompiledNode::test) without its kind's functions, when its test
  // is decided and no trace is being explained: records the status it returns as a finished
  // tick does and sets *returned. False (nothing done) otherwise: then tick it as usual.
  bool tick_immediate(int32_t node, Status* returned) {
    const CompiledNode& n = nodes_[node];
    if (!n.immediate || status_[node] == Status::running || explaining()) return false;
    bool holds;
    if (n.test.atom >= 0) {
      if (!known(n.test.atom)) return false;
      holds = value(n.test.atom) != n.test.negated;
    } else if (n.test.formula == kNoFormula) {
      holds = true;
    } else {
      AtomId unknown = -1;
      const Truth t = evaluate(n.test.formula, &unknown);
      if (t == Truth::unknown) return false;
      holds = t == Truth::true_;
    }
    if (holds && n.test.action >= 0) apply_edits(actions_[n.test.action].edits);
    *returned = holds ? n.test.if_true : n.test.if_false;
    record_return(node, *returned);
    return true;
  }
  // Ticks child `node` of a node whose tick() or resume() is running, from within that loop
  // (the Sequence family's): immediately when it is an immediate leaf, else through its
  // kind's tick(). True when the child returned (*returned: its status, recorded). False when
  // it did not: then the caller must return Step::tick_child for it at once, and the engine
  // goes on with the step the child's tick gave (kept here), as if it had ticked it itself.
  bool tick_child_here(int32_t node, Status* returned) {
    if (tick_immediate(node, returned)) return true;
    if (here_depth_ == kMaxHereDepth) return false;
    ++here_depth_;
    const Step step = tick_node(node);
    --here_depth_;
    if (step.kind == Step::Kind::finish) {
      *returned = step.status;
      record_return(node, step.status);
      return true;
    }
    deferred_[deferred_count_++] = {node, step};
    return false;
  }
  void reset_status(int32_t node) { status_[node] = Status::idle; }
  void set_running(int32_t node) { status_[node] = Status::running; }
  int32_t* blackboard() { return bb_; }
  // A write of the blackboard entry in `slot`, as BT.CPP's Blackboard::set makes it: the value,
  // and the entry's sequence id moves, which the nodes watching it see (note_written).
  void write_entry(int32_t slot, int32_t value) {
    bb_[slot] = value;
    note_written(slot);
  }
  void note_written(int32_t slot) {
    for (int32_t watcher : tree_->entry_watchers[static_cast<std::size_t>(slot)])
      slots_[watcher] = kEntryUpdated;
  }

  // --- the run's registers, for the explorer and the runner ---
  // A node emitted a wake-up signal during this root tick (BT.CPP's latched flag).
  void wake_up() { misc_[kWakeUp] = 1; }
  bool woken() const { return misc_[kWakeUp] != 0; }
  bool take_wake_up() {
    const bool woken = misc_[kWakeUp] != 0;
    misc_[kWakeUp] = 0;
    return woken;
  }
  // The environment's choice for the leaf that stopped with Step::choose; the leaf takes it
  // (-1: none yet) when the engine runs on.
  void set_pending_choice(int32_t option) { misc_[kPendingChoice] = option; }
  int32_t take_pending_choice() {
    const int32_t choice = misc_[kPendingChoice];
    misc_[kPendingChoice] = -1;
    return choice;
  }
  // What option `option` of that choice means, as the leaf's kind words it.
  std::string describe_pending_choice(int32_t option);
  // Between two tickOnces: whether the environment's events are still to be decided.
  bool events_pending() const { return misc_[kPhase] == 1; }
  void set_events_pending(bool pending) { misc_[kPhase] = pending ? 1 : 0; }
  // How often event `e` happened in this run; count_event adds one.
  int32_t event_count(std::size_t e) const { return events_[e]; }
  void count_event(std::size_t e) { ++events_[e]; }
  // The pending perturbation's countdown (Misc::kPerturbation).
  int32_t perturbation() const { return misc_[kPerturbation]; }
  void set_perturbation(int32_t countdown) { misc_[kPerturbation] = countdown; }
  // The root's final status once the run is over (then no more ticks), else IDLE.
  bool run_finished() const { return misc_[kFinished] != 0; }
  Status final_status() const { return static_cast<Status>(misc_[kFinished]); }
  void finish_run(Status root_status) { misc_[kFinished] = static_cast<int32_t>(root_status); }
  // The node the engine stopped at (a leaf asking for a split or a choice).
  int32_t stack_top() const { return stack_[misc_[kStackLen] - 1]; }

  RunObserver* observer = nullptr;
  // With an observer: also report effects and why leaves fail (traces). TickRunner leaves it
  // off: formatting reasons costs more than the tick.
  bool explain = false;
  bool explaining() const { return observer != nullptr && explain; }
  uint8_t* coverage = nullptr;  // per node: bit (1 << status) for each status it returned

 private:
  Step tick_node(int32_t node);
  Step resume_node(int32_t node, Status child_status);
  void halt_running(int32_t node);
  // What every returned status leaves: stored (SKIPPED never is: TreeNode::executeTick),
  // coverage, the observer.
  void record_return(int32_t node, Status status) {
    if (status != Status::skipped) status_[node] = status;
    if (coverage) {
      // Through a non-character type, for the reason given at status_.
      CoverageBits& bits = reinterpret_cast<CoverageBits*>(coverage)[node];
      bits = static_cast<CoverageBits>(static_cast<unsigned>(bits) |
                                       (1u << static_cast<unsigned>(status)));
    }
    if (observer) observer->on_status(node, status);
  }

  const CompiledTree* tree_;
  // The compiled tree's arrays, read on every tick.
  const CompiledNode* nodes_;
  const int32_t* child_nodes_;
  const int32_t* params_;
  const GroundAction* actions_;
  // tick_child_here: how deep ticks run inside their parents' loops (bounded, so that a deep
  // tree does not deepen the C++ stack without limit), and the steps of children that did
  // not return there, innermost first, which run() takes over in reverse order.
  static constexpr int32_t kMaxHereDepth = 32;
  struct Deferred {
    int32_t node;
    Step step;
  };
  int32_t here_depth_ = 0;
  int32_t deferred_count_ = 0;
  Deferred deferred_[kMaxHereDepth + 1];
  ConfigLayout layout_;
  uint64_t* values_ = nullptr;
  uint64_t* known_ = nullptr;
  // Status, not int8_t: a store through a character type may alias anything, and would make
  // the compiler reload every engine register after each status written.
  Status* status_ = nullptr;
  int32_t* slots_ = nullptr;
  int32_t* bb_ = nullptr;
  int32_t* events_ = nullptr;
  int32_t* stack_ = nullptr;
  int32_t* misc_ = nullptr;
  std::vector<uint8_t> scratch_applies_;  // reused by apply_effects
};

// The formula in PDDL syntax, for messages.
std::string formula_text(const Engine& engine, FormulaId formula);

// What a node kind's functions see: the engine, and which node they are.
class NodeContext {
 public:
  NodeContext(Engine& engine, int32_t node)
      : engine_(engine), node_(node), self_(engine.compiled(node)) {}

  Engine& engine() { return engine_; }
  int32_t node() const { return node_; }
  Status status() const { return engine_.status(node_); }
  int32_t child_count() const { return self_.child_count; }
  int32_t child(int32_t position) const { return engine_.child(node_, position); }
  const int32_t* children() const { return engine_.children(node_); }
  Status child_status(int32_t position) const { return engine_.status(child(position)); }
  void halt_child(int32_t position) { engine_.halt(child(position)); }
  // ControlNode::resetChildren / haltChildren(from): halt every child from `from` on.
  void halt_children(int32_t from = 0) {
    for (int32_t i = from; i < child_count(); ++i)
      engine_.halt(child(i));
  }
  int32_t* slots() { return engine_.slots(node_); }
  const int32_t* params() const { return engine_.params(node_); }
  void wake_up() { engine_.wake_up(); }
  void set_running() { engine_.set_running(node_); }
  // Reports why this node aborts or fails (traces only).
  void report(const std::string& reason) {
    if (engine_.explaining()) engine_.observer->on_failure_reason(node_, reason);
  }

 private:
  Engine& engine_;
  int32_t node_;
  const CompiledNode& self_;
};

}  // namespace btcheck::sim
