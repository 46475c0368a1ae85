// SPDX-License-Identifier: GPL-2.0-or-later
// The exact predicates: touching is not overlapping, crossing is, at the grid's resolution.
#include <gtest/gtest.h>

#include "pipeline/papercraft/overlap_2d.h"
#include "pipeline/papercraft/tabs.h"

namespace ae::papercraft {
namespace {

IPoly tri(Vec2d a, Vec2d b, Vec2d c) {
  const Vec2d p[3] = {a, b, c};
  return snap_poly(p, 3);
}

TEST(Overlap2d, SharedEdgeAndVertexDoNotOverlap) {
  EXPECT_FALSE(interiors_overlap(tri({0, 0}, {10, 0}, {5, 5}), tri({10, 0}, {0, 0}, {5, -5})));
  EXPECT_FALSE(interiors_overlap(tri({0, 0}, {10, 0}, {5, 5}), tri({10, 0}, {20, 0}, {15, 5})));
  EXPECT_FALSE(interiors_overlap(tri({0, 0}, {10, 0}, {5, 5}), tri({0, 0}, {-10, 0}, {-5, 5})));
}

TEST(Overlap2d, OneNanometreAcrossOverlaps) {
  EXPECT_TRUE(interiors_overlap(tri({0, 0}, {10, 0}, {5, 5}), tri({10, 0}, {0, 0}, {5, -5 + 0.0})) == false);
  EXPECT_TRUE(interiors_overlap(tri({0, 0}, {10, 0}, {5, 5}), tri({10, 1e-6}, {0, 1e-6}, {5, -5})));
  EXPECT_TRUE(interiors_overlap(tri({0, 0}, {10, 0}, {0, 10}), tri({1, 1}, {2, 1}, {1, 2})));    // contained
  EXPECT_TRUE(interiors_overlap(tri({0, 0}, {10, 0}, {0, 10}), tri({0, 0}, {0, 10}, {10, 0})));  // same, reversed
}

TEST(Overlap2d, ZeroAreaHasNoInterior) {
  EXPECT_FALSE(interiors_overlap(tri({0, 0}, {10, 0}, {0, 10}), tri({-1, 1}, {5, 1}, {11, 1})));
}

TEST(Overlap2d, HullAndRectangleFit) {
  const auto hull = convex_hull({{0, 0}, {4, 0}, {4, 1}, {0, 1}, {2, 0.5}, {2, 0}});
  EXPECT_EQ(hull.size(), 4U);
  EXPECT_TRUE(fits_rectangle(hull, 4, 1));
  EXPECT_TRUE(fits_rectangle(hull, 1, 4));  // rotated
  EXPECT_FALSE(fits_rectangle(hull, 3.9, 3.9));
  // A long diagonal strip fits a narrow page only when turned onto its edge.
  const auto strip = convex_hull({{0, 0}, {100, 100}, {101, 99}, {1, -1}});
  EXPECT_TRUE(fits_rectangle(strip, 142, 2));
  EXPECT_FALSE(fits_rectangle(strip, 100, 2));
}

TEST(Tabs, TrapezoidSitsOutsideItsFace) {
  const Vec2d a{0, 0}, b{10, 0}, c{5, -8};
  const auto t = tab_trapezoid(a, b, c, TabShape{3, 0, 1});
  EXPECT_EQ(t[0], a);
  EXPECT_EQ(t[1], b);
  EXPECT_NEAR(t[2][1], 3, 1e-12);
  EXPECT_NEAR(t[3][1], 3, 1e-12);
  EXPECT_LT(t[2][0], 10);
  EXPECT_GT(t[3][0], 0);
  const Vec2d tp[4] = {t[0], t[1], t[2], t[3]};
  EXPECT_FALSE(interiors_overlap(snap_poly(tp, 4), tri(a, b, c)));
  EXPECT_DOUBLE_EQ(full_tab_height(10, 5), 4);
  const auto half = tab_trapezoid(a, b, c, TabShape{1, 0.5, 1});
  EXPECT_EQ(half[0], (Vec2d{5, 0}));
  EXPECT_EQ(half[1], b);
  const auto shapes = tab_shapes(10, 5);
  EXPECT_DOUBLE_EQ(shapes[0].height, 4);
  EXPECT_DOUBLE_EQ(shapes[2].height, 1);
  EXPECT_DOUBLE_EQ(shapes[3].height, 2);  // 40 % of the half edge
  EXPECT_DOUBLE_EQ(shapes[3].from, 0.5);
  EXPECT_DOUBLE_EQ(shapes[4].to, 0.5);
  EXPECT_DOUBLE_EQ(full_tab_height(100, 5), 5);
}

}  // namespace
}  // namespace ae::papercraft
