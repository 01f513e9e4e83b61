#pragma once
// Feed calibration from measured road cross-sections: a table of measurements in, Eq. 20
// ejection speeds and flow ratios out, and a calibration file that later commands read
// (`--calibration FILE`). SI units inside; the CSV and TOML files use mm, mm^2 and mm/s.
#include <optional>
#include <string>
#include <vector>

namespace roadfuse::calibration {

struct Measurement {
    std::string label;                      ///< free text (for example the paper's "A")
    double nozzle_height_m = 0;
    double area_m2 = 0;                     ///< measured cross-section of one road
    double print_speed_m_s = 0;
    double nozzle_diameter_m = 0;
    std::optional<double> commanded_area_m2;
    std::string file;                       ///< where it came from (for messages)
    long line = 0;
};

struct Result {
    Measurement measurement;
    double ejection_speed_m_s;                     ///< Eq. 20
    std::optional<double> flow_ratio;              ///< measured / commanded
    std::optional<double> volumetric_flow_m3_s;    ///< commanded area x print speed
};

/// Least-squares line flow_ratio = intercept + slope x Q over the commanded volumetric flow.
struct FlowFit {
    double intercept;
    double slope_s_per_m3;
    double r_squared;
    int points;
};

struct Calibration {
    std::vector<Result> results;
    std::optional<double> mean_flow_ratio;
    std::optional<FlowFit> fit;   ///< present with two or more distinct commanded flows
    std::string source;
};

/// Eq. 20 and flow ratios for every measurement, the mean ratio and the fit.
Calibration calibrate(const std::vector<Measurement>& measurements);

/// Reads a measurement CSV: columns nozzle_height_mm, area_mm2, speed_mm_s; optional
/// commanded_area_mm2, nozzle_mm (else `default_nozzle_m`), label. Throws InputError naming the
/// file, line and column of a missing column, a non-number or a non-positive value.
std::vector<Measurement> read_measurements_csv(const std::string& path, double default_nozzle_m);

/// The calibration file text (TOML).
std::string calibration_to_toml(const Calibration& c);

/// Reads a calibration file written by calibration_to_toml.
Calibration load_calibration(const std::string& path);

/// The flow ratio to apply at a commanded volumetric flow: the fit where there is one
/// (clamped to the fitted range), else the mean ratio, else 1.
double flow_ratio_at(const Calibration& c, double volumetric_flow_m3_s);

}  // namespace roadfuse::calibration
