// Reader for btcheck's JSON domain and task format (docs/domain-format.md).
//
// The text is parsed by the located-JSON parser (src/json/located_json.hpp), which keeps the
// line:col of every value and key and rejects duplicate keys and deep nesting. The schema walk
// then reads the DOM and reports every problem at the value's own location. Formulas and
// effects are PDDL text inside JSON strings; they are parsed by the shared PDDL fragment
// parser with the string's position, so their errors point into the JSON file too.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/json.hpp"
#include "domain/readers.hpp"
#include "domain/text.hpp"
#include "json/located_json.hpp"

namespace btcheck::domain {

using json::EmbeddedText;
using json::Json;
using json::kMaxFileBytes;
using json::Node;
using json::type_name;
using json::Walker;

namespace {

// ---------------------------------------------------------------------------------------------
// PDDL text embedded in JSON strings

// Moves the locations a fragment parser produced on decoded text onto the raw file.
class Remapper {
 public:
  explicit Remapper(const EmbeddedText& text) : text_(text) {}

  void remap(SourceLocation& where) const { where = text_.map(where); }
  void remap(Term& term) const { remap(term.where); }
  void remap(Parameter& param) const { remap(param.where); }
  void remap(AtomTemplate& atom) const {
    remap(atom.where);
    for (auto& t : atom.args)
      remap(t);
  }
  void remap(Formula& f) const {
    remap(f.where);
    for (auto& t : f.args)
      remap(t);
    for (auto& v : f.variables)
      remap(v);
    for (auto& c : f.children)
      remap(c);
  }
  void remap(Effect& e) const {
    remap(e.where);
    for (auto& v : e.forall)
      remap(v);
    remap(e.condition);
    for (auto& a : e.add)
      remap(a);
    for (auto& a : e.del)
      remap(a);
  }
  void remap(GroundAtom& atom) const { remap(atom.where); }

 private:
  const EmbeddedText& text_;
};

// Runs a fragment parser on embedded text and moves every location it produced, including
// those of its errors, onto the raw file.
template <typename Parse>
auto parse_embedded(const EmbeddedText& text, Parse&& parse) {
  if (!text.needs_mapping()) return parse();
  try {
    auto result = parse();
    const Remapper remapper(text);
    if constexpr (std::is_same_v<decltype(result), std::vector<Effect>>) {
      for (auto& e : result)
        remapper.remap(e);
    } else {
      remapper.remap(result);
    }
    return result;
  } catch (const InputError& error) {
    throw InputError(text.map(error.where()), error.message(), error.help());
  }
}

// ---------------------------------------------------------------------------------------------
// Domain

class DomainReader {
 public:
  explicit DomainReader(const Walker& w) : w_(w) {}

  JsonDomainFile read() const {
    const auto root = w_.object(
        w_.root(), "a domain file",
        {"domain", "description", "types", "constants", "predicates", "conditions", "actions",
         "events", "queries", "nodes", "predicates_are_conditions", "annotates"});
    Domain d;
    // An annotation file (docs/besim-import.md) may take its name from the task it annotates.
    const auto annotates = root.get("annotates");
    if (!annotates || root.get("domain")) {
      d.name = w_.string(w_.require(root, "domain", "a domain file"));
      if (d.name.empty()) w_.fail(*root.get("domain"), "`domain` must not be empty");
    }
    d.description = w_.optional_string(root, "description");
    for (const auto& n : w_.optional_array(root, "types"))
      d.types.push_back(type(n));
    for (const auto& n : w_.optional_array(root, "constants")) {
      d.constants.push_back(object_decl(n, "a constant"));
    }
    for (const auto& n : w_.optional_array(root, "predicates")) {
      d.predicates.push_back(predicate(n));
    }
    for (const auto& n : w_.optional_array(root, "conditions")) {
      d.conditions.push_back(condition(n));
    }
    for (const auto& n : w_.optional_array(root, "actions"))
      d.actions.push_back(action(n));
    for (const auto& n : w_.optional_array(root, "events"))
      d.events.push_back(event(n));
    for (const auto& n : w_.optional_array(root, "queries"))
      d.queries.push_back(query(n));
    for (const auto& n : w_.optional_array(root, "nodes"))
      d.nodes.push_back(custom_node(n));
    d.predicates_are_conditions = w_.optional_bool(root, "predicates_are_conditions", false);
    d.source_file = w_.file();
    JsonDomainFile file{std::move(d), std::nullopt, {}};
    if (annotates) {
      file.annotates = w_.string(*annotates);
      file.annotates_at = w_.at(*annotates);
    }
    return file;
  }

