// Output ports that write values (domain::FreePort::writes, docs/domain-format.md "port"): an
// action writes its declared value, or the environment chooses among several, into the entry
// the tree gives the port; the entry is then an argument like any other blackboard value.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/runner.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck {
namespace {

using sim::Status;
const std::string kDir = std::string(BTCHECK_SOURCE_DIR) + "/fixtures/output_ports/";

struct Compiled {
  explicit Compiled(const std::string& body)
      : loaded(domain::load_domain_and_task(kDir + "detect.domain.json",
                                            kDir + "grasp_found.task.json")),
        problem(loaded.domain, loaded.task),
        document(tree::parse_tree_string(
            R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" +
                body + "</BehaviorTree></root>",
            "tree.xml")),
        compiled(sim::compile_tree(document, problem, registry)) {}
  domain::DomainAndTask loaded;
  sim::GroundProblem problem;
  tree::TreeDocument document;
  sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  sim::CompiledTree compiled;
};

const char* kDetectThenGrasp =
    R"(<Sequence><detect found="{found}"/><grasp obj="{found}"/></Sequence>)";

TEST(OutputPorts, TheEnvironmentsChoiceIsWrittenAndReadAsAnArgument) {
  for (const auto& [choice, status] :
       {std::pair{0, Status::success}, std::pair{1, Status::failure}}) {
    Compiled c(kDetectThenGrasp);
    sim::TickRunner runner(c.compiled);
    runner.script_choices({choice});  // 0: `found` = cup, 1: `found` = mug
    EXPECT_EQ(runner.tick_once(), status) << choice;
    EXPECT_EQ(runner.holds("(holding cup)"), choice == 0);
    EXPECT_FALSE(runner.holds("(holding mug)"));  // mug is not reachable
  }
}

TEST(OutputPorts, EveryChoiceIsExploredAndTheCounterexampleNamesTheValues) {
  Compiled c(kDetectThenGrasp);
  sim::SimulationOptions options;
  options.threads = 1;
  const sim::SimulationResult r = sim::simulate(c.compiled, options);
  EXPECT_EQ(r.verdict, sim::Verdict::bad_logic);
  ASSERT_EQ(r.counterexamples.size(), 1u);
  const sim::Counterexample& cex = r.counterexamples.front();
  ASSERT_EQ(cex.choices.size(), 1u);
  EXPECT_EQ(cex.choices.front(), "tick 1: `detect()` succeeds, writing `found` = `mug`");
}

TEST(OutputPorts, OneValueIsWrittenWithoutAChoice) {
  // error_code writes 0; a Switch2 on it picks case 1, so the run is good in every choice.
  Compiled c(R"(<Sequence><detect found="{f}" error_code="{code}"/>
      <Switch2 variable="{code}" case_1="0" case_2="7">
        <grasp obj="cup"/><AlwaysFailure/><AlwaysFailure/></Switch2></Sequence>)");
  sim::TickRunner runner(c.compiled);
  runner.script_choices({1});  // `f` = mug; nothing reads it
  EXPECT_EQ(runner.tick_once(), Status::success);
  EXPECT_TRUE(runner.holds("(holding cup)"));
  EXPECT_EQ(sim::simulate(c.compiled).verdict, sim::Verdict::good);
}

TEST(OutputPorts, ALiteralGivenToAWritingPortWritesNothing) {
  Compiled c(R"(<Sequence><detect found="cup"/><grasp obj="cup"/></Sequence>)");
  EXPECT_TRUE(c.compiled.output_writes.empty());
  EXPECT_EQ(sim::simulate(c.compiled).verdict, sim::Verdict::good);
}

TEST(OutputPorts, TheDomainReaderRefusesWritesItCannotMean) {
  const auto refused = [](const std::string& port) {
    try {
      domain::parse_domain_json(
          R"({"domain": "d", "actions": [{"name": "a", "ports": [)" + port + "]}]}", "d.json");
    } catch (const InputError& e) {
      return e.message();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(R"({"name": "p", "writes": "x"})"),
            "port `p` is an input; only an `output` or `inout` port writes values");
  EXPECT_EQ(refused(R"({"name": "p", "direction": "output", "writes": []})"),
            "`writes` needs at least one value (leave it out to write nothing)");
  EXPECT_EQ(refused(R"({"name": "p", "direction": "output", "writes": ["x", "x"]})"),
            "`writes` lists `x` twice");
  EXPECT_EQ(refused(R"({"name": "p", "direction": "output", "writes": [{}]})"),
            "`writes` must be a string, number or boolean, got object");
}

}  // namespace
}  // namespace btcheck
