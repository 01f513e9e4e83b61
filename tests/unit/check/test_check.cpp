#include <gtest/gtest.h>

#include <filesystem>

#include "check/check.hpp"
#include "core/error.hpp"

namespace roadfuse::check {
namespace {
namespace fs = std::filesystem;
using geometry::GapState;

std::string sample(const std::string& name) {
    return std::string(ROADFUSE_SOURCE_DIR) + "/gcode/" + name;
}

CheckResult check_sample(const std::string& name, const CheckOptions& o = {}) {
    return run_check(gcode::analyze_file(sample(name)), "onyx", o);
}

std::array<long, 3> counts(const CheckResult& r) {
    std::array<long, 3> c{};
    for (auto k : r.pair_class) ++c[static_cast<int>(r.classes[k].prediction.state)];
    return c;
}

TEST(Check, PaperCaseDIsFused) {
    const auto r = check_sample("paper-case-d-two-roads.gcode");
    ASSERT_EQ(r.checked_pairs.size(), 1u);
    EXPECT_EQ(worst_state(r), GapState::fused);
    // Stadium width of case D is 0.790 mm: the critical spacing of the geometric model.
    EXPECT_NEAR(r.classes[0].prediction.critical_spacing_m, 0.790e-3, 0.006e-3);
}

TEST(Check, PaperCaseEIsJoinedWithAGap) {
    const auto r = check_sample("paper-case-e-two-roads.gcode");
    ASSERT_EQ(r.checked_pairs.size(), 1u);
    EXPECT_EQ(worst_state(r), GapState::partial);
    const auto& p = r.classes[0].prediction;
    EXPECT_GT(p.bottom_gap_m, 0.0);
    EXPECT_NEAR(p.critical_spacing_m, 0.700e-3, 0.006e-3);
    EXPECT_LT(p.full_fusion_spacing_m, 0.700e-3);
}

TEST(Check, SoundSquareFusedUnderExtrudedSquareSeparated) {
    const auto sound = check_sample("square-sound.gcode");
    ASSERT_GT(sound.checked_pairs.size(), 100u);
    EXPECT_EQ(counts(sound)[2], 0);
    EXPECT_GT(counts(sound)[0], 0.95 * sound.checked_pairs.size());
    const auto under = check_sample("square-underextruded.gcode");
    EXPECT_EQ(under.checked_pairs.size(), sound.checked_pairs.size());
    EXPECT_GT(counts(under)[2], 0.9 * under.checked_pairs.size());
    EXPECT_EQ(worst_state(under), GapState::separated);
}

TEST(Check, FlowRatioOverridesTheCommandedAreas) {
    CheckOptions o;
    o.flow_ratio = 0.8;  // the sound square printed with an extruder that slips 20 %
    const auto r = check_sample("square-sound.gcode", o);
    EXPECT_EQ(worst_state(r), GapState::separated);
    o.flow_ratio = -1;
    EXPECT_THROW(check_sample("square-sound.gcode", o), InputError);
}

TEST(Check, FewClassesForManyPairs) {
    const auto r = check_sample("square-sound.gcode");
    EXPECT_LT(r.classes.size() * 10, r.checked_pairs.size());
}

TEST(Check, CacheHitsOnTheSecondRunAndResultsAgree) {
    const fs::path dir = fs::temp_directory_path() / ("roadfuse-check-cache-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    CheckOptions o;
    o.cache_dir = dir.string();
    const auto first = check_sample("square-underextruded.gcode", o);
    EXPECT_EQ(first.cache_hits, 0);
    const auto second = check_sample("square-underextruded.gcode", o);
    EXPECT_EQ(second.cache_hits, static_cast<int>(second.classes.size()));
    EXPECT_EQ(counts(first), counts(second));
    fs::remove_all(dir);
}

// The cache key holds the pair scenes' physics: results simulated with the split step are not
// reused for a run with velocity and pressure coupled, nor the other way round.
TEST(Check, CoupledStokesRunsDoNotShareCachedResultsWithSplitStepRuns) {
    const fs::path dir = fs::temp_directory_path() / ("roadfuse-check-coupled-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    CheckOptions o;
    o.cache_dir = dir.string();
    o.fidelity = "coarse";
    o.undecided_band_m = 1.0;  // everything undecided
    o.threads = 1;
    o.particle_model = [](const Conditions&) {
        Prediction p;
        p.state = GapState::separated;
        p.model = "stub-for-test";
        return p;
    };
    const auto split = check_sample("square-sound.gcode", o);
    EXPECT_EQ(split.cache_hits, 0);
    EXPECT_EQ(check_sample("square-sound.gcode", o).cache_hits, static_cast<int>(split.classes.size()));
    o.coupled_stokes = true;
    const auto coupled = check_sample("square-sound.gcode", o);
    EXPECT_EQ(coupled.cache_hits, 0);
    EXPECT_EQ(coupled.simulated_classes, static_cast<int>(coupled.classes.size()));
    EXPECT_EQ(check_sample("square-sound.gcode", o).cache_hits, static_cast<int>(coupled.classes.size()));
    fs::remove_all(dir);
}

TEST(Check, ParticleFidelityWithoutAParticleModelIsAnInputError) {
    CheckOptions o;
    o.fidelity = "standard";
    EXPECT_THROW(check_sample("paper-case-e-two-roads.gcode", o), InputError);
}

TEST(Check, UndecidedClassesGoToTheParticleModelUpToTheCap) {
    CheckOptions o;
    o.fidelity = "coarse";
    o.undecided_band_m = 1.0;  // everything undecided
    int calls = 0;
    o.particle_model = [&calls](const Conditions&) {
        ++calls;
        Prediction p;
        p.state = GapState::separated;
        p.model = "stub-for-test";
        return p;
    };
    o.threads = 1;
    o.max_simulations = 1;
    const auto r = check_sample("square-sound.gcode", o);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(r.simulated_classes, 1);
    EXPECT_EQ(r.undecided_left_to_geometric, static_cast<int>(r.classes.size()) - 1);
    EXPECT_TRUE(r.classes[0].simulated);
    EXPECT_EQ(r.classes[0].prediction.model, "stub-for-test");
}

TEST(Check, AFailedSimulationKeepsTheScreensPredictionAndIsReported) {
    CheckOptions o;
    o.fidelity = "coarse";
    o.undecided_band_m = 1.0;  // everything undecided
    o.threads = 2;
    o.particle_model = [](const Conditions&) -> Prediction {
        throw NumericalError("MPS step 7 (t = 1e-5 s): NaN pressure at particle 3");
    };
    const auto screened = check_sample("square-sound.gcode", CheckOptions{});
    const auto r = check_sample("square-sound.gcode", o);
    EXPECT_EQ(r.simulated_classes, 0);
    EXPECT_EQ(r.simulation_failures, static_cast<int>(r.classes.size()));
    ASSERT_EQ(r.classes.size(), screened.classes.size());
    for (std::size_t i = 0; i < r.classes.size(); ++i) {
        EXPECT_EQ(r.classes[i].prediction.state, screened.classes[i].prediction.state);
        EXPECT_NE(r.classes[i].simulation_error.find("NaN pressure"), std::string::npos);
        EXPECT_EQ(r.classes[i].prediction.model, "geometric (simulation failed)");
    }
}

}  // namespace
}  // namespace roadfuse::check

namespace roadfuse::check {
namespace {

// The analytic screen is the geometric model itself: it must agree with the CGAL measurement
// of the same cross-section (geometry::evaluate_geometric) wherever the state is not on a
// knife edge.
TEST(Screen, AgreesWithTheCgalMeasurementOfTheGeometricModel) {
    int compared = 0;
    for (double h : {0.1e-3, 0.2e-3, 0.3e-3}) {
        for (double width : {0.4e-3, 0.6e-3}) {
            const geometry::RoadSection road{h, geometry::road_area_m2(width, h, geometry::RoadShape::stadium)};
            for (int k = 0; k <= 8; ++k) {
                const double s = (0.80 + 0.04 * k) * width;
                const ScreenPoint p = screen_point(road, s);
                const geometry::GapMetrics g = geometry::evaluate_geometric(road, s);
                EXPECT_EQ(p.state, g.state) << "h " << h << " w " << width << " s " << s;
                EXPECT_NEAR(p.void_fraction, g.void_fraction, 0.005) << "h " << h << " s " << s;
                if (g.state == geometry::GapState::partial) {
                    EXPECT_NEAR(p.gap_m, g.bottom_gap_m, 2e-6) << "h " << h << " s " << s;
                    EXPECT_NEAR(p.gap_m, g.top_gap_m, 2e-6) << "h " << h << " s " << s;
                }
                ++compared;
            }
        }
    }
    EXPECT_EQ(compared, 54);
}

TEST(Screen, CriticalSpacingIsTheStadiumWidthAndFullFusionIsBelowIt) {
    Conditions c;
    c.layer_height_m = 0.179e-3;
    c.area_first_m2 = c.area_second_m2 = 0.1185e-6;  // the paper's case E, per road
    c.spacing_m = 0.70e-3;
    const Prediction p = geometric_prediction(c, {});
    EXPECT_NEAR(p.critical_spacing_m, 0.700e-3, 0.001e-3);  // validation-data: w = 0.700 mm
    EXPECT_LT(p.full_fusion_spacing_m, p.critical_spacing_m);
    EXPECT_GE(p.full_fusion_spacing_m, 0.1185e-6 / 0.179e-3);  // at least the nominal A/h
    EXPECT_EQ(p.state, geometry::GapState::partial);
    EXPECT_NEAR(p.void_fraction, 1.0 - 0.1185 / (0.70 * 0.179), 1e-9);
}

}  // namespace
}  // namespace roadfuse::check
