// The node manifest (include/btcheck/sim/node_kind.hpp) against what reads it elsewhere: the
// table in docs/bt-semantics.md, `btcheck api --nodes`, the tree reader's and writer's
// format-3 names, and the invariants every declaration must keep.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "btcheck/sim/node_kind.hpp"
#include "btcheck/tree/tree.hpp"
#include "cli_test_support.hpp"

namespace btcheck::sim {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines between the begin and end markers of docs/bt-semantics.md section 7.
std::string docs_table() {
  const std::string docs = read_text(std::string(BTCHECK_SOURCE_DIR) + "/docs/bt-semantics.md");
  const std::string begin = "<!-- node-kinds: begin";
  const std::size_t start = docs.find(begin);
  if (start == std::string::npos) return "(no begin marker)";
  const std::size_t first_line = docs.find('\n', start) + 1;
  const std::size_t end = docs.find("<!-- node-kinds: end -->", first_line);
  if (end == std::string::npos) return "(no end marker)";
  return docs.substr(first_line, end - first_line);
}

TEST(NodeManifest, DocsTableIsTheManifest) {
  EXPECT_EQ(docs_table(), node_kinds_markdown(builtin_node_kinds()))
      << "regenerate the table in docs/bt-semantics.md section 7 with `btcheck api --nodes`";
}

TEST(NodeManifest, ApiNodesPrintsTheTable) {
  const auto run = testing::run_cli({"api", "--nodes"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, node_kinds_markdown(builtin_node_kinds()));
  EXPECT_EQ(testing::run_cli({"api", "--nodes", "domain.json"}).exit_code, 2);
}

TEST(NodeManifest, DeclarationsAreConsistent) {
  std::set<std::string> names;
  for (const auto& kind : builtin_node_kinds().kinds()) {
    SCOPED_TRACE(kind->name);
    EXPECT_TRUE(names.insert(kind->name).second) << "declared twice";
    EXPECT_FALSE(kind->description.empty());
    EXPECT_TRUE(kind->formats.v3 || kind->formats.v4);
    std::set<std::string> ports;
    for (const PortSpec& port : kind->ports) {
      EXPECT_TRUE(ports.insert(port.name).second) << "port " << port.name << " declared twice";
      EXPECT_FALSE(port.required && !port.default_value.empty())
          << "port " << port.name << ": a required port's default is never used";
    }
    const bool childless = is_leaf(kind->category) || kind->category == NodeCategory::subtree;
    const bool decorator = kind->category == NodeCategory::decorator;
    if (childless || decorator) {
      EXPECT_EQ(kind->min_children, decorator ? 1 : 0);
      EXPECT_EQ(kind->max_children, decorator ? 1 : 0);
    } else {
      EXPECT_GE(kind->min_children, 1);
    }
    // A simulated kind has its whole behaviour (halt may be absent: nothing to reset).
    EXPECT_EQ(kind->resume != nullptr, kind->simulated());
    EXPECT_TRUE(kind->simulated() || kind->configure == nullptr);
  }
}

// The tree reader and writer (below sim, so they cannot read the manifest) keep their own
// table of format-3 names; it must say what the manifest says.
TEST(NodeManifest, TreeReaderAndWriterUseTheManifestsV3Names) {
  for (const auto& kind : builtin_node_kinds().kinds()) {
    if (kind->name.starts_with('@') || !kind->formats.v3 || kind->category == NodeCategory::subtree)
      continue;
    SCOPED_TRACE(kind->name);
    std::string written = kind->name;
    std::vector<std::string> read_as{kind->name};
    for (const V3Name& v3 : kind->formats.v3_names) {
      read_as.push_back(v3.name);
      if (v3.written) written = v3.name;
    }
    for (const std::string& name : read_as) {
      tree::TreeDocument doc =
          tree::parse_tree_string("<root main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><" +
                                      name + "/></BehaviorTree></root>",
                                  "v3.xml");
      ASSERT_EQ(doc.dialect, tree::Dialect::btcpp_v3);
      EXPECT_EQ(doc.trees.at(0).root.type, kind->name) << "reading <" << name << ">";
      doc.trees.at(0).root.tag.clear();  // else the writer keeps the element as it was written
      const std::string xml = tree::write_tree_xml(doc, tree::Dialect::btcpp_v3);
      EXPECT_NE(xml.find("<" + written), std::string::npos) << xml;
    }
  }
  // SubTree's format-3 name is its element: <SubTreePlus ID="..."/>.
  const tree::TreeDocument doc = tree::parse_tree_string(
      "<root main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\"><SubTreePlus ID=\"U\"/>"
      "</BehaviorTree><BehaviorTree ID=\"U\"><AlwaysSuccess/></BehaviorTree></root>",
      "v3.xml");
  EXPECT_EQ(doc.trees.at(0).root.type, "SubTree");
  const NodeKind* subtree = builtin_node_kinds().find("SubTree");
  ASSERT_EQ(subtree->formats.v3_names.size(), 1u);
  EXPECT_NE(tree::write_tree_xml(doc, tree::Dialect::btcpp_v3)
                .find("<" + subtree->formats.v3_names[0].name + " ID=\"U\""),
            std::string::npos);
}

}  // namespace
}  // namespace btcheck::sim
