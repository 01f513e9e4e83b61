#pragma once
// Assembly of one row of a symmetric MPS system in compressed rows: the off-diagonal entries
// arrive in ascending column order (neighbour lists are sorted and unknowns numbered in
// particle order), the diagonal is inserted in its place.
#include <vector>

#include "mps/linear_solver.hpp"

namespace roadfuse::mps::detail {

struct RowBuilder {
    std::vector<int> cols;
    std::vector<double> vals;

    void reset() {
        cols.clear();
        vals.clear();
    }
    void add(int col, double v) {
        cols.push_back(col);
        vals.push_back(v);
    }
    void emit(CsrMatrix& m, int row, double diagonal) const {
        bool placed = false;
        for (std::size_t k = 0; k < cols.size(); ++k) {
            if (!placed && cols[k] > row) {
                m.push(row, diagonal);
                placed = true;
            }
            m.push(cols[k], vals[k]);
        }
        if (!placed) m.push(row, diagonal);
        m.end_row();
    }
};

/// Numbers the flagged particles 0..k-1 in particle order (others -1); returns k.
inline int number_unknowns(const std::vector<std::uint8_t>& flag, std::vector<int>& unknown) {
    unknown.assign(flag.size(), -1);
    int k = 0;
    for (std::size_t i = 0; i < flag.size(); ++i)
        if (flag[i]) unknown[i] = k++;
    return k;
}

}  // namespace roadfuse::mps::detail
