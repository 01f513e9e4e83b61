#include "mps/coupled.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "mps/phases.hpp"
#include "mps/viscosity.hpp"

namespace roadfuse::mps::detail {
namespace {

using Triplet = Eigen::Triplet<double>;

/// Unknown numbering: two velocity components per moving fluid particle, then one pressure
/// per moving fluid, wall and frozen fluid particle (dummies carry none).
struct Numbering {
    std::vector<int> velocity;  ///< row of u_x (u_y next), -1 if known
    std::vector<int> pressure;  ///< row of P, -1 for dummies
    int size = 0;
};

Numbering number_unknowns(const State& s, const Workspace& w) {
    const auto& q = s.particles;
    Numbering n;
    n.velocity.assign(q.size(), -1);
    n.pressure.assign(q.size(), -1);
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] == Kind::Fluid && w.moving[i]) n.velocity[i] = (n.size += 2) - 2;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] != Kind::Dummy) n.pressure[i] = n.size++;
    return n;
}

struct System {
    std::vector<Triplet> entries;
    Eigen::VectorXd rhs;
};

/// What every row reads: the operators' constants at this step.
struct Context {
    const State& s;
    const Params& p;
    const Workspace& w;
    const Numbering& n;
    double dt, gradient, laplacian, tau_scale;
};

/// e_ij of the gradient and divergence: (d / n0) r_ij w_ij / r_ij^2.
Vec2 pair_vector(const Context& c, Vec2 r, double r2, double wij) {
    return (c.gradient * wij / r2) * r;
}

void momentum_rows(const Context& c, std::size_t i, System& sys) {
    const auto& q = c.s.particles;
    const int row = c.n.velocity[i];
    const double rho = c.w.density[i];
    double diag = rho / c.dt;
    Vec2 b = (rho / c.dt) * q.velocity[i];
    for_neighbours(c.s, c.p, c.w, i, laplacian_radius(c.p), [&](std::size_t j, Vec2 r, double, double wij) {
        const double a = c.laplacian * pair_viscosity(q, i, j) * wij;
        if (c.n.velocity[j] >= 0) {
            diag += a;
            sys.entries.emplace_back(row, c.n.velocity[j], -a);
            sys.entries.emplace_back(row + 1, c.n.velocity[j] + 1, -a);
        } else if (q.kind[j] == Kind::Fluid) {
            diag += a;  // frozen neighbour at rest
        } else {
            const double beta = ghost_factor(q, j, r, c.p.kernel.spacing_m);
            diag += beta * a;
            b += (beta * a) * q.velocity[j];
        }
    });
    sys.entries.emplace_back(row, row, diag);
    sys.entries.emplace_back(row + 1, row + 1, diag);
    sys.rhs[row] = b.x;
    sys.rhs[row + 1] = b.y;
    Vec2 self;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2 r, double r2, double wij) {
        if (c.n.pressure[j] < 0) return;
        const Vec2 e = pair_vector(c, r, r2, wij);
        sys.entries.emplace_back(row, c.n.pressure[j], e.x);
        sys.entries.emplace_back(row + 1, c.n.pressure[j], e.y);
        self += e;
    });
    sys.entries.emplace_back(row, c.n.pressure[i], -self.x);
    sys.entries.emplace_back(row + 1, c.n.pressure[i], -self.y);
}

/// Coefficients k_j of sum_j k_j . (u_j - u_i) into row `row` over every neighbour (walls and
/// dummies with their own velocity, frozen fluid at rest), known velocities to the rhs.
template <class F>
void velocity_difference_row(const Context& c, std::size_t i, int row, System& sys, F&& weight) {
    const auto& q = c.s.particles;
    Vec2 self;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2 r, double r2, double wij) {
        const Vec2 k = weight(pair_vector(c, r, r2, wij), r);
        if (c.n.velocity[j] >= 0) {
            sys.entries.emplace_back(row, c.n.velocity[j], k.x);
            sys.entries.emplace_back(row, c.n.velocity[j] + 1, k.y);
        } else {
            sys.rhs[row] -= dot(k, q.velocity[j]);  // walls' own velocity, frozen fluid at rest
        }
        self += k;
    });
    if (c.n.velocity[i] >= 0) {
        sys.entries.emplace_back(row, c.n.velocity[i], -self.x);
        sys.entries.emplace_back(row, c.n.velocity[i] + 1, -self.y);
    } else {
        sys.rhs[row] += dot(self, q.velocity[i]);  // a wall's own velocity, frozen fluid at rest
    }
}

