// Plan files (`btcheck plan --validate`): plan::read_plan (IPC form and FF's output), then, when
// it reads, plan::validate_plan against blocksworld with four blocks (fixtures/pddl/ipc/), so
// that every step's name, arity and objects meet the validator.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "btcheck/domain/load.hpp"
#include "btcheck/plan/plan_file.hpp"
#include "btcheck/plan/validate.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {

const domain::DomainAndTask& blocksworld() {
  static const domain::DomainAndTask loaded =
      domain::load_domain_and_task(BTCHECK_SOURCE_DIR "/fixtures/pddl/ipc/blocksworld-domain.pddl",
                                   BTCHECK_SOURCE_DIR "/fixtures/pddl/ipc/blocksworld-4-0.pddl");
  return loaded;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)blocksworld();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error([&] {
    const std::vector<plan::WrittenStep> steps = plan::read_plan(text, "plan.txt");
    for (const plan::WrittenStep& step : steps)
      (void)step.text();
    (void)plan::validate_plan(blocksworld().domain, blocksworld().task, steps);
  });
  return 0;
}
