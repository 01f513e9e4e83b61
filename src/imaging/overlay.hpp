#pragma once
// The check picture of a segmentation: the photo in grey with the road outlines (green),
// voids (red), bounding boxes (yellow), the scale bar (cyan), the measurements and any
// warnings (orange) written on it.
#include <optional>
#include <string>
#include <vector>

#include "imaging/canvas.hpp"
#include "imaging/image.hpp"
#include "imaging/scale_bar.hpp"
#include "imaging/segment.hpp"

namespace roadfuse::imaging {

struct OverlayText {
    std::vector<std::string> lines;     ///< measurements, one per line (top left)
    std::vector<std::string> warnings;  ///< drawn below them in orange
};

Canvas draw_overlay(const GreyImage& photo, const Segmentation& seg,
                    const std::optional<ScaleBar>& bar, const OverlayText& text);

}  // namespace roadfuse::imaging
