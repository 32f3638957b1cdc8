// Reader for BeSimulator task descriptions and for the annotation files that give their names
// semantics (docs/besim-import.md).
//
// The task is parsed by the located-JSON parser, as the JSON domain format is, so every error
// has the value's file:line:col, duplicate keys are refused, and unknown keys get a
// did-you-mean. Its nodes become conditions and actions without parameters, marked not
// annotated; an annotation file (a JSON domain with `annotates`) supplies their formulas and
// effects, and apply_besim_annotation() merges the two.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "besim_reader.hpp"
#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/besim.hpp"
#include "btcheck/domain/domain.hpp"
#include "json/located_json.hpp"

namespace btcheck::domain {

using json::Json;
using json::Node;
using json::type_name;
using json::Walker;

namespace {

constexpr std::string_view kWhat = "a BeSimulator task";

// BeSimulator's tasks write "no precondition" as null, as "None" (Python's printing of it) or
// as an empty string; anything else is prose that only a reader can check.
bool states_a_precondition(std::string_view text) {
  std::string trimmed;
  for (const char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c))) {
      trimmed += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return !trimmed.empty() && trimmed != "none" && trimmed != "null";
}

class BesimTaskReader {
 public:
  explicit BesimTaskReader(const Walker& w) : w_(w) {}

  Domain read() const {
    const auto root =
        w_.object(w_.root(), kWhat,
                  {"id", "name", "bt_task", "bt_xml_path", "action_node", "condition_node"});
    Domain d;
    if (const auto id = root.get("id")) {
      // The dataset numbers its tasks; the number is not used, but it must be one.
      if (!id->value->is_number_integer() && !id->value->is_string()) {
        w_.fail(*id,
                "`id` must be an integer or a string, got " + std::string(type_name(*id->value)));
      }
    }
    const Node name = w_.require(root, "name", kWhat);
    d.name = w_.string(name);
    if (d.name.empty()) w_.fail(name, "`name` must not be empty");
    d.description = w_.string(w_.require(root, "bt_task", kWhat));
    // The dataset's path to its reference tree: checked for type, not read (trees are given
    // to the commands explicitly).
    w_.optional_string(root, "bt_xml_path");
    const Node actions = members(root, "action_node");
    w_.for_each_child(actions, [&](const Node& entry) { d.actions.push_back(action(entry)); });
    const Node conditions = members(root, "condition_node");
    w_.for_each_child(conditions,
                      [&](const Node& entry) { d.conditions.push_back(condition(entry)); });
    d.source_file = w_.file();
    return d;
  }

 private:
  Node members(const Walker::Object& root, std::string_view key) const {
    const Node node = w_.require(root, key, kWhat);
    if (!node.value->is_object()) {
      w_.fail(node, "`" + node.label + "` must be an object from node name to " +
                        (key == "action_node" ? "{description, precondition}" : "description") +
                        ", got " + std::string(type_name(*node.value)));
    }
    return node;
  }

  Action action(const Node& entry) const {
    const auto obj =
        w_.object(entry, "action `" + entry.label + "`", {"description", "precondition"});
    Action a;
    a.name = entry.label;
    a.where = w_.key_of(entry);
    a.annotated = false;
    a.description = w_.string(w_.require(obj, "description", "action `" + entry.label + "`"));
    if (const auto pre = obj.get("precondition"); pre && !pre->value->is_null()) {
      const std::string prose = w_.string(*pre);
      if (states_a_precondition(prose)) {
        a.description += (a.description.empty() ? "" : " ") + std::string("Precondition: ") + prose;
      }
    }
    return a;
  }

  Condition condition(const Node& entry) const {
    if (!entry.value->is_string()) {
      w_.fail(entry, "condition `" + entry.label +
                         "` must map to its description (a string), got " +
                         std::string(type_name(*entry.value)));
    }
    Condition c;
    c.name = entry.label;
    c.where = w_.key_of(entry);
    c.annotated = false;
    c.description = entry.value->get<std::string>();
    return c;
  }

