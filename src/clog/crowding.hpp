#pragma once
// Tier A: a crowding / rod-jamming criterion for fibre bridging in the shrinking zone.
//
// Random-contact equation for thin rods (Philipse 1996, Langmuir 12:1127):
//     N_c = (8/pi) phi (L/d) <sin gamma>,
// the mean number of contacts per rod at volume fraction phi, aspect ratio L/d, with gamma the
// angle between two rods. Random rod packings jam at phi L/d = 5.4 (Philipse 1996), i.e.
// N_J = 10.8 for isotropic rods (<sin gamma> = pi/4); Wouterse, Luding & Philipse (2009,
// Granular Matter 11:169) measured about 9.8 contacts in thin-rod packings and a caging number
// of 9. The converging flow turns the filament's aligned fibres towards the wall (seed
// document Fig. 6, 13), so the criterion uses the isotropic (conservative) <sin gamma>.
//
// Geometry enters through the tent number T = L sin(alpha) / R_end, for every converging part
// of the wall (half-angle alpha, radius R_end at its downstream end): a fibre resting on the
// cone wall above the lip that spans the axis (T >= 1) lets two fibres lean into a tent over
// the opening, a one-step arch. Verdict: N_c < N_J -> flow (no connected contact network can
// form); N_c >= N_J and T >= 1 -> clog; N_c >= N_J and T < 1 -> partial (a network forms but
// an arch must be built from several fibres: intermittent clogging). No parameter is fitted to
// the seed document's table.
#include <string>

#include "clog/nozzle.hpp"
#include "materials/material.hpp"

namespace roadfuse::clog {

struct FibreSpec {
    double length_m = 0.12e-3;
    double diameter_m = 7e-6;
    double volume_fraction = 0.1334;
};

enum class Verdict { flow, partial, clog };
std::string to_string(Verdict v);

struct TierAParams {
    double jamming_contact_number = 10.8;      ///< N_J = 2 x 5.4 (Philipse 1996)
    double mean_sin_gamma = 0.7853981633974483;  ///< pi/4: isotropic orientation
};

struct TierAResult {
    double crowding = 0;                ///< phi L / d
    double contact_number = 0;          ///< N_c
    double jamming_contact_number = 0;  ///< N_J
    double tent_number = 0;             ///< max over converging wall parts of L sin(a)/R_end
    double tent_half_angle_rad = 0;     ///< alpha of the part that sets the tent number
    double tent_radius_m = 0;           ///< R_end of that part
    Verdict verdict = Verdict::flow;
};

/// Fibre data of a material; throws InputError for a neat polymer (no fibres).
FibreSpec fibre_from_material(const materials::Material& m);

/// Throws InputError (key = option name) for impossible fibre data.
void validate(const FibreSpec& f);

/// Tent number of a fibre of length L on the wall profile (polyline vertices).
TierAResult tent_of_profile(double length_m, const Profile& p);

/// Tier A verdict for a fibre population in a nozzle.
TierAResult assess_tier_a(const FibreSpec& f, const NozzleGeometry& g, const TierAParams& p = {});

/// Tier A for a material's fibres in the document's nozzle with the given outlet diameter
/// (what `check` calls for the nozzle named in a G-code file). A neat polymer flows.
TierAResult assess_material(const materials::Material& m, double outlet_diameter_m);

}  // namespace roadfuse::clog
