// `roadfuse recommend`: the spacing that closes the gap between two roads, in slicer terms.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "calibration/calibration.hpp"
#include "calibration/feed.hpp"
#include "cli/bed_options.hpp"
#include "cli/commands.hpp"
#include "scenes/bed_contact.hpp"
#include "cli/output.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_output.hpp"
#include "geometry/gap_figure.hpp"
#include "materials/material_file.hpp"
#include "planning/gap_png.hpp"
#include "planning/recommend.hpp"
#include "scenes/spec.hpp"
#include "scenes/road_scene.hpp"

namespace roadfuse::cli {
namespace {

struct RecommendOptions {
    std::optional<double> height_mm;
    std::optional<double> area_mm2;
    std::optional<double> width_mm;
    std::optional<double> e_per_mm;
    std::optional<double> filament_diameter_mm;
    std::optional<double> speed_mm_s;
    std::string calibration;
    std::string material = "onyx";
    std::string fidelity = "geometric";
    std::string road_shape = "stadium";
    double margin_mm = 0.011;
    double void_tolerance = 0.02;
    double resolution_mm = 0.005;
    std::optional<double> current_spacing_mm;
    double delay_s = 1.0;
    std::string substrate = "bed";
    bool surface_tension = true;
    bool coupled_stokes = false;
    std::optional<std::string> bed_contact;
    std::string bed_surface = "none";
    std::optional<double> position_error_mm;
    std::optional<double> height_error_mm;
    int samples = 4000;
    std::uint64_t seed = 1;
    std::string svg;
    std::string png;
    bool json = false;
};

double positive(const std::optional<double>& v, const char* option) {
    if (!v) throw InputError({"", std::nullopt, option}, std::string(option) + " is required");
    if (!std::isfinite(*v) || *v <= 0.0) {
        std::ostringstream s;
        s << option << " " << *v << ": must be a positive finite number";
        throw InputError({"", std::nullopt, option}, s.str());
    }
    return *v;
}

double non_negative(double v, const char* option) {
    if (!std::isfinite(v) || v < 0.0) {
        std::ostringstream s;
        s << option << " " << v << ": must be a finite number >= 0";
        throw InputError({"", std::nullopt, option}, s.str());
    }
    return v;
}

// The road's area (m^2): measured (--area) as given; commanded (--width, --e-per-mm) times
// the calibration's flow ratio at the commanded volumetric flow.
double road_area_m2(const RecommendOptions& o, double h, geometry::RoadShape shape,
                    double speed_m_s, double material_filament_m) {
    if (o.area_mm2) return positive(o.area_mm2, "--area") * 1e-6;
    double commanded = 0.0;
    if (o.width_mm) {
        commanded = geometry::road_area_m2(positive(o.width_mm, "--width") * 1e-3, h, shape);
    } else if (o.e_per_mm) {
        const double d = o.filament_diameter_mm
                             ? positive(o.filament_diameter_mm, "--filament-diameter") * 1e-3
                             : material_filament_m;
        commanded = calibration::commanded_area_m2(positive(o.e_per_mm, "--e-per-mm"), d);
    } else {
        throw InputError({"", std::nullopt, "--area"}, "one of --area, --width or --e-per-mm is required");
    }
    if (o.calibration.empty()) return commanded;
    const auto c = calibration::load_calibration(o.calibration);
    return commanded * calibration::flow_ratio_at(c, commanded * speed_m_s);
}

planning::RecommendInput make_input(const RecommendOptions& o) {
    planning::RecommendInput in;
    const double h = positive(o.height_mm, "--height") * 1e-3;
    const double speed = positive(o.speed_mm_s, "--speed") * 1e-3;
    if (o.road_shape != "stadium" && o.road_shape != "rectangle")
        throw InputError({"", std::nullopt, "--road-shape"},
                         "--road-shape " + o.road_shape + ": allowed are stadium, rectangle");
    const auto shape = o.road_shape == "stadium" ? geometry::RoadShape::stadium
                                                 : geometry::RoadShape::rectangle;
    in.material = materials::load_material(o.material);
    const double filament_m = in.material.process.filament_diameter_m;
    in.road = {h, road_area_m2(o, h, shape, speed, filament_m), shape};
    in.fidelity = planning::parse_fidelity(o.fidelity);
    if (o.substrate != "bed" && o.substrate != "layer")
        throw InputError({"", std::nullopt, "--substrate"},
                         "--substrate " + o.substrate + ": allowed are bed, layer");
    in.process.speed_m_s = speed;
    in.process.delay_s = non_negative(o.delay_s, "--delay");
    in.process.on_bed = o.substrate == "bed";
    in.process.surface_tension = o.surface_tension;
    in.process.coupled_stokes = o.coupled_stokes;
    BedChoice bed = parse_bed_options(o.bed_contact, o.bed_surface);
    in.process.bed_contact_w_m2_k = bed.contact_w_m2_k;
    in.process.bed_surface = std::move(bed.surface);
    if (o.coupled_stokes && in.fidelity == planning::Fidelity::geometric)
        throw InputError({"", std::nullopt, "--coupled-stokes"},
                         "--coupled-stokes: needs a particle fidelity (coarse, standard, fine or "
                         "reference); the geometric model solves no flow");
    if (in.fidelity != planning::Fidelity::geometric) {
        in.runs = std::make_shared<planning::MpsRunCount>();
        // the simulated outline resolves gaps to one particle spacing
        in.tolerances.particle_spacing_m =
            scenes::fidelity_from_name(planning::to_string(in.fidelity)).spacing_m;
    }
    in.margin_m = non_negative(o.margin_mm, "--margin") * 1e-3;
    in.void_tolerance = o.void_tolerance;
    in.resolution_m = positive(o.resolution_mm, "--resolution") * 1e-3;
    if (o.current_spacing_mm) in.current_spacing_m = positive(o.current_spacing_mm, "--current-spacing") * 1e-3;
    if (o.position_error_mm || o.height_error_mm) {
        planning::Uncertainty u;
        u.position_error_m = non_negative(o.position_error_mm.value_or(0.0), "--position-error") * 1e-3;
        u.height_error_m = non_negative(o.height_error_mm.value_or(0.0), "--height-error") * 1e-3;
        u.samples = o.samples;
        u.seed = o.seed;
        in.uncertainty = u;
    }
    return in;
}

nlohmann::json probability_json(const planning::GapProbability& p) {
    return {{"spacing_mm", p.spacing_m * 1e3}, {"p_gap", p.p_gap}, {"p_separated", p.p_separated}};
}

/// For MPS runs with surface tension: how their critical spacing must be read (the split
/// step's capillary creep is faster than Stokes theory, the coupled step does not resolve the
/// joint at coarse; README, MPS known shortfalls and spacing section); empty else.
std::string capillary_note(const planning::RecommendInput& in) {
    if (!in.runs || !in.process.surface_tension) return {};
    return std::string(scenes::simulated_spacing_note(in.process.coupled_stokes)) +
           " (README, spacing section, speed)";
}

/// The MPS runs and the bed and physics they were made with.
nlohmann::json simulations_json(const planning::RecommendInput& in) {
    const auto& p = in.process;
    const scenes::BedContact contact = scenes::bed_contact_in_effect(p.bed_contact_w_m2_k, p.bed_surface);
    nlohmann::json j = {{"runs", in.runs->runs}, {"steps", in.runs->steps},
                        {"wall_s", in.runs->wall_s}, {"delay_s", p.delay_s},
                        {"substrate", p.on_bed ? "bed" : "layer"},
                        {"surface_tension", p.surface_tension},
                        {"coupled_stokes", p.coupled_stokes}};
    j["bed_surface"] = nullptr;
    if (p.bed_surface) j["bed_surface"] = p.bed_surface->file;
    j["bed_contact_w_m2_k"] = nullptr;  // perfect contact
    if (contact.w_m2_k) j["bed_contact_w_m2_k"] = *contact.w_m2_k;
    j["bed_contact_source"] = contact.source;
    const std::string note = capillary_note(in);
    j["capillary_note"] = note.empty() ? nlohmann::json() : nlohmann::json(note);
    return j;
}

nlohmann::json to_json(const planning::RecommendInput& in, const planning::Recommendation& r) {
    nlohmann::json j = json_envelope();
    j["fidelity"] = r.fidelity;
    j["road"] = {{"height_mm", in.road.height_m * 1e3}, {"area_mm2", in.road.area_m2 * 1e6},
                 {"width_mm", r.road_width_m * 1e3},
                 {"shape", in.road.shape == geometry::RoadShape::stadium ? "stadium" : "rectangle"}};
    if (in.runs)
        j["simulations"] = simulations_json(in);
    j["critical_spacing_mm"] = r.search.critical_spacing_m * 1e3;
    j["full_fusion_spacing_mm"] = r.search.full_fusion_spacing_m * 1e3;
    j["recommended_spacing_mm"] = r.recommended_spacing_m * 1e3;
    j["margin_mm"] = r.margin_m * 1e3;
    j["void_tolerance"] = in.void_tolerance;
    j["resolution_mm"] = in.resolution_m * 1e3;
    j["gap_tolerance_mm"] = in.tolerances.gap_tolerance_m() * 1e3;
    j["evaluations"] = nlohmann::json::array();
    for (const auto& e : r.search.evaluations) {
        nlohmann::json row = geometry::gap_to_json(e.gap);
        row["spacing_mm"] = e.spacing_m * 1e3;
        j["evaluations"].push_back(row);
    }
    const auto& s = r.slicer;
    j["slicer"] = {
        {"spacing_mm", s.spacing_m * 1e3},
        {"nominal_spacing_mm", s.nominal_spacing_m * 1e3},
        {"prusaslicer", {{"extrusion_width_mm", s.prusa_extrusion_width_m * 1e3},
                         {"infill_overlap_percent", s.prusa_infill_overlap_percent},
                         {"extrusion_multiplier", s.prusa_extrusion_multiplier}}},
        {"cura", {{"line_width_mm", s.cura_line_width_m * 1e3},
                  {"infill_overlap_percent", s.cura_infill_overlap_percent},
                  {"flow_percent", s.cura_flow_percent}}}};
    if (r.current) {
        nlohmann::json c = geometry::gap_to_json(r.current->gap);
        c["spacing_mm"] = r.current->spacing_m * 1e3;
        j["current"] = c;
    }
    if (in.uncertainty) {
        j["gap_probability"] = {{"position_error_mm", in.uncertainty->position_error_m * 1e3},
                                {"height_error_mm", in.uncertainty->height_error_m * 1e3},
                                {"samples", in.uncertainty->samples},
                                {"model", in.fidelity == planning::Fidelity::geometric ? "geometric" : "mps_surrogate"},
                                {"recommended", probability_json(*r.p_recommended)}};
        if (r.p_current) j["gap_probability"]["current"] = probability_json(*r.p_current);
    }
    return j;
}

std::string gap_line(const geometry::GapMetrics& g) {
    std::ostringstream s;
    s << geometry::to_string(g.state) << ", neck " << fixed(g.neck_m * 1e3, 3) << " mm (bond ratio "
      << fixed(g.bond_ratio, 2) << "), bottom gap " << fixed(g.bottom_gap_m * 1e3, 3)
      << " mm, top gap " << fixed(g.top_gap_m * 1e3, 3) << " mm, void "
      << fixed(g.void_fraction * 100, 1) << " %";
    return s.str();
}

void print_text(const planning::RecommendInput& in, const planning::Recommendation& r) {
    const auto& s = r.slicer;
    const char* shape = in.road.shape == geometry::RoadShape::stadium ? "stadium" : "rectangle";
    if (in.runs)
        std::cout << "fidelity             " << r.fidelity << " (MPS deposition of the pair, l0 = "
                  << fixed(in.tolerances.particle_spacing_m * 1e6, 1) << " um)\n";
    else
        std::cout << "fidelity             " << r.fidelity << " (" << shape << " roads)\n";
    if (in.runs)
        std::cout << "simulations          " << in.runs->runs << " deposition runs (first road once), "
                  << in.runs->steps << " steps, " << fixed(in.runs->wall_s, 1) << " s; delay "
                  << fixed(in.process.delay_s, 2) << " s on the " << (in.process.on_bed ? "bed" : "previous layer")
                  << "\n"
                  << "bed                  "
                  << bed_summary(in.process.bed_contact_w_m2_k, in.process.bed_surface)
                  << "; surface tension " << (in.process.surface_tension ? "on" : "off")
                  << (in.process.coupled_stokes ? "; velocity and pressure coupled" : "") << "\n";
    if (const std::string note = capillary_note(in); !note.empty())
        std::cout << "note                 " << note << "\n";
    std::cout
              << "road                 height " << fixed(in.road.height_m * 1e3, 3) << " mm, area "
              << fixed(in.road.area_m2 * 1e6, 4) << " mm^2, " << (in.runs ? "nominal " : "")
              << shape << " width " << fixed(r.road_width_m * 1e3, 3) << " mm\n"
              << "critical spacing     " << fixed(r.search.critical_spacing_m * 1e3, 3)
              << " mm  (largest spacing at which the roads still join)\n"
              << "full-fusion spacing  " << fixed(r.search.full_fusion_spacing_m * 1e3, 3)
              << " mm  (void <= " << fixed(in.void_tolerance * 100, 1)
              << " %, no top or bottom gap beyond " << fixed(in.tolerances.gap_tolerance_m() * 1e3, 3)
              << " mm)\n"
              << "recommended spacing  " << fixed(r.recommended_spacing_m * 1e3, 3)
              << " mm  (full fusion minus margin " << fixed(r.margin_m * 1e3, 3) << " mm)\n\n";
    TextTable t({"spacing_mm", "state", "void_%", "neck_mm", "bottom_gap_mm", "top_gap_mm"});
    for (const auto& e : r.search.evaluations)
        t.add_row({fixed(e.spacing_m * 1e3, 4), geometry::to_string(e.gap.state),
                   fixed(e.gap.void_fraction * 100, 2), fixed(e.gap.neck_m * 1e3, 3),
                   fixed(e.gap.bottom_gap_m * 1e3, 3), fixed(e.gap.top_gap_m * 1e3, 3)});
    t.print(std::cout);
    std::cout << "\nPrusaSlicer / OrcaSlicer: extrusion width " << fixed(s.prusa_extrusion_width_m * 1e3, 3)
              << " mm (spacing = width - h (1 - pi/4)), extrusion multiplier "
              << fixed(s.prusa_extrusion_multiplier, 3) << " to keep the road's area;\n"
              << "  or keep the width and set infill/perimeter overlap >= "
              << fixed(s.prusa_infill_overlap_percent, 1) << " % (of the perimeter width)\n"
              << "Cura: line width " << fixed(s.cura_line_width_m * 1e3, 3) << " mm, flow "
              << fixed(s.cura_flow_percent, 1) << " % to keep the road's area;\n"
              << "  or keep the line width and set infill/skin overlap >= "
              << fixed(s.cura_infill_overlap_percent, 1) << " %\n";
    if (r.current)
        std::cout << "\nat the current spacing " << fixed(r.current->spacing_m * 1e3, 3)
                  << " mm: " << gap_line(r.current->gap) << "\n";
    if (in.uncertainty) {
        auto line = [](const char* what, const planning::GapProbability& p) {
            std::cout << "  " << what << " " << fixed(p.spacing_m * 1e3, 3) << " mm: gap "
                      << fixed(p.p_gap * 100, 1) << " %, separated " << fixed(p.p_separated * 100, 1)
                      << " %\n";
        };
        std::cout << "\nchance of a gap (position error " << fixed(in.uncertainty->position_error_m * 1e3, 3)
                  << " mm, height error " << fixed(in.uncertainty->height_error_m * 1e3, 3) << " mm, "
                  << in.uncertainty->samples << " samples, "
                  << (in.fidelity == planning::Fidelity::geometric
                          ? std::string("geometric model")
                          : "surrogate of the " + r.fidelity + " evaluations")
                  << "):\n";
        line("at recommended", *r.p_recommended);
        if (r.p_current) line("at current    ", *r.p_current);
    }
}

void write_pictures(const RecommendOptions& o, const planning::RecommendInput& in,
                    const planning::Recommendation& r) {
    if (o.svg.empty() && o.png.empty()) return;
    const double s = in.current_spacing_m.value_or(r.recommended_spacing_m);
    geometry::GapFigure fig;
    if (in.fidelity == planning::Fidelity::geometric) {
        const auto pair = geometry::geometric_pair(in.road, s);
        const auto g = geometry::measure_gap(pair.material, pair.frame, in.tolerances);
        fig = geometry::make_gap_figure(pair.material, pair.frame, g);
    } else {
        const auto spec = planning::pair_scene_spec(in.road, in.process, in.material,
                                                    planning::to_string(in.fidelity));
        const auto sec = planning::mps_pair_section(spec, s);
        fig = geometry::make_gap_figure(sec.material, sec.frame, sec.gap);
    }
    if (!o.svg.empty()) write_file_atomic(o.svg, geometry::gap_svg(fig));
    if (!o.png.empty()) planning::write_gap_png(fig, o.png, 800.0);
}

int run_recommend(const RecommendOptions& o) {
    const planning::RecommendInput in = make_input(o);
    if (!o.svg.empty()) check_writable_target(o.svg);  // before the search, not after it
    if (!o.png.empty()) check_writable_target(o.png);
    const planning::Recommendation r = planning::recommend(in);
    write_pictures(o, in, r);
    if (o.json)
        print_json(to_json(in, r));
    else
        print_text(in, r);
    return kOk;
}

}  // namespace

void add_recommend(CLI::App& app, Runner& run) {
    auto o = std::make_shared<RecommendOptions>();
    auto* cmd = app.add_subcommand(
        "recommend", "Critical, full-fusion and recommended road spacing, in slicer settings");
    cmd->add_option("--height", o->height_mm, "Layer (nozzle) height, mm")->required();
    auto* area = cmd->add_option("--area", o->area_mm2, "Measured cross-section of one road, mm^2");
    auto* width = cmd->add_option("--width", o->width_mm, "Commanded road width, mm");
    auto* epm = cmd->add_option("--e-per-mm", o->e_per_mm, "Commanded filament mm per mm of path");
    area->excludes(width)->excludes(epm);
    width->excludes(epm);
    cmd->add_option("--filament-diameter", o->filament_diameter_mm,
                    "Filament diameter, mm (default: the material's)");
    cmd->add_option("--speed", o->speed_mm_s, "Print speed, mm/s")->required();
    cmd->add_option("--calibration", o->calibration,
                    "Calibration file: its flow ratio scales --width and --e-per-mm areas");
    cmd->add_option("--material", o->material, "Bundled material name or file")->capture_default_str();
    cmd->add_option("--fidelity", o->fidelity,
                    "geometric|coarse|standard|fine|reference (the last four simulate the pair)")
        ->capture_default_str();
    cmd->add_option("--delay", o->delay_s, "MPS fidelities: delay between the two passes, s")
        ->capture_default_str();
    cmd->add_option("--substrate", o->substrate, "MPS fidelities: bed or layer (previous layer)")
        ->capture_default_str();
    cmd->add_flag("--surface-tension,!--no-surface-tension", o->surface_tension,
                  "MPS fidelities: solve surface tension (Eq. 19; default on)");
    cmd->add_flag("--coupled-stokes", o->coupled_stokes,
                  "MPS fidelities: solve velocity and pressure together (experimental, slow)");
    cmd->add_option("--bed-contact", o->bed_contact,
                    "MPS fidelities: road/bed thermal contact conductance, W/(m^2 K), or 'perfect' (default: the --bed-surface file's, else an estimated 1000)");
    cmd->add_option("--bed-surface", o->bed_surface,
                    "MPS fidelities: build surface file (materials/bed-*.toml), or none")
        ->capture_default_str();
    cmd->add_option("--road-shape", o->road_shape,
                    "stadium (PrusaSlicer) or rectangle (Cura), geometric model")->capture_default_str();
    cmd->add_option("--margin", o->margin_mm, "Subtracted from the full-fusion spacing, mm")->capture_default_str();
    cmd->add_option("--void-tolerance", o->void_tolerance, "Full fusion: largest void fraction")->capture_default_str();
    cmd->add_option("--resolution", o->resolution_mm, "Bisection resolution, mm")->capture_default_str();
    cmd->add_option("--current-spacing", o->current_spacing_mm, "Predict the state at this spacing, mm");
    cmd->add_option("--position-error", o->position_error_mm, "Std. deviation of the spacing, mm");
    cmd->add_option("--height-error", o->height_error_mm, "Std. deviation of the layer height, mm");
    cmd->add_option("--samples", o->samples, "Samples for the gap probability")
        ->capture_default_str()->check(CLI::Range(1, 10000000));
    cmd->add_option("--seed", o->seed, "Random seed for the gap probability")->capture_default_str();
    cmd->add_option("--svg", o->svg, "Write the cross-section (current spacing, else recommended) as SVG");
    cmd->add_option("--png", o->png, "Write the same cross-section as PNG");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([&run, o] { run = [o] { return run_recommend(*o); }; });
}

}  // namespace roadfuse::cli
