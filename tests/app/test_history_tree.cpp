/// app::history_tree: edits fold into their node, branches go one level in, the current path.
#include "app/history_tree.h"

#include <gtest/gtest.h>

namespace neatfx::app {
namespace {

iec::HistoryEntry entry(int index, int parent, int node, bool current = false) {
    iec::HistoryEntry e;
    e.index = index;
    e.parent = parent;
    e.node = node;
    e.current = current;
    return e;
}

TEST(HistoryTree, EditsFoldIntoTheirNodeAndBranchesGoOneLevelIn) {
    // 0 random; 1, 2 edits of 0 (in a row); 3 bred from edit 2; 4 bred from 0 (a branch);
    // 5 an edit of 3; 6 bred from 5, current.
    const std::vector<iec::HistoryEntry> list{entry(0, -1, 0), entry(1, 0, 0), entry(2, 1, 0), entry(3, 2, 3),
                                              entry(4, 0, 4), entry(5, 3, 3), entry(6, 5, 6, true)};
    const std::vector<TreeNode> rows = history_tree(list);
    ASSERT_EQ(rows.size(), 4u);  // nodes 0, 3, 4, 6
    EXPECT_EQ(rows[0].generation, 0);
    EXPECT_EQ(rows[0].edits, (std::vector<int>{1, 2}));
    EXPECT_EQ(rows[0].latest, 2);
    EXPECT_EQ(rows[0].children, 2);
    EXPECT_EQ(rows[1].generation, 3);
    EXPECT_EQ(rows[1].parent_row, 0);
    EXPECT_EQ(rows[1].level, 0);  // the first child continues the line
    EXPECT_EQ(rows[1].edits, (std::vector<int>{5}));
    EXPECT_EQ(rows[2].generation, 4);
    EXPECT_EQ(rows[2].parent_row, 0);
    EXPECT_EQ(rows[2].level, 1);  // a later child is a branch
    EXPECT_EQ(rows[2].latest, 4);
    EXPECT_EQ(rows[3].generation, 6);
    EXPECT_EQ(rows[3].parent_row, 1);
    EXPECT_TRUE(rows[3].current);
    EXPECT_TRUE(rows[3].on_current_path);
    EXPECT_TRUE(rows[1].on_current_path);
    EXPECT_TRUE(rows[0].on_current_path);
    EXPECT_FALSE(rows[2].on_current_path);  // the side branch
    EXPECT_FALSE(rows[0].current);
}

TEST(HistoryTree, TheCurrentGenerationMayBeAnEditInsideANode) {
    const std::vector<iec::HistoryEntry> list{entry(0, -1, 0), entry(1, 0, 1), entry(2, 1, 1, true), entry(3, 0, 3)};
    const std::vector<TreeNode> rows = history_tree(list);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_TRUE(rows[1].current);
    EXPECT_TRUE(rows[0].on_current_path);
    EXPECT_FALSE(rows[2].on_current_path);
    EXPECT_EQ(rows[2].level, 1);
}

TEST(HistoryTree, ABrokenListGivesRowsWithoutReadingOutside) {
    // A node index or parent out of range: the entry becomes a root of its own, never a crash.
    const std::vector<iec::HistoryEntry> list{entry(0, -1, 0), entry(1, 7, 9), entry(2, -3, 1)};
    const std::vector<TreeNode> rows = history_tree(list);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].parent_row, -1);
    EXPECT_EQ(rows[1].edits, (std::vector<int>{2}));
}

}  // namespace
}  // namespace neatfx::app
