#pragma once
// A deposition scene in the plane across the road (method paper Sec. 3-5): the substrate
// (heated bed, or the previous layer on it), the nozzle as columns of wall particles on a
// lattice across the plane, and the inflow.
//
// The nozzle. Each lattice column x_c above the face height is absent, part of the face plate
// (a wall row and three dummy rows), or open. A column is open while it lies inside the hole's
// chord, part of the plate while inside the face's chord, absent outside; as the nozzle passes
// the plane the chords grow and shrink (Eq. 21-22 for the paper's sliding model) and columns
// change role, so both edges of hole and face follow their chords to within one spacing.
//
// The inflow. An open column is a piston of four moving-wall rows driven down at a common
// speed; when its bottom row has moved one spacing below the face it becomes fluid at nozzle
// temperature and a new row is added on top. The piston speed follows the rate chord width x
// v_z (Eq. 20) with a feedback on the emitted area, so that the road receives exactly
// round(A / l0^2) particles: the count never exceeds it, and the last closing column makes up
// any shortfall. No fluid particle is ever removed.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mps/solver.hpp"
#include "scenes/spec.hpp"

namespace roadfuse::scenes {

/// Fluid materials (Params::materials) and wall surfaces (Params::walls) of every scene.
inline constexpr std::uint16_t kRoadMaterial = 0;       ///< the road being laid
inline constexpr std::uint16_t kFirstRoadMaterial = 1;  ///< the first road of a pair
inline constexpr std::uint16_t kLayerMaterial = 2;      ///< the previous layer (substrate)
/// The bed surface's conducting layers (bed_surface.hpp), top first: kBedSurfaceMaterial + k.
inline constexpr std::uint16_t kBedSurfaceMaterial = 3;
inline constexpr std::uint16_t kBedWall = 0;
inline constexpr std::uint16_t kNozzleWall = 1;
/// Wall rows of the bed and of the face plate (a wall row and dummies: covers r_e = 3.1 l0).
inline constexpr int kBedRows = 4;

/// The material of a road (the one being laid or the first of a pair), not of a substrate.
inline bool is_road_material(std::uint16_t m) {
    return m == kRoadMaterial || m == kFirstRoadMaterial;
}

enum class ColumnMode : std::uint8_t { absent, plate, open };

struct NozzleColumn {
    double x_m = 0.0;
    ColumnMode mode = ColumnMode::absent;
    std::vector<std::size_t> ids;  ///< its particles, bottom row first
};

/// The passing nozzle and its inflow bookkeeping.
struct Nozzle {
    NozzleModel model = NozzleModel::section;
    double centre_x_m = 0.0;
    double face_y_m = 0.0;
    double hole_radius_m = 0.0;
    double face_radius_m = 0.0;
    double speed_m_s = 0.0;     ///< v_x
    double ejection_m_s = 0.0;  ///< v_z, Eq. 20
    double temperature_k = 0.0;
    double spacing_m = 0.0;
    std::vector<NozzleColumn> columns;
    long emitted = 0;           ///< piston rows turned into fluid
    /// round(area / l0^2): the road's particles (model `paper`: of the mirrored road, its
    /// left half and the mirror image, see mirrored_count).
    long target = 0;
    double piston_m_s = 0.0;    ///< last piston speed
    bool finished = false;      ///< the hole has passed; no more inflow
};

/// Hole and face intervals [lo, hi] across the plane at time t (empty when lo >= hi).
struct NozzleSection {
    double hole_lo, hole_hi;
    double face_lo, face_hi;
    double inflow_area_m2;  ///< area the plane should have received by t
    double inflow_rate_m2_s;
};

NozzleSection nozzle_section(const Nozzle& n, double time_s);

struct Scene {
    SceneSpec spec;
    mps::State state;
    mps::Params params;
    Nozzle nozzle;
    double substrate_y_m = 0.0;  ///< top of bed or previous layer
    double leave_time_s = 0.0;   ///< the nozzle has left the plane
    bool pair = false;
    double first_centre_x_m = 0.0;
};

/// The relaxed-film calibration of Eq. 19 (mps::relaxed_surface_correction) of a melt in the
/// scenes: at the capped Ohnesorge number the film is the same in particle units for every
/// melt and spacing (mps/surface_tension.hpp), so it is measured once. Measured with the
/// scenes' parameters for Onyx at l0 = 30, 15 and 10 um and PLA at 30 um: 0.676, 0.678,
/// 0.686, 0.682 (the spread is the film's time-averaging scatter, below 1.5 % in sigma);
/// tests/unit/scenes/test_surface_tension_scene.cpp repeats the measurement.
inline constexpr double kMeltSurfaceCorrection = 0.68;

/// What a result simulated with the split step must be read with: its capillary creep in a
/// melt runs 11-56 times faster than Stokes theory (the capillary-levelling benchmark, more at
/// finer spacings), and the experimental coupled step, whose creep is near that rate, joins
/// case E's roads further apart (README, deposition scenes and spacing section).
inline constexpr const char* kCapillaryCreepNote =
    "the simulated capillary creep that rounds and joins the roads runs 11-56 times faster than "
    "Stokes theory (more at finer spacings); the experimental coupled solver "
    "(simulate --coupled-stokes), whose creep is near that rate, joins roads further apart "
    "(case E's critical spacing at standard: 0.69-0.70 mm here, 0.73-0.74 mm with it): read a "
    "simulated critical spacing as uncertain by about 0.04 mm";

/// The same for runs with the coupled step, whose creep is near the Stokes rate.
inline constexpr const char* kCoupledStokesNote =
    "velocity and pressure solved together (experimental): the capillary creep runs near the "
    "Stokes rate, but at coarse a joint narrower than one particle spacing decides the state, so "
    "the critical spacing is only resolved from standard up (case E: 0.73-0.74 mm there)";

/// The note for simulated spacings: the coupled step's with `coupled_stokes`, else the split
/// step's creep.
inline const char* simulated_spacing_note(bool coupled_stokes) {
    return coupled_stokes ? kCoupledStokesNote : kCapillaryCreepNote;
}

/// The Eq. 19 calibration of the spec's scenes (all 1 without surface tension): the same for
/// every road of one fluid and fidelity. kMeltSurfaceCorrection for a melt at the capped
/// Ohnesorge number, else mps::relaxed_surface_corrections (a relaxed film, about a second).
/// Every scene built from a spec without `surface_corrections` takes the same.
std::vector<double> surface_tension_corrections(const SceneSpec& spec);

/// Substrate and nozzle for a road of `area_m2` centred at x = 0; for a pair the bed reaches
/// left to the first road's centre at -spacing.
Scene build_road_scene(const SceneSpec& spec, double area_m2);

/// Adds the first road of a pair from the state of its own simulation (centred at x = 0 there),
/// shifted to its centre at -spacing; `half` keeps only its half nearest the joint. For model
/// `paper` the first road is its left half and the mirror image (as its outline is measured).
/// The bed surface's particles (bed_surface.hpp) take the state of those under the first road
/// in its own scene, in the same place relative to it.
void add_first_road(Scene& scene, const mps::State& first, FirstRoad part);

/// Sets the nozzle for the next step at the scene's time: column roles, piston speed, inflow.
void drive_nozzle(Scene& scene);

/// Particles of the road being laid that its mirrored outline holds (model `paper`): one for
/// each road particle within a quarter spacing left of the axis (kept once), two for each
/// further left (kept and mirrored), none right of the axis.
long mirrored_count(const mps::Particles& q, double axis_x_m, double spacing_m);

/// The road's particles as the model measures them: all emitted ones (`section`), or the
/// mirrored count (`paper`).
long delivered(const Scene& scene);

/// Number of fluid particles of a material.
std::size_t count_fluid(const mps::State& s, std::uint16_t material);

}  // namespace roadfuse::scenes
