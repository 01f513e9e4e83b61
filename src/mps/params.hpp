#pragma once
// Parameters of the semi-implicit MPS solver (SI units). Defaults follow the method paper and
// Koshizuka's standard choices; every one can be changed by a scene or validation case.
#include <cstdint>
#include <vector>

#include "mps/fluid_material.hpp"
#include "mps/neighbours.hpp"
#include "mps/vec2.hpp"

namespace roadfuse::mps {

/// Jacobi, or zero-fill incomplete Cholesky in the natural order (IC(0)); Automatic takes
/// Jacobi for a strongly diagonally dominant matrix (off-diagonal row sums below a quarter of
/// the diagonal, e.g. a low-viscosity fluid's viscous matrix) and IC(0) otherwise.
/// ModifiedDiagonal: modified diagonal incomplete Cholesky on the matrix's own off-diagonals,
/// applied by Eisenstat's trick (one pass over the matrix per iteration and no factor).
enum class Preconditioner { Jacobi, IncompleteCholesky, Automatic, ModifiedDiagonal };
/// Coupled: velocity and pressure in one system per step (coupled.hpp), experimental.
enum class ViscosityMode { Implicit, Explicit, Off, Coupled };
/// Pressure-gradient form of the correction (kinematics.cpp). MinimumShift: Koshizuka's
/// sum_j (P_j - P_min,i) e_ij, always repulsive but not antisymmetric between pairs, so the
/// pressure exerts a net force on a free body (a square drop of 24 x 24 particles drifted at
/// 0.38 m/s within 8 ms and left its domain). Symmetric: sum_j (P_i + P_j - 2 P_b) e_ij with
/// P_b = min(0, min_k P_k), antisymmetric pair by pair (momentum conserved exactly) and
/// repulsive for every pair; the same gradient for a linear field on the lattice. For free
/// bodies only: dummy wall layers carry no pressure, so next to a wall the 2 (P_i - P_b)
/// sum e_ij part pushes fluid into it (the dam break at 40 columns fails at step 8).
enum class PressureGradient { MinimumShift, Symmetric };

struct KernelParams {
    double spacing_m = 1e-3;              ///< l0, the initial particle spacing
    double density_radius_factor = 2.1;   ///< r_e / l0 for n, gradient, divergence
    double laplacian_radius_factor = 3.1; ///< r_e / l0 for the Laplacian (Eq. 13)
    double min_distance_factor = 0.1;     ///< r clamp of Eq. 10, in l0
    double skin_factor = 0.3;             ///< neighbour-list skin, in l0
};

struct PressureParams {
    double delta = 0.2;              ///< weight of the density term in Eq. 15 (0 < delta < 1)
    /// Weight of the velocity-divergence term of Eq. 15 (1 as printed). With 1 the dam break
    /// blows up at the wall under the surge front (measured at l0 = a/10 and a/20); 0.5 is
    /// stable there and keeps the divergence correction.
    double divergence_weight = 0.5;
    double surface_threshold = 0.97; ///< free surface when n* < threshold n0
    PressureGradient gradient = PressureGradient::MinimumShift;
    /// Laplacian neighbours missing from a particle's neighbourhood (n_lap < n0_lap, walls and
    /// dummies counting as present) enter its pressure row as P = 0 ghosts, so that P falls
    /// to zero toward a free surface also where the surface particles are compressed above
    /// the detection threshold (the Eq. 19 potential's cohesion does that).
    bool surface_ghosts = false;
    bool clamp_negative = true;      ///< negative pressures set to 0 after the solve
    /// Relative diagonal shift that keeps the matrix definite without a free surface (a
    /// tiny artificial compressibility).
    double regularisation = 1e-6;
    double cg_tolerance = 1e-6;      ///< relative residual
    int cg_max_iterations = 2000;
    Preconditioner preconditioner = Preconditioner::ModifiedDiagonal;
    /// Fraction of the dropped fill lumped on the diagonal by the IC(0) or MDIC preconditioner
    /// (0: none; near 1: modified, Gustafsson 1978: fewer iterations on large systems). MDIC
    /// on the dam break benchmark (4.8k particles, 100 steps): 22.7, 21.2, 21.3 and 25.4 mean
    /// iterations at 0.97, 0.99, 0.995 and 1.
    double ic_modification = 0.99;
    /// Deflation of the pressure CG (mps/deflation.hpp) with one aggregate per square block of
    /// this many spacings (0: off, the plain preconditioned CG). With ModifiedDiagonal only.
    /// Dam break benchmark (1.6k, 4.8k, 10k particles, 60 steps), mean iterations with 3, 4,
    /// 5, 6 spacings: 8.0 / 8.5 / 8.9, 9.3 / 10.3 / 10.7, 10.6 / 11.8 / 12.4, 11.6 / 13.1 / 13.9
    /// (without deflation: 15.2 / 21.3 / 27.7).
    double deflation_block_spacings = 4.0;
    /// The MDIC modification under deflation, in place of ic_modification: the deflated smooth
    /// modes need no lumped fill (0, 0.3, 0.5, 0.9, 0.97 at 4 spacings: 10.6-10.7, 10.9, 11.1,
    /// 12.4, 13.9 iterations at 10k, runs of 60-100 steps).
    double deflation_modification = 0.0;
    /// At most this many aggregates (the blocks grow beyond it).
    int deflation_max_aggregates = 4096;
    /// Deflation only for systems of at least this many unknowns: on smaller ones the coarse
    /// level costs more time than the iterations it saves (dam break benchmark, CPU time per
    /// step: +2 to +5 % at 3200 unknowns, -7 % at 7700; instructions +3.8 % at 800, -3.4 %
    /// at 3200, -10.6 % at 7700).
    int deflation_min_rows = 5000;
};

struct ViscosityParams {
    ViscosityMode mode = ViscosityMode::Implicit;
    /// The viscous step acts on u + dt (g + a_p), a_p = -grad P / rho of the last correction,
    /// and a_p dt is taken off again after it: the velocity that gravity gives a resting
    /// fluid and the pressure takes away is then not dragged by no-slip walls, so walls do
    /// not carry its weight (an O(nu dt) splitting error of the plain u + g dt predictor).
    /// Off by default: measured in README (MPS section, hydrostatic).
    bool pressure_predictor = false;
    int picard_iterations = 3;       ///< fixed-point passes for shear thinning
    double picard_tolerance = 1e-3;  ///< relative change of velocity that ends them
    double cg_tolerance = 1e-8;
    int cg_max_iterations = 2000;
};

/// A thermal contact conductance between particles of two fluid materials (heat.hpp): the
/// interface between them carries q = h_c (T_a - T_b) in series with each side's conduction.
struct MaterialContact {
    std::uint16_t material_a = 0;
    std::uint16_t material_b = 0;
    double conductance_w_m2_k = 0.0;  ///< h_c > 0
};

struct HeatParams {
    bool enabled = false;
    /// Interfaces with a contact conductance; material pairs not listed are in perfect contact.
    std::vector<MaterialContact> contacts;
    double ambient_temperature_k = 293.15;
    double heat_transfer_coefficient_w_m2_k = 0.0;  ///< loss at free-surface particles
    int newton_iterations = 6;
    double newton_tolerance_k = 1e-4;
    double cg_tolerance = 1e-9;
    int cg_max_iterations = 2000;
};

struct SurfaceTensionParams {
    bool enabled = false;
    double radius_factor = 3.1;  ///< r_e / l0 of the Eq. 19 potential
    /// C scaled so that a relaxed flat film has the input tension (surface_tension.hpp).
    bool relaxed_calibration = true;
    /// Those scales per material, computed beforehand (relaxed_surface_corrections) for runs
    /// that share fluid, kernel and shifting; empty: make_reference computes them.
    std::vector<double> corrections;
};

struct TimeStepParams {
    double courant = 0.2;
    double surface_tension_factor = 0.15;  ///< dt <= f sqrt(rho l0^3 / (2 pi sigma))
    /// c2 of the visco-capillary bound (surface_tension.hpp), used with implicit viscosity
    /// only. Galusinski & Vigneaux (2008) report about 1 for their scheme; here the droplet
    /// validation case (mu = 0.1 Pa s) fails within 60 steps at 0.5, so 0.02 (README, MPS).
    double visco_capillary_factor = 0.02;
    double dt_max_s = 1e-3;
    double dt_min_s = 1e-12;               ///< a smaller step is a numerical failure
};

/// Koshizuka's collision model: approaching particles closer than distance_factor l0 exchange
/// their normal relative velocity (restitution coefficient), which keeps fluid out of walls.
struct CollisionParams {
    bool enabled = true;
    double distance_factor = 0.5;
    double restitution = 0.2;
};

/// Fickian particle shifting after the pressure correction (shifting.hpp; off by default).
struct ShiftingParams {
    bool enabled = false;
    double coefficient = 1.0;        ///< A of D = A l0 |u|_max dt
    double max_shift_factor = 0.1;   ///< cap on one step's shift, in l0
};

struct CheckParams {
    double collapse_factor = 4.0;  ///< n_i > factor n0 means the particles collapsed
};

/// ViscosityMode::Coupled (coupled.hpp).
struct CoupledParams {
    double tau_factor = 0.1;      ///< pressure stabilisation tau = f l0^2 / (mu + rho l0^2 / dt)
    double density_weight = 0.0;  ///< delta_c of the density-error source
    /// Free-surface rows: the normal-stress balance P = 2 mu n . grad u . n (else P = 0).
    bool normal_stress = true;
    /// A particle below the density threshold is on the surface only where its neighbourhood
    /// is lopsided: |sum_j w_ij r_ij| / sum_j w_ij |r_ij| at least this (0: density alone).
    /// On the lattice at r_e = 2.1 l0: 0.44 on a flat surface, 0.17 beside a vacancy, above
    /// 0.1 in the inner corners of a staircase surface. Without it the coupled rows put a
    /// normal-stress condition with an arbitrary normal inside the melt (README, MPS).
    double surface_asymmetry = 0.1;
    /// Largest relative residual |A x - b|_k / sum_j |a_kj x_j| of the direct solve in any row
    /// before the step fails (the scenes' regular but ill-conditioned systems, melt beside
    /// frozen particles at 1e7 Pa s, reach about 1e-6).
    double residual_tolerance = 1e-3;
    /// Walls and frozen fluid beside moving fluid, off the surface, take continuity rows
    /// (their number density pushes the melt back, as the split step's pressure rows do);
    /// else their pressure is the weighted mean of their moving fluid neighbours'. With the
    /// mean alone melt pressed into a wall went on into it (README, MPS).
    bool wall_continuity = true;
};

struct Params {
    KernelParams kernel;
    CoupledParams coupled;
    PressureParams pressure;
    ViscosityParams viscosity;
    HeatParams heat;
    SurfaceTensionParams surface_tension;
    TimeStepParams time_step;
    CollisionParams collision;
    ShiftingParams shifting;
    CheckParams checks;
    Domain domain;
    Vec2 gravity_m_s2{0.0, -9.81};
    bool flow = true;  ///< false: particles stay put, only heat is solved
    std::vector<FluidMaterial> materials{FluidMaterial{}};
    std::vector<WallSurface> walls{WallSurface{}};
};

}  // namespace roadfuse::mps
