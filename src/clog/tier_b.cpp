#include "clog/tier_b.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "clog/flow_field.hpp"
#include "core/error.hpp"

namespace roadfuse::clog {
namespace {

struct Domain {
    Profile wall;
    double z_top;      ///< top of the zone (start of the feed layer)
    double z_feed;     ///< bottom of the feed layer
    double z_exit;     ///< fibres are removed past this
    double volume;     ///< zone volume from z_top to z_exit
    double feed_volume;
};

double volume_between(const Profile& w, double z0, double z1) {
    const int n = 2000;
    double v = 0.0;
    for (int i = 0; i < n; ++i) {
        const double z = z0 + (z1 - z0) * (i + 0.5) / n;
        v += M_PI * std::pow(w.radius(z), 2) * (z1 - z0) / n;
    }
    return v;
}

Domain make_domain(const TierBConfig& c) {
    const NozzleGeometry& g = c.nozzle;
    const double len = c.fibre.length_m;
    const double r_top = std::min(g.bore_radius_m, g.outlet_radius_m + c.zone_lengths * len);
    // The zone starts where the wall (with any insert) first narrows to r_top.
    const double far = -cone_height_m(g) - 10e-3;
    const Profile full = make_profile(g, far, 0.0);
    double z_top = -cone_height_m(g);
    for (double z = far; z < 0.0; z += 1e-6) {
        if (full.radius(z) <= r_top + 1e-12) {
            z_top = z;
            break;
        }
    }
    Domain d{make_profile(g, z_top - len, 0.2 * g.outlet_radius_m), z_top, 0.0, 0.0, 0.0, 0.0};
    d.z_feed = z_top + 0.25 * len;
    d.z_exit = std::min(g.outlet_length_m, len);
    d.volume = volume_between(d.wall, z_top, d.z_exit);
    d.feed_volume = volume_between(d.wall, z_top, d.z_feed);
    return d;
}

// Angular central Gaussian orientation p ~ (s g_x, s g_y, g_z) with <p_z^2> = a_zz.
double acg_scale(double a_zz) {
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> n01;
    std::vector<Eigen::Vector3d> g(4000);
    for (auto& v : g) v = {n01(rng), n01(rng), n01(rng)};
    double lo = 1e-3, hi = 1.0;
    for (int it = 0; it < 50; ++it) {
        const double s = 0.5 * (lo + hi);
        double azz = 0.0;
        for (const auto& v : g) azz += v.z() * v.z() / (s * s * (v.x() * v.x() + v.y() * v.y()) + v.z() * v.z());
        azz /= g.size();
        (azz > a_zz ? lo : hi) = s;
    }
    return 0.5 * (lo + hi);
}

constexpr double kRateLimitedShare = 0.01;

class Simulation {
public:
    Simulation(const TierBConfig& c, std::uint64_t seed)
        : c_(c), dom_(make_domain(c)), flow_(dom_.wall, c.flow_rate_m3_s),
          model_(make_rod_model(c.fibre.length_m, c.fibre.diameter_m, c.viscosity_pa_s)),
          rng_(seed), scale_(acg_scale(c.feed_a_zz)) {
        d_ = c.fibre.diameter_m;
        v_fibre_ = M_PI * 0.25 * d_ * d_ * c.fibre.length_m;
        nominal_flux_ = c.fibre.volume_fraction * c.flow_rate_m3_s / v_fibre_;
        flush_s_ = dom_.volume / c.flow_rate_m3_s;
        run_.seed = seed;
    }
    TierBRun run();

private:
    const TierBConfig& c_;
    Domain dom_;
    CreepingFlow flow_;
    RodModel model_;
    std::mt19937_64 rng_;
    double scale_;
    double d_ = 0, v_fibre_ = 0, nominal_flux_ = 0, flush_s_ = 0;
    std::vector<Rod> rods_, built_;
    std::vector<std::pair<int, int>> pairs_;
    double t_ = 0, last_pass_t_ = 0;
    long passed_window_ = 0;
    double speed_sum_ = 0, fluid_sum_ = 0;
    long speed_n_ = 0;
    long limited_ = 0, rod_steps_ = 0;
    std::array<long, 4> hist_{};
    TierBRun run_;

