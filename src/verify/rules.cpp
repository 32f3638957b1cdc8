// The `BT` rule catalogue. docs/rules.md documents every rule listed here (a test checks both
// ways); ids never change meaning.
#include "btcheck/verify/verify.hpp"

namespace btcheck::verify {

const std::vector<RuleInfo>& tree_rules() {
  static const std::vector<RuleInfo> rules{
      {"BT001", "Tree file is not well-formed XML",
       "The file (or a file it includes) is not well-formed XML, or not a tree file btcheck can "
       "read: BehaviorTree.CPP refuses to load it.",
       "Fix the XML at the position given (close the element, quote the attribute ...).",
       Severity::error},
      {"BT002", "Unknown node type",
       "A node type that is neither built into BehaviorTree.CPP (in the file's format), nor "
       "declared in a node model, nor an API of the domain; includes the other format's names "
       "(SequenceStar in a format-4 file).",
       "Use the name the did-you-mean suggests, or declare the node in <TreeNodesModel>.",
       Severity::error},
      {"BT003", "Wrong number of children",
       "Decorators take exactly one child, controls at least one (IfThenElse two or three, "
       "SwitchN N+1), leaves and SubTree none.",
       "Add or remove children; wrap several children of a decorator in a <Sequence>.",
       Severity::error},
      {"BT004", "Required port missing",
       "A port the node needs (a built-in's required port, a modelled input port without a "
       "default) is not given.",
       "Add the attribute, e.g. num_attempts=\"3\".", Severity::error},
      {"BT005", "Unknown port",
       "An attribute that is not a port of the node (nor a reserved attribute such as _skipIf); "
       "BehaviorTree.CPP refuses it at load time.",
       "Use the port name the did-you-mean suggests, or remove the attribute.", Severity::error},
      {"BT006", "Port value does not convert",
       "A literal port value that cannot be converted to the port's type (num_attempts=\"three\").",
       "Write a value of the port's type, or a blackboard reference {key}.", Severity::error},
      {"BT007", "Parallel threshold larger than the child count",
       "Parallel's success_count or failure_count asks for more children than it has: it can "
       "never succeed (or never fail).",
       "Lower the threshold, or use -1 for \"all children\".", Severity::error},
      {"BT008", "Category tag contradicts the node",
       "An explicit <Action ID>, <Condition ID>, <Control ID> or <Decorator ID> names a node of "
       "another category; BehaviorTree.CPP accepts it silently (BT.CPP issue #774).",
       "Use the tag of the node's real category, or the compact form <NodeType/>.",
       Severity::warning},
      {"BT009", "No main tree",
       "The file has no <BehaviorTree> (an error), or several and no main_tree_to_execute (a "
       "warning: only a program that names the tree can run it).",
       "Set <root main_tree_to_execute=\"ID\">.", Severity::error},
      {"BT010", "main_tree_to_execute names no tree",
       "The main tree's ID is not the ID of any <BehaviorTree> (in the file or its includes).",
       "Correct the ID (see the did-you-mean).", Severity::error},
      {"BT011", "Duplicate BehaviorTree ID",
       "Two trees have the same ID; BehaviorTree.CPP silently keeps the last one.",
       "Rename one of them.", Severity::error},
      {"BT012", "SubTree names no tree",
       "A <SubTree ID> refers to a tree that is defined nowhere (file or includes).",
       "Correct the ID or include the file that defines it.", Severity::error},
      {"BT013", "Recursion among subtrees",
       "Trees reach themselves through SubTree nodes; BehaviorTree.CPP expands subtrees when "
       "loading, so it never finishes (or crashes).",
       "Break the cycle: a tree cannot contain itself; loop with Repeat or RetryUntilSuccessful.",
       Severity::error},
      {"BT014", "Unused tree",
       "A tree of the linted file that the main tree never reaches through SubTree nodes.",
       "Remove it, reference it with <SubTree ID>, or move it to a library file.",
       Severity::warning},
      {"BT015", "Included file missing",
       "An <include path> names a file that cannot be read (or a ros_pkg include).",
       "Correct the path; it is relative to the including file.", Severity::error},
      {"BT016", "Include cycle",
       "Files include each other in a cycle; BehaviorTree.CPP crashes on it.",
       "Remove one <include> of the cycle; include shared trees from one place.", Severity::error},
      {"BT017", "Output port given a literal",
       "In a format-4 file an output port must name a blackboard entry {key}; a literal value "
       "cannot be written to (BT.CPP issue #715). Format 3 took the literal as the entry's name.",
       "Write the entry to store the output in, e.g. path=\"{path}\".", Severity::error},
      {"BT018", "Blackboard entry read before it is written",
       "An input port reads {key} that the tree writes only later in tick order, and nothing "
       "earlier writes it (nor the task's blackboard): the first read finds no value.",
       "Write the entry first (SetBlackboard, an output port), or move the writer before the "
       "reader.",
       Severity::warning},
      {"BT019", "Several asynchronous children under a Reactive control",
       "A ReactiveSequence or ReactiveFallback has more than one child that can return RUNNING; "
       "each tick halts the others, so they restart forever (BT.CPP issue #1184).",
       "Keep one asynchronous child (the last); put the others in a plain Sequence.",
       Severity::warning},
      {"BT020", "Dead children",
       "Children of a Fallback after one that always succeeds, or of a Sequence after one that "
       "always fails, are never ticked (also IfThenElse branches after a constant condition).",
       "Remove the dead children, or the node that makes them dead.", Severity::warning},
      {"BT021", "BTCPP_format missing",
       "<root> has no BTCPP_format attribute: BehaviorTree.CPP 4 warns and reads it as format 4, "
       "btcheck reads it as format 3; the names differ.",
       "Add BTCPP_format=\"4\" (or \"3\") to <root>.", Severity::warning},
      {"BT022", "Tree too deep",
       "Nodes nested deeper than the limit (--max-depth, default 32) within one tree: hard to "
       "read and review.",
       "Move parts into separate trees and use <SubTree>.", Severity::warning},
      {"BT023", "Invalid tree structure",
       "An element BehaviorTree.CPP refuses: an unknown element in <root>, a node without its "
       "ID, a <BehaviorTree> without exactly one root node, an unsupported BTCPP_format.",
       "Follow the structure the message names.", Severity::error},
      {"BT024", "Unknown API",
       "With --domain: a leaf that is neither built in nor a condition or action of the domain.",
       "Use the API the did-you-mean suggests.", Severity::error},
      {"BT025", "Wrong API parameters",
       "With --domain: a port that is not a parameter of the API, or a parameter not given.",
       "Give exactly the API's parameters as ports.", Severity::error},
      {"BT026", "Unknown object or wrong object type",
       "With --task: an API argument that is not an object of the task, or an object of the "
       "wrong type.",
       "Use an object of the task of the parameter's type.", Severity::error},
      {"BT027", "Node never ticked",
       "With --task: a node the simulator never ticked in any initial state (a dead branch).",
       "Remove the branch, or fix what keeps it from running.", Severity::warning},
      {"BT028", "Condition result never varies",
       "With --task: a condition that returned the same result in every run (a redundant check "
       "for this task).",
       "Remove the check, or widen the task (--vary) if it should matter.", Severity::warning},
      {"BT029", "Action ticked but its precondition never held",
       "With --task: an action the simulator ticked, but never in a state where its "
       "precondition held: it failed every time.",
       "Establish the precondition first (a condition check or an action before it).",
       Severity::warning},
      {"BT030", "Tree not simulated",
       "With --task: the simulator cannot run the tree (a node it does not implement, a bound "
       "exceeded), so the task checks were skipped.",
       "See the message; the static checks still ran.", Severity::warning},
      {"BT031", "Simulation verdict",
       "With --task: the simulator's verdict over every initial state (a note when good, a "
       "warning otherwise), next to which BT027-BT029 are reported.",
       "Run `btcheck simulate` for the counterexample trace.", Severity::note},
      {"BT032", "Tree too large once SubTrees are expanded",
       "The main tree has more nodes (1,048,576) or levels (1,024) than btcheck simulates once "
       "every <SubTree> is copied in, as BehaviorTree.CPP copies it: a chain of trees that each "
       "use the next twice doubles at every level. `simulate` refuses such a tree.",
       "Repeat work with <Repeat> or <RetryUntilSuccessful> instead of copies, or flatten the "
       "SubTree chain.",
       Severity::error},
      {"BT033", "BeSimulator class ignored",
       "In BeSimulator's dialect (a file without <root>): a control's `class` that is not its "
       "tag's (`<Sequence class=\"FallbackNode\">`), or a condition's `class` that differs from "
       "its `instance_name`. BeSimulator chooses a control by its tag and a condition by its "
       "instance_name, and so does btcheck: the class is ignored.",
       "Write the class that matches (SequenceNode, the condition's instance_name), or leave it "
       "out.",
       Severity::warning},
      {"BT034", "Unknown key in a BeSimulator task",
       "With --domain a BeSimulator task (or an annotation of one): a key its format does not "
       "have, such as `precondition_name`. BeSimulator reads only the keys it knows; btcheck "
       "ignores the others too.",
       "Remove the key, or correct it as the did-you-mean suggests.", Severity::warning},
      {"BT035", "Annotation unused by the task",
       "With --domain an annotation file: a name it annotates that the BeSimulator task it is "
       "applied to does not list (one variant of a task lacks names another uses), so that "
       "annotation is not used.",
       "Nothing when another variant uses the name; otherwise correct it (see the "
       "did-you-mean).",
       Severity::note},
  };
  return rules;
}

}  // namespace btcheck::verify
