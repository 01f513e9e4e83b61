#include "scenes/road_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "mps/lattice.hpp"
#include "mps/surface_tension.hpp"
#include "scenes/bed_contact.hpp"
#include "scenes/nozzle.hpp"

namespace roadfuse::scenes {
namespace {

using mps::Kind;
using mps::Vec2;

constexpr int kPlateRows = kBedRows;
constexpr double kPaperCutOff = 0.9;       // the paper's nozzle leaves at 0.9 r_h (Sec. 3)
constexpr double kPaperScheduleEnd = 0.8;  // its inflow schedule ends at 0.8 r_h

/// The bed surface's conducting layers as materials kBedSurfaceMaterial + k, and its contact
/// angle on the bed wall. Eq. 19 between fluid particles takes the geometric mean of their
/// coefficients, a wall's the melt's times (1 + cos theta) / 2; so each layer gets the melt's
/// tension times ((1 + cos theta) / 2)^2 and the melt's calibration, which gives the melt the
/// wall's adhesion on it (the layer itself never moves, so its own tension acts on nothing).
void add_surface_materials(mps::Params& p, const SceneSpec& s) {
    const BedSurface& b = *s.bed_surface;
    const double angle = b.contact_angle_deg.value_or(s.material.matrix.contact_angle_bed_deg);
    p.walls[kBedWall].contact_angle_deg = angle;
    if (s.physics != Physics::full) return;  // the bed is a wall: no layers
    const double wet = mps::wall_wetting_factor(p.walls[kBedWall]);
    std::vector<double> corrections;
    if (s.surface_tension) {
        mps::Params melt = p;
        if (melt.surface_tension.corrections.size() > melt.materials.size())
            melt.surface_tension.corrections.resize(melt.materials.size());
        corrections = mps::relaxed_surface_corrections(melt);
    }
    const std::vector<SurfaceLayer> layers = conducting_layers(b);
    for (const SurfaceLayer& l : layers) {
        mps::FluidMaterial m = layer_material(l);
        m.surface_tension_n_m = p.materials[kRoadMaterial].surface_tension_n_m * wet * wet;
        p.materials.push_back(m);
        if (s.surface_tension) corrections.push_back(corrections[kRoadMaterial]);
    }
    p.surface_tension.corrections = corrections;
    p.heat.contacts = surface_contacts(s, layers.size());  // bed_contact.hpp
}

/// Eq. 19's calibration of the melt materials of `p` (set up but for the bed surface's
/// layers): kMeltSurfaceCorrection for a melt at the capped Ohnesorge number, else the relaxed
/// film of mps::relaxed_surface_corrections.
std::vector<double> melt_corrections(const mps::Params& p) {
    std::vector<double> out(p.materials.size(), 1.0);
    if (!p.surface_tension.enabled || !p.surface_tension.relaxed_calibration) return out;
    for (std::size_t k = 0; k < p.materials.size(); ++k) {
        const mps::FluidMaterial& m = p.materials[k];
        if (!(m.surface_tension_n_m > 0.0)) continue;
        if (!mps::film_at_capped_ohnesorge(m, p.kernel.spacing_m))
            return mps::relaxed_surface_corrections(p);
        out[k] = kMeltSurfaceCorrection;
    }
    return out;
}

mps::Params make_params(const SceneSpec& s) {
    mps::Params p;
    p.kernel.spacing_m = s.fidelity.spacing_m;
    mps::FluidMaterial melt = mps::fluid_material(s.material);
    melt.carreau.mu0_pa_s *= s.viscosity_factor;
    melt.carreau.mu_inf_pa_s *= s.viscosity_factor;
    p.materials = {melt, melt, melt};
    p.materials[kFirstRoadMaterial].name = melt.name + " (first road)";
    p.materials[kLayerMaterial].name = melt.name + " (previous layer)";
    p.walls = {mps::WallSurface{"bed", s.material.matrix.contact_angle_bed_deg},
               mps::WallSurface{"nozzle", s.material.matrix.contact_angle_nozzle_deg}};
    p.heat.enabled = s.physics == Physics::full;
    p.heat.ambient_temperature_k = s.ambient_temperature_k;
    p.heat.heat_transfer_coefficient_w_m2_k = s.heat_loss_w_m2_k;
    p.surface_tension.enabled = s.surface_tension;
    p.surface_tension.corrections = s.surface_corrections;
    // Measured on the paper's roads at coarse fidelity: with Courant 0.2, or with steps of
    // 1e-4 s (Courant 0.1 alone), the pressure and velocity of the road oscillate and grow once
    // particles freeze on the bed; a step bound of 0.04 l0 / max(v_z, v_x) and Courant 0.1
    // were stable in every case of the stability matrix.
    const double ejection = ejection_speed_from_area(std::max(s.area_m2, first_area(s)),
                                                     s.hole_diameter_m, s.speed_m_s);
    p.time_step.courant = 0.1;
    // The velocity-divergence term of Eq. 15 corrects the velocity by an amount independent of
    // dt. At 7.5 um (case E's road, the stagnation flow under the hole) a mode grew threefold
    // per step with the solver's 0.5 (chosen for the dam break) while the Courant limit drove
    // dt from 2e-6 to 5e-13 s; with 0.2 that road completes, with 0 (density term only) it
    // failed at the same time. A margin, not a cure: the pair's second road still fails there.
    p.pressure.divergence_weight = 0.2;
    // At 7.5 um the pair's second road still failed: under the hole the stagnation flow left
    // a column of particles at 0.55-0.8 l0 vertically and 1.45 l0 sideways, whose number
    // density fell below the surface threshold inside the road; the false free surface (P = 0
    // amid 4 kPa) drew its neighbours in and the mode grew about threefold per step. Fickian
    // shifting keeps the arrangement regular there (case E at 0.6654 and 0.70 mm completes).
    p.shifting.enabled = true;
    p.shifting.coefficient = 1.0;
    // At the solver's default 1e-8 the viscous CG stagnated at rounding level on a road at
    // rest (case A, flow physics) and divided by zero; 1e-6 is ample for Stokes flow here.
    p.viscosity.cg_tolerance = 1e-6;
    p.time_step.dt_max_s =
        std::min(1e-3, 0.04 * s.fidelity.spacing_m / std::max(ejection, s.speed_m_s));
    if (s.surface_tension && p.surface_tension.corrections.empty())
        p.surface_tension.corrections = melt_corrections(p);
    if (s.bed_surface) add_surface_materials(p, s);  // each layer takes the road's correction
    if (s.coupled_stokes) {
        // With the density-error source of Eq. 15 at 0.2 (the sessile drop survives longer
        // with it; without it the melt's particles cluster in the stagnation flow).
        p.viscosity.mode = mps::ViscosityMode::Coupled;
        p.coupled.density_weight = 0.2;
    }
    return p;
}

/// Depth of the bed surface's particle rows (0 without them).
double surface_depth_m(const SceneSpec& s) {
    if (!s.bed_surface || s.physics != Physics::full) return 0.0;
    double d = 0.0;
    for (const SurfaceLayer& l : conducting_layers(*s.bed_surface))
        d += layer_rows(l, s.fidelity.spacing_m) * s.fidelity.spacing_m;
    return d;
}

double road_width_estimate(double area_m2, double height_m) {
    return area_m2 / height_m + height_m * (1.0 - M_PI / 4.0);
}

void add_substrate(Scene& sc, double x_lo, double x_hi) {
    const SceneSpec& s = sc.spec;
    const double l0 = s.fidelity.spacing_m;
    auto& q = sc.state.particles;
    mps::ParticleInit wall;
    wall.kind = Kind::Wall;
    wall.material = kBedWall;
    wall.temperature_k = s.bed_temperature_k;
    const mps::BoxWalls sides{true, false, false, false, kPlateRows};
    double bed_top = 0.0;
    if (s.substrate == Substrate::layer && s.physics == Physics::full) {
        const int rows = std::max(2, static_cast<int>(std::lround(s.substrate_thickness_m / l0)));
        bed_top = -rows * l0;
        mps::ParticleInit slab;
        slab.kind = Kind::Fluid;
        slab.material = kLayerMaterial;
        slab.temperature_k = s.substrate_temperature_k;
        mps::add_rectangle(q, {x_lo, bed_top}, {x_hi, 0.0}, l0, slab);
    } else if (s.substrate == Substrate::layer) {
        wall.temperature_k = s.substrate_temperature_k;  // isothermal: the layer acts as a wall
    }
    if (s.bed_surface && s.physics == Physics::full) {
        const std::vector<SurfaceLayer> layers = conducting_layers(*s.bed_surface);
        for (std::size_t k = 0; k < layers.size(); ++k) {  // top first, each on the next
            const double top = bed_top;
            bed_top -= layer_rows(layers[k], l0) * l0;
            mps::ParticleInit solid;
            solid.kind = Kind::Fluid;  // frozen for good: never melts, never moves
            solid.material = static_cast<std::uint16_t>(kBedSurfaceMaterial + k);
            solid.temperature_k = s.bed_temperature_k;
            mps::add_rectangle(q, {x_lo, bed_top}, {x_hi, top}, l0, solid);
        }
    }
    mps::add_box_walls(q, {x_lo, bed_top}, {x_hi, bed_top + l0}, l0, sides, wall);
    sc.substrate_y_m = 0.0;
}

void init_columns(Nozzle& n) {
    const double l0 = n.spacing_m;
    const double reach = n.face_radius_m + 0.6 * n.hole_radius_m;
    const int c_max = static_cast<int>(std::ceil(reach / l0)) + 1;
    for (int c = -c_max; c <= c_max; ++c) {
        NozzleColumn col;
        col.x_m = n.centre_x_m + c * l0;
        n.columns.push_back(col);
    }
}

double row_y(const Nozzle& n, int row) { return n.face_y_m + (row + 0.5) * n.spacing_m; }

/// Sets particle i as row `row` of a face-plate column (wall row facing down, dummies above).
void make_plate_particle(mps::Particles& q, std::size_t i, const Nozzle& n, double x, int row) {
    q.kind[i] = row == 0 ? Kind::Wall : Kind::Dummy;
    q.material[i] = kNozzleWall;
    q.position[i] = {x, row_y(n, row)};
    q.velocity[i] = {};
    q.temperature[i] = n.temperature_k;
    q.wall_normal[i] = {0.0, -1.0};
    q.wall_depth[i] = (row + 0.5) * n.spacing_m;
}

std::size_t add_nozzle_particle(mps::Particles& q, const Nozzle& n, double x, int row) {
    mps::ParticleInit p;
    p.kind = Kind::Dummy;
    p.material = kNozzleWall;
    p.temperature_k = n.temperature_k;
    q.add(p);
    const std::size_t i = q.size() - 1;
    make_plate_particle(q, i, n, x, row);
    return i;
}

bool fluid_near(const mps::Particles& q, Vec2 x, double r) {
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] == Kind::Fluid && norm2(q.position[i] - x) < r * r) return true;
    return false;
}

