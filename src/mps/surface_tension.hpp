#pragma once
// Surface tension by the inter-particle potential of Kondo, Koshizuka & Takimoto (2007), the
// method paper's Eq. 19 (whose converted text garbles the polynomial; we use Kondo's form):
//   P(r) = -C (r - r_e)^2 (r - 1.5 r_min + 0.5 r_e) / 3   for r < r_e, 0 beyond,
//   so the pair force -dP/dr = -C (r - r_min)(r_e - r) repels below r_min = l0 and attracts
//   between r_min and r_e.
// C follows from sigma by requiring that splitting a square lattice along a line costs the
// energy of two surfaces: 2 sigma l0 = C sum_{i above, one column} sum_{j below} Q(r_ij),
// Q = -P/C. A wall of contact angle theta adheres with the Young-Dupre work
// sigma (1 + cos theta) instead of 2 sigma, so its coefficient is C (1 + cos theta) / 2.
#include <vector>

#include "mps/fluid_material.hpp"

namespace roadfuse::mps {

struct State;
struct Params;
struct Workspace;

/// Q(r) = (r - r_e)^2 (r - 1.5 r_min + 0.5 r_e) / 3 (the potential is -C Q).
inline double surface_potential_shape(double r, double re, double rmin) {
    if (r >= re) return 0.0;
    return (r - re) * (r - re) * (r - 1.5 * rmin + 0.5 * re) / 3.0;
}

/// dP/dr / C = (r - r_min)(r_e - r) for r < r_e.
inline double surface_force_shape(double r, double re, double rmin) {
    if (r >= re) return 0.0;
    return (r - rmin) * (re - r);
}

/// The lattice sum of Q across a straight cut (m^3 per column of width l0).
double surface_lattice_sum(double spacing_m, double radius_factor);

/// C_surface (J/m^4) for surface tension sigma on a lattice of spacing l0.
double surface_coefficient(double sigma_n_m, double spacing_m, double lattice_sum_m3);

/// (1 + cos theta) / 2 of a wall surface.
double wall_wetting_factor(const WallSurface& wall);

/// Adds the Eq. 19 accelerations to the velocity of moving fluid particles (u += dt a).
void add_surface_tension(State& s, const Params& p, const Workspace& w, double dt);

/// The potential's contribution to the pressure at each particle, the virial
/// -(1 / (2 d l0^2)) sum_j r_ij . F_ij (negative where the potential binds); the mechanical
/// pressure of the fluid is the solved pressure plus this.
std::vector<double> surface_tension_virial_pressure(const State& s, const Params& p,
                                                    const Workspace& w);

}  // namespace roadfuse::mps
