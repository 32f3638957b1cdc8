// The rules of the tree verifier (`BT`), one `Rule` each, in code order; the catalogue
// (tree_rules.cpp) registers them and docs/rules.md documents them (a test checks both ways).
// BT034 and BT035 are the BeSimulator readers' (btcheck/domain/besim_rules.hpp). Private to
// src/verify.
#pragma once

#include "btcheck/diagnostics/rule.hpp"

namespace btcheck::verify::rules {

inline constexpr Rule not_well_formed_xml{
    .code = "BT001",
    .name = "Tree file is not well-formed XML",
    .summary =
        "The file (or a file it includes) is not well-formed XML, or not a tree file btcheck can "
        "read: BehaviorTree.CPP refuses to load it.",
    .fix = "Fix the XML at the position given (close the element, quote the attribute ...).",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_node_type{
    .code = "BT002",
    .name = "Unknown node type",
    .summary =
        "A node type that is neither built into BehaviorTree.CPP (in the file's format), nor "
        "declared in a node model, nor an API of the domain; includes the other format's names "
        "(SequenceStar in a format-4 file).",
    .fix = "Use the name the did-you-mean suggests, or declare the node in <TreeNodesModel>.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_child_count{
    .code = "BT003",
    .name = "Wrong number of children",
    .summary =
        "Decorators take exactly one child, controls at least one (IfThenElse two or three, "
        "SwitchN N+1), leaves and SubTree none.",
    .fix = "Add or remove children; wrap several children of a decorator in a <Sequence>.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule missing_required_port{
    .code = "BT004",
    .name = "Required port missing",
    .summary =
        "A port the node needs (a built-in's required port, a modelled input port without a "
        "default) is not given.",
    .fix = "Add the attribute, e.g. num_attempts=\"3\".",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_port{
    .code = "BT005",
    .name = "Unknown port",
    .summary =
        "An attribute that is not a port of the node (nor a reserved attribute such as _skipIf); "
        "BehaviorTree.CPP refuses it at load time.",
    .fix = "Use the port name the did-you-mean suggests, or remove the attribute.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule port_value_not_convertible{
    .code = "BT006",
    .name = "Port value does not convert",
    .summary =
        "A literal port value that cannot be converted to the port's type "
        "(num_attempts=\"three\").",
    .fix = "Write a value of the port's type, or a blackboard reference {key}.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule parallel_threshold_too_large{
    .code = "BT007",
    .name = "Parallel threshold larger than the child count",
    .summary =
        "Parallel's success_count or failure_count asks for more children than it has: it can "
        "never succeed (or never fail).",
    .fix = "Lower the threshold, or use -1 for \"all children\".",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule category_tag_mismatch{
    .code = "BT008",
    .name = "Category tag contradicts the node",
    .summary =
        "An explicit <Action ID>, <Condition ID>, <Control ID> or <Decorator ID> names a node of "
        "another category; BehaviorTree.CPP accepts it silently (BT.CPP issue #774).",
    .fix = "Use the tag of the node's real category, or the compact form <NodeType/>.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule no_main_tree{
    .code = "BT009",
    .name = "No main tree",
    .summary =
        "The file has no <BehaviorTree> (an error), or several and no main_tree_to_execute (a "
        "warning: only a program that names the tree can run it).",
    .fix = "Set <root main_tree_to_execute=\"ID\">.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_main_tree{
    .code = "BT010",
    .name = "main_tree_to_execute names no tree",
    .summary =
        "The main tree's ID is not the ID of any <BehaviorTree> (in the file or its includes).",
    .fix = "Correct the ID (see the did-you-mean).",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule duplicate_tree_id{
    .code = "BT011",
    .name = "Duplicate BehaviorTree ID",
    .summary = "Two trees have the same ID; BehaviorTree.CPP silently keeps the last one.",
    .fix = "Rename one of them.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_subtree{
    .code = "BT012",
    .name = "SubTree names no tree",
    .summary = "A <SubTree ID> refers to a tree that is defined nowhere (file or includes).",
    .fix = "Correct the ID or include the file that defines it.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule subtree_recursion{
    .code = "BT013",
    .name = "Recursion among subtrees",
    .summary =
        "Trees reach themselves through SubTree nodes; BehaviorTree.CPP expands subtrees when "
        "loading, so it never finishes (or crashes).",
    .fix =
        "Break the cycle: a tree cannot contain itself; loop with Repeat or RetryUntilSuccessful.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unused_tree{
    .code = "BT014",
    .name = "Unused tree",
    .summary = "A tree of the linted file that the main tree never reaches through SubTree nodes.",
    .fix = "Remove it, reference it with <SubTree ID>, or move it to a library file.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule missing_include{
    .code = "BT015",
    .name = "Included file missing",
    .summary = "An <include path> names a file that cannot be read (or a ros_pkg include).",
    .fix = "Correct the path; it is relative to the including file.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule include_cycle{
    .code = "BT016",
    .name = "Include cycle",
    .summary = "Files include each other in a cycle; BehaviorTree.CPP crashes on it.",
    .fix = "Remove one <include> of the cycle; include shared trees from one place.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule literal_output_port{
    .code = "BT017",
    .name = "Output port given a literal",
    .summary =
        "In a format-4 file an output port must name a blackboard entry {key}; a literal value "
        "cannot be written to (BT.CPP issue #715). Format 3 took the literal as the entry's name.",
    .fix = "Write the entry to store the output in, e.g. path=\"{path}\".",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule read_before_write{
    .code = "BT018",
    .name = "Blackboard entry read before it is written",
    .summary =
        "An input port reads {key} that the tree writes only later in tick order, and nothing "
        "earlier writes it (nor the task's blackboard): the first read finds no value.",
    .fix =
        "Write the entry first (SetBlackboard, an output port), or move the writer before the "
        "reader.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule several_async_reactive_children{
    .code = "BT019",
    .name = "Several asynchronous children under a Reactive control",
    .summary =
        "A ReactiveSequence or ReactiveFallback has more than one child that can return RUNNING; "
        "each tick halts the others, so they restart forever (BT.CPP issue #1184).",
    .fix = "Keep one asynchronous child (the last); put the others in a plain Sequence.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule dead_children{
    .code = "BT020",
    .name = "Dead children",
    .summary =
        "Children of a Fallback after one that always succeeds, or of a Sequence after one that "
        "always fails, are never ticked (also IfThenElse branches after a constant condition).",
    .fix = "Remove the dead children, or the node that makes them dead.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule missing_format{
    .code = "BT021",
    .name = "BTCPP_format missing",
    .summary =
        "<root> has no BTCPP_format attribute: BehaviorTree.CPP 4 warns and reads it as format 4, "
        "btcheck reads it as format 3; the names differ.",
    .fix = "Add BTCPP_format=\"4\" (or \"3\") to <root>.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule tree_too_deep{
    .code = "BT022",
    .name = "Tree too deep",
    .summary =
        "Nodes nested deeper than the limit (--max-depth, default 32) within one tree: hard to "
        "read and review.",
    .fix = "Move parts into separate trees and use <SubTree>.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule invalid_structure{
    .code = "BT023",
    .name = "Invalid tree structure",
    .summary =
        "An element BehaviorTree.CPP refuses: an unknown element in <root>, a node without its "
        "ID, a <BehaviorTree> without exactly one root node, an unsupported BTCPP_format.",
    .fix = "Follow the structure the message names.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule unknown_api{
    .code = "BT024",
    .name = "Unknown API",
    .summary =
        "With --domain: a leaf that is neither built in nor a condition or action of the domain.",
    .fix = "Use the API the did-you-mean suggests.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_api_parameters{
    .code = "BT025",
    .name = "Wrong API parameters",
    .summary =
        "With --domain: a port that is not a parameter of the API, or a parameter not given.",
    .fix = "Give exactly the API's parameters as ports.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule wrong_object{
    .code = "BT026",
    .name = "Unknown object or wrong object type",
    .summary =
        "With --task: an API argument that is not an object of the task, or an object of the "
        "wrong type.",
    .fix = "Use an object of the task of the parameter's type.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule never_ticked{
    .code = "BT027",
    .name = "Node never ticked",
    .summary =
        "With --task: a node the simulator never ticked in any initial state (a dead branch).",
    .fix = "Remove the branch, or fix what keeps it from running.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule condition_never_varies{
    .code = "BT028",
    .name = "Condition result never varies",
    .summary =
        "With --task: a condition that returned the same result in every run (a redundant check "
        "for this task).",
    .fix = "Remove the check, or widen the task (--vary) if it should matter.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule precondition_never_held{
    .code = "BT029",
    .name = "Action ticked but its precondition never held",
    .summary =
        "With --task: an action the simulator ticked, but never in a state where its "
        "precondition held: it failed every time.",
    .fix = "Establish the precondition first (a condition check or an action before it).",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule not_simulated{
    .code = "BT030",
    .name = "Tree not simulated",
    .summary =
        "With --task: the simulator cannot run the tree (a node it does not implement, a bound "
        "exceeded), so the task checks were skipped.",
    .fix = "See the message; the static checks still ran.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule simulation_verdict{
    .code = "BT031",
    .name = "Simulation verdict",
    .summary =
        "With --task: the simulator's verdict over every initial state (a note when good, a "
        "warning otherwise), next to which BT027-BT029 are reported.",
    .fix = "Run `btcheck simulate` for the counterexample trace.",
    .severity = Severity::note,
    .docs = kRulesPage};

inline constexpr Rule expansion_too_large{
    .code = "BT032",
    .name = "Tree too large once SubTrees are expanded",
    .summary =
        "The main tree has more nodes (1,048,576) or levels (1,024) than btcheck simulates once "
        "every <SubTree> is copied in, as BehaviorTree.CPP copies it: a chain of trees that each "
        "use the next twice doubles at every level. `simulate` refuses such a tree.",
    .fix =
        "Repeat work with <Repeat> or <RetryUntilSuccessful> instead of copies, or flatten the "
        "SubTree chain.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule besim_class_ignored{
    .code = "BT033",
    .name = "BeSimulator class ignored",
    .summary =
        "In BeSimulator's dialect (a file without <root>): a control's `class` that is not its "
        "tag's (`<Sequence class=\"FallbackNode\">`), or a condition's `class` that differs from "
        "its `instance_name`. BeSimulator chooses a control by its tag and a condition by its "
        "instance_name, and so does btcheck: the class is ignored.",
    .fix =
        "Write the class that matches (SequenceNode, the condition's instance_name), or leave it "
        "out.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule explicit_child_of_reactive_sequence{
    .code = "BT036",
    .name = "Explicit-form child of a ReactiveSequence",
    .summary =
        "A direct child of a ReactiveSequence written in the explicit form (<Action ID=\"a\"/>, "
        "<Condition ID>, <Control ID>, <Decorator ID>): BehaviorTree.CPP 4.10's VerifyXML looks "
        "the element name up as a node type and refuses the file (\"Unknown node type: "
        "Action\"). The simulator accepts it.",
    .fix = "Write the child in the compact form, <a/> (the fix does it).",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule several_async_sequences{
    .code = "BT037",
    .name = "Several AsyncSequence children of a ReactiveSequence",
    .summary =
        "A ReactiveSequence with two or more AsyncSequence children: BehaviorTree.CPP 4.10 "
        "refuses to load the tree (\"A ReactiveSequence cannot have more than one async "
        "child\"), and so does `simulate`.",
    .fix = "Make all but one of them a plain <Sequence>, or group them under a <Sequence>.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule never_written{
    .code = "BT038",
    .name = "Blackboard entry never written",
    .summary =
        "An input port reads {key} that no node writes and that is not among the entries the "
        "application sets (--blackboard, the task's blackboard): an error when entries are "
        "declared, a warning for a likely typo (close to an entry that is written) when none is.",
    .fix = "Correct the name, or declare the entry as the application's (--blackboard).",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule tree_id_is_node_type{
    .code = "BT039",
    .name = "Tree ID is a node type",
    .summary =
        "A <BehaviorTree ID> that is the name of a built-in node or of a node model: "
        "BehaviorTree.CPP 4.10's VerifyXML refuses the file (\"must not use the name of a "
        "registered Node\").",
    .fix = "Rename the tree, and the <SubTree ID> and main_tree_to_execute that name it.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule literal_into_untyped_entry{
    .code = "BT040",
    .name = "Literal written into an untyped entry",
    .summary =
        "SetBlackboard writes a literal into an entry that a {key} port of type AnyTypeAllowed "
        "(a node model's port of type BT::AnyTypeAllowed, SetBlackboard's own `value`) created "
        "when the tree was loaded: BehaviorTree.CPP 4.10 stores nothing (the entry's TypeInfo "
        "has no converter), SetBlackboard still returns SUCCESS, and the next literal write "
        "throws.",
    .fix = "Give the port a type, or write the entry from a typed port.",
    .severity = Severity::warning,
    .docs = kRulesPage};

inline constexpr Rule script_does_not_parse{
    .code = "BT041",
    .name = "Script does not parse",
    .summary =
        "A script (a pre/post-condition attribute such as _skipIf, the code of Script or "
        "ScriptCondition, the if of Precondition) that BehaviorTree.CPP 4's script parser "
        "refuses: the tree does not load.",
    .fix = "Correct the script; strings are written in single quotes, 'like this'.",
    .severity = Severity::error,
    .docs = kRulesPage};

inline constexpr Rule draft_annotation{
    .code = "BT042",
    .name = "Draft annotation",
    .summary =
        "The node's entry in the domain is a skeleton that `btcheck init` wrote (`\"draft\": "
        "true`): its effect, formula or behaviour is a placeholder, so what the simulator says "
        "about the node is not yet about the real one.",
    .fix =
        "Fill in the entry (precondition, effect and failure outcomes; a condition's "
        "formula; a node's `as`), then remove its `draft` key.",
    .severity = Severity::warning,
    .docs = kRulesPage};

}  // namespace btcheck::verify::rules
