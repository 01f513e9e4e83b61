// Feature names of every slicer family mapped to one classification.
#include <string>

#include "gcode/analysis.hpp"

namespace roadfuse::gcode {

std::string_view kind_name(FeatureKind k) {
    switch (k) {
        case FeatureKind::OuterWall: return "outer wall";
        case FeatureKind::InnerWall: return "inner wall";
        case FeatureKind::SparseInfill: return "sparse infill";
        case FeatureKind::SolidInfill: return "solid infill";
        case FeatureKind::TopSurface: return "top surface";
        case FeatureKind::BottomSurface: return "bottom surface";
        case FeatureKind::Bridge: return "bridge";
        case FeatureKind::GapFill: return "gap fill";
        case FeatureKind::Skirt: return "skirt";
        case FeatureKind::Support: return "support";
        case FeatureKind::Other: return "other";
        case FeatureKind::Unknown: break;
    }
    return "unknown";
}

FeatureKind classify_feature(std::string_view name) {
    std::string s(name);
    for (char& c : s) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c + 32);
        if (c == '-' || c == '_') c = ' ';
    }
    auto has = [&](std::string_view w) { return s.find(w) != std::string::npos; };
    if (s.empty()) return FeatureKind::Unknown;
    if (has("skirt") || has("brim")) return FeatureKind::Skirt;
    if (has("support")) return FeatureKind::Support;
    if (has("overhang")) return FeatureKind::Other;
    if (has("bridge")) return FeatureKind::Bridge;
    if (has("gap")) return FeatureKind::GapFill;
    if (has("wall outer") || has("outer wall") || has("external perimeter") ||
        has("outer perimeter"))
        return FeatureKind::OuterWall;
    if (has("wall") || has("perimeter") || has("loop")) return FeatureKind::InnerWall;
    if (has("top") || has("ironing")) return FeatureKind::TopSurface;
    if (has("bottom")) return FeatureKind::BottomSurface;
    if (has("solid") || has("skin")) return FeatureKind::SolidInfill;
    if (has("infill") || s == "fill" || has("sparse")) return FeatureKind::SparseInfill;
    return FeatureKind::Other;
}

}  // namespace roadfuse::gcode
