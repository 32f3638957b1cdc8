#include <pthread.h>
#include <algorithm>
#include <atomic>
#include <climits>
#include <ctime>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>

#include <fmt/format.h>

#include "btcheck/sim/engine.hpp"
#include "btcheck/sim/simulate.hpp"
#include "decision_diagram.hpp"

namespace btcheck::sim {

std::string_view to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::good:
      return "good";
    case Verdict::unreachable:
      return "unreachable";
    case Verdict::stuck:
      return "stuck";
    case Verdict::bad_logic:
      return "bad_logic";
  }
  return "good";
}

namespace {

// Where advance() stopped.
struct Stop {
  enum class Kind { final, split, choose, events };
  Kind kind = Kind::final;
  Verdict verdict = Verdict::good;
  int32_t value = 0;        // split: variable; choose/events: number of options
  bool budget = false;      // final because --max-ticks ran out
  int cycle_from_tick = 0;  // stuck by a repeated configuration: where it was first seen
  int cycle_to_tick = 0;
  Status root_status = Status::idle;
  int32_t abort_node = -1;
};

struct Outcome {
  DecisionDiagram::Id dd = 0;
  int32_t cycle_depth = INT32_MAX;  // shallowest fork on the current path a cycle returned to
  bool budget = false;
};

// Brent's cycle detection over the configurations of a deterministic stretch of a run.
struct CycleDetector {
  Config saved;
  int saved_tick = 0;
  uint64_t power = 1, length = 0;
  bool armed = false;

  // Starts over; the saved configuration's buffer is kept for the next one.
  void reset() {
    saved_tick = 0;
    power = 1;
    length = 0;
    armed = false;
  }

  bool repeats(const Config& c, int tick) {
    if (armed && c == saved) return true;
    if (!armed || length == power) {
      saved = c;
      saved_tick = tick;
      armed = true;
      power *= 2;
      length = 0;
    }
    ++length;
    return false;
  }
};

struct ConfigKey {
  uint64_t hash;
  std::vector<uint64_t> words;
  bool operator==(const ConfigKey& o) const { return hash == o.hash && words == o.words; }
};

// A configuration seen through its words, without a copy: what the fork path holds (the
// configuration lives in the exploring stack frame while it is on the path) and what the memo
// is searched with.
struct KeyView {
  uint64_t hash;
  const uint64_t* words;
  std::size_t size;
};
KeyView view_of(const ConfigKey& k) {
  return {k.hash, k.words.data(), k.words.size()};
}

struct KeyHash {
  using is_transparent = void;
  std::size_t operator()(const KeyView& k) const { return static_cast<std::size_t>(k.hash); }
  std::size_t operator()(const ConfigKey& k) const { return static_cast<std::size_t>(k.hash); }
};
struct KeyEq {
  using is_transparent = void;
  static bool same(uint64_t ha, const uint64_t* a, std::size_t na, uint64_t hb, const uint64_t* b,
                   std::size_t nb) {
    // The same words (a fork's own entry on the path, when it leaves it): no compare.
    return ha == hb && na == nb && (a == b || std::equal(a, a + na, b));
  }
  bool operator()(const KeyView& a, const KeyView& b) const {
    return same(a.hash, a.words, a.size, b.hash, b.words, b.size);
  }
  bool operator()(const ConfigKey& a, const KeyView& b) const {
    return same(a.hash, a.words.data(), a.words.size(), b.hash, b.words, b.size);
  }
  bool operator()(const KeyView& a, const ConfigKey& b) const { return (*this)(b, a); }
  bool operator()(const ConfigKey& a, const ConfigKey& b) const { return a == b; }
};
// The configurations of the forks on the current path (each with its fork depth), seen
// through their words: an open-addressing table (linear probing, deletion by backward shift)
// that allocates only when it grows, not per fork as a node-based map does.
class PathSet {
 public:
  struct Entry {
    KeyView key{0, nullptr, 0};  // words == nullptr: a free slot
    int32_t depth = 0;
  };

  const Entry* find(const KeyView& key) const {
    if (count_ == 0) return nullptr;
    for (std::size_t i = key.hash & mask_;; i = (i + 1) & mask_) {
      const Entry& e = slots_[i];
      if (e.key.words == nullptr) return nullptr;
      if (KeyEq()(e.key, key)) return &e;
    }
  }
  // Adds `key` unless it is there already.
  void emplace(const KeyView& key, int32_t depth) {
    if (find(key)) return;
    if (2 * (count_ + 1) > slots_.size()) grow();
    std::size_t i = key.hash & mask_;
    while (slots_[i].key.words != nullptr)
      i = (i + 1) & mask_;
    slots_[i] = {key, depth};
    ++count_;
  }
  void erase(const KeyView& key) {
    const Entry* e = find(key);
    if (!e) return;
    std::size_t hole = static_cast<std::size_t>(e - slots_.data());
    slots_[hole] = Entry{};
    --count_;
    // Move back every entry of the run after the hole that may not stay behind it.
    for (std::size_t j = (hole + 1) & mask_; slots_[j].key.words != nullptr; j = (j + 1) & mask_) {
      const std::size_t home = slots_[j].key.hash & mask_;
      const bool stays = hole < j ? (home > hole && home <= j) : (home > hole || home <= j);
      if (stays) continue;
      slots_[hole] = slots_[j];
      slots_[j] = Entry{};
      hole = j;
    }
  }
  void clear() {
    std::fill(slots_.begin(), slots_.end(), Entry{});
    count_ = 0;
  }

