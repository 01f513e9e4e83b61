#include <gtest/gtest.h>

#include <cmath>

#include "clog/crowding.hpp"
#include "clog/paper_cells.hpp"
#include "core/error.hpp"
#include "materials/material_file.hpp"

namespace roadfuse::clog {
namespace {

TEST(TierA, NumbersByHandForTheDocumentsLongestFibre) {
    // L = 0.45 mm, d = 7 um, V_f = 13.34 %: phi L/d = 0.1334 * 450 / 7 = 8.5757;
    // N_c = (8/pi) * 8.5757 * (pi/4) = 17.151; tent = 0.45 sin 45 / 0.225 = 1.41421.
    const auto a = assess_tier_a({0.45e-3, 7e-6, 0.1334}, NozzleGeometry{});
    EXPECT_NEAR(a.crowding, 8.575714, 1e-5);
    EXPECT_NEAR(a.contact_number, 17.151429, 1e-5);
    EXPECT_NEAR(a.tent_number, std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(a.tent_half_angle_rad, M_PI / 4, 1e-12);
    EXPECT_NEAR(a.tent_radius_m, 0.225e-3, 1e-15);
    EXPECT_EQ(a.verdict, Verdict::clog);
}

TEST(TierA, ShortFibresBelowTheJammingContactNumberFlow) {
    // 0.12 mm at 26.68 %: phi L/d = 4.5737 -> N_c = 9.147 < 10.8.
    const auto a = assess_tier_a({0.12e-3, 7e-6, 0.2668}, NozzleGeometry{});
    EXPECT_NEAR(a.contact_number, 2 * 0.2668 * 120.0 / 7.0, 1e-9);
    EXPECT_EQ(a.verdict, Verdict::flow);
}

TEST(TierA, CrowdedButTooShortToTentIsPartial) {
    // 0.24 mm at 26.68 %: N_c = 18.3 >= 10.8 but tent = 0.24 sin 45 / 0.225 = 0.754 < 1.
    const auto a = assess_tier_a({0.24e-3, 7e-6, 0.2668}, NozzleGeometry{});
    EXPECT_LT(a.tent_number, 1.0);
    EXPECT_EQ(a.verdict, Verdict::partial);
}

TEST(TierA, AtLeastTenOfTheDocumentsTwelveCellsAndMissesOnlyOnTheSafeSide) {
    int agree = 0;
    for (const auto& c : paper_cells()) {
        const auto a = assess_tier_a({c.length_m, 7e-6, c.volume_fraction}, NozzleGeometry{});
        const bool predicted = a.verdict != Verdict::flow;
        if (predicted == c.bridging) ++agree;
        else EXPECT_TRUE(predicted) << "unsafe miss at L " << c.length_m << " V_f "
                                    << c.volume_fraction;
    }
    EXPECT_GE(agree, 10);
}

TEST(TierA, ThickerFibresAtTheSameLengthAndFractionNeverJam) {
    // Coarse-graining the diameter divides phi L/d: 4x thicker fibres flow in all 12 cells.
    for (const auto& c : paper_cells()) {
        const auto a = assess_tier_a({c.length_m, 28e-6, c.volume_fraction}, NozzleGeometry{});
        EXPECT_EQ(a.verdict, Verdict::flow) << c.length_m << " " << c.volume_fraction;
    }
}

TEST(TierA, ASteeperInsertConeLowersTheTentNumber) {
    NozzleGeometry g;
    const double plain = assess_tier_a({0.35e-3, 7e-6, 0.2668}, g).tent_number;
    // A sleeve from the bore wall 3 mm above the lip down to the outlet at a small angle.
    g.insert = {{-3.0e-3, 1.0e-3}, {0.0, 0.225e-3}};
    const auto a = assess_tier_a({0.35e-3, 7e-6, 0.2668}, g);
    EXPECT_LT(a.tent_number, plain);
    EXPECT_NEAR(a.tent_half_angle_rad, std::atan(0.775 / 3.0), 1e-9);
    EXPECT_EQ(a.verdict, Verdict::partial);
}

TEST(TierA, MaterialEntryPointForCheck) {
    const auto onyx = materials::load_material("onyx");
    const auto a = assess_material(onyx, 0.4e-3);
    EXPECT_NEAR(a.crowding, onyx.fibre.volume_fraction * onyx.fibre.length_m /
                                onyx.fibre.diameter_m, 1e-12);
    EXPECT_EQ(a.verdict, Verdict::flow);
    EXPECT_EQ(assess_material(materials::load_material("pla"), 0.4e-3).verdict, Verdict::flow);
    EXPECT_THROW(assess_material(onyx, 3.0e-3), InputError);  // outlet wider than the bore
}

TEST(TierA, RefusesImpossibleFibres) {
    EXPECT_THROW(assess_tier_a({0.1e-3, 7e-6, 0.7}, NozzleGeometry{}), InputError);
    EXPECT_THROW(assess_tier_a({5e-6, 7e-6, 0.1}, NozzleGeometry{}), InputError);
    EXPECT_THROW(assess_tier_a({0.1e-3, -1.0, 0.1}, NozzleGeometry{}), InputError);
}

}  // namespace
}  // namespace roadfuse::clog
