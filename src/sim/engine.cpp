#include "btcheck/sim/engine.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace btcheck::sim {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::idle:
      return "IDLE";
    case Status::running:
      return "RUNNING";
    case Status::success:
      return "SUCCESS";
    case Status::failure:
      return "FAILURE";
    case Status::skipped:
      return "SKIPPED";
  }
  return "IDLE";
}

ConfigLayout::ConfigLayout(const CompiledTree& tree) {
  const int atoms = tree.problem->atom_count();
  world_words = std::max(1, (atoms + 63) / 64);
  nodes = static_cast<int32_t>(tree.nodes.size());
  slots = tree.slot_count;
  blackboard = static_cast<int32_t>(tree.blackboard_names.size());
  events = static_cast<int32_t>(tree.problem->events().size());
  max_stack = tree.max_depth + 1;
  status_off = 0;
  slots_off = status_off + (nodes + 3) / 4;
  bb_off = slots_off + slots;
  events_off = bb_off + blackboard;
  stack_off = events_off + events;
  misc_off = stack_off + max_stack;
  const int32_t int32_words = misc_off + kMiscCount;
  total_words = 2 * world_words + (int32_words + 1) / 2;
}

uint64_t Config::hash() const {
  // A multiply-rotate mix per word and a final avalanche: configurations differ in few bits,
  // so every bit must reach the whole hash. Four independent lanes (word i goes to lane
  // i % 4): one lane's chain of multiplications would make the hash of a fork's
  // configuration cost about 5 cycles a word.
  auto mix = [](uint64_t h, uint64_t w) {
    h ^= w * 0xFF51AFD7ED558CCDull;
    h = (h << 31) | (h >> 33);
    return h * 0xC4CEB9FE1A85EC53ull;
  };
  const uint64_t seed = 0x243F6A8885A308D3ull ^ (words_.size() * 0x9E3779B97F4A7C15ull);
  uint64_t lane[4] = {seed, seed ^ 0x13198A2E03707344ull, seed ^ 0xA4093822299F31D0ull,
                      seed ^ 0x082EFA98EC4E6C89ull};
  const std::size_t n = words_.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int l = 0; l < 4; ++l)
      lane[l] = mix(lane[l], words_[i + l]);
  for (int l = 0; i < n; ++i, ++l)
    lane[l] = mix(lane[l], words_[i]);
  uint64_t h = mix(mix(mix(lane[0], lane[1]), lane[2]), lane[3]);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 29;
  return h;
}

Engine::Engine(const CompiledTree& tree)
    : tree_(&tree),
      nodes_(tree.nodes.data()),
      child_nodes_(tree.child_nodes.data()),
      params_(tree.params.data()),
      actions_(tree.problem->actions().data()),
      layout_(tree) {}

Config Engine::initial_config() const {
  Config config(layout_);
  uint64_t* w = config.words();
  uint64_t* values = w;
  uint64_t* known = w + layout_.world_words;
  const GroundProblem& p = problem();
  for (int32_t i = 0; i < layout_.world_words; ++i)
    known[i] = ~uint64_t{0};
  for (AtomId a = 0; a < p.atom_count(); ++a)
    if (p.variable_of_atom(a) >= 0) known[a >> 6] &= ~(uint64_t{1} << (a & 63));
  for (AtomId a : p.initially_true())
    values[a >> 6] |= uint64_t{1} << (a & 63);
  // Bits past the last atom stay "known, false" so equal states compare equal.
  int32_t* ints = reinterpret_cast<int32_t*>(w + 2 * layout_.world_words);
  for (int32_t i = 0; i < layout_.blackboard; ++i)
    ints[layout_.bb_off + i] = tree_->blackboard_init[i];
  ints[layout_.misc_off + kPendingChoice] = -1;
  return config;
}

void Engine::attach(Config& config) {
  uint64_t* w = config.words();
  values_ = w;
  known_ = w + layout_.world_words;
  int32_t* ints = reinterpret_cast<int32_t*>(w + 2 * layout_.world_words);
  status_ = reinterpret_cast<Status*>(ints + layout_.status_off);
  slots_ = ints + layout_.slots_off;
  bb_ = ints + layout_.bb_off;
  events_ = ints + layout_.events_off;
  stack_ = ints + layout_.stack_off;
  misc_ = ints + layout_.misc_off;
}

