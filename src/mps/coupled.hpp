#pragma once
// Coupled Stokes step (ViscosityMode::Coupled, experimental): velocity and pressure solved
// together in one sparse system per step, instead of the viscous step followed by the
// pressure projection (Eq. 15-16). For moving fluid particles i:
//   rho/dt u_i - sum_j mu_ij L_ij (u_j - u_i) + G_i P = rho/dt u*_i          (Eq. 13, 12)
//   D_i u - tau <lap P>_i = delta_c (n_i - n0) / (n0 dt)    inside the fluid,
//   P_i - 2 mu_i n . (grad u)_i . n = 0                      on the free surface,
// with u* = u + dt (g + a_st) (Eq. 19 as a body force), G the gradient sum_j (P_j - P_i) e_ij,
// D the divergence sum_j (u_j - u_i) . e_ij (e_ij = (d / n0) r_ij w_ij / r_ij^2), walls by
// their no-slip ghosts, n the outward normal; the surface rows are the normal-stress balance of
// a free surface whose tension is a body force (Scriven 1960), which the projection's P = 0
// cannot hold. Walls and frozen fluid beside moving fluid take continuity rows of their own
// (their velocity known), as the split step's pressure rows do, so melt pressed into them is
// pushed back; on the surface, their pressure is the Eq. 10-weighted mean of their fluid
// neighbours' (plus the hydrostatic difference; Adami, Hu & Adams 2012). tau = tau_factor l0^2
// / (mu + rho l0^2 / dt) is a Brezzi-Pitkaranta pressure stabilisation (the lattice's
// checkerboard is in the null space of G). A particle is on the free surface when its number
// density is below the threshold and its neighbourhood is lopsided (CoupledParams::
// surface_asymmetry): by density alone a slightly expanded melt is "surface" inside, and its
// rows then hold an arbitrary normal's stress instead of continuity. Solved by a direct sparse
// LU (Eigen), its residual checked row by row, so it is for small scenes: it is what brings
// the capillary levelling of a melt film to the Stokes rate (README, MPS known shortfalls).

namespace roadfuse::mps {

struct State;
struct Params;
struct Workspace;
struct StepReport;

namespace detail {

/// The coupled phase of one step: velocities are u* on entry; on exit u^{n+1}, the
/// pressures, and positions advanced by dt u^{n+1} (moving walls by their own velocity).
void solve_coupled(State& s, const Params& p, Workspace& w, double dt, StepReport& r);

}  // namespace detail
}  // namespace roadfuse::mps
