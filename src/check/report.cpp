#include "check/report.hpp"

#include <algorithm>
#include <array>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

#include "planning/slicer.hpp"
#include "scenes/road_scene.hpp"

namespace roadfuse::check {
namespace {

using geometry::GapState;

std::string fmt(double v, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

std::string feature_pair(const CheckResult& r, const gcode::Pair& p) {
    return r.analysis.features.at(p.features[0]).name + " / " +
           r.analysis.features.at(p.features[1]).name;
}

using Counts = std::array<long, 3>;

std::string state_name(const Prediction& p) {
    return p.assessed ? geometry::to_string(p.state) : "not_assessed";
}

// A CSV cell: quoted when it holds a comma or a quote.
std::string csv_cell(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

struct Group {  // flagged pairs of one layer, feature pair and state
    int layer;
    std::string features;
    GapState state;
    std::uint32_t cls;  // the member class with the most void: what the line reports
    long first_line;
    long pairs = 0;
    double spacing_sum_m = 0;
};

std::vector<Group> flagged_groups(const CheckResult& r, const ReportOptions& o) {
    std::map<std::tuple<int, std::string, int>, Group> groups;
    for (std::size_t k = 0; k < r.checked_pairs.size(); ++k) {
        const auto& pair = r.analysis.pairs[r.checked_pairs[k]];
        const std::uint32_t cls = r.pair_class[k];
        const auto& pred = r.classes[cls].prediction;
        if (!pred.assessed || static_cast<int>(pred.state) < static_cast<int>(o.flag_from)) continue;
        const std::string f = feature_pair(r, pair);
        auto [it, fresh] = groups.try_emplace({pair.layer, f, static_cast<int>(pred.state)},
                                              Group{pair.layer, f, pred.state, cls, pair.lines[1]});
        Group& g = it->second;
        g.first_line = std::min(g.first_line, pair.lines[1]);
        if (pred.void_fraction > r.classes[g.cls].prediction.void_fraction) g.cls = cls;
        ++g.pairs;
        g.spacing_sum_m += pair.spacing_m;
    }
    std::vector<Group> out;
    for (auto& [key, g] : groups) out.push_back(g);
    std::sort(out.begin(), out.end(), [](const Group& a, const Group& b) {
        return std::tie(a.layer, a.first_line) < std::tie(b.layer, b.first_line);
    });
    return out;
}

void write_counts(std::ostream& out, const std::string& label, const Counts& c) {
    out << "  " << std::left << std::setw(44) << label << std::right << " fused " << std::setw(7)
        << c[0] << "  partial " << std::setw(6) << c[1] << "  separated " << std::setw(6) << c[2]
        << "\n";
}

void write_finding(std::ostream& out, const CheckResult& r, const Group& g) {
    const auto& pred = r.classes[g.cls].prediction;
    const auto& layer = r.analysis.layers.at(static_cast<std::size_t>(g.layer));
    out << r.analysis.file << ":" << g.first_line << ": warning: layer " << g.layer << " (z "
        << fmt(layer.z_m * 1e3, 2) << " mm), " << g.features << " at "
        << fmt(g.spacing_sum_m / g.pairs * 1e3, 3) << " mm: " << geometry::to_string(pred.state);
    if (pred.state == GapState::partial)
        out << ", bottom gap " << fmt(pred.bottom_gap_m * 1e3, 3) << " mm, top gap "
            << fmt(pred.top_gap_m * 1e3, 3) << " mm";
    out << ", void " << fmt(pred.void_fraction * 100, 1) << " %; critical spacing "
        << fmt(pred.critical_spacing_m * 1e3, 3) << " mm";
    if (g.pairs > 1) out << " (" << g.pairs << " pairs)";
    out << "\n";
}

std::string recommendation(const ClassResult& c) {
    const Conditions& k = c.cls.conditions;
    const auto s = planning::slicer_settings(class_road(k), c.recommended_spacing_m);
    std::ostringstream out;
    out << "  layer height " << fmt(k.layer_height_m * 1e3, 3) << " mm, road area "
        << fmt(class_road(k).area_m2 * 1e6, 4) << " mm^2, spacing " << fmt(k.spacing_m * 1e3, 3)
        << " mm: " << geometry::to_string(c.prediction.state) << "; full fusion up to "
        << fmt(c.prediction.full_fusion_spacing_m * 1e3, 3) << " mm; ";
    if (c.recommended_spacing_m <= 0.0) {
        out << "no spacing to print at: --margin is not below the full-fusion spacing\n";
        return out.str();
    }
    out << "print at <= "
        << fmt(c.recommended_spacing_m * 1e3, 3) << " mm: PrusaSlicer/OrcaSlicer extrusion width "
        << fmt(s.prusa_extrusion_width_m * 1e3, 3) << " mm, infill/perimeter overlap "
        << fmt(s.prusa_infill_overlap_percent, 0) << " %, extrusion multiplier "
        << fmt(s.prusa_extrusion_multiplier, 3) << "; Cura line width "
        << fmt(s.cura_line_width_m * 1e3, 3) << " mm, infill overlap "
        << fmt(s.cura_infill_overlap_percent, 0) << " %, flow " << fmt(s.cura_flow_percent, 0)
        << " %\n";
    return out.str();
}

}  // namespace

void write_text_report(std::ostream& out, const CheckResult& r, const ReportOptions& o) {
    const auto& a = r.analysis;
    Counts total{};
    std::map<std::string, Counts> by_feature;
    std::map<int, Counts> by_layer;
    std::map<std::string, std::pair<long, long>> not_assessed;  // note -> count, first line
    for (std::size_t k = 0; k < r.checked_pairs.size(); ++k) {
        const auto& pair = a.pairs[r.checked_pairs[k]];
        const Prediction& pred = r.classes[r.pair_class[k]].prediction;
        if (!pred.assessed) {
            auto [it, fresh] = not_assessed.try_emplace(pred.note, 0, pair.lines[1]);
            ++it->second.first;
            it->second.second = std::min(it->second.second, pair.lines[1]);
            continue;
        }
        const int s = static_cast<int>(pred.state);
        ++total[s];
        ++by_feature[feature_pair(r, pair)][s];
        ++by_layer[pair.layer][s];
    }
    out << "roadfuse check: " << a.file << "\n"
        << "slicer " << (a.slicer.name.empty() ? "unknown" : a.slicer.name) << ", " << a.layers.size()
        << " layers, " << r.checked_pairs.size() << " pairs in " << r.classes.size()
        << " condition classes (" << r.simulated_classes << " simulated, " << r.cache_hits
        << " from cache), material " << o.material << "\n";
    if (r.simulated_classes + r.cache_hits > 0) out << "note: " << scenes::simulated_spacing_note(o.coupled_stokes) << "\n";
    if (r.undecided_left_to_geometric > 0)
        out << "note: " << r.undecided_left_to_geometric
            << " undecided classes were left to the geometric model (--max-simulations)\n";
    for (const auto& c : r.classes)
        if (!c.simulation_error.empty())
            out << a.file << ":" << r.analysis.pairs[r.checked_pairs[c.cls.pairs.front()]].lines[0]
                << ": warning: the simulation of this class failed, the geometric screen's "
                   "prediction is kept: "
                << c.simulation_error << "\n";
    write_counts(out << "summary\n", "all pairs", total);
    for (const auto& [note, n] : not_assessed)
        out << a.file << ":" << n.second << ": note: " << n.first << " pairs not assessed: " << note << "\n";
    out << "by feature pair\n";
    for (const auto& [f, c] : by_feature) write_counts(out, f, c);
    std::vector<std::pair<int, Counts>> layers(by_layer.begin(), by_layer.end());
    std::stable_sort(layers.begin(), layers.end(), [](const auto& x, const auto& y) {
        return x.second[2] * 1000000 + x.second[1] > y.second[2] * 1000000 + y.second[1];
    });
    if (by_layer.size() <= 30) {
        out << "by layer\n";
        for (const auto& [layer, c] : by_layer) write_counts(out, "layer " + std::to_string(layer), c);
    }
    out << "worst layers" << (total[1] + total[2] == 0 ? ": none flagged" : "") << "\n";
    for (int i = 0; i < o.worst_layers && i < static_cast<int>(layers.size()); ++i) {
        if (layers[i].second[1] + layers[i].second[2] == 0) break;
        write_counts(out, "layer " + std::to_string(layers[i].first), layers[i].second);
    }
    const auto groups = flagged_groups(r, o);
    for (std::size_t i = 0; i < groups.size() && static_cast<int>(i) < o.max_findings; ++i)
        write_finding(out, r, groups[i]);
    if (static_cast<int>(groups.size()) > o.max_findings)
        out << "... and " << groups.size() - static_cast<std::size_t>(o.max_findings)
            << " more flagged groups (see --json or --csv)\n";
    // One recommendation per flagged class; classes that differ only in what the printed
    // figures do not show (speed, delay) are listed once.
    std::vector<std::string> recommendations;
    for (const auto& c : r.classes) {
        if (!c.prediction.assessed || static_cast<int>(c.prediction.state) < static_cast<int>(o.flag_from))
            continue;
        std::string text = recommendation(c);
        if (std::find(recommendations.begin(), recommendations.end(), text) == recommendations.end())
            recommendations.push_back(std::move(text));
    }
    if (!recommendations.empty()) out << "recommendations\n";
    for (const auto& text : recommendations) out << text;
}

nlohmann::json json_report(const CheckResult& r, const ReportOptions& o) {
    nlohmann::json j;
    Counts total{};
    long not_assessed = 0;
    nlohmann::json findings = nlohmann::json::array();
    for (std::size_t k = 0; k < r.checked_pairs.size(); ++k) {
        const auto& pair = r.analysis.pairs[r.checked_pairs[k]];
        const auto& c = r.classes[r.pair_class[k]];
        if (c.prediction.assessed) ++total[static_cast<int>(c.prediction.state)]; else ++not_assessed;
        findings.push_back({{"layer", pair.layer},
                            {"z_mm", pair.z_m * 1e3},
                            {"lines", {pair.lines[0], pair.lines[1]}},
                            {"features", {r.analysis.features.at(pair.features[0]).name,
                                          r.analysis.features.at(pair.features[1]).name}},
                            {"spacing_mm", pair.spacing_m * 1e3},
                            {"layer_height_mm", pair.layer_height_m * 1e3},
                            {"state", state_name(c.prediction)},
                            {"void_fraction", c.prediction.void_fraction},
                            {"critical_spacing_mm", c.prediction.critical_spacing_m * 1e3},
                            {"full_fusion_spacing_mm", c.prediction.full_fusion_spacing_m * 1e3},
                            {"recommended_spacing_mm", c.recommended_spacing_m * 1e3},
                            {"class", r.pair_class[k]},
                            {"model", c.prediction.model}});
        if (c.recommended_spacing_m <= 0.0) findings.back()["recommended_spacing_mm"] = nullptr;
        if (!c.prediction.assessed) findings.back()["note"] = c.prediction.note;
    }
    j["file"] = r.analysis.file;
    j["material"] = o.material;
    j["pairs_checked"] = r.checked_pairs.size();
    j["classes"] = r.classes.size();
    j["simulated_classes"] = r.simulated_classes;
    j["cache_hits"] = r.cache_hits;
    j["undecided_left_to_geometric"] = r.undecided_left_to_geometric;
    j["capillary_note"] = r.simulated_classes + r.cache_hits > 0
                              ? nlohmann::json(scenes::simulated_spacing_note(o.coupled_stokes))
                              : nlohmann::json();
    j["coupled_stokes"] = o.coupled_stokes;
    j["simulation_failures"] = nlohmann::json::array();
    for (std::size_t k = 0; k < r.classes.size(); ++k)
        if (!r.classes[k].simulation_error.empty())
            j["simulation_failures"].push_back({{"class", k}, {"error", r.classes[k].simulation_error}});
    j["summary"] = {{"fused", total[0]}, {"partial", total[1]}, {"separated", total[2]},
                    {"not_assessed", not_assessed}};
    j["findings"] = std::move(findings);
    j["wall_s"] = r.wall_s;
    return j;
}

void write_csv_report(std::ostream& out, const CheckResult& r) {
    out << "layer,z_mm,line_first,line_second,feature_first,feature_second,spacing_mm,"
           "layer_height_mm,area_first_mm2,area_second_mm2,speed_mm_s,delay_s,state,void_fraction,"
           "bottom_gap_mm,top_gap_mm,critical_spacing_mm,recommended_spacing_mm,model\n";
    for (std::size_t k = 0; k < r.checked_pairs.size(); ++k) {
        const auto& p = r.analysis.pairs[r.checked_pairs[k]];
        const auto& c = r.classes[r.pair_class[k]];
        const auto& cond = r.pair_conditions[k];
        out << p.layer << "," << p.z_m * 1e3 << "," << p.lines[0] << "," << p.lines[1] << ","
            << csv_cell(r.analysis.features.at(p.features[0]).name) << ","
            << csv_cell(r.analysis.features.at(p.features[1]).name) << "," << p.spacing_m * 1e3 << ","
            << p.layer_height_m * 1e3 << "," << cond.area_first_m2 * 1e6 << ","
            << cond.area_second_m2 * 1e6 << "," << cond.speed_m_s * 1e3 << "," << cond.delay_s << ","
            << state_name(c.prediction) << "," << c.prediction.void_fraction << ","
            << c.prediction.bottom_gap_m * 1e3 << "," << c.prediction.top_gap_m * 1e3 << ","
            << c.prediction.critical_spacing_m * 1e3 << "," << c.recommended_spacing_m * 1e3 << ","
            << c.prediction.model << "\n";
    }
}

}  // namespace roadfuse::check
