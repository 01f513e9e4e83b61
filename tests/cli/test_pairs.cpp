// End-to-end tests of `roadfuse pairs`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"

namespace roadfuse::test {
namespace {

namespace fs = std::filesystem;

std::string corpus(const char* name) {
    return std::string(ROADFUSE_SHARED_DIR) + "/gcode-corpus/" + name;
}

fs::path write_temp(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("roadfuse-pairs-" + std::to_string(::getpid()) + name);
    std::ofstream(p) << text;
    return p;
}

TEST(CliPairs, TextShowsSlicerLayersAndIntendedSpacing) {
    const auto r = run_cli("pairs " + corpus("prusaslicer-2.8.1-minicube-mk4s-0.2mm.gcode"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("PrusaSlicer 2.8.1"), std::string::npos);
    EXPECT_NE(r.out.find("layers     31"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Perimeter / External perimeter"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("intended"), std::string::npos);
}

TEST(CliPairs, JsonHasTheDocumentedKeys) {
    const auto r = run_cli("pairs --json --layer 5 " + corpus("cura-5.9.1-k1max-0.2mm.gcode"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* k : {"schema_version", "slicer", "layers", "roads", "pairs", "summary"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["slicer"]["name"], "Cura");
    ASSERT_FALSE(j["pairs"].empty());
    for (const auto& p : j["pairs"]) {
        EXPECT_EQ(p["layer"], 5);
        for (const char* k : {"z_mm", "layer_height_mm", "spacing_mm", "overlap_mm", "delay_s"})
            EXPECT_TRUE(p[k].is_number()) << k;
        for (const char* k : {"area_mm2", "speed_mm_s", "features", "lines"})
            EXPECT_EQ(p[k].size(), 2u) << k;
        EXPECT_NEAR(p["layer_height_mm"].get<double>(), 0.2, 1e-6);
    }
}

TEST(CliPairs, OptionsChangeTheResultAndCsvIsWritten) {
    const std::string g = "M83\nG1 X0 Y0 F600\nG1 X10 Y0 E0.5\nG1 X10 Y0.9\nG1 X0 Y0.9 E0.5\n";
    const auto file = write_temp("a.gcode", g);
    const auto none = run_cli("pairs --json " + file.string());
    ASSERT_EQ(none.exit_code, 0) << none.err;
    EXPECT_TRUE(nlohmann::json::parse(none.out)["pairs"].empty());
    const fs::path csv = file.string() + ".csv";
    const auto wide = run_cli("pairs --json --max-spacing 1.0 --filament-diameter 1.75 --csv " +
                              csv.string() + " " + file.string());
    ASSERT_EQ(wide.exit_code, 0) << wide.err;
    const auto j = nlohmann::json::parse(wide.out);
    ASSERT_EQ(j["pairs"].size(), 1u);
    EXPECT_NEAR(j["pairs"][0]["spacing_mm"].get<double>(), 0.9, 1e-5);
    const std::string table = read_text(csv);
    EXPECT_EQ(table.rfind("layer,z_mm,layer_height_mm,spacing_mm", 0), 0u);
    EXPECT_NE(table.find("0.9000"), std::string::npos);
    fs::remove(file);
    fs::remove(csv);
}

TEST(CliPairs, BadInputExitsTwoWithFileAndLine) {
    const auto file = write_temp("bad.gcode", "G1 X1 F600\nG1 X2 Ynan\n");
    const auto r = run_cli("pairs " + file.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(file.string() + ":2:"), std::string::npos) << r.err;
    fs::remove(file);
    EXPECT_EQ(run_cli("pairs /nonexistent.gcode").exit_code, 2);
    EXPECT_EQ(run_cli("pairs --layers 5-2 " + corpus("prusaslicer-2.8.1-minicube-mk4s-0.2mm.gcode")).exit_code, 2);
    EXPECT_EQ(run_cli("pairs --nozzle -1 " + corpus("prusaslicer-2.8.1-minicube-mk4s-0.2mm.gcode")).exit_code, 2);
}

}  // namespace
}  // namespace roadfuse::test