 private:
  void grow() {
    std::vector<Entry> old = std::move(slots_);
    slots_.assign(std::max<std::size_t>(64, 2 * old.size()), Entry{});
    mask_ = slots_.size() - 1;
    count_ = 0;
    for (const Entry& e : old)
      if (e.key.words != nullptr) emplace(e.key, e.depth);
  }

  std::vector<Entry> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

ConfigKey key_of(const Config& c) {
  return {c.hash(), std::vector<uint64_t>(c.words(), c.words() + c.size_words())};
}

// Recursion depth of explore(): each level is one fork on the current path. Exploration runs
// on threads with kStackBytes of stack, enough for this many levels.
constexpr int32_t kMaxForkDepth = 100000;
constexpr std::size_t kStackBytes = std::size_t{1} << 30;

// Bytes that keep two threads' data off one cache line.
constexpr std::size_t kCacheLine = 64;

// Aligned to a cache line, and its coverage bytes (written on every node tick) padded by one
// on either side: the workers of a parallel exploration each have one, allocated one after
// the other, and must not share a line.
class alignas(kCacheLine) Explorer {
 public:
  Explorer(const CompiledTree& tree, const SimulationOptions& options, DecisionDiagram& dd)
      : tree_(tree),
        options_(options),
        dd_(dd),
        engine_(tree),
        coverage_(tree.nodes.size() + 2 * kCacheLine, 0) {
    engine_.coverage = coverage_.data() + kCacheLine;
  }

  Engine& engine() { return engine_; }
  // A fresh configuration (Engine::initial_config) with the options' perturbation pending.
  Config start_config() {
    Config c = engine_.initial_config();
    if (options_.perturb_atom >= 0) {
      engine_.attach(c);
      engine_.set_perturbation(options_.perturb_after_tick + 1);
    }
    return c;
  }
  // Per node: the statuses it returned, as bits (Engine::coverage).
  const uint8_t* coverage() const { return coverage_.data() + kCacheLine; }
  SimulationStats& stats() { return stats_; }

  // Runs from `c` until a fork or the end of the run. `ticks` counts tickOnce calls.
  Stop advance(Config& c, int& ticks, CycleDetector& cycles) {
    engine_.attach(c);
    const GroundProblem& problem = engine_.problem();
    for (;;) {
      if (engine_.run_finished()) {
        Stop stop;
        stop.root_status = engine_.final_status();
        if (stop.root_status == Status::failure) {
          stop.verdict = Verdict::bad_logic;
          return stop;
        }
        AtomId unknown = -1;
        switch (engine_.evaluate(problem.goal(), &unknown)) {
          case Truth::true_:
            stop.verdict = Verdict::good;
            return stop;
          case Truth::false_:
            stop.verdict = Verdict::unreachable;
            return stop;
          case Truth::unknown:
            stop.kind = Stop::Kind::split;
            stop.value = problem.variable_of_atom(unknown);
            return stop;
        }
      }
      if (engine_.perturbation() == 1) {
        const AtomId atom = options_.perturb_atom;
        if (!engine_.known(atom)) {
          Stop stop;
          stop.kind = Stop::Kind::split;
          stop.value = problem.variable_of_atom(atom);
          return stop;
        }
        perturb(atom);
      }
      if (engine_.events_pending()) {
        int32_t enabled = 0;
        for (std::size_t e = 0; e < problem.events().size(); ++e) {
          const GroundEvent& event = problem.events()[e];
          if (engine_.event_count(e) >= event.max_occurrences) continue;
          AtomId unknown = -1;
          const Truth t = engine_.evaluate(event.guard, &unknown);
          // An enabled event's `when` conditions must be known before the environment may
          // choose it, as an action's are before its outcome (apply_effects reads an unknown
          // condition as false).
          if (t == Truth::unknown ||
              (t == Truth::true_ && !engine_.effects_decidable(event.effects, &unknown))) {
            Stop stop;
            stop.kind = Stop::Kind::split;
            stop.value = problem.variable_of_atom(unknown);
            return stop;
          }
          if (t == Truth::true_) ++enabled;
        }
        if (enabled > 0) {
          Stop stop;
          stop.kind = Stop::Kind::events;
          stop.value = enabled + 1;
          return stop;
        }
        engine_.set_events_pending(false);
      }
      ++stats_.root_ticks;
      const EngineStop s = engine_.run();
      switch (s.kind) {
        case EngineStop::Kind::split: {
          Stop stop;
          stop.kind = Stop::Kind::split;
          stop.value = s.value;
          return stop;
        }
        case EngineStop::Kind::choose: {
          Stop stop;
          stop.kind = Stop::Kind::choose;
          stop.value = s.value;
          return stop;
        }
        case EngineStop::Kind::abort: {
          Stop stop;
          stop.verdict = Verdict::bad_logic;
          stop.abort_node = s.value;
          return stop;
        }
        case EngineStop::Kind::root_returned:
          break;
      }
      const bool woken = engine_.take_wake_up();
      if (s.status != Status::running) {
        // The root finished: BT.CPP resets the root's status; the run is over.
        engine_.finish_run(s.status);
        engine_.reset_status(tree_.root);
        continue;
      }
      if (!woken) {
        // The tickOnce is over: time passes, then the environment may act.
        if (++ticks >= options_.max_ticks) {
          Stop stop;
          stop.verdict = Verdict::stuck;
          stop.budget = true;
          return stop;
        }
        engine_.advance_clock();
        if (!problem.events().empty()) engine_.set_events_pending(true);
        if (engine_.perturbation() > 1) engine_.set_perturbation(engine_.perturbation() - 1);
      }
      // Ticks are numbered from 1: a configuration between two tickOnces belongs to the one
      // that just ended, one between two root ticks of a tickOnce to the one under way.
      const int tick_label = woken ? ticks + 1 : ticks;
      if (cycles.repeats(c, tick_label)) {
        Stop stop;
        stop.verdict = Verdict::stuck;
        stop.cycle_from_tick = cycles.saved_tick;
        stop.cycle_to_tick = tick_label;
        return stop;
      }
    }
  }

