// Tree -> Code-BT code: the exact code written for several trees (read from XML strings), with
// and without a domain, and every error case with its message and file:line:col.
#include <gtest/gtest.h>

#include <string>

#include "btcheck/codebt/code_writer.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/tree/tree.hpp"
#include "input_error_text.hpp"

namespace btcheck::codebt {
namespace {

const domain::Domain& house() {
  static const domain::Domain d = domain::load_domain(std::string(BTCHECK_SOURCE_DIR) +
                                                      "/fixtures/codebt/api/house.domain.json");
  return d;
}

std::string code_of(const std::string& xml, const domain::Domain* domain = &house(),
                    const CodeWriterOptions& options = {}) {
  return write_code(tree::parse_tree_string(xml, "t.xml"), domain, options);
}

std::string v4(const std::string& trees, const std::string& main = "") {
  return "<root BTCPP_format=\"4\"" +
         (main.empty() ? std::string() : " main_tree_to_execute=\"" + main + "\"") + ">\n" + trees +
         "</root>\n";
}

std::string error_of(const std::string& xml, const domain::Domain* domain = &house()) {
  return testing::input_error_text([&] { code_of(xml, domain); });
}

TEST(CodeWriter, FallbackSequenceAndSubTreeInTheCodeBtShape) {
  const std::string xml = v4(R"(  <BehaviorTree ID="fetch">
    <Fallback>
      <Condition ID="is_holding" obj="cup1"/>
      <Sequence>
        <Action ID="go_to" place="table"/>
        <Action ID="grasp" from="table" obj="cup1"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="serve">
    <Sequence>
      <SubTree ID="fetch"/>
      <go_to place="sink"/>
    </Sequence>
  </BehaviorTree>
)",
                             "serve");
  // Arguments follow the API's parameter order (obj, from), not the port order.
  EXPECT_EQ(code_of(xml), R"(def fetch():
    """Behavior tree fetch."""
    if not is_holding("cup1"):
        if go_to("table"):
            if grasp("cup1", "table"):
                return True
            else:
                return False
        else:
            return False
    else:
        return True


def serve():
    """Behavior tree serve."""
    if fetch():
        if go_to("sink"):
            return True
        else:
            return False
    else:
        return False
)");
}

TEST(CodeWriter, NestedCompositesOfOneKindAreFlattenedAndOneChildCompositesCollapse) {
  const std::string xml = v4(R"(  <BehaviorTree ID="main">
    <Sequence>
      <hand_empty/>
      <Sequence>
        <Fallback><go_to place="table"/></Fallback>
        <Sequence><is_holding obj="cup1"/></Sequence>
      </Sequence>
    </Sequence>
  </BehaviorTree>
)");
  EXPECT_EQ(code_of(xml), R"(def main():
    """Behavior tree main."""
    if hand_empty():
        if go_to("table"):
            if is_holding("cup1"):
                return True
            else:
                return False
        else:
            return False
    else:
        return False
)");
}

TEST(CodeWriter, ALeafRootIsOneIf) {
  EXPECT_EQ(
      code_of(
          v4("  <BehaviorTree ID=\"only\"><Action ID=\"go_to\" place=\"sink\"/></BehaviorTree>\n")),
      R"(def only():
    """Behavior tree only."""
    if go_to("sink"):
        return True
    else:
        return False
)");
}

TEST(CodeWriter, ACompositeBeforeTheLastChildBecomesAFunctionOfItsOwn) {
  const std::string xml = v4(R"(  <BehaviorTree ID="tidy">
    <Sequence>
      <Fallback>
        <is_holding obj="cup1"/>
        <grasp obj="cup1" from="table"/>
      </Fallback>
      <Fallback>
        <hand_empty/>
        <Sequence>
          <go_to place="sink"/>
          <hand_empty/>
        </Sequence>
      </Fallback>
      <go_to place="table"/>
    </Sequence>
  </BehaviorTree>
)");
  EXPECT_EQ(code_of(xml), R"(def tidy_1():
    """Part of tidy: a Fallback used as a step."""
    if not is_holding("cup1"):
        if grasp("cup1", "table"):
            return True
        else:
            return False
    else:
        return True


def tidy_2():
    """Part of tidy: a Fallback used as a step."""
    if not hand_empty():
        if go_to("sink"):
            if hand_empty():
                return True
            else:
                return False
        else:
            return False
    else:
        return True


def tidy():
    """Behavior tree tidy."""
    if tidy_1():
        if tidy_2():
            if go_to("table"):
                return True
            else:
                return False
        else:
            return False
    else:
        return False
)");
}

TEST(CodeWriter, HelperNamesDoNotClashWithTreesOrApis) {
  const std::string xml = v4(R"(  <BehaviorTree ID="t_1"><hand_empty/></BehaviorTree>
  <BehaviorTree ID="t">
    <Sequence>
      <SubTree ID="t_1"/>
      <Fallback><hand_empty/><go_to place="sink"/></Fallback>
      <hand_empty/>
    </Sequence>
  </BehaviorTree>
)",
                             "t");
  const std::string code = code_of(xml);
  EXPECT_NE(code.find("def t_2():\n    \"\"\"Part of t: a Fallback used as a step.\"\"\""),
            std::string::npos)
      << code;
  EXPECT_NE(code.find("    if t_1():\n        if t_2():\n"), std::string::npos) << code;
  EXPECT_LT(code.find("def t_1():"), code.find("def t_2():"));
  EXPECT_LT(code.find("def t_2():"), code.find("def t():"));
}

