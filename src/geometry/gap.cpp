#include "geometry/gap.hpp"

#include <algorithm>
#include <sstream>

#include "core/error.hpp"
#include "geometry/polygon_ops.hpp"

namespace roadfuse::geometry {
namespace {

void add_crossings(const Ring& ring, double x, std::vector<double>& ys) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& a = ring[i];
        const Point2& b = ring[(i + 1) % n];
        if ((a.x <= x) == (b.x <= x)) continue;  // half-open rule: vertices on x count once
        ys.push_back(a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x));
    }
}

void check_frame(const PairFrame& f) {
    if (!(f.layer_top_y > f.substrate_y) || !(f.second_centre_x > f.first_centre_x)) {
        std::ostringstream s;
        s << "pair frame: centres " << f.first_centre_x << ", " << f.second_centre_x
          << " m, substrate " << f.substrate_y << " m, layer top " << f.layer_top_y
          << " m: the second centre must lie right of the first and the top above the substrate";
        throw InputError({"", std::nullopt, "spacing"}, s.str());
    }
}

// Void area inside the material's own holes, within the band, and how many holes reach it.
void measure_enclosed(const Region& material, const Box& band, GapMetrics& g) {
    for (const auto& p : material)
        for (const Ring& h : p.holes) {
            const double a = area(intersection(Region{{h, {}}}, band));
            if (a > 0.0) {
                g.enclosed_void_area_m2 += a;
                ++g.enclosed_holes;
            }
        }
}

}  // namespace

double GapTolerances::gap_tolerance_m() const {
    return std::max(gap_spacings * particle_spacing_m, gap_min_m);
}

std::string to_string(GapState s) {
    switch (s) {
        case GapState::fused: return "fused";
        case GapState::partial: return "partial";
        case GapState::separated: return "separated";
    }
    return "separated";
}

std::vector<Interval> vertical_cut(const Region& r, double x, double y_from, double y_to) {
    std::vector<Interval> out;
    for (const auto& p : r) {
        std::vector<double> ys;
        add_crossings(p.outer, x, ys);
        for (const Ring& h : p.holes) add_crossings(h, x, ys);
        std::sort(ys.begin(), ys.end());
        for (std::size_t i = 0; i + 1 < ys.size(); i += 2) {
            const double a = std::max(ys[i], y_from), b = std::min(ys[i + 1], y_to);
            if (b > a) out.push_back({a, b});
        }
    }
    std::sort(out.begin(), out.end(), [](const Interval& a, const Interval& b) {
        return a.from < b.from;
    });
    return out;
}

GapMetrics measure_gap(const Region& material, const PairFrame& f, const GapTolerances& tol) {
    check_frame(f);
    GapMetrics g;
    const double h = f.layer_top_y - f.substrate_y;
    g.gap_tolerance_m = tol.gap_tolerance_m();
    g.joint_x_m = 0.5 * (f.first_centre_x + f.second_centre_x);
    g.material_area_m2 = area(material);
    g.joint_material = vertical_cut(material, g.joint_x_m, f.substrate_y, f.layer_top_y);
    for (const Interval& i : g.joint_material) g.neck_m += i.to - i.from;
    g.bond_ratio = g.neck_m / h;
    const bool joined = g.neck_m > tol.neck_min_m && !g.joint_material.empty();
    g.bottom_gap_m = joined ? g.joint_material.front().from - f.substrate_y : h;
    g.top_gap_m = joined ? f.layer_top_y - g.joint_material.back().to : h;

    const Box band{f.first_centre_x, f.substrate_y, f.second_centre_x, f.layer_top_y};
    g.band_area_m2 = (band.x_max - band.x_min) * h;
    g.void_region = difference(band, material);
    g.void_area_m2 = area(g.void_region);
    g.void_fraction = g.void_area_m2 / g.band_area_m2;
    measure_enclosed(material, band, g);

    if (!joined)
        g.state = GapState::separated;
    else if (g.bottom_gap_m > g.gap_tolerance_m || g.top_gap_m > g.gap_tolerance_m)
        g.state = GapState::partial;
    else
        g.state = GapState::fused;
    return g;
}

nlohmann::json gap_to_json(const GapMetrics& g) {
    return {{"state", to_string(g.state)},
            {"neck_mm", g.neck_m * 1e3},
            {"bond_ratio", g.bond_ratio},
            {"bottom_gap_mm", g.bottom_gap_m * 1e3},
            {"top_gap_mm", g.top_gap_m * 1e3},
            {"void_area_mm2", g.void_area_m2 * 1e6},
            {"void_fraction", g.void_fraction},
            {"enclosed_void_area_mm2", g.enclosed_void_area_m2 * 1e6},
            {"enclosed_holes", g.enclosed_holes},
            {"gap_tolerance_mm", g.gap_tolerance_m * 1e3}};
}

}  // namespace roadfuse::geometry
