#include <gtest/gtest.h>

#include <cmath>

#include "materials/enthalpy.hpp"
#include "materials/material_file.hpp"

namespace roadfuse::materials {
namespace {

EnthalpyModel plateau_model() {
    // Isothermal phase change (T_L = T_s): the plateau of Eq. 2.
    return {400.0, 400.0, 2.0e6, 3.0e6, 5.0e7, 0.88};
}

TEST(Enthalpy, IsContinuousAtBothEndsOfTheMeltingRange) {
    const Material onyx = load_material("onyx");
    const EnthalpyModel e = enthalpy_model(onyx);
    const double eps = 1e-9;
    for (double h : {e.solidus_enthalpy_j_m3(), e.liquidus_enthalpy_j_m3()}) {
        EXPECT_NEAR(temperature_from_enthalpy(e, h - eps * h),
                    temperature_from_enthalpy(e, h + eps * h), 1e-4);
        EXPECT_NEAR(composite_liquid_fraction(e, h - eps * h),
                    composite_liquid_fraction(e, h + eps * h), 1e-6);
    }
}

TEST(Enthalpy, TemperatureAndLiquidFractionAreMonotonicInEnthalpy) {
    const EnthalpyModel e = enthalpy_model(load_material("onyx"));
    double t_prev = -1e9, eta_prev = -1;
    const double h0 = enthalpy_from_temperature(e, 300.0);
    const double h1 = enthalpy_from_temperature(e, 600.0);
    for (int i = 0; i <= 2000; ++i) {
        const double h = h0 + (h1 - h0) * i / 2000.0;
        const double t = temperature_from_enthalpy(e, h);
        const double eta = composite_liquid_fraction(e, h);
        EXPECT_GE(t, t_prev);
        EXPECT_GE(eta, eta_prev);
        t_prev = t;
        eta_prev = eta;
    }
}

TEST(Enthalpy, PlateauAtSolidificationTemperature) {
    const EnthalpyModel e = plateau_model();
    const double hs = e.solidus_enthalpy_j_m3();
    const double hl = e.liquidus_enthalpy_j_m3();
    EXPECT_DOUBLE_EQ(hl - hs, e.latent_heat_j_m3);
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const double h = hs + f * (hl - hs);
        EXPECT_DOUBLE_EQ(temperature_from_enthalpy(e, h), 400.0);
        EXPECT_NEAR(matrix_liquid_fraction(e, h), f, 1e-12);        // Eq. 1
        EXPECT_NEAR(composite_liquid_fraction(e, h), 0.88 * f, 1e-12);  // Eq. 6
    }
    // Eq. 2 on both sides of the plateau.
    EXPECT_DOUBLE_EQ(temperature_from_enthalpy(e, hs - 2.0e6 * 10), 390.0);
    EXPECT_DOUBLE_EQ(temperature_from_enthalpy(e, hl + 3.0e6 * 10), 410.0);
}

TEST(Enthalpy, CompositeLatentHeatIsMatrixLatentHeatTimesOneMinusVf) {
    const Material m = load_material("onyx");
    const EnthalpyModel e = enthalpy_model(m);
    const double matrix_latent_per_volume = m.matrix.solid_density_kg_m3 * m.matrix.latent_heat_j_kg;
    EXPECT_NEAR(e.latent_heat_j_m3, (1.0 - m.fibre.volume_fraction) * matrix_latent_per_volume,
                1e-6 * matrix_latent_per_volume);
    EXPECT_DOUBLE_EQ(e.max_liquid_fraction, 1.0 - m.fibre.volume_fraction);
    const double h_melt = enthalpy_from_temperature(e, m.process.nozzle_temperature_k);
    EXPECT_DOUBLE_EQ(composite_liquid_fraction(e, h_melt), 1.0 - m.fibre.volume_fraction);
    EXPECT_DOUBLE_EQ(composite_liquid_fraction(e, enthalpy_from_temperature(e, 300.0)), 0.0);
}

TEST(Enthalpy, RoundTripTemperatureEnthalpyTemperature) {
    for (const auto& name : bundled_material_names()) {
        const EnthalpyModel e = enthalpy_model(load_material(name));
        for (double t = 250.0; t <= 650.0; t += 0.37) {
            EXPECT_NEAR(temperature_from_enthalpy(e, enthalpy_from_temperature(e, t)), t, 1e-9 * t)
                << name << " at " << t;
        }
    }
}

TEST(Enthalpy, ZeroLatentHeatSofteningRangeHasLinearLiquidFraction) {
    const EnthalpyModel e = enthalpy_model(load_material("petg"));
    ASSERT_EQ(e.latent_heat_j_m3, 0.0);
    const double mid = 0.5 * (e.solidification_temperature_k + e.melting_temperature_k);
    EXPECT_NEAR(matrix_liquid_fraction(e, enthalpy_from_temperature(e, mid)), 0.5, 1e-12);
}

}  // namespace
}  // namespace roadfuse::materials
