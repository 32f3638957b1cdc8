// Tests of the tree XML reader and writer: the three dialects, source locations, includes, every
// input error, hostile inputs, round trips, and the real files of BehaviorTree.CPP and Nav2.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "btcheck/tree/tree.hpp"
#include "input_error_text.hpp"
#include "shared_fixtures.hpp"

namespace btcheck::tree {
namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
  return std::string(BTCHECK_SOURCE_DIR) + "/fixtures/trees/" + name;
}

std::string external(const std::string& name) {
  return std::string(BTCHECK_SOURCE_DIR) + "/../shared/fixtures/external/" + name;
}

// Runs `read`, which must throw InputError whose message contains `text`, at `line` (and
// `column` when it is not -1).
void expect_input_error(const std::function<void()>& read, const std::string& text, int line,
                        int column = -1) {
  try {
    read();
    ADD_FAILURE() << "no InputError; expected one containing \"" << text << '"';
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find(text), std::string::npos)
        << "message: " << e.message() << "\nexpected to contain: " << text;
    EXPECT_EQ(e.where().line, line) << e.what();
    if (column != -1) {
      EXPECT_EQ(e.where().column, column) << e.what();
    }
  }
}

void expect_string_error(const std::string& xml, const std::string& text, int line, int column = -1,
                         const ReadOptions& options = {}) {
  expect_input_error([&] { parse_tree_string(xml, "test.xml", options); }, text, line, column);
}

std::string_view category_name(CategoryTag c) {
  switch (c) {
    case CategoryTag::none:
      return "-";
    case CategoryTag::action:
      return "action";
    case CategoryTag::condition:
      return "condition";
    case CategoryTag::control:
      return "control";
    case CategoryTag::decorator:
      return "decorator";
    case CategoryTag::subtree:
      return "subtree";
  }
  return "?";
}

// The model as text, without locations, so that round trips compare with a readable diff.
void dump_node(std::ostringstream& out, const Node& node, int depth, bool tags) {
  out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << node.type << " ["
      << category_name(node.category) << ']';
  if (tags) out << " tag=" << node.tag;
  if (!node.name.empty()) out << " name=" << node.name;
  if (!node.subtree_id.empty()) out << " subtree=" << node.subtree_id;
  for (const Port& p : node.ports)
    out << ' ' << p.name << "=\"" << p.value << '"';
  out << '\n';
  for (const Node& child : node.children)
    dump_node(out, child, depth + 1, tags);
}

std::string dump(const TreeDocument& doc, bool tags) {
  std::ostringstream out;
  out << "main=" << doc.main_tree << '\n';
  for (const BehaviorTree& tree : doc.trees) {
    out << "tree " << tree.id << '\n';
    dump_node(out, tree.root, 1, tags);
  }
  for (const NodeModel& m : doc.models) {
    out << "model " << m.category << ' ' << m.id << '\n';
    for (const PortModel& p : m.ports)
      out << "  " << p.direction << ' ' << p.name << " type=" << p.type
          << " default=" << (p.has_default ? "\"" + p.default_value + "\"" : "none")
          << " description=" << p.description << '\n';
  }
  return out.str();
}

// A scratch directory for tests that write files, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("btcheck_tree_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ------------------------------------------------------------------------------------------------
// BehaviorTree.CPP format 4

TEST(TreeReader, V4CompactAndExplicitForms) {
  const TreeDocument doc = load_tree_file(fixture("v4_features.xml"));
  EXPECT_EQ(doc.dialect, Dialect::btcpp_v4);
  EXPECT_EQ(doc.main_tree, "Main");
  ASSERT_EQ(doc.trees.size(), 2u);
  ASSERT_EQ(doc.files.size(), 1u);
  EXPECT_EQ(doc.where.line, 3);
  const Node& top = doc.trees[0].root;
  EXPECT_EQ(top.type, "Sequence");
  EXPECT_EQ(top.category, CategoryTag::none);
  EXPECT_EQ(top.name, "top");
  ASSERT_EQ(top.children.size(), 8u);

  const Node& pick = top.children[0];
  EXPECT_EQ(pick.tag, "pick");
  EXPECT_EQ(pick.type, "pick");
  ASSERT_NE(pick.find_port("obj"), nullptr);
  EXPECT_EQ(pick.find_port("obj")->value, "cup");
  EXPECT_EQ(pick.find_port("nope"), nullptr);

  const Node& open = top.children[2];
  EXPECT_EQ(open.tag, "Action");
  EXPECT_EQ(open.type, "open");
  EXPECT_EQ(open.category, CategoryTag::action);
  ASSERT_EQ(open.ports.size(), 1u);  // ID is not a port
  EXPECT_EQ(open.ports[0].name, "door");

  EXPECT_EQ(top.children[3].category, CategoryTag::condition);
  EXPECT_EQ(top.children[3].type, "is_open");
  EXPECT_EQ(top.children[4].category, CategoryTag::control);
  EXPECT_EQ(top.children[4].type, "Fallback");
  EXPECT_EQ(top.children[4].children[0].category, CategoryTag::decorator);
  EXPECT_EQ(top.children[4].children[0].type, "Inverter");

  const Node& sub = top.children[5];
  EXPECT_EQ(sub.tag, "SubTree");
  EXPECT_EQ(sub.type, "SubTree");
  EXPECT_EQ(sub.category, CategoryTag::subtree);
  EXPECT_EQ(sub.subtree_id, "Fetch");
  EXPECT_EQ(sub.name, "fetch_it");
  ASSERT_EQ(sub.ports.size(), 2u);
  EXPECT_EQ(sub.ports[0].name, "item");
  EXPECT_EQ(sub.ports[0].value, "{target}");
  EXPECT_EQ(sub.ports[1].name, "_autoremap");
  EXPECT_EQ(sub.ports[1].value, "true");

  // A format-4 file keeps format-3 names, so that the simulator can say "unknown node".
  EXPECT_EQ(top.children[6].type, "SequenceStar");
  EXPECT_EQ(top.children[7].find_port("success_count")->value, "2");

  ASSERT_NE(doc.find_tree("Fetch"), nullptr);
  EXPECT_EQ(doc.find_tree("Fetch")->root.type, "pick");
  EXPECT_EQ(doc.find_tree("Nope"), nullptr);
}

TEST(TreeReader, NodeAndPortLocations) {
  const TreeDocument doc = load_tree_file(fixture("v4_features.xml"));
  const Node& top = doc.trees[0].root;
  EXPECT_EQ(to_string(top.where), fixture("v4_features.xml") + ":5:5");
  EXPECT_EQ(doc.trees[0].where.line, 4);
  EXPECT_EQ(doc.trees[0].where.column, 3);
  // Two elements on line 6: `      <pick obj="cup"/><place obj="cup" at="{target}"/>`.
  EXPECT_EQ(top.children[0].where.line, 6);
  EXPECT_EQ(top.children[0].where.column, 7);
  EXPECT_EQ(top.children[1].where.line, 6);
  EXPECT_EQ(top.children[1].where.column, 24);
  EXPECT_EQ(top.children[0].ports[0].where.column, 13);  // obj
  EXPECT_EQ(top.children[1].ports[1].where.column, 41);  // at
  EXPECT_EQ(top.children[1].ports[1].where.line, 6);
  // Three elements on line 14.
  const Node& parallel = top.children[7];
  EXPECT_EQ(parallel.where.line, 14);
  EXPECT_EQ(parallel.children[0].where.column, 53);
  EXPECT_EQ(parallel.children[1].where.column, 69);
  EXPECT_EQ(doc.models[0].where.line, 21);
  EXPECT_EQ(doc.models[0].where.column, 5);
}

