// `roadfuse compare A B`: ZNCC (method paper Eq. 23) between a simulated silhouette and a
// photo (or its mask), after bringing both to one pixel size and aligning them.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "core/error.hpp"
#include "core/json_output.hpp"
#include "imaging/image.hpp"
#include "imaging/segment.hpp"
#include "imaging/zncc.hpp"

namespace roadfuse::cli {
namespace {

struct CompareCliOptions {
    std::string a;
    std::string b;
    std::optional<double> um_per_px_a;
    std::optional<double> um_per_px_b;
    bool mirror = false;
    bool segment = false;
    double min_overlap = 0.5;
    bool json = false;
};

std::optional<double> pixel_size(const std::string& path, const std::optional<double>& given,
                                 const char* option) {
    if (given) {
        if (!std::isfinite(*given) || *given <= 0.0)
            throw InputError({"", std::nullopt, option},
                             std::string(option) + " " + std::to_string(*given) +
                                 ": must be a positive finite number");
        return given;
    }
    if (const auto tags = imaging::pixel_size_from_tags(path)) return tags->um_per_px;
    return std::nullopt;
}

imaging::GreyImage load(const std::string& path, bool segment) {
    imaging::GreyImage g = imaging::load_grey(path);
    if (!segment) return g;
    try {
        return imaging::road_mask(imaging::segment_roads(g), g.width, g.height);
    } catch (const InputError& e) {
        throw InputError({path, std::nullopt, ""}, e.message());
    }
}

int run_compare(const CompareCliOptions& o) {
    const imaging::GreyImage a = load(o.a, o.segment);
    const imaging::GreyImage b = load(o.b, o.segment);
    imaging::CompareOptions c;
    c.um_per_px_a = pixel_size(o.a, o.um_per_px_a, "--um-per-px-a");
    c.um_per_px_b = pixel_size(o.b, o.um_per_px_b, "--um-per-px-b");
    c.try_mirror = o.mirror;
    c.min_overlap = o.min_overlap;
    if (c.um_per_px_a.has_value() != c.um_per_px_b.has_value())
        std::cerr << "roadfuse: warning: the pixel size of " << (c.um_per_px_a ? o.b : o.a)
                  << " is unknown: taken equal to the other image's\n";
    imaging::Comparison r;
    try {
        r = imaging::compare(a, b, c);
    } catch (const InputError& e) {
        throw InputError(e.message() + " (A = " + o.a + ", B = " + o.b + ")");
    }
    if (o.json) {
        nlohmann::json j = json_envelope();
        j["a"] = o.a;
        j["b"] = o.b;
        j["zncc"] = r.zncc;
        j["offset_px"] = {r.offset_x_px, r.offset_y_px};
        j["um_per_px"] = r.um_per_px ? nlohmann::json(*r.um_per_px) : nlohmann::json();
        j["mirrored"] = r.mirrored;
        j["scale_a"] = r.scale_a;
        j["overlap_px"] = {r.overlap_width_px, r.overlap_height_px};
        j["segmented"] = o.segment;
        print_json(j);
        return kOk;
    }
    std::cout << "zncc        " << fixed(r.zncc, 4) << "  (Eq. 23; 1 identical, -1 inverted)\n"
              << "offset      " << r.offset_x_px << ", " << r.offset_y_px
              << " px  (A's top-left corner in B)\n"
              << "pixel size  "
              << (r.um_per_px ? fixed(*r.um_per_px, 4) + " um/px" : std::string("unknown (taken equal)"))
              << (r.scale_a != 1.0 ? "  (A resampled by " + fixed(r.scale_a, 4) + ")" : "") << "\n"
              << "overlap     " << r.overlap_width_px << " x " << r.overlap_height_px << " px\n";
    if (o.mirror) std::cout << "mirrored    " << (r.mirrored ? "yes" : "no") << "\n";
    return kOk;
}

}  // namespace

void add_compare(CLI::App& app, Runner& run) {
    auto o = std::make_shared<CompareCliOptions>();
    auto* cmd = app.add_subcommand(
        "compare", "ZNCC (Eq. 23) between a simulated silhouette and a cross-section photo");
    cmd->add_option("A", o->a, "Simulated silhouette (e.g. silhouette.png from simulate)")->required();
    cmd->add_option("B", o->b, "Photo of the cross-section, or its mask")->required();
    cmd->add_option("--um-per-px-a", o->um_per_px_a, "Pixel size of A, micrometres (else its tags)");
    cmd->add_option("--um-per-px-b", o->um_per_px_b, "Pixel size of B, micrometres (else its tags)");
    cmd->add_flag("--mirror", o->mirror, "Also try A mirrored left to right; keep the better");
    cmd->add_flag("--segment", o->segment,
                  "Compare road masks: segment both images first (as calibrate --photo does)");
    cmd->add_option("--min-overlap", o->min_overlap,
                    "Smallest overlap tried when aligning, fraction of the smaller image")
        ->check(CLI::Range(0.05, 1.0))
        ->capture_default_str();
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([&run, o] { run = [o] { return run_compare(*o); }; });
}

}  // namespace roadfuse::cli
