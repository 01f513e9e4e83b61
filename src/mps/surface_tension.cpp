#include "mps/surface_tension.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "mps/lattice.hpp"
#include "mps/phases.hpp"

namespace roadfuse::mps {
namespace {

double pair_coefficient(const State& s, const Workspace& w, std::size_t i, std::size_t j) {
    const auto& q = s.particles;
    const double ci = w.reference.surface_coefficient[q.material[i]];
    if (q.kind[j] == Kind::Fluid)
        return std::sqrt(ci * w.reference.surface_coefficient[q.material[j]]);
    return ci * w.reference.wall_wetting[q.material[j]];
}

}  // namespace

double surface_lattice_sum(double spacing_m, double radius_factor) {
    const double re = radius_factor * spacing_m;
    const int reach = static_cast<int>(std::ceil(radius_factor)) + 1;
    double sum = 0.0;
    for (int a = 0; a < reach; ++a) {        // particle i above the cut at x = 0
        for (int b = 0; b < reach; ++b) {    // particle j below the cut
            for (int dx = -reach; dx <= reach; ++dx) {
                const double dy = (a + 0.5) + (b + 0.5);
                const double r = spacing_m * std::hypot(static_cast<double>(dx), dy);
                sum += surface_potential_shape(r, re, spacing_m);
            }
        }
    }
    return sum;
}

double surface_coefficient(double sigma_n_m, double spacing_m, double lattice_sum_m3) {
    if (sigma_n_m <= 0.0 || lattice_sum_m3 <= 0.0) return 0.0;
    return 2.0 * sigma_n_m * spacing_m / lattice_sum_m3;
}

double wall_wetting_factor(const WallSurface& wall) {
    return 0.5 * (1.0 + std::cos(wall.contact_angle_deg * M_PI / 180.0));
}

void add_surface_tension(State& s, const Params& p, const Workspace& w, double dt) {
    auto& q = s.particles;
    const double l0 = p.kernel.spacing_m;
    const double re = p.surface_tension.radius_factor * l0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!w.moving[i] || w.reference.surface_coefficient[q.material[i]] == 0.0) continue;
        Vec2 f;
        detail::for_neighbours(s, p, w, i, re, [&](std::size_t j, Vec2 r, double r2, double) {
            const double d = std::sqrt(r2);
            f += (pair_coefficient(s, w, i, j) * surface_force_shape(d, re, l0) / d) * r;
        });
        q.velocity[i] += (dt / (w.density[i] * l0 * l0)) * f;
    }
}

std::vector<double> surface_tension_virial_pressure(const State& s, const Params& p,
                                                    const Workspace& w) {
    const auto& q = s.particles;
    const double l0 = p.kernel.spacing_m;
    const double re = p.surface_tension.radius_factor * l0;
    std::vector<double> out(q.size(), 0.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.kind[i] != Kind::Fluid) continue;
        double v = 0.0;
        detail::for_neighbours(s, p, w, i, re, [&](std::size_t j, Vec2, double r2, double) {
            const double d = std::sqrt(r2);
            // r_ij . F_ij with r_ij = r_i - r_j and F_ij = C P' (r_j - r_i)/d: -C P' d.
            v -= pair_coefficient(s, w, i, j) * surface_force_shape(d, re, l0) * d;
        });
        out[i] = v / (4.0 * l0 * l0);
    }
    return out;
}

}  // namespace roadfuse::mps

namespace roadfuse::mps {

double film_kirkwood_buff_tension(const State& s, const Params& p, const Workspace& w,
                                  double width_m) {
    const auto& q = s.particles;
    const double l0 = p.kernel.spacing_m, area = l0 * l0, n0 = w.reference.density.n0;
    const double re = p.surface_tension.radius_factor * l0, rd = detail::density_radius(p);
    double pb = 0.0;
    for (const double v : q.pressure) pb = std::min(pb, v);
    double sum = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.kind[i] != Kind::Fluid) continue;
        const Vec2 v = q.velocity[i];
        sum += w.density[i] * area * (v.y * v.y - v.x * v.x);
        detail::for_neighbours(s, p, w, i, re, [&](std::size_t j, Vec2 r, double r2, double) {
            const double d = std::sqrt(r2);
            const double wd = d < rd ? rd / d - 1.0 : 0.0;
            const double g = 2.0 * area / n0 * (q.pressure[i] + q.pressure[j] - 2.0 * pb) * wd / r2 -
                             pair_coefficient(s, w, i, j) * surface_force_shape(d, re, l0) / d;
            sum += 0.5 * g * (r.y * r.y - r.x * r.x);
        });
    }
    return sum / (2.0 * width_m);
}

namespace {

double film_viscosity(const FluidMaterial& fluid, double l0) {
    return std::min(fluid.carreau.mu0_pa_s * fluid.viscosity_factor,
                    2.0 * std::sqrt(fluid.density_kg_m3 * fluid.surface_tension_n_m * l0));
}

}  // namespace

