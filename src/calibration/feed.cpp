#include "calibration/feed.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace roadfuse::calibration {
namespace {
void require_positive(double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0) {
        std::ostringstream s;
        s << what << " must be a positive finite number, got " << v;
        throw InputError({"", std::nullopt, what}, s.str());
    }
}
}  // namespace

double ejection_speed_m_s(double area_m2, double print_speed_m_s, double nozzle_diameter_m) {
    require_positive(area_m2, "area");
    require_positive(print_speed_m_s, "print speed");
    require_positive(nozzle_diameter_m, "nozzle diameter");
    return 4.0 * area_m2 * print_speed_m_s /
           (std::numbers::pi * nozzle_diameter_m * nozzle_diameter_m);
}

double road_area_m2(double ejection_speed, double print_speed_m_s, double nozzle_diameter_m) {
    require_positive(ejection_speed, "ejection speed");
    require_positive(print_speed_m_s, "print speed");
    require_positive(nozzle_diameter_m, "nozzle diameter");
    return std::numbers::pi * nozzle_diameter_m * nozzle_diameter_m * ejection_speed /
           (4.0 * print_speed_m_s);
}

double commanded_area_m2(double e_per_mm, double filament_diameter_m) {
    require_positive(e_per_mm, "E per mm");
    require_positive(filament_diameter_m, "filament diameter");
    return e_per_mm * std::numbers::pi * filament_diameter_m * filament_diameter_m / 4.0;
}

double flow_ratio(double measured_area_m2, double commanded) {
    require_positive(measured_area_m2, "measured area");
    require_positive(commanded, "commanded area");
    return measured_area_m2 / commanded;
}

}  // namespace roadfuse::calibration