/// absent -> plate; refused (false) while fluid occupies the column's place.
bool add_plate(Scene& sc, NozzleColumn& c) {
    auto& q = sc.state.particles;
    const Nozzle& n = sc.nozzle;
    for (int r = 0; r < kPlateRows; ++r)
        if (fluid_near(q, {c.x_m, row_y(n, r)}, 0.75 * n.spacing_m)) return false;
    c.ids.clear();
    for (int r = 0; r < kPlateRows; ++r) c.ids.push_back(add_nozzle_particle(q, n, c.x_m, r));
    c.mode = ColumnMode::plate;
    return true;
}

void open_column(Scene& sc, NozzleColumn& c) {
    auto& q = sc.state.particles;
    for (std::size_t i : c.ids) {
        q.kind[i] = Kind::MovingWall;
        q.wall_normal[i] = {};
        q.wall_depth[i] = 0.0;
    }
    c.mode = ColumnMode::open;
}

/// The smallest viscosity evaluated on the scene's fluid (0 while there is none).
double smallest_fluid_viscosity(const mps::Particles& q) {
    double mu = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q.kind[i] == Kind::Fluid && q.viscosity[i] > 0.0) mu = std::min(mu, q.viscosity[i]);
    return std::isfinite(mu) ? mu : 0.0;
}

