// The format-dispatching loaders, above every reader: each file is read once through the
// capped reader, its format sniffed from the same text, and handed to the reader of that format.
// Readers never call each other; references between files (an annotation's `annotates`, an
// overlay's `bddl`) are followed here.

#include "btcheck/domain/load.hpp"

#include <filesystem>
#include <string>
#include <string_view>

#include "btcheck/diagnostics/files.hpp"
#include "btcheck/domain/besim.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/domain/pddl.hpp"
#include "domain/readers.hpp"
#include "domain/sexpr.hpp"
#include "domain/text.hpp"

namespace btcheck::domain {

namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path, std::string_view what) {
  InputFileOptions options;
  options.what = what;
  options.max_bytes = sexpr::kMaxInputBytes;
  return read_input_file(path, options);
}

enum class Format { json, pddl };

// Decides by extension, else by the first significant character: JSON starts with `{`, PDDL
// with `(` or a `;` comment.
Format format_of(const std::string& path, std::string_view text) {
  const std::string ext = lower_ascii(fs::path(path).extension().string());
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

bool is_bddl_file(const std::string& path) {
  return lower_ascii(fs::path(path).extension().string()) == ".bddl";
}

InputError not_an_annotation(const std::string& path, std::string_view why) {
  return InputError(SourceLocation{"--annotates", 0, 0},
                    "`--annotates` applies to an annotation file, and `" + path +
                        "` is none: " + std::string(why),
                    "an annotation file is a JSON domain whose \"annotates\" names a BeSimulator "
                    "task (docs/besim-import.md); pass it as --domain");
}

// The task file an annotation applies to: its `annotates` value, relative to the annotation
// file's directory, or the --annotates path as given. `what` names the source in messages.
struct TaskReference {
  std::string path;
  std::string what;
  SourceLocation where;
};

TaskReference task_reference(const JsonDomainFile& annotation, const std::string& chosen) {
  if (!chosen.empty())
    return {fs::path(chosen).lexically_normal().generic_string(), "`--annotates`",
            SourceLocation{"--annotates", 0, 0}};
  if (annotation.annotates->empty())
    throw InputError(annotation.annotates_at,
                     "`annotates` must name the BeSimulator task file it annotates");
  const fs::path base = fs::path(annotation.domain.source_file).parent_path();
  const fs::path named(*annotation.annotates);
  return {(named.is_absolute() ? named : base / named).lexically_normal().generic_string(),
          "`annotates`", annotation.annotates_at};
}

// The BeSimulator task at `ref`, read and validated; its errors are reported in it.
Domain read_referenced_task(const TaskReference& ref) {
  std::error_code ec;
  if (!fs::is_regular_file(ref.path, ec)) {
    throw InputError(
        ref.where,
        ref.what + " names `" + ref.path + "`, which " +
            (fs::exists(ref.path, ec) ? "is not a file" : "does not exist"),
        ref.what == "`annotates`" ? "the path is relative to the annotation file's directory" : "");
  }
  const std::string text = read_file(ref.path, "a BeSimulator task file");
  const json::Walker walker(text, ref.path, json::parse_located_json(text, ref.path));
  if (!is_besim_task(*walker.root().value)) {
    throw InputError(ref.where, ref.what + " names `" + ref.path +
                                    "`, which is not a BeSimulator task (a JSON object with "
                                    "`bt_task`, `action_node` and `condition_node`)");
  }
  Domain task = read_besim_task(walker);
  validate(task);
  return task;
}

Task parse_task_as_its_format(const std::string& text, const std::string& path,
                              const Domain& domain) {
  return format_of(path, text) == Format::pddl ? parse_task_pddl(text, path, domain)
                                               : parse_task_json(text, path, domain);
}

// The overlay's activity, read against `base`: a missing or unreadable activity is the
// overlay's mistake, so it is reported where the overlay names it.
BddlTask activity_of(const BddlOverlay& overlay, const Domain& base, const BddlOptions& options) {
  try {
    return load_bddl_task(overlay.bddl_path, base, options);
  } catch (const InputError& error) {
    if (error.where().line > 0) throw;
    throw InputError(overlay.bddl_where, error.message(), error.help());
  }
}

}  // namespace

