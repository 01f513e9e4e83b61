#pragma once
// A micrograph's scale bar: the longest straight, sharp-cornered, thin horizontal bar that
// stands out from its surroundings (bright or dark). Its length is measured to a fraction of
// a pixel from the half-level crossings at both ends of the mean profile along the bar.
#include <optional>

#include "imaging/image.hpp"
#include "imaging/segment.hpp"

namespace roadfuse::imaging {

struct ScaleBar {
    double length_px;  ///< end to end, sub-pixel
    PixelBox box;      ///< the bar's pixels
};

/// The scale bar, or empty when none is found.
std::optional<ScaleBar> find_scale_bar(const GreyImage& image);

}  // namespace roadfuse::imaging
