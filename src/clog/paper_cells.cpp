#include "clog/paper_cells.hpp"

namespace roadfuse::clog {

const std::vector<PaperCell>& paper_cells() {
    static const std::vector<PaperCell> cells = {
        {0.12e-3, 0.1334, false}, {0.12e-3, 0.2001, false}, {0.12e-3, 0.2668, false},
        {0.24e-3, 0.1334, false}, {0.24e-3, 0.2001, false}, {0.24e-3, 0.2668, true},
        {0.35e-3, 0.1334, false}, {0.35e-3, 0.2001, true},  {0.35e-3, 0.2668, true},
        {0.45e-3, 0.1334, true},  {0.45e-3, 0.2001, true},  {0.45e-3, 0.2668, true}};
    return cells;
}

}  // namespace roadfuse::clog