  // The perturbation: the atom flips (traced as an event with its effect); with
  // reinit_on_change the executor observes it and re-initialises the tree.
  void perturb(AtomId atom) {
    const bool was = engine_.value(atom);
    engine_.set_atom(atom, !was);
    engine_.set_perturbation(0);
    if (engine_.explaining()) {
      const std::vector<AtomId> changed{atom};
      engine_.observer->on_outcome(
          -1, fmt::format("perturbation: `{}` becomes {}", engine_.problem().atom_text(atom),
                          was ? "false" : "true"));
      engine_.observer->on_effects(-1, was ? std::vector<AtomId>{} : changed,
                                   was ? changed : std::vector<AtomId>{});
    }
    if (options_.reinit_on_change) engine_.halt(tree_.root);
  }

  // Makes option `option` of the fork `stop` (at configuration c) happen.
  void apply(Config& c, const Stop& stop, int32_t option, std::string* description = nullptr) {
    engine_.attach(c);
    const GroundProblem& problem = engine_.problem();
    switch (stop.kind) {
      case Stop::Kind::split:
        engine_.assign(stop.value, option);
        break;
      case Stop::Kind::choose:
        engine_.set_pending_choice(option);
        if (description) *description = engine_.describe_pending_choice(option);
        break;
      case Stop::Kind::events: {
        engine_.set_events_pending(false);
        if (option == 0) {
          if (description) *description = "no event";
          break;
        }
        int32_t seen = 0;
        for (std::size_t e = 0; e < problem.events().size(); ++e) {
          const GroundEvent& event = problem.events()[e];
          if (engine_.event_count(e) >= event.max_occurrences) continue;
          AtomId unknown = -1;
          if (engine_.evaluate(event.guard, &unknown) != Truth::true_) continue;
          if (++seen == option) {
            engine_.count_event(e);
            if (description) *description = fmt::format("event `{}`", event.label);
            if (engine_.explaining()) engine_.observer->on_outcome(-1, event.label);
            if (options_.reinit_on_change) {
              // The executor observes a change of state and re-initialises the tree.
              const int32_t world = 2 * engine_.layout().world_words;
              const std::vector<uint64_t> before(c.words(), c.words() + world);
              engine_.apply_effects(-1, event.effects);
              if (!std::equal(before.begin(), before.end(), c.words())) engine_.halt(tree_.root);
            } else {
              engine_.apply_effects(-1, event.effects);
            }
            break;
          }
        }
        break;
      }
      case Stop::Kind::final:
        break;
    }
  }

  int32_t option_count(const Stop& stop) const {
    if (stop.kind == Stop::Kind::split)
      return engine_.problem().variables()[stop.value].domain_size();
    return stop.value;
  }

  // Limits for an exploration on a thread with a small stack, or one that should stop early
  // to be redone in parallel: past them explore() throws, and simulate() starts over.
  struct NeedsBigStack {};
  struct OverBudget {};
  void set_limits(int32_t depth_limit, uint64_t fork_budget) {
    depth_limit_ = depth_limit;
    fork_budget_ = fork_budget;
  }

  // Explores from `c`, at fork depth `depth` of the current path.
  Outcome explore(Config c, int ticks, int32_t depth) {
    Level& level = level_at(depth);
    level.config = std::move(c);
    return explore_level(depth, ticks);
  }

  PathSet& path() { return path_; }

