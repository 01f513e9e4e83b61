#pragma once
// Critical and full-fusion spacing of a road pair by bracketing and bisection, for any model
// that can evaluate the pair's cross-section at a spacing (geometric now; the MPS fidelities
// plug in the same way, keeping what does not depend on spacing, such as the first road's
// simulation and cooling, inside the callable).
#include <functional>
#include <vector>

#include "geometry/gap.hpp"

namespace roadfuse::planning {

/// Evaluates the pair's cross-section at a centre spacing (metres).
using CrossSectionModel = std::function<geometry::GapMetrics(double spacing_m)>;

struct SearchOptions {
    double start_m;                    ///< first spacing tried (for example the road width)
    double resolution_m = 0.005e-3;    ///< bisection stops when the bracket is this narrow
    double void_tolerance = 0.02;      ///< full fusion: void fraction at most this
    double min_spacing_m = 0.0;        ///< 0: a twentieth of start_m
    double max_spacing_m = 0.0;        ///< 0: four times start_m
};

struct Evaluation {
    double spacing_m;
    geometry::GapMetrics gap;
};

struct SpacingSearch {
    /// Largest evaluated spacing at which the roads join; the next evaluated spacing above it
    /// (at most resolution_m away) separates them.
    double critical_spacing_m;
    /// Largest evaluated spacing that is fused (no top or bottom gap beyond tolerance) with a
    /// void fraction within the tolerance.
    double full_fusion_spacing_m;
    std::vector<Evaluation> evaluations;  ///< every spacing evaluated, ascending
};

/// Fused with a void fraction at most `void_tolerance`.
bool fully_fused(const geometry::GapMetrics& g, double void_tolerance);

/// Both spacings, assuming the state only worsens as the spacing grows. Throws InputError for
/// bad options and NumericalError when no bracket exists within [min, max] (the roads join at
/// every spacing tried, or never fuse), naming the range.
SpacingSearch search_spacings(const CrossSectionModel& model, const SearchOptions& opt);

}  // namespace roadfuse::planning
