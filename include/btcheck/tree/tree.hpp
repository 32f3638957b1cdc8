// The behaviour-tree model, independent of any domain or engine: trees as read from XML, with
// every node's source location. Dialect readers (BehaviorTree.CPP format 3 and 4, BeSimulator)
// fill it; the simulator compiles it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::tree {

enum class Dialect { btcpp_v4, btcpp_v3, besimulator };
std::string_view to_string(Dialect dialect);

struct Port {
  std::string name;
  std::string value;  // as written; "{key}" means a blackboard entry
  SourceLocation where;
};

// What the XML said about a node's category, when it said anything.
enum class CategoryTag { none, action, condition, control, decorator, subtree };

struct Node {
  // The element name as written (e.g. "Sequence", "SequenceStar", "Action", "pick").
  std::string tag;
  // The node's type: the element name in the compact form, the ID attribute in the explicit
  // form (<Action ID="pick"/>), the BeSimulator class (actions) or instance_name (conditions),
  // "SubTree" for SubTree (the referenced tree's ID is in `subtree_id`). Format-3 aliases are
  // translated to their format-4 names (SequenceStar -> SequenceWithMemory,
  // RetryUntilSuccesful -> RetryUntilSuccessful, SubTreePlus -> SubTree), only in format-3
  // files; `tag` keeps the original.
  std::string type;
  CategoryTag category = CategoryTag::none;
  std::string name;         // the instance "name" attribute, if any
  std::vector<Port> ports;  // all other attributes, in order; format-3 port aliases translated
  std::vector<Node> children;
  SourceLocation where;
  // For a node converted from Code-BT code inside a JSON answer: its place in the code
  // (file: the code's source name, "answer.json#code"), since `where`, in the JSON, is no line
  // a model wrote. Unknown for everything else.
  SourceLocation code_where;
  // For an API call converted from Code-BT code: the call as the code wrote it
  // (`grasp("cup")`), which reports show instead of the ground action's `grasp(cup)`. Not
  // written to XML.
  std::string code_text;
  // For SubTree nodes (category subtree): the ID of the tree it runs. Its remapping attributes
  // (`item="{target}"`, `_autoremap="true"`) are in `ports`; format-3 `__autoremap` and
  // `__shared_blackboard="true"` become `_autoremap`.
  std::string subtree_id;

  const Port* find_port(std::string_view port_name) const;
};

struct BehaviorTree {
  std::string id;
  Node root;
  SourceLocation where;
};

// A <TreeNodesModel> entry: a node type declared by the user (or by Nav2 etc.).
struct PortModel {
  std::string name;
  std::string direction;  // "input", "output", "inout"
  std::string type;
  std::string default_value;
  bool has_default = false;
  std::string description;
  // btcheck's extension `required="true"` (BT.CPP and Groot ignore it): the node cannot work
  // without the port, so lint reports its absence (BT004). docs/rules.md.
  bool required = false;
};
struct NodeModel {
  std::string category;  // "Action", "Condition", "Control", "Decorator", "SubTree"
  std::string id;
  std::vector<PortModel> ports;
  SourceLocation where;
  // btcheck's extension `children="2"`, `"1..3"` or `"2.."` (BT.CPP and Groot ignore it): the
  // child counts the node accepts (BT003); -1: not given (max: any number).
  int min_children = -1;
  int max_children = -1;
};

// What a lenient reading (ReadOptions::lenient) recorded instead of throwing.
struct ReadProblem {
  enum class Kind {
    malformed_include,  // an included file is not well-formed XML (or not a tree file)
    missing_include,    // an included file cannot be read
    structure,          // an element or attribute BT.CPP refuses; the reader skipped or guessed
    // Not a fault: a BeSimulator `class` that disagrees with what names the node (a control's
    // tag, a condition's instance_name). It is ignored, as BeSimulator ignores it; the
    // verifier warns (docs/tree-dialects.md).
    besim_class,
  };
  Kind kind = Kind::structure;
  SourceLocation where;
  std::string message;
  std::string help;
};

// An <include> as read: which file included which (by displayed path), and where.
struct IncludeEdge {
  std::string from;
  std::string to;
  SourceLocation where;
  bool followed = false;  // false: not read (on the current include chain, or unreadable)
};

