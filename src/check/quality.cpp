#include "btcheck/check/quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include <fmt/format.h>

#include "btcheck/plan/planner.hpp"
#include "btcheck/sim/runner.hpp"

namespace btcheck::check {
namespace {

constexpr double kDimension = 20;

double rounded(double score) {
  return std::round(std::clamp(score, 0.0, kDimension) * 10) / 10;
}

// --- the tree's shape, SubTrees expanded ----------------------------------------------------

struct Shape {
  int depth = 0;         // of the deepest leaf, the root at 1
  int widest = 0;        // the most children of one node
  int redundant = 0;     // a Sequence directly in a Sequence (Fallback in Fallback), unnamed
  int can_fail = 0;      // actions that have failure outcomes in the domain
  int fail_handled = 0;  // ... whose FAILURE an ancestor catches
};

bool is_fallback(const std::string& type) {
  return type == "Fallback" || type == "ReactiveFallback";
}
bool is_retry(const std::string& type) {
  return type == "RetryUntilSuccessful" || type == "RecoveryNode" || type == "TryCatch";
}
bool is_flattenable(const std::string& type) {
  return type == "Sequence" || type == "ReactiveSequence" || is_fallback(type);
}

class ShapeWalk {
 public:
  ShapeWalk(const tree::TreeDocument& document, const domain::Domain& domain) : domain_(domain) {
    for (const tree::BehaviorTree& t : document.trees)
      trees_.emplace(t.id, &t);
  }

  Shape run(const tree::BehaviorTree& main) {
    walk(main.root, 1, false, 0);
    return shape_;
  }

 private:
  // `handled`: a FAILURE here is caught by an ancestor (a Fallback with a later child, a
  // retry, the condition of an IfThenElse or WhileDoElse).
  void walk(const tree::Node& node, int depth, bool handled, int expansions) {
    if (++visits_ > kMaxVisits) return;  // a huge expansion: the shape of its first part
    if (node.type == "SubTree") {
      const auto it = trees_.find(node.subtree_id);
      if (it != trees_.end() && expansions < 64)
        walk(it->second->root, depth + 1, handled, expansions + 1);
      return;
    }
    shape_.depth = std::max(shape_.depth, depth);
    shape_.widest = std::max(shape_.widest, static_cast<int>(node.children.size()));
    if (node.children.empty()) {
      const domain::Action* action = domain_.find_action(node.type);
      if (action != nullptr && !action->failure_outcomes.empty()) {
        ++shape_.can_fail;
        if (handled) ++shape_.fail_handled;
      }
      return;
    }
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      const tree::Node& child = node.children[i];
      if (is_flattenable(node.type) && child.type == node.type && child.name.empty())
        ++shape_.redundant;
      const bool caught = (is_fallback(node.type) && i + 1 < node.children.size()) ||
                          is_retry(node.type) ||
                          ((node.type == "IfThenElse" || node.type == "WhileDoElse") && i == 0);
      walk(child, depth + 1, handled || caught, expansions);
    }
  }

  static constexpr int kMaxVisits = 200000;
  const domain::Domain& domain_;
  std::map<std::string, const tree::BehaviorTree*, std::less<>> trees_;
  Shape shape_;
  int visits_ = 0;
};

// --- repeated structure, in the document as written -----------------------------------------

// Subtrees of at least kRepeatSize nodes that occur more than once as written (not through a
// SubTree), counted once per structure and not again for their own parts. A structure is keyed
// by a hash of its type, ports and children's keys: a text key would grow with the square of a
// deep tree's size.
class Repeats {
 public:
  int count(const tree::TreeDocument& document) {
    for (const tree::BehaviorTree& t : document.trees)
      form(t.root);
    std::vector<const Form*> by_size;
    for (const auto& [key, f] : forms_)
      by_size.push_back(&f);
    std::sort(by_size.begin(), by_size.end(), [](const Form* a, const Form* b) {
      return a->size != b->size ? a->size > b->size : a->key < b->key;
    });
    int repeated = 0;
    for (const Form* f : by_size) {
      if (f->occurrences < 2 || f->size < kRepeatSize || covered_.count(f->key)) continue;
      ++repeated;
      cover(*f);
    }
    return repeated;
  }

  int nodes() const { return nodes_; }

 private:
  struct Form {
    uint64_t key = 0;
    int size = 0;
    int occurrences = 0;
    std::vector<uint64_t> children;
  };

