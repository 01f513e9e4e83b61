#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace roadfuse {
namespace {
namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() / ("roadfuse-atomic-" + std::to_string(::getpid()));
    void SetUp() override { fs::create_directories(dir); }
    void TearDown() override { fs::remove_all(dir); }
    std::string read(const fs::path& p) {
        std::ifstream in(p);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    std::size_t entries() {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
};

TEST_F(AtomicFile, WritesAndReplacesContent) {
    const fs::path p = dir / "out.txt";
    write_file_atomic(p, "first");
    write_file_atomic(p, "second");
    EXPECT_EQ(read(p), "second");
    EXPECT_EQ(entries(), 1u);  // no temporary left behind
}

TEST_F(AtomicFile, AFailingWriterLeavesTheOldFileAndNoTemporary) {
    const fs::path p = dir / "out.txt";
    write_file_atomic(p, "kept");
    EXPECT_THROW(write_file_atomic(p,
                                   [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("interrupted");
                                   }),
                 std::runtime_error);
    EXPECT_EQ(read(p), "kept");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, MissingDirectoryIsAnInputErrorNamingThePath) {
    try {
        write_file_atomic(dir / "no" / "such" / "out.txt", "x");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("out.txt"), std::string::npos);
    }
}

}  // namespace
}  // namespace roadfuse
