/// "Branch of": the nearest gallery ancestor through the session's lineage (app/gallery_links.h).
#include <gtest/gtest.h>

#include "app/gallery_links.h"

namespace neatfx::app {
namespace {

// A lineage: g opened from the gallery (G1); a and b its mutants; c a crossover of a and x (x a
// random effect); d a child of c; p published (P1) from b's line, e its child.
const LineageParents kParents = {
    {"a", {"g"}}, {"b", {"g"}}, {"c", {"x", "a"}}, {"d", {"c"}}, {"p", {"b"}}, {"e", {"p"}},
};

TEST(GalleryLinks, TheEffectItselfAndItsDescendantsFindTheGalleryEffect) {
    const GalleryIds ids = {{"g", "00000000000000a1"}};
    EXPECT_EQ(nearest_gallery_ancestor("g", kParents, ids), "00000000000000a1");
    EXPECT_EQ(nearest_gallery_ancestor("a", kParents, ids), "00000000000000a1");
    // Through a crossover's second parent, two generations up.
    EXPECT_EQ(nearest_gallery_ancestor("d", kParents, ids), "00000000000000a1");
}

TEST(GalleryLinks, TheNearestWinsOverAFartherOne) {
    const GalleryIds ids = {{"g", "00000000000000a1"}, {"p", "00000000000000b2"}};
    EXPECT_EQ(nearest_gallery_ancestor("e", kParents, ids), "00000000000000b2");
    EXPECT_EQ(nearest_gallery_ancestor("p", kParents, ids), "00000000000000b2");
    EXPECT_EQ(nearest_gallery_ancestor("b", kParents, ids), "00000000000000a1");
}

TEST(GalleryLinks, ACrossoversParentsAreSearchedBeforeTheirParents) {
    // c's parents x (published) and a (whose parent g is published): x is one step, g two.
    const GalleryIds ids = {{"g", "00000000000000a1"}, {"x", "00000000000000c3"}};
    EXPECT_EQ(nearest_gallery_ancestor("c", kParents, ids), "00000000000000c3");
}

TEST(GalleryLinks, NoneWithoutAGalleryAncestorAndACycleEnds) {
    const GalleryIds ids = {{"p", "00000000000000b2"}};
    EXPECT_EQ(nearest_gallery_ancestor("d", kParents, ids), "");     // d's line never meets p
    EXPECT_EQ(nearest_gallery_ancestor("zz", kParents, ids), "");    // an id the session lacks
    EXPECT_EQ(nearest_gallery_ancestor("", kParents, ids), "");
    EXPECT_EQ(nearest_gallery_ancestor("e", kParents, {}), "");
    const LineageParents cycle = {{"u", {"v"}}, {"v", {"u"}}};
    EXPECT_EQ(nearest_gallery_ancestor("u", cycle, ids), "");
}

TEST(GalleryLinks, ATypedServerAddressLosesItsSpacesAndTrailingSlashes) {
    EXPECT_EQ(server_address(" http://127.0.0.1:8080/ "), "http://127.0.0.1:8080");
    EXPECT_EQ(server_address("http://h:1//"), "http://h:1");
    EXPECT_EQ(server_address("http://h:1"), "http://h:1");
    EXPECT_EQ(server_address("  / "), "");
    EXPECT_EQ(server_address(""), "");
}

}  // namespace
}  // namespace neatfx::app