 private:
  // What explore() needs at one fork depth, kept from fork to fork so that a fork allocates
  // nothing once the deepest path has been reached: the configuration (its words are the
  // path's key while the fork is on it) and the cycle detector's saved configuration.
  struct Level {
    Config config;
    CycleDetector cycles;
  };
  Level& level_at(int32_t depth) {
    while (levels_.size() <= static_cast<std::size_t>(depth))
      levels_.emplace_back();  // a deque: the levels above keep their addresses
    return levels_[depth];
  }

  Outcome explore_level(int32_t depth, int ticks) {
    Config& c = levels_[depth].config;
    if (depth > depth_limit_) {
      if (depth_limit_ < kMaxForkDepth) throw NeedsBigStack{};
      throw InputError({}, fmt::format("a run has more than {} environment choices and splits in a "
                                       "row; lower --max-ticks or the number of events",
                                       kMaxForkDepth));
    }
    if (stats_.forks > fork_budget_) throw OverBudget{};
    CycleDetector& cycles = levels_[depth].cycles;
    cycles.reset();
    const Stop stop = advance(c, ticks, cycles);
    if (stop.kind == Stop::Kind::final)
      return {DecisionDiagram::leaf(stop.verdict), INT32_MAX, stop.budget};
    ++stats_.forks;
    const KeyView key{c.hash(), c.words(), c.size_words()};
    if (const PathSet::Entry* on_path = path_.find(key))
      return {DecisionDiagram::leaf(Verdict::stuck), on_path->depth, false};
    if (options_.memoize) {
      if (auto it = memo_.find(key); it != memo_.end()) {
        ++stats_.memo_hits;
        return {it->second, INT32_MAX, false};
      }
    }
    path_.emplace(key, depth);
    Outcome result;
    result.dd = DecisionDiagram::leaf(Verdict::good);
    // A split's children's diagrams, on a stack shared by the levels.
    const std::size_t children = child_ids_.size();
    const int32_t options = option_count(stop);
    Config& branch = level_at(depth + 1).config;
    for (int32_t option = 0; option < options; ++option) {
      branch = c;  // into the level's buffer: no allocation once it has the size
      apply(branch, stop, option);
      const Outcome o = explore_level(depth + 1, ticks);
      result.cycle_depth = std::min(result.cycle_depth, o.cycle_depth);
      result.budget = result.budget || o.budget;
      if (stop.kind == Stop::Kind::split)
        child_ids_.push_back(o.dd);
      else
        result.dd = dd_.worst(result.dd, o.dd);
      // Every branch is explored even when the verdict is already settled: coverage is
      // over all runs, and must not depend on how the work was split between threads.
    }
    if (stop.kind == Stop::Kind::split) {
      result.dd = dd_.make(stop.value, child_ids_.data() + children, child_ids_.size() - children);
      child_ids_.resize(children);
    }
    path_.erase(key);
    if (result.cycle_depth >= depth) result.cycle_depth = INT32_MAX;  // the loop closes here
    if (options_.memoize && result.cycle_depth == INT32_MAX && !result.budget) {
      const std::size_t bytes = key.size * sizeof(uint64_t) + 64;
      if (memo_bytes_ + bytes <= options_.memo_bytes) {
        memo_bytes_ += bytes;
        memo_.emplace(ConfigKey{key.hash, c.release()}, result.dd);  // c is not needed now
        ++stats_.memo_entries;
      } else {
        stats_.memo_full = true;
      }
    }
    return result;
  }

  const CompiledTree& tree_;
  const SimulationOptions& options_;
  DecisionDiagram& dd_;
  Engine engine_;
  std::vector<uint8_t> coverage_;
  PathSet path_;
  std::deque<Level> levels_;
  std::vector<DecisionDiagram::Id> child_ids_;
  std::unordered_map<ConfigKey, DecisionDiagram::Id, KeyHash, KeyEq> memo_;
  std::size_t memo_bytes_ = 0;
  SimulationStats stats_;
  int32_t depth_limit_ = kMaxForkDepth;
  uint64_t fork_budget_ = UINT64_MAX;
};

// Records a traced run.
class TraceRecorder final : public RunObserver {
 public:
  TraceRecorder(const Engine& engine, Counterexample& out, const int& ticks)
      : engine_(engine), out_(out), ticks_(ticks) {}

