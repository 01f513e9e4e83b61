#pragma once
// Per-file statistics of an analysis: layer heights and, per pair of features, the median
// spacing found beside the spacing the slicer's flow model intends.
//   Stadium roads (PrusaSlicer family): spacing = w - h (1 - pi/4)   (Flow.cpp)
//   Rectangle roads (Cura and others):  spacing = w                  (GCodePathConfig.cpp)
// with w the stated width of the two roads (their mean) and h the layer height.
#include <optional>
#include <string>
#include <vector>

#include "gcode/analysis.hpp"

namespace roadfuse::gcode {

struct FeaturePairStats {
    std::uint16_t features[2] = {0, 0};  ///< sorted by index
    long pairs = 0;
    double median_spacing_m = 0;
    std::optional<double> intended_spacing_m;  ///< median of the per-pair intended spacing
    double median_overlap_m = 0;
    double median_delay_s = 0;
};

struct Summary {
    long layers = 0;          ///< excluding start code before the first layer tag
    double median_layer_height_m = 0, min_layer_height_m = 0, max_layer_height_m = 0;
    std::vector<FeaturePairStats> feature_pairs;  ///< most pairs first
};

/// The spacing the slicer intends for two roads of stated widths w1, w2 at height h, or
/// nothing when a width is unknown.
std::optional<double> intended_spacing_m(FlowModel model, double w1, double w2, double h);

Summary summarize(const Analysis& a);

/// Median of `v` (reorders it); 0 when empty.
double median(std::vector<double>& v);

}  // namespace roadfuse::gcode