  static uint64_t mix(uint64_t h, uint64_t v) {
    return (h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2))) * 0xff51afd7ed558ccdULL;
  }
  static uint64_t text_hash(std::string_view text) {
    uint64_t h = 1469598103934665603ULL;  // FNV-1a: the same on every run and machine
    for (const char c : text)
      h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    return h;
  }

  const Form& form(const tree::Node& node) {
    ++nodes_;
    Form f;
    f.size = 1;
    uint64_t key = mix(text_hash(node.type), text_hash(node.subtree_id));
    for (const tree::Port& p : node.ports)
      key = mix(mix(key, text_hash(p.name)), text_hash(p.value));
    for (const tree::Node& child : node.children) {
      const Form& c = form(child);
      f.size += c.size;
      key = mix(key, c.key);
      f.children.push_back(c.key);
    }
    f.key = mix(key, node.children.size());
    const uint64_t stored_key = f.key;
    Form& stored = forms_.try_emplace(stored_key, std::move(f)).first->second;
    ++stored.occurrences;
    return stored;
  }

  void cover(const Form& f) {
    for (const uint64_t child : f.children)
      if (covered_.insert(child).second) cover(forms_.at(child));
  }

  static constexpr int kRepeatSize = 4;
  std::map<uint64_t, Form> forms_;
  std::set<uint64_t> covered_;
  int nodes_ = 0;
};

// --- the dimensions --------------------------------------------------------------------------

QualityDimension logic(const sim::SimulationResult& result) {
  const uint64_t all = std::max<uint64_t>(result.initial_states, 1);
  const uint64_t good = result.counts[static_cast<std::size_t>(sim::Verdict::good)];
  std::string why = fmt::format("good in {} of {} initial states", good, result.initial_states);
  std::vector<std::string> others;
  for (const sim::Verdict v :
       {sim::Verdict::bad_logic, sim::Verdict::unreachable, sim::Verdict::stuck})
    if (const uint64_t n = result.counts[static_cast<std::size_t>(v)]; n > 0)
      others.push_back(fmt::format("{} {}", to_string(v), n));
  if (!others.empty()) why += fmt::format(" ({})", fmt::join(others, ", "));
  return {"logic", "logic and task completion",
          rounded(kDimension * static_cast<double>(good) / static_cast<double>(all)), why};
}

QualityDimension structure(const Shape& shape) {
  const int deep = std::min(8, 2 * std::max(0, shape.depth - 6));
  const int wide = std::min(4, std::max(0, shape.widest - 10));
  const int redundant = std::min(8, shape.redundant);
  std::string why =
      fmt::format("depth {}, at most {} children per node", shape.depth, shape.widest);
  std::vector<std::string> lost;
  if (deep > 0) lost.push_back(fmt::format("-{} for the depth beyond 6", deep));
  if (wide > 0) lost.push_back(fmt::format("-{} for more than 10 children", wide));
  if (redundant > 0)
    lost.push_back(fmt::format("-{} for {} control nodes nested in one of their own kind",
                               redundant, shape.redundant));
  why += lost.empty() ? ", no redundant nesting" : fmt::format(" ({})", fmt::join(lost, ", "));
  return {"structure", "structure and readability", rounded(kDimension - deep - wide - redundant),
          why};
}

// Actions the tree executes from the nominal state, and the planner's plan from it.
QualityDimension efficiency(const sim::TreeSimulation& simulated,
                            std::optional<std::size_t> shortest_plan) {
  QualityDimension out{"efficiency", "efficiency and performance", 0, ""};
  sim::TickRunner runner(simulated.compiled);
  int executed = 0;
  sim::Status status = sim::Status::running;
  try {
    for (int tick = 0; tick < 10000 && status == sim::Status::running; ++tick) {
      status = runner.tick_once();
      for (const auto& r : runner.returned())
        if (simulated.compiled.info[static_cast<std::size_t>(r.node)].is_action &&
            (r.status == sim::Status::success || r.status == sim::Status::failure))
          ++executed;
    }
  } catch (const std::exception&) {
    status = sim::Status::running;  // a tickOnce that never returns: the run does not finish
  }
  if (status != sim::Status::success) {
    out.why = "the run from the nominal initial state does not succeed";
    return out;
  }
  if (!shortest_plan) {
    out.score = kDimension;
    out.why = fmt::format(
        "{} actions executed from the nominal initial state; the planner has "
        "no plan to compare with",
        executed);
    return out;
  }
  const auto shortest = static_cast<double>(*shortest_plan);
  out.score = rounded(executed == 0 ? kDimension : kDimension * std::min(1.0, shortest / executed));
  out.why = fmt::format(
      "{} actions executed from the nominal initial state, the shortest plan "
      "has {}",
      executed, *shortest_plan);
  return out;
}

