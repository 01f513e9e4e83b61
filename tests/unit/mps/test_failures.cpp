// Numerical failures are reported where they happen, with the step, time and the particle
// (index, kind, position): a step below dt_min at the fastest particle, and a viscous or heat
// solve that does not converge at its largest residual.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "materials/material_file.hpp"
#include "mps/fluid_material.hpp"
#include "mps/solver.hpp"
#include "mps/validation.hpp"

namespace roadfuse::mps {
namespace {

std::string failure_of(State& s, const Params& p) {
    Workspace w = make_workspace(p);
    try {
        step(s, p, w);
    } catch (const NumericalError& e) {
        return e.what();
    }
    return {};
}

std::size_t some_fluid_particle(const State& s) {
    std::size_t k = 0;
    while (s.particles.kind[k] != Kind::Fluid) ++k;
    return k + 7;  // not the first: the report must name this one, not particle 0
}

TEST(MpsFailures, TimeStepBelowDtMinNamesTheFastestParticle) {
    Params p;
    State s = hydrostatic_scene(10, 1e-3, p);
    const std::size_t k = some_fluid_particle(s);
    ASSERT_EQ(s.particles.kind[k], Kind::Fluid);
    s.particles.velocity[k] = {30.0, 0.0};  // Courant bound 0.2 x 0.01 m / 30 m/s = 6.7e-5 s
    p.time_step.dt_min_s = 1e-4;
    const std::string what = failure_of(s, p);
    EXPECT_NE(what.find("below dt_min"), std::string::npos) << what;
    EXPECT_NE(what.find("Courant bound"), std::string::npos) << what;
    EXPECT_NE(what.find("at particle " + std::to_string(k) + " (fluid"), std::string::npos) << what;
    EXPECT_NE(what.find("MPS step 0"), std::string::npos) << what;
}

TEST(MpsFailures, ViscousSolveThatDoesNotConvergeNamesAParticle) {
    Params p;
    State s = hydrostatic_scene(10, 100.0, p);  // a melt-like 100 Pa s: IC(0), several iterations
    p.viscosity.cg_max_iterations = 1;
    p.viscosity.cg_tolerance = 1e-15;
    const std::string what = failure_of(s, p);
    // The x system is solved at once (no load along x); the y system fails.
    EXPECT_NE(what.find("viscosity CG (y velocity) did not converge"), std::string::npos) << what;
    EXPECT_NE(what.find("largest residual at particle "), std::string::npos) << what;
}

TEST(MpsFailures, CoupledSolveWithAResidualNamesTheParticleOfItsRow) {
    Params p;
    State s = hydrostatic_scene(10, 100.0, p);
    p.viscosity.mode = ViscosityMode::Coupled;
    p.coupled.residual_tolerance = 1e-300;  // any rounding error of the direct solve
    const std::string what = failure_of(s, p);
    EXPECT_NE(what.find("coupled Stokes system: relative residual"), std::string::npos) << what;
    EXPECT_NE(what.find("at particle "), std::string::npos) << what;
    EXPECT_NE(what.find("MPS step 0"), std::string::npos) << what;
    State again = hydrostatic_scene(10, 100.0, p);
    p.coupled.residual_tolerance = Params{}.coupled.residual_tolerance;
    EXPECT_EQ(failure_of(again, p), "");  // the same solve passes the default tolerance
}

TEST(MpsFailures, HeatSolveThatDoesNotConvergeNamesAParticle) {
    Params p;
    State s = hydrostatic_scene(10, 100.0, p);
    p.materials = {fluid_material(materials::load_material("onyx"))};
    p.flow = false;
    p.heat.enabled = true;
    p.heat.cg_max_iterations = 1;
    p.heat.cg_tolerance = 1e-15;
    auto& q = s.particles;
    for (std::size_t i = 0; i < q.size(); ++i) {
        q.temperature[i] = q.kind[i] == Kind::Fluid ? 543.15 : 353.15;
        q.enthalpy[i] = std::numeric_limits<double>::quiet_NaN();
    }
    initialise(s, p);
    const std::string what = failure_of(s, p);
    EXPECT_NE(what.find("heat CG did not converge"), std::string::npos) << what;
    EXPECT_NE(what.find("largest residual at particle "), std::string::npos) << what;
}

}  // namespace
}  // namespace roadfuse::mps
