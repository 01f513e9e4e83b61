#pragma once
// Per-layer maps of a check: every road drawn thin and grey, the second road of each checked
// pair coloured by its predicted state (and darker with more void), with a legend and a
// millimetre scale bar, as SVG (vector, for zooming in) or PNG (for a quick look).
#include <string>
#include <vector>

#include "check/check.hpp"

namespace roadfuse::check {

enum class MapFormat { svg, png };

/// Writes one map per layer that has checked pairs into `dir` (created if missing), named
/// layer-NNNN.svg or .png; returns the paths written, in layer order.
std::vector<std::string> write_layer_maps(const CheckResult& r, const std::string& dir,
                                          MapFormat format);

}  // namespace roadfuse::check
