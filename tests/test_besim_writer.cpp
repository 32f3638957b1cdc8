// Writing BeSimulator's dialect: the exact output for a tree with SubTrees (inlined), the round
// trip read -> write -> read on the BeSimulator fixtures and on format-4 trees, and every error.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/tree/tree.hpp"
#include "input_error_text.hpp"

namespace btcheck::tree {
namespace {

std::string besim(const std::string& xml) {
  return write_tree_xml(parse_tree_string(xml, "t.xml"), Dialect::besimulator);
}

std::string error_of(const std::string& xml) {
  return testing::input_error_text([&] { besim(xml); });
}

// The model as text, without locations: what a round trip must keep.
void describe(const Node& node, int indent, std::string& out) {
  out += std::string(static_cast<std::size_t>(indent) * 2, ' ') + node.type + " [" +
         std::to_string(static_cast<int>(node.category)) + "] name=" + node.name;
  for (const auto& port : node.ports)
    out += " " + port.name + "=" + port.value;
  out += "\n";
  for (const auto& child : node.children)
    describe(child, indent + 1, out);
}

std::string describe(const TreeDocument& doc) {
  std::string out = "main=" + doc.main_tree + "\n";
  for (const auto& t : doc.trees) {
    out += "tree " + t.id + "\n";
    describe(t.root, 1, out);
  }
  return out;
}

TEST(TreeWriterBesim, InlinesSubTreesIntoOneTree) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="tidy">
  <BehaviorTree ID="fetch">
    <Fallback name="get">
      <Condition ID="cup_in_hand"/>
      <Action ID="Pick" name="pick_cup" obj="cup"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="tidy">
    <Sequence>
      <SubTree ID="fetch"/>
      <Condition ID="door_open" name="door_open"/>
      <SubTree ID="fetch" _autoremap="true"/>
      <Place obj="cup &amp; saucer"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="unused"><AlwaysSuccess/></BehaviorTree>
</root>)";
  EXPECT_EQ(besim(xml), R"(<?xml version="1.0" encoding="UTF-8"?>
<BehaviorTree ID="tidy">
  <Sequence>
    <Fallback instance_name="get">
      <Condition class="cup_in_hand"/>
      <Action class="Pick" instance_name="pick_cup" obj="cup"/>
    </Fallback>
    <Condition instance_name="door_open"/>
    <Fallback instance_name="get">
      <Condition class="cup_in_hand"/>
      <Action class="Pick" instance_name="pick_cup" obj="cup"/>
    </Fallback>
    <Place obj="cup &amp; saucer"/>
  </Sequence>
</BehaviorTree>
)");
}

TEST(TreeWriterBesim, ATreeNamedBehaviorTreeHasNoWrapper) {
  EXPECT_EQ(besim("<Sequence><Condition instance_name=\"a\"/><Action class=\"B\"/></Sequence>"),
            R"(<?xml version="1.0" encoding="UTF-8"?>
<Sequence>
  <Condition instance_name="a"/>
  <Action class="B"/>
</Sequence>
)");
}

TEST(TreeWriterBesim, RoundTripsTheBeSimulatorFixtures) {
  for (const char* name :
       {"fixtures/trees/besim_plain.xml", "fixtures/trees/besim_wrapper.xml",
        "fixtures/sim/tidy/besim_good.xml", "fixtures/sim/tidy/besim_blind.xml"}) {
    const TreeDocument original = load_tree_file(std::string(BTCHECK_SOURCE_DIR) + "/" + name);
    const std::string written = write_tree_xml(original, Dialect::besimulator);
    const TreeDocument back = parse_tree_string(written, "back.xml");
    EXPECT_EQ(back.dialect, Dialect::besimulator) << name;
    EXPECT_EQ(describe(back), describe(original)) << name << "\n" << written;
    EXPECT_EQ(write_tree_xml(back, Dialect::besimulator), written) << name;
  }
}

TEST(TreeWriterBesim, RoundTripsFormat4TreesExceptTheControlTag) {
  const std::string xml = R"(<root BTCPP_format="4">
  <BehaviorTree ID="main">
    <Fallback>
      <Condition ID="InHand" name="check hand" obj="cup"/>
      <Condition ID="Seen"/>
      <RetryUntilSuccessful num_attempts="3">
        <Action ID="Pick" obj="cup" note="a&#10;b"/>
      </RetryUntilSuccessful>
      <Wait sec="2"/>
    </Fallback>
  </BehaviorTree>
</root>)";
  const TreeDocument original = parse_tree_string(xml, "t.xml");
  const TreeDocument back = parse_tree_string(besim(xml), "back.xml");
  EXPECT_EQ(describe(back), describe(original));
  EXPECT_EQ(describe(back), R"(main=main
tree main
  Fallback [0] name=
    InHand [2] name=check hand obj=cup
    Seen [2] name=
    RetryUntilSuccessful [0] name= num_attempts=3
      Pick [1] name= obj=cup note=a
b
    Wait [0] name= sec=2
)");
}