Domain parse_domain_json(const std::string& text, const std::string& file_name,
                         const DomainOptions& options) {
  const json::Walker walker(text, file_name, json::parse_located_json(text, file_name));
  if (is_besim_task(*walker.root().value)) {
    if (!options.annotates.empty())
      throw not_an_annotation(file_name, "it is a BeSimulator task itself");
    Domain task = read_besim_task(walker);
    validate(task);
    return task;
  }
  JsonDomainFile file = read_json_domain(walker);
  if (!file.annotates) {
    if (!options.annotates.empty())
      throw not_an_annotation(file_name, "it is a domain file without `annotates`");
    validate(file.domain);
    return std::move(file.domain);
  }
  const TaskReference ref = task_reference(file, options.annotates);
  return merge_besim_annotation(std::move(file.domain), read_referenced_task(ref), ref.path);
}

Domain load_domain_json(const std::string& path, const DomainOptions& options) {
  return parse_domain_json(read_file(path, "a domain or task file"), path, options);
}

Task load_task_json(const std::string& path, const Domain& domain) {
  return parse_task_json(read_file(path, "a domain or task file"), path, domain);
}

Domain load_domain_pddl(const std::string& path) {
  return parse_domain_pddl(read_file(path, "a PDDL file"), path);
}

Task load_task_pddl(const std::string& path, const Domain& domain) {
  return parse_task_pddl(read_file(path, "a PDDL file"), path, domain);
}

Domain load_besim_task(const std::string& path) {
  return parse_besim_task(read_file(path, "a BeSimulator task file"), path);
}

BddlTask load_bddl_task(const std::string& path, const Domain& base, const BddlOptions& options) {
  return parse_bddl_task(read_file(path, "a BDDL file"), path, base, options);
}

BddlTask load_bddl_overlay(const std::string& path, const Domain& base,
                           const BddlOptions& options) {
  const auto overlay = parse_bddl_overlay_json(read_file(path, "a task file"), path);
  if (!overlay)
    throw InputError({path, 0, 0}, "`" + path + "` names no BDDL activity (no `bddl` key)");
  return apply_bddl_overlay(*overlay, activity_of(*overlay, base, options));
}

Domain load_domain(const std::string& path, const DomainOptions& options) {
  const std::string text = read_file(path, "a domain or task file");
  if (format_of(path, text) != Format::pddl) return parse_domain_json(text, path, options);
  if (!options.annotates.empty()) throw not_an_annotation(path, "it is a PDDL domain");
  return parse_domain_pddl(text, path);
}

Task load_task(const std::string& path, const Domain& domain) {
  if (is_bddl_file(path))
    throw InputError(SourceLocation{path, 0, 0},
                     "`" + path +
                         "` is a BDDL activity, which extends its domain with its object types; "
                         "load it together with its domain (load_domain_and_task), as `--task` "
                         "does");
  return parse_task_as_its_format(read_file(path, "a domain or task file"), path, domain);
}

// A BDDL activity, or a JSON task naming one (an overlay), extends the domain; other tasks
// are read against it as they are.
DomainAndTask load_domain_and_task(const std::string& domain_path, const std::string& task_path,
                                   const DomainOptions& options) {
  return load_task_of(load_domain(domain_path, options), task_path, options);
}

DomainAndTask load_task_of(Domain domain, const std::string& task_path,
                           const DomainOptions& options) {
  if (is_bddl_file(task_path)) return load_bddl_task(task_path, domain);
  const std::string text = read_file(task_path, "a domain or task file");
  if (format_of(task_path, text) == Format::json) {
    if (auto overlay = parse_bddl_overlay_json(text, task_path)) {
      if (options.single_initial_state) {  // the activity's own state: no overlay uncertainty
        overlay->task.unknown.clear();
        overlay->task.one_of.clear();
      }
      return apply_bddl_overlay(*overlay, activity_of(*overlay, domain, {}));
    }
  }
  DomainAndTask loaded{std::move(domain), {}};
  loaded.task = parse_task_as_its_format(text, task_path, loaded.domain);
  if (options.single_initial_state) {
    for (const auto& group : loaded.task.one_of)
      loaded.task.init.push_back(group.front());
    loaded.task.unknown.clear();
    loaded.task.one_of.clear();
  }
  return loaded;
}

}  // namespace btcheck::domain
