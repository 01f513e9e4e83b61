#include <gtest/gtest.h>

#include "clog/tier_b.hpp"

namespace roadfuse::clog {
namespace {

// Short runs (seconds): a thin zone above the lip; the full cases are in the benchmark.
TierBConfig short_run(double length_m, double fraction) {
    TierBConfig c;
    c.fibre = {length_m, 7e-6, fraction};
    c.zone_lengths = 0.5;
    c.flushes = 1.2;
    c.warmup_flushes = 0.4;
    return c;
}

TEST(TierB, ShortFibresAtTheHighestFractionFlowWithoutInterpenetrating) {
    const TierBRun r = run_tier_b_seed(short_run(0.12e-3, 0.2668), 3);
    EXPECT_GT(r.fibres_passed, 50);
    EXPECT_GT(r.outflow_ratio, 0.75);
    EXPECT_LT(r.outflow_ratio, 1.5);
    EXPECT_FALSE(r.clogged);
    EXPECT_LT(r.max_overlap_rel, 0.05);  // hard contacts: overlaps below a few percent of d
    EXPECT_GT(r.velocity_ratio, 0.5);
    double sum = 0;
    for (double h : r.orientation) sum += h;
    EXPECT_NEAR(sum, 1.0, 1e-9);
}

TEST(TierB, ViscosityCancelsOutOfTheTrajectories) {
    TierBConfig a = short_run(0.12e-3, 0.1334);
    a.flushes = 0.5;
    a.warmup_flushes = 0.0;
    TierBConfig b = a;
    b.viscosity_pa_s = 1.0;  // a low-viscosity matrix
    const TierBRun ra = run_tier_b_seed(a, 5), rb = run_tier_b_seed(b, 5);
    EXPECT_EQ(ra.steps, rb.steps);
    EXPECT_EQ(ra.fibres_passed, rb.fibres_passed);
    EXPECT_NEAR(ra.mean_fibre_speed_m_s, rb.mean_fibre_speed_m_s, 1e-6 * ra.mean_fibre_speed_m_s);
}

TEST(TierB, VerdictThresholds) {
    EXPECT_EQ(verdict_from_outflow(0.9), Verdict::flow);
    EXPECT_EQ(verdict_from_outflow(0.5), Verdict::partial);
    EXPECT_EQ(verdict_from_outflow(0.1), Verdict::clog);
}

}  // namespace
}  // namespace roadfuse::clog
