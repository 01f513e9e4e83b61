#pragma once
// MPS kernel and lattice constants (Koshizuka & Oka 1996; method paper Eq. 10, 11, 14):
//   w(r) = r_e / r - 1 for r < r_e, 0 otherwise                                  (Eq. 10)
//   n0 = sum_j w(|r_j - r_i|) on the initial lattice                             (Eq. 11)
//   lambda0 = sum_j |r_ij|^2 w(r_ij) / sum_j w(r_ij) on the initial lattice      (Eq. 14)
// w is singular at r = 0, so the distance is clamped at `r_min` (a small fraction of l0).

namespace roadfuse::mps {

/// Eq. 10 with the distance clamped below at r_min (coincident particles stay finite).
inline double weight(double r, double r_e, double r_min) {
    if (r >= r_e) return 0.0;
    return r_e / (r < r_min ? r_min : r) - 1.0;
}

/// n0 and lambda0 of a 2D square lattice of spacing l0 for one effective radius.
struct LatticeConstants {
    double n0;       ///< Eq. 11 on the lattice
    double lambda0;  ///< Eq. 14 on the lattice, m^2
};

/// Sums over the square lattice of spacing `spacing_m` around one site.
LatticeConstants lattice_constants(double spacing_m, double effective_radius_m);

}  // namespace roadfuse::mps