/// The bottom piston row of an open column becomes fluid at nozzle temperature. Its viscosity
/// is evaluated in its first viscous solve; until then it takes the smallest of the melt's,
/// so that the capillary step bound (visco-capillary with the smallest moving viscosity,
/// mps/surface_tension.hpp) does not fall to its inviscid value, 0.15 sqrt(rho l0^3 /
/// (2 pi sigma)), on every step that emits (with surface tension, 618 of the 1646 passage
/// steps of case E's road at 15 um took that bound, with the piston's viscosity of 0).
void emit_bottom(Scene& sc, NozzleColumn& c, double max_y) {
    auto& q = sc.state.particles;
    const std::size_t i = c.ids.front();
    q.kind[i] = Kind::Fluid;
    q.material[i] = kRoadMaterial;
    q.temperature[i] = sc.nozzle.temperature_k;
    q.viscosity[i] = smallest_fluid_viscosity(q);
    q.enthalpy[i] = std::numeric_limits<double>::quiet_NaN();
    q.wall_normal[i] = {};
    q.wall_depth[i] = 0.0;
    q.position[i].y = std::min(q.position[i].y, max_y);
    c.ids.erase(c.ids.begin());
    ++sc.nozzle.emitted;
}

/// open -> plate: the piston rows snap back to the plate lattice (rows only move up, except
/// the row above an emitted one, which takes its place).
void close_column(Scene& sc, NozzleColumn& c, bool emit) {
    const Nozzle& n = sc.nozzle;
    if (emit) emit_bottom(sc, c, n.face_y_m - 0.1 * n.spacing_m);
    auto& q = sc.state.particles;
    for (std::size_t r = 0; r < c.ids.size(); ++r)
        make_plate_particle(q, c.ids[r], n, c.x_m, static_cast<int>(r));
    while (c.ids.size() < static_cast<std::size_t>(kPlateRows))
        c.ids.push_back(add_nozzle_particle(q, n, c.x_m, static_cast<int>(c.ids.size())));
    c.mode = ColumnMode::plate;
}

