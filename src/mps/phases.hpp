#pragma once
// The phases of one MPS step (internal to the module). Each reads and writes the explicit
// state; the workspace holds the neighbour list and the linear systems.
#include <algorithm>
#include <cstddef>

#include "mps/solver.hpp"

namespace roadfuse::mps::detail {

void prepare_particles(State& s, const Params& p, Workspace& w);
void apply_explicit_forces(State& s, const Params& p, Workspace& w, double dt);
/// Per-particle viscosity (Eq. 18 with the shear rate, temperature and liquid fraction).
void update_viscosity(State& s, const Params& p, const Workspace& w);
void solve_viscosity(State& s, const Params& p, Workspace& w, double dt, StepReport& r);
/// Adds sign dt a_p (the last step's pressure acceleration) to moving particles' velocities.
void add_pressure_acceleration(State& s, const Params& p, const Workspace& w, double dt,
                               double sign);
void solve_pressure(State& s, const Params& p, Workspace& w, double dt, StepReport& r);
void correct_velocity(State& s, const Params& p, Workspace& w, double dt);
void resolve_collisions(State& s, const Params& p, const Workspace& w, double dt);
void solve_heat(State& s, const Params& p, Workspace& w, double dt, StepReport& r);
void check_state(const State& s, const Params& p, const Workspace& w, double dt);

/// Message head for a failure at particle i.
std::string failure_at(const State& s, std::size_t i, const std::string& what);
/// The particle whose row of A x = b has the largest residual |(A x - b)_k| (unknown[i] = k):
/// where a solve that did not converge is worst.
std::size_t worst_residual_particle(const CsrMatrix& a, const std::vector<double>& b,
                                    const std::vector<double>& x, const std::vector<int>& unknown);
[[noreturn]] void fail(const State& s, const Params& p, double dt, const std::string& what);

/// Factor beta of the wall boundary value: a wall or dummy particle j seen from fluid i
/// enters the operators as phi_ghost - phi_i = beta (phi_wall - phi_i). With the wall's
/// geometry this is the linear extrapolation to the wall surface (Morris et al. 1997),
/// else 1 (the wall particle's own value).
inline double ghost_factor(const Particles& p, std::size_t j, Vec2 r_ij, double l0) {
    const Vec2 n = p.wall_normal[j];
    if (n.x == 0.0 && n.y == 0.0) return 1.0;
    const double di = std::max(-dot(r_ij, n) - p.wall_depth[j], 0.5 * l0);
    return 1.0 + p.wall_depth[j] / di;
}

/// mu_ij of the viscous operator: the harmonic mean of two fluid particles' viscosities, the
/// fluid's own against a wall.
[[gnu::always_inline]] inline double pair_viscosity(const Particles& q, std::size_t i,
                                                    std::size_t j) {
    if (q.kind[j] != Kind::Fluid) return q.viscosity[i];
    const double a = q.viscosity[i];
    const double b = q.viscosity[j];
    return a == b ? a : 2.0 * a * b / (a + b);  // no division for equal viscosities
}

/// Calls f(j, r_ij, r2, w) for neighbours j of i closer than re (r_ij = r_j - r_i; r2
/// clamped below at r_min^2, w by Eq. 10).
template <class F>
inline void for_neighbours(const State& s, const Params& p, const Workspace& w, std::size_t i,
                           double re, F&& f) {
    const auto& pos = s.particles.position;
    const bool near = re <= w.near_neighbours.radius_m && w.near_neighbours.size() == pos.size();
    const auto& nl = near ? w.near_neighbours : w.neighbours;
    const double re2 = re * re;
    const double rmin = p.kernel.min_distance_factor * p.kernel.spacing_m;
    const double rmin2 = rmin * rmin;
    const Vec2 ri = pos[i];
    for (int k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(nl.index[static_cast<std::size_t>(k)]);
        const Vec2 r = displacement(p.domain, ri, pos[j]);
        const double r2 = norm2(r);
        if (r2 >= re2) continue;
        const double rc = r2 > rmin2 ? r2 : rmin2;
        f(j, r, rc, re / std::sqrt(rc) - 1.0);
    }
}

inline double density_radius(const Params& p) {
    return p.kernel.density_radius_factor * p.kernel.spacing_m;
}
inline double laplacian_radius(const Params& p) {
    return p.kernel.laplacian_radius_factor * p.kernel.spacing_m;
}

}  // namespace roadfuse::mps::detail
