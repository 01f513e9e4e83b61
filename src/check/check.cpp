#include "check/check.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>
#include <exception>
#include <mutex>
#include <thread>

#include "calibration/calibration.hpp"
#include "check/cache.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "geometry/road_model.hpp"
#include "planning/mps_model.hpp"
#include "scenes/bed_contact.hpp"

namespace roadfuse::check {
namespace {

using geometry::GapState;

nlohmann::json prediction_to_json(const Prediction& p) {
    return {{"state", geometry::to_string(p.state)},
            {"void_fraction", p.void_fraction},
            {"bottom_gap_m", p.bottom_gap_m},
            {"top_gap_m", p.top_gap_m},
            {"neck_m", p.neck_m},
            {"critical_spacing_m", p.critical_spacing_m},
            {"full_fusion_spacing_m", p.full_fusion_spacing_m},
            {"undecided", p.undecided},
            {"assessed", p.assessed},
            {"note", p.note},
            {"model", p.model}};
}

std::optional<Prediction> prediction_from_json(const nlohmann::json& j) {
    try {
        Prediction p;
        const std::string s = j.at("state").get<std::string>();
        if (s == "fused") p.state = GapState::fused;
        else if (s == "partial") p.state = GapState::partial;
        else if (s == "separated") p.state = GapState::separated;
        else return std::nullopt;
        p.void_fraction = j.at("void_fraction").get<double>();
        p.bottom_gap_m = j.at("bottom_gap_m").get<double>();
        p.top_gap_m = j.at("top_gap_m").get<double>();
        p.neck_m = j.at("neck_m").get<double>();
        p.critical_spacing_m = j.at("critical_spacing_m").get<double>();
        p.full_fusion_spacing_m = j.at("full_fusion_spacing_m").get<double>();
        p.undecided = j.at("undecided").get<bool>();
        p.model = j.at("model").get<std::string>();
        p.assessed = j.at("assessed").get<bool>();
        p.note = j.at("note").get<std::string>();
        return p;
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;
    }
}

// Flow ratio applied to a pair's commanded areas.
double pair_flow_ratio(const gcode::Pair& p, const CheckOptions& o,
                       const std::optional<calibration::Calibration>& cal) {
    if (o.flow_ratio) return *o.flow_ratio;
    if (cal) return calibration::flow_ratio_at(*cal, 0.5 * (p.area_m2[0] + p.area_m2[1]) * p.speed_m_s[1]);
    return 1.0;
}

bool feature_selected(const gcode::Analysis& a, const gcode::Pair& p, const CheckOptions& o) {
    if (o.features.empty()) return true;
    for (auto f : p.features) {
        const auto& info = a.features.at(f);
        const std::string kind(gcode::kind_name(info.kind));
        for (const auto& want : o.features)
            if (want == kind || want == info.name) return true;
    }
    return false;
}

std::string cache_key(const ConditionClass& c, const std::string& material, const CheckOptions& o) {
    // The class evaluates at its members' mean: the key holds those values too, so a cached
    // prediction is reused exactly where it was computed.
    const Conditions& m = c.conditions;
    std::ostringstream s;
    s.precision(9);
    s << "roadfuse " << kVersion << "|" << c.key << "|at " << m.layer_height_m << ","
      << m.spacing_m << "," << m.area_first_m2 << "," << m.area_second_m2 << "," << m.speed_m_s
      << "," << m.delay_s << "|material " << material << "|fidelity "
      << o.fidelity << "|band " << o.undecided_band_m << "|void " << o.void_tolerance;
    // The pair scenes' physics (particle fidelities): a cached result of other physics is stale.
    const planning::PairProcess p;
    const scenes::BedContact hc = scenes::bed_contact_in_effect(p.bed_contact_w_m2_k, p.bed_surface);
    s << "|surface tension " << p.surface_tension << "|bed contact "
      << (hc.w_m2_k ? *hc.w_m2_k : 0.0) << "|coupled stokes " << o.coupled_stokes;
    return s.str();
}

}  // namespace

geometry::RoadSection class_road(const Conditions& c) {
    return {c.layer_height_m, 0.5 * (c.area_first_m2 + c.area_second_m2)};
}

ScreenPoint screen_point(const geometry::RoadSection& road, double spacing_m) {
    const geometry::GapTolerances tol;
    const geometry::JointFill j = geometry::geometric_joint(road, spacing_m);
    ScreenPoint p;
    p.state = geometry::geometric_state(road, spacing_m, tol);
    p.gap_m = p.state == GapState::separated ? road.height_m : j.gap_m;
    p.void_fraction = std::max(0.0, 1.0 - road.area_m2 / (spacing_m * road.height_m));
    return p;
}

namespace {

// Largest spacing in (lo, hi) at which `ok` holds, to 0.1 um, given that it holds at lo, fails
// at hi and only worsens with spacing.
template <class Pred>
double largest_spacing(double lo, double hi, Pred ok) {
    for (int i = 0; i < 60 && hi - lo > 1e-7; ++i) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid) ? lo : hi) = mid;
    }
    return lo;
}

}  // namespace

