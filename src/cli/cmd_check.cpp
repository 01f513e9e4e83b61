// `roadfuse check FILE`: predicts the gaps of every adjacent road pair before printing.
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "check/cache.hpp"
#include "check/check.hpp"
#include "check/maps.hpp"
#include "check/particle_model.hpp"
#include "check/report.hpp"
#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "clog/crowding.hpp"
#include "clog/nozzle.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_output.hpp"
#include "materials/material_file.hpp"

namespace roadfuse::cli {
namespace {

struct CheckCliOptions {
    std::string file;
    std::string material = "onyx";
    std::string calibration;
    std::optional<double> flow_ratio;
    std::string fidelity = "geometric";
    std::string layers;
    std::vector<std::string> features;
    double margin_mm = 0.011;
    std::optional<double> time_limit_s;
    bool json = false;
    std::string csv;
    std::string svg_dir;
    std::string png_dir;
    std::string fail_on = "separated";
    std::string cache_dir;
    bool no_cache = false;
    std::optional<int> max_simulations;
    bool simulate_all = false;
    bool coupled_stokes = false;
    int threads = 0;
    std::optional<double> nozzle_mm;
    std::optional<double> filament_mm;
};

void parse_layers(const std::string& text, gcode::Options& g) {
    if (text.empty()) return;
    const auto dash = text.find('-');
    try {
        std::size_t used = 0;
        g.first_layer = std::stoi(text.substr(0, dash), &used);
        g.last_layer = dash == std::string::npos ? g.first_layer : std::stoi(text.substr(dash + 1));
    } catch (const std::exception&) {
        throw InputError("--layers '" + text + "': expected N or A-B");
    }
    if (g.first_layer < 0 || g.last_layer < g.first_layer)
        throw InputError("--layers '" + text + "': expected 0 <= A <= B");
}

// `v` when finite and above `low` (or at it, when `inclusive`); otherwise InputError naming
// the option and the value.
double finite_at_least(double v, double low, bool inclusive, const char* option) {
    if (std::isfinite(v) && (inclusive ? v >= low : v > low)) return v;
    std::ostringstream s;
    s << option << " " << v << ": must be a finite number " << (inclusive ? ">= " : "> ") << low;
    throw InputError({"", std::nullopt, option}, s.str());
}

int count_at_most(int v, int high, const char* option) {
    if (v >= 0 && v <= high) return v;
    std::ostringstream s;
    s << option << " " << v << ": must be a whole number from 0 to " << high;
    throw InputError({"", std::nullopt, option}, s.str());
}

// Refuses a bad number before anything is read or simulated.
void validate_numbers(const CheckCliOptions& o) {
    finite_at_least(o.margin_mm, 0.0, true, "--margin");
    if (o.nozzle_mm) finite_at_least(*o.nozzle_mm, 0.0, false, "--nozzle");
    if (o.filament_mm) finite_at_least(*o.filament_mm, 0.0, false, "--filament-diameter");
    if (o.flow_ratio) finite_at_least(*o.flow_ratio, 0.0, false, "--flow-ratio");
    if (o.time_limit_s) finite_at_least(*o.time_limit_s, 0.0, true, "--time-limit");
    if (o.max_simulations)
        count_at_most(*o.max_simulations, std::numeric_limits<int>::max(), "--max-simulations");
    count_at_most(o.threads, 1024, "--threads");
}

// Where the nozzle diameter came from, in the user's terms.
std::string nozzle_origin(const std::string& source) {
    if (source == "option") return "from --nozzle";
    if (source == "settings") return "from the G-code's settings";
    return "assumed: not in the G-code; --nozzle to set it";
}

// Why Tier A cannot assess this nozzle, in check's own terms (empty when it can): the
// clogging model's nozzle narrows from its bore to the print nozzle's outlet.
std::string clog_nozzle_problem(const gcode::Analysis& a) {
    const double bore_m = 2.0 * clog::NozzleGeometry{}.bore_radius_m;
    if (a.nozzle_m < bore_m) return {};
    return "the " + fixed(a.nozzle_m * 1e3, 2) + " mm nozzle (" + nozzle_origin(a.nozzle_source) +
           ") is not narrower than the " + fixed(bore_m * 1e3, 2) +
           " mm bore of the clogging model's nozzle, which it cannot exceed";
}

// Tier A for the material in the nozzle the G-code names; a geometry outside the clogging
// model's range is reported in `note`, not fatal.
struct ClogAssessment {
    std::optional<clog::TierAResult> verdict;
    std::string note;
};

ClogAssessment assess_clog(const materials::Material& material, const gcode::Analysis& a) {
    ClogAssessment c;
    c.note = clog_nozzle_problem(a);
    if (!c.note.empty()) return c;
    try {
        c.verdict = clog::assess_material(material, a.nozzle_m);
    } catch (const InputError& e) {
        c.note = e.message();
    }
    return c;
}

nlohmann::json clog_json(const ClogAssessment& c, const gcode::Analysis& a) {
    if (!c.verdict)
        return {{"verdict", nullptr}, {"note", c.note}, {"nozzle_mm", a.nozzle_m * 1e3},
                {"nozzle_source", a.nozzle_source}};
    return {{"verdict", clog::to_string(c.verdict->verdict)},
            {"tier", "A"},
            {"nozzle_mm", a.nozzle_m * 1e3},
            {"nozzle_source", a.nozzle_source},
            {"crowding", c.verdict->crowding},
            {"contact_number", c.verdict->contact_number},
            {"tent_number", c.verdict->tent_number}};
}

// One line: a GNU-style warning for a clog, else the verdict, else why it was not assessed.
void write_clog_line(std::ostream& out, const ClogAssessment& c, const gcode::Analysis& a,
                     const std::string& material) {
    if (!c.verdict) {
        out << "clogging not assessed: " << c.note << "\n";
        return;
    }
    const std::string nozzle = fixed(a.nozzle_m * 1e3, 2) + " mm nozzle" +
                               (a.nozzle_source == "assumed" ? ", " + nozzle_origin("assumed") : "");
    const auto& v = *c.verdict;
    if (v.verdict == clog::Verdict::clog)
        out << a.file << ": warning: " << material << " is predicted to clog a " << nozzle
            << " by fibre bridging (crowding " << fixed(v.crowding, 2) << ", tent number "
            << fixed(v.tent_number, 2) << "; see roadfuse clog)\n";
    else
        out << "clogging (Tier A, " << nozzle << "): " << clog::to_string(v.verdict) << " (crowding "
            << fixed(v.crowding, 2) << ", tent number " << fixed(v.tent_number, 2) << ")\n";
}

std::string material_key(const materials::Material& m) {
    return m.name + "@" + check::hex64(check::fnv1a64(materials::material_to_json(m).dump()));
}

int run_check_command(const CheckCliOptions& o) {
    if (o.fail_on != "partial" && o.fail_on != "separated" && o.fail_on != "clog")
        throw InputError("--fail-on '" + o.fail_on + "': expected partial, separated or clog");
    validate_numbers(o);
    const materials::Material material = materials::load_material(o.material);
    gcode::Options g;
    parse_layers(o.layers, g);
    if (o.nozzle_mm) g.nozzle_m = *o.nozzle_mm * 1e-3;
    if (o.filament_mm) g.filament_diameter_m = *o.filament_mm * 1e-3;
    g.keep_segments = !o.svg_dir.empty() || !o.png_dir.empty();  // only the maps draw them
    check::CheckOptions c;
    c.fidelity = o.fidelity;
    c.flow_ratio = o.flow_ratio;
    c.calibration_file = o.calibration;
    c.cache_dir = o.no_cache ? "" : (o.cache_dir.empty() ? check::default_cache_dir().string() : o.cache_dir);
    c.max_simulations = o.max_simulations;
    c.simulate_all = o.simulate_all;
    if (c.simulate_all && c.fidelity == "geometric")
        throw InputError("--simulate-all: needs a particle --fidelity (coarse, standard, fine or reference)");
    c.coupled_stokes = o.coupled_stokes;
    if (c.coupled_stokes && c.fidelity == "geometric")
        throw InputError("--coupled-stokes: needs a particle --fidelity (coarse, standard, fine or reference)");
    c.threads = o.threads;
    c.margin_m = o.margin_mm * 1e-3;
    c.features = o.features;
    c.time_limit_s = o.time_limit_s;
    gcode::Analysis analysis = gcode::analyze_file(o.file, g);
    if (c.fidelity != "geometric") {
        check::ParticleModelOptions pm;
        pm.fidelity = c.fidelity;
        if (analysis.nozzle_m > 0.0) pm.nozzle_m = analysis.nozzle_m;
        pm.void_tolerance = c.void_tolerance;
        pm.coupled_stokes = c.coupled_stokes;
        pm.screen = c;
        c.particle_model = check::mps_particle_model(material, pm);
    }
    const check::CheckResult r = check::run_check(std::move(analysis), material_key(material), c);
    const ClogAssessment clog_a = assess_clog(material, r.analysis);
    const bool clogs = clog_a.verdict && clog_a.verdict->verdict == clog::Verdict::clog;

    check::ReportOptions ro;
    ro.material = material.name;
    ro.coupled_stokes = c.coupled_stokes;
    if (!o.csv.empty())
        write_file_atomic(o.csv, [&](std::ostream& out) { check::write_csv_report(out, r); });
    std::vector<std::string> maps;
    if (!o.svg_dir.empty()) maps = check::write_layer_maps(r, o.svg_dir, check::MapFormat::svg);
    if (!o.png_dir.empty()) {
        auto png = check::write_layer_maps(r, o.png_dir, check::MapFormat::png);
        maps.insert(maps.end(), png.begin(), png.end());
    }
    if (o.json) {
        nlohmann::json j = json_envelope();
        j.update(check::json_report(r, ro));
        j["clog"] = clog_json(clog_a, r.analysis);
        j["maps"] = maps;
        print_json(j);
    } else {
        check::write_text_report(std::cout, r, ro);
        write_clog_line(std::cout, clog_a, r.analysis, material.name);
        if (!maps.empty())
            std::cout << "maps: " << maps.size() << " files in "
                      << (o.svg_dir.empty() ? o.png_dir : o.svg_dir) << "\n";
    }
    const auto worst = check::worst_state(r);
    // --fail-on clog keeps the default gap level (separated) and adds the clog verdict.
    const bool gaps = o.fail_on == "partial" ? worst != geometry::GapState::fused
                                             : worst == geometry::GapState::separated;
    const bool fail = gaps || (o.fail_on == "clog" && clogs);
    return fail ? kFindings : kOk;
}

}  // namespace

void add_check(CLI::App& app, Runner& run) {
    auto o = std::make_shared<CheckCliOptions>();
    auto* cmd = app.add_subcommand("check", "Predict the gaps of every adjacent road pair of a G-code");
    cmd->add_option("file", o->file, "G-code file")->required();
    cmd->add_option("--material", o->material, "Bundled material name or TOML file")->capture_default_str();
    cmd->add_option("--calibration", o->calibration, "Calibration file (flow ratio by flow rate)");
    cmd->add_option("--flow-ratio", o->flow_ratio, "Measured/commanded area, applied to every road");
    cmd->add_option("--fidelity", o->fidelity, "geometric | coarse | standard | fine | reference (the last four simulate undecided classes)")
        ->check(CLI::IsMember({"geometric", "coarse", "standard", "fine", "reference"}))->capture_default_str();
    cmd->add_option("--layers", o->layers, "Layers to check: N or A-B (0-based)");
    cmd->add_option("--features", o->features, "Feature kinds or names to check (comma separated)")
        ->delimiter(',');
    cmd->add_option("--margin", o->margin_mm, "Margin below the full-fusion spacing, mm")->capture_default_str();
    cmd->add_option("--time-limit", o->time_limit_s, "Stop starting simulations after this many seconds");
    cmd->add_flag("--json", o->json, "JSON report (every pair) on stdout");
    cmd->add_option("--csv", o->csv, "Write every pair as CSV");
    cmd->add_option("--svg", o->svg_dir, "Write one SVG map per layer into this folder");
    cmd->add_option("--png", o->png_dir, "Write one PNG map per layer into this folder");
    cmd->add_option("--fail-on", o->fail_on, "Exit 1 when a pair is at least: partial | separated | clog")
        ->capture_default_str();
    cmd->add_option("--cache", o->cache_dir, "Cache folder (default: the user's cache directory)");
    cmd->add_flag("--no-cache", o->no_cache, "Do not read or write the cache");
    cmd->add_option("--max-simulations", o->max_simulations, "Cap on particle simulations");
    cmd->add_flag("--simulate-all", o->simulate_all,
                  "Simulate every class at the particle fidelity, not only the undecided ones");
    cmd->add_flag("--coupled-stokes", o->coupled_stokes,
                  "Particle fidelities: solve velocity and pressure together (experimental, slow)");
    cmd->add_option("--threads", o->threads, "Worker threads (0: all cores)")->capture_default_str();
    cmd->add_option("--nozzle", o->nozzle_mm, "Nozzle diameter, mm (default: from the G-code)");
    cmd->add_option("--filament-diameter", o->filament_mm, "Filament diameter, mm (default: from the G-code)");
    cmd->callback([&run, o] { run = [o] { return run_check_command(*o); }; });
}

}  // namespace roadfuse::cli
