#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "check/cache.hpp"

namespace roadfuse::check {
namespace {
namespace fs = std::filesystem;

class Cache : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() / ("roadfuse-cache-" + std::to_string(::getpid()));
    void TearDown() override { fs::remove_all(dir); }
};

TEST_F(Cache, MissThenHit) {
    const ResultCache c(dir);
    nlohmann::json p;
    EXPECT_EQ(c.load("k", p), Lookup::Miss);
    ASSERT_TRUE(c.store("k", {{"state", "fused"}, {"void_fraction", 0.01}}));
    ASSERT_EQ(c.load("k", p), Lookup::Hit);
    EXPECT_EQ(p["state"], "fused");
    EXPECT_EQ(c.load("other", p), Lookup::Miss);
}

TEST_F(Cache, DamagedEntriesAreDetected) {
    const ResultCache c(dir);
    ASSERT_TRUE(c.store("k", {{"void_fraction", 0.01}}));
    const fs::path entry = c.entry_path("k");
    std::string text;
    {
        std::ifstream in(entry);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    nlohmann::json p;
    // A changed value (checksum mismatch), a truncated file, garbage.
    std::string changed = text;
    changed.replace(changed.find("0.01"), 4, "0.02");
    for (const std::string& bad : {changed, text.substr(0, text.size() / 2), std::string("\x01\x02")}) {
        std::ofstream(entry, std::ios::trunc) << bad;
        EXPECT_EQ(c.load("k", p), Lookup::Corrupt);
    }
    // Recomputed and stored again: a hit.
    ASSERT_TRUE(c.store("k", {{"void_fraction", 0.01}}));
    EXPECT_EQ(c.load("k", p), Lookup::Hit);
}

TEST_F(Cache, ConcurrentWritersNeverLeaveAPartialEntry) {
    const ResultCache c(dir);
    nlohmann::json big = nlohmann::json::array();
    for (int i = 0; i < 20000; ++i) big.push_back(i);
    std::vector<std::thread> writers;
    for (int t = 0; t < 4; ++t)
        writers.emplace_back([&] {
            for (int i = 0; i < 20; ++i) c.store("k", {{"data", big}});
        });
    int corrupt = 0;
    for (int i = 0; i < 200; ++i) {
        nlohmann::json p;
        if (c.load("k", p) == Lookup::Corrupt) ++corrupt;
    }
    for (auto& w : writers) w.join();
    EXPECT_EQ(corrupt, 0);
    nlohmann::json p;
    EXPECT_EQ(c.load("k", p), Lookup::Hit);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 1);  // no temporaries left
}

TEST(CacheHash, StableValues) {
    EXPECT_EQ(hex64(fnv1a64("")), "cbf29ce484222325");
    EXPECT_EQ(hex64(fnv1a64("a")), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace roadfuse::check