/// Viscosity and density of the continuity row's stabilisation: the particle's own for moving
/// fluid, the Eq. 10-weighted mean of its moving fluid neighbours' for walls and frozen fluid.
std::pair<double, double> row_viscosity_density(const Context& c, std::size_t i) {
    if (c.n.velocity[i] >= 0) return {c.s.particles.viscosity[i], c.w.density[i]};
    double mu = 0.0, rho = 0.0, total = 0.0;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2, double, double wij) {
        if (c.n.velocity[j] < 0) return;
        mu += wij * c.s.particles.viscosity[j];
        rho += wij * c.w.density[j];
        total += wij;
    });
    return {mu / total, rho / total};
}

/// Continuity, D u - tau <lap P> = delta_c (n - n0) / (n0 dt), for moving fluid and, with
/// CoupledParams::wall_continuity, for walls and frozen fluid beside moving fluid (as the
/// split step's pressure rows do), whose own velocity is known.
void continuity_row(const Context& c, std::size_t i, System& sys) {
    const int row = c.n.pressure[i];
    velocity_difference_row(c, i, row, sys, [](Vec2 e, Vec2) { return e; });
    const auto [mu, rho] = row_viscosity_density(c, i);
    const double l0 = c.p.kernel.spacing_m;
    const double tau = c.tau_scale * l0 * l0 / (mu + rho * l0 * l0 / c.dt);
    double diag = 0.0;
    for_neighbours(c.s, c.p, c.w, i, laplacian_radius(c.p), [&](std::size_t j, Vec2, double, double wij) {
        if (c.n.pressure[j] < 0) return;
        const double a = tau * c.laplacian * wij;
        sys.entries.emplace_back(row, c.n.pressure[j], -a);
        diag += a;
    });
    sys.entries.emplace_back(row, row, diag);
    const double n0 = c.w.reference.density.n0;
    // compressed (n > n0): a positive divergence, to expand back
    sys.rhs[row] += c.p.coupled.density_weight * (c.s.particles.number_density[i] - n0) / (n0 * c.dt);
}

/// P - 2 mu n . (grad u) . n = 0 with n the unit outward normal -sum r_ij w_ij / |...|.
void surface_row(const Context& c, std::size_t i, System& sys) {
    const auto& q = c.s.particles;
    const int row = c.n.pressure[i];
    Vec2 centre;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2 r, double, double wij) {
        if (q.kind[j] != Kind::Dummy) centre += wij * r;
    });
    const double len = norm(centre);
    sys.entries.emplace_back(row, row, 1.0);
    if (!(len > 0.0) || !c.p.coupled.normal_stress) return;  // P = 0
    const Vec2 n = (-1.0 / len) * centre;
    const double mu2 = 2.0 * q.viscosity[i];
    // n_a (du_a / dx_b) n_b with du_a / dx_b = sum_j (u_j - u_i)_a e_b
    velocity_difference_row(c, i, row, sys, [&](Vec2 e, Vec2) { return (-mu2 * dot(n, e)) * n; });
}

bool beside_moving_fluid(const Context& c, std::size_t i) {
    bool any = false;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2, double, double) {
        any = any || c.n.velocity[j] >= 0;
    });
    return any;
}

/// Walls and frozen fluid on the surface or away from moving fluid (or every one of them
/// without CoupledParams::wall_continuity): P_i = sum_j w_ij (P_j + rho g . (r_i - r_j)) /
/// sum_j w_ij over the moving fluid within the density radius (0 without any).
void boundary_row(const Context& c, std::size_t i, System& sys) {
    const int row = c.n.pressure[i];
    sys.entries.emplace_back(row, row, 1.0);
    double total = 0.0;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2, double, double wij) {
        if (c.n.velocity[j] >= 0) total += wij;
    });
    if (!(total > 0.0)) return;
    for_neighbours(c.s, c.p, c.w, i, density_radius(c.p), [&](std::size_t j, Vec2 r, double, double wij) {
        if (c.n.velocity[j] < 0) return;
        sys.entries.emplace_back(row, c.n.pressure[j], -wij / total);
        sys.rhs[row] -= wij / total * c.w.density[j] * dot(c.p.gravity_m_s2, r);
    });
}

