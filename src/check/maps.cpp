#include "check/maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "imaging/canvas.hpp"

namespace roadfuse::check {
namespace {

using geometry::GapState;
using imaging::Rgb;

constexpr int kMapPx = 900;     // drawing area, the longer side
constexpr int kMarginPx = 40;
constexpr int kLegendPx = 80;

Rgb state_colour(GapState s, double void_fraction) {
    const double shade = std::clamp(1.0 - 3.0 * void_fraction, 0.55, 1.0);
    auto scale = [&](Rgb c) {
        return Rgb{static_cast<std::uint8_t>(c[0] * shade), static_cast<std::uint8_t>(c[1] * shade),
                   static_cast<std::uint8_t>(c[2] * shade)};
    };
    switch (s) {
        case GapState::fused: return scale({40, 170, 60});
        case GapState::partial: return scale({245, 160, 20});
        case GapState::separated: return scale({220, 30, 30});
    }
    return {0, 0, 0};
}

std::string hex(Rgb c) {
    char b[8];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
    return b;
}

struct Frame {
    double x0, y0, scale;  // metres -> pixels
    int width, height;
    imaging::PixelPoint px(double x, double y) const {
        return {kMarginPx + (x - x0) * scale, kMarginPx + (height - 2 * kMarginPx - kLegendPx) - (y - y0) * scale};
    }
};

struct LayerPicture {
    int layer;
    std::vector<std::uint32_t> roads;                    // every road of the layer
    std::map<std::uint32_t, std::pair<GapState, double>> coloured;  // road -> worst state, void
};

Frame frame_of(const CheckResult& r, const LayerPicture& lp) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (auto ri : lp.roads)
        for (const auto& s : r.analysis.segments_of(r.analysis.roads[ri])) {
            x0 = std::min({x0, double(s.x0), double(s.x1)});
            x1 = std::max({x1, double(s.x0), double(s.x1)});
            y0 = std::min({y0, double(s.y0), double(s.y1)});
            y1 = std::max({y1, double(s.y0), double(s.y1)});
        }
    const double span = std::max({x1 - x0, y1 - y0, 1e-3});
    const double scale = kMapPx / span;
    return {x0, y0, scale, std::max(static_cast<int>((x1 - x0) * scale) + 2 * kMarginPx, 760),
            static_cast<int>((y1 - y0) * scale) + 2 * kMarginPx + kLegendPx};
}

std::vector<LayerPicture> pictures(const CheckResult& r) {
    std::map<int, LayerPicture> by_layer;
    for (std::size_t k = 0; k < r.checked_pairs.size(); ++k) {
        const auto& pair = r.analysis.pairs[r.checked_pairs[k]];
        const auto& pred = r.classes[r.pair_class[k]].prediction;
        if (!pred.assessed) continue;
        auto& lp = by_layer[pair.layer];
        lp.layer = pair.layer;
        for (auto road : pair.roads) {  // a road shows the worst of the pairs it is in
            auto [it, fresh] = lp.coloured.emplace(road, std::make_pair(pred.state, pred.void_fraction));
            const bool worse = static_cast<int>(pred.state) > static_cast<int>(it->second.first) ||
                               (pred.state == it->second.first && pred.void_fraction > it->second.second);
            if (!fresh && worse) it->second = {pred.state, pred.void_fraction};
        }
    }
    std::vector<LayerPicture> out;
    for (auto& [layer, lp] : by_layer) {
        const auto& l = r.analysis.layers.at(static_cast<std::size_t>(layer));
        for (auto ri = l.first_road; ri < l.end_road; ++ri) lp.roads.push_back(ri);
        out.push_back(std::move(lp));
    }
    return out;
}

const char* kLegend[3] = {"fused", "partial", "separated"};
constexpr const char* kShadeNote = "darker: more void";

// Roads are drawn at half the median pair spacing, so that neighbours stay apart on the map.
double draw_width_m(const CheckResult& r) {
    std::vector<double> s;
    for (auto i : r.checked_pairs) s.push_back(r.analysis.pairs[i].spacing_m);
    if (s.empty()) return 0.5 * r.analysis.nozzle_m;
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    return 0.5 * std::max(s[s.size() / 2], 0.1 * r.analysis.nozzle_m);
}

void png_map(const CheckResult& r, const LayerPicture& lp, const std::string& path) {
    const Frame f = frame_of(r, lp);
    imaging::Canvas c(f.width, f.height);
    const int road_px = std::max(1, static_cast<int>(std::lround(draw_width_m(r) * f.scale)));
    for (auto ri : lp.roads) {
        auto it = lp.coloured.find(ri);
        const Rgb colour = it == lp.coloured.end() ? Rgb{200, 200, 200}
                                                   : state_colour(it->second.first, it->second.second);
        for (const auto& s : r.analysis.segments_of(r.analysis.roads[ri]))
            c.line(f.px(s.x0, s.y0), f.px(s.x1, s.y1), colour, it == lp.coloured.end() ? 1 : road_px);
    }
    const double legend_y = f.height - kLegendPx + 10;
    for (int i = 0; i < 3; ++i) {
        const double x = kMarginPx + i * 130.0;
        c.rectangle({x, legend_y}, {x + 18, legend_y + 12}, state_colour(static_cast<GapState>(i), 0), true);
        c.text({x + 24, legend_y + 11}, kLegend[i], {0, 0, 0}, 0.6);
    }
    c.text({kMarginPx, legend_y + 34}, kShadeNote, {0, 0, 0}, 0.5);
    const double bar_mm = std::pow(10.0, std::floor(std::log10(kMapPx / f.scale * 1e3 / 3)));
    const double bx = kMarginPx + 420.0;
    c.line({bx, legend_y + 8}, {bx + bar_mm * 1e-3 * f.scale, legend_y + 8}, {0, 0, 0}, 3);
    std::ostringstream label;
    label << bar_mm << " mm   layer " << lp.layer << ", z "
          << r.analysis.layers[static_cast<std::size_t>(lp.layer)].z_m * 1e3 << " mm";
    c.text({bx, legend_y + 28}, label.str(), {0, 0, 0}, 0.6);
    c.save_png(path);
}

void svg_map(const CheckResult& r, const LayerPicture& lp, const std::string& path) {
    const Frame f = frame_of(r, lp);
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.width << "\" height=\"" << f.height
      << "\" viewBox=\"0 0 " << f.width << " " << f.height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    const double road_px = std::max(1.0, draw_width_m(r) * f.scale);
    for (auto ri : lp.roads) {
        auto it = lp.coloured.find(ri);
        const bool checked = it != lp.coloured.end();
        const std::string colour = checked ? hex(state_colour(it->second.first, it->second.second)) : "#c8c8c8";
        const auto& road = r.analysis.roads[ri];
        const auto segs = r.analysis.segments_of(road);
        if (segs.empty()) continue;
        s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
          << (checked ? road_px : 1.0) << "\" stroke-linecap=\"round\" points=\"";
        const auto p0 = f.px(segs.front().x0, segs.front().y0);
        s << p0.x << "," << p0.y;
        for (const auto& g : segs) {
            const auto p = f.px(g.x1, g.y1);
            s << " " << p.x << "," << p.y;
        }
        s << "\"><title>line " << road.first_line
          << (checked ? std::string(", ") + kLegend[static_cast<int>(it->second.first)] : "")
          << "</title></polyline>\n";
    }
    const double legend_y = f.height - kLegendPx + 10;
    for (int i = 0; i < 3; ++i) {
        const double x = kMarginPx + i * 130.0;
        s << "<rect x=\"" << x << "\" y=\"" << legend_y << "\" width=\"18\" height=\"12\" fill=\""
          << hex(state_colour(static_cast<GapState>(i), 0)) << "\"/><text x=\"" << x + 24 << "\" y=\""
          << legend_y + 11 << "\" font-family=\"sans-serif\" font-size=\"13\">" << kLegend[i] << "</text>\n";
    }
    s << "<text x=\"" << kMarginPx << "\" y=\"" << legend_y + 34
      << "\" font-family=\"sans-serif\" font-size=\"12\">" << kShadeNote << "</text>\n";
    const double bar_mm = std::pow(10.0, std::floor(std::log10(kMapPx / f.scale * 1e3 / 3)));
    const double bx = kMarginPx + 420.0;
    s << "<line x1=\"" << bx << "\" y1=\"" << legend_y + 8 << "\" x2=\"" << bx + bar_mm * 1e-3 * f.scale
      << "\" y2=\"" << legend_y + 8 << "\" stroke=\"black\" stroke-width=\"3\"/><text x=\"" << bx
      << "\" y=\"" << legend_y + 26 << "\" font-family=\"sans-serif\" font-size=\"13\">" << bar_mm
      << " mm, layer " << lp.layer << ", z "
      << r.analysis.layers[static_cast<std::size_t>(lp.layer)].z_m * 1e3 << " mm</text>\n";
    s << "</svg>\n";
    write_file_atomic(path, s.str());
}

}  // namespace

std::vector<std::string> write_layer_maps(const CheckResult& r, const std::string& dir,
                                          MapFormat format) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir))
        throw InputError({dir, std::nullopt, ""}, "cannot create the map directory");
    std::vector<std::string> paths;
    for (const auto& lp : pictures(r)) {
        char name[32];
        std::snprintf(name, sizeof name, "layer-%04d.%s", lp.layer, format == MapFormat::svg ? "svg" : "png");
        const std::string path = (std::filesystem::path(dir) / name).string();
        if (format == MapFormat::svg) svg_map(r, lp, path); else png_map(r, lp, path);
        paths.push_back(path);
    }
    return paths;
}

}  // namespace roadfuse::check
