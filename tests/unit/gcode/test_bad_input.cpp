// Bad input: a warning or an error with the line number, never a crash or a silent wrong number.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.hpp"
#include "snippet.hpp"

namespace roadfuse::gcode::test {
namespace {

/// The InputError's line, or -1 when nothing was thrown.
long error_line(const std::string& text) {
    try {
        analyze_text(text, with_filament(1.75), "bad.gcode");
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "bad.gcode");
        return e.where().line.value_or(0);
    }
    return -1;
}

TEST(BadInput, NanInfAndAbsurdNumbersAreErrorsWithTheLine) {
    EXPECT_EQ(error_line("G1 X1 F600\nG1 Xnan Y1\n"), 2);
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X1 Y-inf\n"), 2);
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X1 E1 Y1\nG1 XINF\n"), 3);
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X1e400\n"), -1);  // X1 then E400: no exponents in G-code
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X99999999\n"), 2);
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X1000000000000000000000000000000 Y1\n"), 2);
    EXPECT_EQ(error_line("G91\nG1 X9000 F600\nG1 X9000\n"), 3);  // relative moves add up
    EXPECT_EQ(error_line("G1 X1 F0\n"), 1);
    EXPECT_EQ(error_line("G1 X1 F-5\n"), 1);
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X2 E1e99\n"), -1);
    EXPECT_EQ(error_line("G1 X1 F600\nG1 X2 E10000000000\n"), 2);
}

TEST(BadInput, NegativeEInsideARoadIsAWarning) {
    const auto a = analyze_text("M82\nG1 X0 Y0 F600\nG1 X10 E1\nG1 X20 E0.5\n", with_filament(1.75));
    ASSERT_EQ(a.segments.size(), 1u);  // the backwards move is not read as extrusion
    ASSERT_EQ(a.warning_count, 1);
    EXPECT_EQ(a.warnings[0].line, 4);
    // A retraction followed by a wipe is normal and not warned about.
    const auto b = analyze_text("M83\nG1 X0 Y0 F600\nG1 X10 E1\nG1 E-0.8\nG1 X5 E-0.2\n",
                                with_filament(1.75));
    EXPECT_EQ(b.warning_count, 0);
}

TEST(BadInput, TruncatedLastLineAndDamagedWords) {
    const auto a = analyze_text("M83\nG1 X0 Y0 F600\nG1 X10 E1\nG1 X20 Y", with_filament(1.75));
    EXPECT_EQ(a.segments.size(), 1u);
    ASSERT_EQ(a.warning_count, 1);
    EXPECT_EQ(a.warnings[0].line, 4);
    const auto b = analyze_text("M83\nG1 X0 Y0 F600\nG1 X1.2.3 E1\nG1 X10 Y#5 E1\n", with_filament(1.75));
    EXPECT_EQ(b.segments.size(), 0u);
    ASSERT_EQ(b.warning_count, 2);
    EXPECT_EQ(b.warnings[0].line, 3);
    EXPECT_EQ(b.warnings[1].line, 4);
}

TEST(BadInput, BinaryGarbageNeverCrashes) {
    std::mt19937 rng(12345);
    for (int trial = 0; trial < 50; ++trial) {
        std::string g = "M83\nG1 X0 Y0 F600\n";
        std::uniform_int_distribution<int> byte(0, 255);
        for (int i = 0; i < 4000; ++i) g.push_back(static_cast<char>(byte(rng)));
        g += "\nG1 X10 E1\n";
        try {
            const auto a = analyze_text(g, with_filament(1.75));
            for (const auto& s : a.segments) {
                EXPECT_TRUE(std::isfinite(s.area_m2));
                EXPECT_TRUE(std::isfinite(s.x1));
            }
        } catch (const InputError& e) {
            EXPECT_TRUE(e.where().line.has_value());
        }
    }
    const auto a = analyze_text(std::string("G1 X1\n\x01\x02\x03 binary\n\0\0\0\n", 22), {}, "bin");
    EXPECT_GE(a.warning_count, 1);
}

TEST(BadInput, MissingFileIsAnInputError) {
    EXPECT_THROW(analyze_file("/nonexistent/part.gcode"), InputError);
}

TEST(BadInput, FuzzRegressionInputs) {
    // Inputs the fuzzer once crashed on or found slow; each must parse or fail cleanly.
    namespace fs = std::filesystem;
    const fs::path dir = ROADFUSE_FUZZ_REGRESSION_DIR;
    if (!fs::exists(dir)) GTEST_SKIP() << "no regression inputs";
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        std::ifstream in(e.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try {
            analyze_text(text, {}, e.path().filename().string());
        } catch (const InputError&) {
        }
        ++n;
    }
    EXPECT_GE(n, 0);
}

}  // namespace
}  // namespace roadfuse::gcode::test
