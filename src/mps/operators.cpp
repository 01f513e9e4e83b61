#include "mps/operators.hpp"

#include <cstddef>

namespace roadfuse::mps {
namespace {

template <class F>
void for_pairs(const OperatorContext& c, std::size_t i, F&& f) {
    const auto& nl = c.neighbours;
    const double re2 = c.radius_m * c.radius_m;
    const double rmin2 = c.min_distance_m * c.min_distance_m;
    for (int k = nl.start[i]; k < nl.start[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(nl.index[static_cast<std::size_t>(k)]);
        const Vec2 r = displacement(c.domain, c.position[i], c.position[j]);
        const double r2 = norm2(r);
        if (r2 >= re2) continue;
        const double r2c = r2 > rmin2 ? r2 : rmin2;
        f(j, r, r2c, weight(std::sqrt(r2), c.radius_m, c.min_distance_m));
    }
}

}  // namespace

std::vector<double> number_density(const OperatorContext& c) {
    std::vector<double> n(c.position.size(), 0.0);
    for (std::size_t i = 0; i < n.size(); ++i)
        for_pairs(c, i, [&](std::size_t, Vec2, double, double w) { n[i] += w; });
    return n;
}

std::vector<Vec2> gradient(const OperatorContext& c, const std::vector<double>& phi, double n0) {
    std::vector<Vec2> g(c.position.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
        Vec2 s;
        for_pairs(c, i, [&](std::size_t j, Vec2 r, double r2, double w) {
            s += ((phi[j] - phi[i]) * w / r2) * r;
        });
        g[i] = (2.0 / n0) * s;
    }
    return g;
}

std::vector<double> laplacian(const OperatorContext& c, const std::vector<double>& phi,
                              LatticeConstants reference) {
    std::vector<double> l(c.position.size(), 0.0);
    const double scale = 4.0 / (reference.lambda0 * reference.n0);
    for (std::size_t i = 0; i < l.size(); ++i) {
        double s = 0.0;
        for_pairs(c, i, [&](std::size_t j, Vec2, double, double w) { s += (phi[j] - phi[i]) * w; });
        l[i] = scale * s;
    }
    return l;
}

std::vector<double> divergence(const OperatorContext& c, const std::vector<Vec2>& u, double n0) {
    std::vector<double> d(c.position.size(), 0.0);
    for (std::size_t i = 0; i < d.size(); ++i) {
        double s = 0.0;
        for_pairs(c, i, [&](std::size_t j, Vec2 r, double r2, double w) {
            s += dot(u[j] - u[i], r) * w / r2;
        });
        d[i] = (2.0 / n0) * s;
    }
    return d;
}

}  // namespace roadfuse::mps
