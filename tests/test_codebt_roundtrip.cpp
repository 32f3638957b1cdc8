// Round trips between Code-BT code and trees:
//   code -> tree -> code -> tree gives the same tree (every clean fixture);
//   tree -> code -> tree gives the same tree, up to what the writer must do to express it in
//   Code-BT style (a composite before the last child becomes a function of its own, which
//   comes back as a SubTree: it is inlined again before comparing) — for random trees
//   (rapidcheck) and for every real tree made only of Sequence, Fallback, leaves and SubTrees
//   (BehaviorTree.CPP's examples, Nav2's trees, BTGenBot's 594 LLM-written trees).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "btcheck/codebt/code_writer.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/tree/tree.hpp"
#include "codebt_test_support.hpp"
#include "shared_fixtures.hpp"

namespace btcheck::codebt {
namespace {

namespace fs = std::filesystem;
using testing::check_code;
using testing::Checked;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool is_composite(const tree::Node& node) {
  return node.category == tree::CategoryTag::none &&
         (node.type == "Sequence" || node.type == "Fallback");
}

// A canonical text of what a tree does: composites flattened (Sequence in Sequence) and
// one-child composites replaced by the child; SubTrees not in `keep` inlined; leaves by type
// and ports (the category tag is left out: a compact-form leaf has none).
std::string canonical(const tree::Node& node, const tree::TreeDocument& document,
                      const std::set<std::string>& keep, int depth = 0) {
  if (depth > 200) return "<too deep>";
  if (node.category == tree::CategoryTag::subtree) {
    if (keep.count(node.subtree_id) != 0) return "SubTree(" + node.subtree_id + ")";
    const tree::BehaviorTree* inlined = document.find_tree(node.subtree_id);
    return inlined == nullptr ? "<missing " + node.subtree_id + ">"
                              : canonical(inlined->root, document, keep, depth + 1);
  }
  if (!is_composite(node)) {
    std::vector<std::string> ports;  // in name order: the writer orders them by parameter
    for (const auto& port : node.ports)
      ports.push_back(port.name + "=" + port.value + ",");
    std::sort(ports.begin(), ports.end());
    std::string out = node.type + "(";
    for (const auto& port : ports)
      out += port;
    return out + ")";
  }
  // Flatten children of the same kind (also through inlined SubTrees).
  std::vector<std::string> parts;
  const std::string prefix = node.type + "[";
  for (const auto& child : node.children) {
    std::string text = canonical(child, document, keep, depth + 1);
    if (text.rfind(prefix, 0) == 0) {
      // "Sequence[a|b]" inside a Sequence: splice a and b in.
      const std::string inner = text.substr(prefix.size(), text.size() - prefix.size() - 1);
      std::size_t level = 0, start = 0;
      for (std::size_t i = 0; i <= inner.size(); ++i) {
        if (i == inner.size() || (inner[i] == '|' && level == 0)) {
          parts.push_back(inner.substr(start, i - start));
          start = i + 1;
        } else if (inner[i] == '[' || inner[i] == '(') {
          ++level;
        } else if (inner[i] == ']' || inner[i] == ')') {
          --level;
        }
      }
    } else {
      parts.push_back(std::move(text));
    }
  }
  if (parts.size() == 1) return parts[0];
  std::string out = prefix;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i ? "|" : "") + parts[i];
  return out + "]";
}

std::string canonical_main(const tree::TreeDocument& document, const std::set<std::string>& keep) {
  const tree::BehaviorTree* main = document.find_tree(document.main_tree);
  return main == nullptr ? "<no main>" : canonical(main->root, document, keep);
}

std::set<std::string> tree_ids(const tree::TreeDocument& document) {
  std::set<std::string> ids;
  for (const auto& t : document.trees)
    ids.insert(t.id);
  return ids;
}

std::string without_docstrings(const std::string& code) {
  std::string out;
  std::istringstream lines(code);
  for (std::string line; std::getline(lines, line);)
    if (line.find("\"\"\"") == std::string::npos) out += line + "\n";
  return out;
}

// Writes `document` as code, checks the code and converts it back. Expects no error.
std::optional<tree::TreeDocument> through_code(const tree::TreeDocument& document,
                                               const domain::Domain& domain, std::string* code) {
  *code = write_code(document, &domain);
  const Checked checked = check_code(std::vector<std::string>{*code}, {}, domain);
  for (const auto& finding : checked.findings)
    EXPECT_TRUE(finding.severity != Severity::error || finding.rule_id == "CB024")
        << finding.rule_id << " at line " << finding.begin.line << ": " << finding.message << "\n"
        << *code;
  return checked.tree;
}

TEST(CodeBtRoundTrip, CodeToTreeToCodeToTreeIsStable) {
  std::vector<fs::path> files;
  for (const char* dir :
       {"/fixtures/codebt/clean", "/fixtures/codebt/sessions", "/fixtures/codebt/serve"})
    for (const auto& entry :
         fs::recursive_directory_iterator(BTCHECK_SOURCE_DIR + std::string(dir)))
      if (entry.path().extension() == ".py") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 6u);
  int compared = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    ProgramOptions options;
    options.allow_and_or = true;
    const Checked first = check_code(std::vector<std::string>{read_file(file)}, options);
    if (!first.tree) continue;  // a later round alone (calls into its context)
    std::string code;
    const std::optional<tree::TreeDocument> second =
        through_code(*first.tree, testing::serve_domain(), &code);
    ASSERT_TRUE(second.has_value()) << code;
    EXPECT_EQ(canonical_main(*second, tree_ids(*first.tree)),
              canonical_main(*first.tree, tree_ids(*first.tree)))
        << code;
    // Writing the converted code again gives the same code (docstrings aside: a tree keeps
    // none, so the writer makes them up): the writer is a fixed point.
    std::string again;
    ASSERT_TRUE(through_code(*second, testing::serve_domain(), &again).has_value());
    EXPECT_EQ(without_docstrings(again), without_docstrings(code));
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

// --- random trees --------------------------------------------------------------------------

domain::Domain random_tree_domain() {
  nlohmann::json json = {
      {"domain", "rt"},
      {"types", {{{"name", "thing"}}}},
      {"constants", {{{"name", "o0"}, {"type", "thing"}}, {{"name", "o1"}, {"type", "thing"}}}},
      {"predicates", {{{"name", "p"}, {"params", {{{"name", "x"}, {"type", "thing"}}}}}}}};
  const nlohmann::json param = {{{"name", "x"}, {"type", "thing"}}};
  for (int i = 0; i < 3; ++i) {
    json["conditions"].push_back(
        {{"name", "c" + std::to_string(i)}, {"params", param}, {"formula", "(p ?x)"}});
    json["actions"].push_back(
        {{"name", "a" + std::to_string(i)}, {"params", param}, {"effect", "(p ?x)"}});
  }
  json["actions"].push_back({{"name", "go"}, {"params", nlohmann::json::array()}});
  return domain::parse_domain_json(json.dump(), "random.json");
}

tree::Node random_leaf(int tree_index) {
  tree::Node leaf;
  const int kind = *rc::gen::inRange(0, tree_index > 0 ? 8 : 7);
  if (kind == 7) {
    leaf.tag = leaf.type = "SubTree";
    leaf.category = tree::CategoryTag::subtree;
    leaf.subtree_id = "T" + std::to_string(*rc::gen::inRange(0, tree_index));
    return leaf;
  }
  if (kind == 6) {
    leaf.type = "go";  // no parameters
  } else {
    leaf.type = (kind < 3 ? "c" : "a") + std::to_string(kind % 3);
    leaf.ports.push_back({"x", *rc::gen::element<std::string>("o0", "o1"), {}});
  }
  leaf.tag = leaf.type;
  return leaf;
}

tree::Node random_node(int depth, int tree_index) {
  if (depth == 0 || *rc::gen::inRange(0, 3) == 0) return random_leaf(tree_index);
  tree::Node node;
  node.tag = node.type = *rc::gen::element<std::string>("Sequence", "Fallback");
  const int children = *rc::gen::inRange(1, 5);
  for (int i = 0; i < children; ++i)
    node.children.push_back(random_node(depth - 1, tree_index));
  return node;
}

TEST(CodeBtRoundTrip, RandomTreesSurviveCodeAndBack) {
  const domain::Domain domain = random_tree_domain();
  const bool ok = rc::check("tree -> code -> tree keeps what the tree does", [&] {
    tree::TreeDocument document;
    const int trees = *rc::gen::inRange(1, 4);
    for (int t = 0; t < trees; ++t) {
      tree::BehaviorTree bt;
      bt.id = "T" + std::to_string(t);
      bt.root = random_node(4, t);
      document.trees.push_back(std::move(bt));
    }
    document.main_tree = document.trees.back().id;
    std::string code;
    const std::optional<tree::TreeDocument> back = through_code(document, domain, &code);
    RC_ASSERT(back.has_value());
    RC_ASSERT(canonical_main(*back, tree_ids(document)) ==
              canonical_main(document, tree_ids(document)));
  });
  EXPECT_TRUE(ok);
}

// --- real trees ----------------------------------------------------------------------------

bool is_plain_identifier(const std::string& name) {
  static const std::set<std::string> reserved{
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield",    "print"};
  if (name.empty() || reserved.count(name) != 0) return false;
  if (std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// The leaves of a Code-BT-expressible document, as an API library; false when the document
// uses anything the Code-BT style cannot express (other nodes, blackboard values, names that
// are not Python names, SubTree remapping).
bool synthesize_domain(const tree::TreeDocument& document, domain::Domain& domain) {
  std::map<std::string, std::vector<std::string>> leaves;  // type -> port names
  std::map<std::string, bool> is_condition;
  const std::set<std::string> trees = tree_ids(document);
  bool ok = true;
  std::function<void(const tree::Node&)> visit = [&](const tree::Node& node) {
    if (!ok) return;
    if (node.category == tree::CategoryTag::subtree) {
      ok = node.ports.empty() && trees.count(node.subtree_id) != 0 &&
           is_plain_identifier(node.subtree_id);
      return;
    }
    if (is_composite(node)) {
      ok = !node.children.empty() && node.ports.empty();  // a `name` is dropped: code has none
      for (const auto& child : node.children)
        visit(child);
      return;
    }
    if (!node.children.empty() || !is_plain_identifier(node.type) || trees.count(node.type) ||
        node.type == "AlwaysSuccess" || node.type == "AlwaysFailure") {
      ok = false;
      return;
    }
    std::vector<std::string> ports;
    for (const auto& port : node.ports) {
      if (port.value.find('{') != std::string::npos || port.name.rfind('_', 0) == 0) ok = false;
      ports.push_back(port.name);
    }
    std::sort(ports.begin(), ports.end());
    const auto [it, inserted] = leaves.emplace(node.type, ports);
    if (!inserted && it->second != ports) ok = false;  // the same API with other ports
    is_condition[node.type] = node.category == tree::CategoryTag::condition;
  };
  for (const auto& t : document.trees)
    visit(t.root);
  if (!ok || document.find_tree(document.main_tree) == nullptr) return false;
  domain.name = "synthesized";
  for (const auto& [type, ports] : leaves) {
    std::vector<domain::Parameter> params;
    for (const auto& p : ports) {
      if (!is_plain_identifier(p)) return false;
      params.push_back({p, "object", {}});
    }
    if (is_condition[type])
      domain.conditions.push_back({type, "", params, domain::Formula::truth(), {}});
    else {
      domain::Action action;
      action.name = type;
      action.params = params;
      domain.actions.push_back(std::move(action));
    }
  }
  return true;
}

// Round-trips every expressible tree; returns how many there were.
int round_trip_documents(const std::vector<std::pair<std::string, std::string>>& sources) {
  int expressible = 0;
  for (const auto& [name, xml] : sources) {
    tree::TreeDocument document;
    try {
      document = tree::parse_tree_string(xml, name);
    } catch (const InputError&) {
      continue;  // not well-formed: the reader's tests cover these
    }
    domain::Domain domain;
    if (!synthesize_domain(document, domain)) continue;
    SCOPED_TRACE(name);
    ++expressible;
    std::string code;
    const std::optional<tree::TreeDocument> back = through_code(document, domain, &code);
    if (!back) {
      ADD_FAILURE() << "no tree back from\n" << code;
      continue;
    }
    EXPECT_EQ(canonical_main(*back, tree_ids(document)),
              canonical_main(document, tree_ids(document)))
        << code;
  }
  return expressible;
}

std::vector<std::pair<std::string, std::string>> xml_files_in(
    const std::vector<std::string>& dirs) {
  std::vector<std::pair<std::string, std::string>> sources;
  for (const std::string& dir : dirs)
    for (const auto& entry : fs::recursive_directory_iterator(dir))
      if (entry.is_regular_file() && entry.path().extension() == ".xml")
        sources.emplace_back(entry.path().string(), read_file(entry.path()));
  std::sort(sources.begin(), sources.end());
  return sources;
}

TEST(CodeBtRoundTrip, TheProjectsTreesMadeOfSequencesAndFallbacks) {
  // These are the fixtures made only of Sequence, Fallback, leaves and SubTrees
  // (fixtures/trees/besim_plain.xml is one since its condition's ignored `class` is no port).
  // (fixtures/verify/BT030_bad.xml is not: its unsimulated node is a SkipUnlessUpdated, no leaf.)
  EXPECT_EQ(round_trip_documents(xml_files_in({std::string(BTCHECK_SOURCE_DIR) + "/fixtures"})),
            20);
}

TEST(CodeBtRoundTrip, RealTreesMadeOfSequencesAndFallbacks) {
  BTCHECK_REQUIRE_SHARED();
  // BehaviorTree.CPP and Nav2 trees all use decorators, other controls or `{key}` ports: none is
  // made only of Sequence, Fallback, leaves and SubTrees (the walk still reads every one).
  EXPECT_EQ(
      round_trip_documents(xml_files_in({::btcheck::testing::shared_external("behaviortree_cpp"),
                                         ::btcheck::testing::shared_external("nav2")})),
      0);
}

TEST(CodeBtRoundTrip, BtGenBotTreesMadeOfSequencesAndFallbacks) {
  BTCHECK_REQUIRE_SHARED();
  const std::string path = ::btcheck::testing::shared_external("btgenbot/dataset/bt_dataset.json");
  std::ifstream in(path);
  const auto records = nlohmann::json::parse(in);
  std::vector<std::pair<std::string, std::string>> sources;
  for (std::size_t i = 0; i < records.size(); ++i)
    sources.emplace_back("bt_dataset.json#" + std::to_string(i),
                         records[i]["output"].get<std::string>());
  const int expressible = round_trip_documents(sources);
  // Of the 594 records, these are well-formed and made only of Sequence, Fallback, leaves
  // and SubTrees with literal ports (the others use decorators, other controls, `{key}`
  // ports ...). Pinned, so a change in the reader or the writer is seen.
  EXPECT_EQ(expressible, 92);
}

}  // namespace
}  // namespace btcheck::codebt