Prediction geometric_prediction(const Conditions& c, const CheckOptions& o) {
    const geometry::RoadSection road = class_road(c);
    const double width = geometry::road_width_m(road);  // throws for an impossible road
    Prediction p;
    p.model = "geometric";
    const double lo = 1e-3 * width, hi = 4.0 * width;
    p.critical_spacing_m = largest_spacing(
        lo, hi, [&](double s) { return screen_point(road, s).state != GapState::separated; });
    p.full_fusion_spacing_m = largest_spacing(lo, hi, [&](double s) {
        const ScreenPoint q = screen_point(road, s);
        return q.state == GapState::fused && q.void_fraction <= o.void_tolerance;
    });
    if (c.spacing_m > 0.0) {
        const ScreenPoint q = screen_point(road, c.spacing_m);
        p.state = q.state;
        p.void_fraction = q.void_fraction;
        p.bottom_gap_m = p.top_gap_m = q.gap_m;
    } else {
        p.state = GapState::fused;  // roads on top of each other: nothing to open
    }
    p.undecided = std::abs(c.spacing_m - p.critical_spacing_m) < o.undecided_band_m ||
                  std::abs(c.spacing_m - p.full_fusion_spacing_m) < o.undecided_band_m;
    return p;
}

namespace {

std::vector<Conditions> pair_conditions(const gcode::Analysis& a, const CheckOptions& o,
                                        std::vector<std::uint32_t>& checked) {
    std::optional<calibration::Calibration> cal;
    if (!o.calibration_file.empty()) cal = calibration::load_calibration(o.calibration_file);
    if (o.flow_ratio && (!std::isfinite(*o.flow_ratio) || *o.flow_ratio <= 0.0)) {
        throw InputError("--flow-ratio " + std::to_string(*o.flow_ratio) + ": must be positive");
    }
    int first_material_layer = -1;
    for (const auto& l : a.layers) {
        if (l.end_road > l.first_road && !l.before_first_tag) {
            first_material_layer = l.index;
            break;
        }
    }
    std::vector<Conditions> out;
    for (std::uint32_t i = 0; i < a.pairs.size(); ++i) {
        const gcode::Pair& p = a.pairs[i];
        if (!feature_selected(a, p, o)) continue;
        const double ratio = pair_flow_ratio(p, o, cal);
        Conditions c;
        c.layer_height_m = p.layer_height_m;
        c.spacing_m = p.spacing_m;
        c.area_first_m2 = p.area_m2[0] * ratio;
        c.area_second_m2 = p.area_m2[1] * ratio;
        c.speed_m_s = p.speed_m_s[1];
        c.delay_s = p.delay_s;
        c.on_bed = p.layer <= first_material_layer;
        if (!(c.layer_height_m > 0) || !(c.area_first_m2 > 0) || !(c.area_second_m2 > 0)) continue;
        out.push_back(c);
        checked.push_back(i);
    }
    return out;
}

// Runs job(i) for i in [0, n) on `threads` workers (all cores when 0).
// The first exception a job throws is rethrown on the calling thread after all have joined.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& job) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&] {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                job(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next = n;
            }
        }
    };
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int workers = std::min<int>(threads > 0 ? threads : hw, static_cast<int>(n));
    std::vector<std::thread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

