#include "mps/kernel.hpp"

#include <cmath>

namespace roadfuse::mps {

LatticeConstants lattice_constants(double spacing_m, double effective_radius_m) {
    const int reach = static_cast<int>(std::ceil(effective_radius_m / spacing_m)) + 1;
    double n0 = 0.0;
    double r2w = 0.0;
    for (int a = -reach; a <= reach; ++a) {
        for (int b = -reach; b <= reach; ++b) {
            if (a == 0 && b == 0) continue;
            const double r = spacing_m * std::hypot(a, b);
            const double w = weight(r, effective_radius_m, 0.0);
            n0 += w;
            r2w += r * r * w;
        }
    }
    return {n0, n0 > 0.0 ? r2w / n0 : 0.0};
}

}  // namespace roadfuse::mps