bool film_at_capped_ohnesorge(const FluidMaterial& fluid, double l0) {
    return fluid.carreau.mu0_pa_s * fluid.viscosity_factor >=
           2.0 * std::sqrt(fluid.density_kg_m3 * fluid.surface_tension_n_m * l0);
}

FilmTension relaxed_film_tension(const Params& base, const FluidMaterial& fluid,
                                 double coefficient_scale) {
    const double l0 = base.kernel.spacing_m, sigma = fluid.surface_tension_n_m;
    // At most a particle-scale Ohnesorge number of 2: the relaxed structure is an equilibrium,
    // and a melt's viscosity would only slow it down (and, at mu dt / (rho l0^2) ~ 1e6, make the
    // periodic film unstable).
    const double mu = film_viscosity(fluid, l0);
    const double width = 12 * l0, thickness = 16 * l0;
    Params p = base;
    p.materials = {newtonian_fluid(fluid.density_kg_m3, mu, sigma)};
    p.walls.clear();
    p.gravity_m_s2 = {0.0, 0.0};
    p.heat.enabled = false;
    p.time_step = TimeStepParams{};
    // The film relaxes at a particle-scale Ohnesorge number of 2, not a Stokes flow: the split
    // step (a coupled run's calibration too, as for the scenes' melts).
    if (p.viscosity.mode == ViscosityMode::Coupled) p.viscosity.mode = ViscosityMode::Implicit;
    p.surface_tension.enabled = true;
    p.surface_tension.relaxed_calibration = false;
    p.pressure.gradient = PressureGradient::Symmetric;
    p.pressure.surface_ghosts = true;
    p.pressure.clamp_negative = false;
    p.domain = {{0.0, -thickness}, {width, 2.0 * thickness}, width};
    State s;
    add_rectangle(s.particles, {0, 0}, {width, thickness}, l0, ParticleInit{});
    initialise(s, p);
    Workspace w = make_workspace(p);
    w.reference.surface_coefficient[0] *= coefficient_scale;
    const double t_particle =
        std::max(std::sqrt(fluid.density_kg_m3 * l0 * l0 * l0 / sigma), mu * l0 / sigma);
    const double t_end = 100.0 * t_particle;
    constexpr long kMaxSteps = 3000;
    std::vector<double> samples;
    FilmTension out;
    while (s.time_s < t_end && out.steps < kMaxSteps) {
        step(s, p, w);
        ++out.steps;
        samples.push_back(film_kirkwood_buff_tension(s, p, w, width));
        for (const Vec2 v : s.particles.velocity) out.peak_speed_m_s = std::max(out.peak_speed_m_s, norm(v));
    }
    const auto first = static_cast<std::size_t>(0.6 * static_cast<double>(samples.size()));
    for (std::size_t k = first; k < samples.size(); ++k) out.tension_n_m += samples[k];
    out.tension_n_m /= static_cast<double>(std::max<std::size_t>(samples.size() - first, 1));
    return out;
}

double relaxed_surface_correction(const Params& p, const FluidMaterial& fluid) {
    const double sigma = fluid.surface_tension_n_m;
    if (!(sigma > 0.0)) return 1.0;
    const double t0 = relaxed_film_tension(p, fluid, 1.0).tension_n_m;
    if (!(t0 > 0.0)) return 1.0;
    const double c1 = sigma / t0;
    const double t1 = relaxed_film_tension(p, fluid, c1).tension_n_m;
    if (!(t1 > 0.0)) return c1;
    // The tension grows less than linearly with C (the relaxed structure depends on C through
    // the pressure's response); the secant exponent, bounded against the measurement's scatter.
    const double e = std::clamp(std::log(t1 / t0) / std::log(c1), 0.4, 1.5);
    return c1 * std::pow(sigma / t1, 1.0 / e);
}

}  // namespace roadfuse::mps

namespace roadfuse::mps {

std::vector<double> relaxed_surface_corrections(const Params& p) {
    std::vector<double> out(p.materials.size(), 1.0);
    if (!p.surface_tension.enabled || !p.surface_tension.relaxed_calibration) return out;
    if (!p.surface_tension.corrections.empty()) {
        if (p.surface_tension.corrections.size() != p.materials.size())
            throw InputError("MPS surface tension: " +
                             std::to_string(p.surface_tension.corrections.size()) +
                             " precomputed corrections for " +
                             std::to_string(p.materials.size()) + " materials");
        return p.surface_tension.corrections;
    }
    const double l0 = p.kernel.spacing_m;
    for (std::size_t k = 0; k < p.materials.size(); ++k) {
        const FluidMaterial& m = p.materials[k];
        if (!(m.surface_tension_n_m > 0.0)) continue;
        std::size_t same = 0;
        while (same < k && !(p.materials[same].density_kg_m3 == m.density_kg_m3 &&
                             p.materials[same].surface_tension_n_m == m.surface_tension_n_m &&
                             film_viscosity(p.materials[same], l0) == film_viscosity(m, l0)))
            ++same;
        out[k] = same < k ? out[same] : relaxed_surface_correction(p, m);
    }
    return out;
}

}  // namespace roadfuse::mps
