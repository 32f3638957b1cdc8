// Writes the tree model as BehaviorTree.CPP XML (format 4, or format 3 with the names translated
// back), so that a tree read in any dialect can be handed to BT.CPP or Groot. The output is
// made to read back into the same model: attribute values are escaped (including newlines and
// tabs, which XML would otherwise normalise), and a format-3 file gets SubTreePlus rather than
// v3's plain SubTree, whose attributes mean parent keys rather than values. BeSimulator's
// dialect has one tree per file and no SubTrees: the main tree is written with its SubTrees
// inlined.
#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <stdexcept>

#include "btcheck/tree/btcpp_names.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::tree {
namespace {

void append_escaped(std::string& out, std::string_view value, bool attribute) {
  for (const char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += attribute ? "&quot;" : "\"";
        break;
      case '\n':
        out += attribute ? "&#10;" : "\n";
        break;
      case '\t':
        out += attribute ? "&#9;" : "\t";
        break;
      case '\r':
        out += "&#13;";  // a raw CR would be normalised away
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static constexpr char hex[] = "0123456789ABCDEF";
          out += "&#x";
          out += hex[(static_cast<unsigned char>(c) >> 4) & 0xF];
          out += hex[static_cast<unsigned char>(c) & 0xF];
          out += ';';
        } else {
          out += c;
        }
    }
  }
}

// Element and attribute names are XML names.
bool xml_name(std::string_view name) {
  if (name.empty()) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    const bool start = std::isalpha(c) || c == '_' || c == ':' || c >= 0x80;
    if (!(start || (i > 0 && (std::isdigit(c) || c == '-' || c == '.')))) return false;
  }
  return true;
}

using Attributes = std::vector<std::pair<std::string, std::string>>;

// Adds an attribute unless one of that name is there already: two would be malformed XML.
void add(Attributes& attributes, std::string name, std::string value) {
  for (const auto& [n, v] : attributes)
    if (n == name) return;
  attributes.emplace_back(std::move(name), std::move(value));
}

void open_tag(std::string& out, int indent, std::string_view element, const Attributes& attributes,
              bool empty) {
  out.append(static_cast<std::size_t>(indent) * 2, ' ');
  out += '<';
  out += element;
  for (const auto& [name, value] : attributes) {
    out += ' ';
    out += name;
    out += "=\"";
    append_escaped(out, value, true);
    out += '"';
  }
  out += empty ? "/>\n" : ">\n";
}

void close_tag(std::string& out, int indent, std::string_view element) {
  out.append(static_cast<std::size_t>(indent) * 2, ' ');
  out += "</";
  out += element;
  out += ">\n";
}

std::string_view category_element(CategoryTag category) {
  switch (category) {
    case CategoryTag::action:
      return "Action";
    case CategoryTag::condition:
      return "Condition";
    case CategoryTag::control:
      return "Control";
    case CategoryTag::decorator:
      return "Decorator";
    case CategoryTag::subtree:
      return "SubTree";
    case CategoryTag::none:
      break;
  }
  return {};
}

class Writer {
 public:
  explicit Writer(Dialect dialect) : v3_(dialect == Dialect::btcpp_v3) {}

  std::string write(const TreeDocument& document) {
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    Attributes root;
    if (!v3_) add(root, "BTCPP_format", "4");  // a format-3 <root> has no format attribute
    // The reader takes a file's only tree as its main tree, so a document of one tree is written
    // with it named: a lenient reading that left out a file's other trees (a problem) reads
    // back the same way twice.
    std::string main_tree = document.main_tree;
    if (main_tree.empty() && document.trees.size() == 1) main_tree = document.trees.front().id;
    if (!main_tree.empty()) add(root, "main_tree_to_execute", main_tree);
    open_tag(out_, 0, "root", root, false);
    for (const BehaviorTree& tree : document.trees) {
      Attributes attributes;
      if (!tree.id.empty()) add(attributes, "ID", tree.id);
      open_tag(out_, 1, "BehaviorTree", attributes, false);
      write_node(tree.root, 2);
      close_tag(out_, 1, "BehaviorTree");
    }
    if (!document.models.empty()) {
      open_tag(out_, 1, "TreeNodesModel", {}, false);
      for (const NodeModel& model : document.models)
        write_model(model);
      close_tag(out_, 1, "TreeNodesModel");
    }
    close_tag(out_, 0, "root");
    return std::move(out_);
  }

