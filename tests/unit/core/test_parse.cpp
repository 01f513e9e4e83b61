#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace roadfuse {
namespace {

TEST(ParseFinite, AcceptsNumbersWithSpacesAndSigns) {
    EXPECT_DOUBLE_EQ(parse_finite(" 0.25 ", {}), 0.25);
    EXPECT_DOUBLE_EQ(parse_finite("+1e-3", {}), 1e-3);
    EXPECT_DOUBLE_EQ(parse_finite("-7", {}), -7.0);
}

TEST(ParseFinite, RefusesTextNanAndInfinityNamingTheLocation) {
    for (const char* bad : {"", "abc", "1.2.3", "nan", "inf", "-inf", "1e999", "0.4mm"}) {
        try {
            parse_finite(bad, {"m.csv", 7, "area_mm2"});
            FAIL() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind("m.csv:7: ", 0), 0u) << what;
            EXPECT_NE(what.find("area_mm2"), std::string::npos) << what;
        }
    }
}

class CsvFile : public ::testing::Test {
protected:
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("roadfuse-csv-" + std::to_string(::getpid()));
    void write(const std::string& text) { std::ofstream(path) << text; }
    void TearDown() override { std::filesystem::remove(path); }
};

TEST_F(CsvFile, ReadsHeaderRowsAndLineNumbersSkippingComments) {
    write("# comment\nlabel, area_mm2\n\nA, 0.179\nB,0.145\n");
    const CsvTable t = read_csv(path.string());
    ASSERT_EQ(t.columns.size(), 2u);
    EXPECT_EQ(t.columns[1], "area_mm2");
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.row_lines[0], 4);
    EXPECT_EQ(t.row_lines[1], 5);
    EXPECT_DOUBLE_EQ(t.number(1, t.require_column("area_mm2")), 0.145);
}

TEST_F(CsvFile, MissingColumnAndRaggedRowsAreInputErrors) {
    write("a,b\n1,2\n3\n");
    EXPECT_THROW(read_csv(path.string()), InputError);
    write("a,b\n1,2\n");
    const CsvTable t = read_csv(path.string());
    EXPECT_EQ(t.column("c"), -1);
    EXPECT_THROW(t.require_column("c"), InputError);
}

TEST(Csv, UnreadableFileIsAnInputError) {
    EXPECT_THROW(read_csv("/nonexistent/dir/file.csv"), InputError);
}

}  // namespace
}  // namespace roadfuse