double progress(const Scene& sc, const NozzleColumn& c) {
    const double y = sc.state.particles.position[c.ids.front()].y;
    return std::max(0.0, row_y(sc.nozzle, 0) - y);
}

ColumnMode wanted_mode(const NozzleSection& sec, double x, double l0) {
    const double eps = 1e-9 * l0;
    if (sec.hole_lo < sec.hole_hi && x - 0.5 * l0 >= sec.hole_lo - eps &&
        x + 0.5 * l0 <= sec.hole_hi + eps)
        return ColumnMode::open;
    if (sec.face_lo < sec.face_hi && x >= sec.face_lo && x <= sec.face_hi)
        return ColumnMode::plate;
    return ColumnMode::absent;
}

void remove_flagged(Scene& sc, const std::vector<std::uint8_t>& flags) {
    auto& q = sc.state.particles;
    std::vector<std::uint8_t> all = flags;
    all.resize(q.size(), 0);  // particles added after the flags were taken stay
    std::vector<std::size_t> new_index(q.size());
    std::size_t next = 0;
    for (std::size_t i = 0; i < q.size(); ++i) new_index[i] = all[i] ? 0 : next++;
    q.remove(all);
    for (auto& c : sc.nozzle.columns)
        for (auto& id : c.ids) id = new_index[id];
}

/// What a particle emitted at x counts in the delivered road: 1 (`section`), or as in
/// mirrored_count (`paper`).
double mirror_weight(const Nozzle& n, double x) {
    if (n.model == NozzleModel::section) return 1.0;
    if (x > n.centre_x_m) return 0.0;
    return x < n.centre_x_m - 0.25 * n.spacing_m ? 2.0 : 1.0;
}

/// The road still owes particles (model `paper`: its mirrored count, with a cap of twice the
/// road's particles on what the hole emits).
bool delivering(const Scene& sc) {
    const Nozzle& n = sc.nozzle;
    if (n.model == NozzleModel::section) return n.emitted < n.target;
    return delivered(sc) < n.target && n.emitted < 2 * n.target;
}