 private:
  TypeDecl type(const Node& node) const {
    const auto obj = w_.object(node, "a type", {"name", "parent"});
    TypeDecl t;
    t.name = w_.name(obj, "a type");
    t.where = w_.at(*obj.get("name"));
    t.parent = w_.optional_string(obj, "parent");
    return t;
  }

  ObjectDecl object_decl(const Node& node, std::string_view what) const {
    const auto obj = w_.object(node, what, {"name", "type"});
    ObjectDecl o;
    o.name = w_.name(obj, what);
    o.where = w_.at(*obj.get("name"));
    o.type = w_.optional_string(obj, "type", "object");
    return o;
  }

  // `untyped` is what a parameter without "type" accepts: objects, or strings for a query.
  std::vector<Parameter> params(const Walker::Object& owner,
                                std::string_view untyped = "object") const {
    std::vector<Parameter> out;
    for (const auto& node : w_.optional_array(owner, "params")) {
      const auto obj = w_.object(node, "a parameter", {"name", "type"});
      Parameter p;
      p.name = w_.name(obj, "a parameter");
      p.where = w_.at(*obj.get("name"));
      p.type = w_.optional_string(obj, "type", std::string(untyped));
      out.push_back(std::move(p));
    }
    return out;
  }

  // `ports`: free string or number ports (not task objects), each named once and never
  // like a parameter.
  std::vector<FreePort> free_ports(const Walker::Object& owner,
                                   const std::vector<Parameter>& parameters) const {
    std::vector<FreePort> out;
    for (const auto& node : w_.optional_array(owner, "ports")) {
      const auto obj = w_.object(node, "a port", {"name", "direction", "description", "writes"});
      FreePort p;
      p.name = w_.name(obj, "a port");
      p.where = w_.at(*obj.get("name"));
      p.direction = w_.optional_string(obj, "direction", "input");
      p.description = w_.optional_string(obj, "description");
      if (p.direction != "input" && p.direction != "output" && p.direction != "inout")
        w_.fail(*obj.get("direction"),
                "a port's `direction` is `input`, `output` or `inout`, got `" + p.direction + "`");
      if (const auto writes = obj.get("writes")) {
        p.writes_at = w_.at(*writes);
        if (p.direction == "input")
          w_.fail(*writes,
                  "port `" + p.name + "` is an input; only an `output` or `inout` port " +
                      "writes values",
                  "add \"direction\": \"output\"");
        if (writes->value->is_array()) {
          for (const auto& value : w_.array(*writes))
            p.writes.push_back(port_text(value));
          if (p.writes.empty())
            w_.fail(*writes, "`writes` needs at least one value (leave it out to write nothing)");
        } else {
          p.writes.push_back(port_text(*writes));
        }
        for (std::size_t i = 1; i < p.writes.size(); ++i)
          for (std::size_t j = 0; j < i; ++j)
            if (p.writes[i] == p.writes[j])
              w_.fail(*writes, "`writes` lists `" + p.writes[i] + "` twice");
      }
      for (const auto& q : parameters)
        if (q.name == p.name)
          w_.fail(*obj.get("name"), "port `" + p.name + "` is also a parameter");
      for (const auto& q : out)
        if (q.name == p.name) w_.fail(*obj.get("name"), "port `" + p.name + "` is declared twice");
      out.push_back(std::move(p));
    }
    return out;
  }

  Formula formula(const Walker::Object& obj, std::string_view key) const {
    const auto node = obj.get(key);
    if (!node) return Formula::truth();
    const std::string text = w_.string(*node);
    const EmbeddedText embedded = w_.embedded(*node, text);
    return parse_embedded(embedded, [&] { return parse_formula_text(text, embedded.start()); });
  }

  std::vector<Effect> effects(const Walker::Object& obj) const {
    const auto node = obj.get("effect");
    if (!node) return {};  // "(and)": no change
    const std::string text = w_.string(*node);
    const EmbeddedText embedded = w_.embedded(*node, text);
    return parse_embedded(embedded, [&] { return parse_effect_text(text, embedded.start()); });
  }

