// End-to-end: `roadfuse simulate` lays the paper's road B at coarse fidelity, prints the
// summary JSON, writes summary.json, final.csv, the VTK series and the PNGs, and refuses
// impossible parameters with exit 2 naming the option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"

namespace roadfuse::test {
namespace {

namespace fs = std::filesystem;

TEST(Simulate, RoadBWritesSummaryCsvFramesAndPictures) {
    const fs::path dir = fs::temp_directory_path() / ("roadfuse-simulate-" + std::to_string(::getpid()));
    const CliResult r = run_cli("simulate --height 0.212 --area 0.145 --speed 18 --fidelity coarse "
                                "--frames 4 --json --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* k : {"scene", "fidelity", "particle_spacing_mm", "particles", "steps",
                          "simulated_time_s", "wall_s", "stop_reason", "final_area_mm2",
                          "expected_area_mm2", "area_error", "width_mm", "height_mm",
                          "schema_version", "roadfuse_version"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["scene"], "road");
    EXPECT_EQ(j["fidelity"], "coarse");
    EXPECT_NEAR(j["expected_area_mm2"].get<double>(), 0.145, 1e-9);
    EXPECT_LT(std::abs(j["area_error"].get<double>()), 0.02);
    EXPECT_EQ(j["stop_reason"], "solidified");
    EXPECT_FALSE(j.contains("gap"));
    EXPECT_EQ(nlohmann::json::parse(read_text(dir / "summary.json"))["steps"], j["steps"]);
    const std::string csv = read_text(dir / "final.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "x_mm,y_mm,T_c,liquid_fraction,kind");
    EXPECT_EQ(static_cast<long>(std::count(csv.begin(), csv.end(), '\n')),
              j["particles"].get<long>() + 1);
    EXPECT_EQ(csv.find("nan"), std::string::npos);
    const std::string pvd = read_text(dir / "simulation.pvd");
    std::size_t datasets = 0;
    for (auto at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1))
        ++datasets;
    EXPECT_EQ(datasets, 4u);  // --frames 4
    ASSERT_TRUE(fs::exists(dir / "frames" / "frame_0000.vtp"));
    const std::string vtp = read_text(dir / "frames" / "frame_0000.vtp");
    for (const char* field : {"temperature_c", "liquid_fraction", "pressure_pa", "velocity_mm_s",
                              "viscosity_pa_s", "kind"})
        EXPECT_NE(vtp.find(std::string("Name=\"") + field + "\""), std::string::npos) << field;
    EXPECT_TRUE(fs::exists(dir / "silhouette.png"));
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(dir))
        pngs += e.path().extension() == ".png" && e.path().filename().string().rfind("snapshot_", 0) == 0;
    EXPECT_EQ(pngs, 6);  // temperature and liquid fraction at three times
    fs::remove_all(dir);
}

// The experimental coupled step (velocity and pressure in one system) runs the deposition
// scene: the flag reaches the solver and the nozzle's pistons deliver (they are moving walls,
// which the coupled step must advance itself). 100 steps only: longer coupled scene runs are
// not yet robust (README, deposition scenes).
TEST(Simulate, CoupledStokesRunsTheScene) {
    const CliResult r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse "
                                "--coupled-stokes --max-steps 100 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["coupled_stokes"], true);
    EXPECT_EQ(j["steps"], 100);
    EXPECT_GE(j["inflow_particles"].get<int>(), 10);  // measured 28 (the split step: 28 too)
}

TEST(Simulate, ImpossibleParametersExitTwoNamingTheOption) {
    CliResult r = run_cli("simulate --height 0.6 --area 0.02 --speed 18");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--area"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cannot reach the nozzle face"), std::string::npos) << r.err;
    r = run_cli("simulate --height 0.05 --area 0.1 --speed 18");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--height"), std::string::npos) << r.err;
    r = run_cli("simulate --height 0.2 --area 0.12 --speed 18 --spacing 0");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--spacing"), std::string::npos) << r.err;
    r = run_cli("simulate --height 0.2 --area 0.12 --speed 18 --fidelity ultra");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--fidelity"), std::string::npos) << r.err;
    r = run_cli("simulate --height 0.2 --speed 18");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--area"), std::string::npos) << r.err;
    r = run_cli("simulate --height 0.2 --area 0.12 --speed 18 --bed-contact 0");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--bed-contact"), std::string::npos) << r.err;
}