TEST(TreeReader, ColumnsCountCharactersAndTabs) {
  const std::string xml =
      "<root BTCPP_format=\"4\">\n"
      "<BehaviorTree ID=\"T\"><Sequence><say text=\"caf\xC3\xA9\"/><say\ttext=\"x\"/>"
      "</Sequence></BehaviorTree>\n"
      "</root>\n";
  const TreeDocument doc = parse_tree_string(xml, "t.xml");
  const Node& seq = doc.trees[0].root;
  EXPECT_EQ(seq.where.column, 22);
  EXPECT_EQ(seq.children[0].where.column, 32);
  // "<say text="café"/>" is 18 characters (19 bytes): the next element is at column 50.
  EXPECT_EQ(seq.children[1].where.column, 50);
  EXPECT_EQ(seq.children[1].ports[0].where.column, 55);
  EXPECT_EQ(seq.children[1].ports[0].where.file, "t.xml");
}

TEST(TreeReader, ByteOrderMarkDoesNotShiftColumns) {
  const TreeDocument doc = parse_tree_string(
      "\xEF\xBB\xBF<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><A/></BehaviorTree></root>",
      "bom.xml");
  EXPECT_EQ(doc.where.column, 1);
  EXPECT_EQ(doc.trees[0].root.where.column, 45);
}

TEST(TreeReader, EntitiesAreDecoded) {
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">"
      "<Script code=\"a &lt; 3 &amp;&amp; b &gt; 1\"/></BehaviorTree></root>",
      "e.xml");
  EXPECT_EQ(doc.trees[0].root.ports[0].value, "a < 3 && b > 1");
}

TEST(TreeReader, TreeNodesModel) {
  const TreeDocument doc = load_tree_file(fixture("v4_features.xml"));
  ASSERT_EQ(doc.models.size(), 4u);
  const NodeModel& pick = doc.models[0];
  EXPECT_EQ(pick.category, "Action");
  EXPECT_EQ(pick.id, "pick");
  ASSERT_EQ(pick.ports.size(), 1u);
  EXPECT_EQ(pick.ports[0].direction, "input");
  EXPECT_EQ(pick.ports[0].type, "std::string");
  EXPECT_EQ(pick.ports[0].description, "The object to pick.");
  EXPECT_FALSE(pick.ports[0].has_default);
  const NodeModel& place = doc.models[1];
  ASSERT_EQ(place.ports.size(), 2u);
  EXPECT_EQ(place.ports[1].direction, "inout");
  EXPECT_TRUE(place.ports[1].has_default);
  EXPECT_EQ(place.ports[1].default_value, "{target}");
  EXPECT_EQ(doc.models[2].category, "Condition");
  EXPECT_EQ(doc.models[3].category, "SubTree");
  EXPECT_EQ(doc.models[3].ports[0].description, "what to fetch");
}

TEST(TreeReader, ModelErrors) {
  expect_string_error(
      "<root BTCPP_format=\"4\">\n<TreeNodesModel>\n  <Acton ID=\"x\"/>\n</TreeNodesModel>\n"
      "</root>",
      "unknown element `<Acton>` in <TreeNodesModel>; did you mean `Action`?", 3, 3);
  expect_string_error(
      "<root BTCPP_format=\"4\">\n<TreeNodesModel>\n<Action>\n</Action>\n</TreeNodesModel>\n"
      "</root>",
      "`<Action>` in <TreeNodesModel> needs an `ID` attribute", 3, 1);
  expect_string_error(
      "<root BTCPP_format=\"4\">\n<TreeNodesModel>\n<Action ID=\"a\">\n<input_prot name=\"x\"/>"
      "\n</Action>\n</TreeNodesModel>\n</root>",
      "did you mean `input_port`", 4, 1);
  expect_string_error(
      "<root BTCPP_format=\"4\"><TreeNodesModel><Action ID=\"a\">\n<input_port/>"
      "</Action></TreeNodesModel></root>",
      "`<input_port>` needs a `name` attribute", 2, 1);
  // Groot's artifacts are skipped: metadata, placeholders, a stray port; v3's SubTreePlus model.
  const TreeDocument groot = parse_tree_string(
      "<root><TreeNodesModel><Undefined ID=\"\"/><Condition ID=\"\"/><input_port name=\"x\"/>"
      "<SubTreePlus ID=\"Charge\"/></TreeNodesModel></root>",
      "groot1.xml");
  ASSERT_EQ(groot.models.size(), 1u);
  EXPECT_EQ(groot.models[0].category, "SubTree");
  EXPECT_EQ(groot.models[0].id, "Charge");
  expect_string_error(
      "<root BTCPP_format=\"4\">\n<TreeNodesModel><SubTreePlus ID=\"x\"/></TreeNodesModel>"
      "</root>",
      "did you mean `SubTree`?", 2, 17);
  // Groot's metadata inside a node model is skipped.
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\"><TreeNodesModel><Action ID=\"a\"><MetadataFields/>"
      "<output_port name=\"o\"/></Action></TreeNodesModel></root>",
      "m.xml");
  ASSERT_EQ(doc.models.size(), 1u);
  ASSERT_EQ(doc.models[0].ports.size(), 1u);
  EXPECT_EQ(doc.models[0].ports[0].direction, "output");
}

// ------------------------------------------------------------------------------------------------
// BehaviorTree.CPP format 3

