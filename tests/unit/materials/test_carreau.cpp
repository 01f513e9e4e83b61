#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "materials/carreau.hpp"
#include "materials/material_file.hpp"

namespace roadfuse::materials {
namespace {

const CarreauParams kParams{300.0, 2.0, 0.01, 0.6, 543.15, 55000.0};

TEST(Carreau, ZeroShearRateGivesMuZero) {
    EXPECT_DOUBLE_EQ(carreau_viscosity(kParams, 0.0), 300.0);
}

TEST(Carreau, InfiniteShearRateTendsToMuInfinity) {
    EXPECT_NEAR(carreau_viscosity(kParams, 1e14), 2.0, 0.01);
    EXPECT_GT(carreau_viscosity(kParams, 1e14), 2.0);
}

TEST(Carreau, PowerLawRegimeHasSlopeNMinusOne) {
    const double g1 = 1e4, g2 = 1e5;
    CarreauParams p = kParams;
    p.mu_inf_pa_s = 0.0;
    const double slope = std::log(carreau_viscosity(p, g2) / carreau_viscosity(p, g1)) /
                         std::log(g2 / g1);
    EXPECT_NEAR(slope, p.n - 1.0, 1e-3);
}

TEST(Carreau, NEqualsOneIsNewtonianAtEveryShearRate) {
    CarreauParams p = kParams;
    p.n = 1.0;
    for (double g : {0.0, 1.0, 1e3, 1e8}) EXPECT_DOUBLE_EQ(carreau_viscosity(p, g), 300.0);
}

TEST(Carreau, ShearThinningIsMonotonic) {
    double prev = 1e300;
    for (double g = 1e-2; g < 1e7; g *= 1.5) {
        const double mu = carreau_viscosity(kParams, g);
        EXPECT_LT(mu, prev);
        prev = mu;
    }
}

TEST(Carreau, ArrheniusShiftIsOneAtReferenceAndThinsWhenHotter) {
    EXPECT_DOUBLE_EQ(arrhenius_shift(543.15, 543.15, 55000.0), 1.0);
    EXPECT_DOUBLE_EQ(carreau_viscosity(kParams, 0.0, 543.15), 300.0);
    EXPECT_LT(carreau_viscosity(kParams, 0.0, 573.15), 300.0);
    EXPECT_GT(carreau_viscosity(kParams, 0.0, 513.15), 300.0);
    const double expected = 300.0 * std::exp(55000.0 / kGasConstant * (1 / 513.15 - 1 / 543.15));
    EXPECT_NEAR(carreau_viscosity(kParams, 0.0, 513.15), expected, 1e-9 * expected);
}

TEST(Kitano, RelativeViscosityOfTheFibreFilledMelt) {
    EXPECT_DOUBLE_EQ(kitano_factor(0.0, 17.0), 1.0);
    const double a = 0.54 - 0.0125 * 17.0;
    EXPECT_NEAR(kitano_factor(0.12, 17.0), 1.0 / std::pow(1.0 - 0.12 / a, 2), 1e-12);
    EXPECT_THROW(kitano_factor(0.4, 17.0), InputError);  // beyond maximum packing
}

TEST(Kitano, CompositeViscosityIsMatrixTimesFactor) {
    const Material m = load_material("onyx");
    const double t = m.process.nozzle_temperature_k;
    EXPECT_NEAR(composite_viscosity(m, 10.0, t),
                carreau_viscosity(carreau_params(m.matrix), 10.0, t) *
                    kitano_factor(m.fibre.volume_fraction, fibre_aspect_ratio(m.fibre)),
                1e-9);
    EXPECT_GT(composite_viscosity(m, 10.0, t), carreau_viscosity(carreau_params(m.matrix), 10.0, t));
}

}  // namespace
}  // namespace roadfuse::materials
