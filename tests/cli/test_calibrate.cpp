#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"

namespace roadfuse::test {
namespace {

TEST(CalibrateCli, SingleMeasurementJsonHasTheDocumentedKeys) {
    const auto r = run_cli("calibrate --area 0.179 --speed 18 --nozzle 0.4 --commanded-area 0.2 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["ejection_speed_mm_s"].get<double>(), 25.64, 0.005);
    EXPECT_NEAR(j["flow_ratio"].get<double>(), 0.895, 1e-9);
    EXPECT_NEAR(j["area_mm2"].get<double>(), 0.179, 1e-12);
    EXPECT_NEAR(j["print_speed_mm_s"].get<double>(), 18.0, 1e-12);
    EXPECT_NEAR(j["nozzle_diameter_mm"].get<double>(), 0.4, 1e-12);
    EXPECT_EQ(j["schema_version"], 1);
    EXPECT_TRUE(j.contains("roadfuse_version"));
}

TEST(CalibrateCli, EPerMmWithFilamentDiameterGivesTheFlowRatio) {
    // 0.05 mm of 1.75 mm filament per mm = 0.120264 mm^2 commanded.
    const auto r = run_cli("calibrate --area 0.12 --speed 18 --e-per-mm 0.05 --filament-diameter 1.75 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NEAR(nlohmann::json::parse(r.out)["flow_ratio"].get<double>(), 0.12 / 0.1202641, 1e-5);
}

TEST(CalibrateCli, TextOutputNamesEq20) {
    const auto r = run_cli("calibrate --area 0.145 --speed 18 --nozzle 0.4");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("20.77"), std::string::npos) << r.out;
}

TEST(CalibrateCli, CsvWritesACalibrationFile) {
    const auto out = std::filesystem::temp_directory_path() / "roadfuse-cli-cal.toml";
    std::filesystem::remove(out);
    const auto r = run_cli("calibrate --csv " + std::string(ROADFUSE_SOURCE_DIR) +
                           "/calibration/paper-onyx-single-road.csv -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("25.64"), std::string::npos);
    EXPECT_NE(r.out.find("21.63"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(out));
    std::filesystem::remove(out);
}

TEST(CalibrateCli, BadValuesExitTwoWithAMessage) {
    for (const char* args : {"--area 0 --speed 18", "--area -0.1 --speed 18", "--area 0.1 --speed 0",
                             "--area 0.1 --speed 18 --nozzle -1", "--area nan --speed 18",
                             "--area 0.1", "--speed 18"}) {
        const auto r = run_cli(std::string("calibrate ") + args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_FALSE(r.err.empty()) << args;
    }
}

TEST(CalibrateCli, CsvErrorsNameFileAndRow) {
    const auto p = std::filesystem::temp_directory_path() / "roadfuse-cli-bad.csv";
    {
        std::ofstream(p) << "nozzle_height_mm,area_mm2,speed_mm_s\n0.2,0.1,18\n0.2,x,18\n";
    }
    const auto r = run_cli("calibrate --csv " + p.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(p.string() + ":3:"), std::string::npos) << r.err;
    std::filesystem::remove(p);
    const auto missing = run_cli("calibrate --csv /nonexistent.csv");
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("/nonexistent.csv"), std::string::npos);
}

}  // namespace
}  // namespace roadfuse::test