 private:
  // The element name for a compact-form node. The tag as written is kept when reading it back in
  // this dialect gives the same type (so RetryUntilSuccesful survives a v3 -> v3 round trip).
  std::string compact_element(const Node& node) const {
    if (!v3_) return node.type;
    if (!node.tag.empty() && detail::v4_type_of_v3(node.tag) == node.type) return node.tag;
    return std::string(detail::v3_type_of_v4(node.type));
  }

  // A node in the compact form (its type is the element name) reads back as itself only when
  // the reader does not take that element for another form: <Action>, <Condition>, <Control>
  // and <Decorator> are the explicit form (type in `ID`), <SubTree> (and format 3's
  // <SubTreePlus>) a SubTree. Such types come from BeSimulator's dialect, which has no explicit
  // form (`<Decorator>` there is a node of type Decorator).
  void check_compact_element(const Node& node, const std::string& element) const {
    const std::string format = v3_ ? "3" : "4";
    if (!xml_name(element))
      throw InputError(node.where, "node type `" + node.type +
                                       "` cannot be written in BehaviorTree.CPP format " + format +
                                       ": it is not an XML element name");
    const bool reserved = element == "Action" || element == "Condition" || element == "Control" ||
                          element == "Decorator" || element == "SubTree" ||
                          (v3_ && element == "SubTreePlus");
    if (reserved)
      throw InputError(
          node.where,
          "node type `" + node.type + "` cannot be written in BehaviorTree.CPP " + "format " +
              format + ": <" + element + "> is read as " +
              (element.rfind("SubTree", 0) == 0 ? "a SubTree" : "a node whose type is its `ID`"));
  }

  // A lenient reading keeps an explicit node or a SubTree that has no ID (a ReadProblem);
  // written, the reader would refuse it.
  [[noreturn]] static void refuse_without_id(const Node& node, const std::string& element) {
    throw InputError(node.where,
                     "<" + element + "> without an `ID` cannot be written: the reader refuses it");
  }

  void write_node(const Node& node, int indent) {
    std::string element;
    Attributes attributes;
    const bool subtree = node.category == CategoryTag::subtree;
    if (subtree) {
      element = v3_ ? "SubTreePlus" : "SubTree";
      if (node.subtree_id.empty()) refuse_without_id(node, element);
      add(attributes, "ID", node.subtree_id);
    } else if (node.category != CategoryTag::none) {
      element = category_element(node.category);
      if (node.type.empty()) refuse_without_id(node, element);
      add(attributes, "ID", v3_ ? std::string(detail::v3_type_of_v4(node.type)) : node.type);
    } else {
      element = compact_element(node);
      check_compact_element(node, element);
    }
    if (!node.name.empty()) add(attributes, "name", node.name);
    for (const Port& port : node.ports) {
      std::string name = port.name;
      if (v3_ && node.type == "Parallel") name = detail::v3_parallel_port_of_v4(name);
      if (v3_ && subtree && name == "_autoremap") name = "__autoremap";
      add(attributes, std::move(name), port.value);
    }
    open_tag(out_, indent, element, attributes, node.children.empty());
    if (node.children.empty()) return;
    for (const Node& child : node.children)
      write_node(child, indent + 1);
    close_tag(out_, indent, element);
  }

  void write_model(const NodeModel& model) {
    const std::string element = model.category.empty() ? "Action" : model.category;
    open_tag(out_, 2, element, {{"ID", model.id}}, model.ports.empty());
    if (model.ports.empty()) return;
    for (const PortModel& port : model.ports) {
      const std::string port_element = port.direction == "output"  ? "output_port"
                                       : port.direction == "inout" ? "inout_port"
                                                                   : "input_port";
      Attributes attributes{{"name", port.name}};
      if (!port.type.empty()) add(attributes, "type", port.type);
      if (port.has_default) add(attributes, "default", port.default_value);
      if (port.description.empty()) {
        open_tag(out_, 3, port_element, attributes, true);
        continue;
      }
      // The description is the element's text, as BT.CPP and Groot write it.
      std::string line;
      open_tag(line, 3, port_element, attributes, false);
      line.pop_back();  // keep the text on the same line: no whitespace to trim on reading
      append_escaped(line, port.description, false);
      line += "</" + port_element + ">\n";
      out_ += line;
    }
    close_tag(out_, 2, element);
  }