Step Engine::tick_node(int32_t node) {
  NodeContext ctx(*this, node);
  const NodeKind* kind = nodes_[node].kind;
  const Step step = kind->tick(ctx);
  if (kind->traits.marks_running_on_tick) status_[node] = Status::running;
  return step;
}

std::string Engine::describe_pending_choice(int32_t option) {
  const int32_t node = stack_top();
  const NodeKind& kind = *nodes_[node].kind;
  // A kind that chooses should word its options; a new one that does not still gets a trace.
  if (!kind.describe_choice) return fmt::format("`{}`: option {}", tree_->info[node].label, option);
  NodeContext ctx(*this, node);
  return kind.describe_choice(ctx, option);
}

Step Engine::resume_node(int32_t node, Status child_status) {
  NodeContext ctx(*this, node);
  return nodes_[node].kind->resume(ctx, child_status);
}

EngineStop Engine::run() {
  int32_t& depth = misc_[kStackLen];
  if (depth == 0) stack_[depth++] = tree_->root;
  int32_t node = stack_[depth - 1];
  here_depth_ = 0;
  deferred_count_ = 0;
  Step step = tick_node(node);
  for (;;) {
    switch (step.kind) {
      case Step::Kind::tick_child: {
        const int32_t next = child(node, step.value);
        if (deferred_count_ > 0) {
          // Ticked already by tick_child_here, from its parent's loop: go on with its step.
          const Deferred& d = deferred_[--deferred_count_];
          if (d.node != next) throw std::logic_error("tick_child_here: a child was not asked for");
          node = next;
          stack_[depth++] = node;
          step = d.step;
          break;
        }
        Status returned;
        if (tick_immediate(next, &returned)) {
          step = resume_node(node, returned);
          break;
        }
        // A node goes on the stack only when its tick does not finish at once (no tick sees
        // the stack): a leaf that returns is recorded and its parent resumed directly.
        step = tick_node(next);
        if (step.kind == Step::Kind::finish) {
          record_return(next, step.status);
          step = resume_node(node, step.status);
          break;
        }
        node = next;
        stack_[depth++] = node;
        break;
      }
      case Step::Kind::finish: {
        record_return(node, step.status);
        if (--depth == 0) return {EngineStop::Kind::root_returned, step.status, 0};
        stack_[depth] = 0;  // keep the unused stack zero: configurations compare bytewise
        node = stack_[depth - 1];
        step = resume_node(node, step.status);
        break;
      }
      case Step::Kind::split:
        return {EngineStop::Kind::split, Status::idle, step.value};
      case Step::Kind::choose:
        return {EngineStop::Kind::choose, Status::idle, step.value};
      case Step::Kind::abort:
        return {EngineStop::Kind::abort, Status::idle, node};
    }
  }
}

void Engine::halt_running(int32_t node) {
  NodeContext ctx(*this, node);
  const NodeKind* kind = nodes_[node].kind;
  if (kind->halt) kind->halt(ctx);
  if (observer) observer->on_halt(node);
}

void Engine::assign(int32_t variable, int32_t value) {
  const Variable& v = problem().variables()[variable];
  for (std::size_t i = 0; i < v.atoms.size(); ++i) {
    const AtomId a = v.atoms[i];
    if (known(a)) continue;  // written by an action since: its initial value no longer shows
    set_atom(a, v.group ? static_cast<int32_t>(i) == value : value == 1);
  }
}

void Engine::advance_clock() {
  for (int32_t slot : tree_->timer_slots)
    if (slots_[slot] > 0) --slots_[slot];
}

namespace {

struct Evaluator {
  const FormulaNode* nodes;
  const Engine& engine;
  bool every_reason = false;  // explain(): every false conjunct, not only the first

