// The format-dispatching loaders, above every reader: each file is read once through the
// capped reader, its format sniffed from the same text, and handed to the reader of that format.
// Readers never call each other; references between files (an annotation's `annotates`, an
// overlay's `bddl`) are followed here.

#include <filesystem>
#include <string>
#include <string_view>

#include "besim_reader.hpp"
#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/domain.hpp"
#include "domain/text.hpp"

namespace btcheck::domain {

namespace {

enum class Format { json, pddl };

// Decides by extension, else by the first significant character: JSON starts with `{`, PDDL
// with `(` or a `;` comment. The text is read once, by the caller, so that a pipe works too.
Format format_of(const std::string& path, std::string_view text) {
  const std::string ext = lower_ascii(std::filesystem::path(path).extension().string());
  if (ext == ".json") return Format::json;
  if (ext == ".pddl") return Format::pddl;
  // A UTF-8 byte-order mark is not content.
  const std::size_t skip = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  const std::size_t first = text.find_first_not_of(" \t\n\r\f\v", skip);
  if (first == std::string_view::npos)
    throw InputError({path, 0, 0}, "`" + path + "` is empty: expected a JSON or PDDL domain");
  const char c = text[first];
  if (c == '{') return Format::json;
  if (c == '(' || c == ';') return Format::pddl;
  const unsigned char u = static_cast<unsigned char>(c);
  const std::string shown = u < 0x20 || u >= 0x7F ? "byte " + std::to_string(u) : std::string(1, c);
  throw InputError(location_of_offset(text, first, path),
                   "cannot tell whether `" + path + "` is JSON or PDDL: it starts with `" + shown +
                       "`, expected `{` or `(` (or name the file .json or .pddl)");
}

}  // namespace

// Both readers validate what they read, so the dispatchers only dispatch. Each file is read
// once (sniffing and parsing share the text), so that a pipe or /dev/stdin works.
Domain load_domain(const std::string& path, const DomainOptions& options) {
  const std::string text = read_domain_file(path);
  if (format_of(path, text) != Format::pddl) return parse_domain_json(text, path, options);
  if (!options.annotates.empty()) throw not_an_annotation(path, "it is a PDDL domain");
  return parse_domain_pddl(text, path);
}

bool is_bddl_file(const std::string& path) {
  return lower_ascii(std::filesystem::path(path).extension().string()) == ".bddl";
}

namespace {

InputError bddl_needs_its_domain(const std::string& path) {
  return InputError(SourceLocation{path, 0, 0},
                    "`" + path +
                        "` is a BDDL activity, which extends its domain with its object types; "
                        "load it together with its domain (load_domain_and_task), as `--task` "
                        "does");
}

Task parse_task_as_its_format(const std::string& text, const std::string& path,
                              const Domain& domain) {
  return format_of(path, text) == Format::pddl ? parse_task_pddl(text, path, domain)
                                               : parse_task_json(text, path, domain);
}

}  // namespace

Task load_task(const std::string& path, const Domain& domain) {
  if (is_bddl_file(path)) throw bddl_needs_its_domain(path);
  return parse_task_as_its_format(read_domain_file(path), path, domain);
}

// A BDDL activity, or a JSON task naming one (an overlay), extends the domain; other tasks
// are read against it as they are.
DomainAndTask load_domain_and_task(const std::string& domain_path, const std::string& task_path,
                                   const DomainOptions& options) {
  Domain domain = load_domain(domain_path, options);
  if (is_bddl_file(task_path)) return load_bddl_task(task_path, domain);
  const std::string text = read_domain_file(task_path);
  if (format_of(task_path, text) == Format::json) {
    if (auto overlay = parse_bddl_overlay_json(text, task_path)) {
      return apply_bddl_overlay(*overlay, domain);
    }
  }
  DomainAndTask loaded{std::move(domain), {}};
  loaded.task = parse_task_as_its_format(text, task_path, loaded.domain);
  return loaded;
}

}  // namespace btcheck::domain
