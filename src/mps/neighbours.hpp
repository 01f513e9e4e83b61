#pragma once
// Neighbour search by a cell-linked list rebuilt each step, O(N): particles are binned into
// cells at least half the search radius wide, and each particle looks in the 5 x 5 cells
// around its own (five runs of consecutive cells, contiguous in cell order). The list is
// stored compressed (CSR), each particle's neighbours sorted by index (by a transpose of the
// symmetric relation, not a sort). The search radius carries a skin so that the list stays
// complete while particles move within one step.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mps/vec2.hpp"

namespace roadfuse::mps {

/// The simulated box. With `periodic_x_m` > 0 the x direction wraps with that period
/// starting at min.x; particles leaving the box otherwise are an error of the solver.
struct Domain {
    Vec2 min;
    Vec2 max;
    double periodic_x_m = 0.0;
};

/// to - from, the minimum image in a periodic x direction.
inline Vec2 displacement(const Domain& d, Vec2 from, Vec2 to) {
    Vec2 r = to - from;
    if (d.periodic_x_m > 0.0) {
        const double half = 0.5 * d.periodic_x_m;
        if (r.x > half) r.x -= d.periodic_x_m;
        else if (r.x < -half) r.x += d.periodic_x_m;
    }
    return r;
}

/// x brought back into [min.x, min.x + periodic_x_m) in a periodic domain (unchanged else).
inline double wrap_x(const Domain& d, double x) {
    if (!(d.periodic_x_m > 0.0)) return x;
    return d.min.x + std::fmod(std::fmod(x - d.min.x, d.periodic_x_m) + d.periodic_x_m,
                               d.periodic_x_m);
}

struct NeighbourList {
    std::vector<int> start;  ///< size N + 1
    std::vector<int> index;  ///< neighbours of i: index[start[i] .. start[i + 1])
    double radius_m = 0.0;

    std::size_t size() const { return start.empty() ? 0 : start.size() - 1; }
};

/// Reusable buffers of the cell-linked list (kept between steps to avoid reallocation).
struct CellGrid {
    std::vector<int> cell_of;
    std::vector<int> cell_start;
    std::vector<int> sorted;
    std::vector<Vec2> sorted_position;  ///< positions in cell order (contiguous scans)
    std::vector<int> unsorted;          ///< the pairs in scan order, before sorting
    std::vector<int> fill;
};

/// All pairs closer than `radius_m` (each particle's list sorted, self excluded).
void build_neighbours(const std::vector<Vec2>& position, const Domain& domain, double radius_m,
                      NeighbourList& out, CellGrid& grid);

/// The pairs of `all` closer than `radius_m` (radius_m <= all.radius_m), in the same order.
void select_neighbours(const std::vector<Vec2>& position, const Domain& domain,
                       const NeighbourList& all, double radius_m, NeighbourList& out);

}  // namespace roadfuse::mps