  void on_status(int32_t node, Status status) override {
    TraceEvent e;
    e.kind = TraceEvent::Kind::status;
    e.tick = ticks_ + 1;
    e.node = node;
    e.status = status;
    if (status == Status::failure && node == pending_reason_node_) e.text = pending_reason_;
    pending_reason_node_ = -1;
    out_.trace.push_back(std::move(e));
  }
  void on_effects(int32_t node, const std::vector<AtomId>& added,
                  const std::vector<AtomId>& deleted) override {
    TraceEvent e;
    e.kind = TraceEvent::Kind::effects;
    e.tick = ticks_ + 1;
    e.node = node;
    for (AtomId a : added)
      e.added.push_back(engine_.problem().atom_text(a));
    for (AtomId a : deleted)
      e.deleted.push_back(engine_.problem().atom_text(a));
    out_.trace.push_back(std::move(e));
  }
  void on_failure_reason(int32_t node, const std::string& reason) override {
    pending_reason_node_ = node;
    pending_reason_ = reason;
    abort_reason = reason;
  }
  void on_outcome(int32_t node, const std::string& outcome) override {
    TraceEvent e;
    e.kind = node < 0 ? TraceEvent::Kind::event : TraceEvent::Kind::outcome;
    e.tick = ticks_ + 1;
    e.node = node;
    e.text = outcome;
    out_.trace.push_back(std::move(e));
  }
  void on_halt(int32_t node) override {
    TraceEvent e;
    e.kind = TraceEvent::Kind::halt;
    e.tick = ticks_ + 1;
    e.node = node;
    out_.trace.push_back(std::move(e));
  }
  std::string abort_reason;

 private:
  const Engine& engine_;
  Counterexample& out_;
  const int& ticks_;  // tickOnce calls completed so far in the traced run
  int32_t pending_reason_node_ = -1;
  std::string pending_reason_;
};

// Replays one initial state along the environment's choices that lead to `target`.
Counterexample witness(Explorer& explorer, const CompiledTree& tree, DecisionDiagram::Id root,
                       DecisionDiagram& dd, Verdict target) {
  Counterexample out;
  out.verdict = target;
  std::vector<std::pair<int32_t, int32_t>> path;
  dd.first_path(root, target, path);
  Engine& engine = explorer.engine();
  const GroundProblem& problem = engine.problem();
  std::vector<int32_t> assignment(problem.variables().size(), 0);
  for (auto [var, value] : path)
    assignment[var] = value;
  Config c = explorer.start_config();
  engine.attach(c);
  for (std::size_t v = 0; v < assignment.size(); ++v) {
    engine.assign(static_cast<int32_t>(v), assignment[v]);
    const Variable& var = problem.variables()[v];
    for (std::size_t i = 0; i < var.atoms.size(); ++i)
      out.initial_state.push_back(
          {problem.atom_text(var.atoms[i]),
           var.group ? static_cast<int32_t>(i) == assignment[v] : assignment[v] == 1});
  }

  int ticks = 0;
  TraceRecorder recorder(engine, out, ticks);
  engine.explain = true;  // the traced run reports effects and failure reasons
  CycleDetector cycles;
  auto& on_path = explorer.path();
  // The traced run's forks: owned here (the run's configuration changes), viewed by the path.
  std::deque<ConfigKey> pushed;
  std::vector<std::pair<KeyView, int>> fork_ticks;  // the trace's forks and their ticks
  for (int32_t depth = 0;; ++depth) {
    engine.observer = &recorder;
    const Stop stop = explorer.advance(c, ticks, cycles);
    engine.observer = nullptr;
    if (stop.kind == Stop::Kind::final) {
      out.ticks = ticks + 1;
      engine.attach(c);
      if (stop.abort_node >= 0) {
        out.failing_node = stop.abort_node;
        out.reason = fmt::format("`{}` at {} stops the tree: {}", tree.info[stop.abort_node].label,
                                 place_of(tree.info[stop.abort_node]), recorder.abort_reason);
      } else if (stop.verdict == Verdict::bad_logic) {
        // Follow the failure down from the root: the child whose FAILURE the root returned,
        // its failing child, and so on, to the node where it started.
        const auto& trace = out.trace;
        std::size_t at = trace.size();
        while (at > 0 &&
               !(trace[at - 1].kind == TraceEvent::Kind::status && trace[at - 1].node == tree.root))
          --at;
        int32_t source = tree.root;
        std::string why = at > 0 ? trace[at - 1].text : std::string();
        for (std::size_t i = at; i-- > 1;) {
          const TraceEvent& e = trace[i - 1];
          if (e.kind != TraceEvent::Kind::status || e.status != Status::failure) continue;
          if (tree.nodes[e.node].parent != source) continue;
          source = e.node;
          why = e.text;
          at = i;
        }
        const NodeInfo& info = tree.info[source];
        out.failing_node = source;
        out.reason = why.empty()
                         ? fmt::format("`{}` at {} returned FAILURE", info.label, place_of(info))
                         : fmt::format("`{}` at {} failed: {}", info.label, place_of(info), why);
      } else if (stop.verdict == Verdict::unreachable) {
        out.reason =
            fmt::format("the root returned {} but the goal does not hold: {}",
                        to_string(stop.root_status), engine.explain_every_false(problem.goal()));
      } else if (stop.verdict == Verdict::stuck) {
        out.reason = stop.budget ? fmt::format("no result after {} ticks (--max-ticks)", ticks)
                     : stop.cycle_from_tick == stop.cycle_to_tick
                         ? fmt::format(
                               "tick {} never ends: the root is re-ticked forever "
                               "without progress (a wake-up loop inside one tickOnce)",
                               stop.cycle_to_tick)
                         : fmt::format(
                               "the run repeats itself without progress: the "
                               "configuration of tick {} recurs in tick {}",
                               stop.cycle_from_tick, stop.cycle_to_tick);
      } else {
        out.reason = "the root returned SUCCESS and the goal holds";
      }
      if (stop.verdict != target) out.reason += fmt::format(" (expected {})", to_string(target));
      break;
    }
    ConfigKey key = key_of(c);
    const int fork_tick = stop.kind == Stop::Kind::events ? ticks : ticks + 1;
    if (on_path.find(view_of(key))) {
      out.ticks = ticks + 1;
      int first_tick = fork_tick;
      for (const auto& [k, t] : fork_ticks)
        if (KeyEq()(k, view_of(key))) first_tick = t;
      out.reason = fmt::format(
          "the environment can keep the tree looping forever: the run "
          "returns to the configuration of tick {}",
          first_tick);
      break;
    }
    // Pick the first option whose branch has the target verdict.
    int32_t chosen = -1;
    for (int32_t option = 0; option < explorer.option_count(stop); ++option) {
      Config branch = c;
      explorer.apply(branch, stop, option);
      const Outcome o = explorer.explore(branch, ticks, depth + 1);
      if (o.dd == DecisionDiagram::leaf(target)) {
        chosen = option;
        break;
      }
    }
    if (chosen < 0) chosen = 0;
    pushed.push_back(std::move(key));
    on_path.emplace(view_of(pushed.back()), depth);
    fork_ticks.emplace_back(view_of(pushed.back()), fork_tick);
    std::string description;
    engine.observer = &recorder;
    explorer.apply(c, stop, chosen, &description);
    engine.observer = nullptr;
    if (stop.kind == Stop::Kind::choose)
      out.choices.push_back(fmt::format("tick {}: {}", ticks + 1, description));
    else if (stop.kind == Stop::Kind::events)
      out.choices.push_back(fmt::format("before tick {}: {}", ticks + 1, description));
    cycles = CycleDetector();
  }
  for (const auto& k : pushed)
    on_path.erase(view_of(k));
  return out;
}

// Runs `work` on a thread with a large stack (exploration recurses once per fork).
void run_on_big_stack(std::vector<std::function<void()>> work) {
  struct Job {
    std::function<void()> fn;
    std::exception_ptr error;
  };
  std::vector<Job> jobs;
  for (auto& w : work)
    jobs.push_back({std::move(w), nullptr});
  std::vector<pthread_t> threads(jobs.size());
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kStackBytes);
  auto entry = [](void* arg) -> void* {
    Job* job = static_cast<Job*>(arg);
    try {
      job->fn();
    } catch (...) {
      job->error = std::current_exception();
    }
    return nullptr;
  };
  std::size_t started = 0;
  for (; started < jobs.size(); ++started)
    if (pthread_create(&threads[started], &attr, entry, &jobs[started]) != 0) break;
  pthread_attr_destroy(&attr);
  // If a thread could not be created, run the rest here (on the caller's stack).
  for (std::size_t i = started; i < jobs.size(); ++i)
    entry(&jobs[i]);
  for (std::size_t i = 0; i < started; ++i)
    pthread_join(threads[i], nullptr);
  for (auto& job : jobs)
    if (job.error) std::rethrow_exception(job.error);
}

// The top of the exploration, expanded on one thread so that the subtrees below can be
// explored in parallel: inner expression nodes combine task results exactly as explore()
// combines branches, so the result does not depend on how the work was split.
struct Expression {
  enum class Kind { leaf, task, split, worst };
  Kind kind = Kind::leaf;
  DecisionDiagram::Id leaf = 0;
  int32_t task = -1;
  int32_t variable = -1;
  std::vector<int32_t> children;
};

struct Task {
  Config config;
  int ticks = 0;
  int32_t depth = 0;
  std::vector<std::pair<ConfigKey, int32_t>> ancestors;  // forks above it, for cycle checks
  DecisionDiagram::Id result = 0;
  int worker = -1;
};

class Frontier {
 public:
  Frontier(Explorer& explorer, int32_t spawn_depth)
      : explorer_(explorer), spawn_depth_(spawn_depth) {}

