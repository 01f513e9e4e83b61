// Wetting study: a square drop (1 mm, 20 particles across, sigma 0.07 N/m, 1000 kg/m^3, no
// gravity) relaxing on a no-slip floor of a given contact angle, read as a circular cap after
// 15 relaxation times (max of sqrt(rho R^3 / sigma) and mu R / sigma, R = 0.5 mm). Rows vary
// the pressure-gradient form, the viscosity, the viscous scheme and the step bound, to show
// where the wall coefficient of Eq. 19 controls the angle and where the fractional step's
// splitting (explicit surface tension, then implicit viscosity, then the projection) does.
//   ./tests/bench/run.sh wetting [--json] [--particles N] [--only ROW]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "mps/solver.hpp"
#include "mps/validation.hpp"

namespace {

using namespace roadfuse::mps;

struct Variant {
    std::string name;
    PressureGradient gradient = PressureGradient::Symmetric;
    ViscosityMode viscosity = ViscosityMode::Implicit;
    double mu_pa_s = 0.1;
    double dt_max_s = 0.0;  ///< 0: the solver's default
    std::vector<double> angles_deg;
};

struct Row {
    Variant v;
    double angle_deg = 0.0;
    CapShape cap;
    double ohnesorge = 0.0;        ///< mu / sqrt(rho sigma l0)
    double viscous_number = 0.0;   ///< mu dt / (rho l0^2) at the median step
    long steps = 0;
    double wall_s = 0.0;
    std::string failure;
};

constexpr double kSide = 1e-3, kSigma = 0.07, kRho = 1000.0;

Row run(const Variant& v, double angle, int n) {
    Row r;
    r.v = v;
    r.angle_deg = angle;
    Params p;
    State s = sessile_drop_scene(kSide, n, newtonian_fluid(kRho, v.mu_pa_s, kSigma), angle, p);
    p.pressure.gradient = v.gradient;
    p.viscosity.mode = v.viscosity;
    if (v.dt_max_s > 0.0) p.time_step.dt_max_s = v.dt_max_s;
    const double l0 = p.kernel.spacing_m, radius = 0.5 * kSide;
    r.ohnesorge = v.mu_pa_s / std::sqrt(kRho * kSigma * l0);
    const double t_relax = std::max(std::sqrt(kRho * radius * radius * radius / kSigma),
                                    v.mu_pa_s * radius / kSigma);
    const double t_end = 15.0 * t_relax;
    std::vector<double> dts;
    const auto start = std::chrono::steady_clock::now();
    try {
        Workspace w = make_workspace(p);
        while (s.time_s < t_end) {
            dts.push_back(step(s, p, w).dt_s);
            ++r.steps;
        }
        r.cap = measure_cap(s, p);
    } catch (const roadfuse::NumericalError& e) {
        r.failure = e.what();
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!dts.empty()) {
        std::nth_element(dts.begin(), dts.begin() + static_cast<long>(dts.size() / 2), dts.end());
        r.viscous_number = v.mu_pa_s * dts[dts.size() / 2] / (kRho * l0 * l0);
    }
    return r;
}

std::vector<Variant> variants() {
    const auto minimum = PressureGradient::MinimumShift;
    const auto sym = PressureGradient::Symmetric;
    return {
        {"symmetric", sym, ViscosityMode::Implicit, 0.1, 0.0, {30, 60, 90, 120, 150}},
        {"symmetric", sym, ViscosityMode::Implicit, 0.3, 0.0, {60, 90, 150}},
        {"symmetric, explicit viscosity", sym, ViscosityMode::Explicit, 0.3, 0.0, {60, 90, 150}},
        {"symmetric, dt <= 2.5e-6 s", sym, ViscosityMode::Implicit, 0.3, 2.5e-6, {90}},
        {"symmetric, dt <= 1e-5 s", sym, ViscosityMode::Implicit, 3.0, 1e-5, {90, 150}},
        {"minimum shift", minimum, ViscosityMode::Implicit, 0.1, 0.0, {60, 150}},
        {"minimum shift", minimum, ViscosityMode::Implicit, 3.0, 0.0, {90}},
    };
}

const char* viscosity_name(ViscosityMode m) {
    return m == ViscosityMode::Implicit ? "implicit" : (m == ViscosityMode::Explicit ? "explicit" : "off");
}

}  // namespace

int main(int argc, char** argv) {
    bool json = false;
    int n = 20;
    int only = -1;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0) json = true;
        else if (std::strcmp(argv[i], "--particles") == 0 && i + 1 < argc) n = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) only = std::atoi(argv[++i]);
        else {
            std::cerr << "bench_wetting: unknown argument '" << argv[i] << "'\n";
            return 2;
        }
    }
    std::vector<Row> rows;
    const std::vector<Variant> vs = variants();
    for (std::size_t k = 0; k < vs.size(); ++k) {
        if (only >= 0 && static_cast<int>(k) != only) continue;
        for (const double a : vs[k].angles_deg) rows.push_back(run(vs[k], a, n));
    }
    if (json) {
        nlohmann::json out = nlohmann::json::array();
        for (const Row& r : rows)
            out.push_back({{"variant", r.v.name},
                           {"gradient", r.v.gradient == PressureGradient::Symmetric ? "symmetric" : "minimum_shift"},
                           {"viscosity", viscosity_name(r.v.viscosity)},
                           {"mu_pa_s", r.v.mu_pa_s},
                           {"ohnesorge", r.ohnesorge},
                           {"viscous_number", r.viscous_number},
                           {"contact_angle_deg", r.angle_deg},
                           {"measured_angle_deg", r.failure.empty() ? nlohmann::json(r.cap.angle_from_area_deg) : nlohmann::json()},
                           {"angle_from_height_deg", r.failure.empty() ? nlohmann::json(r.cap.angle_from_height_deg) : nlohmann::json()},
                           {"base_half_width_mm", r.cap.base_half_width_m * 1e3},
                           {"steps", r.steps},
                           {"wall_s", r.wall_s},
                           {"failure", r.failure}});
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    std::cout << "| variant | viscosity | mu (Pa s) | Oh (l0) | mu dt / (rho l0^2) | input angle | measured (area) | from height | base half-width (mm) | steps | wall s |\n"
              << "|---|---|---|---|---|---|---|---|---|---|---|\n"
              << std::fixed;
    for (const Row& r : rows) {
        std::cout << "| " << r.v.name << " | " << viscosity_name(r.v.viscosity) << " | "
                  << std::setprecision(1) << r.v.mu_pa_s << " | " << std::setprecision(2)
                  << r.ohnesorge << " | " << std::setprecision(2) << r.viscous_number << " | "
                  << std::setprecision(0) << r.angle_deg << " | ";
        if (r.failure.empty())
            std::cout << std::setprecision(1) << r.cap.angle_from_area_deg << " | "
                      << r.cap.angle_from_height_deg << " | " << std::setprecision(3)
                      << r.cap.base_half_width_m * 1e3;
        else
            std::cout << "failed | - | -";
        std::cout << " | " << r.steps << " | " << std::setprecision(1) << r.wall_s << " |\n";
        if (!r.failure.empty()) std::cout << "  (" << r.failure.substr(0, 160) << ")\n";
    }
    return 0;
}
