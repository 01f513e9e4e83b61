#pragma once
// `roadfuse recommend`: the critical and full-fusion spacings of a road pair, the spacing to
// print at (full fusion minus a margin for the printer's positional error), what to set in
// the slicer, the state at the user's present spacing and the chance of a gap.
#include <cstdint>
#include <optional>
#include <string>

#include "geometry/road_model.hpp"
#include "planning/gap_probability.hpp"
#include "planning/slicer.hpp"
#include "planning/spacing_search.hpp"

namespace roadfuse::planning {

/// geometric, or the MPS fidelities coarse, standard, fine (need the deposition scenes).
enum class Fidelity { geometric, coarse, standard, fine };

/// Parses a fidelity name; throws InputError naming the allowed names.
Fidelity parse_fidelity(const std::string& name);
std::string to_string(Fidelity f);

struct RecommendInput {
    geometry::RoadSection road;
    Fidelity fidelity = Fidelity::geometric;
    double margin_m = 0.011e-3;     ///< the document's printer positional error
    double void_tolerance = 0.02;
    double resolution_m = 0.005e-3;
    geometry::GapTolerances tolerances{};
    std::optional<double> current_spacing_m{};
    std::optional<Uncertainty> uncertainty{};  ///< with position or height error
};

struct Recommendation {
    std::string fidelity;
    double road_width_m;
    SpacingSearch search;
    double margin_m;
    double recommended_spacing_m;
    SlicerSettings slicer;
    std::optional<Evaluation> current;
    std::optional<GapProbability> p_recommended;
    std::optional<GapProbability> p_current;
};

/// The cross-section model of a fidelity. Throws InputError for a fidelity this build
/// cannot run (the MPS fidelities until the deposition scenes exist).
CrossSectionModel make_model(const RecommendInput& in);

/// The state model sampled for the gap probability (the geometric model at every fidelity
/// until an MPS surrogate exists).
StateModel make_state_model(const RecommendInput& in);

/// Runs the search with `model` and derives the rest. Throws InputError when the margin
/// leaves no positive spacing.
Recommendation recommend(const RecommendInput& in, const CrossSectionModel& model);

/// recommend(in, make_model(in)).
Recommendation recommend(const RecommendInput& in);

}  // namespace roadfuse::planning