// Phase 1: cache look-ups and the geometric screen. Phase 2: the particle model for the
// undecided classes (or all, with simulate_all), the first max_simulations in class order, so
// that which classes are simulated does not depend on thread timing.
void evaluate_classes(CheckResult& r, const CheckOptions& o, const ResultCache& cache,
                      const std::string& material) {
    std::vector<std::string> keys(r.classes.size());
    parallel_for(r.classes.size(), o.threads, [&](std::size_t i) {
        ClassResult& c = r.classes[i];
        keys[i] = cache_key(c.cls, material, o);
        nlohmann::json stored;
        if (cache.load(keys[i], stored) == Lookup::Hit) {
            if (auto p = prediction_from_json(stored)) {
                c.prediction = *p;
                c.cache_hit = true;
                return;
            }
        }
        try {
            c.prediction = geometric_prediction(c.cls.conditions, o);
        } catch (const InputError& e) {  // a road the model cannot describe: not assessed
            c.prediction = Prediction{};
            c.prediction.assessed = false;
            c.prediction.model = "geometric";
            c.prediction.note = e.message();
        }
    });
    std::vector<std::size_t> to_simulate;
    const bool particles = o.fidelity != "geometric";
    for (std::size_t i = 0; i < r.classes.size(); ++i) {
        const ClassResult& c = r.classes[i];
        if (c.cache_hit || !particles || !c.prediction.assessed ||
            !(c.prediction.undecided || o.simulate_all))
            continue;
        if (o.max_simulations && static_cast<int>(to_simulate.size()) >= *o.max_simulations) {
            ++r.undecided_left_to_geometric;
            continue;
        }
        to_simulate.push_back(i);
    }
    parallel_for(to_simulate.size(), o.threads, [&](std::size_t k) {
        ClassResult& c = r.classes[to_simulate[k]];
        const bool undecided = c.prediction.undecided;
        try {
            c.prediction = o.particle_model(c.cls.conditions);
            c.prediction.undecided = undecided;
            c.simulated = true;
        } catch (const NumericalError& e) {  // keep the screen's answer, say why
            c.simulation_error = e.what();
            c.prediction.model = "geometric (simulation failed)";
        } catch (const InputError& e) {  // a scene the deposition model refuses
            c.simulation_error = e.what();
            c.prediction.model = "geometric (simulation refused)";
        }
    });
    for (std::size_t i : to_simulate) {
        if (r.classes[i].simulated) ++r.simulated_classes;
        else ++r.simulation_failures;
    }
    for (std::size_t i = 0; i < r.classes.size(); ++i) {
        if (r.classes[i].cache_hit) continue;
        // A class capped away from the particle model is not stored under the particle
        // fidelity's key: a later run without the cap simulates it.
        const bool capped = particles && !r.classes[i].simulated &&
                            (r.classes[i].prediction.undecided || o.simulate_all);  // or failed
        if (!capped) cache.store(keys[i], prediction_to_json(r.classes[i].prediction));
    }
}

}  // namespace

CheckResult run_check(gcode::Analysis analysis, const std::string& material_key,
                      const CheckOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    if (o.fidelity != "geometric" && !o.particle_model) {
        throw InputError("--fidelity " + o.fidelity +
                         ": the particle (MPS) deposition model is not available in this build; "
                         "use --fidelity geometric");
    }
    CheckResult r;
    r.pair_conditions = pair_conditions(analysis, o, r.checked_pairs);
    const auto classes = group_pairs(r.pair_conditions, o.tolerances);
    r.pair_class.assign(r.pair_conditions.size(), 0);
    for (std::uint32_t k = 0; k < classes.size(); ++k) {
        for (auto i : classes[k].pairs) r.pair_class[i] = k;
        r.classes.push_back({classes[k], {}, false, false, {}, 0.0});
    }
    const ResultCache cache(o.cache_dir);
    evaluate_classes(r, o, cache, material_key);
    for (auto& c : r.classes) {
        if (c.cache_hit) ++r.cache_hits;
        c.recommended_spacing_m = std::max(0.0, c.prediction.full_fusion_spacing_m - o.margin_m);
    }
    r.analysis = std::move(analysis);
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

GapState worst_state(const CheckResult& r) {
    GapState worst = GapState::fused;
    for (std::size_t i = 0; i < r.pair_class.size(); ++i) {
        const Prediction& p = r.classes[r.pair_class[i]].prediction;
        if (!p.assessed) continue;
        const GapState s = p.state;
        if (static_cast<int>(s) > static_cast<int>(worst)) worst = s;
    }
    return worst;
}

}  // namespace roadfuse::check
