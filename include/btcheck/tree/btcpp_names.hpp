// BehaviorTree.CPP format-3 names and their format-4 equivalents: the XML reader maps 3 -> 4,
// the writer 4 -> 3, and the verifier names a port by the spelling its file used.
//
// Where the list comes from (BehaviorTree.CPP 4.10 and its convert_v3_to_v4.py):
// - bt_factory.cpp registers only one old name, "SequenceStar" (as SequenceWithMemory, under
//   USE_BTCPP3_OLD_NAMES); convert_v3_to_v4.py renames SequenceStar and turns SubTreePlus into
//   SubTree (`__autoremap` -> `_autoremap`) and plain v3 SubTree `__shared_blackboard="true"` into
//   `_autoremap`, wrapping the other attributes in braces (v3 SubTree values were parent keys).
// - v3 registered "RetryUntilSuccesful" (a typo kept for compatibility) besides the correct name;
//   v4 has only RetryUntilSuccessful.
// - v3 Parallel's ports were success_threshold / failure_threshold; v4's are success_count /
//   failure_count (same meaning, negative values count from the number of children).
// Not translated, because BT.CPP 4 has no equivalent: FallbackStar (a BT.CPP 2 name),
// BlackboardCheckInt/Double/String/Bool (replaced by scripts), v3.0's Parallel `threshold`.
#pragma once

#include <array>
#include <string_view>

namespace btcheck::tree::detail {

struct NameAlias {
  std::string_view v3;
  std::string_view v4;
};

inline constexpr std::array<NameAlias, 3> kV3NodeTypes{{
    {"SequenceStar", "SequenceWithMemory"},
    {"RetryUntilSuccesful", "RetryUntilSuccessful"},
    {"SubTreePlus", "SubTree"},
}};

inline constexpr std::array<NameAlias, 2> kV3ParallelPorts{{
    {"success_threshold", "success_count"},
    {"failure_threshold", "failure_count"},
}};

// The format-4 name of a node type written in a format-3 file.
inline std::string_view v4_type_of_v3(std::string_view type) {
  for (const auto& alias : kV3NodeTypes)
    if (alias.v3 == type) return alias.v4;
  return type;
}

// The name a format-3 file uses for a format-4 node type. RetryUntilSuccessful stays: v3.8
// registers the correct spelling too, and the typo is the deprecated one.
inline std::string_view v3_type_of_v4(std::string_view type) {
  if (type == "SequenceWithMemory") return "SequenceStar";
  if (type == "SubTree") return "SubTreePlus";
  return type;
}

inline std::string_view v4_parallel_port_of_v3(std::string_view port) {
  for (const auto& alias : kV3ParallelPorts)
    if (alias.v3 == port) return alias.v4;
  return port;
}

inline std::string_view v3_parallel_port_of_v4(std::string_view port) {
  for (const auto& alias : kV3ParallelPorts)
    if (alias.v4 == port) return alias.v3;
  return port;
}

}  // namespace btcheck::tree::detail