TEST(CodeWriter, ChainsDeeperThanTheIndentLimitContinueInAFunction) {
  const std::string xml = v4(R"(  <BehaviorTree ID="long">
    <Fallback>
      <is_holding obj="cup1"/>
      <hand_empty/>
      <go_to place="sink"/>
      <go_to place="table"/>
    </Fallback>
  </BehaviorTree>
)");
  CodeWriterOptions options;
  options.max_indent = 1;
  // Every function nests at most one test before its rest moves on.
  // A Fallback's action is tested without `not` (the symmetric form): `go_to` comes first.
  EXPECT_EQ(code_of(xml, &house(), options), R"(def long_2():
    """Part of long: the rest of a long Fallback."""
    if go_to("sink"):
        return True
    else:
        if go_to("table"):
            return True
        else:
            return False


def long_1():
    """Part of long: the rest of a long Fallback."""
    if not hand_empty():
        if long_2():
            return True
        else:
            return False
    else:
        return True


def long():
    """Behavior tree long."""
    if not is_holding("cup1"):
        if long_1():
            return True
        else:
            return False
    else:
        return True
)");
}

TEST(CodeWriter, HundredsOfChildrenStayBelowPythonsIndentLimit) {
  std::string children;
  for (int i = 0; i < 300; ++i)
    children += "<go_to place=\"p" + std::to_string(i) + "\"/>";
  const std::string code = code_of(
      v4("<BehaviorTree ID=\"m\"><Sequence>" + children + "</Sequence></BehaviorTree>"), nullptr);
  std::size_t deepest = 0;
  for (std::size_t start = 0; start < code.size();) {
    const std::size_t end = code.find('\n', start);
    const std::size_t indent = code.find_first_not_of(' ', start) - start;
    deepest = std::max(deepest, indent);
    start = end + 1;
  }
  EXPECT_LE(deepest, 4u * 82);  // max_indent 80, plus the if body and its return
  EXPECT_NE(code.find("def m_1():"), std::string::npos);
  EXPECT_NE(code.find("def m_3():"), std::string::npos);
  EXPECT_EQ(code.find("def m_4():"), std::string::npos);
  EXPECT_NE(code.find("go_to(place=\"p299\")"), std::string::npos);
}

TEST(CodeWriter, WithoutADomainArgumentsAreKeywordsInPortOrder) {
  const std::string xml = v4(R"(  <BehaviorTree ID="main">
    <Sequence>
      <Condition ID="door_open"/>
      <Action ID="pick" obj="cup" place="table"/>
    </Sequence>
  </BehaviorTree>
)");
  EXPECT_EQ(code_of(xml, nullptr), R"(def main():
    """Behavior tree main."""
    if door_open():
        if pick(obj="cup", place="table"):
            return True
        else:
            return False
    else:
        return False
)");
}

TEST(CodeWriter, AFallbackTriesAnActionWithoutNot) {
  // `if not action():` would draw the linter's CB017 warning; the symmetric form is Fallback too.
  const std::string xml = v4(R"(  <BehaviorTree ID="main">
    <Fallback>
      <Action ID="pick" obj="cup"/>
      <pick_other/>
      <Condition ID="done"/>
    </Fallback>
  </BehaviorTree>
)");
  EXPECT_EQ(code_of(xml, nullptr), R"(def main():
    """Behavior tree main."""
    if pick(obj="cup"):
        return True
    else:
        if not pick_other():
            if done():
                return True
            else:
                return False
        else:
            return True
)");
}

