#include "planning/search_tree.h"

#include "core/escape.h"

#include <iomanip>
#include <set>
#include <sstream>

namespace apart {

size_t SearchTree::add(size_t parent, const std::string& what, double cost, bool pruned) {
  if (parent == kNone || nodes_.size() >= limit_) {
    ++dropped_;
    return kNone;
  }
  nodes_.push_back({parent, what, cost, pruned, false});
  return nodes_.size() - 1;
}

void SearchTree::mark_solution(size_t node) {
  if (node == kNone) return;
  nodes_[node].solution = true;
  best_ = node;
}

void SearchTree::write_dot(std::ostream& out) const {
  std::set<size_t> best_path;
  for (size_t n = best_; n != kNone; n = nodes_[n].parent) best_path.insert(n);
  out << "digraph search_tree {\n  node [shape=box, style=rounded, fontname=\"Helvetica\", fontsize=10];\n";
  out << "  label=\"search tree: " << nodes_.size() << " nodes drawn"
      << (dropped_ ? ", " + std::to_string(dropped_) + " more not drawn" : std::string()) << "\";\n";
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    std::ostringstream label;
    if (i == 0) label << "start";
    else label << dot_string(n.what) << "\\n" << std::fixed << std::setprecision(3) << n.cost;  // names are data
    std::string colour = best_path.count(i) ? "darkgreen" : n.solution ? "blue" : n.pruned ? "red" : "black";
    out << "  n" << i << " [label=\"" << label.str() << "\", color=" << colour
        << (best_path.count(i) || n.solution ? ", penwidth=2" : "") << "];\n";
    if (i > 0) out << "  n" << n.parent << " -> n" << i << " [color=" << colour << "];\n";
  }
  out << "}\n";
}

}  // namespace apart
