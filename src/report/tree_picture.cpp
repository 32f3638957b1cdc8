#include "btcheck/report/tree_picture.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <tuple>

#include <fmt/format.h>
#include <gvc.h>

#include "btcheck/report/diagnostics_report.hpp"

namespace btcheck::report {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// The length of the valid UTF-8 sequence at text[i], or 0 when it is not one.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned int min = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    min = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    min = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    min = 0x10000;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  unsigned int code = lead & (0x3F >> (length - 1));
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

// Calls `ascii(c)` for each ASCII character and `other(sequence)` for each valid multi-byte
// sequence; an invalid byte is passed to `other` as U+FFFD.
template <typename Ascii, typename Other>
void for_each_character(std::string_view text, Ascii ascii, Other other) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_length(text, i);
    if (length == 0) {
      other(kReplacement);
      ++i;
    } else if (length == 1) {
      ascii(text[i]);
      ++i;
    } else {
      other(text.substr(i, length));
      i += length;
    }
  }
}

// Words of `text` in lines of about `width` characters, at most `max_lines` of them.
std::string wrapped(std::string_view text, std::size_t width, std::size_t max_lines) {
  std::vector<std::string> lines(1);
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find_first_of(" \n", start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view word = text.substr(start, end - start);
    if (!lines.back().empty() && lines.back().size() + 1 + word.size() > width)
      lines.emplace_back();
    if (!lines.back().empty()) lines.back() += ' ';
    lines.back() += word;
    start = end + 1;
  }
  std::string out;
  for (std::size_t i = 0; i < lines.size() && i < max_lines; ++i)
    out += (i ? "\n" : "") + shorten_text(lines[i], width + 10);
  if (lines.size() > max_lines) out += "\xE2\x80\xA6";
  return out;
}

// Fill colours, one per status a node returned, and the look of the rest (docs/pictures.md).
constexpr const char* kSuccessColour = "#9be39b";
constexpr const char* kFailureColour = "#f59a9a";
constexpr const char* kRunningColour = "#ffe08a";
constexpr const char* kSkippedColour = "#cfd8ff";
constexpr const char* kNeverColour = "#eeeeee";
constexpr const char* kPathColour = "#1f4fd1";
constexpr const char* kFailingColour = "#c00000";
constexpr const char* kErrorColour = "#f59a9a";
constexpr const char* kWarningColour = "#ffe08a";
constexpr const char* kNoteColour = "#cfe3ff";

void write_header(std::string& out, const std::string& label) {
  out +=
      "digraph btcheck {\n"
      "  graph [rankdir=TB, ordering=out, nodesep=0.25, ranksep=0.45, fontname=\"Helvetica\", "
      "fontsize=12, labelloc=t, labeljust=l";
  if (!label.empty()) out += ", label=\"" + dot_quote(label) + "\"";
  out +=
      "];\n"
      "  node [shape=box, style=filled, fillcolor=\"#ffffff\", fontname=\"Helvetica\", "
      "fontsize=10, margin=\"0.12,0.04\"];\n"
      "  edge [arrowsize=0.6, color=\"#777777\"];\n";
}

std::string indent_of(std::size_t depth) {
  return std::string(2 * depth + 2, ' ');
}

// Nodes [begin, end) of each node's subtree in a pre-order array whose parent links are given.
std::vector<int32_t> subtree_ends(const std::vector<int32_t>& parent) {
  std::vector<int32_t> end(parent.size());
  for (std::size_t i = parent.size(); i-- > 0;) {
    end[i] = std::max<int32_t>(end[i], static_cast<int32_t>(i) + 1);
    if (parent[i] >= 0) end[parent[i]] = std::max(end[parent[i]], end[i]);
  }
  return end;
}

}  // namespace

