#pragma once
// MPS differential operators over a neighbour list (method paper Eq. 11-14):
//   n_i = sum_j w(r_ij)                                                     (Eq. 11)
//   <grad phi>_i = d/n0 sum_j (phi_j - phi_i) r_ij / |r_ij|^2 w(r_ij)        (Eq. 12)
//   <lap phi>_i = 2d/(lambda0 n0) sum_j (phi_j - phi_i) w(r_ij)              (Eq. 13)
//   <div u>_i = d/n0 sum_j (u_j - u_i) . r_ij / |r_ij|^2 w(r_ij)
// with r_ij = r_j - r_i and d = 2. All particles in the list take part; the solver's own
// loops treat walls, dummies and the free surface.
#include <vector>

#include "mps/kernel.hpp"
#include "mps/neighbours.hpp"
#include "mps/vec2.hpp"

namespace roadfuse::mps {

struct OperatorContext {
    const std::vector<Vec2>& position;
    const NeighbourList& neighbours;
    const Domain& domain;
    double radius_m;      ///< r_e of the operator
    double min_distance_m;
};

std::vector<double> number_density(const OperatorContext& c);
std::vector<Vec2> gradient(const OperatorContext& c, const std::vector<double>& phi, double n0);
std::vector<double> laplacian(const OperatorContext& c, const std::vector<double>& phi,
                              LatticeConstants reference);
std::vector<double> divergence(const OperatorContext& c, const std::vector<Vec2>& u, double n0);

}  // namespace roadfuse::mps
