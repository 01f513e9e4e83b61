#include "check/classes.hpp"

#include <cmath>
#include <sstream>
#include <unordered_map>

namespace roadfuse::check {
namespace {

struct Bins {
    long height, spacing, area_first, area_second, speed, delay;
    bool on_bed;
};

long linear_bin(double v, double width) { return std::lround(v / width); }

long log_bin(double v, double factor) { return std::lround(std::log(v) / std::log(factor)); }

long delay_bin(double d, const ClassTolerances& t) {
    return d <= t.delay_floor_s ? -1000 : log_bin(d / t.delay_floor_s, t.delay_factor);
}

Bins bins_of(const Conditions& c, const ClassTolerances& t) {
    const double area_factor = 1.0 + t.area_relative;
    return {linear_bin(c.layer_height_m, t.height_m),
            linear_bin(c.spacing_m, t.spacing_m),
            log_bin(c.area_first_m2, area_factor),
            log_bin(c.area_second_m2, area_factor),
            linear_bin(c.speed_m_s, t.speed_m_s),
            delay_bin(c.delay_s, t),
            c.on_bed};
}

}  // namespace

std::string class_key(const Conditions& c, const ClassTolerances& t) {
    const Bins b = bins_of(c, t);
    std::ostringstream s;
    s << "h" << b.height << ":s" << b.spacing << ":a" << b.area_first << "," << b.area_second
      << ":v" << b.speed << ":d" << b.delay << (b.on_bed ? ":bed" : ":layer") << "|tol" << t.height_m
      << "," << t.spacing_m << "," << t.area_relative << "," << t.speed_m_s << "," << t.delay_factor
      << "," << t.delay_floor_s;
    return s.str();
}

std::vector<ConditionClass> group_pairs(const std::vector<Conditions>& pairs,
                                        const ClassTolerances& t) {
    std::vector<ConditionClass> classes;
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        std::string key = class_key(pairs[i], t);
        auto [it, inserted] = index.emplace(key, classes.size());
        if (inserted) classes.push_back({std::move(key), pairs[i], {}});
        classes[it->second].pairs.push_back(static_cast<std::uint32_t>(i));
    }
    for (auto& c : classes) {
        Conditions mean = c.conditions;  // on_bed is part of the key: shared by all members
        mean.layer_height_m = mean.spacing_m = mean.area_first_m2 = mean.area_second_m2 = 0;
        mean.speed_m_s = mean.delay_s = 0;
        for (auto i : c.pairs) {
            const Conditions& p = pairs[i];
            mean.layer_height_m += p.layer_height_m;
            mean.spacing_m += p.spacing_m;
            mean.area_first_m2 += p.area_first_m2;
            mean.area_second_m2 += p.area_second_m2;
            mean.speed_m_s += p.speed_m_s;
            mean.delay_s += p.delay_s;
        }
        const double n = static_cast<double>(c.pairs.size());
        mean.layer_height_m /= n;
        mean.spacing_m /= n;
        mean.area_first_m2 /= n;
        mean.area_second_m2 /= n;
        mean.speed_m_s /= n;
        mean.delay_s /= n;
        c.conditions = mean;
    }
    return classes;
}

}  // namespace roadfuse::check
