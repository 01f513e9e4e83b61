#include "mps/lattice.hpp"

#include <cmath>

namespace roadfuse::mps {

void add_rectangle(Particles& q, Vec2 lo, Vec2 hi, double l0, const ParticleInit& tmpl) {
    const int nx = static_cast<int>(std::floor((hi.x - lo.x) / l0 + 1e-9));
    const int ny = static_cast<int>(std::floor((hi.y - lo.y) / l0 + 1e-9));
    ParticleInit p = tmpl;
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            p.position = {lo.x + (i + 0.5) * l0, lo.y + (j + 0.5) * l0};
            q.add(p);
        }
    }
}

namespace {

/// Depth behind the box along one axis: < 0 inside, else (k + 0.5) l0 of the layer k.
int layer_index(double c, double lo, double hi, double l0) {
    if (c < lo) return static_cast<int>(std::floor((lo - c) / l0));
    if (c > hi) return static_cast<int>(std::floor((c - hi) / l0));
    return -1;
}

}  // namespace

void add_box_walls(Particles& q, Vec2 lo, Vec2 hi, double l0, const BoxWalls& s,
                   const ParticleInit& tmpl) {
    const int nx = static_cast<int>(std::floor((hi.x - lo.x) / l0 + 1e-9));
    const int ny = static_cast<int>(std::floor((hi.y - lo.y) / l0 + 1e-9));
    const int L = s.layers;
    for (int j = -L; j < ny + L; ++j) {
        for (int i = -L; i < nx + L; ++i) {
            const Vec2 x{lo.x + (i + 0.5) * l0, lo.y + (j + 0.5) * l0};
            const int kx = layer_index(x.x, lo.x, lo.x + nx * l0, l0);
            const int ky = layer_index(x.y, lo.y, lo.y + ny * l0, l0);
            if (kx < 0 && ky < 0) continue;  // interior
            const bool below = j < 0, above = j >= ny, left = i < 0, right = i >= nx;
            if ((below && !s.bottom) || (above && !s.top) || (left && !s.left) ||
                (right && !s.right))
                continue;
            ParticleInit p = tmpl;
            p.position = x;
            if (kx >= 0 && ky >= 0) {  // corner
                p.kind = Kind::Dummy;
                p.wall_normal = {};
                p.wall_depth_m = 0.0;
            } else {
                const int k = kx >= 0 ? kx : ky;
                p.kind = k == 0 ? tmpl.kind : Kind::Dummy;
                p.wall_depth_m = (k + 0.5) * l0;
                if (kx >= 0) p.wall_normal = {left ? 1.0 : -1.0, 0.0};
                else p.wall_normal = {0.0, below ? 1.0 : -1.0};
            }
            q.add(p);
        }
    }
}

}  // namespace roadfuse::mps