TEST(TreeReader, V3NamesTranslated) {
  const TreeDocument doc = load_tree_file(fixture("v3_names.xml"));
  EXPECT_EQ(doc.dialect, Dialect::btcpp_v3);
  const Node& top = doc.trees[0].root;
  EXPECT_EQ(top.tag, "SequenceStar");
  EXPECT_EQ(top.type, "SequenceWithMemory");
  EXPECT_EQ(top.name, "steps");
  ASSERT_EQ(top.children.size(), 7u);
  EXPECT_EQ(top.children[0].tag, "RetryUntilSuccesful");
  EXPECT_EQ(top.children[0].type, "RetryUntilSuccessful");

  const Node& plus = top.children[1];
  EXPECT_EQ(plus.tag, "SubTreePlus");
  EXPECT_EQ(plus.type, "SubTree");
  EXPECT_EQ(plus.category, CategoryTag::subtree);
  EXPECT_EQ(plus.subtree_id, "Fetch");
  ASSERT_EQ(plus.ports.size(), 2u);
  EXPECT_EQ(plus.ports[0].value, "{target}");
  EXPECT_EQ(plus.ports[1].name, "_autoremap");
  EXPECT_EQ(plus.ports[1].value, "true");

  // v3's plain SubTree maps attributes to parent keys, and shares the blackboard on request.
  const Node& shared = top.children[2];
  EXPECT_EQ(shared.tag, "SubTree");
  EXPECT_EQ(shared.type, "SubTree");
  ASSERT_EQ(shared.ports.size(), 2u);
  EXPECT_EQ(shared.ports[0].name, "item");
  EXPECT_EQ(shared.ports[0].value, "{target}");
  EXPECT_EQ(shared.ports[1].name, "_autoremap");
  EXPECT_EQ(shared.ports[1].value, "true");
  const Node& isolated = top.children[3];
  ASSERT_EQ(isolated.ports.size(), 1u);
  EXPECT_EQ(isolated.ports[0].value, "{already}");

  const Node& parallel = top.children[4];
  ASSERT_EQ(parallel.ports.size(), 2u);
  EXPECT_EQ(parallel.ports[0].name, "success_count");
  EXPECT_EQ(parallel.ports[1].name, "failure_count");
  EXPECT_EQ(parallel.ports[1].where.line, 11);

  EXPECT_EQ(top.children[5].type, "SequenceWithMemory");  // <Control ID="SequenceStar">
  EXPECT_EQ(top.children[5].category, CategoryTag::control);
  EXPECT_EQ(top.children[6].type, "FallbackStar");  // BT.CPP 4 has no equivalent
}

TEST(TreeReader, FormatAttribute) {
  EXPECT_EQ(parse_tree_string("<root BTCPP_format=\"3\"><BehaviorTree ID=\"T\"><SequenceStar>"
                              "<A/></SequenceStar></BehaviorTree></root>",
                              "v3.xml")
                .trees[0]
                .root.type,
            "SequenceWithMemory");
  expect_string_error("<root\n BTCPP_format=\"5\"/>", "unsupported BTCPP_format `5`", 2, 2);
}

// ------------------------------------------------------------------------------------------------
// Trees and the main tree

TEST(TreeReader, MainTreeRules) {
  EXPECT_EQ(parse_tree_string("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Only\"><A/>"
                              "</BehaviorTree></root>",
                              "one.xml")
                .main_tree,
            "Only");
  EXPECT_EQ(parse_tree_string("<root BTCPP_format=\"4\"><BehaviorTree ID=\"X\"><A/></BehaviorTree>"
                              "<BehaviorTree ID=\"Y\"><A/></BehaviorTree></root>",
                              "two.xml")
                .main_tree,
            "");
  // main_tree_to_execute is kept even when it names nothing: the compile step reports that.
  EXPECT_EQ(parse_tree_string("<root BTCPP_format=\"4\" main_tree_to_execute=\"Z\">"
                              "<BehaviorTree ID=\"X\"><A/></BehaviorTree></root>",
                              "z.xml")
                .main_tree,
            "Z");
}

TEST(TreeReader, BehaviorTreeWithoutId) {
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\"><BehaviorTree><A/></BehaviorTree></root>", "noid.xml");
  ASSERT_EQ(doc.trees.size(), 1u);
  EXPECT_EQ(doc.trees[0].id, "BehaviorTree_0");
  EXPECT_EQ(doc.main_tree, "BehaviorTree_0");
  expect_string_error(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"X\"><A/></BehaviorTree>\n"
      "<BehaviorTree><A/></BehaviorTree>\n</root>",
      "<BehaviorTree> needs an `ID` attribute when the file has several trees", 3, 1);
}

TEST(TreeReader, DuplicateTreeIdsAreKept) {
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><First/>"
      "</BehaviorTree><BehaviorTree ID=\"T\"><Second/></BehaviorTree></root>",
      "dup.xml");
  ASSERT_EQ(doc.trees.size(), 2u);
  EXPECT_EQ(doc.find_tree("T")->root.type, "Second");  // the last, like BT.CPP
}

TEST(TreeReader, StructureErrors) {
  expect_string_error("<root BTCPP_format=\"4\">\n  <BehaviourTree ID=\"T\"/>\n</root>",
                      "unknown element `<BehaviourTree>` in <root>; did you mean `BehaviorTree`?",
                      2, 3);
  expect_string_error("<root BTCPP_format=\"4\">\n  <Include path=\"x.xml\"/>\n</root>",
                      "did you mean `include`?", 2, 3);
  expect_string_error("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"T\"/>\n</root>",
                      "<BehaviorTree ID=\"T\"> has no root node", 2, 3);
  expect_string_error(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<A/>\n  <B/>\n</BehaviorTree>\n</root>",
      "must have exactly one root node; this is a second one", 4, 3);
  expect_string_error(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Sequence>\n  <Action name=\"x\"/>"
      "</Sequence></BehaviorTree></root>",
      "`<Action>` needs an `ID` attribute", 3, 3);
  expect_string_error(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<SubTree item=\"{x}\"/></BehaviorTree>"
      "</root>",
      "`<SubTree>` needs an `ID` attribute", 2, 1);
}

// ------------------------------------------------------------------------------------------------
// BeSimulator

TEST(TreeReader, BeSimulatorPlain) {
  const TreeDocument doc = load_tree_file(fixture("besim_plain.xml"));
  EXPECT_EQ(doc.dialect, Dialect::besimulator);
  ASSERT_EQ(doc.trees.size(), 1u);
  EXPECT_EQ(doc.trees[0].id, "BehaviorTree");
  EXPECT_EQ(doc.main_tree, "BehaviorTree");
  const Node& root = doc.trees[0].root;
  EXPECT_EQ(root.type, "Fallback");
  EXPECT_EQ(root.name, "root");
  EXPECT_TRUE(root.ports.empty());
  const Node& cond = root.children[0];
  EXPECT_EQ(cond.type, "cup_in_hand");
  EXPECT_EQ(cond.category, CategoryTag::condition);
  EXPECT_EQ(cond.name, "cup_in_hand");
  // BeSimulator looks a condition up by its instance_name and ignores its class: no port.
  EXPECT_TRUE(cond.ports.empty());
  EXPECT_TRUE(doc.problems.empty());  // recorded only for the verifier (lenient reading)
  const Node& pick = root.children[1].children[0];
  EXPECT_EQ(pick.type, "Pick");
  EXPECT_EQ(pick.category, CategoryTag::action);
  EXPECT_EQ(pick.name, "pick_cup");
  ASSERT_EQ(pick.ports.size(), 1u);
  EXPECT_EQ(pick.ports[0].name, "obj");
  EXPECT_EQ(pick.where.line, 4);
  EXPECT_EQ(pick.where.column, 5);
  EXPECT_EQ(root.children[1].children[1].name, "");
}

TEST(TreeReader, BeSimulatorWrapper) {
  const TreeDocument doc = load_tree_file(fixture("besim_wrapper.xml"));
  EXPECT_EQ(doc.dialect, Dialect::besimulator);
  EXPECT_EQ(doc.trees[0].id, "Tidy");
  EXPECT_EQ(doc.main_tree, "Tidy");
  EXPECT_EQ(doc.trees[0].root.type, "Sequence");
  EXPECT_EQ(doc.trees[0].root.children[0].type, "door_open");
  EXPECT_EQ(doc.trees[0].root.children[1].type, "Enter");
  expect_string_error("<Sequence>\n  <Action instance_name=\"x\"/>\n</Sequence>",
                      "BeSimulator <Action> needs a `class` attribute", 2, 3);
}