std::string shorten_text(std::string_view text, std::size_t width) {
  std::string out;
  std::size_t count = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = std::max<std::size_t>(1, utf8_length(text, i));
    if (++count > width) return out + "\xE2\x80\xA6";  // …
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

namespace {

// `text` with each ASCII character that `replace` names replaced (nullptr: kept), the other
// control characters and invalid UTF-8 replaced by U+FFFD.
template <typename Replace>
std::string escaped(std::string_view text, Replace replace) {
  std::string out;
  out.reserve(text.size());
  for_each_character(
      text,
      [&](char c) {
        if (const char* replacement = replace(c))
          out += replacement;
        else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
          out += kReplacement;
        else
          out += c;
      },
      [&](std::string_view sequence) { out += sequence; });
  return out;
}

}  // namespace

std::string dot_quote(std::string_view text) {
  return escaped(text, [](char c) -> const char* {
    switch (c) {
      case '"':
        return "\\\"";
      case '\\':
        return "\\\\";
      case '&':
        return "&amp;";
      case '\n':
        return "\\n";
      case '\r':
        return "";
      case '\t':
        return " ";
      default:
        return nullptr;
    }
  });
}

std::string xml_escape(std::string_view text) {
  return escaped(text, [](char c) -> const char* {
    switch (c) {
      case '&':
        return "&amp;";
      case '<':
        return "&lt;";
      case '>':
        return "&gt;";
      case '"':
        return "&quot;";
      case '\'':
        return "&#39;";
      case '\n':
        return "\n";
      case '\t':
        return "\t";
      default:
        return nullptr;
    }
  });
}

std::string simulation_dot(const sim::CompiledTree& tree, const sim::SimulationResult& result,
                           const PictureOptions& options) {
  const std::size_t n = tree.nodes.size();
  std::vector<uint8_t> statuses(n, 0);
  for (const sim::NodeCoverage& c : result.coverage)
    if (c.node >= 0 && static_cast<std::size_t>(c.node) < n) statuses[c.node] = c.statuses;
  std::vector<bool> on_path(n, false);
  int32_t failing = -1;
  std::string reason;
  if (!result.counterexamples.empty()) {
    const sim::Counterexample& cx = result.counterexamples.front();
    for (const sim::TraceEvent& e : cx.trace)
      if (e.kind == sim::TraceEvent::Kind::status && e.node >= 0 &&
          static_cast<std::size_t>(e.node) < n)
        on_path[e.node] = true;
    failing = cx.failing_node;
    reason = cx.reason;
  }

  std::string label = options.title;
  label += (label.empty() ? "" : "\n") +
           fmt::format("verdict {} · {} initial state{}", sim::to_string(result.verdict),
                       result.initial_states, result.initial_states == 1 ? "" : "s");
  if (!result.counterexamples.empty())
    label += fmt::format("\nblue: the {} counterexample's path; red border: where it failed",
                         sim::to_string(result.counterexamples.front().verdict));
  label +=
      "\nfill: returned SUCCESS (green), FAILURE (red), RUNNING (amber), SKIPPED (blue); "
      "grey dashed: never ticked";
  std::string out;
  write_header(out, label);

  std::vector<int32_t> parent(n);
  for (std::size_t i = 0; i < n; ++i)
    parent[i] = tree.nodes[i].parent;
  const std::vector<int32_t> end = subtree_ends(parent);
  // Past kMaxPictureClusters SubTree instances, no clusters (Graphviz's layout of many takes
  // minutes); the SubTree nodes still name their trees.
  std::size_t instances = 0;
  for (std::size_t i = 0; i < n; ++i)
    instances += tree.info[i].type == "SubTree" ? 1 : 0;
  const bool clusters = instances <= kMaxPictureClusters;
  std::vector<int32_t> open;  // the ends of the clusters open
  for (std::size_t i = 0; i < n; ++i) {
    while (!open.empty() && static_cast<int32_t>(i) >= open.back()) {
      open.pop_back();
      out += indent_of(open.size()) + "}\n";
    }
    const sim::NodeInfo& info = tree.info[i];
    const bool condition =
        tree.nodes[i].kind && tree.nodes[i].kind->category == sim::NodeCategory::condition;
    std::string text = shorten_text(info.label, 48);
    if (!info.is_action && !info.is_condition && info.label != info.type && info.type != "SubTree")
      text += "\n" + shorten_text(info.type, 48);
    if (static_cast<int32_t>(i) == failing) text += "\n\xE2\x9C\x97 " + wrapped(reason, 36, 4);
    std::vector<const char*> fills;
    const uint8_t bits = statuses[i];
    for (const auto& [status, colour] : {std::pair{sim::Status::success, kSuccessColour},
                                         {sim::Status::failure, kFailureColour},
                                         {sim::Status::running, kRunningColour},
                                         {sim::Status::skipped, kSkippedColour}})
      if (bits & (1u << static_cast<unsigned>(status))) fills.push_back(colour);
    std::string returned;
    for (const auto status :
         {sim::Status::success, sim::Status::failure, sim::Status::running, sim::Status::skipped})
      if (bits & (1u << static_cast<unsigned>(status)))
        returned += (returned.empty() ? "" : ", ") + std::string(sim::to_string(status));
    std::string attributes = fmt::format("label=\"{}\"", dot_quote(text));
    if (condition) attributes += ", shape=ellipse";
    std::string style;
    if (fills.empty()) {
      style = "filled,dashed";
      attributes +=
          fmt::format(", fillcolor=\"{}\", fontcolor=\"#666666\", color=\"#999999\"", kNeverColour);
    } else if (fills.size() == 1) {
      style = "filled";
      attributes += fmt::format(", fillcolor=\"{}\"", fills.front());
    } else {
      style = condition ? "wedged" : "striped";
      std::string colours;
      for (const char* fill : fills) {
        if (!colours.empty()) colours += ':';
        colours += fill;
      }
      attributes += fmt::format(", fillcolor=\"{}\"", colours);
    }
    if (static_cast<int32_t>(i) == failing)
      attributes += fmt::format(", color=\"{}\", penwidth=3", kFailingColour);
    else if (on_path[i])
      attributes += fmt::format(", color=\"{}\", penwidth=2.5", kPathColour);
    attributes += ", style=\"" + style + "\"";
    std::string tooltip = fmt::format("{}\n{}", sim::place_of(info),
                                      returned.empty() ? "never ticked" : "returned " + returned);
    if (static_cast<int32_t>(i) == failing) tooltip += "\n" + shorten_text(reason, 2000);
    attributes += ", tooltip=\"" + dot_quote(tooltip) + "\"";
    out += indent_of(open.size()) + fmt::format("n{} [{}];\n", i, attributes);
    if (clusters && info.type == "SubTree" && end[i] > static_cast<int32_t>(i) + 1) {
      const std::string& id = tree.info[i + 1].tree_id;
      out += indent_of(open.size()) +
             fmt::format(
                 "subgraph cluster_{} {{\n{}label=\"{}\"; style=\"rounded,dashed\"; "
                 "color=\"#888888\"; fontsize=10;\n",
                 i, indent_of(open.size() + 1), dot_quote(id));
      open.push_back(end[i]);
    }
  }
  while (!open.empty()) {
    open.pop_back();
    out += indent_of(open.size()) + "}\n";
  }
  for (std::size_t i = 0; i < n; ++i) {
    const sim::CompiledNode& node = tree.nodes[i];
    for (int32_t k = 0; k < node.child_count; ++k) {
      const int32_t child = tree.child_nodes[node.children_begin + k];
      out += fmt::format("  n{} -> n{}", i, child);
      if (on_path[i] && on_path[child])
        out += fmt::format(" [color=\"{}\", penwidth=2.5]", kPathColour);
      out += ";\n";
    }
  }
  out += "}\n";
  return out;
}

namespace {

// What a finding may be drawn on: a node's start tag, or a place that is no node (a tree's or a
// model's element), ordered by where they begin.
struct Anchor {
  std::string file;
  int line = 0;
  int column = 0;
  std::string node;  // the DOT id; empty: not a node
};

std::string node_text(const tree::Node& node) {
  if (!node.code_text.empty()) return shorten_text(node.code_text, 48);
  if (node.category == tree::CategoryTag::subtree || !node.subtree_id.empty()) {
    std::string text = "SubTree " + shorten_text(node.subtree_id, 40);
    if (!node.name.empty()) text = shorten_text(node.name, 48) + "\n" + text;
    return text;
  }
  if (!node.name.empty() && node.name != node.type)
    return shorten_text(node.name, 48) + "\n" + shorten_text(node.type, 48);
  return shorten_text(node.type, 48);
}

const char* severity_colour(Severity severity) {
  switch (severity) {
    case Severity::error:
      return kErrorColour;
    case Severity::warning:
      return kWarningColour;
    case Severity::note:
      return kNoteColour;
  }
  return kNoteColour;
}

const char* severity_border(Severity severity) {
  switch (severity) {
    case Severity::error:
      return kFailingColour;
    case Severity::warning:
      return "#b07800";
    case Severity::note:
      return "#2060c0";
  }
  return kFailingColour;
}

std::string finding_line(const Diagnostic& d) {
  return fmt::format("{}[{}]: {}", to_string(d.severity), d.rule_id, d.message);
}

}  // namespace

std::string findings_dot(const tree::TreeDocument& document,
                         const std::vector<Diagnostic>& findings, const PictureOptions& options) {
  // The trees in drawing order: the main tree, then the others as the document lists them.
  std::vector<const tree::BehaviorTree*> trees;
  const tree::BehaviorTree* main = document.find_tree(document.main_tree);
  if (main) trees.push_back(main);
  for (const tree::BehaviorTree& t : document.trees)
    if (&t != main) trees.push_back(&t);

  // Every node in pre-order, with its DOT id and parent.
  struct Drawn {
    const tree::Node* node;
    std::string id;
    std::string parent;
    std::size_t tree;
  };
  std::vector<Drawn> drawn;
  std::vector<Anchor> anchors;
  std::map<std::string, std::string> roots;  // tree ID -> its root's DOT id
  for (std::size_t t = 0; t < trees.size(); ++t) {
    std::vector<std::pair<const tree::Node*, std::string>> stack{{&trees[t]->root, ""}};
    std::size_t count = 0;
    while (!stack.empty()) {
      auto [node, parent] = stack.back();
      stack.pop_back();
      std::string id = fmt::format("t{}_{}", t, count++);
      drawn.push_back({node, id, parent, t});
      anchors.push_back({node->where.file, node->where.line, node->where.column, id});
      for (std::size_t k = node->children.size(); k-- > 0;)
        stack.emplace_back(&node->children[k], id);
    }
    roots.emplace(trees[t]->id, drawn[drawn.size() - count].id);
    anchors.push_back({trees[t]->where.file, trees[t]->where.line, trees[t]->where.column, ""});
  }
  for (const tree::NodeModel& model : document.models)
    anchors.push_back({model.where.file, model.where.line, model.where.column, ""});
  anchors.push_back({document.where.file, document.where.line, document.where.column, ""});
  std::sort(anchors.begin(), anchors.end(), [](const Anchor& a, const Anchor& b) {
    return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
  });

  std::map<std::string, std::vector<const Diagnostic*>> marked;  // DOT id -> its findings
  std::vector<const Diagnostic*> elsewhere;
  const std::vector<Diagnostic> sorted = sorted_findings(findings);
  for (const Diagnostic& d : sorted) {
    // The last anchor at or before the finding, in its file (anchors are sorted).
    const Anchor* best = nullptr;
    if (d.begin.known()) {
      const auto after = std::upper_bound(
          anchors.begin(), anchors.end(), d.begin, [](const SourceLocation& at, const Anchor& a) {
            return std::tie(at.file, at.line, at.column) < std::tie(a.file, a.line, a.column);
          });
      if (after != anchors.begin() && std::prev(after)->file == d.begin.file)
        best = &*std::prev(after);
    }
    if (best && !best->node.empty())
      marked[best->node].push_back(&d);
    else
      elsewhere.push_back(&d);
  }

  std::string label = options.title;
  label += fmt::format("{}{} finding{}", label.empty() ? "" : "\n", sorted.size(),
                       sorted.size() == 1 ? "" : "s");
  if (!sorted.empty()) label += "; fill: error (red), warning (amber), note (blue)";
  for (std::size_t i = 0; i < elsewhere.size() && i < 10; ++i)
    label += "\n" + to_string(elsewhere[i]->begin) + ": " +
             shorten_text(finding_line(*elsewhere[i]), 100);
  if (elsewhere.size() > 10) label += fmt::format("\n... and {} more", elsewhere.size() - 10);
  std::string out;
  write_header(out, label);
  // Past kMaxPictureClusters trees, no clusters (Graphviz's layout of many takes minutes):
  // each tree's root names its tree instead.
  const bool clusters = trees.size() <= kMaxPictureClusters;
  for (std::size_t t = 0; t < trees.size(); ++t) {
    if (clusters)
      out += fmt::format(
          "  subgraph cluster_t{} {{\n    label=\"{}\"; style=\"rounded\"; color=\"#888888\"; "
          "fontsize=10;\n",
          t, dot_quote(shorten_text(trees[t]->id, 60)));
    for (const Drawn& d : drawn) {
      if (d.tree != t) continue;
      std::string text = node_text(*d.node);
      if (!clusters && d.parent.empty())
        text = "BehaviorTree " + shorten_text(trees[t]->id, 40) + "\n" + text;
      std::string attributes;
      const auto found = marked.find(d.id);
      if (found != marked.end()) {
        Severity worst = Severity::note;
        std::vector<std::string> rules;
        std::string tooltip;
        for (const Diagnostic* f : found->second) {
          worst = std::max(worst, f->severity);
          if (std::find(rules.begin(), rules.end(), f->rule_id) == rules.end())
            rules.push_back(f->rule_id);
          tooltip += (tooltip.empty() ? "" : "\n") + to_string(f->begin) + ": " + finding_line(*f);
        }
        std::string ids;
        for (const std::string& rule : rules)
          ids += (ids.empty() ? "" : " ") + rule;
        text += "\n" + wrapped(ids, 30, 3);
        attributes = fmt::format(", fillcolor=\"{}\", color=\"{}\", penwidth=2, tooltip=\"{}\"",
                                 severity_colour(worst), severity_border(worst),
                                 dot_quote(shorten_text(tooltip, 2000)));
      } else {
        attributes = ", tooltip=\"" + dot_quote(to_string(d.node->where)) + "\"";
      }
      if (d.node->category == tree::CategoryTag::condition) attributes += ", shape=ellipse";
      out += fmt::format("    {} [label=\"{}\"{}];\n", d.id, dot_quote(text), attributes);
    }
    if (clusters) out += "  }\n";
  }
  for (const Drawn& d : drawn) {
    if (!d.parent.empty()) out += fmt::format("  {} -> {};\n", d.parent, d.id);
    if (!d.node->subtree_id.empty())
      if (const auto root = roots.find(d.node->subtree_id); root != roots.end())
        out += fmt::format("  {} -> {} [style=dashed, constraint=false];\n", d.id, root->second);
  }
  out += "}\n";
  return out;
}

namespace {

// Graphviz's default ID discipline makes a name's ID the address of its interned copy, and
// orders subgraphs by ID: the clusters' order, and so the layout, would then depend on the heap.
// This discipline numbers names in the order they first appear instead (even IDs; anonymous
// objects, edges among them, get odd ones in creation order), so that the same DOT text always
// gives the same picture.
struct NameIds {
  std::map<std::string, IDTYPE, std::less<>> ids;
  std::vector<std::string> names;  // name of ID 2 * (index + 1)
  IDTYPE next_anonymous = 1;
};

void* open_name_ids(Agraph_t*, Agdisc_t*) {
  return new NameIds;
}

long map_name_id(void* state, int, char* name, IDTYPE* id, int create) {
  auto& ids = *static_cast<NameIds*>(state);
  if (!name) {
    *id = ids.next_anonymous;
    ids.next_anonymous += 2;
    return 1;
  }
  if (const auto found = ids.ids.find(std::string_view(name)); found != ids.ids.end()) {
    *id = found->second;
    return 1;
  }
  if (!create) return 0;
  ids.names.emplace_back(name);
  *id = static_cast<IDTYPE>(2 * ids.names.size());
  ids.ids.emplace(name, *id);
  return 1;
}

long alloc_name_id(void*, int, IDTYPE) {
  return 0;
}
void free_name_id(void*, int, IDTYPE) {}
char* print_name_id(void* state, int, IDTYPE id) {
  auto& ids = *static_cast<NameIds*>(state);
  if (id % 2 != 0 || id == 0 || id / 2 > ids.names.size()) return nullptr;
  return ids.names[id / 2 - 1].data();
}
void close_name_ids(void* state) {
  delete static_cast<NameIds*>(state);
}
void register_name_id(void*, int, void*) {}

Agiddisc_t name_id_discipline = {open_name_ids, map_name_id,    alloc_name_id,   free_name_id,
                                 print_name_id, close_name_ids, register_name_id};

// Graphviz's context with two plugins, the `dot` layout and the core renderers (SVG among
// them), and nothing else. gvContext() would load every installed plugin, and with the pango
// plugin, text is measured with the machine's fonts (through fontconfig, which also leaves
// allocations behind at exit); without it Graphviz estimates text widths from its own tables,
// so a picture is the same on every machine with this Graphviz. The plugins are opened from
// Graphviz's plugin folder (BTCHECK_GRAPHVIZ_PLUGIN_DIR, from pkg-config).
GVC_t* graphviz_context() {
  static GVC_t* const context = [] {
    static lt_symlist_t builtins[3] = {};
    const std::pair<const char*, const char*> plugins[] = {
        {"libgvplugin_dot_layout.so.6", "gvplugin_dot_layout_LTX_library"},
        {"libgvplugin_core.so.6", "gvplugin_core_LTX_library"}};
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string path = std::string(BTCHECK_GRAPHVIZ_PLUGIN_DIR) + "/" + plugins[i].first;
      void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      void* symbol = library ? dlsym(library, plugins[i].second) : nullptr;
      if (!symbol) {
        const char* why = dlerror();
        throw InputError({"<picture>", 0, 0},
                         fmt::format("cannot load Graphviz's plugin `{}`: {}", path,
                                     why ? why : "no such symbol"),
                         "install Debian's libgvc6 (libgraphviz-dev)");
      }
      builtins[i] = {plugins[i].second, symbol};
    }
    return gvContextPlugins(builtins, 0);
  }();
  return context;
}

std::mutex graphviz_mutex;
std::string* graphviz_messages = nullptr;  // under graphviz_mutex

int collect_graphviz_message(char* message) {
  if (graphviz_messages && message) *graphviz_messages += message;
  return 0;
}

}  // namespace

