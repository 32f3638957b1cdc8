// The XML tree reader in every dialect (BehaviorTree.CPP 4 and 3, BeSimulator): parse_tree_string,
// then, when it parsed, write_tree_xml in a dialect, a second reading of what was written (which
// must succeed) and a second writing (which must give the same text).
//
// The first byte picks the options: bit 0 lenient reading (the verifier's), bits 1-2 the
// dialect written back (v4, v3, BeSimulator). The rest is the file. The dialect read is detected
// from the text, as for any file; the seeds hold all three.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "btcheck/tree/tree.hpp"
#include "fuzz_support.hpp"

using namespace btcheck;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string text = fuzz::text_of(data + 1, size - 1);
  tree::ReadOptions options;
  options.lenient = (mode & 1) != 0;
  options.keep_texts = true;
  static const tree::Dialect kDialects[] = {tree::Dialect::btcpp_v4, tree::Dialect::btcpp_v3,
                                            tree::Dialect::besimulator, tree::Dialect::btcpp_v4};
  const tree::Dialect write_as = kDialects[(mode >> 1) & 3];
  // A folder that does not exist: an <include> is read from disk and refused as missing.
  const std::string file = "/nonexistent-btcheck-fuzz/tree.xml";
  tree::TreeDocument document;
  if (!fuzz::expect_input_error([&] { document = tree::parse_tree_string(text, file, options); }))
    return 0;
  std::uint64_t largest = 0;
  for (const tree::BehaviorTree& t : document.trees)
    largest = std::max(largest, tree::expanded_size(document, t).nodes);
  // BeSimulator's dialect inlines every SubTree: a SubTree diamond chain of a few KB writes up to
  // the writer's limit (2^20 nodes, tens of MB), seconds a run with the sanitizers and no finding.
  if (write_as == tree::Dialect::besimulator && largest > (std::uint64_t{1} << 16)) return 0;
  std::string written;
  if (!fuzz::expect_input_error([&] { written = tree::write_tree_xml(document, write_as); }))
    return 0;
  // What btcheck writes it reads back (an InputError there is a finding), and writing that again
  // gives the same text.
  tree::ReadOptions again;
  again.lenient = options.lenient;
  tree::TreeDocument back;
  try {
    back = tree::parse_tree_string(written, "written.xml", again);
  } catch (const InputError& e) {
    fuzz::finding("write_tree_xml wrote what does not read back: " + to_string(e.where()) + ": " +
                  e.message() + "\n" + written);
  }
  std::string rewritten;
  if (!fuzz::expect_input_error([&] { rewritten = tree::write_tree_xml(back, write_as); }))
    fuzz::finding("write_tree_xml refused what it wrote:\n" + written);
  if (rewritten != written)
    fuzz::finding("writing a tree read back from write_tree_xml changed it:\n" + written +
                  "\n---\n" + rewritten);
  return 0;
}