// BeSimulator's published trees (BTSIMBENCH) put `class` on every node; its loader chooses a
// control by its tag and a condition by its instance_name, so those classes are no ports.
TEST(TreeReader, BeSimulatorPublishedStyleClassIsNoPort) {
  const std::string xml =
      "<Sequence class=\"SequenceNode\" instance_name=\"main\">\n"
      "  <Fallback class=\"SequenceNode\" instance_name=\"f\">\n"
      "    <Condition class=\"IsNear?\" instance_name=\"IsNear?\"></Condition>\n"
      "    <Condition class=\"Other?\" instance_name=\"Held?\"></Condition>\n"
      "    <Action class=\"move\" instance_name=\"go\"></Action>\n"
      "  </Fallback>\n"
      "</Sequence>\n";
  for (const bool lenient : {false, true}) {
    ReadOptions options;
    options.lenient = lenient;
    const TreeDocument doc = parse_tree_string(xml, "pub.xml", options);
    const Node& root = doc.trees.at(0).root;
    EXPECT_EQ(root.type, "Sequence");
    EXPECT_TRUE(root.ports.empty());
    const Node& fallback = root.children.at(0);
    EXPECT_EQ(fallback.type, "Fallback");  // the tag, whatever the class says
    EXPECT_TRUE(fallback.ports.empty());
    EXPECT_EQ(fallback.children.at(0).type, "IsNear?");
    EXPECT_TRUE(fallback.children.at(0).ports.empty());
    EXPECT_EQ(fallback.children.at(1).type, "Held?");  // by instance_name, as BeSimulator
    EXPECT_TRUE(fallback.children.at(1).ports.empty());
    EXPECT_EQ(fallback.children.at(2).type, "move");
    EXPECT_EQ(fallback.children.at(2).name, "go");
    if (!lenient) {
      EXPECT_TRUE(doc.problems.empty());
      continue;
    }
    // The lenient reading (the verifier's) records each disagreeing class at the attribute.
    ASSERT_EQ(doc.problems.size(), 2u);
    EXPECT_EQ(doc.problems[0].kind, ReadProblem::Kind::besim_class);
    EXPECT_EQ(to_string(doc.problems[0].where), "pub.xml:2:13");
    EXPECT_EQ(doc.problems[0].message,
              "BeSimulator `class` `SequenceNode` disagrees with the tag `<Fallback>`: "
              "BeSimulator chooses a control by its tag, so this node is a `Fallback`; the "
              "class is ignored");
    EXPECT_EQ(doc.problems[0].help,
              "write the class BeSimulator would: class=\"FallbackNode\", or leave it out");
    EXPECT_EQ(to_string(doc.problems[1].where), "pub.xml:4:16");
    EXPECT_EQ(doc.problems[1].message,
              "BeSimulator `class` `Other?` differs from `instance_name` `Held?`: BeSimulator "
              "looks a condition up by its instance_name, so this node is the condition "
              "`Held?`; the class is ignored");
    EXPECT_EQ(doc.problems[1].help, "write the class BeSimulator would: class=\"Held?\"");
  }
}

// ------------------------------------------------------------------------------------------------
// Includes

TEST(TreeReader, IncludesRelativeRecursiveAndDiamond) {
  const TreeDocument doc = load_tree_file(fixture("include/main.xml"));
  std::vector<std::string> files;
  for (const auto& f : doc.files)
    files.push_back(fs::path(f).lexically_relative(fixture("include")).string());
  EXPECT_EQ(files, (std::vector<std::string>{"main.xml", "sub/left.xml", "common.xml",
                                             "sub/right.xml", "sub/legacy.xml"}));
  std::vector<std::string> ids;
  for (const auto& t : doc.trees)
    ids.push_back(t.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"Common", "Left", "Right", "Legacy", "Main"}));
  EXPECT_EQ(doc.main_tree, "Main");  // the first file's only tree, not left.xml's attribute
  EXPECT_EQ(doc.dialect, Dialect::btcpp_v4);
  // Translation is per file: format-3 legacy.xml is translated, format-4 main.xml is not.
  EXPECT_EQ(doc.find_tree("Legacy")->root.type, "SequenceWithMemory");
  EXPECT_EQ(doc.find_tree("Main")->root.children[2].type, "SequenceStar");
  // Locations name the file each node is in.
  EXPECT_EQ(fs::path(doc.find_tree("Common")->root.where.file).filename(), "common.xml");
  EXPECT_EQ(doc.find_tree("Common")->root.where.line, 3);
}

TEST(TreeReader, IncludeOfItself) {
  expect_input_error([] { load_tree_file(fixture("include_cycle/self.xml")); },
                     "include cycle: " + fixture("include_cycle/self.xml") + " -> " +
                         fixture("include_cycle/self.xml"),
                     2, 3);
}

TEST(TreeReader, IncludeCycleOfTwoFiles) {
  expect_input_error([] { load_tree_file(fixture("include_cycle/a.xml")); },
                     "include cycle: " + fixture("include_cycle/a.xml") + " -> " +
                         fixture("include_cycle/b.xml") + " -> " + fixture("include_cycle/a.xml"),
                     3, 3);
  try {
    load_tree_file(fixture("include_cycle/a.xml"));
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, fixture("include_cycle/b.xml"));  // where the cycle closes
  }
}

TEST(TreeReader, IncludeErrors) {
  expect_input_error(
      [] { load_tree_file(fixture("include_errors/missing.xml")); },
      "cannot open `" + fixture("include_errors/no_such_file.xml") + "`: No such file or directory",
      3, 3);
  expect_input_error([] { load_tree_file(fixture("include_errors/ros_pkg.xml")); },
                     "ros_pkg includes are not supported", 2, 12);
  expect_string_error("<root BTCPP_format=\"4\">\n<include/>\n</root>",
                      "<include> needs a `path` attribute", 2, 1);
  expect_string_error("<root BTCPP_format=\"4\">\n<include path=\".\"/>\n</root>", "is a directory",
                      2, 1);
}

TEST(TreeReader, IncludeFromStringIsRelativeToItsName) {
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\"><include path=\"common.xml\"/>"
      "<BehaviorTree ID=\"M\"><SubTree ID=\"Common\"/></BehaviorTree></root>",
      fixture("include/virtual.xml"));
  EXPECT_EQ(doc.files.size(), 2u);
  EXPECT_NE(doc.find_tree("Common"), nullptr);
  EXPECT_EQ(doc.main_tree, "M");
}

// "<prefix><n>.xml", built by appending (GCC 12 warns falsely on `"literal" + std::string`).
std::string numbered(std::string prefix, int n) {
  prefix += std::to_string(n);
  prefix += ".xml";
  return prefix;
}

