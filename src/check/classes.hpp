#pragma once
// Condition classes: adjacent road pairs whose conditions agree within stated tolerances share
// one prediction, so a part with 100,000 pairs needs only as many evaluations as it has
// distinct conditions. Conditions are binned (not clustered), so which pairs share a class
// does not depend on the order of the file; a class is evaluated at the mean conditions of
// its members.
#include <cstdint>
#include <string>
#include <vector>

namespace roadfuse::check {

/// What the prediction of a pair depends on (SI units).
struct Conditions {
    double layer_height_m = 0;
    double spacing_m = 0;
    double area_first_m2 = 0;
    double area_second_m2 = 0;
    double speed_m_s = 0;   ///< of the second road
    double delay_s = 0;     ///< between the two passes
    bool on_bed = false;    ///< first layer: laid on the bed, else on the previous layer
};

/// Bin widths. Defaults: 0.005 mm in layer height and spacing, 2 % in area, 5 mm/s in speed,
/// and delays in bins of a factor 2 (delays under 0.1 s share the first bin).
struct ClassTolerances {
    double height_m = 0.005e-3;
    double spacing_m = 0.005e-3;
    double area_relative = 0.02;
    double speed_m_s = 5e-3;
    double delay_factor = 2.0;
    double delay_floor_s = 0.1;
};

struct ConditionClass {
    std::string key;                   ///< canonical text of the bins (stable)
    Conditions conditions;             ///< mean of the members: what the class is evaluated at
    std::vector<std::uint32_t> pairs;  ///< indices of the member pairs, in input order
};

/// The class key of one pair's conditions.
std::string class_key(const Conditions& c, const ClassTolerances& tol);

/// Groups pairs into classes, ordered by first appearance (deterministic).
std::vector<ConditionClass> group_pairs(const std::vector<Conditions>& pairs,
                                        const ClassTolerances& tol);

}  // namespace roadfuse::check
