// `roadfuse simulate`: one road, or a road pair, laid by the 2D moving nozzle (method paper
// Sec. 3-5) and simulated with MPS; prints or writes the summary and the output files.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/bed_options.hpp"
#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "materials/material_file.hpp"
#include "scenes/nozzle.hpp"
#include "scenes/output.hpp"
#include "scenes/simulate.hpp"

namespace roadfuse::cli {
namespace {

struct SimulateOptions {
    std::optional<double> height_mm;
    std::optional<double> area_mm2;
    std::optional<double> ejection_mm_s;
    std::optional<double> speed_mm_s;
    std::optional<double> spacing_mm;
    std::optional<double> first_area_mm2;
    double delay_s = 1.0;
    std::string first_road = "full";
    std::string material = "onyx";
    std::string fidelity = "coarse";
    std::optional<double> particle_spacing_um;
    std::string nozzle_model = "section";
    std::string physics = "full";
    bool surface_tension = true;
    bool coupled_stokes = false;
    double nozzle_diameter_mm = 0.4;
    double face_ratio = 2.4;
    std::optional<double> nozzle_temp_c;
    std::optional<double> bed_temp_c;
    std::optional<double> ambient_temp_c;
    std::optional<double> heat_loss;
    std::optional<std::string> bed_contact;
    std::string bed_surface = "none";
    std::string substrate = "bed";
    std::optional<double> substrate_temp_c;
    std::optional<double> substrate_thickness_mm;
    double viscosity_factor = 1.0;
    double time_limit_s = 0.0;
    long max_steps = 200000;
    std::string out;
    int frames = 20;
    std::vector<double> snapshot_times_s;
    double silhouette_mm_per_px = 0.002;
    bool json = false;
};

[[noreturn]] void bad(const std::string& option, const std::string& value, const std::string& why) {
    throw InputError({"", std::nullopt, option}, option + " " + value + ": " + why);
}

double finite(const std::optional<double>& v, const char* option) {
    if (!v) bad(option, "", "is required");
    if (!std::isfinite(*v)) bad(option, std::to_string(*v), "must be a finite number");
    return *v;
}

scenes::SceneSpec make_spec(const SimulateOptions& o) {
    scenes::SceneSpec s;
    s.material = materials::load_material(o.material);
    s.fidelity = scenes::fidelity_from_name(o.fidelity);
    if (o.particle_spacing_um) {
        s.fidelity.spacing_m = checked_positive(*o.particle_spacing_um, "--particle-spacing") * 1e-6;
        s.fidelity.name = "custom";
    }
    s.height_m = finite(o.height_mm, "--height") * 1e-3;
    s.speed_m_s = finite(o.speed_mm_s, "--speed") * 1e-3;
    s.hole_diameter_m = checked_positive(o.nozzle_diameter_mm, "--nozzle-diameter") * 1e-3;
    if (o.area_mm2 && o.ejection_mm_s) bad("--area", "", "give --area or --ejection-speed, not both");
    if (o.area_mm2) s.area_m2 = finite(o.area_mm2, "--area") * 1e-6;
    else if (o.ejection_mm_s)
        s.area_m2 = scenes::area_from_ejection_speed(
            checked_positive(*o.ejection_mm_s, "--ejection-speed") * 1e-3, s.hole_diameter_m,
            checked_positive(s.speed_m_s, "--speed"));
    else bad("--area", "", "--area or --ejection-speed is required");
    if (o.spacing_mm) s.spacing_m = finite(o.spacing_mm, "--spacing") * 1e-3;
    if (o.first_area_mm2) s.first_area_m2 = finite(o.first_area_mm2, "--first-area") * 1e-6;
    s.delay_s = o.delay_s;
    if (o.first_road != "full" && o.first_road != "half")
        bad("--first-road", o.first_road, "must be full or half");
    s.first_road = o.first_road == "half" ? scenes::FirstRoad::half : scenes::FirstRoad::full;
    if (o.nozzle_model != "section" && o.nozzle_model != "paper")
        bad("--nozzle-model", o.nozzle_model, "must be section or paper");
    s.model = o.nozzle_model == "paper" ? scenes::NozzleModel::paper : scenes::NozzleModel::section;
    if (o.physics != "flow" && o.physics != "full") bad("--physics", o.physics, "must be flow or full");
    s.physics = o.physics == "flow" ? scenes::Physics::flow : scenes::Physics::full;
    if (o.substrate != "bed" && o.substrate != "layer")
        bad("--substrate", o.substrate, "must be bed or layer");
    s.substrate = o.substrate == "layer" ? scenes::Substrate::layer : scenes::Substrate::bed;
    s.surface_tension = o.surface_tension;
    s.coupled_stokes = o.coupled_stokes;
    s.face_ratio = o.face_ratio;
    s.viscosity_factor = o.viscosity_factor;
    const double k = materials::kCelsiusToKelvin;
    if (o.nozzle_temp_c) s.nozzle_temperature_k = finite(o.nozzle_temp_c, "--nozzle-temp") + k;
    if (o.bed_temp_c) s.bed_temperature_k = finite(o.bed_temp_c, "--bed-temp") + k;
    if (o.ambient_temp_c) s.ambient_temperature_k = finite(o.ambient_temp_c, "--ambient-temp") + k;
    if (o.substrate_temp_c) s.substrate_temperature_k = finite(o.substrate_temp_c, "--substrate-temp") + k;
    BedChoice bed = parse_bed_options(o.bed_contact, o.bed_surface);
    s.bed_contact_w_m2_k = bed.contact_w_m2_k;
    s.bed_surface = std::move(bed.surface);
    if (o.heat_loss) s.heat_loss_w_m2_k = checked_positive(*o.heat_loss, "--heat-loss");
    if (o.substrate_thickness_mm)
        s.substrate_thickness_m = checked_positive(*o.substrate_thickness_mm, "--substrate-thickness") * 1e-3;
    s.time_limit_s = o.time_limit_s;
    s.max_steps = o.max_steps;
    s = scenes::with_material_defaults(s);
    scenes::validate_spec(s);
    if (o.frames < 0) bad("--frames", std::to_string(o.frames), "must be >= 0");
    if (!(o.silhouette_mm_per_px > 0.0))
        bad("--silhouette-mm-per-px", std::to_string(o.silhouette_mm_per_px), "must be positive");
    return s;
}

/// A progress line with ETA on stderr, when stderr is a terminal.
class Progress {
public:
    Progress(bool enabled, double end_s) : enabled_(enabled), end_s_(end_s) {}
    void update(const char* phase, double t, long steps) {
        if (!enabled_ || ++calls_ % 25 != 0) return;
        const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
        const double frac = std::min(1.0, t / end_s_);
        const double eta = frac > 0.0 ? wall * (1.0 - frac) / frac : 0.0;
        std::fprintf(stderr, "\r%s: t = %.4f s, step %ld, ETA <= %.0f s   ", phase, t, steps, eta);
    }
    void done() { if (enabled_) std::fprintf(stderr, "\r%60s\r", ""); }

private:
    using Clock = std::chrono::steady_clock;
    bool enabled_;
    double end_s_;
    long calls_ = 0;
    Clock::time_point start_ = Clock::now();
};

void print_summary(const nlohmann::json& j) {
    std::cout << "scene " << j["scene"].get<std::string>() << " at fidelity "
              << j["fidelity"].get<std::string>() << " (l0 = "
              << fixed(j["particle_spacing_mm"].get<double>() * 1e3, 1) << " um)\n";
    TextTable t({"quantity", "value"});
    for (const char* k : {"particles", "steps", "simulated_time_s", "wall_s", "final_area_mm2",
                          "expected_area_mm2", "area_error", "outline_area_mm2", "outline_area_error",
                          "width_mm", "height_mm"})
        t.add_row({k, j[k].is_number_integer() ? std::to_string(j[k].get<long>())
                                               : fixed(j[k].get<double>(), 4)});
    t.add_row({"stop_reason", j["stop_reason"].get<std::string>()});
    t.add_row({"bed_surface", j["bed_surface"].is_null() ? std::string("none (the plate)")
                                                         : j["bed_surface"]["name"].get<std::string>()});
    t.add_row({"bed_contact_w_m2_k",
               j["bed_contact_w_m2_k"].is_null()
                   ? (j["physics"] == "flow" ? std::string("- (no heat solved)")
                                             : "perfect (" + j["bed_contact_source"].get<std::string>() + ")")
                   : fixed(j["bed_contact_w_m2_k"].get<double>(), 0) + " (" +
                         j["bed_contact_source"].get<std::string>() + ")"});
    t.add_row({"surface_tension", j["surface_tension"].get<bool>() ? "yes" : "no"});
    if (j["coupled_stokes"].get<bool>()) t.add_row({"coupled_stokes", "yes (experimental)"});
    if (j.contains("gap")) {
        const auto& g = j["gap"];
        t.add_row({"gap.state", g["state"].get<std::string>()});
        for (const char* k : {"neck_mm", "bond_ratio", "bottom_gap_mm", "top_gap_mm",
                              "void_area_mm2", "void_fraction"})
            t.add_row({std::string("gap.") + k, fixed(g[k].get<double>(), 4)});
    }
    t.print(std::cout);
}

int run_simulate(const SimulateOptions& o) {
    const scenes::SceneSpec spec = make_spec(o);
    std::unique_ptr<scenes::FrameWriter> frames;
    if (!o.out.empty()) {
        scenes::OutputOptions oo;
        oo.frames = o.frames;
        oo.snapshot_times_s = o.snapshot_times_s;
        oo.end_time_s = scenes::run_limits(spec).time_limit_s;
        frames = std::make_unique<scenes::FrameWriter>(o.out, oo);
    }
    Progress progress(isatty(STDERR_FILENO) != 0, scenes::run_limits(spec).time_limit_s);
    scenes::Observers obs;
    obs.first_road = [&](const scenes::Scene& sc) {
        progress.update("first road", sc.state.time_s, sc.state.step);
    };
    obs.road = [&](const scenes::Scene& sc) {
        progress.update(spec.spacing_m ? "second road" : "road", sc.state.time_s, sc.state.step);
        if (frames) frames->observe(sc);
    };
    const scenes::SimulationResult r = scenes::simulate(spec, obs);
    progress.done();
    const nlohmann::json j = scenes::summary_json(r);
    if (frames) {
        frames->finish(r.scene);
        scenes::write_final_csv(std::filesystem::path(o.out) / "final.csv", r.scene);
        scenes::write_silhouette_png(std::filesystem::path(o.out) / "silhouette.png", r,
                                     o.silhouette_mm_per_px * 1e-3);
        write_file_atomic(std::filesystem::path(o.out) / "summary.json", j.dump(2) + "\n");
    }
    if (o.json) print_json(j);
    else print_summary(j);
    return kOk;
}

}  // namespace

void add_simulate(CLI::App& app, Runner& run) {
    auto o = std::make_shared<SimulateOptions>();
    auto* c = app.add_subcommand("simulate", "Simulate one road, or a road pair, laid by the moving nozzle (MPS)");
    c->add_option("--height", o->height_mm, "Nozzle height above the substrate (mm)");
    c->add_option("--area", o->area_mm2, "Road cross-section area (mm^2), of each road of a pair");
    c->add_option("--ejection-speed", o->ejection_mm_s, "Ejection speed v_z (mm/s); Eq. 20 gives the area");
    c->add_option("--speed", o->speed_mm_s, "Print speed v_x (mm/s)");
    c->add_option("--spacing", o->spacing_mm, "Centre-line spacing of a road pair (mm)");
    c->add_option("--first-area", o->first_area_mm2, "Area of the first road of a pair (mm^2)");
    c->add_option("--delay", o->delay_s, "Delay between the two passes (s)")->capture_default_str();
    c->add_option("--first-road", o->first_road, "full, or half (the half nearest the joint)")->capture_default_str();
    c->add_option("--material", o->material, "Bundled material name or material file")->capture_default_str();
    c->add_option("--fidelity", o->fidelity, "coarse (30 um), standard (15 um), fine (10 um), reference (7.5 um)")->capture_default_str();
    c->add_option("--particle-spacing", o->particle_spacing_um, "Particle spacing l0 (um); overrides --fidelity");
    c->add_option("--nozzle-model", o->nozzle_model, "section or paper")->capture_default_str();
    c->add_option("--physics", o->physics, "flow (isothermal) or full (heat, solidification)")->capture_default_str();
    c->add_flag("--surface-tension,!--no-surface-tension", o->surface_tension,
                "Solve surface tension (Eq. 19; default on)");
    c->add_flag("--coupled-stokes", o->coupled_stokes,
                "Experimental: solve velocity and pressure together each step (direct solve; slower)");
    c->add_option("--nozzle-diameter", o->nozzle_diameter_mm, "Nozzle hole diameter (mm)")->capture_default_str();
    c->add_option("--face-ratio", o->face_ratio, "Nozzle flat face diameter / hole diameter")->capture_default_str();
    c->add_option("--nozzle-temp", o->nozzle_temp_c, "Nozzle temperature (C; default: the material's)");
    c->add_option("--bed-temp", o->bed_temp_c, "Bed temperature (C; default: the material's)");
    c->add_option("--ambient-temp", o->ambient_temp_c, "Ambient temperature (C; default: the material's)");
    c->add_option("--bed-contact", o->bed_contact, "Road/bed thermal contact conductance, W/(m^2 K), or 'perfect' (default: the --bed-surface file's contact_conductance_w_m2_k, else an estimated 1000)");
    c->add_option("--bed-surface", o->bed_surface, "Build surface file (materials/bed-*.toml: conducting layers on the heated plate), or none (the plate's wall rows are the surface)")->capture_default_str();
    c->add_option("--heat-loss", o->heat_loss, "Heat loss coefficient at the free surface (W/(m^2 K))");
    c->add_option("--substrate", o->substrate, "bed, or layer (the previous layer on the bed)")->capture_default_str();
    c->add_option("--substrate-temp", o->substrate_temp_c, "Previous layer temperature (C; default: the bed's)");
    c->add_option("--substrate-thickness", o->substrate_thickness_mm, "Previous layer thickness (mm; default: the nozzle height)");
    c->add_option("--viscosity-factor", o->viscosity_factor, "Multiplies the material's viscosity")->capture_default_str();
    c->add_option("--time-limit", o->time_limit_s, "Simulated time limit (s; default: passage + 3 s)");
    c->add_option("--max-steps", o->max_steps, "Step limit")->capture_default_str();
    c->add_option("--out", o->out, "Directory for summary.json, final.csv, frames/, simulation.pvd and PNGs");
    c->add_option("--frames", o->frames, "VTK frames written over the run (with --out)")->capture_default_str();
    c->add_option("--snapshot-times", o->snapshot_times_s, "Times (s) of the PNG snapshots (default: mid-passage, nozzle gone, end)");
    c->add_option("--silhouette-mm-per-px", o->silhouette_mm_per_px, "Scale of silhouette.png")->capture_default_str();
    c->add_flag("--json", o->json, "Print the summary as JSON");
    c->callback([&run, o] { run = [o] { return run_simulate(*o); }; });
}

}  // namespace roadfuse::cli
