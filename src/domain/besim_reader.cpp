// Reader for BeSimulator task descriptions and for the annotation files that give their names
// semantics (docs/besim-import.md).
//
// The task is parsed by the located-JSON parser, as the JSON domain format is, so every error
// has the value's file:line:col and duplicate keys are refused. Unknown keys are warnings with
// a did-you-mean (BeSimulator itself ignores them). Its nodes become conditions and actions
// without parameters, marked not annotated; an annotation file (a JSON domain with
// `annotates`) supplies their formulas and effects, and merge_besim_annotation() merges the
// two (the loader reads the annotated task's file). One annotation may serve several variants of a
// task, so it may annotate names that the task it is applied to lacks.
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

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/besim.hpp"
#include "btcheck/domain/besim_rules.hpp"
#include "btcheck/domain/domain.hpp"
#include "domain/readers.hpp"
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

// A stray key as BT034 warning (docs/rules.md): BeSimulator reads the keys it needs and
// ignores the rest, so a key btcheck does not know does not make the task unusable.
Diagnostic stray_key(const SourceLocation& where, std::string message, std::string help) {
  return rules::besim_unknown_key.finding(
      where, std::move(message),
      "BeSimulator reads only the keys it knows and btcheck ignores this one too; " + help);
}

class BesimTaskReader {
 public:
  explicit BesimTaskReader(const Walker& w) : w_(w) {}

  Domain read() const {
    Domain d;
    const auto root = object(
        w_.root(), kWhat, {"id", "name", "bt_task", "bt_xml_path", "action_node", "condition_node"},
        d.notices);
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
    w_.for_each_child(actions,
                      [&](const Node& entry) { d.actions.push_back(action(entry, d.notices)); });
    const Node conditions = members(root, "condition_node");
    w_.for_each_child(conditions,
                      [&](const Node& entry) { d.conditions.push_back(condition(entry)); });
    d.source_file = w_.file();
    return d;
  }

 private:
  // An object whose stray keys become warnings in `notices` instead of errors.
  Walker::Object object(const Node& node, std::string_view what,
                        std::initializer_list<std::string_view> allowed,
                        std::vector<Diagnostic>& notices) const {
    return w_.object(
        node, what, allowed, [&](const Node& member, std::string message, std::string help) {
          notices.push_back(stray_key(w_.key_of(member), std::move(message), std::move(help)));
        });
  }

  Node members(const Walker::Object& root, std::string_view key) const {
    const Node node = w_.require(root, key, kWhat);
    if (!node.value->is_object()) {
      w_.fail(node, "`" + node.label + "` must be an object from node name to " +
                        (key == "action_node" ? "{description, precondition}" : "description") +
                        ", got " + std::string(type_name(*node.value)));
    }
    return node;
  }

  Action action(const Node& entry, std::vector<Diagnostic>& notices) const {
    const auto obj =
        object(entry, "action `" + entry.label + "`", {"description", "precondition"}, notices);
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

// The BT035 note for an annotation of `name` that the task does not list under `key`.
Diagnostic unused_annotation(const SourceLocation& where, const std::string& name,
                             std::string_view kind, const std::vector<std::string>& task_names,
                             std::string_view key, const std::string& task_file) {
  std::string message = "the annotation of `" + name + "` is not used: it is not " +
                        std::string(kind) + " of BeSimulator task `" + task_file + "`" +
                        did_you_mean(name, task_names);
  return rules::unused_annotation.finding(
      where, std::move(message),
      "one annotation may serve every variant of a task, so it may annotate names this one "
      "lacks; its " +
          std::string(key) + ": " + joined(task_names));
}

// What the task's entries of one kind become, and the notes on annotations it does not use.
template <typename Entry>
struct Annotated {
  std::vector<Entry> entries;
  std::vector<Diagnostic> unused;
};

// Puts each annotation entry in place of the task's entry of that name. `kind` is "condition"
// or "action"; `other` holds the task's entries of the other kind, for a clearer message when
// an annotation files a name under the wrong key. A name the task does not list is left out
// with a note: the variants of one task list different names (docs/besim-import.md).
template <typename Entry, typename Other>
Annotated<Entry> annotate(std::vector<Entry> annotations, const std::vector<Entry>& task_entries,
                          const std::vector<Other>& other, std::string_view kind,
                          std::string_view key, std::string_view other_key,
                          const std::string& task_file) {
  const std::string a_kind = kind == "condition" ? "a condition" : "an action";
  const std::string other_kind = kind == "condition" ? "an action" : "a condition";
  Annotated<Entry> out{task_entries, {}};
  std::unordered_map<std::string, SourceLocation> seen;
  for (auto& annotation : annotations) {
    if (auto [first, fresh] = seen.emplace(annotation.name, annotation.where); !fresh) {
      throw InputError(annotation.where, "`" + annotation.name + "` is annotated twice; first at " +
                                             to_string(first->second));
    }
    const auto slot = std::find_if(out.entries.begin(), out.entries.end(),
                                   [&](const Entry& e) { return e.name == annotation.name; });
    if (slot != out.entries.end()) {
      if (annotation.description.empty()) annotation.description = slot->description;
      annotation.annotated = true;
      *slot = std::move(annotation);
      continue;
    }
    if (std::any_of(other.begin(), other.end(),
                    [&](const Other& o) { return o.name == annotation.name; })) {
      throw InputError(annotation.where, "`" + annotation.name + "` is " + other_kind +
                                             " of BeSimulator task `" + task_file + "`, not " +
                                             a_kind + ": annotate it under `" +
                                             std::string(other_key) + "`");
    }
    out.unused.push_back(unused_annotation(annotation.where, annotation.name, a_kind,
                                           names_of(task_entries), key, task_file));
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

Domain merge_besim_annotation(Domain annotation, Domain task, const std::string& task_path) {
  auto conditions = annotate(annotation.conditions, task.conditions, task.actions, "condition",
                             "conditions", "actions", task_path);
  auto actions = annotate(annotation.actions, task.actions, task.conditions, "action", "actions",
                          "conditions", task_path);
  // An annotation this task does not use must still be right: another variant uses it.
  validate(annotation);
  Domain merged = std::move(annotation);
  merged.also_read.push_back(task_path);
  if (merged.name.empty()) merged.name = task.name;
  if (merged.description.empty()) merged.description = task.description;
  merged.conditions = std::move(conditions.entries);
  merged.actions = std::move(actions.entries);
  merged.notices = std::move(task.notices);
  for (auto* unused : {&conditions.unused, &actions.unused})
    merged.notices.insert(merged.notices.end(), unused->begin(), unused->end());
  validate(merged);
  return merged;
}

}  // namespace btcheck::domain
