#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "clog/nozzle.hpp"
#include "core/error.hpp"

namespace roadfuse::clog {
namespace {

TEST(Profile, SmoothedWallEqualsThePolylineOutsideTheFilletsAndIsContinuous) {
    const Profile p({{-2e-3, 1e-3}, {-0.775e-3, 1e-3}, {0.0, 0.225e-3}, {0.6e-3, 0.225e-3}},
                    50e-6);
    EXPECT_DOUBLE_EQ(p.radius(-1.5e-3), 1e-3);
    EXPECT_NEAR(p.radius(-0.4e-3), 0.225e-3 + 0.4e-3, 1e-15);
    EXPECT_DOUBLE_EQ(p.radius(0.3e-3), 0.225e-3);
    EXPECT_NEAR(p.slope(-0.4e-3), -1.0, 1e-12);
    for (double z = -2e-3; z < 0.6e-3; z += 1e-6) {
        const double h = 1e-9;
        EXPECT_NEAR((p.radius(z + h) - p.radius(z - h)) / (2 * h), p.slope(z), 1e-5) << z;
        EXPECT_LE(p.radius(z), 1e-3 + 1e-15);
    }
}

TEST(Profile, InsertTakesTheInnerWall) {
    NozzleGeometry g;
    g.insert = {{-3e-3, 1.0e-3}, {0.0, 0.225e-3}};
    const Profile p = make_profile(g, -4e-3, 0.0);
    EXPECT_NEAR(p.radius(-1.5e-3), 1.0e-3 - 1.5 * 0.775e-3 / 3.0, 1e-12);
    EXPECT_NEAR(p.radius(-3.5e-3), 1.0e-3, 1e-15);
    g.insert = {{-3e-3, 0.5e-3}, {0.0, 0.225e-3}};  // starts inside the bore: a step
    EXPECT_THROW(make_profile(g, -4e-3, 0.0), InputError);
}

TEST(Profile, ReadsInsertCsvAndNamesBadRows) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("roadfuse-insert-" + std::to_string(::getpid()) + ".csv");
    std::ofstream(path) << "height_mm,radius_mm\n3.0,1.0\n0.0,0.225\n";
    const auto v = read_insert_csv(path.string());
    ASSERT_EQ(v.size(), 2u);
    EXPECT_DOUBLE_EQ(v[0].z_m, -3e-3);
    EXPECT_DOUBLE_EQ(v[1].r_m, 0.225e-3);
    std::ofstream(path) << "height_mm,radius_mm\n3.0,1.0\n0.0,-0.2\n";
    try {
        read_insert_csv(path.string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(":3: "), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace roadfuse::clog
