#pragma once
// Implicit viscosity (method paper Eq. 9, 16 and 18). For a polymer melt the explicit limit
// dt < l0^2 / (4 nu) is below 1e-9 s, so the viscous step is backward Euler:
//   rho_i / dt u_i - sum_j mu_ij l_ij (u_j - u_i) = rho_i / dt u*_i,
//   l_ij = 2d / (lambda0 n0) w(r_ij),  mu_ij = 2 mu_i mu_j / (mu_i + mu_j)  (Eq. 13 with
// a variable coefficient), symmetric positive definite, solved by CG for u and v. Walls
// enter through their ghost values (no slip at the wall surface). With shear thinning
// (Carreau, Eq. 18) mu_i depends on the shear rate sqrt(2 D:D) of the velocity gradient
// (Eq. 12 applied to u); the non-linearity is resolved by fixed-point (Picard) passes.
#include <vector>

namespace roadfuse::mps {

struct State;
struct Params;
struct Workspace;

/// Shear rate sqrt(2 D:D) at each moving fluid particle from the current velocities.
/// The implicit viscous matrix at the current velocities (as u*) into w.matrix (after
/// prepare_step(); exposed for tests).
void assemble_viscosity_system(State& s, const Params& p, Workspace& w, double dt);

std::vector<double> shear_rate(const State& s, const Params& p, const Workspace& w);

}  // namespace roadfuse::mps
