#pragma once
// Helpers for tests on hand-written G-code.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "gcode/analysis.hpp"
#include "gcode/reader.hpp"

namespace roadfuse::gcode::test {

/// Records every move and comment.
struct Recorder final : Handler {
    std::vector<Move> moves;
    std::vector<std::string> comments;
    int retracts = 0, recovers = 0;
    double dwell = 0;
    void on_move(const Move& m) override { moves.push_back(m); }
    void on_comment(std::string_view t, long) override { comments.emplace_back(t); }
    void on_dwell(double s, long) override { dwell += s; }
    void on_firmware_retract(bool r, long) override { (r ? retracts : recovers)++; }
};

inline Recorder read(const std::string& text, ParseStats* stats = nullptr) {
    Recorder r;
    auto s = read_text(text, r, "snippet.gcode");
    if (stats) *stats = s;
    return r;
}

inline double filament_area_mm2(double d_mm) { return std::numbers::pi / 4 * d_mm * d_mm; }

inline Options with_filament(double d_mm) {
    Options o;
    o.filament_diameter_m = d_mm * 1e-3;
    return o;
}

}  // namespace roadfuse::gcode::test
