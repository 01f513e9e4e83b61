#pragma once
// Verification cases of the MPS solver against analytic solutions and experiments
// (reference data: shared/notes/validation-data.md, Sec. 4). Each case runs the full solver
// and returns its metric, error, tolerance and raw series for independent checking.
#include <cstddef>
#include <string>
#include <vector>

#include "mps/solver.hpp"

namespace roadfuse::mps {

/// ci: seconds per case (coarse, loose tolerances that still catch wrong physics);
/// default: the tolerances of the specification; fine: a finer lattice.
enum class Fidelity { Ci, Default, Fine };

struct CaseOptions {
    Fidelity fidelity = Fidelity::Default;
    double stefan_number = 1.0;
};

/// A raw series written as CSV (columns in SI units, names carry the unit).
struct Series {
    std::string file;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

/// One acceptance criterion of a case (a case passes when all of its criteria do).
struct Criterion {
    std::string name;
    double error = 0.0;
    double tolerance = 0.0;
    bool passed = false;
};

struct CaseResult {
    std::string name;
    std::string metric;
    double error = 0.0;
    double tolerance = 0.0;
    bool passed = false;
    std::size_t particles = 0;
    long steps = 0;
    double wall_s = 0.0;
    std::string detail;  ///< the measured and expected values in words
    std::vector<Criterion> criteria;  ///< when a case has more than one
    Series series;
};

/// The case names in their order: hydrostatic poiseuille poiseuille-carreau dambreak droplet
/// stefan conduction.
std::vector<std::string> case_names();

/// Runs one case; throws InputError for an unknown name and NumericalError when the solver
/// fails.
CaseResult run_case(const std::string& name, const CaseOptions& options);

/// The series as CSV text (header row, then full-precision numbers).
std::string series_csv(const Series& s);

/// The hydrostatic scene: a still column 0.1 m high and 20 spacings wide, `rows` particles high,
/// of a Newtonian fluid of 1000 kg/m^3 and `viscosity_pa_s` in a box of no-slip walls, under
/// gravity; fills `p`.
State hydrostatic_scene(int rows, double viscosity_pa_s, Params& p);

/// A square drop `side` wide, `n` particles across, of a Newtonian fluid with surface tension,
/// without gravity (the droplet scene); fills `p`.
State square_drop_scene(double side, int n, const FluidMaterial& fluid, Params& p);

/// A sessile drop: the square drop of square_drop_scene resting on a no-slip floor whose
/// wall surface has `contact_angle_deg` (the Eq. 19 wall coefficient), without gravity, with
/// the symmetric pressure gradient; fills `p` (the caller may change its numerics).
State sessile_drop_scene(double side, int n, const FluidMaterial& fluid,
                         double contact_angle_deg, Params& p);

/// The shape of a drop on the floor y = 0 read as a circular cap: the base half-width b (the
/// bottom row's extent plus l0/2), the height h (the top particle plus l0/2), and the contact
/// angle from h/b = tan(theta/2) and from the cap of the drop's area on base b.
struct CapShape {
    double base_half_width_m = 0.0;
    double height_m = 0.0;
    double angle_from_height_deg = 0.0;
    double angle_from_area_deg = 0.0;
    double peak_speed_m_s = 0.0;
};
CapShape measure_cap(const State& s, const Params& p);

/// Capillary levelling: a film `rows` spacings thick on a no-slip floor, periodic in x over
/// one wavelength of `columns` spacings, its surface at h + 2 l0 cos(k x) (column by column),
/// without gravity; fills `p`.
State levelling_film_scene(double spacing_m, int columns, int rows, const FluidMaterial& fluid,
                           Params& p);

/// The cos(k x) amplitude of the film's surface (the top particle of each lattice column plus
/// l0/2), k = 2 pi / the periodic width.
double film_surface_amplitude(const State& s, const Params& p);

/// The decay rate of a small surface wave of wavenumber k on a Newtonian film of thickness h
/// on a no-slip floor in Stokes flow (linear theory; lubrication limit sigma h^3 k^4 / (3 mu),
/// deep limit sigma k / (2 mu)):
///   (sigma k / (2 mu)) (sinh 2kh - 2kh) / (cosh 2kh + 2 (kh)^2 + 1).
double capillary_levelling_rate(double sigma_n_m, double viscosity_pa_s, double wavenumber_1_m,
                                double thickness_m);

/// The dam-break scene (also the benchmark scene): a water column a wide and 2a high at the
/// left of a tank 5a long, `columns` particles across the column; fills `p`.
State dambreak_scene(int columns, double a, Params& p);

Fidelity parse_fidelity(const std::string& text);
const char* fidelity_name(Fidelity f);

}  // namespace roadfuse::mps
