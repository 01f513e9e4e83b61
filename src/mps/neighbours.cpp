#include "mps/neighbours.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace roadfuse::mps {
namespace {

struct GridShape {
    Vec2 origin;
    double cell_x;
    double cell_y;
    int nx;
    int ny;
    bool periodic;

    int cell_index(Vec2 p) const {
        int ix = static_cast<int>(std::floor((p.x - origin.x) / cell_x));
        int iy = static_cast<int>(std::floor((p.y - origin.y) / cell_y));
        if (periodic) ix = ((ix % nx) + nx) % nx;
        ix = std::clamp(ix, 0, nx - 1);
        iy = std::clamp(iy, 0, ny - 1);
        return iy * nx + ix;
    }
};

GridShape grid_shape(const Domain& d, double radius) {
    GridShape g{};
    g.origin = d.min;
    g.periodic = d.periodic_x_m > 0.0;
    const double width = g.periodic ? d.periodic_x_m : d.max.x - d.min.x;
    const double height = d.max.y - d.min.y;
    if (!(width > 0.0) || !(height > 0.0) || !(radius > 0.0))
        throw InputError("MPS domain must have a positive size and search radius");
    // Cells of at least half the radius, searched over a 5 x 5 stencil: fewer candidates
    // than 3 x 3 cells of the full radius.
    g.nx = std::max(1, static_cast<int>(std::floor(2.0 * width / radius)));
    g.ny = std::max(1, static_cast<int>(std::floor(2.0 * height / radius)));
    if (g.periodic && g.nx < 5)
        throw InputError("periodic MPS domain must be at least 3 search radii wide");
    g.cell_x = width / g.nx;
    g.cell_y = height / g.ny;
    return g;
}

void bin_particles(const std::vector<Vec2>& position, const GridShape& g, CellGrid& grid) {
    const std::size_t n = position.size();
    const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
    grid.cell_of.resize(n);
    grid.cell_start.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        grid.cell_of[i] = g.cell_index(position[i]);
        ++grid.cell_start[static_cast<std::size_t>(grid.cell_of[i]) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
    grid.sorted.resize(n);
    std::vector<int> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        grid.sorted[static_cast<std::size_t>(fill[static_cast<std::size_t>(grid.cell_of[i])]++)] =
            static_cast<int>(i);
}

}  // namespace

void build_neighbours(const std::vector<Vec2>& position, const Domain& domain, double radius_m,
                      NeighbourList& out, CellGrid& grid) {
    const GridShape g = grid_shape(domain, radius_m);
    bin_particles(position, g, grid);
    const std::size_t n = position.size();
    const double r2max = radius_m * radius_m;
    out.radius_m = radius_m;
    out.start.resize(n + 1);
    out.index.clear();
    out.index.reserve(n * 40);
    out.start[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const int c = grid.cell_of[i];
        const int cx = c % g.nx;
        const int cy = c / g.nx;
        const std::size_t first = out.index.size();
        for (int dy = -2; dy <= 2; ++dy) {
            const int y = cy + dy;
            if (y < 0 || y >= g.ny) continue;
            for (int dx = -2; dx <= 2; ++dx) {
                int x = cx + dx;
                if (g.periodic) x = (x + g.nx) % g.nx;
                else if (x < 0 || x >= g.nx) continue;
                const int cell = y * g.nx + x;
                for (int k = grid.cell_start[static_cast<std::size_t>(cell)];
                     k < grid.cell_start[static_cast<std::size_t>(cell) + 1]; ++k) {
                    const int j = grid.sorted[static_cast<std::size_t>(k)];
                    if (static_cast<std::size_t>(j) == i) continue;
                    const Vec2 r =
                        displacement(domain, position[i], position[static_cast<std::size_t>(j)]);
                    if (norm2(r) < r2max) out.index.push_back(j);
                }
            }
        }
        std::sort(out.index.begin() + static_cast<std::ptrdiff_t>(first), out.index.end());
        out.start[i + 1] = static_cast<int>(out.index.size());
    }
}

}  // namespace roadfuse::mps
