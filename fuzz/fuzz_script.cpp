// BehaviorTree.CPP scripts (Script's code, the pre/post-condition attributes): sim::Script::parse,
// then, when it parses, a run against a blackboard where every name exists and the entries
// hold an integer, a real and a string in turn; every run-time error is a ScriptRuntimeError.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "btcheck/sim/script.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

namespace {

class Blackboard final : public sim::ScriptEnvironment {
 public:
  explicit Blackboard(std::size_t names) : values_(names) {
    for (std::size_t i = 0; i < names; ++i) {
      if (i % 3 == 0) values_[i] = sim::ScriptValue::of_integer(static_cast<int64_t>(i));
      if (i % 3 == 1) values_[i] = sim::ScriptValue::of_real(0.5 * static_cast<double>(i));
      if (i % 3 == 2) values_[i] = sim::ScriptValue::of_string("s");
    }
  }
  bool read(int32_t name, sim::ScriptValue* value) override {
    *value = values_[name];
    return name % 4 != 3;  // every fourth name does not exist
  }
  void write(int32_t name, const sim::ScriptValue& value) override { values_[name] = value; }

 private:
  std::vector<sim::ScriptValue> values_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  const auto parsed = sim::Script::parse(text);
  if (const auto* script = std::get_if<sim::Script>(&parsed)) {
    Blackboard blackboard(script->names().size());
    try {
      const sim::ScriptValue value = script->run(blackboard);
      (void)value.shown();
      (void)sim::script_truth(value);
    } catch (const sim::ScriptRuntimeError&) {
    }
  }
  return 0;
}
