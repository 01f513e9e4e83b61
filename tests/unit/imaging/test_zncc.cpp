#include <gtest/gtest.h>
#include <tiffio.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "imaging/image.hpp"
#include "imaging/zncc.hpp"
#include "synthetic.hpp"

namespace fs = std::filesystem;
using namespace roadfuse;

namespace {

imaging::GreyImage road_image(double cx, double cy, int w = 320, int h = 200) {
    test::Micrograph m;
    m.width = w;
    m.height = h;
    m.roads.push_back({cx, cy, 180, 70, 35});
    m.noise = 0.01;
    return test::to_grey(test::render(m));
}

imaging::GreyImage negative(imaging::GreyImage g) {
    for (auto& v : g.pixels) v = 1.0f - v;
    return g;
}

fs::path temp_file(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("roadfuse-zncc-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

}  // namespace

TEST(Zncc, OfAnImageWithItselfIsOneAndWithItsNegativeMinusOne) {
    const auto g = road_image(150.5, 100.5);
    EXPECT_NEAR(imaging::zncc(g, g), 1.0, 1e-9);
    EXPECT_NEAR(imaging::zncc(g, negative(g)), -1.0, 1e-9);
    EXPECT_NEAR(imaging::compare(g, g).zncc, 1.0, 1e-9);
    const auto c = imaging::compare(g, negative(g));
    EXPECT_NEAR(c.zncc, -1.0, 1e-9);
    EXPECT_EQ(c.offset_x_px, 0);
    EXPECT_EQ(c.offset_y_px, 0);
}

TEST(Zncc, IsInvariantToGainAndOffset) {
    const auto g = road_image(150.5, 100.5);
    auto f = g;
    for (auto& v : f.pixels) v = 0.2f + 0.5f * v;
    EXPECT_NEAR(imaging::zncc(g, f), 1.0, 1e-6);
}

TEST(Zncc, UniformImagesAreAnErrorNotNaN) {
    const auto g = road_image(150.5, 100.5);
    auto flat = g;
    std::fill(flat.pixels.begin(), flat.pixels.end(), 0.5f);
    EXPECT_THROW(imaging::zncc(g, flat), InputError);
    EXPECT_THROW(imaging::compare(flat, g), InputError);
    EXPECT_THROW(imaging::zncc(g, road_image(10, 10, 100, 100)), InputError);  // sizes differ
}

TEST(Compare, FindsTheTranslation) {
    const auto a = road_image(150, 100);
    const auto b = road_image(171, 88);  // the same road 21 px right, 12 px up
    const auto c = imaging::compare(a, b);
    EXPECT_EQ(c.offset_x_px, 21);
    EXPECT_EQ(c.offset_y_px, -12);
    EXPECT_GT(c.zncc, 0.99);
    EXPECT_LT(imaging::zncc(a, b), 0.9);  // unaligned it is clearly worse
}

TEST(Compare, MatchesASmallerSimulationInsideAPhoto) {
    const auto photo = road_image(300, 210, 600, 400);
    const auto sim = road_image(120, 80, 240, 160);
    const auto c = imaging::compare(sim, photo);
    EXPECT_EQ(c.offset_x_px, 180);
    EXPECT_EQ(c.offset_y_px, 130);
    EXPECT_GT(c.zncc, 0.99);
}

TEST(Compare, BringsBothToOnePixelSize) {
    const auto photo = road_image(160, 100);       // 2 um/px
    const auto sim = imaging::resample(photo, 0.5);  // the same at 4 um/px
    imaging::CompareOptions o;
    o.um_per_px_a = 4.0;
    o.um_per_px_b = 2.0;
    const auto c = imaging::compare(sim, photo, o);
    EXPECT_NEAR(c.scale_a, 2.0, 1e-12);
    ASSERT_TRUE(c.um_per_px.has_value());
    EXPECT_DOUBLE_EQ(*c.um_per_px, 2.0);
    EXPECT_GT(c.zncc, 0.97);
}

TEST(Compare, MirrorOption) {
    // An asymmetric road: a stadium with a void on its left.
    test::Micrograph m;
    m.width = 320;
    m.height = 200;
    m.roads.push_back({160, 100, 200, 90, 45, 0, 0});
    m.noise = 0.01;
    cv::Mat f = test::render(m);
    cv::rectangle(f, cv::Rect(80, 70, 40, 30), 0.22, cv::FILLED);
    const auto a = test::to_grey(f);
    const auto b = imaging::mirrored(a);
    imaging::CompareOptions o;
    const double plain = imaging::compare(a, b, o).zncc;
    o.try_mirror = true;
    const auto c = imaging::compare(a, b, o);
    EXPECT_TRUE(c.mirrored);
    EXPECT_NEAR(c.zncc, 1.0, 1e-6);
    EXPECT_LT(plain, c.zncc - 0.02);
}

TEST(PixelSize, FromTiffResolutionTags) {
    const auto g = road_image(150, 100);
    cv::Mat u8;
    cv::Mat(g.height, g.width, CV_32F, const_cast<float*>(g.pixels.data())).convertTo(u8, CV_8U, 255);
    const fs::path p = temp_file("res.tif");
    // 5000 px per centimetre = 2 um per px.
    cv::imwrite(p.string(), u8, {cv::IMWRITE_TIFF_RESUNIT, 3, cv::IMWRITE_TIFF_XDPI, 5000,
                                 cv::IMWRITE_TIFF_YDPI, 5000});
    auto s = imaging::pixel_size_from_tags(p.string());
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->um_per_px, 2.0, 1e-6);
    EXPECT_EQ(s->source, imaging::ScaleSource::tiff_resolution);
    // 72 dpi is a print resolution, not a microscope calibration.
    cv::imwrite(p.string(), u8, {cv::IMWRITE_TIFF_RESUNIT, 2, cv::IMWRITE_TIFF_XDPI, 72,
                                 cv::IMWRITE_TIFF_YDPI, 72});
    EXPECT_FALSE(imaging::pixel_size_from_tags(p.string()).has_value());
    const fs::path png = temp_file("res.png");
    cv::imwrite(png.string(), u8);
    EXPECT_FALSE(imaging::pixel_size_from_tags(png.string()).has_value());
    fs::remove(p);
    fs::remove(png);
}

TEST(PixelSize, FromImageJTags) {
    const fs::path p = temp_file("imagej.tif");
    TIFF* tif = TIFFOpen(p.c_str(), "w");
    ASSERT_NE(tif, nullptr);
    const int w = 64, h = 32;
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, w);
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, h);
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 1);
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, "ImageJ=1.54f\nunit=micron\nspacing=1.0\n");
    TIFFSetField(tif, TIFFTAG_XRESOLUTION, 0.8f);  // px per micron
    TIFFSetField(tif, TIFFTAG_YRESOLUTION, 0.8f);
    TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, RESUNIT_NONE);
    std::vector<unsigned char> row(w, 128);
    for (int y = 0; y < h; ++y) TIFFWriteScanline(tif, row.data(), static_cast<unsigned>(y), 0);
    TIFFClose(tif);
    const auto s = imaging::pixel_size_from_tags(p.string());
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->um_per_px, 1.25, 1e-6);
    EXPECT_EQ(s->source, imaging::ScaleSource::imagej);
    EXPECT_EQ(imaging::load_grey(p.string()).width, w);
    fs::remove(p);
}