  const Walker& w_;
};

std::vector<std::string> names_of(const auto& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries)
    out.push_back(e.name);
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Puts each annotation entry in place of the task's entry of that name. `kind` is "condition"
// or "action"; `other` holds the task's entries of the other kind, for a clearer message when
// an annotation files a name under the wrong key.
template <typename Entry, typename Other>
std::vector<Entry> annotate(std::vector<Entry> annotations, const std::vector<Entry>& task_entries,
                            const std::vector<Other>& other, std::string_view kind,
                            std::string_view key, std::string_view other_key,
                            const std::string& task_file) {
  std::vector<Entry> out = task_entries;
  std::unordered_map<std::string, SourceLocation> seen;
  for (auto& annotation : annotations) {
    const auto slot = std::find_if(out.begin(), out.end(),
                                   [&](const Entry& e) { return e.name == annotation.name; });
    if (slot == out.end()) {
      const bool other_kind = std::any_of(
          other.begin(), other.end(), [&](const Other& o) { return o.name == annotation.name; });
      if (other_kind) {
        throw InputError(annotation.where, "`" + annotation.name + "` is " +
                                               (kind == "condition" ? "an action" : "a condition") +
                                               " of BeSimulator task `" + task_file + "`, not " +
                                               (kind == "condition" ? "a condition" : "an action") +
                                               ": annotate it under `" + std::string(other_key) +
                                               "`");
      }
      throw InputError(annotation.where,
                       "`" + annotation.name + "` is not " +
                           (kind == "condition" ? "a condition" : "an action") +
                           " of BeSimulator task `" + task_file + "`" +
                           did_you_mean(annotation.name, names_of(task_entries)),
                       "an annotation file gives semantics to the task's own names; its " +
                           std::string(key) + ": " + joined(names_of(task_entries)));
    }
    if (auto [first, fresh] = seen.emplace(annotation.name, annotation.where); !fresh) {
      throw InputError(annotation.where, "`" + annotation.name + "` is annotated twice; first at " +
                                             to_string(first->second));
    }
    if (annotation.description.empty()) annotation.description = slot->description;
    annotation.annotated = true;
    *slot = std::move(annotation);
  }
  return out;
}

}  // namespace

bool is_besim_task(const Json& root) {
  return root.is_object() && !root.contains("domain") &&
         (root.contains("bt_task") || root.contains("action_node") ||
          root.contains("condition_node"));
}

Domain read_besim_task(const Walker& walker) {
  return BesimTaskReader(walker).read();
}

Domain parse_besim_task(const std::string& text, const std::string& file_name) {
  const Walker walker(text, file_name, json::parse_located_json(text, file_name));
  Domain domain = read_besim_task(walker);
  validate(domain);
  return domain;
}

Domain load_besim_task(const std::string& path) {
  return parse_besim_task(read_domain_file(path), path);
}

Domain apply_besim_annotation(Domain annotation, const std::string& annotates,
                              const SourceLocation& annotates_at) {
  namespace fs = std::filesystem;
  if (annotates.empty()) {
    throw InputError(annotates_at, "`annotates` must name the BeSimulator task file it annotates");
  }
  const fs::path base = fs::path(annotation.source_file).parent_path();
  const std::string task_path =
      (fs::path(annotates).is_absolute() ? fs::path(annotates) : base / annotates)
          .lexically_normal()
          .generic_string();
  std::error_code ec;
  if (!fs::is_regular_file(task_path, ec)) {
    throw InputError(annotates_at,
                     "`annotates` names `" + task_path + "`, which " +
                         (fs::exists(task_path, ec) ? "is not a file" : "does not exist"),
                     "the path is relative to the annotation file's directory");
  }
  const std::string text = read_domain_file(task_path);
  const Walker walker(text, task_path, json::parse_located_json(text, task_path));
  if (!is_besim_task(*walker.root().value)) {
    throw InputError(annotates_at, "`annotates` names `" + task_path +
                                       "`, which is not a BeSimulator task (a JSON object with "
                                       "`bt_task`, `action_node` and `condition_node`)");
  }
  Domain task = read_besim_task(walker);
  validate(task);

  Domain merged = std::move(annotation);
  merged.also_read.push_back(task_path);
  if (merged.name.empty()) merged.name = task.name;
  if (merged.description.empty()) merged.description = task.description;
  merged.conditions = annotate(std::move(merged.conditions), task.conditions, task.actions,
                               "condition", "conditions", "actions", task_path);
  merged.actions = annotate(std::move(merged.actions), task.actions, task.conditions, "action",
                            "actions", "conditions", task_path);
  return merged;
}

std::string annotation_help(const std::string& library, std::size_t names) {
  const std::string task = library.empty() ? "the BeSimulator task" : "`" + library + "`";
  return task + " gives only names and descriptions; give " + (names == 1 ? "it" : "them") +
         " a formula or effects in an annotation file (a JSON domain whose \"annotates\" names " +
         task + ", docs/besim-import.md) and pass that file as --domain";
}

}  // namespace btcheck::domain
