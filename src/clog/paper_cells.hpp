#pragma once
// The 12 cells of the seed document's Table 3 (PA-6, 120 Pa s, fibre diameter 7 um, nozzle
// 2 mm -> 0.45 mm), as stated in its prose and tabulated in shared/notes/seed-errata.md.
#include <vector>

namespace roadfuse::clog {

struct PaperCell {
    double length_m;
    double volume_fraction;
    bool bridging;  ///< the document's verdict for PA-6
};

/// L = 0.12, 0.24, 0.35, 0.45 mm by V_f = 13.34, 20.01, 26.68 %, row by row.
const std::vector<PaperCell>& paper_cells();

}  // namespace roadfuse::clog