  Predicate predicate(const Node& node) const {
    const auto obj = w_.object(node, "a predicate",
                               {"name", "params", "description", "true_for_types", "geometric"});
    Predicate p;
    p.name = w_.name(obj, "a predicate");
    p.where = w_.at(*obj.get("name"));
    p.params = params(obj);
    p.description = w_.optional_string(obj, "description");
    p.geometric = w_.optional_bool(obj, "geometric", false);
    for (const auto& type : w_.optional_array(obj, "true_for_types"))
      p.true_for_types.push_back(w_.string(type));
    if (obj.get("true_for_types") && p.true_for_types.empty())
      w_.fail(*obj.get("true_for_types"), "`true_for_types` must name at least one type");
    if (p.is_trait() && p.params.size() != 1)
      w_.fail(*obj.get("true_for_types"),
              "a predicate with `true_for_types` (a type trait) takes exactly one parameter");
    return p;
  }

  Condition condition(const Node& node) const {
    const auto obj = w_.object(node, "a condition",
                               {"name", "description", "params", "ports", "formula", "draft"});
    Condition c;
    c.name = w_.name(obj, "a condition");
    c.where = w_.at(*obj.get("name"));
    c.description = w_.optional_string(obj, "description");
    c.params = params(obj);
    c.ports = free_ports(obj, c.params);
    // No default: a condition that tests nothing would make every check pass vacuously.
    w_.require(obj, "formula", "a condition");
    c.formula = formula(obj, "formula");
    c.draft = w_.optional_bool(obj, "draft", false);
    return c;
  }

  FailureOutcome failure_outcome(const Node& node) const {
    const auto obj =
        w_.object(node, "a failure outcome", {"name", "description", "effect", "when"});
    FailureOutcome f;
    f.name = w_.name(obj, "a failure outcome");
    f.where = w_.at(*obj.get("name"));
    f.description = w_.optional_string(obj, "description");
    f.effects = effects(obj);
    f.when = formula(obj, "when");
    return f;
  }

  Action action(const Node& node) const {
    const auto obj =
        w_.object(node, "an action",
                  {"name", "description", "params", "ports", "precondition", "effect", "duration",
                   "failure_outcomes", "recovery", "decomposition", "primitive", "draft"});
    Action a;
    a.name = w_.name(obj, "an action");
    a.where = w_.at(*obj.get("name"));
    a.description = w_.optional_string(obj, "description");
    a.params = params(obj);
    a.ports = free_ports(obj, a.params);
    a.precondition = formula(obj, "precondition");
    a.effects = effects(obj);
    a.duration_ticks = w_.optional_count(obj, "duration", 0);
    for (const auto& n : w_.optional_array(obj, "failure_outcomes")) {
      a.failure_outcomes.push_back(failure_outcome(n));
    }
    // A recovery entry is one call or an array of calls run in order (docs/generate.md).
    for (const auto& n : w_.optional_array(obj, "recovery")) {
      std::vector<ActionCall> steps;
      if (n.value->is_array()) {
        for (const auto& step : w_.array(n))
          steps.push_back(call(step));
        if (steps.empty()) w_.fail(n, "an alternative of `recovery` needs at least one call");
      } else {
        steps.push_back(call(n));
      }
      a.recovery.push_back(std::move(steps));
    }
    for (const auto& n : w_.optional_array(obj, "decomposition"))
      a.decomposition.push_back(call(n));
    a.primitive = w_.optional_bool(obj, "primitive", false);
    a.draft = w_.optional_bool(obj, "draft", false);
    return a;
  }

  // A string, or a number or boolean as its text: what a node port's XML value would be.
  std::string port_text(const Node& node) const {
    const Json& value = *node.value;
    if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
    if (value.is_number()) return w_.number_text(node);
    if (!value.is_string())
      w_.fail(node, "`" + node.label + "` must be a string, number or boolean, got " +
                        std::string(type_name(value)));
    return value.get<std::string>();
  }

