#include "check/particle_model.hpp"

#include <map>
#include <memory>

#include "geometry/road_model.hpp"
#include "planning/mps_model.hpp"
#include "planning/spacing_search.hpp"
#include "scenes/spec.hpp"

namespace roadfuse::check {

ParticleModel mps_particle_model(const materials::Material& material,
                                 const ParticleModelOptions& o) {
    (void)scenes::fidelity_from_name(o.fidelity);  // refuse an unknown name now
    return [material, o](const Conditions& c) {
        const geometry::RoadSection road{c.layer_height_m, c.area_second_m2};
        planning::PairProcess process;
        process.speed_m_s = c.speed_m_s;
        process.delay_s = c.delay_s;
        process.first_area_m2 = c.area_first_m2;
        process.on_bed = c.on_bed;
        process.hole_diameter_m = o.nozzle_m;
        process.coupled_stokes = o.coupled_stokes;
        const auto spec = planning::pair_scene_spec(road, process, material, o.fidelity);
        const planning::CrossSectionModel model = planning::mps_cross_section_model(spec);
        Prediction p;
        p.model = o.fidelity;
        const double width = geometry::road_width_m(road);
        std::map<double, geometry::GapMetrics> seen;  // the search evaluates its start first
        const planning::CrossSectionModel memo = [&](double s) {
            auto it = seen.find(s);
            if (it == seen.end()) it = seen.emplace(s, model(s)).first;
            return it->second;
        };
        if (c.spacing_m > 0.0) {
            const geometry::GapMetrics g = memo(c.spacing_m);
            p.state = g.state;
            p.void_fraction = g.void_fraction;
            p.bottom_gap_m = g.bottom_gap_m;
            p.top_gap_m = g.top_gap_m;
            p.neck_m = g.neck_m;
        }
        if (p.state == geometry::GapState::fused && !o.search_fused) {
            const Prediction screen = geometric_prediction(c, o.screen);
            p.critical_spacing_m = screen.critical_spacing_m;
            p.full_fusion_spacing_m = screen.full_fusion_spacing_m;
            p.model = o.fidelity + "; spacings geometric";
            return p;
        }
        planning::SearchOptions so{c.spacing_m > 0.0 ? c.spacing_m : width, o.resolution_m,
                                   o.void_tolerance};
        so.min_spacing_m = 0.05 * width;
        so.max_spacing_m = 3.0 * width;
        const planning::SpacingSearch search = planning::search_spacings(memo, so);
        p.critical_spacing_m = search.critical_spacing_m;
        p.full_fusion_spacing_m = search.full_fusion_spacing_m;
        return p;
    };
}

}  // namespace roadfuse::check
