// Validation: dam break against Martin & Moyce (1952) and a square droplet relaxing to a
// circle under surface tension (Eq. 19).
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "mps/phases.hpp"
#include "mps/surface_tension.hpp"
#include "mps/validation_common.hpp"

namespace roadfuse::mps::validation {
namespace {

// Martin & Moyce (1952), column 2a high, a wide: Z = z/a against T = t sqrt(2 g / a).
constexpr std::array<double, 15> kMartinMoyceT{0.41, 0.84, 1.19, 1.43, 1.63, 1.83, 1.98, 2.20,
                                               2.32, 2.51, 2.65, 2.83, 2.98, 3.11, 3.33};
constexpr std::array<double, 15> kMartinMoyceZ{1.11, 1.22, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56,
                                               2.78, 3.00, 3.22, 3.44, 3.67, 3.89, 4.11};

// Martin & Moyce (1952) Table 6, as transcribed in the Ocellaris project's dam-break script:
// the residual column height at the back wall H = h / (2a) against t sqrt(g / a) = T / sqrt 2
// (the points before the run's end at T = 3.05).
constexpr std::array<double, 9> kMartinMoyceY{0.56, 0.77, 0.93, 1.08, 1.28,
                                              1.46, 1.66, 1.84, 2.00};
constexpr std::array<double, 9> kMartinMoyceH{0.94, 0.89, 0.83, 0.78, 0.72,
                                              0.67, 0.61, 0.56, 0.50};

/// Column `c` of the series rows (T first) linearly interpolated at T = t.
double interpolate(const std::vector<std::vector<double>>& rows, double t, std::size_t c = 1) {
    for (std::size_t k = 1; k < rows.size(); ++k) {
        if (rows[k][0] >= t) {
            const double f = (t - rows[k - 1][0]) / (rows[k][0] - rows[k - 1][0]);
            return rows[k - 1][c] + f * (rows[k][c] - rows[k - 1][c]);
        }
    }
    return rows.empty() ? 0.0 : rows.back()[c];
}

/// What the dam-break case reports besides its error (all in Martin & Moyce's Z and T).
struct SurgeFrontSummary {
    double worst = 0.0;    ///< largest |Z - Z_MM| / Z_MM for T <= 3
    double worst_t = 0.0;  ///< where it is
    double speed = 0.0;    ///< simulated dZ/dT from T = 1.63 to 2.98 (no time origin in it)
    double ritter = 0.0;   ///< largest (Z - 1) / (2 T): the fraction of the shallow-water
                           ///< front 1 + 2 T (Ritter, instantaneous release) reached
};

constexpr std::size_t kSpeedFrom = 4, kSpeedTo = 12;  // T = 1.63 and 2.98 in the table

SurgeFrontSummary summarise_surge_front(const std::vector<std::vector<double>>& rows) {
    SurgeFrontSummary m;
    for (std::size_t k = 0; k < kMartinMoyceT.size() && kMartinMoyceT[k] <= 3.0; ++k) {
        const double e = std::abs(interpolate(rows, kMartinMoyceT[k]) - kMartinMoyceZ[k]) /
                         kMartinMoyceZ[k];
        if (e > m.worst) {
            m.worst = e;
            m.worst_t = kMartinMoyceT[k];
        }
    }
    const double t0 = kMartinMoyceT[kSpeedFrom], t1 = kMartinMoyceT[kSpeedTo];
    m.speed = (interpolate(rows, t1) - interpolate(rows, t0)) / (t1 - t0);
    for (const auto& row : rows)
        if (row[0] > 0.0) m.ritter = std::max(m.ritter, (row[1] - 1.0) / (2.0 * row[0]));
    return m;
}

std::string surge_front_detail(const std::vector<std::vector<double>>& rows,
                               const SurgeFrontSummary& m) {
    std::ostringstream d;
    d << std::fixed << std::setprecision(2) << "largest deviation at T = " << m.worst_t
      << ": Z = " << interpolate(rows, m.worst_t) << "; per point (T: Z, error):";
    for (std::size_t k = 0; k < kMartinMoyceT.size() && kMartinMoyceT[k] <= 3.0; ++k) {
        const double z = interpolate(rows, kMartinMoyceT[k]);
        d << (k ? "," : "") << " " << kMartinMoyceT[k] << ": " << z << " vs "
          << kMartinMoyceZ[k] << " (" << std::showpos
          << std::setprecision(1) << 100.0 * (z - kMartinMoyceZ[k]) / kMartinMoyceZ[k]
          << std::noshowpos << std::setprecision(2) << " %)";
    }
    const double measured = (kMartinMoyceZ[kSpeedTo] - kMartinMoyceZ[kSpeedFrom]) /
                            (kMartinMoyceT[kSpeedTo] - kMartinMoyceT[kSpeedFrom]);
    d << "; front speed dZ/dT over T " << kMartinMoyceT[kSpeedFrom] << "-"
      << kMartinMoyceT[kSpeedTo] << " (independent of the time origin) " << m.speed
      << " vs " << measured << "; the front reaches at most " << m.ritter
      << " of the shallow-water (Ritter) advance 2 T of an instantaneous release"
      << "; column height H at the back wall against t sqrt(g/a) (Martin & Moyce Table 6):";
    for (std::size_t k = 0; k < kMartinMoyceY.size(); ++k) {
        const double h = interpolate(rows, std::sqrt(2.0) * kMartinMoyceY[k], 2);
        d << (k ? "," : "") << " " << kMartinMoyceY[k] << ": " << h << " vs " << kMartinMoyceH[k]
          << " (" << std::showpos << std::setprecision(1)
          << 100.0 * (h - kMartinMoyceH[k]) / kMartinMoyceH[k] << std::noshowpos
          << std::setprecision(2) << " %)";
    }
    d << "; the column is released instantaneously (no release model: Martin & Moyce's "
      << "release timing is not documented in the sources consulted, see the README)";
    return d.str();
}

}  // namespace

}  // namespace roadfuse::mps::validation