  // `nodes`: the application's control and decorator nodes (domain.hpp CustomNode).
  CustomNode custom_node(const Node& node) const {
    const auto obj = w_.object(node, "a node", {"name", "description", "ports", "as", "draft"});
    CustomNode n;
    n.name = w_.name(obj, "a node");
    n.where = w_.at(*obj.get("name"));
    n.description = w_.optional_string(obj, "description");
    n.draft = w_.optional_bool(obj, "draft", false);
    for (const auto& p : w_.optional_array(obj, "ports")) {
      const auto port = w_.object(p, "a node's port", {"name", "default", "description"});
      NodePort out;
      out.name = w_.name(port, "a node's port");
      out.where = w_.at(*port.get("name"));
      if (const auto d = port.get("default")) {
        out.default_value = port_text(*d);
        out.has_default = true;
      }
      out.description = w_.optional_string(port, "description");
      if (n.find_port(out.name))
        w_.fail(*port.get("name"), "port `" + out.name + "` is declared twice");
      n.ports.push_back(std::move(out));
    }
    const Node as = w_.require(obj, "as", "a node");
    if (as.value->is_array()) {
      for (const auto& stage : w_.array(as))
        n.stages.push_back(node_stage(stage));
      if (n.stages.empty()) w_.fail(as, "`as` needs at least one kind, such as \"Sequence\"");
    } else {
      n.stages.push_back(node_stage(as));
    }
    return n;
  }

  // "Sequence", or {"kind": "RetryUntilSuccessful", "ports": {"num_attempts": "$tries"}}.
  NodeStage node_stage(const Node& node) const {
    NodeStage stage;
    stage.where = w_.at(node);
    if (node.value->is_string()) {
      stage.kind = node.value->get<std::string>();
    } else {
      const auto obj = w_.object(node, "a stage of `as`", {"kind", "ports"});
      stage.kind = w_.string(w_.require(obj, "kind", "a stage of `as`"));
      if (const auto ports = obj.get("ports")) {
        if (!ports->value->is_object())
          w_.fail(*ports, "`ports` must be an object of port names and values, got " +
                              std::string(type_name(*ports->value)));
        w_.for_each_child(*ports, [&](const Node& entry) {
          stage.ports.emplace_back(entry.label, port_text(entry));
        });
      }
    }
    if (stage.kind.empty()) w_.fail(node, "a stage of `as` must name a node kind");
    return stage;
  }

  // "(detect_pose ?drink)": an action's name, then its arguments, `?`-variables or constants.
  ActionCall call(const Node& node) const {
    if (!node.value->is_string()) {
      w_.fail(node, "a call in `" + node.label + "` must be a string such as `(pick ?obj)`, got " +
                        std::string(type_name(*node.value)));
    }
    const std::string text = node.value->get<std::string>();
    ActionCall c;
    c.where = w_.at(node);
    std::string_view rest(text);
    const auto trim = [](std::string_view v) {
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t' || v.front() == '\n'))
        v.remove_prefix(1);
      while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\n'))
        v.remove_suffix(1);
      return v;
    };
    rest = trim(rest);
    if (rest.size() < 2 || rest.front() != '(' || rest.back() != ')') {
      w_.fail(node, "expected a call such as `(pick ?obj)`, found " + quoted(text));
    }
    rest = trim(rest.substr(1, rest.size() - 2));
    std::vector<std::string> words;
    while (!rest.empty()) {
      const std::size_t end = rest.find_first_of(" \t\n");
      words.emplace_back(rest.substr(0, end));
      rest = end == std::string_view::npos ? std::string_view{} : trim(rest.substr(end));
    }
    if (words.empty())
      w_.fail(node, "expected a call such as `(pick ?obj)`, found " + quoted(text));
    for (const auto& word : words) {
      if (word.find_first_of("()") != std::string::npos)
        w_.fail(node, "a call's arguments are names, not formulas: " + quoted(text));
    }
    c.action = words[0];
    for (std::size_t i = 1; i < words.size(); ++i) {
      c.args.push_back(words[i][0] == '?' ? Term::variable(words[i].substr(1), c.where)
                                          : Term::constant(words[i], c.where));
    }
    return c;
  }

  ExogenousEvent event(const Node& node) const {
    const auto obj = w_.object(
        node, "an event", {"name", "description", "params", "guard", "effect", "max_occurrences"});
    ExogenousEvent e;
    e.name = w_.name(obj, "an event");
    e.where = w_.at(*obj.get("name"));
    e.description = w_.optional_string(obj, "description");
    e.params = params(obj);
    e.guard = formula(obj, "guard");
    e.effects = effects(obj);
    e.max_occurrences = w_.optional_count(obj, "max_occurrences", 1);
    return e;
  }

