#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calibration/calibration.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace roadfuse::calibration {
namespace {
namespace fs = std::filesystem;

class CalibrationFiles : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() / ("roadfuse-cal-" + std::to_string(::getpid()));
    void SetUp() override { fs::create_directories(dir); }
    void TearDown() override { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }
    std::string error_of(const std::string& csv) {
        try {
            read_measurements_csv(write("m.csv", csv), 0.4e-3);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(CalibrationFiles, ThePaperTableGivesEq20Speeds) {
    const auto ms = read_measurements_csv(
        std::string(ROADFUSE_SOURCE_DIR) + "/calibration/paper-onyx-single-road.csv", 0.4e-3);
    ASSERT_EQ(ms.size(), 3u);
    const Calibration c = calibrate(ms);
    EXPECT_EQ(c.results[0].measurement.label, "A");
    EXPECT_NEAR(c.results[0].ejection_speed_m_s * 1e3, 25.64, 0.005);
    EXPECT_NEAR(c.results[1].ejection_speed_m_s * 1e3, 20.77, 0.005);
    EXPECT_NEAR(c.results[2].ejection_speed_m_s * 1e3, 21.63, 0.005);
    EXPECT_FALSE(c.mean_flow_ratio);
    EXPECT_FALSE(c.fit);
    EXPECT_DOUBLE_EQ(flow_ratio_at(c, 1e-9), 1.0);
}

TEST_F(CalibrationFiles, FitsTheFlowRatioAgainstVolumetricFlow) {
    // Slip grows with flow: ratio = 1.0 - 0.01 x Q[mm^3/s], exactly.
    std::string csv = "nozzle_height_mm,area_mm2,speed_mm_s,commanded_area_mm2\n";
    for (double speed : {10.0, 20.0, 40.0, 80.0}) {
        const double commanded = 0.12;
        const double q = commanded * speed;
        csv += "0.2," + std::to_string(commanded * (1.0 - 0.01 * q)) + "," +
               std::to_string(speed) + "," + std::to_string(commanded) + "\n";
    }
    const Calibration c = calibrate(read_measurements_csv(write("fit.csv", csv), 0.4e-3));
    ASSERT_TRUE(c.fit);
    EXPECT_NEAR(c.fit->intercept, 1.0, 1e-5);
    EXPECT_NEAR(c.fit->slope_s_per_m3 * 1e-9, -0.01, 1e-6);
    EXPECT_NEAR(c.fit->r_squared, 1.0, 1e-6);
    EXPECT_EQ(c.fit->points, 4);
    EXPECT_NEAR(flow_ratio_at(c, 0.12 * 20 * 1e-9), 1.0 - 0.024, 1e-5);
    // Outside the measured range the fit is not extrapolated.
    EXPECT_NEAR(flow_ratio_at(c, 1.0), 1.0 - 0.01 * 0.12 * 80, 1e-5);
}

TEST_F(CalibrationFiles, CalibrationFileRoundTrips) {
    std::string csv =
        "label,nozzle_height_mm,area_mm2,speed_mm_s,commanded_area_mm2,nozzle_mm\n"
        "a,0.2,0.10,20,0.11,0.4\nb,0.2,0.09,40,0.11,0.6\n";
    Calibration c = calibrate(read_measurements_csv(write("rt.csv", csv), 0.4e-3));
    const std::string path = (dir / "cal.toml").string();
    write_file_atomic(path, calibration_to_toml(c));
    const Calibration back = load_calibration(path);
    ASSERT_EQ(back.results.size(), 2u);
    EXPECT_EQ(back.results[1].measurement.label, "b");
    EXPECT_NEAR(back.results[1].measurement.nozzle_diameter_m, 0.6e-3, 1e-12);
    EXPECT_NEAR(*back.mean_flow_ratio, *c.mean_flow_ratio, 1e-12);
    EXPECT_NEAR(back.fit->slope_s_per_m3, c.fit->slope_s_per_m3, 1e-3 * std::abs(c.fit->slope_s_per_m3));
}

TEST_F(CalibrationFiles, MissingColumnIsNamed) {
    const std::string err = error_of("nozzle_height_mm,speed_mm_s\n0.2,18\n");
    EXPECT_NE(err.find("missing column 'area_mm2'"), std::string::npos) << err;
}

TEST_F(CalibrationFiles, NonNumberNamesTheRowAndColumn) {
    const std::string err = error_of("nozzle_height_mm,area_mm2,speed_mm_s\n0.2,0.1,18\n0.2,abc,18\n");
    EXPECT_NE(err.find("m.csv:3: "), std::string::npos) << err;
    EXPECT_NE(err.find("'abc'"), std::string::npos) << err;
    EXPECT_NE(err.find("area_mm2"), std::string::npos) << err;
}

TEST_F(CalibrationFiles, NonPositiveValueNamesTheRow) {
    const std::string err = error_of("nozzle_height_mm,area_mm2,speed_mm_s\n0.2,0.1,0\n");
    EXPECT_NE(err.find("m.csv:2: speed_mm_s = 0"), std::string::npos) << err;
    EXPECT_NE(error_of("nozzle_height_mm,area_mm2,speed_mm_s\n0.2,nan,18\n"), "");
}

TEST_F(CalibrationFiles, NotACalibrationFileIsRefused) {
    EXPECT_THROW(load_calibration(write("x.toml", "a = 1\n")), InputError);
    EXPECT_THROW(load_calibration(write("y.toml", "a = [\n")), InputError);
}

}  // namespace
}  // namespace roadfuse::calibration
