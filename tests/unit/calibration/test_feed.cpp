#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "calibration/feed.hpp"
#include "core/error.hpp"

namespace roadfuse::calibration {
namespace {

struct PaperCase {
    const char* type;
    double area_mm2;
    double eq20_mm_s;     // Eq. 20 with pi
    double printed_mm_s;  // as printed in Sec. 4 (pi dropped)
};

class PaperSingleRoads : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperSingleRoads, Eq20GivesTheCorrectedSpeedAndThePrintedOneIsPiTimesLarger) {
    const PaperCase c = GetParam();
    const double vz = ejection_speed_m_s(c.area_mm2 * 1e-6, 18e-3, 0.4e-3) * 1e3;
    EXPECT_NEAR(vz, c.eq20_mm_s, 0.005) << c.type;
    EXPECT_NEAR(c.printed_mm_s / vz, std::numbers::pi, 2e-3) << c.type;
}

INSTANTIATE_TEST_SUITE_P(Eq20, PaperSingleRoads,
                         ::testing::Values(PaperCase{"A", 0.179, 25.64, 80.55},
                                           PaperCase{"B", 0.145, 20.77, 65.25},
                                           PaperCase{"C", 0.151, 21.63, 67.95}));

TEST(Feed, AreaAndEjectionSpeedAreInverse) {
    const double vz = ejection_speed_m_s(0.2e-6, 0.04, 0.4e-3);
    EXPECT_NEAR(road_area_m2(vz, 0.04, 0.4e-3), 0.2e-6, 1e-18);
}

TEST(Feed, MassBalance) {
    // What leaves the outlet equals what is laid: A v_x = pi d^2/4 v_z.
    const double a = 0.13e-6, vx = 0.05, d = 0.6e-3;
    EXPECT_NEAR(a * vx, std::numbers::pi * d * d / 4 * ejection_speed_m_s(a, vx, d), 1e-20);
}

TEST(Feed, CommandedAreaFromEPerMm) {
    // 0.0333 mm of 1.75 mm filament per mm of path.
    const double a = commanded_area_m2(0.0333, 1.75e-3);
    EXPECT_NEAR(a * 1e6, 0.0333 * std::numbers::pi * 1.75 * 1.75 / 4, 1e-12);
    EXPECT_NEAR(flow_ratio(0.9 * a, a), 0.9, 1e-12);
}

TEST(Feed, NonPositiveOrNanArgumentsAreInputErrors) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double bad : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()}) {
        EXPECT_THROW(ejection_speed_m_s(bad, 0.018, 0.4e-3), InputError);
        EXPECT_THROW(ejection_speed_m_s(0.1e-6, bad, 0.4e-3), InputError);
        EXPECT_THROW(ejection_speed_m_s(0.1e-6, 0.018, bad), InputError);
        EXPECT_THROW(commanded_area_m2(bad, 1.75e-3), InputError);
    }
}

}  // namespace
}  // namespace roadfuse::calibration
