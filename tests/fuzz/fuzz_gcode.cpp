// libFuzzer entry: any bytes through the reader, roads, layers and pairs. Bad input may throw
// InputError; anything else (a crash, a sanitizer report, a non-finite result) is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.hpp"
#include "gcode/analysis.hpp"
#include "gcode/summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto a = roadfuse::gcode::analyze_text(text, {}, "fuzz.gcode");
        for (const auto& p : a.pairs)
            if (!std::isfinite(p.spacing_m) || !std::isfinite(p.delay_s) || p.overlap_m < 0)
                std::abort();
        for (const auto& l : a.layers)
            if (!std::isfinite(l.z_m) || !std::isfinite(l.height_m)) std::abort();
        (void)roadfuse::gcode::summarize(a);
    } catch (const roadfuse::InputError&) {
    }
    return 0;
}