  // Answers are written as an object from argument to object name; their order and locations
  // are not kept (the model is a map), so validate() reports a bad answer at the query's name.
  Query query(const Node& node) const {
    const auto obj =
        w_.object(node, "a query", {"name", "description", "params", "returns", "answers"});
    Query q;
    q.name = w_.name(obj, "a query");
    q.where = w_.at(*obj.get("name"));
    q.description = w_.optional_string(obj, "description");
    q.params = params(obj, "string");
    q.returns = w_.optional_string(obj, "returns", "object");
    if (const auto answers = obj.get("answers")) {
      if (!answers->value->is_object()) {
        w_.fail(*answers,
                "`answers` must be an object, got " + std::string(type_name(*answers->value)));
      }
      w_.for_each_child(*answers, [&](const Node& answer) {
        if (!answer.value->is_string()) {
          w_.fail(answer, "answer `" + answer.label + "` must be an object name (a string), got " +
                              std::string(type_name(*answer.value)));
        }
        q.answers.emplace(answer.label, answer.value->get<std::string>());
      });
    }
    return q;
  }

  const Walker& w_;
};

// ---------------------------------------------------------------------------------------------
// Task

class TaskReader {
 public:
  TaskReader(const Walker& w, const Domain& domain) : w_(w), domain_(domain) {}

  Task read() const {
    if (w_.root().value->is_object() && w_.root().value->contains("bddl")) {
      w_.fail(w_.root(),
              "this task names a BDDL activity (`bddl`) and extends its domain; load it "
              "together with its domain (load_domain_and_task), as `--task` does");
    }
    const auto root = w_.object(w_.root(), "a task file",
                                {"task", "domain", "description", "objects", "init", "unknown",
                                 "one_of", "perturbable", "goal", "blackboard"});
    Task t = named(root);
    if (const auto d = root.get("domain")) {
      const std::string domain_name = w_.string(*d);
      if (domain_name != domain_.name) {
        w_.fail(*d, "task `" + t.name + "` is for domain `" + domain_name +
                        "`, but the domain given is `" + domain_.name + "`");
      }
    }
    for (const auto& n : w_.optional_array(root, "objects")) {
      const auto obj = w_.object(n, "an object", {"name", "type"});
      ObjectDecl o;
      o.name = w_.name(obj, "an object");
      o.where = w_.at(*obj.get("name"));
      o.type = w_.optional_string(obj, "type", "object");
      t.objects.push_back(std::move(o));
    }
    for (const auto& n : w_.optional_array(root, "init"))
      t.init.push_back(atom(n));
    uncertainty_goal_blackboard(root, t);
    return t;
  }

  // A BDDL overlay (docs/bddl-import.md): the activity gives objects and init; the overlay
  // names it and adds what the task format adds to those.
  BddlOverlay overlay() const {
    const auto root = w_.object(
        w_.root(), "a BDDL overlay task",
        {"task", "bddl", "description", "unknown", "one_of", "perturbable", "goal", "blackboard"});
    BddlOverlay o;
    o.task = named(root);
    const Node bddl = w_.require(root, "bddl", "a BDDL overlay task");
    const std::string path = w_.string(bddl);
    if (path.empty()) w_.fail(bddl, "`bddl` must name the activity's .bddl file");
    o.bddl_path = (std::filesystem::path(w_.file()).parent_path() / path).string();
    o.bddl_where = w_.at(bddl);
    o.has_goal = root.get("goal").has_value();
    uncertainty_goal_blackboard(root, o.task);
    return o;
  }

 private:
  Task named(const Walker::Object& root) const {
    Task t;
    const Node name = w_.require(root, "task", "a task file");
    t.name = w_.string(name);
    if (t.name.empty()) w_.fail(name, "`task` must not be empty");
    t.where = w_.at(name);
    t.description = w_.optional_string(root, "description");
    return t;
  }

