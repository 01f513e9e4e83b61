#pragma once
// `check`: predicts the gaps of every adjacent road pair of a G-code before printing.
//   1. pairs from the G-code, with the calibrated flow ratio applied to the commanded areas;
//   2. each pair's conditions (layer height, spacing, areas, speed, delay, substrate);
//   3. pairs grouped into condition classes (classes.hpp);
//   4. each class screened by the geometric model; classes it cannot decide (within a band of
//      their critical or full-fusion spacing) go to the particle model when one is given and
//      the fidelity asks for it, up to a cap;
//   5. every pair gets its class's prediction.
// Predictions are cached on disk (cache.hpp) and computed in parallel, in a deterministic order.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "check/classes.hpp"
#include "gcode/analysis.hpp"
#include "geometry/gap.hpp"
#include "geometry/road_model.hpp"

namespace roadfuse::check {

struct Prediction {
    geometry::GapState state = geometry::GapState::fused;
    double void_fraction = 0;
    double bottom_gap_m = 0;
    double top_gap_m = 0;
    double neck_m = 0;
    double critical_spacing_m = 0;     ///< largest spacing at which the roads still join
    double full_fusion_spacing_m = 0;  ///< largest spacing with no gap and little void
    bool undecided = false;            ///< the geometric screen is not conclusive here
    bool assessed = true;              ///< false: the model cannot describe these roads
    std::string note;                  ///< why not assessed
    std::string model;                 ///< "geometric" or the particle fidelity
};

/// The geometric model at one spacing, analytically (geometry::geometric_joint): the state,
/// the notch depth left open at the top and bottom of the joint, and the void in the band
/// between the centre lines, which mass conservation makes max(0, 1 - A/(s h)). It agrees with
/// the CGAL measurement of the same model (geometry::evaluate_geometric), which the tests
/// verify, and costs microseconds instead of milliseconds.
struct ScreenPoint {
    geometry::GapState state;
    double gap_m;
    double void_fraction;
};
ScreenPoint screen_point(const geometry::RoadSection& road, double spacing_m);

/// A particle model for undecided classes (absent when the build has none).
using ParticleModel = std::function<Prediction(const Conditions&)>;

struct CheckOptions {
    std::string fidelity = "geometric";       ///< geometric | coarse | standard | fine
    ClassTolerances tolerances;
    double undecided_band_m = 0.02e-3;        ///< screen band around the critical spacings
    double void_tolerance = 0.02;             ///< full fusion: void fraction within this
    std::optional<double> flow_ratio;         ///< applied to every commanded area
    std::string calibration_file;             ///< flow ratio by volumetric flow
    std::string cache_dir;                    ///< empty: no cache
    std::optional<int> max_simulations;
    bool simulate_all = false;                ///< particle model for every class, not only undecided
    /// The particle model's pair scenes solve velocity and pressure together (experimental;
    /// scenes::SceneSpec::coupled_stokes): part of the cache key and of the report's note.
    bool coupled_stokes = false;
    int threads = 0;                          ///< 0: all cores
    std::optional<double> time_limit_s;       ///< no simulation is started after this
    double margin_m = 0.011e-3;               ///< for the recommendation
    std::vector<std::string> features;        ///< feature kinds or names to check; empty: all
    ParticleModel particle_model;             ///< used when fidelity != geometric
};

struct ClassResult {
    ConditionClass cls;
    Prediction prediction;
    bool cache_hit = false;
    bool simulated = false;
    std::string simulation_error;      ///< the particle model failed: the class keeps the screen's
    double recommended_spacing_m = 0;  ///< full fusion minus the margin
};

struct CheckResult {
    gcode::Analysis analysis;
    std::vector<Conditions> pair_conditions;  ///< per pair, after the flow ratio
    std::vector<std::uint32_t> pair_class;    ///< per pair: index into classes
    std::vector<std::uint32_t> checked_pairs; ///< indices into analysis.pairs that were checked
    std::vector<ClassResult> classes;
    int simulated_classes = 0;
    int cache_hits = 0;
    int undecided_left_to_geometric = 0;     ///< by the cap or for want of a particle model
    int simulation_failures = 0;             ///< classes whose simulation failed (kept geometric)
    double wall_s = 0;
};

/// The road of a class: its layer height and the mean of the two roads' areas.
geometry::RoadSection class_road(const Conditions& c);

/// The geometric prediction of one class.
Prediction geometric_prediction(const Conditions& c, const CheckOptions& o);

/// Runs the pipeline on an analysed G-code. `material_key` names the material for the cache.
CheckResult run_check(gcode::Analysis analysis, const std::string& material_key,
                      const CheckOptions& options);

/// Worst state of the pairs checked.
geometry::GapState worst_state(const CheckResult& r);

}  // namespace roadfuse::check