  int32_t expand(Config c, int ticks, int32_t depth) {
    CycleDetector cycles;
    const Stop stop = explorer_.advance(c, ticks, cycles);
    if (stop.kind == Stop::Kind::final)
      return add({Expression::Kind::leaf, DecisionDiagram::leaf(stop.verdict), -1, -1, {}});
    ConfigKey key = key_of(c);
    for (const auto& [k, d] : path_)
      if (k == key)
        return add({Expression::Kind::leaf, DecisionDiagram::leaf(Verdict::stuck), -1, -1, {}});
    if (depth >= spawn_depth_) {
      Task task;
      task.config = std::move(c);
      task.ticks = ticks;
      task.depth = depth;
      task.ancestors = path_;
      tasks.push_back(std::move(task));
      return add({Expression::Kind::task, 0, static_cast<int32_t>(tasks.size() - 1), -1, {}});
    }
    ++explorer_.stats().forks;  // forks below spawn_depth are the tasks' to count
    path_.emplace_back(key, depth);
    Expression e;
    e.kind = stop.kind == Stop::Kind::split ? Expression::Kind::split : Expression::Kind::worst;
    e.variable = stop.kind == Stop::Kind::split ? stop.value : -1;
    const int32_t options = explorer_.option_count(stop);
    for (int32_t option = 0; option < options; ++option) {
      Config branch = c;
      explorer_.apply(branch, stop, option);
      e.children.push_back(expand(std::move(branch), ticks, depth + 1));
    }
    path_.pop_back();
    return add(std::move(e));
  }

