#include "mps/ic0.hpp"

namespace roadfuse::mps::detail {

void Ic0Preconditioner::build(int n, const int* start, const int* index, const double* value) {
    n_ = n;
    start_.assign(static_cast<std::size_t>(n) + 1, 0);
    col_.clear();
    val_.clear();
    diag_.assign(static_cast<std::size_t>(n), 1.0);
    for (int i = 0; i < n; ++i) {
        double a_ii = 0.0;
        const int row_begin = static_cast<int>(col_.size());
        for (int k = start[i]; k < start[i + 1]; ++k) {
            const int j = index[k];
            if (j == i) a_ii = value[k];
            if (j >= i) continue;
            // L_ij = (A_ij - sum_m L_im L_jm) / L_jj over m < j in both rows.
            double s = value[k];
            int p = row_begin;
            int q = start_[static_cast<std::size_t>(j)];
            const int p_end = static_cast<int>(col_.size());
            const int q_end = start_[static_cast<std::size_t>(j) + 1];
            while (p < p_end && q < q_end) {
                const int cp = col_[static_cast<std::size_t>(p)];
                const int cq = col_[static_cast<std::size_t>(q)];
                if (cp == cq) {
                    s -= val_[static_cast<std::size_t>(p)] * val_[static_cast<std::size_t>(q)];
                    ++p;
                    ++q;
                } else if (cp < cq) {
                    ++p;
                } else {
                    ++q;
                }
            }
            col_.push_back(j);
            val_.push_back(s / diag_[static_cast<std::size_t>(j)]);
        }
        double d = a_ii;
        for (std::size_t k = static_cast<std::size_t>(row_begin); k < col_.size(); ++k)
            d -= val_[k] * val_[k];
        diag_[static_cast<std::size_t>(i)] = d > 1e-12 * a_ii ? std::sqrt(d) : std::sqrt(a_ii);
        start_[static_cast<std::size_t>(i) + 1] = static_cast<int>(col_.size());
    }
}

void Ic0Preconditioner::apply(double* x) const {
    for (int i = 0; i < n_; ++i) {  // L y = b
        double s = x[i];
        for (int k = start_[static_cast<std::size_t>(i)]; k < start_[static_cast<std::size_t>(i) + 1]; ++k)
            s -= val_[static_cast<std::size_t>(k)] * x[col_[static_cast<std::size_t>(k)]];
        x[i] = s / diag_[static_cast<std::size_t>(i)];
    }
    for (int i = n_ - 1; i >= 0; --i) {  // L^T x = y
        x[i] /= diag_[static_cast<std::size_t>(i)];
        const double xi = x[i];
        for (int k = start_[static_cast<std::size_t>(i)]; k < start_[static_cast<std::size_t>(i) + 1]; ++k)
            x[col_[static_cast<std::size_t>(k)]] -= val_[static_cast<std::size_t>(k)] * xi;
    }
}

}  // namespace roadfuse::mps::detail
