#include "gcode/summary.hpp"

#include <algorithm>
#include <map>
#include <numbers>

namespace roadfuse::gcode {

double median(std::vector<double>& v) {
    if (v.empty()) return 0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    if (v.size() % 2) return *mid;
    const double hi = *mid;
    return 0.5 * (hi + *std::max_element(v.begin(), mid));
}

std::optional<double> intended_spacing_m(FlowModel model, double w1, double w2, double h) {
    if (!(w1 > 0 && w2 > 0)) return std::nullopt;
    const double w = 0.5 * (w1 + w2);
    if (model != FlowModel::Stadium) return w;
    return w - h * (1 - std::numbers::pi / 4);
}

Summary summarize(const Analysis& a) {
    Summary s;
    std::vector<double> h;
    for (const auto& l : a.layers)
        if (!l.before_first_tag) h.push_back(l.height_m);
    s.layers = static_cast<long>(h.size());
    if (!h.empty()) {
        s.min_layer_height_m = *std::min_element(h.begin(), h.end());
        s.max_layer_height_m = *std::max_element(h.begin(), h.end());
        s.median_layer_height_m = median(h);
    }
    struct Acc {
        std::vector<double> spacing, intended, overlap, delay;
    };
    std::map<std::pair<std::uint16_t, std::uint16_t>, Acc> by;
    for (const auto& p : a.pairs) {
        const auto f0 = std::min(p.features[0], p.features[1]);
        const auto f1 = std::max(p.features[0], p.features[1]);
        Acc& acc = by[{f0, f1}];
        acc.spacing.push_back(p.spacing_m);
        acc.overlap.push_back(p.overlap_m);
        acc.delay.push_back(p.delay_s);
        double w0 = p.width_m[0], w1 = p.width_m[1];
        if (a.slicer.flow_model != FlowModel::Stadium) {  // Cura: line width = nozzle unless stated
            if (w0 <= 0) w0 = a.nozzle_m;
            if (w1 <= 0) w1 = a.nozzle_m;
        }
        if (auto i = intended_spacing_m(a.slicer.flow_model, w0, w1, p.layer_height_m))
            acc.intended.push_back(*i);
    }
    for (auto& [key, acc] : by) {
        FeaturePairStats f;
        f.features[0] = key.first;
        f.features[1] = key.second;
        f.pairs = static_cast<long>(acc.spacing.size());
        f.median_spacing_m = median(acc.spacing);
        f.median_overlap_m = median(acc.overlap);
        f.median_delay_s = median(acc.delay);
        if (!acc.intended.empty()) f.intended_spacing_m = median(acc.intended);
        s.feature_pairs.push_back(f);
    }
    std::stable_sort(s.feature_pairs.begin(), s.feature_pairs.end(),
                     [](const auto& x, const auto& y) { return x.pairs > y.pairs; });
    return s;
}

}  // namespace roadfuse::gcode
