// BT001 for what tinyxml2 (and so BehaviorTree.CPP) accepts but XML 1.0 forbids, so that a file
// other XML tools refuse is not called clean: "--" inside a comment (XML 1.0 section 2.5), a
// raw '<' in an attribute value and a '&' that starts no reference (section 2.4 / 3.1).
// One linear pass; comments, CDATA sections and processing instructions are skipped whole.
#include <fmt/format.h>

#include "verify/lint_context.hpp"

namespace btcheck::verify::detail {
namespace {

bool is_name_char(char c) {
  return static_cast<unsigned char>(c) >= 0x80 || std::isalnum(static_cast<unsigned char>(c)) ||
         c == '_' || c == ':' || c == '-' || c == '.';
}

// Whether text[i] == '&' starts "&name;", "&#123;" or "&#x1F;".
bool is_reference(std::string_view text, std::size_t i) {
  std::size_t j = i + 1;
  if (j < text.size() && text[j] == '#') {
    ++j;
    const bool hex = j < text.size() && text[j] == 'x';
    if (hex) ++j;
    const std::size_t digits = j;
    while (j < text.size() && (hex ? std::isxdigit(static_cast<unsigned char>(text[j]))
                                   : std::isdigit(static_cast<unsigned char>(text[j]))))
      ++j;
    return j > digits && j < text.size() && text[j] == ';';
  }
  const std::size_t name = j;
  while (j < text.size() && is_name_char(text[j]))
    ++j;
  return j > name && j < text.size() && text[j] == ';';
}

}  // namespace

void check_xml_wellformed(std::string_view text, const std::string& file,
                          std::vector<Diagnostic>& findings) {
  auto report = [&](std::size_t offset, std::string message, std::string help) {
    findings.push_back(rules::not_well_formed_xml.finding(location_of_offset(text, offset, file),
                                                          std::move(message), std::move(help)));
  };
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const std::string_view rest = text.substr(i);
    if (rest.starts_with("<!--")) {
      const std::size_t end = text.find("-->", i + 4);
      const std::size_t stop = end == std::string_view::npos ? n : end;
      const std::size_t dashes = text.substr(0, stop).find("--", i + 4);
      if (dashes != std::string_view::npos || (stop > i + 4 && text[stop - 1] == '-'))
        report(dashes != std::string_view::npos ? dashes : stop - 1,
               "not well-formed XML: `--` inside a comment",
               "XML forbids `--` in comments (tinyxml2 and BehaviorTree.CPP accept it, other XML "
               "tools refuse the file); use another separator, e.g. `<!-- ==== -->`");
      i = end == std::string_view::npos ? n : end + 3;
    } else if (rest.starts_with("<![CDATA[")) {
      const std::size_t end = text.find("]]>", i + 9);
      i = end == std::string_view::npos ? n : end + 3;
    } else if (rest.starts_with("<?") || rest.starts_with("<!")) {
      const std::size_t end = text.find('>', i + 2);
      i = end == std::string_view::npos ? n : end + 1;
    } else if (text[i] == '<') {
      // A tag: check the quoted attribute values up to its '>'.
      std::size_t j = i + 1;
      while (j < n && text[j] != '>') {
        if (text[j] == '"' || text[j] == '\'') {
          const char quote = text[j];
          const std::size_t close = text.find(quote, j + 1);
          const std::size_t stop = close == std::string_view::npos ? n : close;
          for (std::size_t k = j + 1; k < stop; ++k) {
            if (text[k] == '<')
              report(k, "not well-formed XML: `<` in an attribute value",
                     "write `&lt;` for `<` inside attribute values");
            else if (text[k] == '&' && !is_reference(text, k))
              report(k, "not well-formed XML: `&` that starts no entity reference",
                     "write `&amp;` for `&` (`&lt;` for `<`)");
          }
          j = stop + 1;
          continue;
        }
        ++j;
      }
      i = j + 1;
    } else {
      if (text[i] == '&' && !is_reference(text, i))
        report(i, "not well-formed XML: `&` that starts no entity reference",
               "write `&amp;` for `&`");
      ++i;
    }
  }
}

}  // namespace btcheck::verify::detail
