#include "mps/linear_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include "mps/ic0.hpp"

namespace roadfuse::mps {
namespace {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using SpMap = Eigen::Map<const SpMat>;

SpMap as_eigen(const CsrMatrix& a) {
    return SpMap(a.rows, a.rows, static_cast<Eigen::Index>(a.column.size()), a.row_start.data(),
                 a.column.data(), a.value.data());
}

template <class Solver>
std::vector<CgResult> run(Solver& cg, const CsrMatrix& a,
                          const std::vector<std::vector<double>>& b,
                          std::vector<std::vector<double>>& x, const CgSettings& s) {
    cg.setTolerance(s.tolerance);
    cg.setMaxIterations(s.max_iterations);
    cg.compute(as_eigen(a));
    std::vector<CgResult> out;
    for (std::size_t k = 0; k < b.size(); ++k) {
        const Eigen::Map<const Eigen::VectorXd> rhs(b[k].data(), a.rows);
        Eigen::Map<Eigen::VectorXd> guess(x[k].data(), a.rows);
        CgResult r;
        if (rhs.squaredNorm() == 0.0) {
            guess.setZero();
            r.converged = true;
        } else {
            const Eigen::VectorXd sol = cg.solveWithGuess(rhs, guess);
            guess = sol;
            r.iterations = static_cast<int>(cg.iterations());
            r.relative_residual = cg.error();
            r.converged = cg.info() == Eigen::Success;
        }
        out.push_back(r);
    }
    return out;
}

}  // namespace

void CsrMatrix::clear(int n) {
    rows = n;
    row_start.clear();
    row_start.reserve(static_cast<std::size_t>(n) + 1);
    row_start.push_back(0);
    column.clear();
    value.clear();
}

std::vector<CgResult> solve_cg_multi(const CsrMatrix& a, const std::vector<std::vector<double>>& b,
                                     std::vector<std::vector<double>>& x,
                                     const CgSettings& settings) {
    if (a.rows == 0) return std::vector<CgResult>(b.size(), CgResult{0, 0.0, true});
    if (settings.preconditioner == Preconditioner::IncompleteCholesky) {
        Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, detail::Ic0Preconditioner> cg;
        return run(cg, a, b, x, settings);
    }
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper,
                             Eigen::DiagonalPreconditioner<double>>
        cg;
    return run(cg, a, b, x, settings);
}

CgResult solve_cg(const CsrMatrix& a, const std::vector<double>& b, std::vector<double>& x,
                  const CgSettings& settings) {
    if (a.rows == 0) return CgResult{0, 0.0, true};
    const Eigen::Map<const Eigen::VectorXd> rhs(b.data(), a.rows);
    Eigen::Map<Eigen::VectorXd> guess(x.data(), a.rows);
    auto solve = [&](auto& cg) {
        cg.setTolerance(settings.tolerance);
        cg.setMaxIterations(settings.max_iterations);
        cg.compute(as_eigen(a));
        if (rhs.squaredNorm() == 0.0) {
            guess.setZero();
            return CgResult{0, 0.0, true};
        }
        guess = cg.solveWithGuess(rhs, guess);
        return CgResult{static_cast<int>(cg.iterations()), cg.error(), cg.info() == Eigen::Success};
    };
    if (settings.preconditioner == Preconditioner::IncompleteCholesky) {
        Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, detail::Ic0Preconditioner> cg;
        return solve(cg);
    }
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper,
                             Eigen::DiagonalPreconditioner<double>>
        cg;
    return solve(cg);
}

std::vector<double> multiply(const CsrMatrix& a, const std::vector<double>& x) {
    std::vector<double> y(static_cast<std::size_t>(a.rows), 0.0);
    for (int i = 0; i < a.rows; ++i) {
        double s = 0.0;
        for (int k = a.row_start[static_cast<std::size_t>(i)];
             k < a.row_start[static_cast<std::size_t>(i) + 1]; ++k)
            s += a.value[static_cast<std::size_t>(k)] *
                 x[static_cast<std::size_t>(a.column[static_cast<std::size_t>(k)])];
        y[static_cast<std::size_t>(i)] = s;
    }
    return y;
}

}  // namespace roadfuse::mps
