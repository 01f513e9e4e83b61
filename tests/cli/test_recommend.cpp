// End-to-end tests of `roadfuse recommend` at geometric fidelity.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"

namespace roadfuse::test {
namespace {

const std::string kCaseE = "recommend --height 0.179 --area 0.1185 --speed 18";

TEST(CliRecommend, CaseEJsonHasEveryKeyAndConsistentSpacings) {
    const auto r = run_cli(kCaseE + " --current-spacing 0.70 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j.contains("schema_version"));
    EXPECT_EQ(j["fidelity"], "geometric");
    const double critical = j["critical_spacing_mm"], full = j["full_fusion_spacing_mm"];
    const double rec = j["recommended_spacing_mm"], margin = j["margin_mm"];
    const double w = 0.1185 / 0.179 + 0.179 * (1 - std::numbers::pi / 4);  // 0.700 mm
    EXPECT_LE(critical, w);
    EXPECT_GT(critical, w - 0.005);
    EXPECT_LT(full, critical);
    EXPECT_NEAR(margin, 0.011, 1e-12);
    EXPECT_NEAR(rec, full - margin, 1e-9);
    ASSERT_TRUE(j["evaluations"].is_array());
    ASSERT_GT(j["evaluations"].size(), 3u);
    for (const auto& e : j["evaluations"]) {
        EXPECT_TRUE(e["spacing_mm"].is_number());
        EXPECT_TRUE(e["void_fraction"].is_number());
        const std::string s = e["state"];
        EXPECT_TRUE(s == "fused" || s == "partial" || s == "separated") << s;
    }
    const double h = 0.179;
    EXPECT_NEAR(j["slicer"]["prusaslicer"]["extrusion_width_mm"].get<double>(),
                rec + h * (1 - std::numbers::pi / 4), 1e-9);
    EXPECT_TRUE(j["slicer"]["prusaslicer"]["infill_overlap_percent"].is_number());
    EXPECT_NEAR(j["slicer"]["cura"]["line_width_mm"].get<double>(), rec, 1e-9);
    EXPECT_TRUE(j["slicer"]["cura"]["infill_overlap_percent"].is_number());
    EXPECT_EQ(j["current"]["state"], "partial");  // the paper: slight gaps at 0.70 mm
    EXPECT_GT(j["current"]["bottom_gap_mm"].get<double>(), 0.0);
}

TEST(CliRecommend, CaseDIsFusedAtItsSpacing) {
    const auto r =
        run_cli("recommend --height 0.172 --area 0.1295 --speed 18 --current-spacing 0.64 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["current"]["state"], "fused");
    // Bisection to 0.005 mm below the stadium width A/h + h (1 - pi/4) = 0.790 mm.
    const double w = 0.1295 / 0.172 + 0.172 * (1 - std::numbers::pi / 4);
    EXPECT_LE(j["critical_spacing_mm"].get<double>(), w);
    EXPECT_GT(j["critical_spacing_mm"].get<double>(), w - 0.005);
}

TEST(CliRecommend, WidthAndFeedGiveTheSameRoadAsItsArea) {
    // A 0.45 mm stadium at 0.2 mm has area 0.2 (0.45 - 0.2 (1 - pi/4)).
    const double area = 0.2 * (0.45 - 0.2 * (1 - std::numbers::pi / 4));
    const auto by_width = nlohmann::json::parse(
        run_cli("recommend --height 0.2 --width 0.45 --speed 40 --json").out);
    EXPECT_NEAR(by_width["road"]["area_mm2"].get<double>(), area, 1e-9);
    const double e = area / (std::numbers::pi * 1.75 * 1.75 / 4);
    const auto by_feed = nlohmann::json::parse(
        run_cli("recommend --height 0.2 --e-per-mm " + std::to_string(e) +
                " --filament-diameter 1.75 --speed 40 --json").out);
    EXPECT_NEAR(by_feed["road"]["area_mm2"].get<double>(), area, 1e-6);
    EXPECT_NEAR(by_feed["critical_spacing_mm"].get<double>(),
                by_width["critical_spacing_mm"].get<double>(), 0.006);
}

TEST(CliRecommend, CuraRectangleOptionJoinsUpToTheLineWidth) {
    const auto j = nlohmann::json::parse(
        run_cli("recommend --height 0.2 --area 0.08 --speed 40 --road-shape rectangle --json").out);
    EXPECT_EQ(j["road"]["shape"], "rectangle");
    EXPECT_NEAR(j["critical_spacing_mm"].get<double>(), 0.4, 0.005);
}

TEST(CliRecommend, GapProbabilityIsLowerAtTheRecommendedSpacing) {
    const auto r = run_cli(kCaseE +
                           " --current-spacing 0.70 --position-error 0.011 --height-error 0.005"
                           " --samples 2000 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto p = nlohmann::json::parse(r.out)["gap_probability"];
    EXPECT_EQ(p["samples"], 2000);
    EXPECT_EQ(p["model"], "geometric");
    const double at_rec = p["recommended"]["p_gap"], at_cur = p["current"]["p_gap"];
    EXPECT_GE(at_rec, 0.0);
    EXPECT_LT(at_rec, at_cur);
    EXPECT_LE(at_cur, 1.0);
}

TEST(CliRecommend, TextNamesTheSpacingsAndSlicerSettings) {
    const auto r = run_cli(kCaseE + " --current-spacing 0.72");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* s : {"critical spacing", "full-fusion spacing", "recommended spacing",
                          "PrusaSlicer / OrcaSlicer: extrusion width", "Cura: line width",
                          "separated"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(CliRecommend, WritesSvgAndPngOfTheCrossSection) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("roadfuse-recommend-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto svg = dir / "gap.svg", png = dir / "gap.png";
    const auto r = run_cli(kCaseE + " --current-spacing 0.70 --svg " + svg.string() + " --png " +
                           png.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_text(svg).find("bottom gap"), std::string::npos);
    EXPECT_EQ(read_text(png).substr(1, 3), "PNG");
    std::filesystem::remove_all(dir);
}

// The coarse MPS fidelity simulates the pair at every spacing of the search (the first road
// once): the searched spacings must bracket a join-to-separation change, lie near the road
// width, and agree with the evaluations listed.
TEST(CliRecommend, CoarseFidelitySimulatesThePairAtEachSpacing) {
    const auto r = run_cli(kCaseE + " --fidelity coarse --resolution 0.02 --position-error 0.011 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["fidelity"], "coarse");
    // The gap probability samples the surrogate built from the simulated evaluations.
    EXPECT_EQ(j["gap_probability"]["model"], "mps_surrogate");
    const double p_gap = j["gap_probability"]["recommended"]["p_gap"];
    EXPECT_GE(p_gap, 0.0);
    EXPECT_LT(p_gap, 1.0);
    const int evaluations = static_cast<int>(j["evaluations"].size());
    EXPECT_EQ(j["simulations"]["runs"].get<int>(), evaluations + 1);  // + the first road
    // The bed and physics of the runs: by default surface tension, the plate's own surface and
    // the estimated contact conductance.
    EXPECT_EQ(j["simulations"]["surface_tension"], true);
    EXPECT_TRUE(j["simulations"]["bed_surface"].is_null());
    EXPECT_EQ(j["simulations"]["bed_contact_w_m2_k"], 1000.0);
    EXPECT_NE(j["simulations"]["bed_contact_source"].get<std::string>().find("default estimate"),
              std::string::npos);
    // the simulated capillary creep is too fast: the output says the critical spacing is
    // uncertain and names the coupled solver
    const std::string note = j["simulations"]["capillary_note"];
    EXPECT_NE(note.find("uncertain"), std::string::npos);
    EXPECT_NE(note.find("--coupled-stokes"), std::string::npos);
    const double crit = j["critical_spacing_mm"], full = j["full_fusion_spacing_mm"];
    EXPECT_GT(crit, 0.55);
    EXPECT_LT(crit, 0.85);
    EXPECT_LE(full, crit);
    bool joined = false, separated = false;
    for (const auto& e : j["evaluations"]) {
        const double s = e["spacing_mm"];
        if (s <= crit) {
            EXPECT_NE(e["state"], "separated") << s;
        } else {
            EXPECT_EQ(e["state"], "separated") << s;
        }
        joined |= e["state"] != "separated";
        separated |= e["state"] == "separated";
        EXPECT_TRUE(std::isfinite(e["void_fraction"].get<double>()));
    }
    EXPECT_TRUE(joined && separated);
}

// A finite contact is reported with its source, in the text and the JSON.
TEST(CliRecommend, ReportsTheBedContactOfItsSimulations) {
    auto r = run_cli(kCaseE + " --fidelity coarse --resolution 0.05 --bed-contact 2000 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["simulations"]["bed_contact_w_m2_k"], 2000.0);
    EXPECT_EQ(j["simulations"]["bed_contact_source"], "--bed-contact");
    r = run_cli(kCaseE + " --fidelity coarse --resolution 0.05 --bed-contact 2000");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("contact conductance 2000 W/(m^2 K) (--bed-contact)"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("l0 = 30.0 um"), std::string::npos) << r.out;
}

// Pictures that cannot be written are refused before the spacing search, not after it.
TEST(CliRecommend, UnwritablePicturePathExitsTwoBeforeTheSearch) {
    const auto r = run_cli(kCaseE + " --fidelity coarse --svg /nonexistent-dir/gap.svg");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("/nonexistent-dir"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliRecommend, BadInputExitsTwoNamingTheOption) {
    struct Case {
        std::string args, needle;
    };
    for (const Case& c : {Case{"recommend --height 0.2 --speed 18", "--area"},
                          Case{"recommend --height -0.2 --area 0.1 --speed 18", "--height"},
                          Case{"recommend --height 0.3 --area 0.05 --speed 18", "pi h^2/4"},
                          Case{kCaseE + " --fidelity ultra", "--fidelity"},
                          Case{kCaseE + " --fidelity coarse --substrate moon", "--substrate"},
                          Case{kCaseE + " --margin 2", "--margin"},
                          Case{kCaseE + " --road-shape oval", "--road-shape"},
                          Case{kCaseE + " --current-spacing 0", "--current-spacing"},
                          Case{kCaseE + " --fidelity coarse --bed-contact -5", "--bed-contact -5"},
                          Case{kCaseE + " --coupled-stokes", "--coupled-stokes: needs a particle fidelity"},
                          Case{"recommend --height 0.2 --area 0.1 --width 0.5 --speed 18", "excludes"}}) {
        const auto r = run_cli(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.args;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << ": " << r.err;
    }
}

}  // namespace
}  // namespace roadfuse::test
