#include "verify/builtin_nodes.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>

namespace btcheck::verify::detail {

namespace {

std::vector<BuiltinNode> make_catalogue() {
  using T = ValueType;
  constexpr NodeClass control = NodeClass::control, decorator = NodeClass::decorator,
                      action = NodeClass::action, condition = NodeClass::condition;
  std::vector<BuiltinNode> nodes{
      {"Sequence", control, 1, -1, {}},
      {"SequenceWithMemory", control, 1, -1, {}},
      {"Fallback", control, 1, -1, {}},
      {"ReactiveSequence", control, 1, -1, {}},
      {"ReactiveFallback", control, 1, -1, {}},
      {"AsyncSequence", control, 1, -1, {}, false, true},
      {"AsyncFallback", control, 1, -1, {}, false, true},
      {"Parallel", control, 1, -1, {{"success_count", T::integer}, {"failure_count", T::integer}}},
      {"ParallelAll", control, 1, -1, {{"max_failures", T::integer}}, false, true},
      {"IfThenElse", control, 2, 3, {}},
      {"WhileDoElse", control, 2, 3, {}},
      {"TryCatch", control, 2, -1, {{"catch_on_halt", T::boolean}}, false, true},
      {"Inverter", decorator, 1, 1, {}},
      {"ForceSuccess", decorator, 1, 1, {}},
      {"ForceFailure", decorator, 1, 1, {}},
      {"KeepRunningUntilFailure", decorator, 1, 1, {}},
      {"RetryUntilSuccessful", decorator, 1, 1, {{"num_attempts", T::integer, true}}},
      {"Repeat", decorator, 1, 1, {{"num_cycles", T::integer, true}}},
      {"Timeout", decorator, 1, 1, {{"msec", T::unsigned_integer, true}}},
      {"Delay", decorator, 1, 1, {{"delay_msec", T::unsigned_integer, true}}},
      {"RunOnce", decorator, 1, 1, {{"then_skip", T::boolean}}, false, true},
      {"Precondition", decorator, 1, 1, {{"if", T::text, true}, {"else", T::status}}, false, true},
      {"SkipUnlessUpdated", decorator, 1, 1, {{"entry", T::key, true}}, false, true},
      {"WaitValueUpdate", decorator, 1, 1, {{"entry", T::key, true}}, false, true},
      {"AlwaysSuccess", action, 0, 0, {}},
      {"AlwaysFailure", action, 0, 0, {}},
      {"Script", action, 0, 0, {{"code", T::text, true}}, false, true},
      {"ScriptCondition", condition, 0, 0, {{"code", T::text, true}}, false, true},
      {"SetBlackboard",
       action,
       0,
       0,
       {{"value", T::text, true}, {"output_key", T::key, true, true}}},
      {"UnsetBlackboard", action, 0, 0, {{"key", T::key, true}}, false, true},
      {"Sleep", action, 0, 0, {{"msec", T::unsigned_integer, true}}},
      {"WasEntryUpdated", condition, 0, 0, {{"entry", T::key, true}}, false, true},
      {"SubTree", NodeClass::subtree, 0, 0, {}},
  };
  for (const char* loop : {"LoopInt", "LoopDouble", "LoopString", "LoopBool"})
    nodes.push_back(
        {loop,
         decorator,
         1,
         1,
         {{"queue", T::text, true}, {"if_empty", T::status}, {"value", T::text, false, true}},
         false,
         true});
  // Format 3 only (docs/bt-semantics.md section 5: not registered in 4.10).
  for (const char* check : {"BlackboardCheckInt", "BlackboardCheckDouble", "BlackboardCheckString",
                            "BlackboardCheckBool"})
    nodes.push_back({check,
                     decorator,
                     1,
                     1,
                     {{"value_A", T::text, true},
                      {"value_B", T::text, true},
                      {"return_on_mismatch", T::status}},
                     true,
                     false});
  // Switch2..Switch6: `variable`, case_1..case_N, exactly N+1 children.
  static const std::array<std::string_view, 5> switches{"Switch2", "Switch3", "Switch4", "Switch5",
                                                        "Switch6"};
  static const std::array<std::string_view, 6> cases{"case_1", "case_2", "case_3",
                                                     "case_4", "case_5", "case_6"};
  for (int n = 2; n <= 6; ++n) {
    BuiltinNode node{switches[static_cast<std::size_t>(n - 2)], control, n + 1, n + 1, {}};
    node.ports.push_back({"variable", T::text, true});
    for (int i = 0; i < n; ++i)
      node.ports.push_back({cases[static_cast<std::size_t>(i)], T::text});
    nodes.push_back(std::move(node));
  }
  return nodes;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

const std::vector<BuiltinNode>& builtin_nodes() {
  static const std::vector<BuiltinNode> catalogue = make_catalogue();
  return catalogue;
}

const BuiltinNode* find_builtin(std::string_view name, bool v3_file) {
  for (const BuiltinNode& node : builtin_nodes())
    if (node.name == name && (v3_file ? node.in_v3 : node.in_v4)) return &node;
  return nullptr;
}

bool is_reserved_attribute(std::string_view name) {
  static constexpr std::array<std::string_view, 11> reserved{
      "_skipIf",   "_successIf", "_failureIf",   "_while", "_onSuccess", "_onFailure",
      "_onHalted", "_post",      "_description", "_uid",   "_fullpath"};
  return std::find(reserved.begin(), reserved.end(), name) != reserved.end();
}

const OtherFormatName* other_format_name(std::string_view type, bool v3_file) {
  static const std::array<OtherFormatName, 8> in_v4_file{{
      {"SequenceStar", "SequenceWithMemory", "`SequenceStar` is the format-3 name"},
      {"RetryUntilSuccesful", "RetryUntilSuccessful",
       "`RetryUntilSuccesful` is format 3's misspelt name; BT.CPP 4 registers only the correct "
       "spelling"},
      {"SubTreePlus", "SubTree", "`SubTreePlus` is the format-3 name (use `_autoremap`)"},
      {"FallbackStar", "Fallback", "`FallbackStar` was removed in BT.CPP 3"},
      {"BlackboardCheckInt", "Precondition", "the BlackboardCheck nodes were removed in BT.CPP 4"},
      {"BlackboardCheckDouble", "Precondition",
       "the BlackboardCheck nodes were removed in BT.CPP 4"},
      {"BlackboardCheckString", "Precondition",
       "the BlackboardCheck nodes were removed in BT.CPP 4"},
      {"BlackboardCheckBool", "Precondition", "the BlackboardCheck nodes were removed in BT.CPP 4"},
  }};
  static const std::array<OtherFormatName, 1> in_v3_file{{
      {"FallbackStar", "Fallback", "`FallbackStar` was removed in BT.CPP 3"},
  }};
  if (v3_file) {
    for (const auto& name : in_v3_file)
      if (name.written == type) return &name;
    return nullptr;
  }
  for (const auto& name : in_v4_file)
    if (name.written == type) return &name;
  return nullptr;
}

bool converts_to(std::string_view text, ValueType type) {
  auto whole_integer = [&](auto value) {
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    return ec == std::errc() && ptr == end;
  };
  switch (type) {
    case ValueType::integer:
      return whole_integer(std::int64_t{});
    case ValueType::unsigned_integer:
      return whole_integer(std::uint64_t{});
    case ValueType::number: {
      double value = 0;
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      return ec == std::errc() && ptr == text.data() + text.size();
    }
    case ValueType::boolean:
      return equals_ignoring_case(text, "true") || equals_ignoring_case(text, "false") ||
             text == "1" || text == "0";
    case ValueType::status:
      for (std::string_view s : {"SUCCESS", "FAILURE", "RUNNING", "SKIPPED", "IDLE"})
        if (text == s) return true;
      return false;
    case ValueType::text:
    case ValueType::key:
      return true;
  }
  return true;
}

std::string_view to_string(ValueType type) {
  switch (type) {
    case ValueType::integer:
      return "integer";
    case ValueType::unsigned_integer:
      return "non-negative integer";
    case ValueType::boolean:
      return "boolean (true/false)";
    case ValueType::number:
      return "number";
    case ValueType::status:
      return "node status (SUCCESS, FAILURE, RUNNING, SKIPPED)";
    case ValueType::text:
      return "string";
    case ValueType::key:
      return "blackboard key";
  }
  return "value";
}

}  // namespace btcheck::verify::detail
