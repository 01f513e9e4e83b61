#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "geometry/gap_figure.hpp"
#include "scenes/bed_contact.hpp"
#include "planning/gap_png.hpp"
#include "materials/material_file.hpp"
#include "planning/mps_model.hpp"
#include "planning/recommend.hpp"

namespace roadfuse::planning {
namespace {

constexpr double mm = 1e-3;
const geometry::RoadSection kCaseE{0.179 * mm, 0.1185 * mm * mm};

TEST(Slicer, PrusaWidthGivesTheSpacingAndCuraLineWidthIsTheSpacing) {
    const SlicerSettings s = slicer_settings(kCaseE, 0.65 * mm);
    const double h = kCaseE.height_m;
    EXPECT_NEAR(s.prusa_extrusion_width_m - h * (1 - std::numbers::pi / 4), 0.65 * mm, 1e-15);
    EXPECT_DOUBLE_EQ(s.cura_line_width_m, 0.65 * mm);
    EXPECT_NEAR(s.nominal_spacing_m, kCaseE.area_m2 / h, 1e-15);
    // Prusa's road of that width commands h x spacing: the multiplier restores the area.
    EXPECT_NEAR(s.prusa_extrusion_multiplier * h * 0.65 * mm, kCaseE.area_m2, 1e-18);
    EXPECT_NEAR(s.cura_flow_percent / 100 * h * 0.65 * mm, kCaseE.area_m2, 1e-18);
    // The overlap that moves the joint from A/h to the spacing, as % of the road's width.
    const double width = geometry::road_width_m(kCaseE);
    EXPECT_NEAR(s.prusa_infill_overlap_percent, 100 * (s.nominal_spacing_m - 0.65 * mm) / width, 1e-9);
    EXPECT_NEAR(s.cura_infill_overlap_percent,
                100 * (s.nominal_spacing_m - 0.65 * mm) / s.nominal_spacing_m, 1e-9);
    EXPECT_EQ(slicer_settings(kCaseE, 0.69 * mm).prusa_infill_overlap_percent, 0.0);
}

TEST(GapProbability, ZeroErrorsGiveCertaintyAndErrorsFollowTheNormalLaw) {
    const StateModel m = geometric_state_model(kCaseE);
    const double w = geometry::road_width_m(kCaseE), h = kCaseE.height_m;
    Uncertainty none{0, 0, 200, 3};
    EXPECT_EQ(gap_probability(m, 0.6 * mm, h, none).p_gap, 0.0);
    EXPECT_EQ(gap_probability(m, 0.75 * mm, h, none).p_separated, 1.0);
    // Spacing error only: P(separated at s) = P(s + sigma z >= w) = erfc((w - s)/(sigma sqrt 2))/2.
    const double sigma = 0.011 * mm, s = w - 0.01 * mm;
    Uncertainty u{sigma, 0, 20000, 5};
    const GapProbability p = gap_probability(m, s, h, u);
    const double exact = 0.5 * std::erfc((w - s) / (sigma * std::sqrt(2.0)));
    const double se = std::sqrt(exact * (1 - exact) / u.samples);
    EXPECT_NEAR(p.p_separated, exact, 4 * se);
    EXPECT_GE(p.p_gap, p.p_separated);
    EXPECT_EQ(gap_probability(m, s, h, u).p_gap, p.p_gap);  // deterministic for a seed
    Uncertainty tilt{0, 0.01 * mm, 4000, 5};
    EXPECT_GT(gap_probability(m, 0.69 * mm, h, tilt).p_gap, 0.0);
    EXPECT_THROW(gap_probability(m, s, h, {-1.0, 0, 10, 1}), InputError);
}

TEST(Recommend, CaseERecommendsFullFusionMinusTheMargin) {
    RecommendInput in{kCaseE};
    in.current_spacing_m = 0.70 * mm;
    in.uncertainty = Uncertainty{0.011 * mm, 0.005 * mm, 2000, 1};
    const Recommendation r = recommend(in);
    EXPECT_EQ(r.fidelity, "geometric");
    EXPECT_NEAR(r.recommended_spacing_m, r.search.full_fusion_spacing_m - 0.011 * mm, 1e-15);
    EXPECT_NEAR(r.search.critical_spacing_m, 0.700 * mm, 0.005 * mm);
    ASSERT_TRUE(r.current);
    EXPECT_EQ(r.current->gap.state, geometry::GapState::partial);
    ASSERT_TRUE(r.p_recommended && r.p_current);
    EXPECT_LT(r.p_recommended->p_gap, r.p_current->p_gap);
    EXPECT_NEAR(r.slicer.spacing_m, r.recommended_spacing_m, 1e-15);
}

TEST(Recommend, FidelityNamesAndAnMpsFidelityNeedsASpeed) {
    for (const char* f : {"geometric", "coarse", "standard", "fine", "reference"})
        EXPECT_EQ(to_string(parse_fidelity(f)), f);
    EXPECT_THROW(parse_fidelity("ultra"), InputError);
    RecommendInput in{kCaseE};
    in.fidelity = Fidelity::coarse;  // no print speed given
    try {
        make_model(in);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--speed"), std::string::npos) << e.what();
    }
}

TEST(MpsModel, PairSceneSpecCarriesSurfaceTensionAndBedContact) {
    const materials::Material onyx = materials::load_material("onyx");
    PairProcess p;
    p.speed_m_s = 18e-3;
    scenes::SceneSpec s = pair_scene_spec(kCaseE, p, onyx, "standard");
    EXPECT_TRUE(s.surface_tension);  // by default; the contact is the scenes' default estimate
    EXPECT_FALSE(s.bed_contact_w_m2_k.has_value());
    EXPECT_DOUBLE_EQ(scenes::bed_contact_w_m2_k(s).value_or(0.0), scenes::kDefaultBedContact_w_m2_k);
    p.surface_tension = false;
    p.bed_contact_w_m2_k = 300.0;
    s = pair_scene_spec(kCaseE, p, onyx, "standard");
    EXPECT_FALSE(s.surface_tension);
    ASSERT_TRUE(s.bed_contact_w_m2_k.has_value());
    EXPECT_DOUBLE_EQ(*s.bed_contact_w_m2_k, 300.0);
    EXPECT_FALSE(s.coupled_stokes);
    p.coupled_stokes = true;
    EXPECT_TRUE(pair_scene_spec(kCaseE, p, onyx, "standard").coupled_stokes);
}

TEST(Recommend, BadValuesAreRefused) {
    RecommendInput big{kCaseE};
    big.margin_m = 1.0 * mm;
    EXPECT_THROW(recommend(big), InputError);
}

TEST(GapPng, WritesAPngOfTheFigure) {
    const auto p = geometry::geometric_pair(kCaseE, 0.70 * mm);
    const auto g = geometry::measure_gap(p.material, p.frame, {});
    const auto path = std::filesystem::temp_directory_path() /
                      ("roadfuse-gap-" + std::to_string(::getpid()) + ".png");
    write_gap_png(geometry::make_gap_figure(p.material, p.frame, g), path.string(), 300);
    std::ifstream in(path, std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG");
    EXPECT_GT(std::filesystem::file_size(path), 1000u);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace roadfuse::planning

namespace roadfuse::planning {
namespace {

// The MPS surrogate reproduces the MPS search's thresholds at the nominal height and moves
// them with the geometric model's at other heights (a thinner layer: wider roads, so the
// critical spacing grows).
TEST(MpsSurrogate, KeepsTheSearchedSpacingsAtTheNominalHeight) {
    const geometry::RoadSection road{0.179e-3, 0.1185e-6};
    SpacingSearch s{0.72e-3, 0.68e-3, {}};
    const StateModel m = mps_state_surrogate(road, s);
    EXPECT_EQ(m(0.675e-3, road.height_m), geometry::GapState::fused);
    EXPECT_EQ(m(0.70e-3, road.height_m), geometry::GapState::partial);
    EXPECT_EQ(m(0.725e-3, road.height_m), geometry::GapState::separated);
    EXPECT_NE(m(0.725e-3, 0.15e-3), geometry::GapState::separated);
}

geometry::GapMetrics with_state(geometry::GapState st) {
    geometry::GapMetrics g{};
    g.state = st;
    return g;
}

// With evaluations, the surrogate's thresholds lie midway between the last spacing in a state
// and the next evaluated one beyond it, not at the lower end of the bracket.
TEST(MpsSurrogate, InterpolatesItsThresholdsBetweenTheEvaluations) {
    using geometry::GapState;
    const geometry::RoadSection road{0.179e-3, 0.1185e-6};
    const std::vector<Evaluation> ev{{0.66e-3, with_state(GapState::fused)},
                                     {0.68e-3, with_state(GapState::fused)},
                                     {0.69e-3, with_state(GapState::partial)},
                                     {0.70e-3, with_state(GapState::partial)},
                                     {0.72e-3, with_state(GapState::separated)}};
    const auto joined = [](const geometry::GapMetrics& g) { return g.state != GapState::separated; };
    EXPECT_DOUBLE_EQ(interpolated_threshold(ev, 0.0, joined), 0.71e-3);
    EXPECT_DOUBLE_EQ(interpolated_threshold({}, 0.65e-3, joined), 0.65e-3);
    const SpacingSearch s{0.70e-3, 0.68e-3, ev};
    const StateModel m = mps_state_surrogate(road, s);
    EXPECT_EQ(m(0.684e-3, road.height_m), GapState::fused);
    EXPECT_EQ(m(0.686e-3, road.height_m), GapState::partial);
    EXPECT_EQ(m(0.709e-3, road.height_m), GapState::partial);
    EXPECT_EQ(m(0.711e-3, road.height_m), GapState::separated);
}

TEST(MpsModel, RerunCommandCarriesTheScenePhysicsAndTheExactSpacing) {
    const materials::Material onyx = materials::load_material("onyx");
    PairProcess p;
    p.speed_m_s = 18e-3;
    scenes::SceneSpec s = pair_scene_spec(kCaseE, p, onyx, "reference");
    const double spacing_m = 0.595361470123e-3;
    std::string c = rerun_command(s, spacing_m);
    EXPECT_NE(c.find("--spacing 0.5953614701"), std::string::npos) << c;
    EXPECT_NE(c.find("--fidelity reference"), std::string::npos) << c;
    EXPECT_EQ(c.find("--no-surface-tension"), std::string::npos) << c;  // the defaults
    EXPECT_EQ(c.find("--bed-contact"), std::string::npos) << c;
    EXPECT_EQ(c.find("--coupled-stokes"), std::string::npos) << c;
    s.coupled_stokes = true;
    EXPECT_NE(rerun_command(s, spacing_m).find("--coupled-stokes"), std::string::npos);
    s.coupled_stokes = false;
    s.surface_tension = false;
    s.bed_contact_w_m2_k = scenes::kPerfectBedContact;
    c = rerun_command(s, spacing_m);
    EXPECT_NE(c.find("--no-surface-tension"), std::string::npos) << c;
    EXPECT_NE(c.find("--bed-contact perfect"), std::string::npos) << c;
    s.bed_contact_w_m2_k = 300.0;
    s.bed_surface = scenes::load_bed_surface(std::string(ROADFUSE_SOURCE_DIR) + "/materials/bed-pei-steel.toml");
    c = rerun_command(s, spacing_m);
    EXPECT_NE(c.find("--bed-contact 300"), std::string::npos) << c;
    EXPECT_NE(c.find("--bed-surface " + s.bed_surface->file), std::string::npos) << c;
}

}  // namespace
}  // namespace roadfuse::planning