  DecisionDiagram::Id evaluate(int32_t id, DecisionDiagram& dd,
                               const std::vector<DecisionDiagram::Id>& task_results) const {
    const Expression& e = expressions[id];
    switch (e.kind) {
      case Expression::Kind::leaf:
        return e.leaf;
      case Expression::Kind::task:
        return task_results[e.task];
      case Expression::Kind::split: {
        std::vector<DecisionDiagram::Id> kids;
        for (int32_t c : e.children)
          kids.push_back(evaluate(c, dd, task_results));
        return dd.make(e.variable, kids);
      }
      case Expression::Kind::worst: {
        DecisionDiagram::Id result = DecisionDiagram::leaf(Verdict::good);
        for (int32_t c : e.children)
          result = dd.worst(result, evaluate(c, dd, task_results));
        return result;
      }
    }
    return 0;
  }

  std::vector<Expression> expressions;
  std::vector<Task> tasks;

 private:
  int32_t add(Expression e) {
    expressions.push_back(std::move(e));
    return static_cast<int32_t>(expressions.size() - 1);
  }

  Explorer& explorer_;
  int32_t spawn_depth_;
  std::vector<std::pair<ConfigKey, int32_t>> path_;
};

// Fork levels explore() may recurse on the calling thread: its free stack over a generous
// frame size (measured: about 0.6 KiB per level in Release, 1 KiB with AddressSanitizer).
int32_t caller_depth_limit() {
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0) return 0;
  void* low = nullptr;
  std::size_t size = 0;
  const int got = pthread_attr_getstack(&attr, &low, &size);
  pthread_attr_destroy(&attr);
  if (got != 0) return 0;
  char here;
  const std::ptrdiff_t room = &here - static_cast<char*>(low);
  const std::ptrdiff_t usable = room - (std::ptrdiff_t{512} << 10);
  if (usable <= 0) return 0;
  return static_cast<int32_t>(std::min<std::ptrdiff_t>(usable / 4096, kMaxForkDepth - 1));
}

// One complete exploration and everything its report needs.
struct Exploration {
  Exploration(const CompiledTree& tree, const SimulationOptions& options)
      : dd(options.max_decision_nodes), explorer(tree, options, dd) {}
  DecisionDiagram dd;
  Explorer explorer;
  DecisionDiagram::Id root = 0;
  std::vector<std::unique_ptr<DecisionDiagram>> worker_dds;
  std::vector<std::unique_ptr<Explorer>> workers;
  std::vector<uint64_t> worker_cpu_ns;  // per worker: its thread's CPU time
};

uint64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000u + static_cast<uint64_t>(ts.tv_nsec);
}

void explore_in_parallel(Exploration& x, const CompiledTree& tree, const SimulationOptions& options,
                         int threads) {
  Config initial = x.explorer.start_config();
  // Expand the top forks here until there are several tasks per thread.
  int32_t spawn_depth = 0;
  while ((1 << spawn_depth) < threads * 8)
    ++spawn_depth;
  if (options.parallel_frontier_depth >= 0) spawn_depth = options.parallel_frontier_depth;
  Frontier frontier(x.explorer, spawn_depth);
  const int32_t top = frontier.expand(initial, 0, 0);
  const int worker_count = std::min<int>(threads, static_cast<int>(frontier.tasks.size()));
  std::vector<DecisionDiagram::Id> task_results(frontier.tasks.size(), 0);
  if (worker_count > 0) {
    std::atomic<std::size_t> next{0};
    std::vector<std::function<void()>> jobs;
    for (int w = 0; w < worker_count; ++w) {
      x.worker_dds.push_back(std::make_unique<DecisionDiagram>(options.max_decision_nodes));
      x.workers.push_back(std::make_unique<Explorer>(tree, options, *x.worker_dds.back()));
    }
    x.worker_cpu_ns.assign(worker_count, 0);
    for (int w = 0; w < worker_count; ++w)
      jobs.emplace_back([&, w] {
        const uint64_t start = thread_cpu_ns();
        Explorer& mine = *x.workers[w];
        for (std::size_t t; (t = next.fetch_add(1)) < frontier.tasks.size();) {
          Task& task = frontier.tasks[t];
          for (const auto& [key, depth] : task.ancestors)
            mine.path().emplace(view_of(key), depth);
          task.result = mine.explore(task.config, task.ticks, task.depth).dd;
          task.worker = w;
          mine.path().clear();
        }
        x.worker_cpu_ns[w] = thread_cpu_ns() - start;  // its own slot, read after the join
      });
    run_on_big_stack(std::move(jobs));
    std::vector<std::unordered_map<DecisionDiagram::Id, DecisionDiagram::Id>> imported(
        worker_count);
    for (std::size_t t = 0; t < frontier.tasks.size(); ++t) {
      const Task& task = frontier.tasks[t];
      task_results[t] = x.dd.import(*x.worker_dds[task.worker], task.result, imported[task.worker]);
    }
  }
  x.root = frontier.evaluate(top, x.dd, task_results);
}

}  // namespace

