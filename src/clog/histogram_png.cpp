#include "clog/histogram_png.hpp"

#include <algorithm>
#include <cstdio>

#include "imaging/canvas.hpp"

namespace roadfuse::clog {

void write_orientation_png(const OrientationHistogram& h, const std::string& title,
                           const std::string& path) {
    using imaging::PixelPoint;
    const int w = 480, ht = 320, left = 50, bottom = 270, top = 50;
    imaging::Canvas c(w, ht);
    const imaging::Rgb black{0, 0, 0}, grey{200, 200, 200};
    c.text({10, 25}, title, black, 0.5);
    const double peak = std::max(0.5, *std::max_element(h.begin(), h.end()));
    for (int k = 0; k <= 5; ++k) {
        const double f = peak * k / 5.0;
        const double y = bottom - (bottom - top) * f / peak;
        c.line({static_cast<double>(left), y}, {static_cast<double>(w - 20), y}, grey);
        char label[16];
        std::snprintf(label, sizeof label, "%.0f%%", 100.0 * f);
        c.text({5, y + 4}, label, black, 0.35);
    }
    const char* names[4] = {"0-15", "15-30", "30-45", "45-90"};
    const double slot = (w - 20 - left) / 4.0;
    for (int k = 0; k < 4; ++k) {
        const double x0 = left + k * slot + 0.15 * slot, x1 = left + (k + 1) * slot - 0.15 * slot;
        const double y = bottom - (bottom - top) * h[k] / peak;
        c.rectangle({x0, y}, {x1, static_cast<double>(bottom)}, imaging::colour_map(k / 3.0), true);
        char label[16];
        std::snprintf(label, sizeof label, "%.1f%%", 100.0 * h[k]);
        c.text({x0, y - 5}, label, black, 0.35);
        c.text({x0 + 5, bottom + 18.0}, names[k], black, 0.4);
    }
    c.text({left + 60.0, bottom + 40.0}, "angle from the nozzle axis (deg)", black, 0.4);
    c.line({static_cast<double>(left), static_cast<double>(bottom)},
           {static_cast<double>(w - 20), static_cast<double>(bottom)}, black, 1);
    c.save_png(path);
}

}  // namespace roadfuse::clog
