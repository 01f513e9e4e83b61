#pragma once
// Enthalpy formulation of melting and solidification for a composite particle: the method
// paper's Eq. 1-6 (after Voller et al.), as corrected in the project's errata:
//   eta_m = 0 (H < H_s), (H - H_s)/(H_L - H_s) (H_s <= H <= H_L), 1 (H > H_L)      (Eq. 1)
//   T = T_s + (H - H_s)/C_s below H_s, on the melting range between, and
//   T = T_L + (H - H_L)/C_l above H_L                                               (Eq. 2)
//   eta_c = 1 - (V_f + F_s) = (1 - V_f) eta_m                                      (Eq. 6)
// H is per unit volume (J/m^3) with H(0 K) = 0 on the solid branch. With T_L = T_s the melting
// range is the isothermal plateau of Eq. 2; with T_L > T_s the latent heat is released
// linearly over [T_s, T_L] (a mushy range).
#include "materials/material.hpp"

namespace roadfuse::materials {

struct EnthalpyModel {
    double solidification_temperature_k;    ///< T_s
    double melting_temperature_k;           ///< T_L >= T_s
    double solid_heat_capacity_j_m3_k;      ///< C_s = rho_s c_s of the composite
    double liquid_heat_capacity_j_m3_k;     ///< C_l = rho_l c_l of the composite
    double latent_heat_j_m3;                ///< composite latent heat per volume
    double max_liquid_fraction;             ///< 1 - V_f

    double solidus_enthalpy_j_m3() const;   ///< H_s
    double liquidus_enthalpy_j_m3() const;  ///< H_L
};

/// The composite particle model of a material.
EnthalpyModel enthalpy_model(const Material& m);

/// H(T), continuous and strictly increasing (except on an isothermal plateau, where the
/// solid end H_s is returned for T = T_s).
double enthalpy_from_temperature(const EnthalpyModel& e, double temperature_k);

/// T(H) of Eq. 2.
double temperature_from_enthalpy(const EnthalpyModel& e, double enthalpy_j_m3);

/// Molten fraction of the matrix, eta_m of Eq. 1, in [0, 1].
double matrix_liquid_fraction(const EnthalpyModel& e, double enthalpy_j_m3);

/// Liquid fraction of the composite particle, eta_c of Eq. 6, in [0, 1 - V_f].
double composite_liquid_fraction(const EnthalpyModel& e, double enthalpy_j_m3);

}  // namespace roadfuse::materials
