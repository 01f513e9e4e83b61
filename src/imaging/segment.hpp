#pragma once
// Segmentation of polished road cross-sections from the embedding resin, in either contrast,
// and the measurement of each road in pixels. Steps: grey values, denoising (median and
// Gaussian), flattening of uneven light (smooth resin and road level surfaces fitted by least
// squares, thresholded halfway between them after a first Otsu split), morphology, contours
// with their holes (voids). Plain types: OpenCV stays inside this module.
#include <optional>
#include <string>
#include <vector>

#include "imaging/canvas.hpp"
#include "imaging/image.hpp"

namespace roadfuse::imaging {

/// An axis-aligned box in pixels, `x1`, `y1` exclusive.
struct PixelBox {
    int x0 = 0;
    int y0 = 0;
    int x1 = 0;
    int y1 = 0;
};

enum class Contrast { bright_road, dark_road };
const char* to_string(Contrast c);

struct SegmentOptions {
    int expected_roads = 0;            ///< 0: decide from the photo; else take this many
    std::optional<Contrast> contrast;  ///< empty: the resin is what holds most of the border
    std::vector<PixelBox> exclude;     ///< regions to ignore (a scale bar and its label)
};

/// One road (or several fused roads) as found in the photo; pixel coordinates, y down.
struct RoadShape {
    std::vector<PixelPoint> outline;             ///< outer contour through boundary pixels
    std::vector<std::vector<PixelPoint>> voids;  ///< contours of the enclosed voids
    double area_px = 0;                          ///< solid pixels (voids excluded)
    double void_area_px = 0;                     ///< pixels of the enclosed voids
    PixelBox box;                                ///< bounding box of the solid pixels
    PixelPoint centroid{0, 0};
    bool touches_border = false;
    int width_px() const { return box.x1 - box.x0; }
    int height_px() const { return box.y1 - box.y0; }
};

struct Segmentation {
    Contrast contrast = Contrast::bright_road;
    double contrast_to_noise = 0;     ///< road-resin level difference over the resin noise
    std::vector<RoadShape> roads;     ///< ordered left to right
    std::vector<std::string> warnings;
};

/// Finds the road(s). Throws InputError when the image has no contrast, when no road-sized
/// object is found, or when several objects of road size make the choice ambiguous (the
/// message says what to do). Doubtful but usable results carry warnings.
Segmentation segment_roads(const GreyImage& image, const SegmentOptions& options = {});

/// The roads as a mask of `width` x `height` px: 1 on road material, 0 on resin and voids.
GreyImage road_mask(const Segmentation& seg, int width, int height);

}  // namespace roadfuse::imaging
