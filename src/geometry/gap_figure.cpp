#include "geometry/gap_figure.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace roadfuse::geometry {
namespace {

Ring scaled(const Ring& r, double k) {
    Ring out;
    out.reserve(r.size());
    for (const Point2& p : r) out.push_back({p.x * k, p.y * k});
    return out;
}

Region scaled(const Region& r, double k) {
    Region out;
    for (const auto& p : r) {
        PolygonWithHoles q{scaled(p.outer, k), {}};
        for (const Ring& h : p.holes) q.holes.push_back(scaled(h, k));
        out.push_back(std::move(q));
    }
    return out;
}

std::string mm(double metres, int digits = 3) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << metres * 1e3 << " mm";
    return s.str();
}

void add_dimensions(const PairFrame& f, const GapMetrics& g, GapFigure& fig) {
    const double x1 = f.first_centre_x * 1e3, x2 = f.second_centre_x * 1e3;
    const double y0 = f.substrate_y * 1e3, y1 = f.layer_top_y * 1e3, h = y1 - y0;
    const double xj = g.joint_x_m * 1e3;
    fig.lines.push_back({{x1, y0 - 0.6 * h}, {x1, y1 + 0.1 * h}, FigureColour::guide, true});
    fig.lines.push_back({{x2, y0 - 0.6 * h}, {x2, y1 + 0.1 * h}, FigureColour::guide, true});
    fig.lines.push_back({{x1, y0 - 0.5 * h}, {x2, y0 - 0.5 * h}, FigureColour::guide});
    fig.labels.push_back({{x1 + 0.05 * h, y0 - 0.45 * h}, "spacing " + mm(x2 * 1e-3 - x1 * 1e-3)});
    fig.lines.push_back({{fig.extent.x_min, y0}, {fig.extent.x_max, y0}, FigureColour::guide});
    fig.lines.push_back({{fig.extent.x_min, y1}, {fig.extent.x_max, y1}, FigureColour::guide, true});
    fig.labels.push_back({{fig.extent.x_min + 0.05 * h, y1 + 0.05 * h}, "layer top, h " +
                                                                             mm(h * 1e-3)});
    fig.lines.push_back({{xj, y0}, {xj, y1}, FigureColour::guide, true});
    // Scale bar: 0.1 mm.
    const double bx = fig.extent.x_min + 0.1 * h, by = y0 - 0.85 * h;
    fig.lines.push_back({{bx, by}, {bx + 0.1, by}, FigureColour::text});
    fig.labels.push_back({{bx, by + 0.05 * h}, "0.1 mm"});
}

void add_gap_marks(const PairFrame& f, const GapMetrics& g, GapFigure& fig) {
    const double y0 = f.substrate_y * 1e3, y1 = f.layer_top_y * 1e3, h = y1 - y0;
    const double xj = g.joint_x_m * 1e3;
    for (const Interval& i : g.joint_material)
        fig.lines.push_back({{xj, i.from * 1e3}, {xj, i.to * 1e3}, FigureColour::neck});
    const double lx = xj + 0.08 * h;
    if (g.state == GapState::separated) {
        fig.lines.push_back({{xj, y0}, {xj, y1}, FigureColour::gap});
        fig.labels.push_back({{lx, 0.5 * (y0 + y1)}, "separated", FigureColour::gap});
        return;
    }
    if (g.bottom_gap_m > 0.0) {
        fig.lines.push_back({{xj, y0}, {xj, y0 + g.bottom_gap_m * 1e3}, FigureColour::gap});
        fig.labels.push_back({{lx, y0 - 0.2 * h}, "bottom gap " + mm(g.bottom_gap_m),
                              FigureColour::gap});
    }
    if (g.top_gap_m > 0.0) {
        fig.lines.push_back({{xj, y1 - g.top_gap_m * 1e3}, {xj, y1}, FigureColour::gap});
        fig.labels.push_back({{lx, y1 + 0.2 * h}, "top gap " + mm(g.top_gap_m),
                              FigureColour::gap});
    }
    fig.labels.push_back({{lx, 0.5 * (y0 + y1)}, "neck " + mm(g.neck_m), FigureColour::neck});
}

}  // namespace