  void uncertainty_goal_blackboard(const Walker::Object& root, Task& t) const {
    for (const auto& n : w_.optional_array(root, "unknown"))
      t.unknown.push_back(atom(n));
    for (const auto& n : w_.optional_array(root, "perturbable"))
      t.perturbable.push_back(atom(n));
    for (const auto& group : w_.optional_array(root, "one_of")) {
      if (!group.value->is_array()) {
        w_.fail(group, "each entry of `one_of` must be an array of atoms, got " +
                           std::string(type_name(*group.value)));
      }
      std::vector<GroundAtom> atoms;
      for (const auto& n : w_.array(group))
        atoms.push_back(atom(n));
      // Exactly one atom of an empty group cannot be true: the task would have no state.
      if (atoms.empty()) w_.fail(group, "a `one_of` group must list at least one atom");
      t.one_of.push_back(std::move(atoms));
    }
    if (const auto g = root.get("goal")) {
      const std::string text = w_.string(*g);
      const EmbeddedText embedded = w_.embedded(*g, text);
      t.goal = parse_embedded(embedded, [&] { return parse_formula_text(text, embedded.start()); });
    }
    if (const auto b = root.get("blackboard")) blackboard(*b, t.blackboard, t.blackboard_numbers);
    t.source_file = w_.file();
  }

  GroundAtom atom(const Node& node) const {
    const std::string text = w_.entry_string(node);
    const EmbeddedText embedded = w_.embedded(node, text);
    return parse_embedded(embedded, [&] { return parse_ground_atom(text, embedded.start()); });
  }

  void blackboard(const Node& node, std::map<std::string, std::string>& out,
                  std::set<std::string>& numbers) const {
    if (!node.value->is_object()) {
      w_.fail(node, "`blackboard` must be an object, got " + std::string(type_name(*node.value)));
    }
    w_.for_each_child(node, [&](const Node& entry) {
      const Json& value = *entry.value;
      if (value.is_string()) {
        out.emplace(entry.label, value.get<std::string>());
      } else if (value.is_boolean()) {
        out.emplace(entry.label, value.get<bool>() ? "true" : "false");
      } else if (value.is_number()) {
        out.emplace(entry.label, w_.number_text(entry));
        numbers.insert(entry.label);
      } else {
        w_.fail(entry, "blackboard value `" + entry.label +
                           "` must be a string, number or boolean, got " +
                           std::string(type_name(value)));
      }
    });
  }

  const Walker& w_;
  const Domain& domain_;
};

}  // namespace

JsonDomainFile read_json_domain(const Walker& walker) {
  return DomainReader(walker).read();
}

Task parse_task_json(const std::string& text, const std::string& file_name, const Domain& domain) {
  const Walker walker(text, file_name, json::parse_located_json(text, file_name));
  Task task = TaskReader(walker, domain).read();
  validate(task, domain);
  return task;
}

std::optional<BddlOverlay> parse_bddl_overlay_json(const std::string& text,
                                                   const std::string& file_name) {
  const Walker walker(text, file_name, json::parse_located_json(text, file_name));
  if (!walker.root().value->is_object() || !walker.root().value->contains("bddl")) {
    return std::nullopt;
  }
  const Domain unused;  // an overlay names no domain to check
  return TaskReader(walker, unused).overlay();
}

BddlTask apply_bddl_overlay(const BddlOverlay& overlay, BddlTask activity) {
  BddlTask loaded = std::move(activity);
  Task& t = loaded.task;
  std::set<GroundAtom> overridden(overlay.task.unknown.begin(), overlay.task.unknown.end());
  for (const auto& group : overlay.task.one_of)
    overridden.insert(group.begin(), group.end());
  std::erase_if(t.init, [&](const GroundAtom& a) { return overridden.count(a) != 0; });
  t.name = overlay.task.name;
  t.where = overlay.task.where;
  t.description = overlay.task.description;
  t.unknown = overlay.task.unknown;
  t.one_of = overlay.task.one_of;
  t.perturbable = overlay.task.perturbable;
  t.blackboard = overlay.task.blackboard;
  t.blackboard_numbers = overlay.task.blackboard_numbers;
  if (overlay.has_goal) t.goal = overlay.task.goal;
  t.source_file = overlay.task.source_file;
  t.also_read.push_back(overlay.bddl_path);
  validate(t, loaded.domain);
  return loaded;
}

}  // namespace btcheck::domain
