// Phases around the implicit solves: per-particle material state, explicit forces, the
// pressure-gradient correction and the failure checks.
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "mps/phases.hpp"
#include "mps/surface_tension.hpp"

namespace roadfuse::mps::detail {

void prepare_particles(State& s, const Params& p, Workspace& w) {
    auto& q = s.particles;
    const std::size_t n = q.size();
    w.moving.assign(n, 0);
    w.liquid_fraction.assign(n, 1.0);
    w.density.assign(n, p.materials.front().density_kg_m3);
    for (std::size_t i = 0; i < n; ++i) {
        if (q.kind[i] != Kind::Fluid) continue;
        const FluidMaterial& m = p.materials[q.material[i]];
        if (std::isnan(q.enthalpy[i]))
            q.enthalpy[i] = materials::enthalpy_from_temperature(m.enthalpy, q.temperature[i]);
        if (p.heat.enabled) {
            q.temperature[i] = materials::temperature_from_enthalpy(m.enthalpy, q.enthalpy[i]);
            w.liquid_fraction[i] = materials::matrix_liquid_fraction(m.enthalpy, q.enthalpy[i]);
        }
        w.density[i] = m.density_kg_m3;
        const bool frozen = m.solid == SolidBehaviour::Frozen && is_solid(m, w.liquid_fraction[i]);
        w.moving[i] = p.flow && !frozen;
        if (frozen) q.velocity[i] = {};
    }
}

void apply_explicit_forces(State& s, const Params& p, Workspace& w, double dt) {
    auto& q = s.particles;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (w.moving[i]) q.velocity[i] += dt * p.gravity_m_s2;
    if (p.surface_tension.enabled) add_surface_tension(s, p, w, dt);
}

namespace {

/// P_b of the symmetric gradient: min(0, smallest pressure of a non-dummy particle).
double base_pressure(const Particles& q) {
    double pb = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] != Kind::Dummy) pb = std::min(pb, q.pressure[i]);
    return pb;
}

}  // namespace

void correct_velocity(State& s, const Params& p, Workspace& w, double dt) {
    auto& q = s.particles;
    const double n0 = w.reference.density.n0;
    const std::size_t n = q.size();
    const auto& nl = w.neighbours;
    const auto& g = w.pairs;  // at the predicted positions, as the pressure solve
    const bool symmetric = p.pressure.gradient == PressureGradient::Symmetric;
    const double pb = symmetric ? base_pressure(q) : 0.0;
    std::vector<Vec2> du(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!w.moving[i]) continue;
        // sum (P_j - P_min) e_ij = sum P_j e_ij - P_min sum e_ij, e_ij = r_ij w_ij / r_ij^2;
        // symmetric: sum (P_j + P_i - 2 P_b) e_ij, the same sums with P_min -> 2 P_b - P_i.
        double pmin = q.pressure[i];
        Vec2 gp, ge;
        for (int k = nl.start[i]; k < nl.start[i + 1]; ++k) {
            const auto e = static_cast<std::size_t>(k);
            const auto j = static_cast<std::size_t>(nl.index[e]);
            if (!(g.w_density[e] > 0.0) || q.kind[j] == Kind::Dummy) continue;
            pmin = std::min(pmin, q.pressure[j]);
            const Vec2 v = (g.w_density[e] * g.inverse_r2[e]) * g.r[e];
            gp += q.pressure[j] * v;
            ge += v;
        }
        if (symmetric) pmin = 2.0 * pb - q.pressure[i];
        du[i] = (-dt * 2.0 / (n0 * w.density[i])) * (gp - pmin * ge);
    }
    w.pressure_acceleration.resize(n);
    for (std::size_t i = 0; i < n; ++i) w.pressure_acceleration[i] = (1.0 / dt) * du[i];
    const bool periodic = p.domain.periodic_x_m > 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (w.moving[i]) {
            q.velocity[i] += du[i];
            q.position[i] += dt * du[i];
        }
        if (periodic && q.kind[i] != Kind::Dummy) q.position[i].x = wrap_x(p.domain, q.position[i].x);
    }
}

void add_pressure_acceleration(State& s, const Params& p, const Workspace& w, double dt,
                               double sign) {
    auto& q = s.particles;
    if (!p.viscosity.pressure_predictor || p.viscosity.mode == ViscosityMode::Off ||
        w.pressure_acceleration.size() != q.size())
        return;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (w.moving[i]) q.velocity[i] += (sign * dt) * w.pressure_acceleration[i];
}

void resolve_collisions(State& s, const Params& p, const Workspace& w, double dt) {
    auto& q = s.particles;
    const double reach = p.collision.distance_factor * p.kernel.spacing_m;
    const double e = p.collision.restitution;
    std::vector<Vec2> dv(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!w.moving[i]) continue;
        for_neighbours(s, p, w, i, reach, [&](std::size_t j, Vec2 r, double r2, double) {
            const Vec2 n = (1.0 / std::sqrt(r2)) * r;
            const double approach = dot(q.velocity[i] - q.velocity[j], n);
            if (approach <= 0.0) return;
            // A moving partner shares the impulse (equal masses); walls take none.
            const double share = w.moving[j] ? 0.5 : 1.0;
            dv[i] -= (share * (1.0 + e) * approach) * n;
        });
    }
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (!w.moving[i]) continue;
        q.velocity[i] += dv[i];
        q.position[i] += dt * dv[i];
    }
}

std::string failure_at(const State& s, std::size_t i, const std::string& what) {
    const auto& q = s.particles;
    std::ostringstream o;
    o << what << " at particle " << i << " (" << kind_name(q.kind[i]) << ", x = "
      << q.position[i].x << " m, y = " << q.position[i].y << " m)";
    return o.str();
}

void fail(const State& s, const Params& p, double dt, const std::string& what) {
    std::ostringstream o;
    o << "MPS step " << s.step << " (t = " << s.time_s << " s, dt = " << dt << " s): " << what
      << "; parameters: " << describe_parameters(p)
      << "; rerun with a smaller courant number or dt_max, or a finer spacing";
    throw NumericalError(o.str());
}

void check_state(const State& s, const Params& p, const Workspace& w, double dt) {
    const auto& q = s.particles;
    const auto& d = p.domain;
    const double collapse = p.checks.collapse_factor * w.reference.density.n0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Vec2 x = q.position[i];
        const Vec2 u = q.velocity[i];
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(u.x) ||
            !std::isfinite(u.y) || !std::isfinite(q.pressure[i]) ||
            !std::isfinite(q.temperature[i]))
            fail(s, p, dt, failure_at(s, i, "non-finite position, velocity, pressure or temperature"));
        const bool outside_x = d.periodic_x_m <= 0.0 && (x.x < d.min.x || x.x > d.max.x);
        if (outside_x || x.y < d.min.y || x.y > d.max.y)
            fail(s, p, dt, failure_at(s, i, "particle left the domain"));
        if (q.kind[i] == Kind::Fluid && q.number_density[i] > collapse)
            fail(s, p, dt, failure_at(s, i, "number density collapsed (n = " +
                                                std::to_string(q.number_density[i] /
                                                               w.reference.density.n0) +
                                                " n0)"));
    }
}

}  // namespace roadfuse::mps::detail
