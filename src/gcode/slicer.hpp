#pragma once
// Which slicer wrote a file, and what its settings block says it intended. Values are in SI;
// the whole block is also kept as written (`raw`) for later checks.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace roadfuse::gcode {

enum class SlicerFamily {
    Unknown,
    PrusaSlicer,
    SuperSlicer,
    OrcaSlicer,
    BambuStudio,
    Slic3r,
    Cura,        ///< CuraEngine (Cura 2+, and CuraEngine 15.04 UltiGCode)
    CuraLegacy,  ///< Python Cura (2013)
    IdeaMaker,
    KISSlicer,
    Simplify3D,
    KiriMoto,
};

std::string_view family_name(SlicerFamily f);

/// The flow model a slicer uses to turn width w and height h into an area per length:
/// Stadium h (w - h (1 - pi/4)) (PrusaSlicer family, Slic3r 1.x), Rectangle w h (Cura,
/// ideaMaker, KISSlicer, Simplify3D, Slic3r 0.9), Ellipse pi w h / 4 (Kiri:Moto). The last two
/// were read off the corpus files (areas within 0.3 %).
enum class FlowModel { Stadium, Rectangle, Ellipse };

/// Area per length of a road of width w and height h under `model`, m^2.
double model_area_m2(FlowModel model, double w, double h);

/// What the settings block says (missing values stay empty).
struct SlicerSettings {
    std::optional<double> filament_diameter_m;
    std::optional<double> nozzle_diameter_m;
    std::optional<double> layer_height_m;
    std::optional<double> first_layer_height_m;
    std::optional<double> flow_multiplier;  ///< extrusion multiplier / flow ratio, 1 = none
    /// Extrusion widths by the slicer's own key (m), e.g. {"perimeter_extrusion_width", 6e-4}.
    std::vector<std::pair<std::string, double>> widths_m;
    /// Every "key = value" of the settings block as written.
    std::vector<std::pair<std::string, std::string>> raw;

    /// The raw value of `key`, or empty.
    std::optional<std::string> get(std::string_view key) const;
    std::optional<double> width(std::string_view key) const;
};

struct SlicerInfo {
    SlicerFamily family = SlicerFamily::Unknown;
    std::string name;          ///< family_name(family), empty when unknown
    std::string version;
    std::string flavor;        ///< firmware flavour as stated (marlin2, klipper, UltiGCode, ...)
    bool volumetric_e = false; ///< E values are mm^3 (UltiGCode, use_volumetric_e = 1)
    FlowModel flow_model = FlowModel::Stadium;
    SlicerSettings settings;
};

/// Reads slicer identification and settings from full-line comments, in file order.
class SettingsReader {
public:
    /// `text` is the comment after ';'.
    void comment(std::string_view text);
    /// Call once after the last line: resolves derived values (Cura profile strings, ...).
    SlicerInfo finish();
    const SlicerInfo& info() const { return info_; }

private:
    void identify(std::string_view t);
    void key_value(std::string_view key, std::string_view value);
    SlicerInfo info_;
    std::string cura_setting3_;  ///< the ;SETTING_3 payload, joined
    std::string cura_profile_;   ///< base64 of ;CURA_PROFILE_STRING:
    bool identified_ = false;
    bool from_profile_string_ = false;
    long comments_seen_ = 0;
};

/// Decodes a legacy Cura profile string (base64 of zlib data, "key=value" separated by '\b').
/// Returns the pairs, or nothing when the text is not a valid profile.
std::vector<std::pair<std::string, std::string>> decode_cura_profile(std::string_view base64);

}  // namespace roadfuse::gcode
