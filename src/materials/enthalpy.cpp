#include "materials/enthalpy.hpp"

#include <algorithm>

namespace roadfuse::materials {

double EnthalpyModel::solidus_enthalpy_j_m3() const {
    return solid_heat_capacity_j_m3_k * solidification_temperature_k;
}

double EnthalpyModel::liquidus_enthalpy_j_m3() const {
    return solidus_enthalpy_j_m3() +
           solid_heat_capacity_j_m3_k * (melting_temperature_k - solidification_temperature_k) +
           latent_heat_j_m3;
}

EnthalpyModel enthalpy_model(const Material& m) {
    const Composite c = composite_properties(m);
    return {m.matrix.solidification_temperature_k,
            m.matrix.melting_temperature_k,
            c.solid_density_kg_m3 * c.solid_specific_heat_j_kg_k,
            c.melt_density_kg_m3 * c.melt_specific_heat_j_kg_k,
            c.latent_heat_j_m3,
            c.max_liquid_fraction};
}

double enthalpy_from_temperature(const EnthalpyModel& e, double t) {
    const double hs = e.solidus_enthalpy_j_m3();
    const double ts = e.solidification_temperature_k;
    const double tl = e.melting_temperature_k;
    if (t <= ts) return hs + e.solid_heat_capacity_j_m3_k * (t - ts);
    if (t < tl) {
        const double fraction = (t - ts) / (tl - ts);
        return hs + e.solid_heat_capacity_j_m3_k * (t - ts) + fraction * e.latent_heat_j_m3;
    }
    return e.liquidus_enthalpy_j_m3() + e.liquid_heat_capacity_j_m3_k * (t - tl);
}

double temperature_from_enthalpy(const EnthalpyModel& e, double h) {
    const double hs = e.solidus_enthalpy_j_m3();
    const double hl = e.liquidus_enthalpy_j_m3();
    const double ts = e.solidification_temperature_k;
    const double tl = e.melting_temperature_k;
    if (h < hs) return ts + (h - hs) / e.solid_heat_capacity_j_m3_k;
    if (h > hl) return tl + (h - hl) / e.liquid_heat_capacity_j_m3_k;
    if (hl <= hs) return ts;
    return ts + (tl - ts) * (h - hs) / (hl - hs);
}

double matrix_liquid_fraction(const EnthalpyModel& e, double h) {
    const double hs = e.solidus_enthalpy_j_m3();
    const double hl = e.liquidus_enthalpy_j_m3();
    if (h <= hs) return 0.0;
    if (h >= hl) return 1.0;
    return std::clamp((h - hs) / (hl - hs), 0.0, 1.0);
}

double composite_liquid_fraction(const EnthalpyModel& e, double h) {
    return e.max_liquid_fraction * matrix_liquid_fraction(e, h);
}

}  // namespace roadfuse::materials
