#include "plan/formula_text.hpp"

#include <fmt/format.h>

namespace btcheck::plan {

using domain::Formula;
using Binding = sim::GroundProblem::Binding;

namespace {

std::string term_text(const domain::Term& t, const Binding& binding,
                      const sim::GroundProblem& problem) {
  if (t.kind == domain::Term::Kind::constant) return t.name;
  for (auto it = binding.rbegin(); it != binding.rend(); ++it)
    if (it->first == t.name) return problem.object_name(it->second);
  return "?" + t.name;
}

}  // namespace

// `f` in PDDL syntax with the bound variables replaced by their objects.
std::string formula_text(const Formula& f, const Binding& b, const sim::GroundProblem& p) {
  using K = Formula::Kind;
  auto children = [&](const char* head) {
    std::string out = std::string("(") + head;
    for (const auto& c : f.children)
      out += " " + formula_text(c, b, p);
    return out + ")";
  };
  auto variables = [&] {
    std::string out = "(";
    for (std::size_t i = 0; i < f.variables.size(); ++i)
      out += (i ? " ?" : "?") + f.variables[i].name + " - " + f.variables[i].type;
    return out + ")";
  };
  switch (f.kind) {
    case K::truth:
      return "(and)";
    case K::falsity:
      return "(or)";
    case K::atom:
    case K::equal: {
      std::string out = "(" + (f.kind == K::equal ? std::string("=") : f.predicate);
      for (const auto& t : f.args)
        out += " " + term_text(t, b, p);
      return out + ")";
    }
    case K::negation:
      return children("not");
    case K::conjunction:
      return children("and");
    case K::disjunction:
      return children("or");
    case K::implication:
      return children("imply");
    case K::forall:
      return "(forall " + variables() + " " + formula_text(f.children.at(0), b, p) + ")";
    case K::exists:
      return "(exists " + variables() + " " + formula_text(f.children.at(0), b, p) + ")";
    case K::at_most:
    case K::at_least: {
      std::string out =
          fmt::format("({} {} ", f.kind == K::at_most ? "at-most" : "at-least", f.bound);
      if (!f.variables.empty()) out += variables() + " ";
      for (std::size_t i = 0; i < f.children.size(); ++i)
        out += (i ? " " : "") + formula_text(f.children[i], b, p);
      return out + ")";
    }
  }
  return "(and)";
}

Formula substitute(Formula f, const std::map<std::string, std::string>& values) {
  for (auto& t : f.args) {
    if (t.kind != domain::Term::Kind::variable) continue;
    bool shadowed = false;
    for (const auto& v : f.variables)
      shadowed = shadowed || v.name == t.name;
    if (const auto it = values.find(t.name); it != values.end() && !shadowed)
      t = domain::Term::constant(it->second, t.where);
  }
  std::map<std::string, std::string> inner = values;
  for (const auto& v : f.variables)
    inner.erase(v.name);
  for (auto& c : f.children)
    c = substitute(std::move(c), inner);
  return f;
}

}  // namespace btcheck::plan
