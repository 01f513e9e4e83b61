#include "clog/crowding.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace roadfuse::clog {

std::string to_string(Verdict v) {
    switch (v) {
        case Verdict::flow: return "flow";
        case Verdict::partial: return "partial";
        case Verdict::clog: return "clog";
    }
    return "?";
}

FibreSpec fibre_from_material(const materials::Material& m) {
    if (!(m.fibre.volume_fraction > 0.0))
        throw InputError({m.source, std::nullopt, "fibre.volume_fraction"},
                         "material '" + m.name + "' has no fibres (volume_fraction 0)");
    return {m.fibre.length_m, m.fibre.diameter_m, m.fibre.volume_fraction};
}

void validate(const FibreSpec& f) {
    auto bad = [](const char* key, double v, const char* rule) {
        std::ostringstream s;
        s << key << " " << v << ": " << rule;
        throw InputError({"", std::nullopt, key}, s.str());
    };
    if (!(f.diameter_m > 0.0) || !std::isfinite(f.diameter_m))
        bad("--fibre-diameter", f.diameter_m * 1e6, "must be a positive diameter in um");
    if (!(f.length_m > f.diameter_m) || !std::isfinite(f.length_m))
        bad("--fibre-length", f.length_m * 1e3, "must be longer than the fibre diameter (mm)");
    if (!(f.volume_fraction > 0.0 && f.volume_fraction < 0.6))
        bad("--fibre-fraction", f.volume_fraction, "must be in (0, 0.6)");
}

TierAResult tent_of_profile(double length_m, const Profile& p) {
    TierAResult r;
    const auto& v = p.vertices();
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        const double dr = v[k].r_m - v[k + 1].r_m;
        if (dr <= 0.0) continue;
        const double alpha = std::atan2(dr, v[k + 1].z_m - v[k].z_m);
        const double t = length_m * std::sin(alpha) / v[k + 1].r_m;
        if (t > r.tent_number) {
            r.tent_number = t;
            r.tent_half_angle_rad = alpha;
            r.tent_radius_m = v[k + 1].r_m;
        }
    }
    return r;
}

TierAResult assess_tier_a(const FibreSpec& f, const NozzleGeometry& g, const TierAParams& p) {
    validate(f);
    const Profile prof = make_profile(g, -cone_height_m(g) - g.bore_radius_m, 0.0);
    TierAResult r = tent_of_profile(f.length_m, prof);
    r.crowding = f.volume_fraction * f.length_m / f.diameter_m;
    r.contact_number = 8.0 / M_PI * r.crowding * p.mean_sin_gamma;
    r.jamming_contact_number = p.jamming_contact_number;
    if (r.contact_number < p.jamming_contact_number)
        r.verdict = Verdict::flow;
    else
        r.verdict = r.tent_number >= 1.0 ? Verdict::clog : Verdict::partial;
    return r;
}

TierAResult assess_material(const materials::Material& m, double outlet_diameter_m) {
    NozzleGeometry g;
    g.outlet_radius_m = 0.5 * outlet_diameter_m;
    if (!(m.fibre.volume_fraction > 0.0)) {
        validate(g);
        return TierAResult{};
    }
    return assess_tier_a(fibre_from_material(m), g);
}

}  // namespace roadfuse::clog
