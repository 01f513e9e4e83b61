#pragma once
// The particle model of `check`: a class's pair simulated by the deposition scenes (MPS) at a
// particle fidelity. The state, gaps and void come from the simulated pair at the class's own
// spacing (two runs: the first road with its cooling, then the second road). Only a class
// that is not fused needs the spacing to print at: its critical and full-fusion spacings come
// from a spacing search of the same scene (bracketing and bisection to `resolution_m`, reusing
// the first road and the class's own evaluation). A fused class keeps the geometric screen's
// spacings, and its `model` says so ("coarse; spacings geometric").
#include <string>

#include "check/check.hpp"
#include "materials/material.hpp"

namespace roadfuse::check {

struct ParticleModelOptions {
    std::string fidelity = "coarse";    ///< coarse | standard | fine | reference
    double nozzle_m = 0.4e-3;           ///< hole diameter (the G-code's nozzle)
    double void_tolerance = 0.02;
    double resolution_m = 0.01e-3;      ///< of the critical and full-fusion spacings
    bool search_fused = false;          ///< search the spacings of fused classes too
    bool coupled_stokes = false;        ///< velocity and pressure together (experimental)
    CheckOptions screen{};              ///< for the geometric spacings of fused classes
};

/// Throws InputError for a fidelity the scenes do not know.
ParticleModel mps_particle_model(const materials::Material& material,
                                 const ParticleModelOptions& o);

}  // namespace roadfuse::check