namespace roadfuse::mps {

State square_drop_scene(double side, int n, const FluidMaterial& fluid, Params& p) {
    const double l0 = side / n;
    p.kernel.spacing_m = l0;
    p.gravity_m_s2 = {0.0, 0.0};
    p.materials = {fluid};
    p.surface_tension.enabled = true;
    p.pressure.clamp_negative = false;
    // A free body: the pressure must not push it as a whole (PressureGradient), and the
    // potential's cohesion compresses the outer layer above the surface threshold, where the
    // P = 0 ghosts let the pressure fall to zero without a jump when its flag changes.
    p.pressure.gradient = PressureGradient::Symmetric;
    p.pressure.surface_ghosts = true;
    p.domain = {{-side, -side}, {2.0 * side, 2.0 * side}, 0.0};
    State s;
    add_rectangle(s.particles, {0, 0}, {side, side}, l0, ParticleInit{});
    initialise(s, p);
    return s;
}

State sessile_drop_scene(double side, int n, const FluidMaterial& fluid,
                         double contact_angle_deg, Params& p) {
    const double l0 = side / n;
    p.kernel.spacing_m = l0;
    p.gravity_m_s2 = {0.0, 0.0};
    p.materials = {fluid};
    p.walls = {WallSurface{"floor", contact_angle_deg}};
    p.surface_tension.enabled = true;
    p.pressure.clamp_negative = false;
    p.pressure.gradient = PressureGradient::Symmetric;  // a free body, as the droplet
    p.pressure.surface_ghosts = true;
    const double floor_half_width = 3.0 * side;
    p.domain = {{-2.0 * floor_half_width, -side}, {4.0 * floor_half_width, 4.0 * side}, 0.0};
    State s;
    ParticleInit wall;
    wall.kind = Kind::Wall;
    BoxWalls sides;
    sides.left = sides.right = false;
    add_box_walls(s.particles, {-floor_half_width, 0.0}, {floor_half_width, 3.0 * side}, l0,
                  sides, wall);
    add_rectangle(s.particles, {-0.5 * side, 0.0}, {0.5 * side, side}, l0, ParticleInit{});
    initialise(s, p);
    return s;
}

CapShape measure_cap(const State& s, const Params& p) {
    const auto& q = s.particles;
    const double l0 = p.kernel.spacing_m;
    double left = 0.0, right = 0.0, top = 0.0, area = 0.0;
    bool base = false;
    CapShape c;
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.kind[i] != Kind::Fluid) continue;
        const Vec2 x = q.position[i];
        area += l0 * l0;
        top = std::max(top, x.y);
        c.peak_speed_m_s = std::max(c.peak_speed_m_s, norm(q.velocity[i]));
        if (x.y >= l0) continue;
        left = base ? std::min(left, x.x) : x.x;
        right = base ? std::max(right, x.x) : x.x;
        base = true;
    }
    c.base_half_width_m = 0.5 * (right - left + l0);
    c.height_m = top + 0.5 * l0;
    const double b = c.base_half_width_m;
    c.angle_from_height_deg = 2.0 * std::atan(c.height_m / b) * 180.0 / M_PI;
    // A cap of contact angle t on base 2b has area b^2 (t - sin t cos t) / sin^2 t, which
    // grows with t from 0 to infinity on (0, pi).
    double lo = 1e-6, hi = M_PI - 1e-6;
    for (int k = 0; k < 80; ++k) {
        const double t = 0.5 * (lo + hi);
        const double a = b * b * (t - std::sin(t) * std::cos(t)) / (std::sin(t) * std::sin(t));
        (a < area ? lo : hi) = t;
    }
    c.angle_from_area_deg = 0.5 * (lo + hi) * 180.0 / M_PI;
    return c;
}

