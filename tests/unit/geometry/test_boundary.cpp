#include <gtest/gtest.h>

#include <random>

#include "core/error.hpp"
#include "geometry/boundary.hpp"
#include "geometry/gap.hpp"
#include "geometry/road_model.hpp"

namespace roadfuse::geometry {
namespace {

constexpr double l0 = 15e-6;

// Particles of an nx x ny lattice block whose lower-left cell starts at (x0, y0).
void add_block(std::vector<Point2>& pts, double x0, double y0, int nx, int ny) {
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) pts.push_back({x0 + (i + 0.5) * l0, y0 + (j + 0.5) * l0});
}

TEST(Boundary, LatticeBlockAreaMatchesParticleArea) {
    std::vector<Point2> pts;
    add_block(pts, 0, 0, 40, 12);
    const Region r = boundary_from_particles(pts, {l0});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_TRUE(r[0].holes.empty());
    const AreaCheck c = check_area(r, pts.size(), l0);
    EXPECT_LT(std::abs(c.relative_error), 0.01) << c.polygon_area_m2 << " vs " << c.particle_area_m2;
    const Box b = bounding_box(r);
    EXPECT_NEAR(b.x_max - b.x_min, 40 * l0, 0.1 * l0);
    EXPECT_NEAR(b.y_max - b.y_min, 12 * l0, 0.1 * l0);
}

TEST(Boundary, JitteredParticlesStayOnePieceWithinAFewPercent) {
    std::vector<Point2> pts;
    add_block(pts, 0, 0, 46, 12);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.1 * l0, 0.1 * l0);
    for (Point2& p : pts) p = {p.x + jitter(rng), p.y + jitter(rng)};
    const Region r = boundary_from_particles(pts, {l0});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_LT(std::abs(check_area(r, pts.size(), l0).relative_error), 0.03);
}

TEST(Boundary, GapOfTwoSpacingsStaysOpenAndTouchingBlocksJoin) {
    std::vector<Point2> apart;
    add_block(apart, 0, 0, 10, 10);
    add_block(apart, 12 * l0, 0, 10, 10);  // two empty cells between the blocks
    EXPECT_EQ(boundary_from_particles(apart, {l0}).size(), 2u);
    std::vector<Point2> touching;
    add_block(touching, 0, 0, 10, 10);
    add_block(touching, 10 * l0, 0, 10, 10);
    EXPECT_EQ(boundary_from_particles(touching, {l0}).size(), 1u);
}

TEST(Boundary, MissingParticlesLeaveAnEnclosedHoleOfTheirArea) {
    std::vector<Point2> pts;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            if (i < 8 || i >= 13 || j < 8 || j >= 13)
                pts.push_back({(i + 0.5) * l0, (j + 0.5) * l0});
    const Region r = boundary_from_particles(pts, {l0});
    ASSERT_EQ(r.size(), 1u);
    ASSERT_EQ(r[0].holes.size(), 1u);
    EXPECT_NEAR(std::abs(signed_area(r[0].holes[0])), 25 * l0 * l0, 0.06 * 25 * l0 * l0);
    EXPECT_LT(std::abs(check_area(r, pts.size(), l0).relative_error), 0.01);
}

TEST(Boundary, ParticlePairWithABottomNotchMeasuresAsPartial) {
    // Two 30 x 12 blocks side by side; the 3 lowest cells on each side of the joint removed.
    std::vector<Point2> pts;
    for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 12; ++j)
            if (!(j < 3 && (i == 29 || i == 30))) pts.push_back({(i + 0.5) * l0, (j + 0.5) * l0});
    const Region r = boundary_from_particles(pts, {l0});
    ASSERT_EQ(r.size(), 1u);
    GapTolerances tol;
    tol.particle_spacing_m = l0;
    const GapMetrics g = measure_gap(r, {15 * l0, 45 * l0, 0.0, 12 * l0}, tol);
    EXPECT_EQ(g.state, GapState::partial);
    EXPECT_NEAR(g.bottom_gap_m, 3 * l0, 0.2 * l0);
    EXPECT_NEAR(g.top_gap_m, 0.0, 0.2 * l0);
    EXPECT_NEAR(g.neck_m, 9 * l0, 0.3 * l0);
    EXPECT_NEAR(g.void_area_m2, 6 * l0 * l0, 1.5 * l0 * l0);
}

