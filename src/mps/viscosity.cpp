#include "mps/viscosity.hpp"

#include <cmath>

#include "mps/phases.hpp"
#include "mps/system_builder.hpp"

namespace roadfuse::mps {
namespace {

using detail::for_neighbours;
using detail::ghost_factor;
using detail::pair_viscosity;
using detail::update_viscosity;

/// u_ghost - u_i as seen by moving fluid i: walls by their ghost, frozen fluid at rest.
/// (Inlined into the pair loops, so that their sums stay in registers.)
[[gnu::always_inline]] inline Vec2 velocity_difference(const State& s, const Params& p, const Workspace& w, std::size_t i,
                         std::size_t j, Vec2 r) {
    const auto& q = s.particles;
    if (w.moving[j]) return q.velocity[j] - q.velocity[i];
    if (q.kind[j] == Kind::Fluid) return -q.velocity[i];
    return ghost_factor(q, j, r, p.kernel.spacing_m) * (q.velocity[j] - q.velocity[i]);
}


struct ViscousSystem {
    std::vector<std::vector<double>> rhs;
    std::vector<std::vector<double>> x;
};

/// Assembles the backward-Euler viscous matrix and right-hand sides from u* (the velocities).
/// Rows go straight into the compressed arrays (neighbour lists are sorted and unknowns
/// numbered in particle order, so the columns arrive ascending; the diagonal goes in its place).
ViscousSystem assemble(const State& s, const Params& p, Workspace& w,
                       const std::vector<Vec2>& u_star, double dt) {
    const auto& q = s.particles;
    const int n = detail::number_unknowns(w.moving, w.unknown);
    const double re = detail::laplacian_radius(p);
    const double scale = 4.0 / (w.reference.laplacian.lambda0 * w.reference.laplacian.n0);
    ViscousSystem sys{{std::vector<double>(static_cast<std::size_t>(n)),
                       std::vector<double>(static_cast<std::size_t>(n))},
                      {std::vector<double>(static_cast<std::size_t>(n)),
                       std::vector<double>(static_cast<std::size_t>(n))}};
    auto& m = w.matrix;
    m.rows = n;
    m.row_start.resize(static_cast<std::size_t>(n) + 1);
    m.row_start[0] = 0;
    m.column.resize(detail::row_entry_bound(w.neighbours, w.unknown));
    m.value.resize(m.column.size());
    int* col = m.column.data();
    double* val = m.value.data();
    const int* unknown = w.unknown.data();
    int at = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const int ri = unknown[i];
        if (ri < 0) continue;
        const double a = w.density[i] / dt;
        double diag = a;
        Vec2 b = a * u_star[i];
        int diagonal_at = -1;
        for_neighbours(s, p, w, i, re, [&](std::size_t j, Vec2 r, double, double wij) {
            const double c = scale * pair_viscosity(q, i, j) * wij;
            const int rj = unknown[j];
            if (rj >= 0) {
                if (diagonal_at < 0 && rj > ri) {
                    diagonal_at = at;
                    col[at++] = ri;
                }
                col[at] = rj;
                val[at++] = -c;
                diag += c;
            } else if (q.kind[j] == Kind::Fluid) {
                diag += c;  // frozen neighbour at rest
            } else {
                const double beta = ghost_factor(q, j, r, p.kernel.spacing_m);
                diag += beta * c;
                b += (beta * c) * q.velocity[j];
            }
        });
        if (diagonal_at < 0) {
            diagonal_at = at;
            col[at++] = ri;
        }
        val[diagonal_at] = diag;
        const auto k = static_cast<std::size_t>(ri);
        m.row_start[k + 1] = at;
        sys.rhs[0][k] = b.x;
        sys.rhs[1][k] = b.y;
        sys.x[0][k] = q.velocity[i].x;
        sys.x[1][k] = q.velocity[i].y;
    }
    m.column.resize(static_cast<std::size_t>(at));
    m.value.resize(static_cast<std::size_t>(at));
    return sys;
}

void explicit_viscosity(State& s, const Params& p, Workspace& w, double dt) {
    auto& q = s.particles;
    const double re = detail::laplacian_radius(p);
    const double scale = 4.0 / (w.reference.laplacian.lambda0 * w.reference.laplacian.n0);
    std::vector<Vec2> du(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!w.moving[i]) continue;
        Vec2 lap;
        for_neighbours(s, p, w, i, re, [&](std::size_t j, Vec2 r, double, double wij) {
            lap += (scale * pair_viscosity(q, i, j) * wij) * velocity_difference(s, p, w, i, j, r);
        });
        du[i] = (dt / w.density[i]) * lap;
    }
    for (std::size_t i = 0; i < q.size(); ++i) q.velocity[i] += du[i];
}

}  // namespace