State levelling_film_scene(double spacing_m, int columns, int rows, const FluidMaterial& fluid,
                           Params& p) {
    const double l0 = spacing_m, width = columns * l0, h = rows * l0;
    p.kernel.spacing_m = l0;
    p.gravity_m_s2 = {0.0, 0.0};
    p.materials = {fluid};
    p.walls = {WallSurface{"floor", 90.0}};
    p.surface_tension.enabled = true;
    p.domain = {{0.0, -6.0 * l0}, {width, 4.0 * h}, width};
    State s;
    ParticleInit wall;
    wall.kind = Kind::Wall;
    BoxWalls sides;
    sides.left = sides.right = false;
    add_box_walls(s.particles, {0.0, 0.0}, {width, 3.0 * h}, l0, sides, wall);
    const double k = 2.0 * M_PI / width;
    ParticleInit f;
    for (int c = 0; c < columns; ++c) {
        const double x = (c + 0.5) * l0, top = h + 2.0 * l0 * std::cos(k * x);
        for (int r = 0; (r + 0.5) * l0 < top; ++r) {
            f.position = {x, (r + 0.5) * l0};
            s.particles.add(f);
        }
    }
    initialise(s, p);
    return s;
}

double film_surface_amplitude(const State& s, const Params& p) {
    const double l0 = p.kernel.spacing_m, width = p.domain.periodic_x_m;
    const auto columns = static_cast<std::size_t>(std::lround(width / l0));
    std::vector<double> top(columns, 0.0);
    const auto& q = s.particles;
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.kind[i] != Kind::Fluid) continue;
        const double x = std::fmod(std::fmod(q.position[i].x, width) + width, width);
        const auto c = std::min(static_cast<std::size_t>(x / l0), columns - 1);
        top[c] = std::max(top[c], q.position[i].y + 0.5 * l0);
    }
    const double k = 2.0 * M_PI / width;
    double a = 0.0;
    for (std::size_t c = 0; c < columns; ++c)
        a += top[c] * std::cos(k * (static_cast<double>(c) + 0.5) * l0);
    return 2.0 * a / static_cast<double>(columns);
}

