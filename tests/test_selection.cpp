// RuleSelection, Suppressions and apply_fixes (btcheck/diagnostics/selection.hpp).
#include <gtest/gtest.h>

#include "btcheck/diagnostics/selection.hpp"

namespace btcheck {
namespace {

TEST(RuleSelection, TheLongestMatchingSelectorDecidesAndIgnoreWinsATie) {
  const RuleSelection none;
  EXPECT_TRUE(none.reports("BT018"));
  const RuleSelection some{{"BT01", "TP"}, {"BT018"}};
  EXPECT_TRUE(some.reports("BT014"));
  EXPECT_FALSE(some.reports("BT018"));
  EXPECT_FALSE(some.reports("BT002"));
  EXPECT_TRUE(some.reports("TP001"));  // any catalogue's prefix
  EXPECT_FALSE(RuleSelection({{"BT018"}, {"BT018"}}).reports("BT018"));
  EXPECT_TRUE(RuleSelection({{"BT018"}, {"ALL"}}).reports("BT018"));
  EXPECT_FALSE(RuleSelection({{"ALL"}, {"CB"}}).reports("CB001"));
}

TEST(RuleSelection, SelectorsAreCheckedAgainstTheCodes) {
  const std::vector<std::string> codes = {"BT001", "BT018", "CB009"};
  EXPECT_NO_THROW(check_selectors({"BT", "BT01", "CB009", "ALL"}, codes, "--select"));
  EXPECT_THROW(check_selectors({"BT1"}, codes, "--select"), InputError);
  EXPECT_THROW(check_selectors({"bt018"}, codes, "--select"), InputError);
  EXPECT_THROW(check_selectors({"BT01x"}, codes, "--select"), InputError);
  EXPECT_THROW(check_selectors({""}, codes, "--select"), InputError);
}

TEST(Suppressions, XmlCommentsCoverTheNextStartTagAndCodeCommentsTheirLine) {
  const Suppressions xml(
      "<a>\n  <!-- btcheck: ignore BT018,BT019 -->\n  <b x=\"1\"\n     y=\"2\"/>\n  <c/>\n"
      "  <d/> <!-- btcheck: ignore -->\n  <!-- btcheck: ignored BT001 -->\n</a>\n",
      Suppressions::Syntax::xml);
  for (int line : {2, 3, 4})
    EXPECT_TRUE(xml.suppresses(line, "BT018")) << line;
  EXPECT_TRUE(xml.suppresses(4, "BT019"));
  EXPECT_FALSE(xml.suppresses(4, "BT002"));
  EXPECT_FALSE(xml.suppresses(5, "BT018"));
  EXPECT_TRUE(xml.suppresses(6, "BT002"));  // no codes: every rule
  const Suppressions trailing("<a> <!-- btcheck: ignore BT019 -->\n  <b/>\n</a>\n",
                              Suppressions::Syntax::xml);
  EXPECT_TRUE(trailing.suppresses(1, "BT019"));
  EXPECT_FALSE(trailing.suppresses(2, "BT019"));  // after a tag: its own line only
  EXPECT_FALSE(xml.suppresses(8, "BT001"));       // "ignored" is no directive

  const Suppressions code(
      "x = 1  # btcheck: ignore[CB009]\n# btcheck: ignore[CB001]\ny = 2\nz = 3\n",
      Suppressions::Syntax::code);
  EXPECT_TRUE(code.suppresses(1, "CB009"));
  EXPECT_FALSE(code.suppresses(2, "CB009"));
  EXPECT_TRUE(code.suppresses(3, "CB001"));  // the line after a comment alone on its line
  EXPECT_FALSE(code.suppresses(4, "CB001"));
  const Suppressions file("# btcheck: ignore-file[CB022]\n", Suppressions::Syntax::code);
  EXPECT_TRUE(file.suppresses(40, "CB022"));
  EXPECT_FALSE(file.suppresses(40, "CB021"));
}

TEST(ApplyFixes, MakesEachFixWhollyOrNotAtAllAndSkipsOverlaps) {
  const std::string text = "<inverter>\n  <x/>\n</inverter>\n";
  auto edit = [](int line, int column, int end_column, std::string with) {
    return TextEdit{{"t.xml", line, column}, {"t.xml", line, end_column}, std::move(with)};
  };
  const Fix rename{"rename", {edit(1, 2, 10, "Inverter"), edit(3, 3, 11, "Inverter")}};
  const Fix overlapping{"other", {edit(1, 5, 8, "x")}};
  const Fix elsewhere{"elsewhere", {TextEdit{{"u.xml", 1, 1}, {}, "y"}}};
  const Fix outside{"outside", {edit(9, 1, 2, "z")}};
  const Fix insert{"insert", {TextEdit{{"t.xml", 2, 3}, {}, "<y/>"}}};
  std::size_t applied = 0;
  EXPECT_EQ(
      apply_fixes(text, "t.xml", {&rename, &overlapping, &elsewhere, &outside, &insert}, &applied),
      "<Inverter>\n  <y/><x/>\n</Inverter>\n");
  EXPECT_EQ(applied, 2u);
  EXPECT_EQ(offset_of_position("ab\n\xC3\xA9z", 2, 2), 5u);  // columns count code points
  EXPECT_EQ(offset_of_position("ab\n", 1, 9), std::string::npos);
}

}  // namespace
}  // namespace btcheck
