#include "planning/mps_model.hpp"

#include <cmath>
#include <algorithm>
#include <mutex>
#include <sstream>

#include "core/error.hpp"

#include "scenes/measure.hpp"
#include "scenes/run.hpp"
#include "scenes/simulate.hpp"

namespace roadfuse::planning {
namespace {

/// The `roadfuse simulate` command that reruns the pair of `s` at `spacing_m`.
/// The first road of the pair after its deposition and the delay, computed once.
struct SharedFirstRoad {
    scenes::SceneSpec spec;
    std::shared_ptr<MpsRunCount> count;
    std::once_flag once;
    mps::State cooled;
    std::vector<double> corrections;  ///< Eq. 19's calibration, shared by every pair run
    std::mutex count_mutex;

    void add(const scenes::RunStats& s, std::size_t particles) {
        if (!count) return;
        const std::lock_guard<std::mutex> lock(count_mutex);
        ++count->runs;
        count->steps += s.steps;
        count->wall_s += s.wall_s;
        count->particles = std::max(count->particles, static_cast<long>(particles));
    }

    const mps::State& first_road(double spacing_m) {
        std::call_once(once, [this, spacing_m] {
            try {
                scenes::SceneSpec f = spec;
                if (f.surface_tension && f.surface_corrections.empty())
                    f.surface_corrections = scenes::surface_tension_corrections(f);
                corrections = f.surface_corrections;
                scenes::FirstRoadRun first = scenes::lay_first_road(f);
                add(first.run, 0);
                cooled = std::move(first.scene.state);
            } catch (const NumericalError& e) {
                throw NumericalError("rerun: " + rerun_command(spec, spacing_m) + ": " + e.what());
            }
        });
        return cooled;
    }

