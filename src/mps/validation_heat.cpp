// Validation: 1D transient conduction into a semi-infinite body and the one-phase Stefan
// problem (enthalpy method, Eq. 1-6 and 17). The body is a strip periodic in x above a wall
// held at T_w; particles do not move.
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "mps/validation_common.hpp"

namespace roadfuse::mps::validation {
namespace {

struct Strip {
    State state;
    Params params;
    int rows;
};

/// A strip `rows` particles deep and 12 wide above a wall at y = 0.
Strip make_strip(int rows, double l0, const FluidMaterial& m, double t_body, double t_wall) {
    Strip s;
    s.rows = rows;
    Params& p = s.params;
    const double width = 12 * l0;
    p.kernel.spacing_m = l0;
    p.flow = false;
    p.heat.enabled = true;
    p.materials = {m};
    p.domain = {{0.0, -6 * l0}, {width, (rows + 6) * l0}, width};
    ParticleInit wall;
    wall.kind = Kind::Wall;
    wall.temperature_k = t_wall;
    BoxWalls sides;
    sides.left = sides.right = false;
    add_box_walls(s.state.particles, {0, 0}, {width, rows * l0}, l0, sides, wall);
    ParticleInit body;
    body.temperature_k = t_body;
    add_rectangle(s.state.particles, {0, 0}, {width, rows * l0}, l0, body);
    initialise(s.state, p);
    return s;
}

/// Root of lambda e^(lambda^2) erf(lambda) = St / sqrt(pi).
double stefan_lambda(double st) {
    double lo = 1e-9, hi = 5.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (mid * std::exp(mid * mid) * std::erf(mid) < st / std::sqrt(M_PI) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Height where the row-averaged liquid fraction first reaches 1/2.
double front_position(const State& s, const Params& p, int rows) {
    RowAverage avg(0.0, p.kernel.spacing_m, rows);
    const auto& q = s.particles;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] == Kind::Fluid)
            avg.add(q.position[i].y, materials::matrix_liquid_fraction(
                                         p.materials[q.material[i]].enthalpy, q.enthalpy[i]));
    if (avg.mean(0) >= 0.5) return 0.0;
    for (std::size_t k = 1; k < avg.sum.size(); ++k) {
        if (avg.mean(k) >= 0.5) {
            const double f = (0.5 - avg.mean(k - 1)) / (avg.mean(k) - avg.mean(k - 1));
            return avg.centre(k - 1) + f * p.kernel.spacing_m;
        }
    }
    return rows * p.kernel.spacing_m;
}

}  // namespace

CaseResult conduction(const CaseOptions& o) {
    const Stopwatch clock;
    const double l0 = 1e-4;
    const int depth = by_fidelity(o.fidelity, 8, 16, 24);  // 2 sqrt(alpha t) in l0
    const int rows = 4 * depth;
    FluidMaterial m;  // no phase change in range: melting far below
    m.enthalpy = {100.0, 100.0, 2e6, 2e6, 0.0, 1.0};
    m.solid_conductivity_w_m_k = m.liquid_conductivity_w_m_k = 0.4;
    const double alpha = 0.4 / 2e6;
    const double t0 = 473.15, tw = 353.15;
    Strip strip = make_strip(rows, l0, m, t0, tw);
    const double diffusion = depth * l0;
    const double t_end = diffusion * diffusion / (4.0 * alpha);
    strip.params.time_step.dt_max_s = t_end / by_fidelity(o.fidelity, 60, 200, 400);
    Workspace w = make_workspace(strip.params);
    const long steps = run_until(strip.state, strip.params, w, t_end, [](const State&, const Workspace&) {});
    RowAverage avg(0.0, l0, rows);
    const auto& q = strip.state.particles;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] == Kind::Fluid) avg.add(q.position[i].y, q.temperature[i]);
    CaseResult r;
    r.name = "conduction";
    r.metric = "temperature profile, max error / (T0 - Tw)";
    r.series = {"conduction.csv", {"x_m", "T_c", "T_exact_c"}, {}};
    const double t_c = strip.state.time_s;
    double worst = 0.0;
    for (std::size_t k = 0; k < avg.sum.size(); ++k) {
        const double x = avg.centre(k);
        const double exact = tw + (t0 - tw) * std::erf(x / (2.0 * std::sqrt(alpha * t_c)));
        r.series.rows.push_back({x, avg.mean(k) - materials::kCelsiusToKelvin,
                                 exact - materials::kCelsiusToKelvin});
        worst = std::max(worst, std::abs(avg.mean(k) - exact) / (t0 - tw));
    }
    r.error = worst;
    r.tolerance = by_fidelity(o.fidelity, 0.04, 0.02, 0.02);
    std::ostringstream d;
    d << "t = " << t_c << " s, 2 sqrt(alpha t) = " << 2.0 * std::sqrt(alpha * t_c) << " m";
    r.detail = d.str();
    finish(r, strip.state, steps, clock);
    return r;
}

CaseResult stefan(const CaseOptions& o) {
    const Stopwatch clock;
    const double st = o.stefan_number;
    if (!(st > 0.0 && st <= 10.0))
        throw InputError(SourceLocation{"", std::nullopt, "--stefan-number"},
                         "--stefan-number " + std::to_string(st) + ": allowed (0, 10]");
    const double l0 = 1e-4;
    const int front_rows = by_fidelity(o.fidelity, 10, 20, 30);
    const double cap = 2e6, k = 0.4, alpha = k / cap;
    const double tm = 473.15, tw = 453.15;
    const double latent = cap * (tm - tw) / st;  // St = c_s (T_m - T_w) / L
    FluidMaterial m;
    m.enthalpy = {tm - 0.5, tm + 0.5, cap, cap, latent, 1.0};
    m.solid_conductivity_w_m_k = m.liquid_conductivity_w_m_k = k;
    const double lambda = stefan_lambda(st);
    const double s_end = front_rows * l0;
    const double t_end = std::pow(s_end / (2.0 * lambda), 2) / alpha;
    const int rows = 3 * front_rows;
    Strip strip = make_strip(rows, l0, m, tm + 0.5, tw);
    strip.params.time_step.dt_max_s = t_end / by_fidelity(o.fidelity, 100, 300, 600);
    Workspace w = make_workspace(strip.params);
    CaseResult r;
    r.series = {"stefan_front.csv", {"t_s", "front_m", "front_exact_m"}, {}};
    const long steps = run_until(strip.state, strip.params, w, t_end, [&](const State& s, const Workspace&) {
        r.series.rows.push_back({s.time_s, front_position(s, strip.params, rows),
                                 2.0 * lambda * std::sqrt(alpha * s.time_s)});
    });
    r.name = "stefan";
    r.metric = "front position at the end, relative error";
    const auto& last = r.series.rows.back();
    r.error = std::abs(last[1] - last[2]) / last[2];
    r.tolerance = by_fidelity(o.fidelity, 0.06, 0.03, 0.03);
    std::ostringstream d;
    d << "St = " << st << ", lambda = " << lambda << ", front " << last[1] << " m vs " << last[2]
      << " m";
    r.detail = d.str();
    finish(r, strip.state, steps, clock);
    return r;
}

}  // namespace roadfuse::mps::validation
