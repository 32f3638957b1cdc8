#include "btcheck/plan/validate.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "btcheck/plan/task.hpp"
#include "plan/formula_text.hpp"

namespace btcheck::plan {

using domain::Formula;
using Binding = sim::GroundProblem::Binding;

namespace {

constexpr std::size_t kAchieversShown = 5;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string shortened(std::string text) {
  constexpr std::size_t kShown = 200;
  if (text.size() > kShown) text = text.substr(0, kShown) + "...";
  return text;
}

// A false part of a formula, as small as the conjunctions and universal quantifiers let it be.
struct FalsePart {
  const Formula* formula = nullptr;
  Binding binding;
};

class Replay {
  static GroundingLimits from(const std::vector<domain::GroundAtom>* initial_state) {
    GroundingLimits limits;
    limits.initial_state = initial_state;
    return limits;
  }

 public:
  Replay(const domain::Domain& domain, const domain::Task& task,
         const std::vector<domain::GroundAtom>* initial_state)
      : domain_(domain), task_(domain, task, from(initial_state)), state_(task_.initial_state()) {}

  PlanCheck run(const std::vector<WrittenStep>& plan);

 private:
  bool holds_now(const Formula& f, const Binding& b) {
    const FormulaId id = task_.problem().ground_formula(f, b);
    fit_state();
    return task_.evaluate(id, state_.data());
  }
  void fit_state() { state_.resize(static_cast<std::size_t>(task_.current_words()), 0); }
  FalsePart false_part(const Formula& f, const Binding& b);
  std::string achievers_help(const FalsePart& part, const std::string& before);
  bool resolve_step(const WrittenStep& step, std::size_t number, int& action,
                    std::vector<int>& args, PlanCheck& check);
  void goal_problems(PlanCheck& check);
  Diagnostic problem(const SourceLocation& where, std::string message, std::string help) const {
    Diagnostic d;
    d.rule_id = "plan";
    d.severity = Severity::error;
    d.message = std::move(message);
    d.begin = where;
    d.help = std::move(help);
    return d;
  }

