#include "calibration/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "calibration/feed.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"

namespace roadfuse::calibration {
namespace {

std::optional<FlowFit> fit_flow_ratio(const std::vector<Result>& rs) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& r : rs)
        if (r.flow_ratio && r.volumetric_flow_m3_s)
            pts.emplace_back(*r.volumetric_flow_m3_s, *r.flow_ratio);
    std::set<double> distinct;
    for (const auto& p : pts) distinct.insert(p.first);
    if (distinct.size() < 2) return std::nullopt;
    const double n = static_cast<double>(pts.size());
    double sx = 0, sy = 0;
    for (const auto& [x, y] : pts) { sx += x; sy += y; }
    const double mx = sx / n, my = sy / n;
    double sxx = 0, sxy = 0, syy = 0;
    for (const auto& [x, y] : pts) {
        sxx += (x - mx) * (x - mx);
        sxy += (x - mx) * (y - my);
        syy += (y - my) * (y - my);
    }
    const double slope = sxy / sxx;
    const double r2 = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1.0;
    return FlowFit{my - slope * mx, slope, r2, static_cast<int>(pts.size())};
}

double positive_cell(const CsvTable& t, std::size_t row, int col) {
    const double v = t.number(row, col);
    if (v <= 0.0) {
        std::ostringstream s;
        s << t.columns[col] << " = " << v << ": must be positive";
        throw InputError({t.file, t.row_lines[row], t.columns[col]}, s.str());
    }
    return v;
}

}  // namespace

Calibration calibrate(const std::vector<Measurement>& ms) {
    Calibration c;
    double sum = 0;
    int count = 0;
    for (const auto& m : ms) {
        Result r{m, ejection_speed_m_s(m.area_m2, m.print_speed_m_s, m.nozzle_diameter_m), {}, {}};
        if (m.commanded_area_m2) {
            r.flow_ratio = flow_ratio(m.area_m2, *m.commanded_area_m2);
            r.volumetric_flow_m3_s = *m.commanded_area_m2 * m.print_speed_m_s;
            sum += *r.flow_ratio;
            ++count;
        }
        c.results.push_back(r);
    }
    if (count > 0) c.mean_flow_ratio = sum / count;
    c.fit = fit_flow_ratio(c.results);
    return c;
}

std::vector<Measurement> read_measurements_csv(const std::string& path, double default_nozzle_m) {
    const CsvTable t = read_csv(path);
    const int height = t.require_column("nozzle_height_mm");
    const int area = t.require_column("area_mm2");
    const int speed = t.require_column("speed_mm_s");
    const int commanded = t.column("commanded_area_mm2");
    const int nozzle = t.column("nozzle_mm");
    const int label = t.column("label");
    if (t.rows.empty()) throw InputError({path, std::nullopt, ""}, "no measurement rows");
    std::vector<Measurement> out;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        Measurement m;
        m.file = path;
        m.line = t.row_lines[i];
        m.label = label >= 0 ? t.rows[i][label] : std::to_string(i + 1);
        m.nozzle_height_m = positive_cell(t, i, height) * 1e-3;
        m.area_m2 = positive_cell(t, i, area) * 1e-6;
        m.print_speed_m_s = positive_cell(t, i, speed) * 1e-3;
        m.nozzle_diameter_m = nozzle >= 0 ? positive_cell(t, i, nozzle) * 1e-3 : default_nozzle_m;
        if (commanded >= 0 && !t.rows[i][commanded].empty())
            m.commanded_area_m2 = positive_cell(t, i, commanded) * 1e-6;
        out.push_back(m);
    }
    return out;
}

std::string calibration_to_toml(const Calibration& c) {
    toml::table root;
    root.insert("format", "roadfuse-calibration");
    root.insert("format_version", 1);
    if (!c.source.empty()) root.insert("source", c.source);
    toml::table summary;
    if (c.mean_flow_ratio) summary.insert("mean_flow_ratio", *c.mean_flow_ratio);
    if (c.fit) {
        summary.insert("fit_intercept", c.fit->intercept);
        summary.insert("fit_slope_per_mm3_s", c.fit->slope_s_per_m3 * 1e-9);
        summary.insert("fit_r_squared", c.fit->r_squared);
        summary.insert("fit_points", c.fit->points);
    }
    root.insert("summary", summary);
    toml::array rows;
    for (const auto& r : c.results) {
        const Measurement& m = r.measurement;
        toml::table t;
        t.insert("label", m.label);
        t.insert("nozzle_height_mm", m.nozzle_height_m * 1e3);
        t.insert("area_mm2", m.area_m2 * 1e6);
        t.insert("speed_mm_s", m.print_speed_m_s * 1e3);
        t.insert("nozzle_mm", m.nozzle_diameter_m * 1e3);
        t.insert("ejection_speed_mm_s", r.ejection_speed_m_s * 1e3);
        if (m.commanded_area_m2) t.insert("commanded_area_mm2", *m.commanded_area_m2 * 1e6);
        if (r.flow_ratio) t.insert("flow_ratio", *r.flow_ratio);
        rows.push_back(t);
    }
    root.insert("measurement", rows);
    std::ostringstream s;
    s << "# Feed calibration written by roadfuse (Eq. 20 of the method paper).\n" << root << "\n";
    return s.str();
}

Calibration load_calibration(const std::string& path) {
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        throw InputError({path, static_cast<long>(e.source().begin.line), ""},
                         std::string(e.description()));
    }
    if (root["format"].value_or(std::string()) != "roadfuse-calibration")
        throw InputError({path, std::nullopt, "format"}, "not a roadfuse calibration file");
    std::vector<Measurement> ms;
    const toml::array* rows = root["measurement"].as_array();
    if (!rows || rows->empty())
        throw InputError({path, std::nullopt, "measurement"}, "no [[measurement]] entries");
    for (const auto& node : *rows) {
        const toml::table* t = node.as_table();
        const long line = node.source().begin.line;
        auto num = [&](const char* key, bool required) -> std::optional<double> {
            auto v = t ? (*t)[key].value<double>() : std::nullopt;
            if (!v && required)
                throw InputError({path, line, key}, std::string("missing number '") + key + "'");
            return v;
        };
        Measurement m;
        m.file = path;
        m.line = line;
        m.label = t ? (*t)["label"].value_or(std::string()) : std::string();
        m.nozzle_height_m = *num("nozzle_height_mm", true) * 1e-3;
        m.area_m2 = *num("area_mm2", true) * 1e-6;
        m.print_speed_m_s = *num("speed_mm_s", true) * 1e-3;
        m.nozzle_diameter_m = *num("nozzle_mm", true) * 1e-3;
        if (auto ca = num("commanded_area_mm2", false)) m.commanded_area_m2 = *ca * 1e-6;
        ms.push_back(m);
    }
    try {
        Calibration c = calibrate(ms);
        c.source = path;
        return c;
    } catch (const InputError& e) {
        throw InputError({path, std::nullopt, e.where().key}, e.message());
    }
}

double flow_ratio_at(const Calibration& c, double q) {
    if (c.fit) {
        double lo = 1e300, hi = -1e300;
        for (const auto& r : c.results)
            if (r.volumetric_flow_m3_s) {
                lo = std::min(lo, *r.volumetric_flow_m3_s);
                hi = std::max(hi, *r.volumetric_flow_m3_s);
            }
        return c.fit->intercept + c.fit->slope_s_per_m3 * std::clamp(q, lo, hi);
    }
    return c.mean_flow_ratio.value_or(1.0);
}

}  // namespace roadfuse::calibration