  Truth eval(int32_t i, AtomId* unknown) const {
    const FormulaNode& n = nodes[i];
    switch (n.op) {
      case FormulaNode::Op::truth:
        return Truth::true_;
      case FormulaNode::Op::falsity:
        return Truth::false_;
      case FormulaNode::Op::atom:
        return engine.atom_truth(n.arg, unknown);
      case FormulaNode::Op::negation: {
        const Truth t = eval(i + 1, unknown);
        return t == Truth::unknown ? t : (t == Truth::true_ ? Truth::false_ : Truth::true_);
      }
      case FormulaNode::Op::conjunction:
      case FormulaNode::Op::disjunction: {
        const bool conj = n.op == FormulaNode::Op::conjunction;
        const Truth absorbing = conj ? Truth::false_ : Truth::true_;
        Truth result = conj ? Truth::true_ : Truth::false_;
        AtomId first = -1;
        int32_t j = i + 1;
        for (int32_t k = 0; k < n.children; ++k) {
          AtomId u = -1;
          const Truth t = eval(j, &u);
          if (t == absorbing) return t;
          if (t == Truth::unknown && first < 0) {
            first = u;
            result = Truth::unknown;
          }
          j += nodes[j].size;
        }
        if (result == Truth::unknown) *unknown = first;
        return result;
      }
      case FormulaNode::Op::at_most:
      case FormulaNode::Op::at_least: {
        int32_t yes = 0, maybe = 0;
        AtomId first = -1;
        int32_t j = i + 1;
        for (int32_t k = 0; k < n.children; ++k) {
          AtomId u = -1;
          const Truth t = eval(j, &u);
          if (t == Truth::true_) ++yes;
          if (t == Truth::unknown) {
            ++maybe;
            if (first < 0) first = u;
          }
          j += nodes[j].size;
        }
        Truth result;
        if (n.op == FormulaNode::Op::at_most)
          result =
              yes > n.arg ? Truth::false_ : (yes + maybe <= n.arg ? Truth::true_ : Truth::unknown);
        else
          result =
              yes >= n.arg ? Truth::true_ : (yes + maybe < n.arg ? Truth::false_ : Truth::unknown);
        if (result == Truth::unknown) *unknown = first;
        return result;
      }
    }
    return Truth::unknown;
  }

  // Children's entry indices of node i.
  std::vector<int32_t> children(int32_t i) const {
    std::vector<int32_t> out;
    int32_t j = i + 1;
    for (int32_t k = 0; k < nodes[i].children; ++k) {
      out.push_back(j);
      j += nodes[j].size;
    }
    return out;
  }

  std::string text(int32_t i) const {
    const FormulaNode& n = nodes[i];
    const GroundProblem& p = engine.problem();
    auto list = [&](const char* head) {
      std::string out = fmt::format("({}", head);
      for (int32_t c : children(i)) {
        out += ' ';
        out += text(c);
      }
      out += ')';
      return out;
    };
    switch (n.op) {
      case FormulaNode::Op::truth:
        return "(and)";
      case FormulaNode::Op::falsity:
        return "(or)";
      case FormulaNode::Op::atom:
        return p.atom_text(n.arg);
      case FormulaNode::Op::negation:
        return fmt::format("(not {})", text(i + 1));
      case FormulaNode::Op::conjunction:
        return list("and");
      case FormulaNode::Op::disjunction:
        return list("or");
      case FormulaNode::Op::at_most:
        return list(("at-most " + std::to_string(n.arg)).c_str());
      case FormulaNode::Op::at_least:
        return list(("at-least " + std::to_string(n.arg)).c_str());
    }
    return "?";
  }

  Truth value_of(int32_t i) const {
    AtomId u = -1;
    return eval(i, &u);
  }

  // True when node i reads no atom: its value is fixed (a constant, a connective of constants).
  bool is_constant(int32_t i) const {
    const FormulaNode& n = nodes[i];
    switch (n.op) {
      case FormulaNode::Op::truth:
      case FormulaNode::Op::falsity:
        return true;
      case FormulaNode::Op::negation:
        return is_constant(i + 1);
      case FormulaNode::Op::conjunction:
      case FormulaNode::Op::disjunction: {
        for (int32_t c : children(i))
          if (!is_constant(c)) return false;
        return true;
      }
      default:
        return false;
    }
  }

