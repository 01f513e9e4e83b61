#include "mps/particles.hpp"

#include <algorithm>
#include <limits>

namespace roadfuse::mps {

const char* kind_name(Kind k) {
    switch (k) {
        case Kind::Fluid: return "fluid";
        case Kind::Wall: return "wall";
        case Kind::MovingWall: return "moving wall";
        case Kind::Dummy: return "dummy";
    }
    return "?";
}

void Particles::add(const ParticleInit& p) {
    kind.push_back(p.kind);
    material.push_back(p.material);
    position.push_back(p.position);
    velocity.push_back(p.velocity);
    pressure.push_back(0.0);
    enthalpy.push_back(std::numeric_limits<double>::quiet_NaN());
    temperature.push_back(p.temperature_k);
    viscosity.push_back(0.0);
    number_density.push_back(0.0);
    surface.push_back(0);
    wall_normal.push_back(p.wall_normal);
    wall_depth.push_back(p.wall_depth_m);
}

namespace {
template <class T>
void compact(std::vector<T>& v, const std::vector<std::uint8_t>& flags) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!flags[i]) v[out++] = v[i];
    v.resize(out);
}
}  // namespace

void Particles::remove(const std::vector<std::uint8_t>& flags) {
    compact(kind, flags);
    compact(material, flags);
    compact(position, flags);
    compact(velocity, flags);
    compact(pressure, flags);
    compact(enthalpy, flags);
    compact(temperature, flags);
    compact(viscosity, flags);
    compact(number_density, flags);
    compact(surface, flags);
    compact(wall_normal, flags);
    compact(wall_depth, flags);
}

std::size_t Particles::count(Kind k) const {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace roadfuse::mps