TEST(TreeReader, IncludeChainTooDeep) {
  const TempDir dir("chain");
  for (int i = 0; i < 40; ++i) {
    std::string xml = "<root BTCPP_format=\"4\">\n<include path=\"";
    xml += numbered("f", i + 1);
    xml += "\"/>\n</root>\n";
    dir.write(numbered("f", i), xml);
  }
  dir.write("f40.xml", "<root BTCPP_format=\"4\"/>");
  expect_input_error([&] { load_tree_file((dir.path() / "f0.xml").string()); },
                     "includes nested deeper than 32 files", 2, 1);
  ReadOptions generous;
  generous.max_include_depth = 64;
  EXPECT_EQ(load_tree_file((dir.path() / "f0.xml").string(), generous).files.size(), 41u);
}

TEST(TreeReader, IncludeDiamondChainIsLinear) {
  // Each level includes the next one twice: 2^30 reads if included files were re-read.
  const TempDir dir("diamond");
  for (int i = 0; i < 30; ++i) {
    const std::string next = numbered("d", i + 1);
    std::string xml = "<root BTCPP_format=\"4\"><include path=\"";
    xml += next;
    xml += "\"/><include path=\"./";
    xml += next;
    xml += "\"/></root>";
    dir.write(numbered("d", i), xml);
  }
  dir.write("d30.xml",
            "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Leaf\"><A/></BehaviorTree>"
            "</root>");
  const TreeDocument doc = load_tree_file((dir.path() / "d0.xml").string());
  EXPECT_EQ(doc.files.size(), 31u);
  EXPECT_EQ(doc.trees.size(), 1u);
  EXPECT_EQ(doc.main_tree, "Leaf");  // the first file has no tree; the document has one
}

TEST(TreeReader, IncludedFileMustHaveRoot) {
  const TempDir dir("noroot");
  dir.write("child.xml", "<Sequence><A/></Sequence>");
  const std::string main =
      dir.write("main.xml", "<root BTCPP_format=\"4\"><include path=\"child.xml\"/></root>");
  expect_input_error([&] { load_tree_file(main); }, "an included file must have a <root> element",
                     1, 1);
}

// ------------------------------------------------------------------------------------------------
// Input errors

TEST(TreeReaderErrors, MalformedXml) {
  expect_string_error("<root>\n<Sequence>\n  </Fallback>\n</root>",
                      "malformed XML: mismatched element: `</Fallback>` closes `<Sequence>` "
                      "(line 2)",
                      3, 3);
  expect_string_error("<root>\n<Sequence>\n<A/>\n", "element `<Sequence>` is never closed", 2, 1);
  expect_string_error("<root>\n<A x=\"1\" x=\"2\"/>\n</root>",
                      "malformed XML: bad attribute in element `A`", 2);
  expect_string_error("<root>\n<A x=1/>\n</root>", "bad attribute in element `A`", 2);
  expect_string_error("<root>\n<!-- no end\n</root>", "unterminated comment", 2);
  expect_string_error("<root><<A/></root>", "malformed XML", 1);
  expect_string_error("<root>\n<A/ >\n</root>", "malformed XML: cannot read element", 2);
}

TEST(TreeReaderErrors, EmptyFiles) {
  expect_string_error("", "empty file", 0);
  expect_string_error(" \n\t\n", "empty file", 0);
  expect_string_error("<!-- only a comment -->", "empty file: no XML element", 0);
  const TempDir dir("empty");
  const std::string path = dir.write("empty.xml", "");
  expect_input_error([&] { load_tree_file(path); }, "empty file", 0);
}

TEST(TreeReaderErrors, NulBytes) {
  expect_string_error(std::string("<root BTCPP_format=\"4\"/>\n\0junk", 31), "NUL byte in the file",
                      2, 1);
  expect_string_error(std::string("<\0r\0o\0o\0t\0>\0", 12), "NUL byte", 1, 2);  // UTF-16
}

TEST(TreeReaderErrors, ContentAroundTheRoot) {
  expect_string_error("<root BTCPP_format=\"4\"/>\n<root BTCPP_format=\"4\"/>",
                      "content after the root element: a second root element `<root>`", 2, 1);
  expect_string_error("<root BTCPP_format=\"4\"/>\n  trailing text",
                      "content after the root element", 2, 3);
  expect_string_error("<root BTCPP_format=\"4\">\n</root>\n</extra>",
                      "content after the root element", 3, 1);
  expect_string_error("junk <root BTCPP_format=\"4\"/>", "text before the root element", 1, 1);
  // Comments and declarations around the root are XML, not content.
  EXPECT_NO_THROW(parse_tree_string(
      "<?xml version=\"1.0\"?>\n<!-- a -->\n<root BTCPP_format=\"4\"/>\n<!-- b -->\n", "c.xml"));
}

TEST(TreeReaderErrors, FilesThatCannotBeRead) {
  expect_input_error([] { load_tree_file(fixture("no_such_file.xml")); },
                     "No such file or directory", 0);
  expect_input_error([] { load_tree_file(fixture("include")); }, "is a directory", 0);
  ReadOptions small;
  small.max_bytes = 100;
  expect_input_error([&] { load_tree_file(fixture("v4_features.xml"), small); },
                     "is larger than 100 bytes, the input size limit", 0);
  expect_string_error(std::string(200, ' '), "file too large", 0, -1, small);
}

// ------------------------------------------------------------------------------------------------
// Hostile inputs: errors with a location, quickly, never a crash or a hang

std::string nested(const std::string& head, int depth, const std::string& tail) {
  std::string xml = head;
  for (int i = 0; i < depth; ++i)
    xml += "<Sequence>";
  xml += "<A/>";
  for (int i = 0; i < depth; ++i)
    xml += "</Sequence>";
  return xml + tail;
}

TEST(TreeHostile, DeepNesting) {
  const std::string head = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n";
  const std::string tail = "</BehaviorTree></root>";
  expect_string_error(nested(head, 10000, tail), "nesting deeper than 98 elements", 2,
                      1 + 10 * 96);  // root and BehaviorTree are levels 1 and 2
  expect_string_error(nested("", 10000, ""), "nesting deeper than 98 elements", 1, 1 + 10 * 98);
  // 98 levels with <A/>: the most tinyxml2 9 parses, and so the default limit.
  EXPECT_NO_THROW(parse_tree_string(nested(head, 95, tail), "ok.xml"));
  expect_string_error(nested(head, 96, tail), "nesting deeper than 98 elements", 2, 1 + 10 * 96);
  // With the limit raised past tinyxml2's own, its failure is still a clean error.
  ReadOptions deep;
  deep.max_depth = 1000;
  expect_string_error(nested(head, 500, tail),
                      "nesting deeper than 100 elements (tinyxml2's limit)", 2, -1, deep);
}

