#include "imaging/overlay.hpp"

#include <algorithm>
#include <cmath>

namespace roadfuse::imaging {
namespace {

constexpr Rgb kGreen{40, 220, 60};
constexpr Rgb kRed{235, 40, 40};
constexpr Rgb kYellow{240, 210, 40};
constexpr Rgb kCyan{40, 210, 235};
constexpr Rgb kOrange{255, 150, 30};
constexpr Rgb kWhite{255, 255, 255};

Canvas grey_canvas(const GreyImage& photo) {
    Canvas c(photo.width, photo.height, {0, 0, 0});
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            const float v = std::clamp(photo.at(x, y), 0.0f, 1.0f);
            const auto g = static_cast<std::uint8_t>(std::lround(v * 255.0f));
            c.set_pixel(x, y, {g, g, g});
        }
    return c;
}

// Pixel-centre coordinates of contour points drawn through the middle of their pixels.
std::vector<PixelPoint> centred(const std::vector<PixelPoint>& pts) {
    std::vector<PixelPoint> out;
    out.reserve(pts.size());
    for (const auto& p : pts) out.push_back({p.x + 0.5, p.y + 0.5});
    return out;
}

void draw_lines(Canvas& c, const std::vector<std::string>& lines, Rgb colour, double scale,
                double& y) {
    const double line_h = 14.0 * scale + 4.0;
    for (const auto& s : lines) {
        y += line_h;
        const double w = 0.6 * 12.0 * scale * static_cast<double>(s.size()) + 6.0;
        c.rectangle({2.0, y - line_h + 2.0}, {std::min(w, c.width() - 1.0), y + 3.0}, {0, 0, 0},
                    true);
        c.text({4.0, y}, s, colour, scale);
    }
}

}  // namespace

Canvas draw_overlay(const GreyImage& photo, const Segmentation& seg,
                    const std::optional<ScaleBar>& bar, const OverlayText& text) {
    Canvas c = grey_canvas(photo);
    const int stroke = std::max(1, std::min(photo.width, photo.height) / 300);
    for (std::size_t i = 0; i < seg.roads.size(); ++i) {
        const RoadShape& r = seg.roads[i];
        c.rectangle({r.box.x0 - 0.5, r.box.y0 - 0.5}, {r.box.x1 - 0.5, r.box.y1 - 0.5}, kYellow,
                    false);
        c.polyline(centred(r.outline), kGreen, stroke, true);
        for (const auto& v : r.voids) c.polyline(centred(v), kRed, stroke, true);
        c.text({r.centroid.x - 4.0, r.centroid.y + 5.0}, std::to_string(i + 1), kWhite, 1.0);
    }
    if (bar) {
        c.rectangle({bar->box.x0 - 2.0, bar->box.y0 - 2.0}, {bar->box.x1 + 1.0, bar->box.y1 + 1.0},
                    kCyan, false);
    }
    const double scale = std::clamp(photo.width / 900.0, 0.5, 1.5);
    double y = 0;
    draw_lines(c, text.lines, kWhite, scale, y);
    draw_lines(c, text.warnings, kOrange, scale, y);
    return c;
}

}  // namespace roadfuse::imaging