    geometry::GapMetrics at(double spacing_m) {
        scenes::SceneSpec s = spec;
        s.spacing_m = spacing_m;
        scenes::validate_spec(s);
        const mps::State& first = first_road(spacing_m);
        s.surface_corrections = corrections;
        try {
            const scenes::SecondRoadRun second = scenes::lay_second_road(s, first);
            add(second.run, second.scene.state.particles.size());
            return scenes::measure_pair_gap(second.scene, scenes::measure_shape(second.scene));
        } catch (const NumericalError& e) {
            throw NumericalError("rerun: " + rerun_command(s, spacing_m) + ": " + e.what());
        }
    }
};

/// Largest spacing in [lo, hi] where `holds` is true, assuming it holds below and fails above.
template <class Pred>
double boundary(double lo, double hi, Pred holds) {
    if (!holds(lo)) return lo;
    if (holds(hi)) return hi;
    for (int k = 0; k < 40 && hi - lo > 1e-9; ++k) {
        const double mid = 0.5 * (lo + hi);
        (holds(mid) ? lo : hi) = mid;
    }
    return lo;
}

struct Thresholds {
    double critical_m;
    double full_fusion_m;
};

Thresholds geometric_thresholds(const StateModel& geo, double height_m, double width_m) {
    const double lo = 1e-3 * width_m, hi = 4.0 * width_m;
    return {boundary(lo, hi, [&](double s) { return geo(s, height_m) != geometry::GapState::separated; }),
            boundary(lo, hi, [&](double s) { return geo(s, height_m) == geometry::GapState::fused; })};
}

}  // namespace

std::string rerun_command(const scenes::SceneSpec& s, double spacing_m) {
    std::ostringstream o;
    o.precision(10);  // the search's own spacing, not a neighbour of it
    o << "roadfuse simulate --height " << s.height_m * 1e3 << " --area " << s.area_m2 * 1e6
      << " --first-area " << scenes::first_area(s) * 1e6 << " --speed " << s.speed_m_s * 1e3
      << " --spacing " << spacing_m * 1e3 << " --delay " << s.delay_s << " --nozzle-diameter "
      << s.hole_diameter_m * 1e3 << " --substrate "
      << (s.substrate == scenes::Substrate::bed ? "bed" : "layer") << " --material "
      << s.material.name << " --fidelity " << s.fidelity.name;
    if (!s.surface_tension) o << " --no-surface-tension";
    if (s.coupled_stokes) o << " --coupled-stokes";
    if (s.bed_contact_w_m2_k) {
        o << " --bed-contact ";
        if (std::isinf(*s.bed_contact_w_m2_k)) o << "perfect";
        else o << *s.bed_contact_w_m2_k;
    }
    if (s.bed_surface) o << " --bed-surface " << s.bed_surface->file;
    return o.str();
}

double interpolated_threshold(const std::vector<Evaluation>& evaluations, double fallback_m,
                              const std::function<bool(const geometry::GapMetrics&)>& holds) {
    double good = -1.0;
    for (const Evaluation& e : evaluations)
        if (holds(e.gap)) good = std::max(good, e.spacing_m);
    if (good < 0.0) return fallback_m;
    for (const Evaluation& e : evaluations)  // ascending: the first failing one above
        if (e.spacing_m > good && !holds(e.gap)) return 0.5 * (good + e.spacing_m);
    return good;
}

scenes::SceneSpec pair_scene_spec(const geometry::RoadSection& road, const PairProcess& p,
                                  const materials::Material& m, const std::string& fidelity) {
    scenes::SceneSpec s;
    s.height_m = road.height_m;
    s.area_m2 = road.area_m2;
    s.speed_m_s = p.speed_m_s;
    s.delay_s = p.delay_s;
    if (p.first_area_m2 > 0.0) s.first_area_m2 = p.first_area_m2;
    s.hole_diameter_m = p.hole_diameter_m;
    s.material = m;
    s.substrate = p.on_bed ? scenes::Substrate::bed : scenes::Substrate::layer;
    s.surface_tension = p.surface_tension;
    s.coupled_stokes = p.coupled_stokes;
    s.bed_contact_w_m2_k = p.bed_contact_w_m2_k;
    s.bed_surface = p.bed_surface;
    s.fidelity = scenes::fidelity_from_name(fidelity);
    return scenes::with_material_defaults(s);
}

CrossSectionModel mps_cross_section_model(const scenes::SceneSpec& spec,
                                          std::shared_ptr<MpsRunCount> count) {
    auto shared = std::make_shared<SharedFirstRoad>();
    shared->spec = spec;
    shared->count = std::move(count);
    return [shared](double spacing_m) { return shared->at(spacing_m); };
}

PairSection mps_pair_section(scenes::SceneSpec spec, double spacing_m) {
    spec.spacing_m = spacing_m;
    const scenes::SimulationResult r = scenes::simulate(spec);
    const scenes::Scene& sc = r.scene;
    return {r.shape.region,
            geometry::PairFrame{sc.first_centre_x_m, sc.nozzle.centre_x_m, sc.substrate_y_m,
                                sc.nozzle.face_y_m},
            r.gap.value_or(geometry::GapMetrics{})};
}

namespace {

Thresholds mps_thresholds(const SpacingSearch& mps) {
    const auto joined = [](const geometry::GapMetrics& g) { return g.state != geometry::GapState::separated; };
    const auto fused = [](const geometry::GapMetrics& g) { return g.state == geometry::GapState::fused; };
    return {interpolated_threshold(mps.evaluations, mps.critical_spacing_m, joined),
            interpolated_threshold(mps.evaluations, mps.full_fusion_spacing_m, fused)};
}

}  // namespace

StateModel mps_state_surrogate(const geometry::RoadSection& road, const SpacingSearch& mps) {
    const StateModel geo = geometric_state_model(road);
    const double w0 = geometry::road_width_m(road);
    const Thresholds g0 = geometric_thresholds(geo, road.height_m, w0);
    const Thresholds m0 = mps_thresholds(mps);
    const double scale_c = m0.critical_m / g0.critical_m;
    const double scale_f = g0.full_fusion_m > 0.0 ? m0.full_fusion_m / g0.full_fusion_m : 1.0;
    return [geo, w0, scale_c, scale_f](double s, double h) {
        const Thresholds g = geometric_thresholds(geo, h, w0);
        if (s <= g.full_fusion_m * scale_f) return geometry::GapState::fused;
        if (s <= g.critical_m * scale_c) return geometry::GapState::partial;
        return geometry::GapState::separated;
    };
}

}  // namespace roadfuse::planning