TEST(CodeWriter, ArgumentsArePythonStringLiterals) {
  const std::string xml = v4(
      "<BehaviorTree ID=\"m\"><go_to place=\"a&quot;b\\c&#10;d&#9;\xC3\xA9\x01\"/></BehaviorTree>");
  EXPECT_NE(code_of(xml, nullptr).find("if go_to(place=\"a\\\"b\\\\c\\nd\\t\xC3\xA9\\x01\"):"),
            std::string::npos);
  EXPECT_EQ(python_string_literal(""), "\"\"");
  EXPECT_EQ(python_string_literal("it's"), "\"it's\"");
  EXPECT_EQ(python_string_literal("\r\x7F"), "\"\\r\\x7f\"");
}

TEST(CodeWriter, OnlyTreesTheMainTreeReachesAreWrittenCalleesFirst) {
  const std::string xml = v4(R"(  <BehaviorTree ID="main">
    <Sequence><SubTree ID="b"/><SubTree ID="a"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="a"><SubTree ID="b"/></BehaviorTree>
  <BehaviorTree ID="b"><hand_empty/></BehaviorTree>
  <BehaviorTree ID="unused"><hand_empty/></BehaviorTree>
)",
                             "main");
  const std::string code = code_of(xml);
  EXPECT_EQ(code.find("def unused"), std::string::npos);
  EXPECT_LT(code.find("def b():"), code.find("def a():"));
  EXPECT_LT(code.find("def a():"), code.find("def main():"));
  CodeWriterOptions options;
  options.main_tree = "a";
  const std::string only_a = code_of(xml, &house(), options);
  EXPECT_EQ(only_a.find("def main"), std::string::npos);
  EXPECT_EQ(only_a.substr(0, 9), "def b():\n");
}

TEST(CodeWriter, BeSimulatorAndV3TreesAreWrittenToo) {
  const std::string besim = R"(<Sequence instance_name="put_away">
  <Fallback>
    <Condition instance_name="is_holding" obj="cup1"/>
    <Action class="grasp" obj="cup1" from="table"/>
  </Fallback>
  <Action class="go_to" place="sink"/>
</Sequence>
)";
  EXPECT_EQ(code_of(besim), R"(def BehaviorTree_1():
    """Part of BehaviorTree: a Fallback used as a step."""
    if not is_holding("cup1"):
        if grasp("cup1", "table"):
            return True
        else:
            return False
    else:
        return True


def BehaviorTree():
    """Behavior tree BehaviorTree."""
    if BehaviorTree_1():
        if go_to("sink"):
            return True
        else:
            return False
    else:
        return False
)");
  const std::string v3 = R"(<root main_tree_to_execute="m">
  <BehaviorTree ID="m"><Fallback><Condition ID="hand_empty"/><SubTreePlus ID="s"/></Fallback></BehaviorTree>
  <BehaviorTree ID="s"><Action ID="go_to" place="sink"/></BehaviorTree>
</root>)";
  EXPECT_NE(code_of(v3).find("    if not hand_empty():\n        if s():\n"), std::string::npos);
}

TEST(CodeWriterErrors, NodesCodeBtCannotExpress) {
  EXPECT_EQ(
      error_of(v4("<BehaviorTree ID=\"m\">\n<Inverter><hand_empty/></Inverter></BehaviorTree>")),
      "t.xml:3:1: node `Inverter` cannot be written as Code-BT code: only Sequence, "
      "Fallback, SubTree, conditions and actions can");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\"><Sequence>\n  "
                        "<AlwaysSuccess/><hand_empty/></Sequence></BehaviorTree>"),
                     nullptr),
            "t.xml:3:3: node `AlwaysSuccess` cannot be written as Code-BT code: only Sequence, "
            "Fallback, SubTree, conditions and actions can");
  EXPECT_EQ(
      error_of(v4("<BehaviorTree "
                  "ID=\"m\">\n<ReactiveSequence><hand_empty/></ReactiveSequence></BehaviorTree>")),
      "t.xml:3:1: node `ReactiveSequence` cannot be written as Code-BT code: only "
      "Sequence, Fallback, SubTree, conditions and actions can");
  // A built-in leaf the simulator does not run is still a built-in, not an API call.
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\"><Sequence>\n  "
                        "<Script code=\"x := 1\"/><hand_empty/></Sequence></BehaviorTree>"),
                     nullptr),
            "t.xml:3:3: node `Script` cannot be written as Code-BT code: only Sequence, "
            "Fallback, SubTree, conditions and actions can");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\">\n<Sequence/></BehaviorTree>")),
            "t.xml:3:1: `Sequence` has no children: it needs at least one");
}