  // Why node i is false (wanted == false) or true (wanted == true), shortest reason first.
  std::string explain(int32_t i, bool wanted_false) const {
    const FormulaNode& n = nodes[i];
    const GroundProblem& p = engine.problem();
    switch (n.op) {
      case FormulaNode::Op::truth:
      case FormulaNode::Op::falsity:
        return fmt::format("`{}` is {}", text(i), wanted_false ? "false" : "true");
      case FormulaNode::Op::atom: {
        std::string out =
            fmt::format("`{}` is {}", p.atom_text(n.arg), wanted_false ? "false" : "true");
        const auto by = p.achievers(n.arg, wanted_false);
        if (!by.empty())
          out += fmt::format(" ({} can make it {})", fmt::format("`{}`", fmt::join(by, "`, `")),
                             wanted_false ? "true" : "false");
        return out;
      }
      case FormulaNode::Op::negation:
        return explain(i + 1, !wanted_false);
      case FormulaNode::Op::conjunction:
      case FormulaNode::Op::disjunction: {
        const bool conj = n.op == FormulaNode::Op::conjunction;
        // A false conjunction (true disjunction) has one child that decides it; with
        // every_reason a false conjunction lists each false child.
        if (conj == wanted_false && every_reason && conj) {
          std::string out;
          for (int32_t c : children(i))
            if (value_of(c) == Truth::false_)
              out += (out.empty() ? "" : " and ") + explain(c, true);
          if (!out.empty()) return out;
        }
        if (conj == wanted_false) {
          for (int32_t c : children(i))
            if (value_of(c) == (wanted_false ? Truth::false_ : Truth::true_))
              return explain(c, wanted_false);
        }
        // Every child counts; constants (type traits, `=`, what simplification left of them)
        // say nothing the reader can change, and a literal two children share is said once.
        std::vector<std::string> parts;
        for (int32_t c : children(i)) {
          if (is_constant(c)) continue;
          std::string part = explain(c, wanted_false);
          if (std::find(parts.begin(), parts.end(), part) == parts.end())
            parts.push_back(std::move(part));
        }
        return parts.empty() ? fmt::format("`{}` is {}", text(i), wanted_false ? "false" : "true")
                             : fmt::format("{}", fmt::join(parts, " and "));
      }
      case FormulaNode::Op::at_most:
      case FormulaNode::Op::at_least: {
        std::vector<std::string> holding;
        for (int32_t c : children(i))
          if (value_of(c) == Truth::true_) holding.push_back(text(c));
        std::string list;
        for (const auto& h : holding)
          list += fmt::format("{}`{}`", list.empty() ? "" : ", ", h);
        // The count against the bound, then which cases make it (the ones to change).
        return fmt::format("`{}` is {}: {} of its {} cases hold ({} {} {}){}{}", text(i),
                           wanted_false ? "false" : "true", holding.size(), n.children,
                           n.op == FormulaNode::Op::at_most ? "at most" : "at least", n.arg,
                           n.op == FormulaNode::Op::at_most ? "may" : "must",
                           holding.empty() ? "" : ": ", list);
      }
    }
    return "?";
  }
};

}  // namespace

Truth Engine::evaluate(FormulaId formula, AtomId* first_unknown) const {
  if (formula == kNoFormula) return Truth::true_;
  const FormulaNode& n = problem().formula_nodes()[formula];
  // The common cases without recursion: a constant, a single atom, or a conjunction of
  // literals (most preconditions); anything else goes to the general evaluator.
  switch (n.op) {
    case FormulaNode::Op::truth:
      return Truth::true_;
    case FormulaNode::Op::falsity:
      return Truth::false_;
    case FormulaNode::Op::atom:
      return atom_truth(n.arg, first_unknown);
    case FormulaNode::Op::conjunction:
      if (n.size <= 2 * n.children + 1) {  // only atoms and negated atoms below
        const FormulaNode* child = &n + 1;
        const FormulaNode* end = &n + n.size;
        Truth result = Truth::true_;
        AtomId first = -1;
        for (; child < end; child += child->size) {
          const bool negated = child->op == FormulaNode::Op::negation;
          const FormulaNode& atom = negated ? child[1] : *child;
          if (atom.op != FormulaNode::Op::atom) goto general;
          if (!known(atom.arg)) {
            if (first < 0) first = atom.arg;
            result = Truth::unknown;
          } else if (value(atom.arg) == negated) {
            return Truth::false_;
          }
        }
        if (result == Truth::unknown) *first_unknown = first;
        return result;
      }
      break;
    default:
      break;
  }
general:
  Evaluator evaluator{problem().formula_nodes().data(), *this, false};
  return evaluator.eval(formula, first_unknown);
}

