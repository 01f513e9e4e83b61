#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "geometry/polygon_ops.hpp"
#include "geometry/types.hpp"

namespace roadfuse::geometry {
namespace {

Ring square(double x0, double y0, double side) {
    return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

TEST(Types, AreaOrientationAndContainment) {
    Ring r = square(0, 0, 2);
    EXPECT_DOUBLE_EQ(signed_area(r), 4.0);
    std::reverse(r.begin(), r.end());
    EXPECT_DOUBLE_EQ(signed_area(r), -4.0);
    const PolygonWithHoles p{square(0, 0, 2), {square(0.5, 0.5, 1)}};
    EXPECT_DOUBLE_EQ(area(p), 3.0);
    EXPECT_TRUE(contains(p.outer, {1.9, 1.9}));
    EXPECT_FALSE(contains(p.outer, {2.1, 1.0}));
}

TEST(PolygonOps, UnionOfOverlappingAndDisjointSquares) {
    const Region u = union_of({square(0, 0, 1), square(0.5, 0, 1), square(3, 0, 1)});
    ASSERT_EQ(u.size(), 2u);
    EXPECT_NEAR(area(u), 1.5 + 1.0, 1e-12);
    for (const auto& p : u) EXPECT_GT(signed_area(p.outer), 0.0);
}

TEST(PolygonOps, RingAroundAHoleKeepsTheHole) {
    const Region frame = normalized({{square(0, 0, 3), {square(1, 1, 1)}}});
    ASSERT_EQ(frame.size(), 1u);
    ASSERT_EQ(frame[0].holes.size(), 1u);
    EXPECT_LT(signed_area(frame[0].holes[0]), 0.0);
    EXPECT_NEAR(area(frame), 8.0, 1e-12);
}

TEST(PolygonOps, IntersectionAndDifferenceWithABoxAddUp) {
    const Region r = union_of({square(0, 0, 1), square(0.5, 0.5, 1)});
    const Box b{0.25, 0.25, 1.25, 1.25};
    const double inside = area(intersection(r, b));
    const double outside = area(difference(b, r));
    EXPECT_NEAR(inside + outside, 1.0, 1e-12);
    EXPECT_GT(outside, 0.0);
}

TEST(PolygonOps, DilationGrowsEdgesByTheRadiusAndClosesSmallHoles) {
    const double r = 0.1;
    const Region grown = dilated({{square(0, 0, 1), {}}}, r);
    // Minkowski sum of a unit square with a disc: 1 + 4r + pi r^2.
    EXPECT_NEAR(area(grown), 1.0 + 4 * r + std::numbers::pi * r * r, 2e-3);
    const Region filled = dilated({{square(0, 0, 1), {square(0.45, 0.45, 0.1)}}}, r);
    ASSERT_EQ(filled.size(), 1u);
    EXPECT_TRUE(filled[0].holes.empty());
}

TEST(PolygonOps, SelfIntersectingRingIsANumericalError) {
    const Ring bow{{0, 0}, {2, 2}, {2, 0}, {0, 1}};
    EXPECT_THROW(union_of({bow}), NumericalError);
}

}  // namespace
}  // namespace roadfuse::geometry

namespace roadfuse::geometry {
namespace {

TEST(PolygonOps, IslandInsideAnotherPiecesHoleIsKept) {
    const Region r = normalized({{square(0, 0, 5), {square(1, 1, 3)}}, {square(2, 2, 1), {}}});
    EXPECT_NEAR(area(r), 25 - 9 + 1, 1e-12);
    EXPECT_EQ(r.size(), 2u);
}

}  // namespace
}  // namespace roadfuse::geometry
