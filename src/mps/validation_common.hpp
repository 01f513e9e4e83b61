#pragma once
// Shared pieces of the validation cases (internal to the module).
#include <chrono>
#include <cmath>

#include "mps/lattice.hpp"
#include "mps/solver.hpp"
#include "mps/validation.hpp"

namespace roadfuse::mps::validation {

/// One of three values by fidelity.
template <class T>
T by_fidelity(Fidelity f, T ci, T def, T fine) {
    return f == Fidelity::Ci ? ci : (f == Fidelity::Default ? def : fine);
}

/// Steps until t_end, calling on_step(state) after each step; returns the step count.
template <class F>
long run_until(State& s, const Params& p, Workspace& w, double t_end, F&& on_step) {
    long steps = 0;
    while (s.time_s < t_end * (1.0 - 1e-12)) {
        step(s, p, w);
        ++steps;
        on_step(s, w);
    }
    return steps;
}

class Stopwatch {
public:
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Averages of a value over lattice rows (y bins of width l0 starting at y0).
struct RowAverage {
    double y0;
    double l0;
    std::vector<double> sum;
    std::vector<double> count;

    RowAverage(double y0_, double l0_, int rows)
        : y0(y0_), l0(l0_), sum(static_cast<std::size_t>(rows), 0.0),
          count(static_cast<std::size_t>(rows), 0.0) {}
    void add(double y, double v) {
        const int k = static_cast<int>(std::floor((y - y0) / l0));
        if (k < 0 || k >= static_cast<int>(sum.size())) return;
        sum[static_cast<std::size_t>(k)] += v;
        count[static_cast<std::size_t>(k)] += 1.0;
    }
    double mean(std::size_t k) const { return count[k] > 0 ? sum[k] / count[k] : 0.0; }
    double centre(std::size_t k) const { return y0 + (static_cast<double>(k) + 0.5) * l0; }
};

void finish(CaseResult& r, const State& s, long steps, const Stopwatch& clock);

CaseResult hydrostatic(const CaseOptions& o);
CaseResult poiseuille(const CaseOptions& o, bool carreau);
CaseResult dambreak(const CaseOptions& o);
CaseResult droplet(const CaseOptions& o);
CaseResult stefan(const CaseOptions& o);
CaseResult conduction(const CaseOptions& o);

}  // namespace roadfuse::mps::validation