/// Column order for the last emissions: nearest the axis first.
std::vector<std::size_t> closing_order(const Nozzle& n) {
    std::vector<std::size_t> order(n.columns.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(n.columns[a].x_m - n.centre_x_m) < std::abs(n.columns[b].x_m - n.centre_x_m);
    });
    return order;
}

/// Column role changes; returns the particles to remove (plates that left the face chord).
std::vector<std::uint8_t> update_columns(Scene& sc, const NozzleSection& sec) {
    Nozzle& n = sc.nozzle;
    const double l0 = n.spacing_m;
    std::vector<ColumnMode> want(n.columns.size());
    bool any_open = false;
    for (std::size_t k = 0; k < n.columns.size(); ++k) {
        want[k] = wanted_mode(sec, n.columns[k].x_m, l0);
        any_open = any_open || want[k] == ColumnMode::open;
    }
    std::vector<std::uint8_t> flags;
    for (std::size_t k : closing_order(n)) {
        NozzleColumn& c = n.columns[k];
        if (want[k] == c.mode) continue;
        if (c.mode == ColumnMode::open) {  // leaving the hole
            const bool owed = delivering(sc);
            const bool half = progress(sc, c) >= 0.5 * l0;
            // The last columns make up a shortfall, but only where the particle has room: one
            // pressed into the fluid below the face blows the pressure up.
            const bool room = !fluid_near(sc.state.particles,
                                          {c.x_m, n.face_y_m - 0.1 * l0}, 0.75 * l0);
            close_column(sc, c, owed && (half || (!any_open && room)));
        }
        if (c.mode == ColumnMode::absent && want[k] != ColumnMode::absent && !add_plate(sc, c))
            continue;
        if (want[k] == ColumnMode::open && c.mode == ColumnMode::plate) open_column(sc, c);
        if (want[k] == ColumnMode::absent && c.mode == ColumnMode::plate) {
            flags.resize(sc.state.particles.size(), 0);
            for (std::size_t i : c.ids) flags[i] = 1;
            c.ids.clear();
            c.mode = ColumnMode::absent;
        }
    }
    if (!any_open && sec.hole_lo >= sec.hole_hi) n.finished = true;
    return flags;
}

/// Emits the piston rows that moved a spacing below the face and sets the piston speed. The
/// speed follows the inflow rate with a feedback on the delivered area; for model `paper`
/// that is the mirrored road's (the sliding nozzle pushes more than half of the material
/// right of its axis, which the mirroring drops, so the hole emits more than the road).
void drive_pistons(Scene& sc, const NozzleSection& sec) {
    Nozzle& n = sc.nozzle;
    auto& q = sc.state.particles;
    const double l0 = n.spacing_m;
    int open = 0;
    double partial = 0.0;
    for (auto& c : n.columns) {
        if (c.mode != ColumnMode::open) continue;
        ++open;
        if (progress(sc, c) >= l0 && delivering(sc)) {
            emit_bottom(sc, c, std::numeric_limits<double>::infinity());
            const double top = q.position[c.ids.back()].y;
            mps::ParticleInit p;
            p.kind = Kind::MovingWall;
            p.material = kNozzleWall;
            p.temperature_k = n.temperature_k;
            p.position = {c.x_m, top + l0};
            q.add(p);
            c.ids.push_back(q.size() - 1);
        }
        partial += mirror_weight(n, c.x_m) * progress(sc, c);
    }
    double v = 0.0;
    if (open > 0 && delivering(sc)) {
        const double target = std::min(sec.inflow_area_m2, static_cast<double>(n.target) * l0 * l0);
        const double emitted = static_cast<double>(delivered(sc)) * l0 * l0 + l0 * partial;
        const double tau = l0 / std::max(n.ejection_m_s, 1e-6);
        v = (sec.inflow_rate_m2_s + (target - emitted) / tau) / (open * l0);
        v = std::clamp(v, 0.0, 3.0 * n.ejection_m_s);
    }
    n.piston_m_s = v;
    for (const auto& c : n.columns)
        if (c.mode == ColumnMode::open)
            for (std::size_t i : c.ids) q.velocity[i] = {0.0, -v};
}