TEST(TreeHostile, HundredThousandAttributes) {
  std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<pick";
  for (int i = 0; i < 100000; ++i)
    xml += " a" + std::to_string(i) + "=\"1\"";
  xml += "/></BehaviorTree></root>";
  const auto start = std::chrono::steady_clock::now();
  expect_string_error(xml, "element `<pick>` has more than 256 attributes", 2, 1);
  std::string same = "<root><x";
  for (int i = 0; i < 100000; ++i)
    same += " a=\"1\"";
  same += "/></root>";
  expect_string_error(same, "has more than 256 attributes", 1, 7);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_NO_THROW(parse_tree_string(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><pick" +
          [] {
            std::string a;
            for (int i = 0; i < 256; ++i)
              a += " a" + std::to_string(i) + "=\"1\"";
            return a;
          }() +
          "/></BehaviorTree></root>",
      "ok.xml"));
}

TEST(TreeHostile, GarbageNeverCrashes) {
  std::mt19937 rng(12345);
  const std::string xmlish = "<>/=\"' \n\tabAB!?-[]{}&;#x0";
  int parsed = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text(1 + rng() % 300, ' ');
    for (char& c : text)
      c = round % 2 == 0 ? static_cast<char>(1 + rng() % 255) : xmlish[rng() % xmlish.size()];
    if (round % 3 == 0) text = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">" + text;
    try {
      parse_tree_string(text, "garbage.xml");
      ++parsed;
    } catch (const InputError& e) {
      EXPECT_FALSE(e.message().empty());
    }
  }
  SUCCEED() << parsed << " of the random inputs happened to be trees";
}

TEST(TreeHostile, BinaryFile) {
  const TempDir dir("binary");
  std::string bytes(
      "\x7f"
      "ELF\0",
      5);  // the first NUL is at line 1, column 5
  for (int i = 0; i < 4096; ++i)
    bytes += static_cast<char>((i * 37 + 11) % 256);
  const std::string path = dir.write("tree.bin", bytes);
  expect_input_error([&] { load_tree_file(path); }, "NUL byte", 1, 5);
}

TEST(TreeHostile, DeviceThatNeverEnds) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  ReadOptions small;
  small.max_bytes = 1 << 20;
  expect_input_error([&] { load_tree_file("/dev/zero", small); },
                     "does not end: more than 1 MiB read from a pipe or device", 0);
}

// ------------------------------------------------------------------------------------------------
// Writer

void expect_round_trip(const TreeDocument& doc, Dialect dialect, bool compare_tags) {
  const std::string xml = write_tree_xml(doc, dialect);
  TreeDocument again;
  try {
    again = parse_tree_string(xml, "written.xml");
  } catch (const InputError& e) {
    FAIL() << e.what() << "\n" << xml;
  }
  EXPECT_EQ(again.dialect, dialect);
  EXPECT_EQ(dump(again, compare_tags), dump(doc, compare_tags)) << xml;
}

TEST(TreeWriter, RoundTripsFixtures) {
  for (const char* name :
       {"v4_features.xml", "include/main.xml", "besim_plain.xml", "besim_wrapper.xml"}) {
    SCOPED_TRACE(name);
    const TreeDocument doc = load_tree_file(fixture(name));
    const bool v4_file =
        doc.dialect == Dialect::btcpp_v4 && std::string(name) != "include/main.xml";
    expect_round_trip(doc, Dialect::btcpp_v4, v4_file);
    if (std::string(name) != "v4_features.xml" && std::string(name) != "include/main.xml")
      expect_round_trip(doc, Dialect::btcpp_v3, false);  // those two use v4's SequenceStar
  }
  const TreeDocument v3 = load_tree_file(fixture("v3_names.xml"));
  expect_round_trip(v3, Dialect::btcpp_v4, false);
  expect_round_trip(v3, Dialect::btcpp_v3, false);
}

// Found by fuzzing (fixtures/fuzz/tree_xml/): BeSimulator's dialect has no explicit form, so
// `<Decorator>` there is a node of type Decorator. Written compact in format 4 it would read back
// as an explicit <Decorator> without an ID; it is refused at the node instead.
TEST(TreeWriter, RefusesCompactTypesReadAsAnotherForm) {
  const TreeDocument doc =
      parse_tree_string("<Sequence>\n  <Decorator x=\"1\"/>\n</Sequence>\n", "t.xml");
  ASSERT_EQ(doc.dialect, Dialect::besimulator);
  EXPECT_EQ(testing::input_error_text([&] { write_tree_xml(doc, Dialect::btcpp_v4); }),
            "t.xml:2:3: node type `Decorator` cannot be written in BehaviorTree.CPP format 4: "
            "<Decorator> is read as a node whose type is its `ID`");
  EXPECT_EQ(testing::input_error_text([&] { write_tree_xml(doc, Dialect::btcpp_v3); }),
            "t.xml:2:3: node type `Decorator` cannot be written in BehaviorTree.CPP format 3: "
            "<Decorator> is read as a node whose type is its `ID`");
  const TreeDocument plus =
      parse_tree_string("<Sequence>\n  <SubTreePlus x=\"1\"/>\n</Sequence>\n", "t.xml");
  EXPECT_EQ(testing::input_error_text([&] { write_tree_xml(plus, Dialect::btcpp_v3); }),
            "t.xml:2:3: node type `SubTreePlus` cannot be written in BehaviorTree.CPP format 3: "
            "<SubTreePlus> is read as a SubTree");
  // Format 4 has no SubTreePlus: it is an ordinary node type there.
  const TreeDocument back = parse_tree_string(write_tree_xml(plus, Dialect::btcpp_v4), "w.xml");
  EXPECT_EQ(back.trees.at(0).root.children.at(0).type, "SubTreePlus");
}

// Found by fuzzing (fixtures/fuzz/tree_xml/): a lenient reading keeps an explicit node or a
// SubTree that has no ID, with an empty type. No dialect's reader accepts it written back.
TEST(TreeWriter, RefusesNodesWithoutType) {
  ReadOptions lenient;
  lenient.lenient = true;
  const std::string head = "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    ";
  const std::string tail = "\n  </BehaviorTree>\n</root>\n";
  const auto written = [&](const std::string& node, Dialect dialect) {
    const TreeDocument doc = parse_tree_string(head + node + tail, "t.xml", lenient);
    EXPECT_EQ(doc.problems.size(), 1u) << node;
    return testing::input_error_text([&] { write_tree_xml(doc, dialect); });
  };
  EXPECT_EQ(written("<Action x=\"1\"/>", Dialect::btcpp_v4),
            "t.xml:3:5: <Action> without an `ID` cannot be written: the reader refuses it");
  EXPECT_EQ(written("<Condition/>", Dialect::btcpp_v3),
            "t.xml:3:5: <Condition> without an `ID` cannot be written: the reader refuses it");
  EXPECT_EQ(written("<SubTree/>", Dialect::btcpp_v3),
            "t.xml:3:5: <SubTreePlus> without an `ID` cannot be written: the reader refuses it");
  EXPECT_EQ(written("<Action x=\"1\"/>", Dialect::besimulator),
            "t.xml:3:5: an action without a type cannot be written: BeSimulator <Action> needs a "
            "`class` attribute");
  EXPECT_EQ(written("<Condition/>", Dialect::besimulator),
            "t.xml:3:5: a condition without a type cannot be written: BeSimulator <Condition> "
            "needs an `instance_name` attribute");
}