TEST(Boundary, RefusesBadSpacingAndNonFinitePositions) {
    EXPECT_THROW(boundary_from_particles({{0, 0}, {1, 0}, {0, 1}}, {0.0}), InputError);
    EXPECT_THROW(boundary_from_particles({{0, 0}, {1e-5, 0}, {0, NAN}}, {l0}), InputError);
    EXPECT_TRUE(boundary_from_particles({{0, 0}, {1e-5, 0}}, {l0}).empty());
}

}  // namespace
}  // namespace roadfuse::geometry

namespace roadfuse::geometry {
namespace {

// Lattice particles (spacing l0) whose cells' centres fall inside `material`.
std::vector<Point2> particles_inside(const Region& material, double spacing) {
    const Box b = bounding_box(material);
    std::vector<Point2> pts;
    for (double x = b.x_min + 0.5 * spacing; x < b.x_max; x += spacing)
        for (double y = b.y_min + 0.5 * spacing; y < b.y_max; y += spacing)
            for (const auto& p : material)
                if (contains(p.outer, {x, y})) pts.push_back({x, y});
    return pts;
}

TEST(Boundary, ParticlesOfTheGeometricPairMeasureLikeItsPolygons) {
    // Case E at 0.70 mm: the polygons and a 7.5 um particle cloud of them give the same state
    // and gaps within a particle spacing, through the same measuring code.
    const double l = 7.5e-6;
    const RoadSection e{0.179e-3, 0.1185e-6};
    const GeometricPair pair = geometric_pair(e, 0.70e-3);
    const std::vector<Point2> pts = particles_inside(pair.material, l);
    const Region outline = boundary_from_particles(pts, {l});
    EXPECT_LT(std::abs(check_area(outline, pts.size(), l).relative_error), 0.02);
    EXPECT_NEAR(area(outline) / area(pair.material), 1.0, 0.03);
    GapTolerances tol;
    tol.particle_spacing_m = l;
    const GapMetrics exact = measure_gap(pair.material, pair.frame, {});
    const GapMetrics cloud = measure_gap(outline, pair.frame, tol);
    EXPECT_EQ(cloud.state, exact.state);
    EXPECT_NEAR(cloud.bottom_gap_m, exact.bottom_gap_m, 2 * l);
    EXPECT_NEAR(cloud.top_gap_m, exact.top_gap_m, 2 * l);
    EXPECT_NEAR(cloud.void_fraction, exact.void_fraction, 0.01);
}

}  // namespace
}  // namespace roadfuse::geometry

namespace roadfuse::geometry {
namespace {

TEST(Boundary, RaggedCloudsWithPinchesAndHolesGiveValidOutlines) {
    // Jittered lattices with random particles missing: many holes and pieces touching at a
    // vertex. The outline must stay valid (no exception) and cover about the particles' area.
    // Exact lattices (jitter 0) are the hard case: holes touch the outer ring at vertices.
    struct Cloud {
        unsigned seed;
        double drop, jitter;
    };
    for (const Cloud c : {Cloud{1, 0.25, 0.3}, Cloud{2, 0.25, 0.3}, Cloud{9, 0.4, 0.0}}) {
        const unsigned seed = c.seed;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<Point2> pts;
        for (int i = 0; i < 40; ++i)
            for (int j = 0; j < 20; ++j)
                if (u(rng) > c.drop)
                    pts.push_back({(i + 0.5 + c.jitter * (u(rng) - 0.5)) * l0,
                                   (j + 0.5 + c.jitter * (u(rng) - 0.5)) * l0});
        Region r;
        ASSERT_NO_THROW(r = boundary_from_particles(pts, {l0})) << seed;
        ASSERT_FALSE(r.empty());
        const double ratio = area(r) / (pts.size() * l0 * l0);
        EXPECT_GT(ratio, 0.8) << seed;
        EXPECT_LT(ratio, 1.6) << seed;  // up to 40 % of the cells are empty, many filled over
    }
}

}  // namespace
}  // namespace roadfuse::geometry
