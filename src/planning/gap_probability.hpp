#pragma once
// The chance that a pair shows a gap when the printer misses its positions and the bed is not
// level: Monte Carlo over a normally distributed spacing (standard deviation: the position
// error of the second road relative to the first) and layer height (the height error), with
// the road's area (the feed) fixed. Deterministic for a given seed.
#include <cstdint>
#include <functional>

#include "geometry/gap.hpp"
#include "geometry/road_model.hpp"

namespace roadfuse::planning {

/// The state of a pair at a spacing and layer height (metres).
using StateModel = std::function<geometry::GapState(double spacing_m, double height_m)>;

/// The geometric model's state (no polygons), for a road of fixed area. A sampled height the
/// area cannot reach (A < pi h^2/4) is clipped to the tallest road it can make.
StateModel geometric_state_model(const geometry::RoadSection& road,
                                 const geometry::GapTolerances& tol = {});

struct Uncertainty {
    double position_error_m = 0;  ///< standard deviation of the spacing
    double height_error_m = 0;    ///< standard deviation of the layer height
    int samples = 4000;
    std::uint64_t seed = 1;
};

struct GapProbability {
    double spacing_m;
    int samples;
    double p_gap;        ///< partial or separated
    double p_separated;
};

/// Throws InputError for negative errors or fewer than one sample.
GapProbability gap_probability(const StateModel& model, double spacing_m, double height_m,
                               const Uncertainty& u);

}  // namespace roadfuse::planning
