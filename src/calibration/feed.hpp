#pragma once
// Extrusion feed of a road, method paper Eq. 20: A_p v_x t = pi (d_n/2)^2 v_z, so the
// ejection speed from the nozzle outlet is v_z = 4 A_p v_x / (pi d_n^2). (The paper's
// Section 4 drops the pi; the errata keep Eq. 20 as printed.) SI units.
#include <optional>

namespace roadfuse::calibration {

/// v_z of Eq. 20 from the measured road area, print speed and nozzle outlet diameter.
/// Throws InputError for a non-positive or non-finite argument.
double ejection_speed_m_s(double area_m2, double print_speed_m_s, double nozzle_diameter_m);

/// The road area Eq. 20 gives for an ejection speed (the inverse of ejection_speed_m_s).
double road_area_m2(double ejection_speed_m_s, double print_speed_m_s, double nozzle_diameter_m);

/// The cross-section a G-code commands: E per mm of path times the filament section.
double commanded_area_m2(double e_per_mm, double filament_diameter_m);

/// Measured over commanded area (the extruder's effective flow ratio).
double flow_ratio(double measured_area_m2, double commanded_area_m2);

}  // namespace roadfuse::calibration
