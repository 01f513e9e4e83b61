#pragma once
// Building blocks for scenes on the initial square lattice: rectangles of particles and wall
// layers (one wall row plus dummy rows) that carry their wall geometry (normal and depth) so
// that no-slip and Dirichlet values are imposed at the wall surface.
#include "mps/particles.hpp"

namespace roadfuse::mps {

/// Fills [lo, hi] with particles at lattice centres lo + (i + 0.5, j + 0.5) l0 (as many as fit).
void add_rectangle(Particles& q, Vec2 lo, Vec2 hi, double l0, const ParticleInit& tmpl);

/// Which sides of the box [lo, hi] get walls; the wall surfaces lie on the box edges.
struct BoxWalls {
    bool bottom = true;
    bool top = false;
    bool left = true;
    bool right = true;
    int layers = 4;  ///< wall row plus dummy rows; 4 covers r_e = 3.1 l0
};

/// Wall particles around the box (template's kind must be Wall or MovingWall; deeper rows and
/// corners are Dummy). Corners get no normal (their own value is used).
void add_box_walls(Particles& q, Vec2 lo, Vec2 hi, double l0, const BoxWalls& sides,
                   const ParticleInit& tmpl);

}  // namespace roadfuse::mps