// Found by fuzzing (fixtures/fuzz/tree_xml/): a lenient reading left out a file's second tree (no
// root node), so the document has one tree and no main tree. Written without
// main_tree_to_execute, it read back with its only tree as the main tree and was written
// differently the second time.
TEST(TreeWriter, NamesTheOnlyTreeAsMain) {
  ReadOptions lenient;
  lenient.lenient = true;
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <AlwaysSuccess/>\n"
      "  </BehaviorTree>\n  <BehaviorTree ID=\"Other\"/>\n</root>\n",
      "t.xml", lenient);
  ASSERT_EQ(doc.trees.size(), 1u);
  EXPECT_EQ(doc.main_tree, "");
  const std::string expected =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "  <BehaviorTree ID=\"Main\">\n    <AlwaysSuccess/>\n  </BehaviorTree>\n</root>\n";
  const std::string written = write_tree_xml(doc, Dialect::btcpp_v4);
  EXPECT_EQ(written, expected);
  EXPECT_EQ(write_tree_xml(parse_tree_string(written, "w.xml"), Dialect::btcpp_v4), expected);
}

// Found by fuzzing (fixtures/fuzz/tree_xml/): BeSimulator's reader ignores `class` on a node it
// chooses by tag, so a format-4 port named `class` was lost when written in its dialect.
TEST(TreeWriter, RefusesClassPortInBesimulator) {
  const TreeDocument doc = parse_tree_string(
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    <Sequence>\n"
      "      <Wipe class=\"fast\"/>\n    </Sequence>\n  </BehaviorTree>\n</root>\n",
      "t.xml");
  EXPECT_EQ(testing::input_error_text([&] { write_tree_xml(doc, Dialect::besimulator); }),
            "t.xml:4:13: port `class` of `Wipe` cannot be written in BeSimulator's dialect: the "
            "reader takes `class` as the node's name or class");
}

TEST(TreeWriter, WritesV3Names) {
  const TreeDocument doc = load_tree_file(fixture("v3_names.xml"));
  const std::string v3 = write_tree_xml(doc, Dialect::btcpp_v3);
  EXPECT_EQ(v3.find("BTCPP_format"), std::string::npos);
  EXPECT_NE(v3.find("<SequenceStar name=\"steps\">"), std::string::npos) << v3;
  EXPECT_NE(v3.find("<RetryUntilSuccesful num_attempts=\"3\">"), std::string::npos) << v3;
  EXPECT_NE(v3.find("<SubTreePlus ID=\"Fetch\" item=\"{target}\" __autoremap=\"true\"/>"),
            std::string::npos)
      << v3;
  EXPECT_NE(v3.find("<Parallel success_threshold=\"2\" failure_threshold=\"1\">"),
            std::string::npos)
      << v3;
  const std::string v4 = write_tree_xml(doc, Dialect::btcpp_v4);
  EXPECT_NE(v4.find("<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"), std::string::npos);
  EXPECT_NE(v4.find("<SequenceWithMemory name=\"steps\">"), std::string::npos) << v4;
  EXPECT_NE(v4.find("<SubTree ID=\"Fetch\" item=\"{target}\" _autoremap=\"true\"/>"),
            std::string::npos)
      << v4;
  EXPECT_NE(v4.find("<Control ID=\"SequenceWithMemory\">"), std::string::npos) << v4;
}

TEST(TreeWriter, EscapesValues) {
  TreeDocument doc;
  doc.main_tree = "T";
  BehaviorTree tree;
  tree.id = "T";
  tree.root.type = "Script";
  tree.root.ports.push_back({"code", "a < b && c > \"d\"\n\te\r 'f'", {}});
  tree.root.name = "odd & \"named\"";
  doc.trees.push_back(tree);
  NodeModel model;
  model.category = "Action";
  model.id = "Script";
  model.ports.push_back({"code", "input", "std::string", "1 < 2", true, "runs <code> & more"});
  doc.models.push_back(model);
  expect_round_trip(doc, Dialect::btcpp_v4, false);
  // BeSimulator's dialect keeps the node, its name and its escaped port (models are not written).
  const TreeDocument back =
      parse_tree_string(write_tree_xml(doc, Dialect::besimulator), "besim.xml");
  ASSERT_EQ(back.trees.size(), 1u);
  EXPECT_EQ(back.trees[0].root.type, "Script");
  EXPECT_EQ(back.trees[0].root.name, tree.root.name);
  ASSERT_EQ(back.trees[0].root.ports.size(), 1u);
  EXPECT_EQ(back.trees[0].root.ports[0].value, tree.root.ports[0].value);
  EXPECT_TRUE(back.models.empty());
}

// ------------------------------------------------------------------------------------------------
// Real files: BehaviorTree.CPP 4.10's examples and tests, Nav2's navigator trees, BTGenBot's trees

std::vector<fs::path> external_xml_files() {
  std::vector<fs::path> files;
  for (const char* dir : {"behaviortree_cpp", "nav2", "btgenbot"}) {
    const fs::path root = external(dir);
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".xml")
        files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(TreeExternal, EveryFileLoadsAndRoundTrips) {
  const auto files = external_xml_files();
  BTCHECK_REQUIRE_SHARED();
  EXPECT_GE(files.size(), 50u);
  // None of them is broken: every file there is read without an error.
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    TreeDocument doc;
    try {
      // BT.CPP's include tests include `../` files: their folder is allowed explicitly.
      ReadOptions read;
      read.include_roots = {external("behaviortree_cpp/tests/trees")};
      doc = load_tree_file(file.string(), read);
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_NE(doc.dialect, Dialect::besimulator);
    expect_round_trip(doc, Dialect::btcpp_v4, false);
  }
}

// BTGenBot's 594 LLM-training records. 14 are genuinely unusable, the others load. Python's
// strict parser rejects 12 more, for `--` inside comments and `<` inside attribute values:
// tinyxml2, and so BehaviorTree.CPP, accepts those, and so does btcheck.
TEST(TreeExternal, BtGenBotDatasetRecords) {
  const std::string path = external("btgenbot/dataset/bt_dataset.json");
  BTCHECK_REQUIRE_SHARED();
  std::ifstream in(path);
  const auto records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 594u);
  const TempDir dir("btgenbot");  // includes resolve here, where nothing exists
  const std::map<std::size_t, std::string> expected_failures{
      {118, "mismatched element: `</BehaviorTree>` closes `<Sequence>`"},
      {169, "cannot open"},  // <include path="FreeWalking.xml">: not part of the record
      {220, "cannot open"},
      {273, "mismatched element: `</root>` closes `<Fallback>`"},
      {290, "<BehaviorTree ID=\"MainTree\"> has no root node"},
      {302, "mismatched element: `</Sequence>` closes `<SubTree>`"},
      {338, "cannot open"},
      {349, "mismatched element: `</BehaviorTree>` closes `<Sequence>`"},
      {359, "cannot open"},
      {422, "cannot open"},
      {460, "cannot open"},
      {486, "cannot open"},
      {490, "unknown element `<BehaviourTree>` in <root>; did you mean `BehaviorTree`?"},
      {576, "cannot open"},
  };
  std::map<std::size_t, std::string> failures;
  for (std::size_t i = 0; i < records.size(); ++i) {
    try {
      const TreeDocument doc =
          parse_tree_string(records[i].at("output").get<std::string>(),
                            (dir.path() / numbered("record", static_cast<int>(i))).string());
      EXPECT_FALSE(doc.trees.empty()) << "record " << i;
    } catch (const InputError& e) {
      failures[i] = e.message();
    }
  }
  for (const auto& [i, message] : failures) {
    const auto it = expected_failures.find(i);
    if (it == expected_failures.end()) {
      ADD_FAILURE() << "record " << i << ": " << message;
    } else {
      EXPECT_NE(message.find(it->second), std::string::npos) << "record " << i << ": " << message;
    }
  }
  EXPECT_EQ(failures.size(), expected_failures.size());
}

