#pragma once
// The size of a parsed YAML document, bounded before anything walks it.
//
// yaml-cpp resolves an alias to the anchored node itself, so a parsed document is a graph, not a
// tree: a few lines of aliases of lists of aliases name 10^9 nodes ("billion laughs"), and an anchor
// used inside its own node makes a cycle. Every reader that walks the document (the UTF-8 check, the
// field reader, the key listing) would then run for minutes or overflow the stack. One bounded walk
// right after parsing refuses both, naming the file and the line, in well under a second.

#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

namespace ridersim::yaml {

/// Most nodes a document may name with its aliases expanded. The largest legal inputs are ground
/// profiles: 250 000 stations of two numbers are about 0.75 million nodes.
constexpr std::size_t kMaxExpandedNodes = 4'000'000;
/// Deepest nesting of maps and lists. The deepest shipped file nests 6 levels.
constexpr int kMaxDepth = 64;

/// Throws InputError naming `file` (and the line) when `root` names more than kMaxExpandedNodes nodes,
/// nests deeper than kMaxDepth, or holds a node that contains itself (an anchor used inside itself).
void checkBounds(const YAML::Node& root, const std::string& file);

}  // namespace ridersim::yaml
