// Pictures of trees (docs/pictures.md): a simulated tree coloured by coverage with the worst
// counterexample's path highlighted, and a tree file with lint findings marked on its nodes.
// btcheck writes the Graphviz DOT text itself; dot_to_svg() lays it out and draws it with
// Graphviz's libgvc in this process. Both are deterministic: the same input gives the same
// bytes (for one Graphviz version).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"

namespace btcheck::report {

struct PictureOptions {
  std::string title;  // the graph's label (the tree file, as given); empty: none
};

// The compiled tree (SubTrees expanded, each instance a cluster labelled by its tree ID), each
// node filled by the statuses it returned in some run (one stripe per status; never ticked:
// grey and dashed). The first counterexample's path (every node its trace ticked) is drawn in
// bold blue, and its failing node has a red border and the reason in its label.
std::string simulation_dot(const sim::CompiledTree& tree, const sim::SimulationResult& result,
                           const PictureOptions& options = {});

// Every tree of `document` (the main tree first), each a cluster labelled by its ID; a SubTree
// node points, dashed, at its tree's root. A finding is marked on the node whose element it is
// in: filled by its worst severity, the rule ids in its label, the messages in its tooltip.
// Findings in no node's element are listed in the graph's label.
std::string findings_dot(const tree::TreeDocument& document,
                         const std::vector<Diagnostic>& findings,
                         const PictureOptions& options = {});

// Trees over this many nodes are refused by dot_to_svg (a layout would take minutes); their
// DOT text can still be written.
inline constexpr std::size_t kMaxPictureNodes = 3000;
// Pictures with more SubTree instances (simulate) or trees (lint) than this are drawn without
// clusters: Graphviz lays out 250 clusters in 0.2 s, 700 in 11 s, 990 in 33 s of CPU.
inline constexpr std::size_t kMaxPictureClusters = 250;

// Lays `dot` out with Graphviz's dot layout and renders it as SVG (libgvc, in-process; calls
// are serialised, since Graphviz is not thread-safe). Throws InputError when Graphviz refuses
// the text or the graph has more than kMaxPictureNodes nodes.
std::string dot_to_svg(const std::string& dot);

// `text` as the inside of a DOT double-quoted string: `"` and `\` escaped, `&` written as the
// entity `&amp;` (Graphviz reads entities in labels), line breaks as `\n`, other control
// characters and invalid UTF-8 replaced, so that any name a tree holds is drawn as written.
std::string dot_quote(std::string_view text);

// `text` cut to `width` characters (code points) with an ellipsis when cut, never inside a
// UTF-8 sequence.
std::string shorten_text(std::string_view text, std::size_t width);

// `text` for XML and HTML text and attribute values: & < > " ' escaped, control characters
// other than tab and newline and invalid UTF-8 replaced by U+FFFD.
std::string xml_escape(std::string_view text);

}  // namespace btcheck::report