QualityDimension robustness(const Shape& shape) {
  if (shape.can_fail == 0)
    return {"robustness", "error handling and robustness", kDimension,
            "no action in the tree has a failure outcome in this domain"};
  return {"robustness", "error handling and robustness",
          rounded(kDimension * shape.fail_handled / shape.can_fail),
          fmt::format("{} of {} actions that can fail have their failure handled (a Fallback "
                      "alternative, a retry, an if-then-else)",
                      shape.fail_handled, shape.can_fail)};
}

QualityDimension maintainability(const tree::TreeDocument& document) {
  Repeats repeats;
  const int repeated = repeats.count(document);
  const int nodes = repeats.nodes();
  const int trees = static_cast<int>(document.trees.size());
  const int wanted = (nodes + 14) / 15;  // a subtree per 15 nodes
  const double modularity =
      nodes <= 15 ? 10.0 : 10.0 * std::min(1.0, static_cast<double>(trees) / wanted);
  const double reuse = std::max(0.0, 10.0 - 2.0 * repeated);
  std::string why = fmt::format("{} nodes in {} tree{}", nodes, trees, trees == 1 ? "" : "s");
  why += nodes <= 15 ? " (small enough to read as one)"
                     : fmt::format(" (about one per 15 nodes is {})", wanted);
  why += repeated == 0 ? ", no structure written twice"
                       : fmt::format(
                             ", {} structure{} of 4+ nodes written more than once "
                             "instead of as a SubTree",
                             repeated, repeated == 1 ? "" : "s");
  return {"maintainability", "scalability and maintainability", rounded(modularity + reuse), why};
}

const tree::BehaviorTree& main_tree(const tree::TreeDocument& document) {
  for (const tree::BehaviorTree& t : document.trees)
    if (t.id == document.main_tree) return t;
  return document.trees.front();
}

}  // namespace

std::vector<domain::GroundAtom> nominal_initial_state(const domain::Task& task) {
  std::vector<domain::GroundAtom> state = task.init;
  for (const auto& group : task.one_of)
    if (!group.empty()) state.push_back(group.front());
  return state;
}

std::optional<std::size_t> shortest_plan_length(const domain::DomainAndTask& task) {
  plan::PlanOptions options;
  options.search = plan::SearchKind::optimal;
  options.max_seconds = 0;  // no time limit: the state limit keeps the answer deterministic
  options.max_states = 5000;
  options.initial_state = nominal_initial_state(task.task);
  try {
    const plan::PlanResult plan = plan::find_plan(task.domain, task.task, options);
    if (plan.status == plan::PlanStatus::solved) return plan.steps.size();
  } catch (const InputError&) {
    // A domain the planner cannot plan over: nothing to compare with.
  }
  return std::nullopt;
}

QualityScore quality_score(const tree::TreeDocument& document, const sim::TreeSimulation& simulated,
                           const domain::DomainAndTask& task,
                           std::optional<std::size_t> shortest_plan) {
  QualityScore out;
  if (document.trees.empty()) return out;
  const Shape shape = ShapeWalk(document, task.domain).run(main_tree(document));
  out.dimensions = {logic(simulated.result), structure(shape), efficiency(simulated, shortest_plan),
                    robustness(shape), maintainability(document)};
  for (const QualityDimension& d : out.dimensions)
    out.total += d.score;
  out.total = std::round(out.total * 10) / 10;
  return out;
}

nlohmann::ordered_json quality_json(const QualityScore& score) {
  nlohmann::ordered_json out;
  out["total"] = score.total;
  nlohmann::ordered_json dimensions = nlohmann::ordered_json::object();
  for (const QualityDimension& d : score.dimensions)
    dimensions[d.key] = {{"name", d.name}, {"score", d.score}, {"why", d.why}};
  out["dimensions"] = std::move(dimensions);
  return out;
}

}  // namespace btcheck::check
