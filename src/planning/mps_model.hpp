#pragma once
// The MPS fidelities of the cross-section model: the pair scene of the deposition module at
// each spacing asked for. What does not depend on the spacing (the first road's deposition and
// its cooling for the delay) is simulated once, on the first evaluation, and shared by every
// later one, so a spacing search costs one first road plus one second road per spacing.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/gap.hpp"
#include "geometry/road_model.hpp"
#include "planning/gap_probability.hpp"
#include "planning/spacing_search.hpp"
#include "scenes/spec.hpp"

namespace roadfuse::planning {

/// The deposition conditions of a pair beyond its cross-section: SI units.
struct PairProcess {
    double speed_m_s = 0.0;    ///< print speed of the second road
    double delay_s = 1.0;      ///< between the two passes over the plane
    double first_area_m2 = 0;  ///< 0: the road's own area
    bool on_bed = true;        ///< false: on the previous layer
    double hole_diameter_m = 0.4e-3;  ///< the nozzle's
    bool surface_tension = true;      ///< Eq. 19 in both roads' scenes
    /// Velocity and pressure solved together (scenes::SceneSpec::coupled_stokes, experimental).
    bool coupled_stokes = false;
    /// Road/bed thermal contact conductance, W/(m^2 K), as scenes::SceneSpec's: empty, the
    /// surface file's or the default estimate; scenes::kPerfectBedContact, a perfect contact.
    std::optional<double> bed_contact_w_m2_k;
    /// The build surface on the heated plate (scenes/bed_surface.hpp); empty: the scenes'
    /// default bed (wall rows at the bed temperature).
    std::optional<scenes::BedSurface> bed_surface;
};

/// The `roadfuse simulate` command that reruns the pair of spec `s` at `spacing_m`: every
/// option the pair scenes take from a process (the surface tension, bed contact and bed
/// surface included), numbers to 10 significant digits.
std::string rerun_command(const scenes::SceneSpec& s, double spacing_m);

/// The scene spec of a pair of `road` at an MPS fidelity (coarse, standard, fine, reference),
/// without its spacing, with the material's process temperatures.
scenes::SceneSpec pair_scene_spec(const geometry::RoadSection& road, const PairProcess& p,
                                  const materials::Material& m, const std::string& fidelity);

/// Statistics of the simulations a model has run so far.
struct MpsRunCount {
    long runs = 0;   ///< deposition runs, the first road included
    long steps = 0;
    double wall_s = 0.0;
    long particles = 0;  ///< of the largest pair scene
};

/// A cross-section model running the pair scene of `spec` (its spacing is ignored). The
/// returned model may be copied; copies share the first road. `count`, when given, is
/// updated after every run. Throws InputError for an impossible spec on first use.
CrossSectionModel mps_cross_section_model(const scenes::SceneSpec& spec,
                                          std::shared_ptr<MpsRunCount> count = {});

/// The simulated pair at one spacing, for pictures: its outline, joint frame and gap.
struct PairSection {
    geometry::Region material;
    geometry::PairFrame frame;
    geometry::GapMetrics gap;
};
PairSection mps_pair_section(scenes::SceneSpec spec, double spacing_m);

/// The spacing where a state changes, interpolated between the evaluations (ascending):
/// midway between the largest evaluated spacing where `holds` is true and the next evaluated
/// one above it where it fails; that spacing when none fails above it, `fallback_m` when it
/// holds at none.
double interpolated_threshold(const std::vector<Evaluation>& evaluations, double fallback_m,
                              const std::function<bool(const geometry::GapMetrics&)>& holds);

/// A state surrogate for the gap probability from an MPS spacing search at the nominal layer
/// height h0: the geometric model's spacings where the state stops being fused and where the
/// roads separate, at the sampled height, scaled by the ratio of the MPS ones (interpolated
/// from the search's evaluations; the search's spacings when it has none) and the geometric
/// ones at h0.
StateModel mps_state_surrogate(const geometry::RoadSection& road, const SpacingSearch& mps);

}  // namespace roadfuse::planning
