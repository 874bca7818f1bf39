#include "core/yaml_bounds.h"

#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"

namespace ridersim::yaml {
namespace {

[[noreturn]] void refuse(const std::string& file, const YAML::Node& at, const std::string& message) {
  Diagnostic d;
  d.file = file;
  const YAML::Mark mark = at.Mark();
  if (mark.line >= 0) {
    d.line = mark.line + 1;
    d.column = mark.column + 1;
  }
  d.message = message;
  throw InputError({d});
}

/// Depth-first over the graph, counting every node as often as aliases reach it; `path` holds the
/// ancestors of the node being visited, so that a node met again among them is a cycle.
class BoundedWalk {
 public:
  explicit BoundedWalk(const std::string& file) : file_(file) {}

  void visit(const YAML::Node& node) {
    if (++count_ > kMaxExpandedNodes)
      refuse(file_, node,
             fmt::format("the document names more than {} values once its aliases (*name) are expanded: "
                         "aliases of lists of aliases multiply; write the values out, or use fewer levels",
                         kMaxExpandedNodes));
    if (!node.IsMap() && !node.IsSequence()) return;
    for (const YAML::Node& ancestor : path_)
      if (ancestor.is(node))
        refuse(file_, ancestor, "an anchor (&name) is used inside its own value (*name): the value would contain itself");
    if (static_cast<int>(path_.size()) >= kMaxDepth)
      refuse(file_, node, fmt::format("maps and lists nest more than {} levels deep here", kMaxDepth));
    path_.push_back(node);
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (node.IsMap()) {
        visit(it->first);
        visit(it->second);
      } else {
        visit(*it);
      }
    }
    path_.pop_back();
  }

 private:
  const std::string& file_;
  std::vector<YAML::Node> path_;
  std::size_t count_ = 0;
};

}  // namespace

void checkBounds(const YAML::Node& root, const std::string& file) { BoundedWalk(file).visit(root); }

}  // namespace ridersim::yaml