// --bed-surface: the bundled PEI-on-steel file builds its film rows (reported in the summary);
// its contact conductance is reported, and --bed-contact overrides it; a bad file exits 2
// with FILE:LINE.
TEST(Simulate, BedSurfaceFileIsReadAndItsErrorsExitTwo) {
    const std::string pei = std::string(ROADFUSE_SOURCE_DIR) + "/materials/bed-pei-steel.toml";
    CliResult r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse "
                          "--json --bed-surface " + pei);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["bed_surface"]["name"], "pei-steel");
    EXPECT_EQ(j["bed_surface"]["layers"][0]["rows"], 7);
    EXPECT_EQ(j["bed_surface"]["layers"][1]["plate"], true);
    EXPECT_EQ(j["stop_reason"], "solidified");
    EXPECT_EQ(j["bed_contact_w_m2_k"], 1000.0);
    EXPECT_EQ(j["bed_contact_source"], pei);
    EXPECT_EQ(j["bed_surface"]["contact_conductance_w_m2_k"], 1000.0);
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse --json "
                "--max-steps 3 --bed-contact 300 --bed-surface " + pei);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto o = nlohmann::json::parse(r.out);
    EXPECT_EQ(o["bed_contact_w_m2_k"], 300.0);
    EXPECT_EQ(o["bed_contact_source"], "--bed-contact");
    // 'perfect' overrides the file's contact (which the surface still reports); the text
    // summary names the surface and the contact.
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse --json "
                "--max-steps 3 --bed-contact perfect --bed-surface " + pei);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto perfect = nlohmann::json::parse(r.out);
    EXPECT_TRUE(perfect["bed_contact_w_m2_k"].is_null()) << perfect["bed_contact_w_m2_k"];
    EXPECT_EQ(perfect["bed_contact_source"], "--bed-contact perfect");
    EXPECT_EQ(perfect["bed_surface"]["contact_conductance_w_m2_k"], 1000.0);
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse "
                "--max-steps 3 --bed-surface " + pei);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("pei-steel"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1000 (" + pei + ")"), std::string::npos) << r.out;
    // No heat is solved with --physics flow: no contact is in effect.
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse --json "
                "--max-steps 3 --physics flow --bed-surface " + pei);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(nlohmann::json::parse(r.out)["bed_contact_w_m2_k"].is_null());
    // The defaults: the plate's surface through the estimated contact, with surface tension;
    // --no-surface-tension and --bed-contact perfect give the idealised scene.
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse --json --max-steps 3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto plain = nlohmann::json::parse(r.out);
    EXPECT_EQ(plain["bed_contact_w_m2_k"], 1000.0);
    EXPECT_NE(plain["bed_contact_source"].get<std::string>().find("default estimate"), std::string::npos);
    EXPECT_EQ(plain["surface_tension"], true);
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --fidelity coarse --json --max-steps 3 "
                "--no-surface-tension --bed-contact perfect");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto ideal = nlohmann::json::parse(r.out);
    EXPECT_TRUE(ideal["bed_contact_w_m2_k"].is_null());
    EXPECT_EQ(ideal["surface_tension"], false);
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --bed-contact nearly");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--bed-contact nearly"), std::string::npos) << r.err;
    const fs::path bad = fs::temp_directory_path() / ("roadfuse-bed-" + std::to_string(::getpid()) + ".toml");
    {
        std::ofstream f(bad);
        f << "name = \"x\"\n[[layer]]\nname = \"film\"\nthickness_mm = 0\n";
    }
    r = run_cli("simulate --height 0.179 --area 0.1185 --speed 18 --bed-surface " + bad.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(bad.string() + ":4:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("thickness_mm"), std::string::npos) << r.err;
    fs::remove(bad);
}

}  // namespace
}  // namespace roadfuse::test
