#pragma once
// What to type into the slicer to get a road spacing, for a road of height h and area A.
// PrusaSlicer / OrcaSlicer (libslic3r Flow): spacing = width - h (1 - pi/4), and a road of
// that width commands area h x spacing. Cura (CuraEngine GCodePathConfig): lines at 100 %
// infill sit one line width apart, each commanding line width x h x flow. Both place the
// lines of a road of area A at A/h; the infill/perimeter (Cura: infill/skin) overlap is what
// moves the perimeter joint closer than that. Source: ../shared/notes/validation-data.md s. 3.
#include "geometry/road_model.hpp"

namespace roadfuse::planning {

struct SlicerSettings {
    double spacing_m;                      ///< the spacing the settings give
    double nominal_spacing_m;              ///< A/h: where the slicers put lines of this road
    double prusa_extrusion_width_m;        ///< spacing + h (1 - pi/4)
    double prusa_infill_overlap_percent;   ///< of the perimeter width, at the road's own width
    double prusa_extrusion_multiplier;     ///< keeps the road at area A at the new width
    double cura_line_width_m;              ///< = spacing
    double cura_infill_overlap_percent;    ///< of the infill line width, at the road's width
    double cura_flow_percent;              ///< keeps the road at area A at the new line width
};

/// Settings that put adjacent lines of `road` at `spacing_m`. The overlaps are the ones that
/// bring the perimeter joint from A/h to the spacing while the widths stay those of the road
/// (0 when the spacing is at or above A/h: the slicer's default already places it closer).
SlicerSettings slicer_settings(const geometry::RoadSection& road, double spacing_m);

}  // namespace roadfuse::planning
