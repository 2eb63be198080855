/// Folding edits into nodes and placing the nodes (history_tree.h).
#include "app/history_tree.h"

namespace neatfx::app {

std::vector<TreeNode> history_tree(std::span<const iec::HistoryEntry> entries) {
    std::vector<TreeNode> rows;
    std::vector<int> row_of(entries.size(), -1);  // generation -> the row of its node
    const auto in_range = [&](int i) { return i >= 0 && static_cast<size_t>(i) < entries.size(); };
    for (const iec::HistoryEntry& e : entries) {
        if (!in_range(e.index)) continue;
        if (e.node != e.index && in_range(e.node) && row_of[static_cast<size_t>(e.node)] >= 0) {
            TreeNode& n = rows[static_cast<size_t>(row_of[static_cast<size_t>(e.node)])];
            n.edits.push_back(e.index);
            n.latest = e.index;
            row_of[static_cast<size_t>(e.index)] = row_of[static_cast<size_t>(e.node)];
            continue;
        }
        TreeNode n;
        n.generation = n.latest = e.index;
        n.parent_row = in_range(e.parent) ? row_of[static_cast<size_t>(e.parent)] : -1;
        if (n.parent_row >= 0) {
            TreeNode& p = rows[static_cast<size_t>(n.parent_row)];
            n.level = p.level + (p.children == 0 ? 0 : 1);
            ++p.children;
        }
        row_of[static_cast<size_t>(e.index)] = static_cast<int>(rows.size());
        rows.push_back(std::move(n));
    }
    for (const iec::HistoryEntry& e : entries) {
        if (!e.current || !in_range(e.index)) continue;
        int r = row_of[static_cast<size_t>(e.index)];
        if (r >= 0) rows[static_cast<size_t>(r)].current = true;
        for (; r >= 0; r = rows[static_cast<size_t>(r)].parent_row) rows[static_cast<size_t>(r)].on_current_path = true;
    }
    return rows;
}

}  // namespace neatfx::app
