// Tree -> code: writes a behaviour tree made of Sequence, Fallback, conditions, actions and
// SubTrees as Code-BT-style Python (`btcheck convert tree.xml --to python`), the inverse of
// the code -> tree converter (program.hpp). docs/codebt-tree-to-code.md has the decisions.
//
//   Sequence(c1, .., cn)  ->  if c1(..):  <Sequence(c2, .., cn)>  else: return False
//   Fallback(c1, .., cn)  ->  if not c1(..):  <Fallback(c2, .., cn)>  else: return True
//                             (an action c1: if c1(..): return True  else: <Fallback(c2..)>)
//   a leaf or SubTree L   ->  if L(..): return True  else: return False   (the last child)
//
// Each <BehaviorTree> becomes one `def` with a docstring; callees come before callers and the
// main tree is last. A composite child before the last one cannot be the test of an `if`: it
// is extracted into a function of its own, `<tree>_<n>`, written before the tree's function
// (it comes back as a SubTree). So is the rest of a chain nested deeper than Python allows.
#pragma once

#include <string>

#include "btcheck/domain/domain.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::codebt {

struct CodeWriterOptions {
  std::string main_tree;  // empty: the document's main tree, else its last tree
  // Indentation levels (of 4 spaces) before the rest of a long chain is extracted into a
  // function; CPython refuses more than 100 levels.
  int max_indent = 80;
};

// Writes `document` as Code-BT code: 4-space indentation, deterministic. With a `domain`, a
// leaf's kind and its arguments come from the API (positional string literals in the API's
// parameter order); without one, arguments are keyword arguments in port order.
// Throws InputError at the node's file:line:col for what Code-BT cannot express: other node
// kinds (decorators, other controls, built-in leaves), blackboard values (`{key}`), SubTree
// ports (remapping), pre/post-condition ports (`_skipIf` ...), SubTree recursion, an unknown
// SubTree ID, and with a domain an unknown API or a port that is not a parameter.
std::string write_code(const tree::TreeDocument& document, const domain::Domain* domain,
                       const CodeWriterOptions& options = {});

// A Python string literal for `value` (double quotes; backslash, quote and control characters
// escaped; other characters, non-ASCII included, as they are).
std::string python_string_literal(std::string_view value);

}  // namespace btcheck::codebt
