#include "mps/surface_tension.hpp"

#include <cmath>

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
