#include "mps/validation.hpp"

#include <iomanip>
#include <sstream>

#include "core/error.hpp"
#include "mps/validation_common.hpp"

namespace roadfuse::mps {

std::vector<std::string> case_names() {
    return {"hydrostatic", "poiseuille", "poiseuille-carreau", "dambreak",
            "droplet",     "stefan",     "conduction"};
}

CaseResult run_case(const std::string& name, const CaseOptions& o) {
    if (name == "hydrostatic") return validation::hydrostatic(o);
    if (name == "poiseuille") return validation::poiseuille(o, false);
    if (name == "poiseuille-carreau") return validation::poiseuille(o, true);
    if (name == "dambreak") return validation::dambreak(o);
    if (name == "droplet") return validation::droplet(o);
    if (name == "stefan") return validation::stefan(o);
    if (name == "conduction") return validation::conduction(o);
    std::string all;
    for (const auto& c : case_names()) all += (all.empty() ? "" : ", ") + c;
    throw InputError(SourceLocation{"", std::nullopt, "case"},
                     "unknown validation case '" + name + "' (cases: " + all + ")");
}

std::string series_csv(const Series& s) {
    std::ostringstream o;
    for (std::size_t c = 0; c < s.columns.size(); ++c) o << (c ? "," : "") << s.columns[c];
    o << "\n" << std::setprecision(10);
    for (const auto& row : s.rows) {
        for (std::size_t c = 0; c < row.size(); ++c) o << (c ? "," : "") << row[c];
        o << "\n";
    }
    return o.str();
}

Fidelity parse_fidelity(const std::string& text) {
    if (text == "ci") return Fidelity::Ci;
    if (text == "default") return Fidelity::Default;
    if (text == "fine") return Fidelity::Fine;
    throw InputError(SourceLocation{"", std::nullopt, "--fidelity"},
                     "--fidelity '" + text + "': allowed ci, default, fine");
}

const char* fidelity_name(Fidelity f) {
    switch (f) {
        case Fidelity::Ci: return "ci";
        case Fidelity::Default: return "default";
        case Fidelity::Fine: return "fine";
    }
    return "?";
}

namespace validation {

void finish(CaseResult& r, const State& s, long steps, const Stopwatch& clock) {
    r.passed = std::isfinite(r.error) && r.error <= r.tolerance;
    for (auto& c : r.criteria) {
        c.passed = std::isfinite(c.error) && c.error <= c.tolerance;
        r.passed = r.passed && c.passed;
    }
    r.particles = s.particles.size();
    r.steps = steps;
    r.wall_s = clock.seconds();
}

}  // namespace validation
}  // namespace roadfuse::mps
