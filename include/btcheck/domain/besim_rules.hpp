// The rules the BeSimulator readers report (they read what the verifier lints, below it); the
// verifier's catalogue (src/verify/tree_rules.cpp) registers them with the other `BT` rules.
#pragma once

#include "btcheck/diagnostics/rule.hpp"

namespace btcheck::domain::rules {

inline constexpr Rule besim_unknown_key{
    .code = "BT034",
    .name = "Unknown key in a BeSimulator task",
    .summary =
        "With --domain a BeSimulator task (or an annotation of one): a key its format does not "
        "have, such as `precondition_name`. BeSimulator reads only the keys it knows; btcheck "
        "ignores the others too.",
    .fix = "Remove the key, or correct it as the did-you-mean suggests.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule unused_annotation{
    .code = "BT035",
    .name = "Annotation unused by the task",
    .summary =
        "With --domain an annotation file: a name it annotates that the BeSimulator task it is "
        "applied to does not list (one variant of a task lacks names another uses), so that "
        "annotation is not used.",
    .fix =
        "Nothing when another variant uses the name; otherwise correct it (see the "
        "did-you-mean).",
    .severity = Severity::note,
    .docs = kRulesPage};

}  // namespace btcheck::domain::rules
