// `roadfuse calibrate`: the extrusion feed from measured cross-section areas (Eq. 20).
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "calibration/calibration.hpp"
#include "calibration/feed.hpp"
#include "cli/calibrate_photo.hpp"
#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_output.hpp"

namespace roadfuse::cli {
namespace {

struct CalibrateOptions {
    std::optional<double> area_mm2;
    std::optional<double> speed_mm_s;
    double nozzle_mm = 0.4;
    std::optional<double> commanded_area_mm2;
    std::optional<double> e_per_mm;
    std::optional<double> filament_diameter_mm;
    std::string csv;
    std::string output;
    bool json = false;
    PhotoOptions photo;
};

double positive(const std::optional<double>& v, const char* option) {
    if (!v) throw InputError(std::string(option) + " is required");
    return checked_positive(*v, option);
}

nlohmann::json result_json(const calibration::Result& r) {
    const auto& m = r.measurement;
    nlohmann::json j = {{"area_mm2", m.area_m2 * 1e6},
                        {"print_speed_mm_s", m.print_speed_m_s * 1e3},
                        {"nozzle_diameter_mm", m.nozzle_diameter_m * 1e3},
                        {"ejection_speed_mm_s", r.ejection_speed_m_s * 1e3}};
    if (!m.label.empty()) j["label"] = m.label;
    if (m.nozzle_height_m > 0) j["nozzle_height_mm"] = m.nozzle_height_m * 1e3;
    if (m.commanded_area_m2) j["commanded_area_mm2"] = *m.commanded_area_m2 * 1e6;
    if (r.flow_ratio) j["flow_ratio"] = *r.flow_ratio;
    return j;
}

int calibrate_single(const CalibrateOptions& o) {
    calibration::Measurement m;
    m.area_m2 = positive(o.area_mm2, "--area") * 1e-6;
    m.print_speed_m_s = positive(o.speed_mm_s, "--speed") * 1e-3;
    m.nozzle_diameter_m = positive(o.nozzle_mm, "--nozzle") * 1e-3;
    if (o.commanded_area_mm2) {
        m.commanded_area_m2 = positive(o.commanded_area_mm2, "--commanded-area") * 1e-6;
    } else if (o.e_per_mm || o.filament_diameter_mm) {
        m.commanded_area_m2 = calibration::commanded_area_m2(
            positive(o.e_per_mm, "--e-per-mm"),
            positive(o.filament_diameter_mm, "--filament-diameter") * 1e-3);
    }
    const auto c = calibration::calibrate({m});
    const auto& r = c.results.front();
    if (o.json) {
        nlohmann::json j = json_envelope();
        j.update(result_json(r));
        print_json(j);
        return kOk;
    }
    std::cout << "area           " << fixed(m.area_m2 * 1e6, 4) << " mm^2\n"
              << "print speed    " << fixed(m.print_speed_m_s * 1e3, 2) << " mm/s\n"
              << "nozzle         " << fixed(m.nozzle_diameter_m * 1e3, 3) << " mm\n"
              << "ejection speed " << fixed(r.ejection_speed_m_s * 1e3, 2)
              << " mm/s  (Eq. 20: v_z = 4 A v_x / (pi d^2))\n";
    if (r.flow_ratio) {
        std::cout << "commanded area " << fixed(*m.commanded_area_m2 * 1e6, 4) << " mm^2\n"
                  << "flow ratio     " << fixed(*r.flow_ratio, 4) << "  (measured / commanded)\n";
    }
    return kOk;
}

void print_fit(const calibration::Calibration& c) {
    if (c.mean_flow_ratio)
        std::cout << "mean flow ratio " << fixed(*c.mean_flow_ratio, 4) << "\n";
    if (c.fit) {
        std::cout << "flow ratio = " << fixed(c.fit->intercept, 4) << " + "
                  << fixed(c.fit->slope_s_per_m3 * 1e-9, 6) << " x Q[mm^3/s]  (r^2 "
                  << fixed(c.fit->r_squared, 3) << ", " << c.fit->points << " points)\n";
    } else if (c.mean_flow_ratio) {
        std::cout << "(one commanded flow rate only: no fit against flow rate)\n";
    } else {
        std::cout << "(no commanded_area_mm2 column: flow ratio not measured)\n";
    }
}

int calibrate_csv(const CalibrateOptions& o) {
    const double nozzle_m = positive(o.nozzle_mm, "--nozzle") * 1e-3;
    auto c = calibration::calibrate(calibration::read_measurements_csv(o.csv, nozzle_m));
    c.source = o.csv;
    if (!o.output.empty()) write_file_atomic(o.output, calibration::calibration_to_toml(c));
    if (o.json) {
        nlohmann::json j = json_envelope();
        j["measurements"] = nlohmann::json::array();
        for (const auto& r : c.results) j["measurements"].push_back(result_json(r));
        if (c.mean_flow_ratio) j["mean_flow_ratio"] = *c.mean_flow_ratio;
        if (c.fit)
            j["fit"] = {{"intercept", c.fit->intercept},
                        {"slope_per_mm3_s", c.fit->slope_s_per_m3 * 1e-9},
                        {"r_squared", c.fit->r_squared},
                        {"points", c.fit->points}};
        if (!o.output.empty()) j["calibration_file"] = o.output;
        print_json(j);
        return kOk;
    }
    TextTable t({"label", "height_mm", "area_mm2", "speed_mm_s", "nozzle_mm", "v_z_mm_s",
                 "commanded_mm2", "flow_ratio"});
    for (const auto& r : c.results) {
        const auto& m = r.measurement;
        t.add_row({m.label, fixed(m.nozzle_height_m * 1e3, 3), fixed(m.area_m2 * 1e6, 4),
                   fixed(m.print_speed_m_s * 1e3, 1), fixed(m.nozzle_diameter_m * 1e3, 2),
                   fixed(r.ejection_speed_m_s * 1e3, 2),
                   m.commanded_area_m2 ? fixed(*m.commanded_area_m2 * 1e6, 4) : "-",
                   r.flow_ratio ? fixed(*r.flow_ratio, 4) : "-"});
    }
    t.print(std::cout);
    print_fit(c);
    if (!o.output.empty()) std::cout << "calibration written to " << o.output << "\n";
    return kOk;
}

}  // namespace

void add_calibrate(CLI::App& app, Runner& run) {
    auto o = std::make_shared<CalibrateOptions>();
    auto* cmd = app.add_subcommand(
        "calibrate", "Ejection speed and flow ratio from measured road areas (Eq. 20)");
    auto* area = cmd->add_option("--area", o->area_mm2, "Measured road cross-section, mm^2");
    auto* csv = cmd->add_option("--csv", o->csv,
                                "Measurement table: nozzle_height_mm, area_mm2, speed_mm_s "
                                "[, commanded_area_mm2, nozzle_mm, label]");
    area->excludes(csv);
    cmd->add_option("--speed", o->speed_mm_s, "Print speed, mm/s");
    cmd->add_option("--nozzle", o->nozzle_mm, "Nozzle outlet diameter, mm")->capture_default_str();
    auto* ca = cmd->add_option("--commanded-area", o->commanded_area_mm2,
                               "Cross-section the G-code commanded, mm^2");
    auto* epm = cmd->add_option("--e-per-mm", o->e_per_mm, "Commanded filament mm per mm of path");
    cmd->add_option("--filament-diameter", o->filament_diameter_mm, "Filament diameter, mm");
    ca->excludes(epm);
    cmd->add_option("-o,--output", o->output, "Write a calibration file (with --csv)");
    cmd->add_flag("--json", o->json, "JSON output");
    add_photo_options(*cmd, o->photo);
    cmd->callback([&run, o] {
        if (photo_mode(o->photo)) {
            if (o->area_mm2 || !o->csv.empty())
                throw CLI::ValidationError("--photo", "excludes --area and --csv");
            run = [o] {
                const PhotoFeed feed{o->speed_mm_s, o->nozzle_mm, o->commanded_area_mm2, o->e_per_mm,
                                     o->filament_diameter_mm};
                return calibrate_photos(o->photo, feed, o->output, o->json);
            };
        } else if (!o->csv.empty()) {
            run = [o] { return calibrate_csv(*o); };
        } else if (o->area_mm2) {
            if (!o->output.empty()) throw CLI::ValidationError("--output", "needs --csv");
            run = [o] { return calibrate_single(*o); };
        } else {
            throw CLI::RequiredError("--area, --csv or --photo");
        }
    });
}

}  // namespace roadfuse::cli
