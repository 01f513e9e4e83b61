#pragma once
// The reports of a check: text for people (summary counts, worst layers, one GNU-style line per
// flagged group, the recommendation of each flagged class), JSON with every pair, and CSV.
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "check/check.hpp"

namespace roadfuse::check {

struct ReportOptions {
    std::string material;
    bool coupled_stokes = false;  ///< the simulations solved velocity and pressure together
    geometry::GapState flag_from = geometry::GapState::partial;  ///< states listed as findings
    int max_findings = 40;   ///< text report: further flagged groups are counted, not listed
    int worst_layers = 5;
};

void write_text_report(std::ostream& out, const CheckResult& r, const ReportOptions& o);

/// Keys: pairs_checked, classes, simulated_classes, cache_hits, capillary_note (null when
/// nothing was simulated), coupled_stokes, summary {fused, partial,
/// separated}, findings [{layer, z_mm, lines, features, spacing_mm, layer_height_mm, state,
/// void_fraction, critical_spacing_mm, model}], one per checked pair.
nlohmann::json json_report(const CheckResult& r, const ReportOptions& o);

/// One row per checked pair.
void write_csv_report(std::ostream& out, const CheckResult& r);

}  // namespace roadfuse::check