double capillary_levelling_rate(double sigma_n_m, double viscosity_pa_s, double wavenumber_1_m,
                                double thickness_m) {
    const double kh = wavenumber_1_m * thickness_m;
    return sigma_n_m * wavenumber_1_m / (2.0 * viscosity_pa_s) *
           (std::sinh(2.0 * kh) - 2.0 * kh) / (std::cosh(2.0 * kh) + 2.0 * kh * kh + 1.0);
}

State dambreak_scene(int columns, double a, Params& p) {
    const double l0 = a / columns;
    p.kernel.spacing_m = l0;
    p.gravity_m_s2 = {0.0, -9.81};
    p.materials = {newtonian_fluid(1000.0, 1e-3)};
    p.domain = {{-6 * l0, -6 * l0}, {5.0 * a + 6 * l0, 4.0 * a}, 0.0};
    p.time_step.dt_max_s = 1e-3;
    State s;
    ParticleInit wall;
    wall.kind = Kind::Wall;
    add_box_walls(s.particles, {0, 0}, {5.0 * a, 2.5 * a}, l0, BoxWalls{}, wall);
    add_rectangle(s.particles, {0, 0}, {a, 2.0 * a}, l0, ParticleInit{});
    initialise(s, p);
    return s;
}

}  // namespace roadfuse::mps

namespace roadfuse::mps::validation {

CaseResult dambreak(const CaseOptions& o) {
    const Stopwatch clock;
    const double a = 0.05;
    const double g = 9.81;
    Params p;
    State s = dambreak_scene(by_fidelity(o.fidelity, 10, 20, 30), a, p);
    Workspace w = make_workspace(p);
    const double l0 = p.kernel.spacing_m;
    const double t_scale = std::sqrt(2.0 * g / a);
    const double t_end = 3.05 / t_scale;
    CaseResult r;
    r.series = {"dambreak_front.csv", {"T", "Z", "H"}, {{0.0, 1.0, 1.0}}};
    const long steps = run_until(s, p, w, t_end, [&](const State& st, const Workspace& ws) {
        const auto& q = st.particles;
        double front = 0.0, top = 0.0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            if (q.kind[i] != Kind::Fluid) continue;
            if (q.number_density[i] > 0.5 * ws.reference.density.n0)  // no isolated splashes
                front = std::max(front, q.position[i].x);
            if (q.position[i].x < l0) top = std::max(top, q.position[i].y);  // at the back wall
        }
        r.series.rows.push_back(
            {st.time_s * t_scale, (front + 0.5 * l0) / a, (top + 0.5 * l0) / (2.0 * a)});
    });
    r.name = "dambreak";
    r.metric = "surge front Z(T), max relative error for T <= 3";
    const SurgeFrontSummary m = summarise_surge_front(r.series.rows);
    r.error = m.worst;
    r.tolerance = by_fidelity(o.fidelity, 0.25, 0.08, 0.08);
    r.detail = surge_front_detail(r.series.rows, m);
    finish(r, s, steps, clock);
    return r;
}