bool is_surface_particle(const mps::Particles& q, std::size_t i) {
    return q.kind[i] == Kind::Fluid && q.material[i] >= kBedSurfaceMaterial;
}

/// The bed surface under a pair's first road has warmed during its deposition and delay: each
/// surface particle of the pair's scene takes the state of the first road's scene's surface
/// particle in the same row and the nearest column relative to the first road (mirrored like
/// the road for model `paper`); beyond that scene it keeps the bed temperature.
void carry_surface_temperatures(Scene& sc, const mps::State& first) {
    const double l0 = sc.spec.fidelity.spacing_m;
    auto cell = [l0](double x, double y) {
        return std::pair<long, long>{std::lround(x / l0 - 0.5), std::lround(y / l0 - 0.5)};
    };
    const auto& f = first.particles;
    std::map<std::pair<long, long>, std::size_t> at;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (is_surface_particle(f, i)) at[cell(f.position[i].x, f.position[i].y)] = i;
    if (at.empty()) return;
    auto& q = sc.state.particles;
    for (std::size_t j = 0; j < q.size(); ++j) {
        if (!is_surface_particle(q, j)) continue;
        double x = q.position[j].x - sc.first_centre_x_m;
        if (sc.spec.model == NozzleModel::paper) x = -std::abs(x);
        const auto it = at.find(cell(x, q.position[j].y));
        if (it == at.end() || f.material[it->second] != q.material[j]) continue;
        q.temperature[j] = f.temperature[it->second];
        q.enthalpy[j] = f.enthalpy[it->second];
    }
}

}  // namespace

NozzleSection nozzle_section(const Nozzle& n, double time_s) {
    const double rh = n.hole_radius_m, rf = n.face_radius_m, c = n.centre_x_m;
    const double k = n.ejection_m_s / n.speed_m_s;
    NozzleSection sec{0, 0, 0, 0, 0, 0};
    if (n.model == NozzleModel::section) {
        const double s = -rh + n.speed_m_s * time_s;
        const double a = s < rh ? chord_half_width(rh, s) : 0.0;
        const double b = chord_half_width(rf, s);
        sec = {c - a, c + a, c - b, c + b, k * disc_area_below(rh, s), 2.0 * a * n.ejection_m_s};
        return sec;
    }
    const double x = n.speed_m_s * time_s;  // the paper's half passage, cut off at 0.9 r_h
    if (x >= kPaperCutOff * rh) {
        sec.inflow_area_m2 = 2.0 * k * 0.5 * M_PI * rh * rh;
        return sec;
    }
    const double d = paper_slide_m(rh, n.speed_m_s, time_s);
    sec = {c - rh + d, c + rh + d, c - rf + d, c + rf + d, 0.0, 0.0};
    // The whole road (A = 2 k half) is scheduled by 0.8 r_h at a rate following the chord, so
    // that the inflow's feedback on the mirrored road has caught up by the cut-off (a flush
    // at the cut-off ejected particles; a schedule ending at the cut-off left the mirrored
    // road 2.5 % short).
    const double half = 0.5 * M_PI * rh * rh;
    const double end = kPaperScheduleEnd * rh;
    const double scale = 2.0 * k * half / (disc_area_below(rh, end) - half);
    const double xs = std::min(x, end);
    sec.inflow_area_m2 = scale * (disc_area_below(rh, xs) - half);
    sec.inflow_rate_m2_s = x < end ? scale * 2.0 * chord_half_width(rh, x) * n.speed_m_s : 0.0;
    return sec;
}

std::vector<double> surface_tension_corrections(const SceneSpec& spec) {
    const mps::Params p = make_params(spec);
    if (!spec.surface_tension) return std::vector<double>(p.materials.size(), 1.0);
    return p.surface_tension.corrections;  // one per material, the layers' included
}