std::vector<double> shear_rate(const State& s, const Params& p, const Workspace& w) {
    const auto& q = s.particles;
    const double re = detail::density_radius(p);
    const double scale = 2.0 / w.reference.density.n0;
    std::vector<double> out(q.size(), 0.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!w.moving[i]) continue;
        double gxx = 0, gxy = 0, gyx = 0, gyy = 0;  // g_ab = d u_a / d x_b
        for_neighbours(s, p, w, i, re, [&](std::size_t j, Vec2 r, double r2, double wij) {
            const Vec2 du = (wij / r2) * velocity_difference(s, p, w, i, j, r);
            gxx += du.x * r.x;
            gxy += du.x * r.y;
            gyx += du.y * r.x;
            gyy += du.y * r.y;
        });
        const double dxx = scale * gxx, dyy = scale * gyy, dxy = 0.5 * scale * (gxy + gyx);
        out[i] = std::sqrt(2.0 * (dxx * dxx + dyy * dyy + 2.0 * dxy * dxy));
    }
    return out;
}

void assemble_viscosity_system(State& s, const Params& p, Workspace& w, double dt) {
    update_viscosity(s, p, w);
    assemble(s, p, w, s.particles.velocity, dt);
}

namespace detail {

void update_viscosity(State& s, const Params& p, const Workspace& w) {
    auto& q = s.particles;
    const bool thinning = [&] {
        for (const auto& m : p.materials)
            if (!m.newtonian()) return true;
        return false;
    }();
    const std::vector<double> rate = thinning ? shear_rate(s, p, w) : std::vector<double>{};
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.kind[i] != Kind::Fluid) continue;
        const double g = thinning ? rate[i] : 0.0;
        q.viscosity[i] = particle_viscosity(p.materials[q.material[i]], g, q.temperature[i],
                                            w.liquid_fraction[i]);
    }
}

void solve_viscosity(State& s, const Params& p, Workspace& w, double dt, StepReport& r) {
    const auto& vp = p.viscosity;
    if (vp.mode == ViscosityMode::Off) return;
    auto& q = s.particles;
    update_viscosity(s, p, w);
    if (vp.mode == ViscosityMode::Explicit) {
        explicit_viscosity(s, p, w, dt);
        return;
    }
    bool thinning = false;
    for (const auto& m : p.materials) thinning = thinning || !m.newtonian();
    const std::vector<Vec2> u_star = q.velocity;
    const int passes = thinning ? std::max(1, vp.picard_iterations) : 1;
    const CgSettings cg{vp.cg_tolerance, vp.cg_max_iterations, Preconditioner::Automatic,
                        &w.viscosity_solver};
    for (int pass = 0; pass < passes; ++pass) {
        if (pass > 0) update_viscosity(s, p, w);
        ViscousSystem sys = assemble(s, p, w, u_star, dt);
        const auto res = solve_cg_multi(w.matrix, sys.rhs, sys.x, cg);
        for (std::size_t d = 0; d < res.size(); ++d) {
            const CgResult& c = res[d];
            r.viscosity_iterations += c.iterations;
            if (!c.converged)
                fail(s, p, dt,
                     failure_at(s, worst_residual_particle(w.matrix, sys.rhs[d], sys.x[d], w.unknown),
                                std::string("viscosity CG (") + (d == 0 ? "x" : "y") +
                                    " velocity) did not converge (" + std::to_string(c.iterations) +
                                    " iterations, residual " + std::to_string(c.relative_residual) +
                                    "), largest residual"));
        }
        double change = 0.0, size = 0.0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const int k = w.unknown[i];
            if (k < 0) continue;
            const Vec2 u{sys.x[0][static_cast<std::size_t>(k)], sys.x[1][static_cast<std::size_t>(k)]};
            change = std::max(change, norm(u - q.velocity[i]));
            size = std::max(size, norm(u));
            q.velocity[i] = u;
        }
        ++r.viscosity_passes;
        if (pass > 0 && change <= vp.picard_tolerance * size) break;
    }
}

}  // namespace detail
}  // namespace roadfuse::mps
