#pragma once
// Implicit heat conduction (method paper Eq. 17) on the enthalpy formulation (Eq. 1-6):
//   (H_i^{n+1} - H_i^n) / dt = 2d / (lambda0 n0) sum_j k_ij (T_j^{n+1} - T_i^{n+1}) w(r_ij)
//   - h_conv / l0 (T_i^{n+1} - T_amb) on free-surface particles,
// k_ij the harmonic mean of the particles' conductivities (linear in the liquid fraction
// between solid and melt). T(H) is non-linear (latent heat), so each step linearises
// H^{k+1} = H^k + C_app (T^{k+1} - T^k) with the apparent heat capacity C_app = dH/dT at H^k
// and repeats (Newton on the enthalpy); each pass is a symmetric positive definite system
// solved by CG. Wall and dummy particles hold Dirichlet temperatures, imposed at the wall
// surface through their ghost values.
#include "materials/enthalpy.hpp"

namespace roadfuse::mps {

/// dH/dT at enthalpy h (J/(m^3 K)); on an isothermal plateau a large finite value.
double apparent_heat_capacity(const materials::EnthalpyModel& e, double h);

}  // namespace roadfuse::mps
