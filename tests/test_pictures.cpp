// Pictures (docs/pictures.md): the DOT of a simulated tree (coverage colours, the
// counterexample's path, the failing node's reason), lint findings on the tree, the score
// report's HTML, and hostile names escaped in DOT, SVG and HTML.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "btcheck/check/check.hpp"
#include "btcheck/codebt/lint.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/tree_picture.hpp"
#include "btcheck/score/score.hpp"
#include "btcheck/tree/tree.hpp"
#include "btcheck/verify/verify.hpp"
#include "cli_test_support.hpp"

namespace check = btcheck::check;
namespace domain = btcheck::domain;
namespace report = btcheck::report;
namespace score = btcheck::score;
namespace tree = btcheck::tree;
namespace verify = btcheck::verify;
using btcheck::testing::CliRun;
using btcheck::testing::run_cli;

namespace {

const std::string kDoor = "fixtures/sim/door/";

check::CheckResult simulate_door(const check::Candidate& candidate) {
  static const domain::DomainAndTask task =
      domain::load_domain_and_task(kDoor + "domain.json", kDoor + "task.json");
  return check::run_check(task, {}, candidate);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool well_formed_xml(const std::string& text) {
  tinyxml2::XMLDocument document;
  return document.Parse(text.c_str(), text.size()) == tinyxml2::XML_SUCCESS;
}

}  // namespace

// The door's jam: open_door() may jam, and nothing handles it. Every node returned SUCCESS in
// one initial state and FAILURE in the other, but pass_door only SUCCESS (it is never reached
// when the door jams); the counterexample ticks the Sequence, the Fallback, the check and
// open_door, which fails with the environment's outcome.
TEST(Pictures, SimulationDotColoursPathAndReason) {
  const check::CheckResult r =
      simulate_door(check::Candidate::tree_file(kDoor + "jam_unhandled.xml"));
  ASSERT_TRUE(r.simulated());
  const std::string dot = report::simulation_dot(r.simulation->compiled, r.simulation->result,
                                                 {.title = "jam_unhandled.xml"});
  const std::string expected =
      "digraph btcheck {\n"
      "  graph [rankdir=TB, ordering=out, nodesep=0.25, ranksep=0.45, fontname=\"Helvetica\", "
      "fontsize=12, labelloc=t, labeljust=l, label=\"jam_unhandled.xml\\nverdict bad_logic · 2 "
      "initial states\\nblue: the bad_logic counterexample's path; red border: where it "
      "failed\\nfill: returned SUCCESS (green), FAILURE (red), RUNNING (amber), SKIPPED (blue); "
      "grey dashed: never ticked\"];\n"
      "  node [shape=box, style=filled, fillcolor=\"#ffffff\", fontname=\"Helvetica\", "
      "fontsize=10, margin=\"0.12,0.04\"];\n"
      "  edge [arrowsize=0.6, color=\"#777777\"];\n"
      "  n0 [label=\"Sequence\", fillcolor=\"#9be39b:#f59a9a\", color=\"#1f4fd1\", "
      "penwidth=2.5, style=\"striped\", tooltip=\"fixtures/sim/door/jam_unhandled.xml:3:5\\n"
      "returned SUCCESS, FAILURE\"];\n"
      "  n1 [label=\"Fallback\", fillcolor=\"#9be39b:#f59a9a\", color=\"#1f4fd1\", "
      "penwidth=2.5, style=\"striped\", tooltip=\"fixtures/sim/door/jam_unhandled.xml:4:7\\n"
      "returned SUCCESS, FAILURE\"];\n"
      "  n2 [label=\"door_is_open()\", shape=ellipse, fillcolor=\"#9be39b:#f59a9a\", "
      "color=\"#1f4fd1\", penwidth=2.5, style=\"wedged\", "
      "tooltip=\"fixtures/sim/door/jam_unhandled.xml:5:9\\nreturned SUCCESS, FAILURE\"];\n"
      "  n3 [label=\"open_door()\\n✗ `open_door()` at\\nfixtures/sim/door/jam_unhandled.xml:6:9"
      "\\nfailed: the environment chose\\noutcome `jammed`\", fillcolor=\"#9be39b:#f59a9a\", "
      "color=\"#c00000\", penwidth=3, style=\"striped\", "
      "tooltip=\"fixtures/sim/door/jam_unhandled.xml:6:9\\nreturned SUCCESS, FAILURE\\n"
      "`open_door()` at fixtures/sim/door/jam_unhandled.xml:6:9 failed: the environment chose "
      "outcome `jammed`\"];\n"
      "  n4 [label=\"pass_door(hall, kitchen)\", fillcolor=\"#9be39b\", style=\"filled\", "
      "tooltip=\"fixtures/sim/door/jam_unhandled.xml:8:7\\nreturned SUCCESS\"];\n"
      "  n0 -> n1 [color=\"#1f4fd1\", penwidth=2.5];\n"
      "  n0 -> n4;\n"
      "  n1 -> n2 [color=\"#1f4fd1\", penwidth=2.5];\n"
      "  n1 -> n3 [color=\"#1f4fd1\", penwidth=2.5];\n"
      "}\n";
  EXPECT_EQ(dot, expected);
  const std::string svg = report::dot_to_svg(dot);
  EXPECT_TRUE(well_formed_xml(svg));
  EXPECT_EQ(svg, report::dot_to_svg(dot));  // deterministic bytes
  EXPECT_NE(svg.find("fill=\"#9be39b\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#c00000\""), std::string::npos);
  EXPECT_NE(svg.find("outcome `jammed`"), std::string::npos);
}

// A node never ticked is grey and dashed; a SubTree instance is a cluster named by its tree.
TEST(Pictures, NeverTickedNodesAndSubTreeClusters) {
  const std::string xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
      "  <BehaviorTree ID=\"Main\">\n"
      "    <Fallback>\n"
      "      <SubTree ID=\"Pass\"/>\n"
      "      <open_door/>\n"
      "    </Fallback>\n"
      "  </BehaviorTree>\n"
      "  <BehaviorTree ID=\"Pass\">\n"
      "    <AlwaysSuccess/>\n"
      "  </BehaviorTree>\n"
      "</root>\n";
  const check::CheckResult r = simulate_door(check::Candidate::tree_text(xml, "sub.xml"));
  ASSERT_TRUE(r.simulated());
  const std::string dot = report::simulation_dot(r.simulation->compiled, r.simulation->result);
  EXPECT_NE(dot.find("  n1 [label=\"SubTree Pass\", fillcolor=\"#9be39b\""), std::string::npos)
      << dot;
  EXPECT_NE(dot.find("  subgraph cluster_1 {\n    label=\"Pass\"; style=\"rounded,dashed\";"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("    n2 [label=\"AlwaysSuccess\", fillcolor=\"#9be39b\""), std::string::npos)
      << dot;
  EXPECT_NE(dot.find("  n3 [label=\"open_door()\", fillcolor=\"#eeeeee\", fontcolor=\"#666666\", "
                     "color=\"#999999\", style=\"filled,dashed\", tooltip=\"sub.xml:5:7\\nnever "
                     "ticked\"];"),
            std::string::npos)
      << dot;
  EXPECT_TRUE(well_formed_xml(report::dot_to_svg(dot)));
}

// Code-BT code: labels are the calls as the code spelt them.
TEST(Pictures, CodeInputLabelsUseTheCodesSpelling) {
  const domain::DomainAndTask task = domain::load_domain_and_task(
      "fixtures/codebt/serve/domain.json", "fixtures/codebt/serve/task.json");
  const check::CheckResult r = check::run_check(
      task, {},
      check::Candidate::code(
          {btcheck::codebt::read_code_file("fixtures/codebt/sessions/wrong_place.py")},
          btcheck::AnswerKind::python_code));
  ASSERT_TRUE(r.simulated());
  const std::string dot = report::simulation_dot(r.simulation->compiled, r.simulation->result);
  EXPECT_NE(dot.find("  n1 [label=\"go_to(locate(\\\"the guest\\\"))\", fillcolor=\"#9be39b\""),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("  n2 [label=\"grasp(\\\"cup\\\")\\n✗ `grasp(\\\"cup\\\")` at"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("  n3 [label=\"hand_over(\\\"cup\\\")\", fillcolor=\"#eeeeee\""),
            std::string::npos)
      << dot;
}

// BT002 (a format-3 name in a format-4 file) is on the SequenceStar: that node is red with the
// rule id in its label, its child is unmarked.
TEST(Pictures, FindingsDotMarksTheNodeOfTheFinding) {
  const std::string file = "fixtures/verify/BT002_bad.xml";
  const verify::TreeLint lint = verify::lint_tree_file(file);
  tree::ReadOptions read;
  read.lenient = true;
  const tree::TreeDocument document = tree::load_tree_file(file, read);
  const std::string dot = report::findings_dot(document, lint.findings);
  EXPECT_NE(dot.find("    t0_0 [label=\"SequenceStar\\nBT002\", fillcolor=\"#f59a9a\", "
                     "color=\"#c00000\", penwidth=2, tooltip=\"fixtures/verify/BT002_bad.xml:3:5: "
                     "error[BT002]: `SequenceStar` is not a node type"),
            std::string::npos)
      << dot;
  EXPECT_NE(
      dot.find(
          "    t0_1 [label=\"AlwaysSuccess\", tooltip=\"fixtures/verify/BT002_bad.xml:4:7\"];"),
      std::string::npos)
      << dot;
  EXPECT_NE(dot.find("label=\"1 finding; fill: error (red), warning (amber), note (blue)\""),
            std::string::npos)
      << dot;
}

// A finding outside every node (on <root>, a model) is listed in the graph's label.
TEST(Pictures, FindingsOutsideNodesAreListed) {
  const tree::TreeDocument document = tree::parse_tree_string(
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <AlwaysSuccess/>\n"
      "  </BehaviorTree>\n</root>\n",
      "r.xml");
  btcheck::Diagnostic at_root;
  at_root.rule_id = "BT999";
  at_root.severity = btcheck::Severity::warning;
  at_root.message = "on the root";
  at_root.begin = {"r.xml", 1, 1};
  btcheck::Diagnostic on_leaf = at_root;
  on_leaf.rule_id = "BT998";
  on_leaf.severity = btcheck::Severity::note;
  on_leaf.begin = {"r.xml", 3, 20};  // inside <AlwaysSuccess/>'s tag
  const std::string dot = report::findings_dot(document, {at_root, on_leaf});
  EXPECT_NE(dot.find("2 findings; fill: error (red), warning (amber), note (blue)\\nr.xml:1:1: "
                     "warning[BT999]: on the root\""),
            std::string::npos)
      << dot;
  EXPECT_NE(
      dot.find("t0_0 [label=\"AlwaysSuccess\\nBT998\", fillcolor=\"#cfe3ff\", color=\"#2060c0\""),
      std::string::npos)
      << dot;
}

// Names with quotes, `<`, `&`, backslashes, newlines and invalid UTF-8 are drawn as written:
// DOT stays one valid string, SVG and HTML stay well-formed with the characters escaped.
TEST(Pictures, HostileNamesAreEscapedInDotSvgAndHtml) {
  EXPECT_EQ(report::dot_quote("a\"b<c&d\\e\nf\r\tg\x01h\xff"),
            "a\\\"b<c&amp;d\\\\e\\nf g\xEF\xBF\xBDh\xEF\xBF\xBD");
  EXPECT_EQ(report::xml_escape("<a href=\"x\">&'\x02\xc3\x28"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;\xEF\xBF\xBD\xEF\xBF\xBD(");
  const std::string xml =
      "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n"
      "    <Sequence name=\"say &quot;hi&quot; &lt;b&gt; &amp;amp; &amp;foo; \\N&#10;two\">\n"
      "      <AlwaysSuccess name=\"]]&gt; --&gt; &lt;/svg&gt;&lt;script&gt;\"/>\n"
      "    </Sequence>\n  </BehaviorTree>\n</root>\n";
  const check::CheckResult r = simulate_door(check::Candidate::tree_text(xml, "hostile.xml"));
  ASSERT_TRUE(r.simulated());
  const std::string dot =
      report::simulation_dot(r.simulation->compiled, r.simulation->result, {.title = "t\"<&"});
  EXPECT_NE(dot.find("label=\"say \\\"hi\\\" <b> &amp;amp; &amp;foo; \\\\N\\ntwo\\nSequence\""),
            std::string::npos)
      << dot;
  const std::string svg = report::dot_to_svg(dot);
  ASSERT_TRUE(well_formed_xml(svg)) << svg;
  EXPECT_NE(svg.find("say &quot;hi&quot; &lt;b&gt; &amp;amp; &amp;foo; \\N"), std::string::npos)
      << svg;
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("<b>"), std::string::npos);

  const tree::TreeDocument document = tree::parse_tree_string(xml, "hostile.xml");
  btcheck::Diagnostic finding;
  finding.rule_id = "BT0<1>";
  finding.message = "a \"message\" with <tags> & \\n";
  finding.begin = {"hostile.xml", 4, 7};
  const std::string lint_svg = report::dot_to_svg(report::findings_dot(document, {finding}));
  ASSERT_TRUE(well_formed_xml(lint_svg)) << lint_svg;
  EXPECT_NE(lint_svg.find("BT0&lt;1&gt;"), std::string::npos) << lint_svg;

  nlohmann::ordered_json record = {{"id", "<script>alert(1)</script>"},
                                   {"verdict", "bad_logic"},
                                   {"reasons", {"a & b < c \"d\""}},
                                   {"expected", {{"verdict", "good"}}},
                                   {"match", false},
                                   {"meta", {{"kind", "<i>x</i>"}}}};
  const score::Summary summary = score::summarize({record}, {"meta.kind"});
  const std::string html = score::render_summary_html(summary, {record}, {svg},
                                                      {.dataset = "d<&>.jsonl", .version = "1"});
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<i>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("a &amp; b &lt; c &quot;d&quot;"), std::string::npos);
  EXPECT_NE(html.find("<title>btcheck score: d&lt;&amp;&gt;.jsonl</title>"), std::string::npos);
  EXPECT_NE(html.find("&lt;i&gt;x&lt;/i&gt;"), std::string::npos);
  // The inline picture's ids are made unique on the page.
  EXPECT_NE(html.find("id=\"r1-graph0\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"graph0\""), std::string::npos);
}

// Graphviz refuses no text btcheck writes, and a tree over the limit is refused, not drawn.
TEST(Pictures, TooLargeToDrawIsAnInputError) {
  std::string dot = "digraph g {\n";
  for (std::size_t i = 0; i <= report::kMaxPictureNodes; ++i)
    dot += "  n" + std::to_string(i) + ";\n";
  dot += "}\n";
  EXPECT_THROW(report::dot_to_svg(dot), btcheck::InputError);
  EXPECT_THROW(report::dot_to_svg("digraph { a -> "), btcheck::InputError);
}

// `btcheck score --html`: the summary's numbers, the charts, one linked row and picture per
// simulated row, and nothing fetched from anywhere.
TEST(Pictures, ScoreHtmlHasTheSummaryNumbers) {
  const std::string out = testing::TempDir() + "btcheck_score_report.html";
  std::filesystem::remove(out);
  const CliRun run = run_cli({"score", "fixtures/score/clean.json", "--no-time", "-q", "--summary",
                              "none", "--html", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = read_text(out);
  const CliRun text = run_cli({"score", "fixtures/score/clean.json", "--no-time", "-q"});
  const std::string headline = text.out.substr(0, text.out.find('\n'));
  EXPECT_NE(html.find("<p id=\"headline\">" + headline + "</p>"), std::string::npos) << headline;
  EXPECT_NE(html.find("<tr class=\"total\"><td>all</td>"), std::string::npos);
  EXPECT_NE(html.find("aria-label=\"pass rate per group\""), std::string::npos);
  EXPECT_NE(html.find("<section id=\"row-1\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#row-1\">"), std::string::npos);
  for (const char* external : {"<script", "http://", "https://", "<link", "@import", "url("}) {
    std::string outside = html;
    // The SVG namespaces are names, not resources.
    for (const char* ns : {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xlink"})
      for (std::size_t p; (p = outside.find(ns)) != std::string::npos;)
        outside.erase(p, std::string(ns).size());
    EXPECT_EQ(outside.find(external), std::string::npos) << external;
  }
}

// `btcheck lint --svg` and `simulate --svg` write pictures; a picture to stdout is refused.
TEST(Pictures, CliWritesSvgFiles) {
  const std::string svg = testing::TempDir() + "btcheck_lint.svg";
  std::filesystem::remove(svg);
  const CliRun lint = run_cli({"lint", "fixtures/verify/BT002_bad.xml", "--svg", svg});
  EXPECT_EQ(lint.exit_code, 1) << lint.err;
  const std::string drawn = read_text(svg);
  EXPECT_TRUE(well_formed_xml(drawn));
  EXPECT_NE(drawn.find(">BT002</text>"), std::string::npos) << drawn;

  const std::string sim_svg = testing::TempDir() + "btcheck_sim.svg";
  const std::string sim_dot = testing::TempDir() + "btcheck_sim.dot";
  const CliRun simulate =
      run_cli({"simulate", kDoor + "jam_unhandled.xml", "-d", kDoor + "domain.json", "-t",
               kDoor + "task.json", "--svg", sim_svg, "--dot", sim_dot});
  EXPECT_EQ(simulate.exit_code, 1) << simulate.err;
  EXPECT_TRUE(well_formed_xml(read_text(sim_svg)));
  EXPECT_EQ(read_text(sim_svg), report::dot_to_svg(read_text(sim_dot)));

  const CliRun to_stdout =
      run_cli({"simulate", kDoor + "jam_unhandled.xml", "-d", kDoor + "domain.json", "-t",
               kDoor + "task.json", "--svg", "-"});
  EXPECT_EQ(to_stdout.exit_code, 2);
  EXPECT_NE(to_stdout.err.find("--svg writes a file, not standard output"), std::string::npos)
      << to_stdout.err;
  const CliRun two = run_cli(
      {"lint", "fixtures/verify/BT002_bad.xml", "fixtures/verify/BT003_bad.xml", "--svg", svg});
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_NE(two.err.find("--svg draws one tree file (.xml); 2 file(s) given"), std::string::npos)
      << two.err;
}

// Graphviz orders subgraphs by their names' IDs; by default an ID is the address of the name's
// interned copy, so clusters, and the layout, moved with the heap. The same DOT must give the
// same bytes whatever was drawn before.
TEST(Pictures, SameDotSameSvgWhateverWasDrawnBefore) {
  const auto clusters = [](int count, const std::string& prefix) {
    std::string dot = "digraph g {\n  ordering=out;\n  root;\n";
    for (int i = 0; i < count; ++i)
      dot += "  subgraph cluster_" + prefix + std::to_string(i) + " {\n    label=\"" + prefix +
             std::to_string(i) + "\";\n    " + prefix + "a" + std::to_string(i) + ";\n    " +
             prefix + "b" + std::to_string(i) + ";\n  }\n  root -> " + prefix + "a" +
             std::to_string(i) + ";\n  " + prefix + "a" + std::to_string(i) + " -> " + prefix +
             "b" + std::to_string(i) + ";\n";
    return dot + "}\n";
  };
  const std::string dot = clusters(12, "x");
  const std::string first = report::dot_to_svg(dot);
  for (int round = 0; round < 6; ++round)
    report::dot_to_svg(clusters(5 + 7 * round, std::string(1 + round * 9, 'p')));
  EXPECT_EQ(report::dot_to_svg(dot), first);
  // The clusters come in the order the text names them.
  EXPECT_LT(first.find("<title>cluster_x0</title>"), first.find("<title>cluster_x1</title>"));
  EXPECT_LT(first.find("<title>cluster_x10</title>"), first.find("<title>cluster_x11</title>"));
}

// Past 250 SubTree instances (or, in lint, trees) a picture has no clusters: Graphviz would
// take minutes to lay them out. The SubTree nodes (the trees' roots) still name their trees.
TEST(Pictures, ManySubTreesAreDrawnWithoutClusters) {
  const auto subtrees = [](std::size_t count) {
    std::string xml =
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
        "  <BehaviorTree ID=\"Main\">\n    <Sequence>\n";
    for (std::size_t i = 0; i < count; ++i)
      xml += "      <SubTree ID=\"Pass\"/>\n";
    return xml +
           "    </Sequence>\n  </BehaviorTree>\n"
           "  <BehaviorTree ID=\"Pass\">\n    <AlwaysSuccess/>\n  </BehaviorTree>\n</root>\n";
  };
  for (const std::size_t count : {report::kMaxPictureClusters, report::kMaxPictureClusters + 1}) {
    const check::CheckResult r =
        simulate_door(check::Candidate::tree_text(subtrees(count), "many.xml"));
    ASSERT_TRUE(r.simulated());
    const std::string dot = report::simulation_dot(r.simulation->compiled, r.simulation->result);
    EXPECT_EQ(dot.find("subgraph cluster_") != std::string::npos,
              count <= report::kMaxPictureClusters)
        << count;
    EXPECT_NE(dot.find("  n1 [label=\"SubTree Pass\""), std::string::npos);
  }
  std::string many_trees = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (std::size_t i = 0; i <= report::kMaxPictureClusters; ++i)
    many_trees += "  <BehaviorTree ID=\"T" + std::to_string(i) +
                  "\">\n    <AlwaysSuccess/>\n  </BehaviorTree>\n";
  many_trees += "</root>\n";
  const std::string dot =
      report::findings_dot(tree::parse_tree_string(many_trees, "trees.xml"), {});
  EXPECT_EQ(dot.find("subgraph cluster_"), std::string::npos);
  EXPECT_NE(dot.find("t250_0 [label=\"BehaviorTree T250\\nAlwaysSuccess\""), std::string::npos);
}

// Whatever bytes a tree's IDs, types, names and findings hold, Graphviz reads the DOT and the
// SVG is well-formed XML.
RC_GTEST_PROP(PicturesProperty, AnyNamesDrawAsWellFormedSvg,
              (const std::string& name, const std::string& type, const std::string& rule)) {
  tree::TreeDocument document;
  tree::BehaviorTree t;
  t.id = name;
  t.root.type = type;
  t.root.name = name;
  t.root.where = {"x.xml", 3, 5};
  tree::Node child;
  child.type = name + type;
  child.subtree_id = type;
  child.where = {"x.xml", 4, 7};
  t.root.children.push_back(child);
  document.trees.push_back(t);
  document.main_tree = name;
  btcheck::Diagnostic finding;
  finding.rule_id = rule;
  finding.message = name + "\n" + type;
  finding.begin = {"x.xml", 4, 9};
  btcheck::Diagnostic elsewhere = finding;
  elsewhere.begin = {"x.xml", 1, 1};
  const std::string dot =
      report::findings_dot(document, {finding, elsewhere}, {.title = type + name});
  const std::string svg = report::dot_to_svg(dot);
  RC_ASSERT(well_formed_xml(svg));
}

// The charts say the summary's numbers: a bar per group with its pass rate, a heat-map cell per
// (expected, actual) pair with its count, and the tables the text summary has.
TEST(Pictures, HtmlChartsCarryTheNumbers) {
  const auto record = [](const char* id, const char* verdict, const char* expected,
                         const char* kind) {
    return nlohmann::ordered_json{{"id", id},
                                  {"verdict", verdict},
                                  {"reasons", nlohmann::ordered_json::array()},
                                  {"expected", {{"verdict", expected}}},
                                  {"match", std::string(verdict) == expected},
                                  {"meta", {{"kind", kind}}}};
  };
  const std::vector<nlohmann::ordered_json> records{
      record("r1", "good", "good", "a"), record("r2", "bad_logic", "good", "a"),
      record("r3", "unreachable", "unreachable", "b")};
  const score::Summary summary = score::summarize(records, {"meta.kind"});
  const std::string html =
      score::render_summary_html(summary, records, {}, {.dataset = "d.jsonl", .version = "1"});
  EXPECT_NE(html.find("<p id=\"headline\">3 rows · pass rate 33.3% (1 good)</p>"),
            std::string::npos);
  EXPECT_NE(html.find(">50.0% (1/2)</text>"), std::string::npos);  // group a
  EXPECT_NE(html.find(">0.0% (0/1)</text>"), std::string::npos);   // group b
  EXPECT_NE(html.find(">33.3% (1/3)</text>"), std::string::npos);  // all
  EXPECT_NE(html.find("<title>expected good, actual bad_logic: 1 of 2</title>"), std::string::npos);
  EXPECT_NE(html.find("<title>expected unreachable, actual unreachable: 1 of 1</title>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>a</td><td class=\"n\">2</td><td class=\"n\">1</td><td "
                      "class=\"n\">1</td>"),
            std::string::npos);
  EXPECT_NE(html.find("verdict accuracy 2/3 (66.7%)"), std::string::npos);
  EXPECT_NE(html.find("<li><code>r2</code>"), std::string::npos) << html;
  // Without pictures, no row links to one.
  EXPECT_EQ(html.find("href=\"#row-"), std::string::npos);
}