  bool v3_;
  std::string out_;
};

// BeSimulator's dialect (docs/tree-dialects.md): one tree per file, the main tree with its
// SubTrees inlined, written exactly as read_besimulator reads it back.
class BesimWriter {
 public:
  explicit BesimWriter(const TreeDocument& document) : doc_(document) {}

  std::string write() {
    const BehaviorTree& main = main_tree();
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    open_trees_.push_back(&main);
    // The reader names a tree without the <BehaviorTree> wrapper "BehaviorTree".
    if (main.id != "BehaviorTree") {
      open_tag(out_, 0, "BehaviorTree", {{"ID", main.id}}, false);
      write_node(main.root, 1, false);
      close_tag(out_, 0, "BehaviorTree");
    } else {
      write_node(main.root, 0, false);
    }
    return std::move(out_);
  }

 private:
  static constexpr std::size_t kMaxNodes = std::size_t{1} << 20;

  [[noreturn]] static void fail(const SourceLocation& where, const std::string& message) {
    throw InputError(where, message);
  }

  static std::string ticked(const std::string& s) { return "`" + s + "`"; }

  const BehaviorTree& main_tree() const {
    if (!doc_.main_tree.empty()) {
      if (const BehaviorTree* t = doc_.find_tree(doc_.main_tree)) return *t;
      fail(doc_.where, "the main tree " + ticked(doc_.main_tree) + " is not in the document");
    }
    if (doc_.trees.size() == 1) return doc_.trees.front();
    std::vector<std::string> ids;
    for (const auto& t : doc_.trees)
      ids.push_back(t.id);
    fail(
        doc_.where, doc_.trees.empty()
                        ? std::string("the document has no tree to write")
                        : "a BeSimulator file holds one tree; set main_tree_to_execute to the "
                          "one to write (" +
                              [&] {
                                std::string list;
                                for (const auto& id : ids)
                                  list += (list.empty() ? "" : ", ") + id;
                                return list;
                              }() +
                              ")");
  }

  // `reserved` are attributes the reader takes as the node's class or name, not as ports.
  void add_ports(Attributes& attributes, const Node& node, bool isolated,
                 std::initializer_list<std::string_view> reserved) {
    for (const Port& port : node.ports) {
      const SourceLocation& where = port.where.known() ? port.where : node.where;
      for (const std::string_view r : reserved) {
        if (port.name == r) {
          fail(where, "port " + ticked(port.name) + " of " + ticked(node.type) +
                          " cannot be written in BeSimulator's dialect: the reader takes `" +
                          std::string(r) + "` as the node's name or class");
        }
      }
      if (!xml_name(port.name))
        fail(where, "port name " + ticked(port.name) + " is not an XML name");
      if (isolated && port.value.find('{') != std::string::npos) {
        fail(where, "port " + ticked(port.name) + " of " + ticked(node.type) +
                        " uses the blackboard (" + ticked(port.value) +
                        ") inside a SubTree with its own blackboard; inlined into one BeSimulator "
                        "tree it would share the caller's");
      }
      attributes.emplace_back(port.name, port.value);
    }
  }