    Rod random_rod(double z0, double z1);
    bool try_insert(const Rod& r);
    void fill(double z0, double z1, long target, long attempts);
    void feed();
    double kinematics(std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3d>& pdot,
                      std::vector<double>& fluid);
    void refresh_pairs();
    void remove_passed();
    void sample_statistics(const std::vector<Rod>& start, const std::vector<double>& fluid,
                           double dt);
    void step();
};

Rod Simulation::random_rod(double z0, double z1) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::normal_distribution<double> n01;
    double rmax = 0.0;
    for (double z = z0; z <= z1; z += (z1 - z0) / 20) rmax = std::max(rmax, dom_.wall.radius(z));
    for (;;) {
        const double z = z0 + (z1 - z0) * u01(rng_);
        const double rw = dom_.wall.radius(z);
        if (u01(rng_) > std::pow(rw / rmax, 2)) continue;
        const double r = (rw - 0.5 * d_) * std::sqrt(u01(rng_));
        const double phi = 2.0 * M_PI * u01(rng_);
        const Eigen::Vector3d p =
            Eigen::Vector3d(scale_ * n01(rng_), scale_ * n01(rng_), n01(rng_)).normalized();
        return {{r * std::cos(phi), r * std::sin(phi), z}, p};
    }
}

bool Simulation::try_insert(const Rod& r) {
    const double h = model_.half_segment;
    for (int k = 0; k <= 8; ++k)
        if (wall_overlap(dom_.wall, r.x + (-h + 2.0 * h * k / 8) * r.p, model_.radius).depth > 0)
            return false;
    const double reach = 2.0 * h + d_ * (1.0 + c_.contacts.margin);
    std::vector<int> near;
    for (int j = 0; j < static_cast<int>(rods_.size()); ++j) {
        if ((rods_[j].x - r.x).squaredNorm() > reach * reach) continue;
        const double dist = closest_points(r, h, rods_[j], h).distance;
        if (dist < d_) return false;
        if (dist < d_ * (1.0 + c_.contacts.margin)) near.push_back(j);
    }
    const int i = static_cast<int>(rods_.size());
    for (int j : near) pairs_.emplace_back(j, i);
    rods_.push_back(r);
    built_.push_back(r);
    return true;
}

void Simulation::fill(double z0, double z1, long target, long attempts) {
    long placed = 0;
    for (long a = 0; a < attempts && placed < target; ++a) placed += try_insert(random_rod(z0, z1));
}

void Simulation::feed() {
    long in_layer = 0;
    for (const auto& r : rods_) in_layer += (r.x.z() >= dom_.z_top && r.x.z() < dom_.z_feed);
    const long target =
        std::lround(c_.fibre.volume_fraction * dom_.feed_volume / v_fibre_) - in_layer;
    if (target > 0) fill(dom_.z_top, dom_.z_feed, target, 4 * target);
}

// Flow velocity and Jeffery rotation of every rod. The time step keeps the fastest rod point
// (centre speed + half-length x rotation rate) of all but the fastest `kRateLimitedShare` of the
// rods below step_fraction x d; those few (rods sweeping round the outlet lip) are rate-limited
// for this step, counted in rate_limited_share.
double Simulation::kinematics(std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3d>& pdot,
                              std::vector<double>& fluid) {
    const std::size_t n = rods_.size();
    v.resize(n);
    pdot.resize(n);
    fluid.resize(n);
    std::vector<double> speed(n);
    for (std::size_t i = 0; i < n; ++i) {
        const FlowSample s = flow_.sample(rods_[i].x);
        v[i] = s.u;
        pdot[i] = jeffery_rate(s.grad, rods_[i].p, model_.bretherton);
        fluid[i] = s.u.norm();
        speed[i] = fluid[i] + model_.half_segment * pdot[i].norm();
    }
    if (n == 0) return 1e-12;
    std::vector<double> sorted = speed;
    const std::size_t k = std::min(n - 1, static_cast<std::size_t>((1.0 - kRateLimitedShare) * n));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    const double limit = std::max(sorted[k], 1e-12);
    for (std::size_t i = 0; i < n; ++i) {
        if (speed[i] <= limit) continue;
        v[i] *= limit / speed[i];
        pdot[i] *= limit / speed[i];
        ++limited_;
    }
    rod_steps_ += static_cast<long>(n);
    return limit;
}

void Simulation::refresh_pairs() {
    const double margin = c_.contacts.margin * d_;
    std::vector<int> moved;
    std::vector<char> is_moved(rods_.size(), 0);
    for (std::size_t i = 0; i < rods_.size(); ++i) {
        const double disp = (rods_[i].x - built_[i].x).norm() +
                            model_.half_segment * (rods_[i].p - built_[i].p).norm();
        if (disp > 0.25 * margin) {
            moved.push_back(static_cast<int>(i));
            is_moved[i] = 1;
            built_[i] = rods_[i];
        }
    }
    if (moved.empty()) return;
    std::erase_if(pairs_, [&](const auto& q) { return is_moved[q.first] || is_moved[q.second]; });
    const auto fresh = candidate_pairs(rods_, model_, margin, moved);
    pairs_.insert(pairs_.end(), fresh.begin(), fresh.end());
}

void Simulation::remove_passed() {
    std::vector<int> map(rods_.size(), -1);
    int k = 0;
    for (std::size_t i = 0; i < rods_.size(); ++i) {
        const double top = rods_[i].x.z() - model_.half_segment * std::abs(rods_[i].p.z());
        if (top > model_.radius || rods_[i].x.z() > dom_.z_exit) {
            ++run_.fibres_passed;
            last_pass_t_ = t_;
            if (t_ >= c_.warmup_flushes * flush_s_) ++passed_window_;
            continue;
        }
        map[i] = k;
        rods_[k] = rods_[i];
        built_[k] = built_[i];
        ++k;
    }
    if (k == static_cast<int>(rods_.size())) return;
    rods_.resize(k);
    built_.resize(k);
    std::erase_if(pairs_, [&](const auto& q) { return map[q.first] < 0 || map[q.second] < 0; });
    for (auto& q : pairs_) q = {map[q.first], map[q.second]};
}

void Simulation::sample_statistics(const std::vector<Rod>& start,
                                   const std::vector<double>& fluid, double dt) {
    if (t_ < c_.warmup_flushes * flush_s_) return;
    for (std::size_t i = 0; i < rods_.size(); ++i) {
        const double z = rods_[i].x.z();
        if (z < dom_.z_feed || z > dom_.z_exit) continue;
        speed_sum_ += (rods_[i].x - start[i].x).norm() / dt;
        fluid_sum_ += fluid[i];
        ++speed_n_;
        if (z > 0.0 || run_.steps % 10) continue;
        const double deg = std::acos(std::min(1.0, std::abs(rods_[i].p.z()))) * 180.0 / M_PI;
        ++hist_[deg < 15 ? 0 : deg < 30 ? 1 : deg < 45 ? 2 : 3];
    }
}

void Simulation::step() {
    std::vector<Eigen::Vector3d> v, pdot;
    std::vector<double> fluid;
    const double fastest = kinematics(v, pdot, fluid);          // 1. flow at every rod
    const double dt = c_.step_fraction * d_ / std::max(fastest, 1e-12);  // 2. time step
    const std::vector<Rod> start = rods_;
    for (std::size_t i = 0; i < rods_.size(); ++i) {            // 3. advect and rotate
        rods_[i].x += v[i] * dt;
        rods_[i].p = (rods_[i].p + pdot[i] * dt).normalized();
    }
    refresh_pairs();                                            // 4. candidate contacts
    const ProjectionStats ps =                                  // 5. hard frictional contacts
        project_contacts(rods_, start, pairs_, model_, dom_.wall, c_.contacts);
    run_.max_overlap_rel = std::max(run_.max_overlap_rel, ps.max_overlap / d_);
    t_ += dt;
    ++run_.steps;
    for (std::size_t i = 0; i < rods_.size(); ++i) {            // 6. sanity
        if (!rods_[i].x.allFinite() || !rods_[i].p.allFinite()) {
            std::ostringstream s;
            s << "tier B: fibre " << i << " not finite at step " << run_.steps << ", t = " << t_
              << " s (seed " << run_.seed << ", L " << c_.fibre.length_m * 1e3 << " mm, V_f "
              << c_.fibre.volume_fraction << "); rerun with --seeds 1 and these values";
            throw NumericalError(s.str());
        }
    }
    sample_statistics(start, fluid, dt);                        // 7. statistics
    remove_passed();                                            // 8. outflow
    feed();                                                     // 9. inflow
    run_.peak_fibres = std::max(run_.peak_fibres, static_cast<int>(rods_.size()));
}

TierBRun Simulation::run() {
    const auto t0 = std::chrono::steady_clock::now();
    const long target = std::lround(c_.fibre.volume_fraction * dom_.volume / v_fibre_);
    fill(dom_.z_top, dom_.z_exit, target, 3 * target);
    const double t_end = c_.flushes * flush_s_;
    const double warm = c_.warmup_flushes * flush_s_;
    while (t_ < t_end && run_.steps < c_.max_steps) {
        step();
        if (t_ > warm + 0.5 * flush_s_ && t_ - std::max(last_pass_t_, warm) > 0.5 * flush_s_) {
            run_.clogged = true;  // nothing passed for half a zone volume: blocked
            break;
        }
    }
    const double window = std::max(t_ - warm, 1e-12);
    run_.simulated_s = t_;
    run_.outflow_ratio = passed_window_ / (nominal_flux_ * window);
    run_.clogged = run_.clogged || run_.outflow_ratio < 0.25;
    run_.mean_fibre_speed_m_s = speed_n_ ? speed_sum_ / speed_n_ : 0.0;
    run_.velocity_ratio = fluid_sum_ > 0 ? speed_sum_ / fluid_sum_ : 0.0;
    const double total = static_cast<double>(hist_[0] + hist_[1] + hist_[2] + hist_[3]);
    for (int k = 0; k < 4; ++k) run_.orientation[k] = total > 0 ? hist_[k] / total : 0.0;
    run_.rate_limited_share = rod_steps_ ? static_cast<double>(limited_) / rod_steps_ : 0.0;
    run_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return run_;
}

}  // namespace