TreeSimulation simulate_tree(const tree::TreeDocument& document, GroundProblem& problem,
                             const CompileOptions& compile_options,
                             const SimulationOptions& options) {
  TreeSimulation out;
  out.compiled = compile_tree(document, problem, builtin_node_kinds(), compile_options);
  out.result = simulate(out.compiled, options);
  return out;
}

SimulationResult simulate(const CompiledTree& tree, const SimulationOptions& options) {
  const GroundProblem& problem = *tree.problem;
  SimulationResult result;
  result.initial_states = problem.initial_state_count();
  if (result.initial_states > options.max_states)
    throw InputError(
        {problem.task().source_file, 0, 0},
        fmt::format("the task has {} initial states ({} uncertain facts), more than "
                    "--max-states {}",
                    result.initial_states == UINT64_MAX ? std::string("more than 2^64")
                                                        : std::to_string(result.initial_states),
                    problem.variables().size(), options.max_states));
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  // Most trees are explored in far less time than it takes to start threads: first explore on
  // the calling thread, within its stack and (when threads are allowed) a fork budget; past
  // either, start over on threads with big stacks. The result is exact either way, so it does
  // not depend on which way was taken.
  std::unique_ptr<Exploration> x = std::make_unique<Exploration>(tree, options);
  bool on_caller = true;
  try {
    x->explorer.set_limits(caller_depth_limit(),
                           threads > 1 ? options.parallel_after_forks : UINT64_MAX);
    x->root = x->explorer.explore(x->explorer.start_config(), 0, 0).dd;
  } catch (const Explorer::NeedsBigStack&) {
    on_caller = false;
  } catch (const Explorer::OverBudget&) {
    on_caller = false;
  }
  if (!on_caller) {
    x = std::make_unique<Exploration>(tree, options);
    run_on_big_stack({[&] {
      if (threads > 1)
        explore_in_parallel(*x, tree, options, threads);
      else
        x->root = x->explorer.explore(x->explorer.start_config(), 0, 0).dd;
    }});
  }
  DecisionDiagram& dd = x->dd;
  Explorer& explorer = x->explorer;
  const DecisionDiagram::Id root = x->root;
  const auto& workers = x->workers;

  std::vector<int> sizes;
  for (const auto& v : problem.variables())
    sizes.push_back(v.domain_size());
  result.counts = dd.count(root, sizes, result.initial_states);
  result.verdict = Verdict::good;
  for (int v = kVerdictCount - 1; v > 0; --v)
    if (result.counts[v] > 0) {
      result.verdict = static_cast<Verdict>(v);
      break;
    }
  std::vector<uint8_t> coverage(explorer.coverage(), explorer.coverage() + tree.nodes.size());
  result.stats = explorer.stats();
  for (const auto& w : workers) {
    for (std::size_t n = 0; n < coverage.size(); ++n)
      coverage[n] |= w->coverage()[n];
    result.stats.forks += w->stats().forks;
    result.stats.memo_hits += w->stats().memo_hits;
    result.stats.memo_entries += w->stats().memo_entries;
    result.stats.root_ticks += w->stats().root_ticks;
    result.stats.memo_full = result.stats.memo_full || w->stats().memo_full;
  }
  for (const uint64_t ns : x->worker_cpu_ns) {
    result.stats.worker_cpu_ns_max = std::max(result.stats.worker_cpu_ns_max, ns);
    result.stats.worker_cpu_ns_sum += ns;
  }
  result.stats.decision_nodes = dd.size();
  for (std::size_t n = 0; n < tree.nodes.size(); ++n)
    result.coverage.push_back({static_cast<int32_t>(n), coverage[n]});
  if (options.counterexamples) {
    auto find_all = [&] {
      result.counterexamples.clear();
      for (int v = kVerdictCount - 1; v > 0; --v)
        if (result.counts[v] > 0)
          result.counterexamples.push_back(
              witness(explorer, tree, root, dd, static_cast<Verdict>(v)));
    };
    explorer.set_limits(on_caller ? caller_depth_limit() : kMaxForkDepth, UINT64_MAX);
    try {
      if (on_caller)
        find_all();
      else
        run_on_big_stack({find_all});
    } catch (const Explorer::NeedsBigStack&) {
      explorer.path().clear();
      explorer.set_limits(kMaxForkDepth, UINT64_MAX);
      run_on_big_stack({find_all});
    }
  }
  return result;
}

}  // namespace btcheck::sim