/// Number densities and surface flags (the pressure phase's density threshold and, in
/// addition, a lopsided neighbourhood: CoupledParams::surface_asymmetry) from this step's
/// neighbour loop: the coupled step has no pair geometry of its own, and taking the pressure
/// phase's (measure_pairs, weights equal up to rounding) made case E's coarse road fail at
/// step 295 (README, deposition scenes: the coupled scene runs are not yet robust).
void mark_surface(State& s, const Params& p, const Workspace& w) {
    auto& q = s.particles;
    const double threshold = p.pressure.surface_threshold * w.reference.density.n0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        double n = 0.0, spread = 0.0;
        Vec2 centre;
        for_neighbours(s, p, w, i, density_radius(p), [&](std::size_t, Vec2 r, double r2, double wij) {
            n += wij;
            centre += wij * r;
            spread += wij * std::sqrt(r2);
        });
        q.number_density[i] = n;
        const bool lopsided = norm(centre) >= p.coupled.surface_asymmetry * spread;
        q.surface[i] = q.kind[i] != Kind::Dummy && n < threshold && lopsided;
    }
}

/// A direct solve of a near-singular system can return a solution that does not satisfy it:
/// the step fails at the row with the largest relative residual. (A closed pocket of melt,
/// whose pressure level nothing fixes, is not caught here: its level is arbitrary but its
/// velocities are not.)
void check_residual(const State& s, const Params& p, double dt, const Numbering& n,
                    const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& x,
                    const Eigen::VectorXd& b) {
    // Each row's residual against its own scale, sum_j |a_kj x_j| or its rhs.
    const Eigen::VectorXd scale = (a.cwiseAbs() * x.cwiseAbs()).cwiseMax(b.cwiseAbs());
    const Eigen::VectorXd relative =
        (a * x - b).cwiseAbs().cwiseQuotient(scale.cwiseMax(std::numeric_limits<double>::min()));
    Eigen::Index worst = 0;
    const double r_max = relative.maxCoeff(&worst);
    if (std::isfinite(r_max) && !(r_max > p.coupled.residual_tolerance)) return;
    std::size_t particle = 0;
    for (std::size_t i = 0; i < n.pressure.size(); ++i)
        if (n.pressure[i] == worst || n.velocity[i] == worst || n.velocity[i] + 1 == worst) particle = i;
    std::ostringstream o;
    o << "coupled Stokes system: relative residual " << r_max << " in the row of this "
      << "particle, above the tolerance " << p.coupled.residual_tolerance
      << " (the direct solve of a near-singular system)";
    fail(s, p, dt, failure_at(s, particle, o.str()));
}

}  // namespace

void solve_coupled(State& s, const Params& p, Workspace& w, double dt, StepReport& r) {
    auto& q = s.particles;
    update_viscosity(s, p, w);
    mark_surface(s, p, w);
    const Numbering n = number_unknowns(s, w);
    const Context c{s, p, w, n, dt, 2.0 / w.reference.density.n0,
                    4.0 / (w.reference.laplacian.lambda0 * w.reference.laplacian.n0),
                    p.coupled.tau_factor};
    System sys{{}, Eigen::VectorXd::Zero(n.size)};
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (n.velocity[i] >= 0) {
            momentum_rows(c, i, sys);
            if (q.surface[i]) surface_row(c, i, sys);
            else continuity_row(c, i, sys);
        } else if (n.pressure[i] >= 0) {
            if (p.coupled.wall_continuity && !q.surface[i] && beside_moving_fluid(c, i)) continuity_row(c, i, sys);
            else boundary_row(c, i, sys);
        }
    }
    Eigen::SparseMatrix<double> a(n.size, n.size);
    a.setFromTriplets(sys.entries.begin(), sys.entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    if (lu.info() != Eigen::Success) fail(s, p, dt, "coupled Stokes system: sparse LU failed (" + lu.lastErrorMessage() + ")");
    const Eigen::VectorXd x = lu.solve(sys.rhs);
    check_residual(s, p, dt, n, a, x, sys.rhs);
    r.pressure_unknowns = static_cast<std::size_t>(n.size);
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (n.velocity[i] >= 0) q.velocity[i] = {x[n.velocity[i]], x[n.velocity[i] + 1]};
        if (n.velocity[i] >= 0 || q.kind[i] == Kind::MovingWall) q.position[i] += dt * q.velocity[i];
        q.pressure[i] = n.pressure[i] >= 0 ? x[n.pressure[i]] : 0.0;
    }
    if (p.domain.periodic_x_m > 0.0)
        for (std::size_t i = 0; i < q.size(); ++i)
            if (n.velocity[i] >= 0) q.position[i].x = wrap_x(p.domain, q.position[i].x);
}

}  // namespace roadfuse::mps::detail
