// The MPS time step as a list of named phases over an explicit state.
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "mps/coupled.hpp"
#include "mps/phases.hpp"
#include "mps/shifting.hpp"
#include "mps/surface_tension.hpp"

namespace roadfuse::mps {
namespace {

void predict_positions(State& s, const Workspace& w, double dt) {
    auto& q = s.particles;
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (w.moving[i] || q.kind[i] == Kind::MovingWall) q.position[i] += dt * q.velocity[i];
    }
}

void build_neighbour_list(State& s, const Params& p, Workspace& w) {
    const double l0 = p.kernel.spacing_m;
    const double reach = std::max(p.kernel.laplacian_radius_factor,
                                  p.surface_tension.enabled ? p.surface_tension.radius_factor
                                                            : 0.0);
    build_neighbours(s.particles.position, p.domain, (reach + p.kernel.skin_factor) * l0,
                     w.neighbours, w.grid);
    const double near = (p.kernel.density_radius_factor + p.kernel.skin_factor) * l0;
    if (near < w.neighbours.radius_m)
        select_neighbours(s.particles.position, p.domain, w.neighbours, near, w.near_neighbours);
    else
        w.near_neighbours = NeighbourList{};
}

}  // namespace

Reference make_reference(const Params& p) {
    const auto& k = p.kernel;
    if (!(k.spacing_m > 0.0) || !(k.density_radius_factor > 1.0) ||
        !(k.laplacian_radius_factor > 1.0))
        throw InputError("MPS kernel: spacing must be positive and radii above one spacing");
    if (!(p.pressure.delta >= 0.0 && p.pressure.delta < 1.0))
        throw InputError("MPS pressure delta " + std::to_string(p.pressure.delta) +
                         ": must be in [0, 1)");
    if (p.materials.empty()) throw InputError("MPS parameters need at least one material");
    Reference r;
    r.density = lattice_constants(k.spacing_m, k.density_radius_factor * k.spacing_m);
    r.laplacian = lattice_constants(k.spacing_m, k.laplacian_radius_factor * k.spacing_m);
    const double sum = surface_lattice_sum(k.spacing_m, p.surface_tension.radius_factor);
    const std::vector<double> relaxed = relaxed_surface_corrections(p);
    for (std::size_t m = 0; m < p.materials.size(); ++m)
        r.surface_coefficient.push_back(
            relaxed[m] * surface_coefficient(p.materials[m].surface_tension_n_m, k.spacing_m, sum));
    for (const auto& wall : p.walls) r.wall_wetting.push_back(wall_wetting_factor(wall));
    return r;
}

Workspace make_workspace(const Params& p) {
    Workspace w;
    w.reference = make_reference(p);
    return w;
}

void initialise(State& s, const Params& p) {
    auto& q = s.particles;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const bool fluid = q.kind[i] == Kind::Fluid;
        const std::size_t limit = fluid ? p.materials.size() : p.walls.size();
        if (q.material[i] >= limit)
            throw InputError("particle " + std::to_string(i) + " (" + kind_name(q.kind[i]) +
                             ") has material index " + std::to_string(q.material[i]) +
                             " but only " + std::to_string(limit) + " are defined");
        if (fluid && std::isnan(q.enthalpy[i]))
            q.enthalpy[i] = materials::enthalpy_from_temperature(
                p.materials[q.material[i]].enthalpy, q.temperature[i]);
    }
}

namespace {

/// The smallest viscosity among moving fluid particles (as last evaluated; 0 before the
/// first viscous solve, which gives the inviscid bound). Infinity when none moves.
double smallest_moving_viscosity(const State& s, const Workspace& w) {
    const auto& q = s.particles;
    double mu = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] == Kind::Fluid && i < w.moving.size() && w.moving[i])
            mu = std::min(mu, q.viscosity[i]);
    return mu;
}

/// The bound of Galusinski & Vigneaux (2008) with the smallest moving viscosity when the
/// viscosity is implicit, the inviscid capillary bound otherwise (surface_tension.hpp).
double capillary_limit(const State& s, const Params& p, const Workspace& w) {
    const bool implicit = p.viscosity.mode == ViscosityMode::Implicit ||
                          p.viscosity.mode == ViscosityMode::Coupled;
    const double mu = implicit ? smallest_moving_viscosity(s, w) : 0.0;
    if (!std::isfinite(mu)) return std::numeric_limits<double>::infinity();
    double dt = std::numeric_limits<double>::infinity();
    for (const auto& m : p.materials) {
        if (m.surface_tension_n_m <= 0.0) continue;
        dt = std::min(dt, visco_capillary_time_step(m.density_kg_m3, m.surface_tension_n_m, mu,
                                                    p.kernel.spacing_m,
                                                    p.time_step.surface_tension_factor,
                                                    p.time_step.visco_capillary_factor));
    }
    return dt;
}