  const domain::Domain& domain_;
  PlanningTask task_;
  State state_;
};

FalsePart Replay::false_part(const Formula& f, const Binding& b) {
  using K = Formula::Kind;
  if (f.kind == K::conjunction) {
    for (const auto& child : f.children)
      if (!holds_now(child, b)) return false_part(child, b);
  }
  if (f.kind == K::forall && !f.children.empty()) {
    std::vector<std::vector<int>> choices;
    for (const auto& v : f.variables)
      choices.push_back(task_.problem().objects_of_type(v.type));
    std::optional<FalsePart> found;
    sim::for_each_combination(choices, [&](const std::vector<int>& values) {
      if (found) return;
      Binding inner = b;
      for (std::size_t i = 0; i < values.size(); ++i)
        inner.emplace_back(f.variables[i].name, values[i]);
      if (!holds_now(f.children.front(), inner)) found = false_part(f.children.front(), inner);
    });
    if (found) return *found;
  }
  return {&f, b};
}

// Which operators make the false literal hold: adders of a missing atom, deleters of an atom
// that must be false. Those applicable now come first.
std::string Replay::achievers_help(const FalsePart& part, const std::string& before) {
  const Formula& f = *part.formula;
  const bool negative = f.kind == Formula::Kind::negation && !f.children.empty() &&
                        f.children.front().kind == Formula::Kind::atom;
  const Formula* atom = negative ? &f.children.front() : &f;
  if (atom->kind != Formula::Kind::atom) {
    return "this part of the formula must hold; the steps before " + before +
           " do not make it true";
  }
  const domain::Predicate* decl = domain_.find_predicate(atom->predicate);
  if (decl != nullptr && decl->is_trait()) {
    return "`" + atom->predicate + "` never changes: " + decl->description;
  }
  const FormulaId id = task_.problem().ground_formula(*atom, part.binding);
  fit_state();
  const auto& node = task_.problem().formula_nodes()[id];
  if (node.op != sim::FormulaNode::Op::atom) return "";
  const AtomId target = node.arg;
  std::vector<std::string> now, later;
  for (const Operator& op : task_.operators()) {
    bool achieves = false;
    for (const auto& effect : op.effects) {
      const auto& atoms = negative ? effect.del : effect.add;
      achieves = achieves || std::find(atoms.begin(), atoms.end(), target) != atoms.end();
    }
    if (!achieves) continue;
    (task_.applicable(op, state_.data()) ? now : later).push_back(op.name);
  }
  const std::string literal = "`" + formula_text(f, part.binding, task_.problem()) + "`";
  if (now.empty() && later.empty()) {
    return fmt::format("no action makes {} {} from the initial state", literal,
                       negative ? "hold (none deletes the atom)" : "true");
  }
  std::vector<std::string> shown;
  for (const auto* list : {&now, &later})
    for (const auto& name : *list)
      if (shown.size() < kAchieversShown) shown.push_back(name);
  const std::size_t total = now.size() + later.size();
  std::string help = fmt::format(
      "{} is {} by {}{}", literal, negative ? "made true" : "added", fmt::join(shown, ", "),
      total > shown.size() ? fmt::format(" and {} more", total - shown.size()) : std::string());
  if (!now.empty()) {
    help += fmt::format("; {} {} applicable there: insert {} before {}", now.front(),
                        now.size() == 1 ? "is" : "(and others) are", now.size() == 1 ? "it" : "one",
                        before);
  } else {
    help += fmt::format("; none is applicable there, so more steps must come before {}", before);
  }
  return help;
}

bool Replay::resolve_step(const WrittenStep& step, std::size_t number, int& action,
                          std::vector<int>& args, PlanCheck& check) {
  const std::string where = fmt::format("step {} `{}`", number, shortened(step.text()));
  action = -1;
  std::vector<std::string> names;
  for (std::size_t a = 0; a < domain_.actions.size(); ++a) {
    names.push_back(domain_.actions[a].name);
    if (lower(domain_.actions[a].name) == lower(step.action)) action = static_cast<int>(a);
  }
  if (action < 0) {
    check.problems.push_back(
        problem(step.where,
                fmt::format("{}: unknown action `{}`{}", where, shortened(step.action),
                            did_you_mean(lower(step.action), names)),
                ""));
    return false;
  }
  const domain::Action& decl = domain_.actions[action];
  if (decl.params.size() != step.args.size()) {
    check.problems.push_back(
        problem(step.where,
                fmt::format("{}: `{}` takes {} argument{}, but {} {} given", where, decl.name,
                            decl.params.size(), decl.params.size() == 1 ? "" : "s",
                            step.args.size(), step.args.size() == 1 ? "is" : "are"),
                ""));
    return false;
  }
  const sim::GroundProblem& problem_ = task_.problem();
  const std::vector<std::string> objects = problem_.object_names();
  args.clear();
  for (std::size_t i = 0; i < step.args.size(); ++i) {
    int object = -1;
    for (std::size_t o = 0; o < objects.size(); ++o)
      if (lower(objects[o]) == lower(step.args[i])) object = static_cast<int>(o);
    const SourceLocation& at = i < step.arg_where.size() ? step.arg_where[i] : step.where;
    if (object < 0) {
      check.problems.push_back(
          problem(at,
                  fmt::format("{}: unknown object `{}`{}", where, shortened(step.args[i]),
                              did_you_mean(step.args[i], objects)),
                  ""));
      return false;
    }
    const std::string& type = decl.params[i].type;
    if (!domain_.is_subtype(problem_.object_type(object), type.empty() ? "object" : type)) {
      check.problems.push_back(problem(
          at,
          fmt::format("{}: argument {} of `{}` must be of type `{}`, but `{}` is of "
                      "type `{}`",
                      where, i + 1, decl.name, type, objects[object], problem_.object_type(object)),
          ""));
      return false;
    }
    args.push_back(object);
  }
  return true;
}

void Replay::goal_problems(PlanCheck& check) {
  const domain::Task& task = task_.task();
  std::vector<const Formula*> parts;
  if (task.goal.kind == Formula::Kind::conjunction) {
    for (const auto& child : task.goal.children)
      parts.push_back(&child);
  } else {
    parts.push_back(&task.goal);
  }
  const std::string after = check.steps == 0
                                ? std::string("in the initial state (the plan is empty)")
                                : fmt::format("after step {}, the plan's last", check.steps);
  for (const Formula* part : parts) {
    if (holds_now(*part, {})) continue;
    const FalsePart missing = false_part(*part, {});
    const std::string literal = formula_text(*missing.formula, missing.binding, task_.problem());
    const SourceLocation& at = missing.formula->where.known() ? missing.formula->where : task.where;
    check.problems.push_back(
        problem(at, fmt::format("the goal `{}` does not hold {}", shortened(literal), after),
                achievers_help(missing, "the end of the plan")));
  }
}

PlanCheck Replay::run(const std::vector<WrittenStep>& plan) {
  PlanCheck check;
  check.notes = task_.notes();
  std::vector<uint64_t> next;
  std::vector<int> args;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const WrittenStep& step = plan[i];
    const std::size_t number = i + 1;
    int action = -1;
    if (!resolve_step(step, number, action, args, check)) return check;
    Operator op = task_.make_operator(action, args);
    fit_state();
    if (!task_.applicable(op, state_.data())) {
      const domain::Action& decl = domain_.actions[action];
      Binding binding;
      for (std::size_t p = 0; p < decl.params.size(); ++p)
        binding.emplace_back(decl.params[p].name, args[p]);
      const FalsePart failing = false_part(decl.precondition, binding);
      const std::string literal = formula_text(*failing.formula, failing.binding, task_.problem());
      std::string message = fmt::format("step {} `{}`: the precondition `{}` does not hold", number,
                                        op.name, shortened(literal));
      if (failing.formula->where.known()) message += " (" + to_string(failing.formula->where) + ")";
      check.problems.push_back(
          problem(step.where, message, achievers_help(failing, fmt::format("step {}", number))));
      return check;
    }
    next.assign(state_.size(), 0);
    task_.apply(op, state_.data(), next.data());
    state_.swap(next);
    check.steps = number;
  }
  goal_problems(check);
  check.valid = check.problems.empty();
  return check;
}

}  // namespace

PlanCheck validate_plan(const domain::Domain& domain, const domain::Task& task,
                        const std::vector<WrittenStep>& plan,
                        const std::vector<domain::GroundAtom>* initial_state) {
  Replay replay(domain, task, initial_state);
  return replay.run(plan);
}

}  // namespace btcheck::plan
