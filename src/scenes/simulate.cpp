#include "scenes/simulate.hpp"

#include <chrono>
#include <sstream>
#include <utility>

#include "core/error.hpp"

#include "core/json_output.hpp"
#include "scenes/bed_contact.hpp"
#include "scenes/nozzle.hpp"

namespace roadfuse::scenes {

RunLimits run_limits(const SceneSpec& spec) {
    RunLimits lim;
    lim.time_limit_s = spec.time_limit_s > 0.0 ? spec.time_limit_s : passage_time_s(spec) + 3.0;
    lim.max_steps = spec.max_steps;
    if (spec.surface_tension) {
        // With surface tension the melt keeps flowing after the nozzle has left (case E's
        // road on a finite bed contact: 0.17 s at 0.1-0.6 mm/s, 5200 steps at the passage's
        // cap of 3.3e-5 s at 15 um). Its own bounds then take over: Courant 0.2 (the solver's)
        // on the melt's speed, gravity, the visco-capillary bound; README, deposition scenes.
        lim.after_nozzle_dt_max_s = 1e-3;
        lim.after_nozzle_courant = 0.2;
    }
    return lim;
}

namespace {

/// Runs a scene; a numerical failure is reported with the scene's parameters to rerun.
RunStats run_named(Scene& sc, const RunLimits& lim, const StepObserver& obs, const char* what) {
    try {
        return run_scene(sc, lim, obs);
    } catch (const NumericalError& e) {
        const SceneSpec& s = sc.spec;
        std::ostringstream o;
        o << "laying the " << what << " (--height " << s.height_m * 1e3 << " --speed "
          << s.speed_m_s * 1e3 << " --ejection-speed " << sc.nozzle.ejection_m_s * 1e3
          << " --fidelity " << s.fidelity.name << " --viscosity-factor " << s.viscosity_factor
          << (s.coupled_stokes ? " --coupled-stokes" : "") << "): " << e.what();
        throw NumericalError(o.str());
    }
}

}  // namespace

FirstRoadRun lay_first_road(const SceneSpec& spec, const StepObserver& observe) {
    SceneSpec first_spec = spec;
    first_spec.spacing_m.reset();
    FirstRoadRun f{build_road_scene(first_spec, first_area(spec)), {}};
    RunLimits cool = run_limits(spec);
    cool.time_limit_s = spec.delay_s;
    cool.stop_when_done = false;
    f.run = run_named(f.scene, cool, observe, "first road");
    return f;
}

SecondRoadRun lay_second_road(const SceneSpec& spec, const mps::State& first,
                              const StepObserver& observe) {
    SecondRoadRun r{build_road_scene(spec, spec.area_m2), {}};
    add_first_road(r.scene, first, spec.first_road);
    r.run = run_named(r.scene, run_limits(spec), observe, "second road");
    return r;
}

SimulationResult simulate(const SceneSpec& given, const Observers& observe) {
    validate_spec(given);
    SceneSpec spec = given;  // a pair's two roads share one Eq. 19 calibration
    if (spec.surface_tension && spec.surface_corrections.empty())
        spec.surface_corrections = surface_tension_corrections(spec);
    SimulationResult r;
    double expected = spec.area_m2;
    if (spec.spacing_m) {
        const FirstRoadRun first = lay_first_road(spec, observe.first_road);
        r.first = first.run;
        SecondRoadRun second = lay_second_road(spec, first.scene.state, observe.road);
        r.scene = std::move(second.scene);
        r.run = second.run;
        expected += first_area(spec) * (spec.first_road == FirstRoad::half ? 0.5 : 1.0);
        r.steps += r.first->steps;
        r.wall_s += r.first->wall_s;
    } else {
        r.scene = build_road_scene(spec, spec.area_m2);
        r.run = run_named(r.scene, run_limits(spec), observe.road, "road");
    }
    r.steps += r.run.steps;
    r.wall_s += r.run.wall_s;
    r.shape = measure_shape(r.scene);
    r.expected_area_m2 = expected;
    r.area_error = (r.shape.particle_area_m2 - expected) / expected;
    r.outline_area_error = (r.shape.area_m2 - expected) / expected;
    if (spec.spacing_m) r.gap = measure_pair_gap(r.scene, r.shape);
    return r;
}

nlohmann::json summary_json(const SimulationResult& r) {
    const SceneSpec& s = r.scene.spec;
    nlohmann::json j = json_envelope();
    j["scene"] = s.spacing_m ? "pair" : "road";
    j["fidelity"] = s.fidelity.name;
    j["particle_spacing_mm"] = s.fidelity.spacing_m * 1e3;
    j["particles"] = r.scene.state.particles.size();
    j["road_particles"] = r.shape.particles;
    j["steps"] = r.steps;
    j["simulated_time_s"] = r.scene.state.time_s;
    j["wall_s"] = r.wall_s;
    j["stop_reason"] = to_string(r.run.stop);
    j["final_area_mm2"] = r.shape.particle_area_m2 * 1e6;
    j["expected_area_mm2"] = r.expected_area_m2 * 1e6;
    j["area_error"] = r.area_error;
    j["outline_area_mm2"] = r.shape.area_m2 * 1e6;
    j["outline_area_error"] = r.outline_area_error;
    j["width_mm"] = r.shape.width_m * 1e3;
    j["height_mm"] = r.shape.height_m * 1e3;
    j["nozzle_height_mm"] = s.height_m * 1e3;
    j["speed_mm_s"] = s.speed_m_s * 1e3;
    j["ejection_speed_mm_s"] = r.scene.nozzle.ejection_m_s * 1e3;
    j["nozzle_model"] = to_string(s.model);
    j["physics"] = to_string(s.physics);
    j["substrate"] = to_string(s.substrate);
    j["surface_tension"] = s.surface_tension;
    j["coupled_stokes"] = s.coupled_stokes;
    const std::optional<double> contact = bed_contact_w_m2_k(s);  // bed_contact.hpp
    if (contact) j["bed_contact_w_m2_k"] = *contact;
    else j["bed_contact_w_m2_k"] = nullptr;  // perfect contact, or no heat solved
    if (s.physics == Physics::flow) j["bed_contact_source"] = nullptr;
    else j["bed_contact_source"] = bed_contact_in_effect(s.bed_contact_w_m2_k, s.bed_surface).source;
    if (s.bed_surface) j["bed_surface"] = bed_surface_json(*s.bed_surface, s.fidelity.spacing_m);
    else j["bed_surface"] = nullptr;
    j["material"] = s.material.name;
    j["inflow_particles"] = r.scene.nozzle.emitted;
    j["inflow_target_particles"] = r.scene.nozzle.target;
    if (s.spacing_m) {
        j["spacing_mm"] = *s.spacing_m * 1e3;
        j["delay_s"] = s.delay_s;
        j["first_area_mm2"] = first_area(s) * 1e6;
        j["first_road"] = s.first_road == FirstRoad::half ? "half" : "full";
        if (r.gap) j["gap"] = geometry::gap_to_json(*r.gap);
    }
    return j;
}

}  // namespace roadfuse::scenes