namespace {

struct DropletMeasure {
    double radius = 0.0;    ///< mean outline distance from the centroid + l0/2
    double rms = 0.0;       ///< rms deviation of that distance from R = L / sqrt(pi)
    double pressure = 0.0;  ///< mean Irving-Kirkwood pressure within R/2 of the centroid
    double solved = 0.0;    ///< its solved-pressure part
    double speed = 0.0;     ///< largest particle speed
};

/// The pressure force's share of the Irving-Kirkwood pressure at particle i,
/// (1 / (2 d A)) sum_j (r_i - r_j) . F_ij with the symmetric pair force
/// F_ij = -(2 A / n0) (P_i + P_j - 2 P_b) w_ij r_ij / r_ij^2 (A = l0^2): on a uniform lattice
/// it is P. Only the symmetric gradient is a pair force, so only then is it exact.
double pressure_virial(const State& s, const Params& p, const Workspace& w, std::size_t i,
                       double pb) {
    const auto& q = s.particles;
    double sum = 0.0;
    detail::for_neighbours(s, p, w, i, detail::density_radius(p),
                           [&](std::size_t j, Vec2, double, double wij) {
                               if (q.kind[j] != Kind::Dummy)
                                   sum += (q.pressure[i] + q.pressure[j] - 2.0 * pb) * wij;
                           });
    return sum / (2.0 * w.reference.density.n0);
}

DropletMeasure measure_droplet(const State& s, const Params& p, const Workspace& w, double r_exact) {
    const auto& q = s.particles;
    const double l0 = p.kernel.spacing_m;
    Vec2 c;
    for (const Vec2 x : q.position) c += x;
    c *= 1.0 / static_cast<double>(q.size());
    const std::vector<double> virial = surface_tension_virial_pressure(s, p, w);
    double pb = 0.0;
    for (const double v : q.pressure) pb = std::min(pb, v);
    DropletMeasure m;
    // The outline: the outermost particle in each of about 2 pi R / l0 sectors (the surface
    // flags mark only part of the compressed outer layer, and some interior particles).
    const auto sectors = static_cast<std::size_t>(std::max(8.0, std::floor(2.0 * M_PI * r_exact / l0)));
    std::vector<double> outer(sectors, -1.0);
    double n_s = 0, n_in = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Vec2 x = q.position[i] - c;
        const double d = norm(x);
        const double turn = (std::atan2(x.y, x.x) + M_PI) / (2.0 * M_PI);
        const auto k = std::min(static_cast<std::size_t>(turn * static_cast<double>(sectors)), sectors - 1);
        outer[k] = std::max(outer[k], d);
        if (!q.surface[i] && d < 0.5 * r_exact) {
            m.pressure += pressure_virial(s, p, w, i, pb) + virial[i];
            m.solved += q.pressure[i];
            n_in += 1;
        }
        m.speed = std::max(m.speed, norm(q.velocity[i]));
    }
    for (const double d : outer) {
        if (d < 0.0) continue;
        m.radius += d + 0.5 * l0;
        m.rms += (d + 0.5 * l0 - r_exact) * (d + 0.5 * l0 - r_exact);
        n_s += 1;
    }
    m.solved /= std::max(n_in, 1.0);
    m.radius /= std::max(n_s, 1.0);
    m.rms = std::sqrt(m.rms / std::max(n_s, 1.0)) / r_exact;
    m.pressure /= std::max(n_in, 1.0);
    return m;
}

struct FilmMeasure {
    double solved = 0.0;           ///< solved pressure in the middle, Pa
    double surface_tension = 0.0;  ///< Kirkwood-Buff surface tension of one face, N/m
    double mechanical = 0.0;       ///< Irving-Kirkwood pressure in the middle, Pa
};

/// A flat film (periodic in x, free surfaces above and below) 2R thick, of the drop's fluid
/// on the drop's lattice, time-averaged over [0.6, 1] t_end: the solved pressure in its middle
/// (the potential's cohesive pressure, independent of curvature) and the surface tension the
/// relaxed model surface actually has.
FilmMeasure flat_film(const Params& drop, const Workspace& drop_w, double r_exact, double t_end) {
    const double l0 = drop.kernel.spacing_m;
    const double width = 12 * l0, thickness = 2.0 * r_exact;
    Params p = drop;
    p.domain = {{0.0, -thickness}, {width, 2.0 * thickness}, width};
    p.surface_tension.relaxed_calibration = false;  // the drop's coefficient, as calibrated
    State s;
    add_rectangle(s.particles, {0, 0}, {width, thickness}, l0, ParticleInit{});
    initialise(s, p);
    Workspace w = make_workspace(p);
    w.reference.surface_coefficient = drop_w.reference.surface_coefficient;
    double sum = 0.0, count = 0.0, tension = 0.0, samples = 0.0, mech = 0.0;
    run_until(s, p, w, t_end, [&](const State& st, const Workspace& ws) {
        if (st.time_s < 0.6 * t_end) return;
        const auto& q = st.particles;
        double mid = 0.0;
        for (const Vec2 x : q.position) mid += x.y;
        mid /= static_cast<double>(q.size());
        const std::vector<double> virial = surface_tension_virial_pressure(st, p, ws);
        double pb = 0.0;
        for (const double v : q.pressure) pb = std::min(pb, v);
        for (std::size_t i = 0; i < q.size(); ++i) {
            if (q.surface[i] || std::abs(q.position[i].y - mid) >= 0.5 * r_exact) continue;
            sum += q.pressure[i];
            mech += pressure_virial(st, p, ws, i, pb) + virial[i];
            count += 1.0;
        }
        tension += film_kirkwood_buff_tension(st, p, ws, width);
        samples += 1.0;
    });
    return {sum / std::max(count, 1.0), tension / std::max(samples, 1.0), mech / std::max(count, 1.0)};
}

}  // namespace

