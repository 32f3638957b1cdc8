#include "btcheck/report/simulation_report.hpp"

#include <fmt/format.h>

namespace btcheck::report {

using sim::Status;
using sim::TraceEvent;
using sim::Verdict;

namespace {

std::vector<std::string> statuses_of(uint8_t bits) {
  std::vector<std::string> out;
  for (Status s : {Status::running, Status::success, Status::failure, Status::skipped})
    if (bits & (1u << static_cast<unsigned>(s))) out.emplace_back(sim::to_string(s));
  return out;
}

std::string node_place(const sim::CompiledTree& tree, int32_t node) {
  if (node < 0) return "environment";
  return fmt::format("`{}` ({})", tree.info[node].label, sim::place_of(tree.info[node]));
}

nlohmann::ordered_json node_json(const sim::CompiledTree& tree, int32_t node) {
  const sim::NodeInfo& info = tree.info[node];
  nlohmann::ordered_json j;
  j["path"] = info.path;
  j["label"] = info.label;
  j["type"] = info.type;
  j["file"] = info.where.file;
  j["line"] = info.where.line;
  j["column"] = info.where.column;
  if (info.code_where.known()) {
    j["code_row"] = info.code_where.line;
    j["code_column"] = info.code_where.column;
  }
  return j;
}

// "run `open(fridge)`, `grasp(milk)` before `place_inside(milk, fridge)`", or empty without a
// repair hint.
std::string repair_hint(const sim::CompiledTree& tree, const sim::Counterexample& cx) {
  if (cx.repair.empty() || cx.failing_node < 0) return {};
  std::string out = "run ";
  for (std::size_t i = 0; i < cx.repair.size(); ++i)
    out += (i ? ", `" : "`") + cx.repair[i] + "`";
  return out + " before `" + tree.info[cx.failing_node].label + "`";
}

// A counterexample's initial state and environment choices, one line each, indented.
void describe_situation(const sim::Counterexample& cx, std::string_view indent, std::string& out) {
  if (!cx.initial_state.empty()) {
    out += fmt::format("{}initial state:", indent);
    for (const auto& a : cx.initial_state)
      out += fmt::format(" {}={}", a.atom, a.value ? "true" : "false");
    out += "\n";
  }
  for (const auto& c : cx.choices)
    out += fmt::format("{}environment: {}\n", indent, c);
}

std::string describe_counts(const sim::SimulationResult& r) {
  return fmt::format(
      "good {} · bad_logic {} · unreachable {} · stuck {}",
      r.counts[static_cast<int>(Verdict::good)], r.counts[static_cast<int>(Verdict::bad_logic)],
      r.counts[static_cast<int>(Verdict::unreachable)], r.counts[static_cast<int>(Verdict::stuck)]);
}

std::string trace_line(const sim::CompiledTree& tree, const TraceEvent& e) {
  switch (e.kind) {
    case TraceEvent::Kind::status:
      return fmt::format("{:<8} {}{}", sim::to_string(e.status), node_place(tree, e.node),
                         e.text.empty() ? "" : ": " + e.text);
    case TraceEvent::Kind::effects: {
      std::string out = "         effects:";
      for (const auto& a : e.added)
        out += " +" + a;
      for (const auto& d : e.deleted)
        out += " -" + d;
      return out;
    }
    case TraceEvent::Kind::outcome:
      return fmt::format("         outcome `{}` of {}", e.text, node_place(tree, e.node));
    case TraceEvent::Kind::event:
      return fmt::format("         event `{}`", e.text);
    case TraceEvent::Kind::halt:
      return fmt::format("HALTED   {}", node_place(tree, e.node));
  }
  return {};
}

}  // namespace

std::string render_simulation_text(const sim::CompiledTree& tree,
                                   const sim::SimulationResult& result,
                                   const SimulationReportOptions& options) {
  std::string out;
  // The headline counts the states of the verdict it names; the line below counts the others.
  const uint64_t failing = result.counts[static_cast<std::size_t>(result.verdict)];
  out += fmt::format("{}: {}", options.tree_file, sim::to_string(result.verdict));
  if (result.verdict == Verdict::good)
    out += result.initial_states == 1
               ? std::string(" in its one initial state\n")
               : fmt::format(" in all {} initial states\n", result.initial_states);
  else
    out += fmt::format(" in {} of {} initial state{}\n", failing, result.initial_states,
                       result.initial_states == 1 ? "" : "s");
  out += "  " + describe_counts(result) + "\n";
  const auto& variables = tree.problem->variables();
  if (!variables.empty()) {
    out += "  uncertain:";
    for (std::size_t i = 0; i < variables.size(); ++i)
      out += (i ? ", " : " ") + variables[i].describe(*tree.problem);
    out += "\n";
  }
  for (const auto& cx : result.counterexamples) {
    out += fmt::format("\ncounterexample ({}):\n", sim::to_string(cx.verdict));
    describe_situation(cx, "  ", out);
    out += "  reason: " + cx.reason + "\n";
    if (const std::string hint = repair_hint(tree, cx); !hint.empty())
      out += "  hint: " + hint +
             ": the shortest sequence of domain actions that makes its "
             "precondition hold from the state where it failed\n";
    if (options.trace) {
      out += "  trace:\n";
      int tick = 0;
      for (const auto& e : cx.trace) {
        if (e.tick != tick) {
          tick = e.tick;
          out += fmt::format("    tick {}\n", tick);
        }
        out += "      " + trace_line(tree, e) + "\n";
      }
    }
  }
  if (options.coverage) {
    std::size_t ticked = 0, nodes = 0;
    std::vector<std::string> never;
    for (const auto& c : result.coverage) {
      // The hidden decorator of pre/post-condition attributes is no node of the file.
      if (tree.nodes[c.node].kind->name == "@scripted") continue;
      ++nodes;
      if (c.ticked())
        ++ticked;
      else
        never.push_back(
            fmt::format("{} ({})", tree.info[c.node].label, sim::place_of(tree.info[c.node])));
    }
    out += fmt::format("\ncoverage: {} of {} nodes ticked", ticked, nodes);
    if (!never.empty()) {
      out += "; never ticked:";
      for (std::size_t i = 0; i < never.size() && i < 10; ++i)
        out += "\n  " + never[i];
      if (never.size() > 10) out += fmt::format("\n  ... and {} more", never.size() - 10);
    }
    out += "\n";
  }
  return out;
}

std::string render_simulation_feedback(const sim::CompiledTree& tree,
                                       const sim::SimulationResult& result,
                                       const SimulationReportOptions& options,
                                       const std::string& answer_format) {
  std::string out;
  const uint64_t failing = result.initial_states - result.counts[0];
  if (result.verdict == Verdict::good) {
    out += fmt::format(
        "The simulation of {} found no problem: the goal holds in {}.\n", options.tree_file,
        result.initial_states == 1 ? std::string("its one initial state")
                                   : fmt::format("all {} initial states", result.initial_states));
    return out;
  }
  out +=
      fmt::format("The simulation of {} found problems: {} in {} of {} initial state{} ({}).\n",
                  options.tree_file, sim::to_string(result.verdict), failing, result.initial_states,
                  result.initial_states == 1 ? "" : "s", describe_counts(result));
  int number = 0;
  for (const auto& cx : result.counterexamples) {
    out += fmt::format("{}. {}", ++number, sim::to_string(cx.verdict));
    if (cx.failing_node >= 0 && tree.info[cx.failing_node].code_where.known())
      out += fmt::format(", line {} of the code", tree.info[cx.failing_node].code_where.line);
    else if (cx.failing_node >= 0 && tree.info[cx.failing_node].where.known())
      out += fmt::format(", line {}", tree.info[cx.failing_node].where.line);
    out += ": " + cx.reason + "\n";
    describe_situation(cx, "   ", out);
    if (const std::string hint = repair_hint(tree, cx); !hint.empty())
      out += "   Hint: " + hint + ": that makes its precondition hold there.\n";
  }
  std::vector<std::string> never;
  for (const auto& c : result.coverage)
    if (!c.ticked() && (tree.info[c.node].is_action || tree.info[c.node].is_condition))
      never.push_back(
          tree.info[c.node].code_where.known()
              ? fmt::format("line {} of the code `{}`", tree.info[c.node].code_where.line,
                            tree.info[c.node].label)
              : fmt::format("line {} `{}`", tree.info[c.node].where.line, tree.info[c.node].label));
  if (!never.empty()) {
    out += "Never reached in any initial state: ";
    for (std::size_t i = 0; i < never.size() && i < 10; ++i)
      out += (i ? ", " : "") + never[i];
    if (never.size() > 10) out += fmt::format(" and {} more", never.size() - 10);
    out += ".\n";
  }
  out += "Fix each problem so that the goal holds in every initial state, then " + answer_format +
         ".\n";
  return out;
}

nlohmann::ordered_json simulation_json(const sim::CompiledTree& tree,
                                       const sim::SimulationResult& result,
                                       const SimulationReportOptions& options) {
  nlohmann::ordered_json j;
  j["tree"] = options.tree_file;
  j["verdict"] = sim::to_string(result.verdict);
  j["initial_states"] = result.initial_states;
  nlohmann::ordered_json counts;
  for (Verdict v : {Verdict::good, Verdict::bad_logic, Verdict::unreachable, Verdict::stuck})
    counts[std::string(sim::to_string(v))] = result.counts[static_cast<int>(v)];
  j["counts"] = counts;
  nlohmann::ordered_json uncertain = nlohmann::ordered_json::array();
  for (const auto& v : tree.problem->variables())
    uncertain.push_back(v.describe(*tree.problem));
  j["uncertain"] = uncertain;
  nlohmann::ordered_json cxs = nlohmann::ordered_json::array();
  for (const auto& cx : result.counterexamples) {
    nlohmann::ordered_json c;
    c["verdict"] = sim::to_string(cx.verdict);
    c["reason"] = cx.reason;
    c["failing_node"] = cx.failing_node >= 0 ? node_json(tree, cx.failing_node) : nullptr;
    if (const std::string hint = repair_hint(tree, cx); !hint.empty())
      c["repair"] = {
          {"run", cx.repair}, {"before", tree.info[cx.failing_node].label}, {"hint", hint}};
    else
      c["repair"] = nullptr;
    nlohmann::ordered_json initial = nlohmann::ordered_json::object();
    for (const auto& a : cx.initial_state)
      initial[a.atom] = a.value;
    c["initial_state"] = initial;
    c["choices"] = cx.choices;
    c["ticks"] = cx.ticks;
    nlohmann::ordered_json trace = nlohmann::ordered_json::array();
    for (const auto& e : cx.trace) {
      nlohmann::ordered_json t;
      t["tick"] = e.tick;
      switch (e.kind) {
        case TraceEvent::Kind::status:
          t["node"] = tree.info[e.node].path;
          t["label"] = tree.info[e.node].label;
          t["line"] = tree.info[e.node].where.line;
          t["status"] = sim::to_string(e.status);
          if (!e.text.empty()) t["reason"] = e.text;
          break;
        case TraceEvent::Kind::effects:
          t["node"] = e.node >= 0 ? nlohmann::ordered_json(tree.info[e.node].path) : nullptr;
          t["added"] = e.added;
          t["deleted"] = e.deleted;
          break;
        case TraceEvent::Kind::outcome:
          t["node"] = tree.info[e.node].path;
          t["outcome"] = e.text;
          break;
        case TraceEvent::Kind::event:
          t["event"] = e.text;
          break;
        case TraceEvent::Kind::halt:
          t["node"] = tree.info[e.node].path;
          t["halted"] = true;
          break;
      }
      trace.push_back(t);
    }
    c["trace"] = trace;
    cxs.push_back(c);
  }
  j["counterexamples"] = cxs;
  if (options.coverage) {
    nlohmann::ordered_json coverage = nlohmann::ordered_json::array();
    for (const auto& c : result.coverage) {
      if (tree.nodes[c.node].kind->name == "@scripted") continue;  // as in the text report
      nlohmann::ordered_json n = node_json(tree, c.node);
      n["ticked"] = c.ticked();
      n["results"] = statuses_of(c.statuses);
      coverage.push_back(n);
    }
    j["coverage"] = coverage;
  }
  if (options.stats) {
    nlohmann::ordered_json s;
    s["forks"] = result.stats.forks;
    s["memo_hits"] = result.stats.memo_hits;
    s["memo_entries"] = result.stats.memo_entries;
    s["root_ticks"] = result.stats.root_ticks;
    s["decision_nodes"] = result.stats.decision_nodes;
    s["memo_full"] = result.stats.memo_full;
    j["stats"] = s;
  }
  return j;
}

}  // namespace btcheck::report