GapFigure make_gap_figure(const Region& material, const PairFrame& f, const GapMetrics& g) {
    GapFigure fig;
    fig.material = scaled(material, 1e3);
    fig.voids = scaled(g.void_region, 1e3);
    const double h = (f.layer_top_y - f.substrate_y) * 1e3;
    Box b = bounding_box(fig.material);
    if (fig.material.empty()) b = {f.first_centre_x * 1e3, 0, f.second_centre_x * 1e3, 0};
    b.x_min = std::min(b.x_min, f.first_centre_x * 1e3) - 0.3 * h;
    b.x_max = std::max(b.x_max, f.second_centre_x * 1e3) + 0.3 * h;
    b.y_min = std::min(b.y_min, f.substrate_y * 1e3) - 1.0 * h;
    b.y_max = std::max(b.y_max, f.layer_top_y * 1e3) + 0.8 * h;
    fig.extent = b;
    add_dimensions(f, g, fig);
    add_gap_marks(f, g, fig);
    std::ostringstream title;
    title << to_string(g.state) << ": neck " << mm(g.neck_m) << ", bond ratio " << std::fixed
          << std::setprecision(2) << g.bond_ratio << ", void " << std::setprecision(1)
          << g.void_fraction * 100.0 << " % (" << std::setprecision(5)
          << g.void_area_m2 * 1e6 << " mm^2";
    if (g.enclosed_holes > 0) title << ", " << g.enclosed_holes << " enclosed";
    title << ")";
    fig.labels.push_back({{b.x_min + 0.05 * h, b.y_max - 0.25 * h}, title.str()});
    return fig;
}

FigureRgb figure_rgb(FigureColour c) {
    switch (c) {
        case FigureColour::material: return {150, 160, 175};
        case FigureColour::void_area: return {255, 214, 150};
        case FigureColour::gap: return {210, 30, 30};
        case FigureColour::neck: return {20, 150, 60};
        case FigureColour::guide: return {90, 90, 90};
        case FigureColour::text: return {0, 0, 0};
    }
    return {0, 0, 0};
}

namespace {

std::string rgb(FigureColour c) {
    const FigureRgb v = figure_rgb(c);
    std::ostringstream s;
    s << "rgb(" << int(v.r) << "," << int(v.g) << "," << int(v.b) << ")";
    return s.str();
}

std::string escape(const std::string& t) {
    std::string out;
    for (char c : t) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else out += c;
    }
    return out;
}

void path_rings(std::ostream& o, const PolygonWithHoles& p, double k, const Box& e) {
    auto ring = [&](const Ring& r) {
        for (std::size_t i = 0; i < r.size(); ++i)
            o << (i ? " L" : " M") << (r[i].x - e.x_min) * k << "," << (e.y_max - r[i].y) * k;
        o << " Z";
    };
    ring(p.outer);
    for (const Ring& h : p.holes) ring(h);
}

}  // namespace

std::string gap_svg(const GapFigure& fig, double k) {
    const Box& e = fig.extent;
    std::ostringstream o;
    o << std::setprecision(6);
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << (e.x_max - e.x_min) * k
      << "\" height=\"" << (e.y_max - e.y_min) * k << "\" viewBox=\"0 0 " << (e.x_max - e.x_min) * k
      << " " << (e.y_max - e.y_min) * k << "\">\n"
      << "<!-- roadfuse gap figure: " << k << " px per mm -->\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    auto fill = [&](const Region& r, FigureColour c, const char* cls) {
        for (const auto& p : r) {
            o << "<path class=\"" << cls << "\" fill-rule=\"evenodd\" fill=\"" << rgb(c)
              << "\" stroke=\"" << rgb(FigureColour::text) << "\" stroke-width=\"0.5\" d=\"";
            path_rings(o, p, k, e);
            o << "\"/>\n";
        }
    };
    fill(fig.material, FigureColour::material, "material");
    fill(fig.voids, FigureColour::void_area, "void");
    for (const FigureLine& l : fig.lines)
        o << "<line x1=\"" << (l.a.x - e.x_min) * k << "\" y1=\"" << (e.y_max - l.a.y) * k
          << "\" x2=\"" << (l.b.x - e.x_min) * k << "\" y2=\"" << (e.y_max - l.b.y) * k
          << "\" stroke=\"" << rgb(l.colour) << "\" stroke-width=\""
          << (l.colour == FigureColour::gap || l.colour == FigureColour::neck ? 3 : 1) << "\""
          << (l.dashed ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
    for (const FigureLabel& t : fig.labels)
        o << "<text x=\"" << (t.at.x - e.x_min) * k << "\" y=\"" << (e.y_max - t.at.y) * k
          << "\" font-family=\"sans-serif\" font-size=\"14\" fill=\"" << rgb(t.colour) << "\">"
          << escape(t.text) << "</text>\n";
    o << "</svg>\n";
    return o.str();
}

}  // namespace roadfuse::geometry
