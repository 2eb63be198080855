// The history panel's tree, as a pure function of the session's history list: one node per bred
// generation, with the edits made on it folded in, each node a row placed below its parent (a
// first child straight below, a later child one level in, as a branch), and the current path
// (the current node and its ancestors) marked.
#pragma once

#include <span>
#include <vector>

#include "iec/session.h"

namespace neatfx::app {

struct TreeNode {
    int generation = 0;      ///< the bred generation (HistoryEntry::node)
    int parent_row = -1;     ///< the row of the node it was bred from; -1 for a root
    int level = 0;           ///< branch depth: 0 for the main line, +1 for each later sibling
    std::vector<int> edits;  ///< the generations folded in (edits through edits only), in order
    int latest = 0;          ///< what a click goes to: the last of its edits, or itself
    int children = 0;        ///< nodes bred from it (or from one of its edits)
    bool on_current_path = false;  ///< it holds the current generation, or an ancestor of it
    bool current = false;          ///< it holds the current generation
};

/// The rows, in generation order (a parent row always comes before its children).
std::vector<TreeNode> history_tree(std::span<const iec::HistoryEntry> entries);

}  // namespace neatfx::app