  void write_node(const Node& node, int indent, bool isolated) {
    if (++written_ > kMaxNodes) {
      fail(node.where, "inlining the SubTrees gives more than " + std::to_string(kMaxNodes) +
                           " nodes; a BeSimulator file cannot share a subtree");
    }
    // The reader refuses deeper files (ReadOptions::max_depth); the element at `indent` is at
    // nesting depth indent + 1 (the <BehaviorTree> wrapper, when written, is depth 1).
    const int depth = indent + 1;
    if (depth > ReadOptions{}.max_depth) {
      fail(node.where, "with its SubTrees inlined the tree nests deeper than " +
                           std::to_string(ReadOptions{}.max_depth) +
                           " elements, more than the tree reader reads back");
    }
    if (node.category == CategoryTag::subtree) {
      inline_subtree(node, indent, isolated);
      return;
    }
    std::string element;
    Attributes attributes;
    if (node.category == CategoryTag::action) {
      element = "Action";
      // The reader refuses an <Action> without a class and a <Condition> named by nothing (a
      // lenient reading keeps such nodes of other dialects, with no type).
      if (node.type.empty())
        fail(node.where,
             "an action without a type cannot be written: BeSimulator <Action> needs a "
             "`class` attribute");
      attributes.emplace_back("class", node.type);
      if (!node.name.empty()) attributes.emplace_back("instance_name", node.name);
      add_ports(attributes, node, isolated,
                node.name.empty()
                    ? std::initializer_list<std::string_view>{"class", "instance_name", "name"}
                    : std::initializer_list<std::string_view>{"class", "instance_name"});
    } else if (node.category == CategoryTag::condition) {
      // The reader names a condition by instance_name (then also its name) or, without it, by
      // class with the name from `name`.
      element = "Condition";
      if (node.type.empty())
        fail(node.where,
             "a condition without a type cannot be written: BeSimulator <Condition> "
             "needs an `instance_name` attribute");
      if (node.name == node.type) {
        attributes.emplace_back("instance_name", node.type);
        add_ports(attributes, node, isolated, {"instance_name"});
      } else {
        attributes.emplace_back("class", node.type);
        if (!node.name.empty()) attributes.emplace_back("name", node.name);
        add_ports(attributes, node, isolated, {"class", "instance_name", "name"});
      }
    } else {
      if (node.type == "Action" || node.type == "Condition" || !xml_name(node.type)) {
        fail(node.where,
             "node type " + ticked(node.type) + " cannot be written as a BeSimulator element name");
      }
      element = node.type;
      if (!node.name.empty()) attributes.emplace_back("instance_name", node.name);
      // The reader ignores `class` on these nodes (BeSimulator chooses them by tag).
      add_ports(attributes, node, isolated,
                node.name.empty()
                    ? std::initializer_list<std::string_view>{"class", "instance_name", "name"}
                    : std::initializer_list<std::string_view>{"class", "instance_name"});
    }
    open_tag(out_, indent, element, attributes, node.children.empty());
    if (node.children.empty()) return;
    for (const Node& child : node.children)
      write_node(child, indent + 1, isolated);
    close_tag(out_, indent, element);
  }

  // A SubTree is replaced by its tree's root. `_autoremap="true"` shares the caller's
  // blackboard, which is what inlining does; other remapping ports cannot be inlined.
  void inline_subtree(const Node& node, int indent, bool isolated) {
    bool shares = false;
    for (const Port& port : node.ports) {
      if (port.name == "_autoremap" && parse_btcpp_bool(port.value) == true) {
        shares = true;
        continue;
      }
      fail(port.where.known() ? port.where : node.where,
           "SubTree " + ticked(node.subtree_id) + " remaps " + ticked(port.name) +
               "; BeSimulator has no SubTrees and an inlined tree cannot remap ports");
    }
    const BehaviorTree* tree = doc_.find_tree(node.subtree_id);
    if (tree == nullptr)
      fail(node.where, "SubTree " + ticked(node.subtree_id) + " refers to no tree");
    if (std::find(open_trees_.begin(), open_trees_.end(), tree) != open_trees_.end()) {
      std::string chain;
      for (const BehaviorTree* t : open_trees_)
        chain += t->id + " -> ";
      fail(node.where, "SubTree recursion: " + chain + tree->id);
    }
    open_trees_.push_back(tree);
    write_node(tree->root, indent, isolated || !shares);
    open_trees_.pop_back();
  }

  const TreeDocument& doc_;
  std::vector<const BehaviorTree*> open_trees_;  // the SubTree chain being inlined
  std::size_t written_ = 0;
  std::string out_;
};

}  // namespace

std::string write_tree_xml(const TreeDocument& document, Dialect dialect) {
  if (dialect == Dialect::besimulator) return BesimWriter(document).write();
  return Writer(dialect).write(document);
}

}  // namespace btcheck::tree
