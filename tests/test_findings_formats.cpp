// The lint output formats are declared once (report::findings_formats()); the README's usage
// line and docs/ci.md must name exactly those.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "btcheck/report/findings_formats.hpp"

namespace btcheck {
namespace {

std::string read_doc(const std::string& relative) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/" + relative, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::set<std::string> registered() {
  std::set<std::string> names;
  for (const report::FindingsFormat& format : report::findings_formats())
    names.emplace(format.name);
  return names;
}

TEST(FindingsFormats, ReadmeUsageListsExactlyTheRegisteredFormats) {
  const std::string readme = read_doc("README.md");
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(readme, match, std::regex(R"(\[--format ((?:\w+\|)+\w+)\] \[--fail-on)")))
      << "README.md has no lint usage line with [--format ...] [--fail-on ...]";
  std::set<std::string> listed;
  const std::string list = match[1];
  std::size_t start = 0;
  for (std::size_t bar = list.find('|'); start <= list.size(); bar = list.find('|', start)) {
    listed.insert(list.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  EXPECT_EQ(listed, registered());
}

TEST(FindingsFormats, CiDocNamesEveryFormat) {
  const std::string ci = read_doc("docs/ci.md");
  for (const std::string& name : registered())
    EXPECT_NE(ci.find("`" + name + "`"), std::string::npos) << name;
}

TEST(FindingsFormats, NamesAreUniqueAndFound) {
  EXPECT_EQ(registered().size(), report::findings_formats().size());
  for (const report::FindingsFormat& format : report::findings_formats())
    EXPECT_EQ(report::find_findings_format(format.name), &format);
  EXPECT_EQ(report::find_findings_format("xml"), nullptr);
}

}  // namespace
}  // namespace btcheck
