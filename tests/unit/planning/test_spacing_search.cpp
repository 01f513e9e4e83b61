#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "geometry/road_model.hpp"
#include "planning/spacing_search.hpp"

namespace roadfuse::planning {
namespace {

using geometry::GapMetrics;
using geometry::GapState;
constexpr double mm = 1e-3;

// A model with known answers: joined below 0.5 mm, gaps above 0.4 mm, void growing from
// 0.3 mm by 10 % per 0.1 mm (so the 2 % void limit is at 0.32 mm).
GapMetrics step_model(double s, int& calls) {
    ++calls;
    GapMetrics g;
    g.state = s < 0.5 * mm ? (s <= 0.4 * mm ? GapState::fused : GapState::partial)
                           : GapState::separated;
    g.void_fraction = std::max(0.0, (s - 0.3 * mm) / mm);
    return g;
}

TEST(SpacingSearch, FindsBothSpacingsOfAKnownModelWithinTheResolution) {
    for (double start : {0.2 * mm, 0.45 * mm, 0.7 * mm, 1.5 * mm}) {
        int calls = 0;
        const CrossSectionModel m = [&](double s) { return step_model(s, calls); };
        SearchOptions o{start};
        const SpacingSearch r = search_spacings(m, o);
        EXPECT_LE(r.critical_spacing_m, 0.5 * mm) << start;
        EXPECT_GT(r.critical_spacing_m, 0.5 * mm - o.resolution_m) << start;
        EXPECT_LE(r.full_fusion_spacing_m, 0.32 * mm + 1e-12) << start;
        EXPECT_GT(r.full_fusion_spacing_m, 0.32 * mm - o.resolution_m) << start;
        EXPECT_EQ(static_cast<int>(r.evaluations.size()), calls);  // each spacing once
        EXPECT_LT(calls, 40);
        for (std::size_t i = 1; i < r.evaluations.size(); ++i)
            EXPECT_LT(r.evaluations[i - 1].spacing_m, r.evaluations[i].spacing_m);
    }
}

TEST(SpacingSearch, ResolutionIsAnOption) {
    int calls = 0;
    const CrossSectionModel m = [&](double s) { return step_model(s, calls); };
    SearchOptions o{0.45 * mm, 0.0005 * mm};
    const SpacingSearch r = search_spacings(m, o);
    EXPECT_GT(r.critical_spacing_m, 0.4995 * mm);
    EXPECT_LE(r.critical_spacing_m, 0.5 * mm);
}

TEST(SpacingSearch, GeometricCaseEJoinsUpToItsWidthAndFusesNearPrusaSpacing) {
    const geometry::RoadSection e{0.179 * mm, 0.1185 * mm * mm};
    const CrossSectionModel m = [&](double s) { return geometry::evaluate_geometric(e, s); };
    const SpacingSearch r = search_spacings(m, {0.5 * mm});
    const double w = geometry::road_width_m(e), full = geometry::nominal_spacing_m(e);
    EXPECT_LE(r.critical_spacing_m, w);
    EXPECT_GT(r.critical_spacing_m, w - 0.005 * mm);
    EXPECT_GE(r.full_fusion_spacing_m, full);  // nominally full at A/h: certainly fused
    EXPECT_LT(r.full_fusion_spacing_m, r.critical_spacing_m);
    const GapMetrics at = geometry::evaluate_geometric(e, r.full_fusion_spacing_m);
    EXPECT_TRUE(fully_fused(at, 0.02));
    EXPECT_FALSE(fully_fused(geometry::evaluate_geometric(e, r.full_fusion_spacing_m + 0.005 * mm), 0.02));
}

TEST(SpacingSearch, CuraRectanglesJoinAndFuseUpToTheirWidth) {
    const geometry::RoadSection c{0.2 * mm, 0.08 * mm * mm, geometry::RoadShape::rectangle};
    const CrossSectionModel m = [&](double s) { return geometry::evaluate_geometric(c, s); };
    const SpacingSearch r = search_spacings(m, {0.4 * mm});
    EXPECT_NEAR(r.critical_spacing_m, 0.4 * mm, 0.005 * mm);
    EXPECT_NEAR(r.full_fusion_spacing_m, 0.4 * mm, 0.005 * mm);
}

TEST(SpacingSearch, NoBracketIsANumericalErrorAndBadOptionsAreInputErrors) {
    const CrossSectionModel always = [](double) {
        GapMetrics g;
        g.state = GapState::fused;
        return g;
    };
    EXPECT_THROW(search_spacings(always, {0.4 * mm}), NumericalError);
    EXPECT_THROW(search_spacings(always, {0.0}), InputError);
    EXPECT_THROW(search_spacings(always, {0.4 * mm, -1.0}), InputError);
    EXPECT_THROW(search_spacings(always, {0.4 * mm, 0.005 * mm, 1.5}), InputError);
}

}  // namespace
}  // namespace roadfuse::planning
