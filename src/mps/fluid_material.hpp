#pragma once
// Per-particle material of the MPS solver: density, Carreau viscosity (Eq. 18) with an
// Arrhenius shift and the Kitano fibre factor, the enthalpy model (Eq. 1-6) with solid and
// melt conductivities (Eq. 7 mixtures), surface tension (Eq. 19 via Kondo et al. 2007), and
// what a solidified particle does. Built from a materials::Material or directly.
#include <string>

#include "materials/carreau.hpp"
#include "materials/enthalpy.hpp"
#include "materials/material.hpp"

namespace roadfuse::mps {

/// What a particle whose matrix has solidified does.
enum class SolidBehaviour {
    Viscous,  ///< keeps flowing with `solid_viscosity_pa_s`
    Frozen,   ///< held in place (zero velocity), like a wall, until it melts again
};

struct FluidMaterial {
    std::string name = "fluid";
    double density_kg_m3 = 1000.0;
    materials::CarreauParams carreau{1e-3, 1e-3, 0.0, 1.0, 293.15, 0.0};
    double viscosity_factor = 1.0;  ///< Kitano relative viscosity (1 for a neat melt)
    materials::EnthalpyModel enthalpy{273.15, 273.15, 4.2e6, 4.2e6, 0.0, 1.0};
    double solid_conductivity_w_m_k = 0.6;
    double liquid_conductivity_w_m_k = 0.6;
    double surface_tension_n_m = 0.0;
    SolidBehaviour solid = SolidBehaviour::Viscous;
    double solid_viscosity_pa_s = 1e7;
    /// The particle counts as solid when its matrix liquid fraction (Eq. 1) is below this.
    double solid_below_liquid_fraction = 0.0;

    /// True when mu does not depend on the shear rate (Carreau n = 1 or mu_0 = mu_inf).
    bool newtonian() const;
};

/// A wall surface the fluid can wet: the contact angle sets the wall coefficient of Eq. 19.
struct WallSurface {
    std::string name = "wall";
    double contact_angle_deg = 90.0;
};

/// The composite melt of a material file: Eq. 7 mixtures, Eq. 6 latent heat, Eq. 18 with the
/// Kitano factor. Solidified particles are frozen when their matrix liquid fraction is < 0.5.
FluidMaterial fluid_material(const materials::Material& m);

/// A Newtonian, isothermal fluid.
FluidMaterial newtonian_fluid(double density_kg_m3, double viscosity_pa_s,
                              double surface_tension_n_m = 0.0);

/// Dynamic viscosity of a particle at a shear rate, temperature and matrix liquid fraction.
double particle_viscosity(const FluidMaterial& m, double shear_rate_1_s, double temperature_k,
                          double liquid_fraction);

/// True when the particle is solid by the material's threshold.
bool is_solid(const FluidMaterial& m, double liquid_fraction);

/// Thermal conductivity, linear in the matrix liquid fraction between solid and melt.
double particle_conductivity(const FluidMaterial& m, double liquid_fraction);

}  // namespace roadfuse::mps
