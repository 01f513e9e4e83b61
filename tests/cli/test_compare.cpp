#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"
#include "cli/synthetic_photo.hpp"

namespace roadfuse::test {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("roadfuse-compare-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / name;
}

Photo road_at(double cx, double cy) {
    Photo p;
    p.width = 320;
    p.height = 200;
    p.roads.push_back({cx, cy, 200, 80});
    p.noise = 0.01;
    return p;
}

nlohmann::json compare_json(const std::string& args) {
    const auto r = run_cli("compare " + args + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(CompareCli, WithItselfOneAndWithItsNegativeMinusOne) {
    const fs::path a = scratch("a.pgm"), neg = scratch("neg.pgm");
    road_at(160, 100).write_pgm(a.string());
    road_at(160, 100).write_pgm(neg.string(), 16, true);
    const auto same = compare_json(a.string() + " " + a.string());
    EXPECT_NEAR(same["zncc"].get<double>(), 1.0, 1e-9);
    EXPECT_EQ(same["offset_px"], nlohmann::json::array({0, 0}));
    const auto inv = compare_json(a.string() + " " + neg.string());
    EXPECT_NEAR(inv["zncc"].get<double>(), -1.0, 1e-4);  // 8 vs 16 bit rounding
    EXPECT_TRUE(inv["um_per_px"].is_null());
}

TEST(CompareCli, AlignsATranslatedPhoto) {
    const fs::path a = scratch("sim.pgm"), b = scratch("photo.pgm");
    road_at(160, 100).write_pgm(a.string());
    road_at(183, 91).write_pgm(b.string());
    const auto j = compare_json(a.string() + " " + b.string() + " --um-per-px-a 2 --um-per-px-b 2");
    EXPECT_EQ(j["offset_px"], nlohmann::json::array({23, -9}));
    EXPECT_GT(j["zncc"].get<double>(), 0.99);
    EXPECT_DOUBLE_EQ(j["um_per_px"].get<double>(), 2.0);
}

TEST(CompareCli, SegmentedMasksOfOppositeContrastsAgree) {
    Photo dark = road_at(160, 100);
    dark.road = 0.2;
    dark.resin = 0.8;
    const fs::path a = scratch("bright.pgm"), b = scratch("dark.pgm");
    road_at(160, 100).write_pgm(a.string());
    dark.write_pgm(b.string());
    EXPECT_LT(compare_json(a.string() + " " + b.string())["zncc"].get<double>(), -0.99);
    EXPECT_GT(compare_json(a.string() + " " + b.string() + " --segment")["zncc"].get<double>(), 0.99);
}

TEST(CompareCli, UniformImageIsAnError) {
    const fs::path a = scratch("road.pgm"), flat = scratch("flat.pgm");
    road_at(160, 100).write_pgm(a.string());
    Photo f = road_at(160, 100);
    f.roads.clear();
    f.noise = 0;
    f.write_pgm(flat.string());
    const auto r = run_cli("compare " + a.string() + " " + flat.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no variance"), std::string::npos) << r.err;
    const auto missing = run_cli("compare " + a.string() + " /nonexistent/b.png");
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;
    EXPECT_EQ(run_cli("compare " + a.string()).exit_code, 2);
}

}  // namespace
}  // namespace roadfuse::test
