#pragma once
// A picture of a measured pair: the material outline, the void in the band, the joint line
// with its gaps marked, and dimensions in mm. Built as plain primitives (in mm, y up) so that
// the SVG here and the PNG of the planning module draw the same figure.
#include <string>
#include <vector>

#include "geometry/gap.hpp"
#include "geometry/types.hpp"

namespace roadfuse::geometry {

enum class FigureColour { material, void_area, gap, neck, guide, text };

struct FigureLine {
    Point2 a;  ///< mm
    Point2 b;
    FigureColour colour;
    bool dashed = false;
};

struct FigureLabel {
    Point2 at;  ///< mm, baseline start
    std::string text;
    FigureColour colour = FigureColour::text;
};

struct GapFigure {
    Region material;  ///< mm
    Region voids;     ///< mm
    std::vector<FigureLine> lines;
    std::vector<FigureLabel> labels;
    Box extent;       ///< mm, what the picture shows
};

/// The figure of `material` (metres) measured as `g` in `frame`.
GapFigure make_gap_figure(const Region& material, const PairFrame& frame, const GapMetrics& g);

/// RGB of a figure colour.
struct FigureRgb {
    unsigned char r, g, b;
};
FigureRgb figure_rgb(FigureColour c);

/// SVG text of the figure at `px_per_mm` (y drawn downwards, so the substrate is at the bottom).
std::string gap_svg(const GapFigure& figure, double px_per_mm = 400.0);

}  // namespace roadfuse::geometry