TEST(CodeWriterErrors, PortsCodeBtCannotExpress) {
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\">\n<go_to place=\"{target}\"/></BehaviorTree>")),
            "t.xml:3:8: port `place` of `go_to` reads the blackboard entry `{target}`; Code-BT "
            "arguments are literals");
  EXPECT_EQ(
      error_of(v4("<BehaviorTree ID=\"m\">\n<go_to place=\"a\" _skipIf=\"x\"/></BehaviorTree>")),
      "t.xml:3:18: port `_skipIf` of `go_to` cannot be written as Code-BT code (pre/post "
      "conditions and remapping have no counterpart)");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\">\n<SubTree ID=\"s\" item=\"{x}\"/></BehaviorTree>\n"
                        "<BehaviorTree ID=\"s\"><hand_empty/></BehaviorTree>",
                        "m")),
            "t.xml:3:17: SubTree `s` has the port `item`: remapping has no counterpart in "
            "Code-BT code (a function takes no arguments)");
  EXPECT_EQ(
      error_of(v4("<BehaviorTree ID=\"m\">\n<pick from-place=\"a\"/></BehaviorTree>"), nullptr),
      "t.xml:3:7: port `from-place` of `pick` is not a Python argument name (give a domain "
      "to write arguments by position)");
}

TEST(CodeWriterErrors, SubTreeProblems) {
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"a\"><Sequence><hand_empty/>\n<SubTree "
                        "ID=\"b\"/></Sequence></BehaviorTree>\n"
                        "<BehaviorTree ID=\"b\">\n<SubTree ID=\"a\"/></BehaviorTree>",
                        "a")),
            "t.xml:5:1: SubTree recursion: a -> b -> a (a Code-BT function can only call "
            "functions defined before it)");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"a\">\n<SubTree ID=\"a\"/></BehaviorTree>")),
            "t.xml:3:1: SubTree recursion: a -> a (a Code-BT function can only call functions "
            "defined before it)");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"fetch\"><hand_empty/></BehaviorTree>\n"
                        "<BehaviorTree ID=\"m\">\n<SubTree ID=\"fetc\"/></BehaviorTree>",
                        "m")),
            "t.xml:4:1: SubTree `fetc` refers to no <BehaviorTree>; did you mean `fetch`?");
  EXPECT_EQ(testing::input_error_text([&] {
              CodeWriterOptions options;
              options.main_tree = "mian";
              code_of(v4("<BehaviorTree ID=\"main\"><hand_empty/></BehaviorTree>"), &house(),
                      options);
            }),
            "t.xml:1:1: no tree `mian` to write as the main function; did you mean `main`?");
}

TEST(CodeWriterErrors, DomainChecks) {
  EXPECT_EQ(
      error_of(v4("<BehaviorTree ID=\"m\">\n<Action ID=\"go_too\" place=\"a\"/></BehaviorTree>")),
      "t.xml:3:1: `go_too` is not an action of domain `house`; did you mean `go_to`?");
  EXPECT_EQ(
      error_of(v4("<BehaviorTree ID=\"m\">\n<Condition ID=\"go_to\" place=\"a\"/></BehaviorTree>")),
      "t.xml:3:1: `go_to` is an action of domain `house`, but the tree has it as a <Condition>");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\">\n<go_to plce=\"a\"/></BehaviorTree>")),
            "t.xml:3:8: port `plce` is not a parameter of `go_to`; did you mean `place`?");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\">\n<grasp obj=\"cup1\"/></BehaviorTree>")),
            "t.xml:3:1: `grasp` has no port `from`, its parameter of type `place`");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"m\">\n<Action ID=\"hand_empty\"/></BehaviorTree>")),
            "t.xml:3:1: `hand_empty` is a condition of domain `house`, but the tree has it as an "
            "<Action>");
  EXPECT_EQ(
      error_of(v4("<BehaviorTree ID=\"m\">\n<Action ID=\"locate\" what=\"x\"/></BehaviorTree>")),
      "t.xml:3:1: `locate` is not an action of domain `house`");
  EXPECT_EQ(error_of(v4("<BehaviorTree ID=\"go_to\">\n<hand_empty/></BehaviorTree>")),
            "t.xml:2:1: tree ID `go_to` becomes the function name `go_to`, which is already an "
            "API or another tree's function");
}

}  // namespace
}  // namespace btcheck::codebt
