#include "geometry/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roadfuse::geometry {

double signed_area(const Ring& ring) {
    double twice = 0.0;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& a = ring[i];
        const Point2& b = ring[(i + 1) % n];
        twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * twice;
}

double area(const PolygonWithHoles& p) {
    double a = std::abs(signed_area(p.outer));
    for (const Ring& h : p.holes) a -= std::abs(signed_area(h));
    return a;
}

double area(const Region& r) {
    double a = 0.0;
    for (const auto& p : r) a += area(p);
    return a;
}

Box bounding_box(const Region& r) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Box b{inf, inf, -inf, -inf};
    for (const auto& p : r)
        for (const Point2& q : p.outer) {
            b.x_min = std::min(b.x_min, q.x);
            b.y_min = std::min(b.y_min, q.y);
            b.x_max = std::max(b.x_max, q.x);
            b.y_max = std::max(b.y_max, q.y);
        }
    if (b.x_min > b.x_max) return {0, 0, 0, 0};
    return b;
}

bool contains(const Ring& ring, Point2 p) {
    bool inside = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Point2& a = ring[i];
        const Point2& b = ring[j];
        if ((a.y > p.y) != (b.y > p.y)) {
            const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < x) inside = !inside;
        }
    }
    return inside;
}

}  // namespace roadfuse::geometry
