#include "planning/gap_probability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "core/error.hpp"

namespace roadfuse::planning {

StateModel geometric_state_model(const geometry::RoadSection& road,
                                 const geometry::GapTolerances& tol) {
    return [road, tol](double spacing_m, double height_m) {
        geometry::RoadSection r = road;
        const double tallest = std::sqrt(4.0 * road.area_m2 / std::numbers::pi);
        r.height_m = road.shape == geometry::RoadShape::stadium
                         ? std::min(height_m, tallest * (1.0 - 1e-12))
                         : height_m;
        return geometry::geometric_state(r, spacing_m, tol);
    };
}

GapProbability gap_probability(const StateModel& model, double spacing_m, double height_m,
                               const Uncertainty& u) {
    if (!(u.position_error_m >= 0.0) || !(u.height_error_m >= 0.0) || u.samples < 1) {
        std::ostringstream s;
        s << "position error " << u.position_error_m * 1e3 << " mm, height error "
          << u.height_error_m * 1e3 << " mm, " << u.samples
          << " samples: errors must be >= 0 and samples >= 1";
        throw InputError({"", std::nullopt, "--position-error"}, s.str());
    }
    std::mt19937_64 rng(u.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const double tiny = 1e-3 * std::min(spacing_m, height_m);
    int gaps = 0, separated = 0;
    for (int i = 0; i < u.samples; ++i) {
        const double s = std::max(tiny, spacing_m + u.position_error_m * normal(rng));
        const double h = std::max(tiny, height_m + u.height_error_m * normal(rng));
        const geometry::GapState st = model(s, h);
        gaps += st != geometry::GapState::fused;
        separated += st == geometry::GapState::separated;
    }
    const double n = u.samples;
    return {spacing_m, u.samples, gaps / n, separated / n};
}

}  // namespace roadfuse::planning
