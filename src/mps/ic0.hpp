#pragma once
// Zero-fill incomplete Cholesky, IC(0), in the natural order, as a preconditioner for Eigen's
// ConjugateGradient (internal to the module). The factor keeps the pattern of the matrix's
// lower triangle, so it needs no ordering and no fill-in allocation: for the diagonally
// dominant M-matrices of MPS (pressure, viscosity, heat) it exists and is cheap to rebuild
// every step. A non-positive pivot falls back to the matrix diagonal.
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace roadfuse::mps::detail {

class Ic0Preconditioner {
public:
    using StorageIndex = int;
    enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

    Ic0Preconditioner() = default;
    template <class M>
    explicit Ic0Preconditioner(const M& m) {
        compute(m);
    }
    template <class M>
    Ic0Preconditioner& analyzePattern(const M&) {
        return *this;
    }
    template <class M>
    Ic0Preconditioner& compute(const M& m) {
        return factorize(m);
    }
    /// m: symmetric, compressed with sorted inner indices (rows and columns alike).
    template <class M>
    Ic0Preconditioner& factorize(const M& m) {
        build(static_cast<int>(m.outerSize()), m.outerIndexPtr(), m.innerIndexPtr(), m.valuePtr());
        return *this;
    }
    Eigen::ComputationInfo info() const { return Eigen::Success; }
    Eigen::Index rows() const { return n_; }
    Eigen::Index cols() const { return n_; }

    template <class Rhs>
    Eigen::VectorXd solve(const Rhs& b) const {
        Eigen::VectorXd x = b;
        apply(x.data());
        return x;
    }

private:
    void build(int n, const int* start, const int* index, const double* value);
    void apply(double* x) const;

    int n_ = 0;
    std::vector<int> start_;   ///< rows of L (strictly lower part), CSR
    std::vector<int> col_;
    std::vector<double> val_;
    std::vector<double> diag_;
};

}  // namespace roadfuse::mps::detail
