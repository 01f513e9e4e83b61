#include "planning/spacing_search.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "core/error.hpp"

namespace roadfuse::planning {
namespace {

using geometry::GapMetrics;
using geometry::GapState;

// Evaluations by spacing, each computed once.
class Memo {
public:
    explicit Memo(const CrossSectionModel& m) : model_(m) {}
    const GapMetrics& at(double s) {
        auto it = cache_.find(s);
        if (it == cache_.end()) it = cache_.emplace(s, model_(s)).first;
        return it->second;
    }
    std::vector<Evaluation> all() const {
        std::vector<Evaluation> out;
        for (const auto& [s, g] : cache_) out.push_back({s, g});
        return out;
    }

private:
    const CrossSectionModel& model_;
    std::map<double, GapMetrics> cache_;
};

struct Bracket {
    double good;  ///< predicate holds
    double bad;   ///< predicate fails
};

std::string range_text(double lo, double hi) {
    std::ostringstream s;
    s << "[" << lo * 1e3 << ", " << hi * 1e3 << "] mm";
    return s.str();
}

// Where a bracket may be sought: [lo, hi], first step `step`.
struct Range {
    double lo;
    double hi;
    double step;
};

// Moves away from `from` in steps that double (up when the predicate holds there, else down)
// until the predicate changes.
template <class Pred>
Bracket bracket(Memo& memo, Pred ok, double from, const Range& range, const char* what) {
    const double lo = range.lo, hi = range.hi, step = range.step;
    if (ok(memo.at(from))) {
        double good = from;
        for (double d = step;; d *= 2.0) {
            const double s = std::min(from + d, hi);
            if (!ok(memo.at(s))) return {good, s};
            good = s;
            if (s >= hi) break;
        }
    } else {
        double bad = from;
        for (double d = step;; d *= 2.0) {
            const double s = std::max(from - d, lo);
            if (ok(memo.at(s))) return {s, bad};
            bad = s;
            if (s <= lo) break;
        }
    }
    std::ostringstream m;
    m << "spacing search: no spacing in " << range_text(lo, hi) << " where the " << what
      << " changes; rerun with a wider range or check the road (height, area)";
    throw NumericalError(m.str());
}

template <class Pred>
Bracket bisect(Memo& memo, Pred ok, Bracket b, double resolution) {
    while (std::abs(b.bad - b.good) > resolution) {
        const double mid = 0.5 * (b.good + b.bad);
        (ok(memo.at(mid)) ? b.good : b.bad) = mid;
    }
    return b;
}

void check_options(const SearchOptions& o) {
    auto bad = [](const char* key, double v, const char* rule) {
        std::ostringstream s;
        s << key << " " << v << ": " << rule;
        throw InputError({"", std::nullopt, key}, s.str());
    };
    if (!(o.start_m > 0.0) || !std::isfinite(o.start_m))
        bad("start_spacing_mm", o.start_m * 1e3, "must be positive");
    if (!(o.resolution_m > 0.0) || !std::isfinite(o.resolution_m))
        bad("--resolution", o.resolution_m * 1e3, "must be a positive length in mm");
    if (!(o.void_tolerance >= 0.0 && o.void_tolerance < 1.0))
        bad("--void-tolerance", o.void_tolerance, "must be a fraction in [0, 1)");
}

}  // namespace

bool fully_fused(const GapMetrics& g, double void_tolerance) {
    return g.state == GapState::fused && g.void_fraction <= void_tolerance;
}

SpacingSearch search_spacings(const CrossSectionModel& model, const SearchOptions& opt) {
    check_options(opt);
    const double lo = opt.min_spacing_m > 0.0 ? opt.min_spacing_m : opt.start_m / 20.0;
    const double hi = opt.max_spacing_m > 0.0 ? opt.max_spacing_m : opt.start_m * 4.0;
    const double step = std::max(opt.resolution_m, 0.05 * opt.start_m);
    Memo memo(model);
    auto joined = [](const GapMetrics& g) { return g.state != GapState::separated; };
    auto fused = [&](const GapMetrics& g) { return fully_fused(g, opt.void_tolerance); };

    const Bracket bc = bracket(memo, joined, opt.start_m, {lo, hi, step}, "joint");
    const Bracket c = bisect(memo, joined, bc, opt.resolution_m);
    // Full fusion can only hold at or below the critical spacing: start the search there,
    // bounded above by the first separated spacing.
    const Bracket bf = bracket(memo, fused, c.good, {lo, c.bad, step}, "full fusion");
    const Bracket f = bisect(memo, fused, bf, opt.resolution_m);
    return {c.good, f.good, memo.all()};
}

}  // namespace roadfuse::planning
