#include "planning/gap_png.hpp"

#include <cmath>

#include "imaging/canvas.hpp"

namespace roadfuse::planning {
namespace {

using geometry::FigureColour;
using imaging::PixelPoint;

imaging::Rgb colour(FigureColour c) {
    const auto v = geometry::figure_rgb(c);
    return {v.r, v.g, v.b};
}

struct Mapping {
    geometry::Box extent;
    double k;
    PixelPoint operator()(geometry::Point2 p) const {
        return {(p.x - extent.x_min) * k, (extent.y_max - p.y) * k};
    }
};

void fill(imaging::Canvas& c, const geometry::Region& r, FigureColour col, const Mapping& m) {
    for (const auto& p : r) {
        std::vector<std::vector<PixelPoint>> rings;
        auto add = [&](const geometry::Ring& ring) {
            std::vector<PixelPoint> px;
            for (const auto& q : ring) px.push_back(m(q));
            rings.push_back(std::move(px));
        };
        add(p.outer);
        for (const auto& h : p.holes) add(h);
        c.fill_polygon_with_holes(rings, colour(col));
        for (const auto& ring : rings) c.polyline(ring, colour(FigureColour::text), 1, true);
    }
}

// A dashed line as short segments.
void dashed(imaging::Canvas& c, PixelPoint a, PixelPoint b, imaging::Rgb col) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(len / 10.0));
    for (int i = 0; i < n; i += 2) {
        const double t0 = double(i) / n, t1 = std::min(1.0, double(i + 1) / n);
        c.line({a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0},
               {a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1}, col, 1);
    }
}

}  // namespace

void write_gap_png(const geometry::GapFigure& fig, const std::string& path, double k) {
    const Mapping m{fig.extent, k};
    const int w = static_cast<int>(std::ceil((fig.extent.x_max - fig.extent.x_min) * k));
    const int h = static_cast<int>(std::ceil((fig.extent.y_max - fig.extent.y_min) * k));
    imaging::Canvas canvas(std::max(w, 1), std::max(h, 1));
    fill(canvas, fig.material, FigureColour::material, m);
    fill(canvas, fig.voids, FigureColour::void_area, m);
    for (const auto& l : fig.lines) {
        const bool mark = l.colour == FigureColour::gap || l.colour == FigureColour::neck;
        if (l.dashed)
            dashed(canvas, m(l.a), m(l.b), colour(l.colour));
        else
            canvas.line(m(l.a), m(l.b), colour(l.colour), mark ? 3 : 1);
    }
    for (const auto& t : fig.labels) canvas.text(m(t.at), t.text, colour(t.colour), 0.45);
    canvas.save_png(path);
}

}  // namespace roadfuse::planning