TEST(TreeExternal, FuzzSampleWithoutRootIsBeSimulator) {
  const std::string sample = external("behaviortree_cpp/fuzzing/corpus/bt_corpus/sample1");
  BTCHECK_REQUIRE_SHARED();
  const TreeDocument doc = load_tree_file(sample);
  EXPECT_EQ(doc.dialect, Dialect::besimulator);
  EXPECT_EQ(doc.trees[0].root.type, "Sequence");
  EXPECT_EQ(doc.trees[0].root.name, "root_sequence");
  EXPECT_EQ(doc.trees[0].root.children[0].type, "CheckBattery");
}

TEST(TreeExternal, Nav2NavigatorTree) {
  const std::string path = external(
      "nav2/nav2_bt_navigator/behavior_trees/navigate_to_pose_w_replanning_and_recovery.xml");
  BTCHECK_REQUIRE_SHARED();
  const TreeDocument doc = load_tree_file(path);
  EXPECT_EQ(doc.dialect, Dialect::btcpp_v4);
  EXPECT_EQ(doc.main_tree, "NavigateToPoseWReplanningAndRecovery");
  const Node& root = doc.find_tree(doc.main_tree)->root;
  EXPECT_EQ(root.type, "RecoveryNode");
  EXPECT_EQ(root.name, "NavigateRecovery");
  EXPECT_EQ(root.find_port("number_of_retries")->value, "6");
  EXPECT_EQ(root.where.line, 9);
  EXPECT_EQ(root.where.column, 5);
  const Node& pipeline = root.children[0];
  EXPECT_EQ(pipeline.type, "PipelineSequence");
  const Node& rate = pipeline.children[5];
  EXPECT_EQ(rate.type, "RateController");
  EXPECT_EQ(rate.where.line, 16);
  EXPECT_EQ(rate.where.column, 9);
  const Node& compute = rate.children[0].children[0].children[1];
  EXPECT_EQ(compute.type, "ComputePathToPose");
  EXPECT_EQ(compute.where.line, 27);
  EXPECT_EQ(compute.where.column, 15);
  EXPECT_EQ(compute.find_port("path")->value, "{path}");
  EXPECT_EQ(compute.find_port("path")->where.line, 27);
  EXPECT_EQ(compute.find_port("path")->where.column, 48);
}

TEST(TreeExternal, Nav2DockingExampleIsFormat3) {
  const std::string path =
      external("nav2/nav2_docking/opennav_docking_bt/behavior_trees/application_example.xml");
  BTCHECK_REQUIRE_SHARED();
  const TreeDocument doc = load_tree_file(path);
  EXPECT_EQ(doc.dialect, Dialect::btcpp_v3);
  EXPECT_EQ(doc.main_tree, "MainTree");
  // The legacy lowercase <inverter> (line 22; the one in the comment above does not count).
  const Node& inverter = doc.trees[0].root.children[0].children[0].children[0].children[0];
  EXPECT_EQ(inverter.type, "inverter");
  EXPECT_EQ(inverter.where.line, 22);
  EXPECT_EQ(inverter.children[0].type, "IsBatteryCharging");
}

TEST(TreeExternal, Nav2NodeModels) {
  const std::string path = external("nav2/nav2_behavior_tree/nav2_tree_nodes.xml");
  BTCHECK_REQUIRE_SHARED();
  const TreeDocument doc = load_tree_file(path);
  EXPECT_TRUE(doc.trees.empty());
  EXPECT_EQ(doc.models.size(), 81u);
  const NodeModel& backup = doc.models[0];
  EXPECT_EQ(backup.category, "Action");
  EXPECT_EQ(backup.id, "BackUp");
  ASSERT_GE(backup.ports.size(), 8u);
  EXPECT_EQ(backup.ports[0].name, "backup_dist");
  EXPECT_EQ(backup.ports[0].type, "double");
  EXPECT_TRUE(backup.ports[0].has_default);
  EXPECT_EQ(backup.ports[0].default_value, "0.15");
  EXPECT_EQ(backup.ports[0].description, "Total distance to backup (m).");
  EXPECT_EQ(backup.ports[6].direction, "output");
  const auto persistent =
      std::find_if(doc.models.begin(), doc.models.end(),
                   [](const NodeModel& m) { return m.id == "PersistentSequence"; });
  ASSERT_NE(persistent, doc.models.end());
  EXPECT_EQ(persistent->category, "Control");
  EXPECT_EQ(persistent->ports[0].direction, "inout");  // <bidirectional_port>
}

TEST(TreeExternal, BtcppSubtreeExampleWithIncludes) {
  const std::string path = external("behaviortree_cpp/examples/test_files/subtree_test.xml");
  BTCHECK_REQUIRE_SHARED();
  const TreeDocument doc = load_tree_file(path);
  EXPECT_EQ(doc.files.size(), 3u);
  ASSERT_EQ(doc.trees.size(), 3u);
  EXPECT_EQ(doc.trees[0].id, "CheckStatus");  // from Check.xml, a format-3 file
  EXPECT_EQ(doc.trees[1].id, "SayStuff");     // from subtrees/Talk.xml
  EXPECT_EQ(doc.main_tree, "BehaviorTree");
  EXPECT_EQ(doc.find_tree("BehaviorTree")->root.children[0].type, "CheckStatus");
}

TEST(TreeExternal, BtcppIncludeTests) {
  const std::string dir = external("behaviortree_cpp/tests/trees/");
  BTCHECK_REQUIRE_SHARED();
  const TreeDocument parent = load_tree_file(dir + "parent_include_child_include_parent.xml");
  EXPECT_EQ(parent.files.size(), 3u);
  EXPECT_EQ(parent.main_tree, "ParentIncludeChildIncludeParent");
  EXPECT_NE(parent.find_tree("ParentNoInclude"), nullptr);
  const TreeDocument child = load_tree_file(dir + "parent_include_child_include_child.xml");
  EXPECT_NE(child.find_tree("ChildChildNoInclude"), nullptr);  // child/child/..., relative
  const TreeDocument sibling = load_tree_file(dir + "parent_include_child_include_sibling.xml");
  EXPECT_NE(sibling.find_tree("ChildNoInclude"), nullptr);
}

}  // namespace
}  // namespace btcheck::tree