CaseResult droplet(const CaseOptions& o) {
    const Stopwatch clock;
    const int n = by_fidelity(o.fidelity, 14, 24, 36);
    const double side = 1e-3, sigma = 0.07, rho = 1000.0, mu = 0.1;
    Params p;
    State s = square_drop_scene(side, n, newtonian_fluid(rho, mu, sigma), p);
    Workspace w = make_workspace(p);
    const double r_exact = side / std::sqrt(M_PI);
    const double dp_exact = sigma / r_exact;
    const double t_end = by_fidelity(o.fidelity, 6e-3, 1e-2, 1.2e-2);
    const FilmMeasure film = flat_film(p, w, r_exact, t_end);
    CaseResult r;
    r.series = {"droplet.csv", {"t_s", "radius_m", "dp_pa"}, {}};
    double rms_sum = 0, dp_sum = 0, solved_sum = 0, samples = 0, peak_speed = 0;
    const long steps = run_until(s, p, w, t_end, [&](const State& st, const Workspace& ws) {
        const bool row = st.step % 10 == 0 || st.time_s >= t_end * (1.0 - 1e-12);
        if (!row && st.time_s < 0.6 * t_end) return;
        const DropletMeasure m = measure_droplet(st, p, ws, r_exact);
        if (row) r.series.rows.push_back({st.time_s, m.radius, m.pressure});
        if (st.time_s >= 0.6 * t_end) {  // every step
            rms_sum += m.rms;
            dp_sum += m.pressure;
            solved_sum += m.solved;
            samples += 1;
            peak_speed = std::max(peak_speed, m.speed);
        }
    });
    const double rms = rms_sum / samples, dp = dp_sum / samples;
    const double dp_error = std::abs(dp - dp_exact) / dp_exact;
    const double film_dp = solved_sum / samples - film.solved;
    r.name = "droplet";
    r.metric = "radius rms deviation from L/sqrt(pi), relative";
    const double rt = by_fidelity(o.fidelity, 0.05, 0.03, 0.03);
    const double pt = by_fidelity(o.fidelity, 0.2, 0.1, 0.1);
    r.error = rms;
    r.tolerance = rt;
    // The pressure inside the drop is the Irving-Kirkwood pressure of the pair forces
    // (pressure and Eq. 19); the solved pressure alone carries the potential's cohesion.
    r.criteria = {{"radius", rms, rt, false}, {"pressure_jump", dp_error, pt, false}};
    std::ostringstream d;
    d << "radius rms deviation " << 100 * rms << " % (tolerance " << 100 * rt << " %), dp = " << dp
      << " Pa (Irving-Kirkwood, within R/2) vs sigma/R = " << dp_exact << " Pa ("
      << 100 * dp_error << " %, tolerance " << 100 * pt << " %); the relaxed model surface's "
      << "Kirkwood-Buff tension " << film.surface_tension << " N/m (input " << sigma
      << ") gives dp R / sigma_KB = " << dp * r_exact / film.surface_tension
      << "; solved pressure " << solved_sum / samples << " Pa in the drop, " << film.solved
      << " Pa in a flat film (difference " << film_dp << " Pa); Irving-Kirkwood pressure in the "
      << "film " << film.mechanical << " Pa; peak particle speed "
      << peak_speed << " m/s";
    r.detail = d.str();
    finish(r, s, steps, clock);
    return r;
}

}  // namespace roadfuse::mps::validation
