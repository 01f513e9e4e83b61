#pragma once
// Boolean operations and dilation on plain polygons (exact arithmetic inside, CGAL's
// Polygon_set_2 and Minkowski sums; CGAL types do not leave polygon_ops.cpp).
#include <vector>

#include "geometry/types.hpp"

namespace roadfuse::geometry {

/// Union of simple rings of either orientation. Throws NumericalError for a ring that is
/// not simple (self-intersecting) after removing repeated vertices.
Region union_of(const std::vector<Ring>& rings);

/// A region rebuilt by exact Boolean operations: outer rings joined, holes subtracted.
/// Repairs holes that touch their outer ring and pieces that touch at a vertex.
Region normalized(const Region& r);

/// The part of `r` inside `box`.
Region intersection(const Region& r, const Box& box);

/// The part of `box` not covered by `r`.
Region difference(const Box& box, const Region& r);

/// Minkowski sum of `r` with a regular polygon of circumradius `radius` and `sides` sides
/// (the region grown by about `radius` on every side; holes shrink and may vanish).
Region dilated(const Region& r, double radius, int sides = 24);

}  // namespace roadfuse::geometry