TEST(TreeWriterBesimErrors, WhatOneInlinedTreeCannotSay) {
  EXPECT_EQ(error_of(R"(<root BTCPP_format="4" main_tree_to_execute="m">
<BehaviorTree ID="m"><SubTree ID="s" target="{goal}"/></BehaviorTree>
<BehaviorTree ID="s"><Pick obj="{target}"/></BehaviorTree></root>)"),
            "t.xml:2:38: SubTree `s` remaps `target`; BeSimulator has no SubTrees and an "
            "inlined tree cannot remap ports");
  EXPECT_EQ(error_of(R"(<root BTCPP_format="4" main_tree_to_execute="m">
<BehaviorTree ID="m"><SubTree ID="s"/></BehaviorTree>
<BehaviorTree ID="s"><Pick obj="{target}"/></BehaviorTree></root>)"),
            "t.xml:3:28: port `obj` of `Pick` uses the blackboard (`{target}`) inside a SubTree "
            "with its own blackboard; inlined into one BeSimulator tree it would share the "
            "caller's");
  EXPECT_EQ(error_of(R"(<root BTCPP_format="4" main_tree_to_execute="m">
<BehaviorTree ID="m"><SubTree ID="s"/></BehaviorTree>
<BehaviorTree ID="s"><Sequence><A/><SubTree ID="m"/></Sequence></BehaviorTree></root>)"),
            "t.xml:3:36: SubTree recursion: m -> s -> m");
  EXPECT_EQ(error_of(R"(<root BTCPP_format="4" main_tree_to_execute="m">
<BehaviorTree ID="m"><SubTree ID="z"/></BehaviorTree></root>)"),
            "t.xml:2:22: SubTree `z` refers to no tree");
  EXPECT_EQ(error_of(R"(<root BTCPP_format="4">
<BehaviorTree ID="a"><A/></BehaviorTree><BehaviorTree ID="b"><A/></BehaviorTree></root>)"),
            "t.xml:1:1: a BeSimulator file holds one tree; set main_tree_to_execute to the one "
            "to write (a, b)");
}

TEST(TreeWriterBesimErrors, NamesTheReaderWouldTakeForSomethingElse) {
  EXPECT_EQ(error_of("<root BTCPP_format=\"4\"><BehaviorTree ID=\"m\">\n"
                     "<Action ID=\"Pick\" class=\"x\"/></BehaviorTree></root>"),
            "t.xml:2:19: port `class` of `Pick` cannot be written in BeSimulator's dialect: the "
            "reader takes `class` as the node's name or class");
  EXPECT_EQ(error_of("<root BTCPP_format=\"4\"><BehaviorTree ID=\"m\">\n"
                     "<Sequence><Pick instance_name=\"x\"/></Sequence></BehaviorTree></root>"),
            "t.xml:2:17: port `instance_name` of `Pick` cannot be written in BeSimulator's "
            "dialect: the reader takes `instance_name` as the node's name or class");
}

TEST(TreeWriterBesimErrors, InliningIsBounded) {
  // 95 nested Sequences and a SubTree read fine (98 levels with <root> and <BehaviorTree>);
  // inlining the SubTree's three levels goes past 98.
  std::string open, close;
  for (int i = 0; i < 95; ++i) {
    open += "<Sequence>";
    close += "</Sequence>";
  }
  const std::string deep =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"m\">"
      "<BehaviorTree ID=\"m\">" +
      open + "<SubTree ID=\"s\"/>" + close +
      "</BehaviorTree>\n<BehaviorTree ID=\"s\"><Sequence><Sequence>"
      "<A/></Sequence></Sequence></BehaviorTree></root>";
  EXPECT_EQ(error_of(deep),
            "t.xml:2:42: with its SubTrees inlined the tree nests deeper than 98 elements, "
            "more than the tree reader reads back");
  // A diamond chain doubles at every level: 21 levels are 2^21 leaves.
  std::string diamond = "<root BTCPP_format=\"4\" main_tree_to_execute=\"t0\">";
  for (int i = 0; i < 21; ++i) {
    const std::string next = "t" + std::to_string(i + 1);
    diamond += "<BehaviorTree ID=\"t" + std::to_string(i) + "\"><Sequence><SubTree ID=\"" + next +
               "\"/><SubTree ID=\"" + next + "\"/></Sequence></BehaviorTree>";
  }
  diamond += "<BehaviorTree ID=\"t21\"><A/></BehaviorTree></root>";
  const std::string message = error_of(diamond);
  EXPECT_NE(message.find(": inlining the SubTrees gives more than 1048576 nodes; a BeSimulator "
                         "file cannot share a subtree"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace btcheck::tree