struct TreeDocument {
  Dialect dialect = Dialect::btcpp_v4;
  std::string main_tree;  // main_tree_to_execute, or the only tree
  std::vector<BehaviorTree> trees;
  std::vector<NodeModel> models;
  // Blackboard entries the application sets, declared in <TreeNodesModel> as
  // <BlackboardEntry name="goal"/> (btcheck's extension; BehaviorTree.CPP and Groot skip it).
  std::vector<std::string> blackboard_entries;
  // The file and the tree files it includes, in reading order: files that parsed as XML with a
  // <root> (an include that did not is a problem, not a file, and is never quoted).
  std::vector<std::string> files;
  std::map<std::string, std::string> texts;  // files' texts, with ReadOptions::keep_texts
  SourceLocation where;                      // the <root> element
  // What the first file's <root> said (for the verifier): BTCPP_format as written (empty when
  // absent) and main_tree_to_execute's attribute position (unknown when absent).
  std::string format_attribute;
  SourceLocation main_tree_attribute;
  std::vector<IncludeEdge> includes;  // every <include>, in reading order
  std::vector<ReadProblem> problems;  // lenient reading only

  const BehaviorTree* find_tree(const std::string& id) const;
};

// A tree once every SubTree is copied into it, as BehaviorTree.CPP builds it (and the
// simulator compiles it): its nodes (a SubTree node counts, and so does each copy) and levels.
// Each tree is counted once, so an exponential expansion costs linear time; counts saturate at
// kSaturated. A SubTree cycle (reported elsewhere) counts as nothing.
struct ExpandedSize {
  static constexpr std::uint64_t kSaturated = std::uint64_t{1} << 62;
  std::uint64_t nodes = 0;
  std::uint64_t depth = 0;
};
ExpandedSize expanded_size(const TreeDocument& document, const BehaviorTree& tree);

struct ReadOptions {
  // Element nesting, <root> and <BehaviorTree> included: the most tinyxml2 9 (Debian 12) parses.
  // BehaviorTree.CPP 4 reads deeper trees with its own copy of tinyxml2; see docs/limits.md.
  int max_depth = 98;
  std::size_t max_bytes = 64u << 20;
  std::size_t max_attributes_per_element = 256;
  int max_include_depth = 32;
  // Record recoverable problems in TreeDocument::problems and keep reading (for the verifier):
  // malformed or missing includes, include cycles (not followed; see TreeDocument::includes),
  // unknown elements, missing IDs, a <BehaviorTree> without exactly one root node (the first is
  // kept). A malformed first file still throws.
  bool lenient = false;
  // An <include> must resolve, after symbolic links, inside the folder of the file read first
  // (the root of the include graph) or inside one of these folders; others are refused at the
  // <include>, so that a tree cannot make btcheck read (and quote) any file on the machine.
  std::vector<std::string> include_roots;
  // Keep the text of every file read in TreeDocument::texts (for quoting source lines).
  bool keep_texts = false;
};

// Reads a tree file and its <include>s (paths relative to the including file). The dialect is
// detected: <root BTCPP_format="4">, <root> without it or with "3" is format 3 (unless it uses
// format-4-only constructs... it is read as 3), a file without <root> is BeSimulator's.
// Throws InputError with file:line:col on malformed XML, include cycles, missing files.
TreeDocument load_tree_file(const std::string& path, const ReadOptions& options = {});
TreeDocument parse_tree_string(const std::string& text, const std::string& file_name,
                               const ReadOptions& options = {});

// A port value as BehaviorTree.CPP's convertFromString<bool> reads it: "true", "True", "TRUE",
// "1" and "false", "False", "FALSE", "0"; any other spelling (BT.CPP throws) is nullopt.
std::optional<bool> parse_btcpp_bool(std::string_view text);

// Writes `document` as BehaviorTree.CPP XML: `btcpp_v4`, or `btcpp_v3` with the format-4 names
// translated back (SequenceWithMemory -> SequenceStar, SubTree -> SubTreePlus, Parallel's
// success_count -> success_threshold ...). All trees go into one file (no <include>s). Reading
// the result back gives the same trees and models (ignoring locations and `files`).
// A format-4 node type that is a format-3 alias (a v4 file's "SequenceStar") cannot be written
// to format 3 unchanged. `besimulator` writes the main tree alone with its SubTrees inlined
// (docs/tree-dialects.md); what one such tree cannot say is an InputError at the node.
std::string write_tree_xml(const TreeDocument& document, Dialect dialect);

}  // namespace btcheck::tree
