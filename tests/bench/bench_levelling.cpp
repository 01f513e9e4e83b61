// Capillary levelling against linear Stokes theory: a melt film (1200 kg/m^3, 1000 Pa s,
// 0.03 N/m, no gravity) 0.15 mm thick on a no-slip floor, periodic over a 0.6 mm wavelength,
// with a surface wave of 2 l0; the measured decay rate ln(a0 / a) / t after `--time` s
// (default 0.4 s, about a road's molten time on the bed) against the exact rate
// (mps::capillary_levelling_rate: 0.0754 1/s here). This is the surface-tension-driven creep
// that rounds a road and grows the neck between two roads; the rows vary the spacing and the
// pressure-gradient form (minimum shift is the deposition scenes'), and the last ones solve
// velocity and pressure together (ViscosityMode::Coupled, mps/coupled.hpp).
//   ./tests/bench/run.sh levelling [--json] [--time S]
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mps/solver.hpp"
#include "mps/validation.hpp"

namespace {

using namespace roadfuse::mps;

constexpr double kWavelength = 6e-4, kThickness = 1.5e-4;
constexpr double kRho = 1200.0, kMu = 1000.0, kSigma = 0.03;

struct Row {
    std::string gradient;
    bool surface_tension = true;
    double spacing_um = 0.0;
    double thickness_mm = 0.0;
    std::size_t particles = 0;
    long steps = 0;
    double rate = 0.0;
    double exact = 0.0;
    double wall_s = 0.0;
};

Row run(double spacing_m, PressureGradient gradient, bool surface_tension, double t_end,
        double thickness_m = kThickness, bool coupled = false) {
    Row r;
    r.thickness_mm = thickness_m * 1e3;
    r.gradient = coupled ? "coupled Stokes step"
                         : (gradient == PressureGradient::Symmetric ? "symmetric" : "minimum shift");
    r.surface_tension = surface_tension;
    r.spacing_um = spacing_m * 1e6;
    Params p;
    const int columns = static_cast<int>(std::lround(kWavelength / spacing_m));
    const int rows = static_cast<int>(std::lround(thickness_m / spacing_m));
    State s = levelling_film_scene(spacing_m, columns, rows, newtonian_fluid(kRho, kMu, kSigma), p);
    p.pressure.gradient = gradient;
    if (gradient == PressureGradient::Symmetric) {
        p.pressure.surface_ghosts = true;
        p.pressure.clamp_negative = false;
    }
    p.surface_tension.enabled = surface_tension;
    if (coupled) p.viscosity.mode = ViscosityMode::Coupled;
    r.particles = s.particles.size();
    const auto start = std::chrono::steady_clock::now();
    Workspace w = make_workspace(p);
    const double a0 = film_surface_amplitude(s, p);
    while (s.time_s < t_end) {
        step(s, p, w);
        ++r.steps;
    }
    r.rate = std::log(a0 / film_surface_amplitude(s, p)) / s.time_s;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.exact = surface_tension
                  ? capillary_levelling_rate(kSigma, kMu, 2.0 * M_PI / kWavelength, thickness_m)
                  : 0.0;
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    bool json = false;
    double t_end = 0.4;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0) json = true;
        else if (std::strcmp(argv[i], "--time") == 0 && i + 1 < argc) t_end = std::atof(argv[++i]);
        else {
            std::cerr << "bench_levelling: unknown argument '" << argv[i] << "'\n";
            return 2;
        }
    }
    const auto minimum = PressureGradient::MinimumShift;
    std::vector<Row> rows;
    for (const double l0 : {30e-6, 15e-6, 10e-6, 7.5e-6}) rows.push_back(run(l0, minimum, true, t_end));
    rows.push_back(run(15e-6, PressureGradient::Symmetric, true, t_end));
    rows.push_back(run(15e-6, minimum, false, t_end));
    // A layer one wavelength deep (k h = 2 pi): the floor no longer matters (exact sigma k / 2 mu).
    for (const double l0 : {30e-6, 15e-6}) rows.push_back(run(l0, minimum, true, t_end, kWavelength));
    // Velocity and pressure solved together, with the free surface's normal stress (coupled.hpp).
    for (const double l0 : {30e-6, 15e-6}) rows.push_back(run(l0, minimum, true, t_end, kThickness, true));
    rows.push_back(run(30e-6, minimum, true, t_end, kWavelength, true));
    if (json) {
        nlohmann::json out = nlohmann::json::array();
        for (const Row& r : rows)
            out.push_back({{"gradient", r.gradient}, {"surface_tension", r.surface_tension},
                           {"spacing_um", r.spacing_um}, {"thickness_mm", r.thickness_mm},
                           {"particles", r.particles},
                           {"steps", r.steps}, {"rate_1_s", r.rate}, {"exact_1_s", r.exact},
                           {"wall_s", r.wall_s}});
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    std::cout << "| gradient | surface tension | film (mm) | l0 (um) | particles | steps | decay rate (1/s) | exact (1/s) | ratio | wall s |\n"
              << "|---|---|---|---|---|---|---|---|---|---|\n"
              << std::fixed;
    for (const Row& r : rows) {
        std::cout << "| " << r.gradient << " | " << (r.surface_tension ? "on" : "off") << " | "
                  << std::setprecision(2) << r.thickness_mm << " | "
                  << std::setprecision(1) << r.spacing_um << " | " << r.particles << " | "
                  << r.steps << " | " << std::setprecision(3) << r.rate << " | " << r.exact
                  << " | ";
        if (r.exact > 0.0) std::cout << std::setprecision(1) << r.rate / r.exact;
        else std::cout << "-";
        std::cout << " | " << std::setprecision(1) << r.wall_s << " |\n";
    }
    return 0;
}