std::string dot_to_svg(const std::string& dot) {
  const std::lock_guard<std::mutex> lock(graphviz_mutex);
  GVC_t* const context = graphviz_context();
  std::string messages;
  graphviz_messages = &messages;
  agseterr(AGERR);
  agseterrf(collect_graphviz_message);
  struct Reset {
    ~Reset() { graphviz_messages = nullptr; }
  } reset;
  const auto fail = [&](const std::string& what) {
    std::string text = messages;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      text.pop_back();
    throw InputError({"<picture>", 0, 0}, what + (text.empty() ? std::string() : ": " + text));
  };
  Agdisc_t discipline = {&AgMemDisc, &name_id_discipline, &AgIoDisc};
  Agraph_t* graph = nullptr;
  if (FILE* text = fmemopen(const_cast<char*>(dot.data()), dot.size(), "r")) {
    graph = agread(text, &discipline);
    std::fclose(text);
  }
  if (!graph) fail("Graphviz could not read the picture's DOT text");
  const int nodes = agnnodes(graph);
  if (nodes < 0 || static_cast<std::size_t>(nodes) > kMaxPictureNodes) {
    agclose(graph);
    throw InputError({"<picture>", 0, 0},
                     fmt::format("the tree has {} nodes, too many to draw (at most {})", nodes,
                                 kMaxPictureNodes),
                     "write its DOT text with --dot and lay it out yourself (dot -Tsvg)");
  }
  if (gvLayout(context, graph, "dot") != 0) {
    agclose(graph);
    fail("Graphviz could not lay the picture out");
  }
  char* data = nullptr;
  unsigned int length = 0;
  const int rendered = gvRenderData(context, graph, "svg", &data, &length);
  std::string svg = rendered == 0 && data ? std::string(data, length) : std::string();
  if (data) gvFreeRenderData(data);
  gvFreeLayout(context, graph);
  agclose(graph);
  if (rendered != 0) fail("Graphviz could not draw the picture as SVG");
  return svg;
}

}  // namespace btcheck::report
