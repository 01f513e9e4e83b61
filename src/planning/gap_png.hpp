#pragma once
// The PNG of a gap figure (geometry/gap_figure.hpp), drawn on an imaging::Canvas.
#include <string>

#include "geometry/gap_figure.hpp"

namespace roadfuse::planning {

/// Writes the figure at `px_per_mm` (atomically; InputError naming the path on failure).
void write_gap_png(const geometry::GapFigure& figure, const std::string& path,
                   double px_per_mm = 400.0);

}  // namespace roadfuse::planning
