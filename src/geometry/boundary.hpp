#pragma once
// The outline of a cloud of particles (MPS cross-sections, photo masks sampled to points):
// a 2D alpha shape with alpha tied to the particle spacing, not CGAL's "optimal" alpha (which
// can close thin gaps), grown by half a spacing so that each particle stands for its own
// l0 x l0 cell. Example: boundary_from_particles(fluid_xy, {15e-6}).
#include <cstddef>
#include <vector>

#include "geometry/types.hpp"

namespace roadfuse::geometry {

struct BoundaryOptions {
    double particle_spacing_m;  ///< l0
    /// Alpha-disc radius in particle spacings: Delaunay triangles whose circumradius exceeds
    /// it are outside. 1.0 keeps every gap wider than one spacing between particle surfaces
    /// (two spacings between centres) open; a regular lattice needs more than 0.71.
    double alpha_radius_spacings = 1.0;
    /// Grow the outline through the outermost particle centres by this many spacings
    /// (0.5: the outline of the particles' cells).
    double offset_spacings = 0.5;
};

/// Polygons with holes around `particles`. Throws InputError for a non-positive spacing or
/// non-finite coordinates; returns an empty region for fewer than three particles.
Region boundary_from_particles(const std::vector<Point2>& particles, const BoundaryOptions& opt);

/// The rings of the regularised alpha shape through the particle centres (no offset),
/// outer rings counter-clockwise and holes clockwise, holes assigned to their outer ring.
Region alpha_shape_region(const std::vector<Point2>& particles, double alpha_radius_m);

/// The area check: polygon area against the particles' own area n l0^2.
struct AreaCheck {
    double polygon_area_m2;
    double particle_area_m2;
    double relative_error;  ///< (polygon - particles) / particles
};

AreaCheck check_area(const Region& outline, std::size_t particles, double particle_spacing_m);

}  // namespace roadfuse::geometry
