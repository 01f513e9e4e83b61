// Benchmark of the photo measurement: synthetic micrographs (stadium roads of known size,
// both contrasts, grain, uneven light) at three image sizes, segmented as `calibrate --photo`
// does, and the ZNCC alignment of `compare`. Prints a table, or JSON rows (case, px,
// area_error_pct, width_error_px, height_error_px, segment_ms, compare_ms) with --json.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/synthetic_photo.hpp"
#include "imaging/image.hpp"
#include "imaging/segment.hpp"
#include "imaging/zncc.hpp"

namespace {

struct Row {
    std::string name;
    int width, height;
    double area_error_pct, width_error_px, height_error_px, segment_ms, compare_ms;
};

roadfuse::imaging::GreyImage grey(const roadfuse::test::Photo& p) {
    const auto d = p.pixels();
    std::vector<float> f(d.begin(), d.end());
    return roadfuse::imaging::make_grey(p.width, p.height, f.data());
}

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Row run(const std::string& name, int scale, bool dark, double noise) {
    using namespace roadfuse;
    test::Photo p;
    p.width = 480 * scale;
    p.height = 300 * scale;
    p.roads.push_back({240.3 * scale, 150.6 * scale, 350.0 * scale, 100.0 * scale});
    p.noise = noise;
    if (dark) std::swap(p.road, p.resin);
    const auto img = grey(p);
    auto t0 = std::chrono::steady_clock::now();
    const auto seg = imaging::segment_roads(img);
    const double seg_ms = ms_since(t0);
    const auto& r = seg.roads.at(0);
    t0 = std::chrono::steady_clock::now();
    const auto half = imaging::resample(img, 0.5);
    imaging::compare(half, imaging::resample(img, 0.5));
    const double cmp_ms = ms_since(t0);
    const auto& t = p.roads[0];
    return {name, p.width, p.height, 100.0 * (r.area_px / t.area_px() - 1.0),
            r.width_px() - t.width, r.height_px() - t.height, seg_ms, cmp_ms};
}

}  // namespace

int main(int argc, char** argv) {
    const bool json = argc > 1 && std::string(argv[1]) == "--json";
    std::vector<Row> rows;
    for (int scale : {1, 2, 4})
        for (bool dark : {false, true})
            for (double noise : {0.02, 0.08}) {
                const std::string name = std::string(dark ? "dark" : "bright") + "_noise" +
                                         std::to_string(static_cast<int>(noise * 100)) + "_x" +
                                         std::to_string(scale);
                rows.push_back(run(name, scale, dark, noise));
            }
    if (json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& r : rows)
            j.push_back({{"case", r.name}, {"px", std::to_string(r.width) + "x" + std::to_string(r.height)},
                         {"area_error_pct", r.area_error_pct}, {"width_error_px", r.width_error_px},
                         {"height_error_px", r.height_error_px}, {"segment_ms", r.segment_ms},
                         {"compare_ms", r.compare_ms}});
        std::cout << j.dump(2) << "\n";
        return 0;
    }
    std::cout << std::left << std::setw(20) << "case" << std::right << std::setw(11) << "px"
              << std::setw(10) << "area_%" << std::setw(9) << "w_px" << std::setw(9) << "h_px"
              << std::setw(12) << "segment_ms" << std::setw(12) << "compare_ms" << "\n"
              << std::fixed;
    for (const auto& r : rows)
        std::cout << std::left << std::setw(20) << r.name << std::right << std::setw(11)
                  << (std::to_string(r.width) + "x" + std::to_string(r.height)) << std::setprecision(3)
                  << std::setw(10) << r.area_error_pct << std::setprecision(0) << std::setw(9)
                  << r.width_error_px << std::setw(9) << r.height_error_px << std::setprecision(1)
                  << std::setw(12) << r.segment_ms << std::setw(12) << r.compare_ms << "\n";
    return 0;
}
