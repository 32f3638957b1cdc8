#include "btcheck/sim/runner.hpp"

#include <fmt/format.h>

namespace btcheck::sim {

namespace {
class Recorder final : public RunObserver {
 public:
  Recorder(std::vector<TickRunner::Returned>& out, std::string& reason)
      : out_(out), reason_(reason) {}
  void on_status(int32_t node, Status status) override { out_.push_back({node, status}); }
  void on_effects(int32_t, const std::vector<AtomId>&, const std::vector<AtomId>&) override {}
  void on_failure_reason(int32_t, const std::string& reason) override { reason_ = reason; }
  void on_outcome(int32_t, const std::string&) override {}
  void on_halt(int32_t) override {}

 private:
  std::vector<TickRunner::Returned>& out_;
  std::string& reason_;
};
}  // namespace

TickRunner::TickRunner(const CompiledTree& tree, std::vector<int32_t> assignment)
    : tree_(tree), engine_(tree), config_(engine_.initial_config()) {
  engine_.attach(config_);
  const auto& variables = tree.problem->variables();
  for (std::size_t v = 0; v < variables.size(); ++v)
    engine_.assign(static_cast<int32_t>(v), v < assignment.size() ? assignment[v] : 0);
}

Status TickRunner::tick(bool exactly_once) {
  returned_.clear();
  root_ticks_ = 0;
  std::string reason;
  Recorder recorder(returned_, reason);
  engine_.observer = &recorder;
  engine_.explain = explain_reasons;
  engine_.attach(config_);
  Status status = Status::idle;
  for (int guard = 0;; ++guard) {
    if (guard > 1000000) throw std::runtime_error("tickOnce does not return (wake-up loop)");
    ++root_ticks_;
    EngineStop stop = engine_.run();
    while (stop.kind != EngineStop::Kind::root_returned) {
      if (stop.kind == EngineStop::Kind::split)
        throw std::runtime_error("TickRunner: an atom is unknown; give an assignment");
      if (stop.kind == EngineStop::Kind::abort) {
        engine_.observer = nullptr;
        throw std::runtime_error("the tree aborted (BehaviorTree.CPP would throw)" +
                                 (reason.empty() ? std::string() : ": " + reason));
      }
      int32_t choice = 0;
      if (!choices_.empty()) {
        choice = choices_.front();
        choices_.erase(choices_.begin());
      }
      engine_.set_pending_choice(choice);
      stop = engine_.run();
    }
    status = stop.status;
    // BT.CPP's wake-up signal is a latched flag, cleared only when tickOnce waits on it: a
    // signal from a tick that ended the tree (or from tickExactlyOnce) stays set.
    if (status != Status::running || exactly_once || !engine_.take_wake_up()) break;
  }
  // tickRoot resets the root after SUCCESS or FAILURE; a SKIPPED root keeps its status.
  if (status == Status::success || status == Status::failure) engine_.reset_status(tree_.root);
  engine_.advance_clock();
  engine_.observer = nullptr;
  return status;
}

Status TickRunner::tick_once() {
  return tick(false);
}
Status TickRunner::tick_exactly_once() {
  return tick(true);
}

std::vector<Status> TickRunner::returned_by(int32_t node) const {
  std::vector<Status> out;
  for (const auto& r : returned_)
    if (r.node == node) out.push_back(r.status);
  return out;
}

int32_t TickRunner::find_node(const std::string& label) const {
  for (std::size_t i = 0; i < tree_.info.size(); ++i)
    if (tree_.info[i].label == label) return static_cast<int32_t>(i);
  for (std::size_t i = 0; i < tree_.info.size(); ++i)
    if (tree_.info[i].type == label) return static_cast<int32_t>(i);
  return -1;
}

Status TickRunner::stored_status(int32_t node) {
  engine_.attach(config_);
  return engine_.status(node);
}

bool TickRunner::holds(const std::string& atom_text) {
  engine_.attach(config_);
  const GroundProblem& p = engine_.problem();
  for (AtomId a = 0; a < p.atom_count(); ++a)
    if (p.atom_text(a) == atom_text) return engine_.known(a) && engine_.value(a);
  return false;
}

std::string TickRunner::entry(const std::string& slot_name) {
  engine_.attach(config_);
  for (std::size_t i = 0; i < tree_.blackboard_names.size(); ++i) {
    if (tree_.blackboard_names[i] != slot_name) continue;
    const int32_t id = engine_.blackboard()[i];
    if (id < 0) return "(no value)";
    const ScriptValue& v = tree_.values->at(id).value;
    return fmt::format("{} {}", v.type_name(), v.shown());
  }
  throw std::runtime_error(fmt::format("no blackboard entry `{}`", slot_name));
}

void TickRunner::fire_event(const std::string& label) {
  engine_.attach(config_);
  const auto& events = engine_.problem().events();
  for (std::size_t e = 0; e < events.size(); ++e)
    if (events[e].label == label) {
      engine_.count_event(e);
      engine_.apply_effects(-1, events[e].effects);
      return;
    }
  throw std::runtime_error(fmt::format("no event `{}`", label));
}

}  // namespace btcheck::sim
