#pragma once
// The particle state in structure-of-arrays form. Every array has one entry per particle.
// Kinds (Koshizuka's wall treatment):
//   Fluid       moves, takes part in every equation;
//   Wall        fixed, takes part in the pressure equation, no-slip and Dirichlet temperature;
//   MovingWall  as Wall, moved each step by its prescribed velocity (set it before a step);
//   Dummy       layers behind a wall that complete the number density; no pressure unknown,
//               they carry the wall velocity and temperature.
// Walls may carry their outward geometry (`wall_normal` into the fluid and `wall_depth` behind
// the wall surface); then no-slip and Dirichlet values are imposed at the wall surface by
// linear extrapolation (Morris et al. 1997), else by mirroring about the wall particle.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mps/vec2.hpp"

namespace roadfuse::mps {

enum class Kind : std::uint8_t { Fluid, Wall, MovingWall, Dummy };

const char* kind_name(Kind k);

inline bool is_wall(Kind k) { return k != Kind::Fluid; }

/// One particle, used to add particles (initial set-up or inflow between steps).
struct ParticleInit {
    Kind kind = Kind::Fluid;
    Vec2 position;
    Vec2 velocity;
    double temperature_k = 293.15;
    /// Fluid: index into Params::materials. Walls: index into Params::walls.
    std::uint16_t material = 0;
    Vec2 wall_normal;         ///< unit normal into the fluid; zero when unknown
    double wall_depth_m = 0;  ///< distance behind the wall surface (walls only)
};

struct Particles {
    std::vector<Kind> kind;
    std::vector<std::uint16_t> material;
    std::vector<Vec2> position;
    std::vector<Vec2> velocity;
    std::vector<double> pressure;       ///< Pa (last solve; warm start of the next)
    std::vector<double> enthalpy;       ///< J/m^3 (fluid; the solved heat variable)
    std::vector<double> temperature;    ///< K (walls: the Dirichlet value)
    std::vector<double> viscosity;      ///< Pa s, last evaluated (fluid)
    std::vector<double> number_density; ///< last n_i at the density radius
    std::vector<std::uint8_t> surface;  ///< 1 when detected on the free surface last step
    std::vector<Vec2> wall_normal;
    std::vector<double> wall_depth;

    std::size_t size() const { return kind.size(); }
    /// Appends one particle (enthalpy is set by the solver from the temperature).
    void add(const ParticleInit& p);
    /// Removes the particles whose flag is set, keeping the order of the others.
    void remove(const std::vector<std::uint8_t>& flags);
    std::size_t count(Kind k) const;
};

}  // namespace roadfuse::mps
