#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_cli.hpp"

namespace roadfuse::test {
namespace {

TEST(MaterialsCli, ListNamesEveryBundledMaterial) {
    const auto r = run_cli("materials list");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* n : {"onyx", "pa6", "pla", "petg"}) EXPECT_NE(r.out.find(n), std::string::npos);
}

TEST(MaterialsCli, ShowJsonHasTheDocumentedKeys) {
    const auto r = run_cli("materials show onyx --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["name"], "onyx");
    EXPECT_NEAR(j["composite"]["density_kg_m3"].get<double>(), 1206.2, 0.5);
    EXPECT_NEAR(j["composite"]["max_liquid_fraction"].get<double>(), 0.879, 1e-12);
    for (const char* k : {"specific_heat_j_kg_k", "conductivity_w_m_k", "latent_heat_j_m3"})
        EXPECT_TRUE(j["composite"].contains(k)) << k;
    EXPECT_TRUE(j["matrix"].contains("density_kg_m3"));
    EXPECT_TRUE(j["fibre"].contains("density_kg_m3"));
    EXPECT_TRUE(j["fibre"].contains("volume_fraction"));
}

TEST(MaterialsCli, WorksFromAnyDirectory) {
    const auto r = run_cli("materials show pla --json");
    ASSERT_EQ(r.exit_code, 0);
    EXPECT_EQ(nlohmann::json::parse(r.out)["source"], "embedded:pla");
}

TEST(MaterialsCli, UserFileWithBadValueExitsTwoNamingFileLineKey) {
    const auto p = std::filesystem::temp_directory_path() / "roadfuse-bad-material.toml";
    {
        std::ifstream in(std::string(ROADFUSE_SOURCE_DIR) + "/materials/onyx.toml");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const auto pos = text.find("melt_density_kg_m3 = 990.0");
        ASSERT_NE(pos, std::string::npos);
        text.replace(pos, 26, "melt_density_kg_m3 = -990.0");
        std::ofstream(p) << text;
    }
    const auto r = run_cli("materials show " + p.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(p.string() + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("matrix.melt_density_kg_m3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("-990"), std::string::npos) << r.err;
    std::filesystem::remove(p);
}

TEST(MaterialsCli, UnknownMaterialExitsTwo) {
    EXPECT_EQ(run_cli("materials show unobtainium").exit_code, 2);
    EXPECT_EQ(run_cli("materials").exit_code, 2);
    EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
}

}  // namespace
}  // namespace roadfuse::test