Verdict verdict_from_outflow(double outflow_ratio) {
    if (outflow_ratio >= 0.75) return Verdict::flow;
    return outflow_ratio < 0.25 ? Verdict::clog : Verdict::partial;
}

TierBRun run_tier_b_seed(const TierBConfig& c, std::uint64_t seed) {
    validate(c.fibre);
    validate(c.nozzle);
    Simulation sim(c, seed);
    return sim.run();
}

TierBResult run_tier_b(const TierBConfig& c) {
    TierBResult r;
    for (int k = 0; k < c.seeds; ++k) r.runs.push_back(run_tier_b_seed(c, c.seed + k));
    const double n = static_cast<double>(r.runs.size());
    for (const auto& run : r.runs) {
        r.outflow_ratio += run.outflow_ratio / n;
        r.velocity_ratio += run.velocity_ratio / n;
        r.mean_fibre_speed_m_s += run.mean_fibre_speed_m_s / n;
        r.fibres_passed += run.fibres_passed;
        r.clogged_runs += run.clogged;
        r.steps += run.steps;
        r.fibres = std::max(r.fibres, run.peak_fibres);
        r.wall_s += run.wall_s;
        r.max_overlap_rel = std::max(r.max_overlap_rel, run.max_overlap_rel);
        r.rate_limited_share = std::max(r.rate_limited_share, run.rate_limited_share);
        for (int b = 0; b < 4; ++b) r.orientation[b] += run.orientation[b] / n;
    }
    r.verdict = verdict_from_outflow(r.outflow_ratio);
    r.hazard = r.fibres_passed > 0 ? r.clogged_runs / static_cast<double>(r.fibres_passed) : 0.0;
    const double bore_speed =
        c.flow_rate_m3_s / (M_PI * c.nozzle.bore_radius_m * c.nozzle.bore_radius_m);
    r.paper_criterion_clog = r.mean_fibre_speed_m_s < (0.5 / 1.2) * bore_speed;
    return r;
}

}  // namespace roadfuse::clog
