#pragma once
// The orientation histogram of Tier B (fibres in the shrinking zone by angle from the axis,
// as the seed document's Fig. 13) drawn as a bar chart PNG.
#include <string>

#include "clog/tier_b.hpp"

namespace roadfuse::clog {

/// Writes the histogram as a PNG (atomically); `title` is printed above the bars.
void write_orientation_png(const OrientationHistogram& h, const std::string& title,
                           const std::string& path);

}  // namespace roadfuse::clog