/// The gravity bound: courant times the time to fall one spacing from rest, sqrt(l0 / g).
/// Not needed where the implicit viscosity damps a particle's velocity faster than that
/// (rho l0^2 / mu, with the densest material and the smallest moving viscosity): gravity then
/// drives a creeping flow whose speed the Courant bound follows (a melt at 15 um: 1e-9 s
/// against 1e-3 s). Infinity when it does not bind.
double gravity_limit(const State& s, const Params& p, const Workspace& w) {
    const double g = norm(p.gravity_m_s2);
    if (!(g > 0.0)) return std::numeric_limits<double>::infinity();
    const double l0 = p.kernel.spacing_m;
    const double fall = std::sqrt(l0 / g);
    if (p.viscosity.mode == ViscosityMode::Implicit || p.viscosity.mode == ViscosityMode::Coupled) {
        double rho = 0.0;
        for (const auto& m : p.materials) rho = std::max(rho, m.density_kg_m3);
        const double mu = smallest_moving_viscosity(s, w);
        if (mu > 0.0 && rho * l0 * l0 / mu < p.time_step.courant * fall)
            return std::numeric_limits<double>::infinity();
    }
    return p.time_step.courant * fall;
}

}  // namespace

double stable_time_step(const State& s, const Params& p, const Workspace& w) {
    const auto& q = s.particles;
    const double l0 = p.kernel.spacing_m;
    double umax = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] != Kind::Dummy) umax = std::max(umax, norm(q.velocity[i]));
    double dt = p.time_step.dt_max_s;
    if (p.flow) {
        if (umax > 0.0) dt = std::min(dt, p.time_step.courant * l0 / umax);
        dt = std::min(dt, gravity_limit(s, p, w));
        if (p.surface_tension.enabled) dt = std::min(dt, capillary_limit(s, p, w));
    }
    return dt;
}

namespace {

/// Why the step fell below dt_min, at the fastest particle (the Courant bound's).
std::string time_step_failure(const State& s, const Params& p, double dt) {
    const auto& q = s.particles;
    std::size_t fastest = 0;
    double umax = -1.0;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] != Kind::Dummy && norm(q.velocity[i]) > umax) {
            umax = norm(q.velocity[i]);
            fastest = i;
        }
    const double courant = umax > 0.0 ? p.time_step.courant * p.kernel.spacing_m / umax : 0.0;
    std::ostringstream o;
    const char* bound = dt >= p.time_step.dt_max_s                         ? "dt_max"
                        : umax > 0.0 && courant <= dt * (1.0 + 1e-12) ? "Courant bound"
                                                                      : "capillary or gravity bound";
    o << "time step " << dt << " s below dt_min " << p.time_step.dt_min_s << " s (" << bound
      << "; the fastest particle moves at " << std::max(umax, 0.0) << " m/s)";
    return q.size() == 0 ? o.str() : detail::failure_at(s, fastest, o.str() + ", fastest");
}

}  // namespace

std::string describe_parameters(const Params& p) {
    std::ostringstream o;
    o << "l0 = " << p.kernel.spacing_m << " m, courant = " << p.time_step.courant
      << ", dt_max = " << p.time_step.dt_max_s << " s, delta = " << p.pressure.delta
      << ", pressure cg_tolerance = " << p.pressure.cg_tolerance
      << ", r_e = " << p.kernel.density_radius_factor << "/" << p.kernel.laplacian_radius_factor
      << " l0";
    return o.str();
}

void prepare_step(State& s, const Params& p, Workspace& w) {
    detail::prepare_particles(s, p, w);
    build_neighbour_list(s, p, w);
}

StepReport step(State& s, const Params& p, Workspace& w) {
    StepReport r;
    detail::prepare_particles(s, p, w);
    const double dt = stable_time_step(s, p, w);
    r.dt_s = dt;
    if (!(dt >= p.time_step.dt_min_s)) detail::fail(s, p, dt, time_step_failure(s, p, dt));
    build_neighbour_list(s, p, w);
    if (p.flow) {
        detail::apply_explicit_forces(s, p, w, dt);
        if (p.viscosity.mode == ViscosityMode::Coupled) {
            detail::solve_coupled(s, p, w, dt, r);
        } else {
            detail::add_pressure_acceleration(s, p, w, dt, 1.0);
            detail::solve_viscosity(s, p, w, dt, r);
            detail::add_pressure_acceleration(s, p, w, dt, -1.0);
            predict_positions(s, w, dt);
            detail::solve_pressure(s, p, w, dt, r);
            detail::correct_velocity(s, p, w, dt);
        }
        if (p.collision.enabled) detail::resolve_collisions(s, p, w, dt);
        if (p.shifting.enabled) detail::shift_particles(s, p, w, dt);
    }
    if (p.heat.enabled) detail::solve_heat(s, p, w, dt, r);
    detail::check_state(s, p, w, dt);
    s.time_s += dt;
    ++s.step;
    return r;
}

}  // namespace roadfuse::mps
