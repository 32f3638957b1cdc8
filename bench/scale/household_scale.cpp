// btcheck_scale: issue 10, item 7. For every BEHAVIOR-1K activity definition under a folder,
// against the household library: load, plan (from the nominal state), generate the tamp-style
// tree, and simulate it, timing each step. Prints one line per activity (TSV) on stdout and
// the summary table of docs/household-scale.md on stderr.
//
//   btcheck_scale DOMAIN ACTIVITY_DIR [--max-seconds S] [--max-states N] [--only NAME]
//
// Every step runs in this process, so the times are the library's, without process start-up.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "btcheck/check/check.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/plan/generate.hpp"
#include "btcheck/plan/planner.hpp"

namespace fs = std::filesystem;
using namespace btcheck;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string predicate_of(const std::string& atom) {  // "(on a b)" -> "on"
  const auto end = atom.find_first_of(" )");
  return atom.substr(1, end == std::string::npos ? std::string::npos : end - 1);
}

// The first words of a message, without its location-specific parts, as a reason bucket.
std::string bucket(const std::string& message) {
  if (message.find("no condition of domain") != std::string::npos) {
    const auto tick = message.find('`', message.find("tests"));
    const auto kind_end = message.find(' ', tick + 2);
    return "no condition tests a `" + message.substr(tick + 2, kind_end - tick - 2) +
           "` formula the tree must check";
  }
  // "file:line:col: message": the message alone.
  std::size_t start = 0;
  if (const auto bddl = message.find(".bddl:"); bddl != std::string::npos) {
    const auto colon = message.find(": ", bddl + 6);
    if (colon != std::string::npos) start = colon + 2;
  }
  const auto end = message.find('\n', start);
  return message.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

struct Row {
  std::string name;
  std::string stage;   // how far it got: load, plan, generate, simulate
  std::string detail;  // why it stopped, or the verdict
  int steps = -1;
  double load = 0, plan = 0, generate = 0, simulate = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: btcheck_scale DOMAIN ACTIVITY_DIR [--max-seconds S] [--max-states N] "
                 "[--only NAME]\n";
    return 2;
  }
  const std::string domain_path = argv[1];
  const fs::path root = argv[2];
  double max_seconds = 3;
  std::size_t max_states = 200000;
  std::string only;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--max-seconds") max_seconds = std::atof(argv[i + 1]);
    if (flag == "--max-states") max_states = std::strtoull(argv[i + 1], nullptr, 10);
    if (flag == "--only") only = argv[i + 1];
  }
  std::vector<fs::path> activities;
  for (const auto& entry : fs::directory_iterator(root))
    if (fs::exists(entry.path() / "problem0.bddl") &&
        (only.empty() || entry.path().filename() == only))
      activities.push_back(entry.path() / "problem0.bddl");
  std::sort(activities.begin(), activities.end());
  const fs::path out_dir = fs::temp_directory_path() / fmt::format("btcheck-scale-{}", getpid());

  std::map<std::string, int> reasons;  // "stage: reason" -> activities
  int loaded_count = 0, expressible = 0, solved = 0, generated = 0, good = 0;
  double total[4] = {0, 0, 0, 0};
  double worst[4] = {0, 0, 0, 0};
  std::cout << "activity\tstage\tdetail\tsteps\tload_s\tplan_s\tgenerate_s\tsimulate_s\n";
  for (const auto& file : activities) {
    Row row;
    row.name = file.parent_path().filename().string();
    double t = now();
    try {
      row.stage = "load";
      const domain::DomainAndTask loaded = domain::load_domain_and_task(domain_path, file.string());
      row.load = now() - t;
      ++loaded_count;
      row.stage = "plan";
      t = now();
      const auto initial = plan::nominal_initial_state(loaded.domain, loaded.task);
      plan::PlanOptions options;
      options.max_seconds = max_seconds;
      options.max_states = max_states;
      options.initial_state = initial;
      const plan::PlanResult result = plan::find_plan(loaded.domain, loaded.task, options);
      row.plan = now() - t;
      if (result.status != plan::PlanStatus::solved) {
        const auto changeable = plan::changing_predicates(loaded.domain);
        // Goal atoms proven unreachable, "(not (p ..))" for one that must become false: by
        // predicate, split into those no action changes at all and the others.
        std::set<std::string> fixed, unreachable, undeletable;
        for (const auto& atom : result.unreachable_goals) {
          const bool negative = atom.rfind("(not ", 0) == 0;
          const std::string p = predicate_of(negative ? atom.substr(5) : atom);
          if (!changeable.count(p))
            fixed.insert(p);
          else
            (negative ? undeletable : unreachable).insert(p);
        }
        const auto names = [](const std::set<std::string>& ps) {
          std::string out;
          for (const auto& p : ps)
            out += (out.empty() ? "`" : ", `") + p + "`";
          return out;
        };
        if (!fixed.empty()) {
          row.stage = "express";
          row.detail = "goal needs " + names(fixed) + ", which no action changes";
        } else {
          ++expressible;
          row.detail =
              result.status != plan::PlanStatus::unsolvable
                  ? std::string(plan::status_name(result.status))
              : !unreachable.empty()
                  ? "unsolvable: no action that can apply makes " + names(unreachable) + " true"
              : !undeletable.empty()
                  ? "unsolvable: no action that can apply makes " + names(undeletable) + " false"
                  : "unsolvable (search exhausted)";
        }
      } else {
        ++expressible;
        ++solved;
        row.steps = result.cost;
        row.stage = "generate";
        t = now();
        const plan::GeneratedTrees trees = plan::generate_trees(
            loaded.domain, loaded.task, initial, result.steps, plan::TreeStyle::tamp);
        const fs::path dir = out_dir / row.name;
        fs::create_directories(dir);
        for (const auto& f : trees.files)
          std::ofstream(dir / f.name) << f.text;
        row.generate = now() - t;
        ++generated;
        row.stage = "simulate";
        t = now();
        check::CheckOptions check_options;
        check_options.simulation.threads = 1;
        const check::CheckResult checked = check::run_check(
            loaded, {}, check::Candidate::tree_file((dir / plan::kTaskLevelFile).string()),
            check_options);
        row.simulate = now() - t;
        const auto verdict = checked.simulation->result.verdict;
        row.detail = std::string(sim::to_string(verdict));
        if (verdict == sim::Verdict::good) ++good;
        fs::remove_all(dir);
      }
    } catch (const InputError& e) {
      const double spent = now() - t;
      (row.stage == "load"       ? row.load
       : row.stage == "plan"     ? row.plan
       : row.stage == "generate" ? row.generate
                                 : row.simulate) = spent;
      row.detail = bucket(e.what());
      if (row.stage == "load") row.detail = "does not load: " + row.detail;
    }
    if (row.stage != "simulate" || row.detail != "good") reasons[row.stage + ": " + row.detail]++;
    const double times[4] = {row.load, row.plan, row.generate, row.simulate};
    for (int i = 0; i < 4; ++i) {
      total[i] += times[i];
      worst[i] = std::max(worst[i], times[i]);
    }
    std::cout << fmt::format("{}\t{}\t{}\t{}\t{:.3f}\t{:.3f}\t{:.3f}\t{:.3f}\n", row.name,
                             row.stage, row.detail, row.steps, row.load, row.plan, row.generate,
                             row.simulate)
              << std::flush;
  }
  fs::remove_all(out_dir);
  std::cerr << fmt::format(
      "activities {} · loaded {} · expressible {} · solved {} · generated {} · good {}\n",
      activities.size(), loaded_count, expressible, solved, generated, good);
  const char* names[4] = {"load", "plan", "generate", "simulate"};
  for (int i = 0; i < 4; ++i)
    std::cerr << fmt::format("{}: total {:.1f} s, worst {:.2f} s\n", names[i], total[i], worst[i]);
  for (const auto& [reason, count] : reasons)
    std::cerr << fmt::format("{}\t{}\n", count, reason);
  return 0;
}
