// The tree file `NAME.rrt` (docs/plan-format.md): the nodes a planner grew, with their parents,
// so that `cuik plot-tree` and the viewer can draw them. Text, one node per line:
//
//   CUIK-TREE 1
//   variables m name_1 ... name_m
//   nodes n
//   parent tree chart cost x_1 ... x_m      (n lines, node i on line i; parent -1 for roots)
//
// Coordinates are those of the planner (the simplified system), with 17 significant digits.
#pragma once

#include <string>
#include <vector>

#include "plan/search_tree.h"

namespace cuik::plan {

/// A tree with the names of its coordinates.
struct TreeFile {
  std::vector<std::string> variables;  ///< one name per coordinate
  SearchTree tree;                     ///< the nodes
};

/// The text of a tree file.
std::string TreeFileText(const SearchTree& tree, const std::vector<std::string>& variables);

/// Parses a tree file; throws InputError (file:line:column) on malformed input, a parent that
/// is not another node (RRT* rewiring may give a node a later parent), or a node with the wrong number of coordinates.
TreeFile ParseTreeFile(const std::string& text, const std::string& file);

}  // namespace cuik::plan
