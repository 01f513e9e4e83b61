#include "planning/slicer.hpp"

#include <algorithm>
#include <numbers>

namespace roadfuse::planning {

SlicerSettings slicer_settings(const geometry::RoadSection& road, double spacing_m) {
    const double h = road.height_m, a = road.area_m2;
    const double nominal = geometry::nominal_spacing_m(road);
    const double stadium_width = a / h + h * (1.0 - std::numbers::pi / 4.0);
    SlicerSettings s{};
    s.spacing_m = spacing_m;
    s.nominal_spacing_m = nominal;
    s.prusa_extrusion_width_m = spacing_m + h * (1.0 - std::numbers::pi / 4.0);
    s.prusa_infill_overlap_percent = std::max(0.0, 100.0 * (nominal - spacing_m) / stadium_width);
    s.prusa_extrusion_multiplier = a / (h * spacing_m);
    s.cura_line_width_m = spacing_m;
    s.cura_infill_overlap_percent = std::max(0.0, 100.0 * (nominal - spacing_m) / nominal);
    s.cura_flow_percent = 100.0 * a / (h * spacing_m);
    return s;
}

}  // namespace roadfuse::planning
