#pragma once
// What a deposition scene is asked to simulate, in SI units: a plain description parsed from
// the command line (or built by a caller), validated by validate_spec() before anything is
// built. One road on a substrate, or a pair: a second road laid beside a first.
#include <optional>
#include <string>
#include <vector>

#include "materials/material.hpp"
#include "scenes/bed_surface.hpp"

namespace roadfuse::scenes {

/// `section` (default): both chord edges of hole and face follow the plane's chords, so the
/// scene is symmetric. `paper`: the method paper's sliding nozzle (Eq. 21-22), left half only,
/// cut off at 0.9 r_h, the right half obtained by mirroring the left.
enum class NozzleModel { section, paper };
/// `flow`: isothermal at the nozzle temperature; `full`: flow with heat and solidification.
enum class Physics { flow, full };
/// The heated bed, or the previous layer (a solid slab of the material on the bed).
enum class Substrate { bed, layer };
/// The first road of a pair: all of it, or only the half nearest the joint (as the paper).
enum class FirstRoad { full, half };

struct Fidelity {
    std::string name;
    double spacing_m;
};

/// coarse 30 um, standard 15 um (the paper's), fine 10 um, reference 7.5 um.
Fidelity fidelity_from_name(const std::string& name);

struct SceneSpec {
    // Road and motion
    double height_m = 0.0;            ///< nozzle face above the substrate
    double area_m2 = 0.0;             ///< cross-section of the (second) road
    double speed_m_s = 0.0;           ///< print speed v_x
    // Pair
    std::optional<double> spacing_m;  ///< centre-line spacing; empty: a single road
    std::optional<double> first_area_m2;
    double delay_s = 1.0;             ///< between the two passes over the plane
    FirstRoad first_road = FirstRoad::full;
    // Nozzle
    double hole_diameter_m = 0.4e-3;
    double face_ratio = 2.4;          ///< face diameter / hole diameter
    NozzleModel model = NozzleModel::section;
    // Material and temperatures
    materials::Material material;
    double viscosity_factor = 1.0;    ///< scales the Carreau viscosities
    double nozzle_temperature_k = 0.0;
    double bed_temperature_k = 0.0;
    double ambient_temperature_k = 0.0;
    double heat_loss_w_m2_k = 0.0;
    Substrate substrate = Substrate::bed;
    double substrate_temperature_k = 0.0;
    double substrate_thickness_m = 0.0;  ///< 0: the nozzle height
    /// Road/bed thermal contact conductance (W/(m^2 K)), overriding the surface file's; empty:
    /// the surface file's, else the default estimate; kPerfectBedContact (+inf): a perfect
    /// contact, the bed's wall particles at bed temperature (bed_contact.hpp). With a bed
    /// surface it acts between the road and the surface's top layer.
    std::optional<double> bed_contact_w_m2_k;
    /// The build surface on the heated plate (bed_surface.hpp): its conducting layers as
    /// solid particles over the plate's wall rows; empty: the wall rows are the surface.
    /// With `Physics::flow` only its contact angle is used (the bed is a wall).
    std::optional<BedSurface> bed_surface;
    // Model and numerics
    Physics physics = Physics::full;
    bool surface_tension = true;      ///< Eq. 19 (it shapes the joint of a pair; README)
    /// Velocity and pressure solved together (mps::ViscosityMode::Coupled, experimental: a
    /// direct solve per step; README, MPS known shortfalls and deposition scenes).
    bool coupled_stokes = false;
    /// Eq. 19's calibration per scene material, computed once (surface_tension_corrections)
    /// for runs of one fluid and fidelity; empty: each run calibrates.
    std::vector<double> surface_corrections;
    Fidelity fidelity{"coarse", 30e-6};
    double time_limit_s = 0.0;        ///< 0: the nozzle passage plus 3 s
    long max_steps = 200000;
};

/// The spec with the process temperatures and heat loss of its material where they are 0.
SceneSpec with_material_defaults(SceneSpec s);

/// Throws InputError naming the option (CLI spelling) and value of the first impossible
/// parameter, and why (for example a road that cannot reach the nozzle face).
void validate_spec(const SceneSpec& s);

/// Area of the first road of a pair (first_area_m2 or area_m2).
double first_area(const SceneSpec& s);

/// The nozzle passage time: from the hole's leading edge over the plane until the face has
/// left it, (r_h + r_f) / v_x.
double passage_time_s(const SceneSpec& s);

const char* to_string(NozzleModel m);
const char* to_string(Physics p);
const char* to_string(Substrate s);

}  // namespace roadfuse::scenes