Scene build_road_scene(const SceneSpec& spec, double area_m2) {
    Scene sc;
    sc.spec = spec;
    sc.params = make_params(spec);
    const double l0 = spec.fidelity.spacing_m;
    Nozzle& n = sc.nozzle;
    n.model = spec.model;
    n.face_y_m = spec.height_m;
    n.hole_radius_m = 0.5 * spec.hole_diameter_m;
    n.face_radius_m = spec.face_ratio * n.hole_radius_m;
    n.speed_m_s = spec.speed_m_s;
    n.ejection_m_s = ejection_speed_from_area(area_m2, spec.hole_diameter_m, spec.speed_m_s);
    n.temperature_k = spec.nozzle_temperature_k;
    n.spacing_m = l0;
    n.target = std::lround(area_m2 / (l0 * l0));
    init_columns(n);
    sc.leave_time_s = spec.model == NozzleModel::paper
                          ? kPaperCutOff * n.hole_radius_m / spec.speed_m_s
                          : (n.hole_radius_m + n.face_radius_m) / spec.speed_m_s;
    const double reach = std::max(1.5 * n.face_radius_m + 0.6 * n.hole_radius_m,
                                  road_width_estimate(area_m2, spec.height_m)) + 8.0 * l0;
    double x_lo = -reach;
    if (spec.spacing_m) {
        sc.pair = true;
        sc.first_centre_x_m = -*spec.spacing_m;
        x_lo = std::min(x_lo, -*spec.spacing_m -
                                  road_width_estimate(first_area(spec), spec.height_m) - 8.0 * l0);
    }
    x_lo = std::floor(x_lo / l0) * l0;
    const double x_hi = std::ceil(reach / l0) * l0;
    add_substrate(sc, x_lo, x_hi);
    const double bottom = -(spec.substrate == Substrate::layer ? spec.substrate_thickness_m : 0.0) -
                          surface_depth_m(spec);
    sc.params.domain.min = {x_lo - 8.0 * l0, bottom - 10.0 * l0};
    sc.params.domain.max = {x_hi + 8.0 * l0, spec.height_m + std::max(1e-3, 40.0 * l0)};
    return sc;
}

void add_first_road(Scene& sc, const mps::State& first, FirstRoad part) {
    const auto& f = first.particles;
    const double l0 = sc.spec.fidelity.spacing_m;
    const bool mirror = sc.spec.model == NozzleModel::paper;
    auto add = [&](std::size_t i, double x) {
        if (part == FirstRoad::half && x < 0.0) return;
        mps::ParticleInit p;
        p.kind = Kind::Fluid;
        p.material = kFirstRoadMaterial;
        p.position = {x + sc.first_centre_x_m, f.position[i].y};
        p.temperature_k = f.temperature[i];
        sc.state.particles.add(p);
        sc.state.particles.enthalpy.back() = f.enthalpy[i];
    };
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (f.kind[i] != Kind::Fluid || f.material[i] != kRoadMaterial) continue;
        const double x = f.position[i].x;
        if (!mirror) {
            add(i, x);
        } else if (x <= 0.0) {  // the paper's road: its left half and the mirror image
            add(i, x);
            if (x < -0.25 * l0) add(i, -x);
        }
    }
    carry_surface_temperatures(sc, first);
}

void drive_nozzle(Scene& sc) {
    const NozzleSection sec = nozzle_section(sc.nozzle, sc.state.time_s);
    const std::vector<std::uint8_t> flags = update_columns(sc, sec);
    if (!flags.empty()) remove_flagged(sc, flags);
    drive_pistons(sc, sec);
}

long mirrored_count(const mps::Particles& q, double axis_x_m, double spacing_m) {
    long m = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        if (q.kind[i] != Kind::Fluid || q.material[i] != kRoadMaterial) continue;
        const double x = q.position[i].x;
        if (x <= axis_x_m) m += x < axis_x_m - 0.25 * spacing_m ? 2 : 1;
    }
    return m;
}

long delivered(const Scene& sc) {
    const Nozzle& n = sc.nozzle;
    if (n.model == NozzleModel::section) return n.emitted;
    return mirrored_count(sc.state.particles, n.centre_x_m, n.spacing_m);
}

std::size_t count_fluid(const mps::State& s, std::uint16_t material) {
    const auto& q = s.particles;
    std::size_t n = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
        n += q.kind[i] == Kind::Fluid && q.material[i] == material;
    return n;
}

}  // namespace roadfuse::scenes