std::string Engine::explain_false(FormulaId formula) const {
  if (formula == kNoFormula) return "the formula is true";
  Evaluator evaluator{problem().formula_nodes().data(), *this, false};
  return evaluator.explain(formula, true);
}

std::string Engine::explain_every_false(FormulaId formula) const {
  if (formula == kNoFormula) return "the formula is true";
  Evaluator evaluator{problem().formula_nodes().data(), *this, true};
  return evaluator.explain(formula, true);
}

std::string formula_text(const Engine& engine, FormulaId formula) {
  if (formula == kNoFormula) return "(and)";
  Evaluator evaluator{engine.problem().formula_nodes().data(), engine, false};
  return evaluator.text(formula);
}

bool Engine::effects_decidable(const std::vector<GroundEffect>& effects, AtomId* unknown) const {
  for (const auto& effect : effects) {
    if (effect.condition == kNoFormula) continue;
    if (evaluate(effect.condition, unknown) == Truth::unknown) return false;
  }
  return true;
}

void Engine::apply_effects(int32_t node, const std::vector<GroundEffect>& effects) {
  // PDDL semantics: every condition is read in the state before the action, then all deletes
  // are applied, then all adds (an atom both deleted and added ends true).
  const bool report = observer != nullptr && explain;
  const bool conditional = std::any_of(effects.begin(), effects.end(), [](const GroundEffect& e) {
    return e.condition != kNoFormula;
  });
  if (!conditional && !report) {
    for (const auto& effect : effects)
      for (AtomId a : effect.del)
        set_atom(a, false);
    for (const auto& effect : effects)
      for (AtomId a : effect.add)
        set_atom(a, true);
    return;
  }
  std::vector<uint8_t>& applies = scratch_applies_;
  applies.assign(effects.size(), 1);
  for (std::size_t e = 0; e < effects.size(); ++e) {
    if (effects[e].condition == kNoFormula) continue;
    AtomId u = -1;
    applies[e] = evaluate(effects[e].condition, &u) == Truth::true_;
  }
  std::vector<AtomId> added, deleted;
  if (report) {
    // What changes, for the trace: atoms whose value (or knowledge of it) changes.
    std::vector<AtomId> adds;
    for (std::size_t e = 0; e < effects.size(); ++e)
      if (applies[e]) adds.insert(adds.end(), effects[e].add.begin(), effects[e].add.end());
    for (std::size_t e = 0; e < effects.size(); ++e) {
      if (!applies[e]) continue;
      for (AtomId a : effects[e].del)
        if ((!known(a) || value(a)) && std::find(adds.begin(), adds.end(), a) == adds.end() &&
            std::find(deleted.begin(), deleted.end(), a) == deleted.end())
          deleted.push_back(a);
    }
    for (AtomId a : adds)
      if ((!known(a) || !value(a)) && std::find(added.begin(), added.end(), a) == added.end())
        added.push_back(a);
  }
  for (std::size_t e = 0; e < effects.size(); ++e)
    if (applies[e])
      for (AtomId a : effects[e].del)
        set_atom(a, false);
  for (std::size_t e = 0; e < effects.size(); ++e)
    if (applies[e])
      for (AtomId a : effects[e].add)
        set_atom(a, true);
  if (report && (!added.empty() || !deleted.empty())) observer->on_effects(node, added, deleted);
}

}  // namespace btcheck::sim
