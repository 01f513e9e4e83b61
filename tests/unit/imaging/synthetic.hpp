#pragma once
// Synthetic micrographs of polished road cross-sections with known geometry: rounded roads
// (stadiums when the corner radius is half the height), voids, noise, blur, uneven light,
// fibre specks, scratches and a scale bar. Shapes are drawn at 8x resolution and area-averaged,
// so edge pixels carry their true coverage.
#include <cmath>
#include <numbers>
#include <optional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "imaging/image.hpp"

namespace roadfuse::test {

struct SynthRoad {
    double cx, cy;          ///< centre, px
    double width, height;   ///< px
    double corner_radius;   ///< px; height / 2 gives a stadium
    double void_rx = 0;     ///< elliptical void at the centre, semi-axes in px (0: none)
    double void_ry = 0;

    double area_px() const {
        return width * height - (4.0 - std::numbers::pi) * corner_radius * corner_radius -
               std::numbers::pi * void_rx * void_ry;
    }
    double void_area_px() const { return std::numbers::pi * void_rx * void_ry; }
};

struct SynthBar {
    double x, y;            ///< left end and top, px
    double length;          ///< px
    double thickness;       ///< px
};

struct Micrograph {
    int width = 640;
    int height = 400;
    std::vector<SynthRoad> roads;
    double road_level = 0.78;
    double resin_level = 0.22;
    double noise = 0.03;        ///< Gaussian, standard deviation
    double blur = 1.2;          ///< Gaussian, sigma px (0: none)
    double light = 0.0;         ///< uneven light: relative brightness range across the field
    int specks = 0;             ///< fibre specks on the roads
    int scratches = 0;          ///< polishing scratches across the field
    std::optional<SynthBar> bar;
    unsigned seed = 1;
};

inline std::vector<cv::Point> rounded_rect(const SynthRoad& r, double ss, int shift_bits) {
    std::vector<cv::Point> pts;
    const double f = ss * (1 << shift_bits);
    const double hw = r.width / 2 - r.corner_radius, hh = r.height / 2 - r.corner_radius;
    const double cxs[4] = {r.cx + hw, r.cx - hw, r.cx - hw, r.cx + hw};
    const double cys[4] = {r.cy + hh, r.cy + hh, r.cy - hh, r.cy - hh};
    for (int q = 0; q < 4; ++q)
        for (int k = 0; k <= 64; ++k) {
            const double a = (q + k / 64.0) * std::numbers::pi / 2;
            pts.push_back({static_cast<int>(std::lround((cxs[q] + r.corner_radius * std::cos(a)) * f)),
                           static_cast<int>(std::lround((cys[q] + r.corner_radius * std::sin(a)) * f))});
        }
    return pts;
}

/// Coverage in [0, 1] of the roads (and of the bar, in its own map).
inline cv::Mat coverage(const Micrograph& m, bool bar) {
    constexpr int ss = 8, shift = 3;
    cv::Mat hi = cv::Mat::zeros(m.height * ss, m.width * ss, CV_8U);
    const double f = ss * (1 << shift);
    if (bar && m.bar) {
        const auto& b = *m.bar;
        std::vector<cv::Point> box{{static_cast<int>(std::lround(b.x * f)), static_cast<int>(std::lround(b.y * f))},
                                   {static_cast<int>(std::lround((b.x + b.length) * f)), static_cast<int>(std::lround(b.y * f))},
                                   {static_cast<int>(std::lround((b.x + b.length) * f)), static_cast<int>(std::lround((b.y + b.thickness) * f))},
                                   {static_cast<int>(std::lround(b.x * f)), static_cast<int>(std::lround((b.y + b.thickness) * f))}};
        cv::fillPoly(hi, std::vector<std::vector<cv::Point>>{box}, 255, cv::LINE_8, shift);
    }
    if (!bar)
        for (const auto& r : m.roads) {
            cv::fillPoly(hi, std::vector<std::vector<cv::Point>>{rounded_rect(r, ss, shift)}, 255,
                         cv::LINE_8, shift);
            if (r.void_rx > 0)
                cv::ellipse(hi, cv::Point(static_cast<int>(std::lround(r.cx * f)), static_cast<int>(std::lround(r.cy * f))),
                            cv::Size(static_cast<int>(std::lround(r.void_rx * f)), static_cast<int>(std::lround(r.void_ry * f))),
                            0, 0, 360, 0, cv::FILLED, cv::LINE_8, shift);
        }
    cv::Mat lo;
    cv::resize(hi, lo, cv::Size(m.width, m.height), 0, 0, cv::INTER_AREA);
    lo.convertTo(lo, CV_32F, 1.0 / 255.0);
    return lo;
}

/// The micrograph as grey values in [0, 1].
inline cv::Mat render(const Micrograph& m) {
    std::mt19937 rng(m.seed);
    const cv::Mat roads = coverage(m, false);
    cv::Mat img = m.resin_level + (m.road_level - m.resin_level) * roads;
    std::uniform_real_distribution<double> u(0, 1);
    // Fibre specks: short dark or bright ellipses on the roads.
    for (int i = 0; i < m.specks && !m.roads.empty(); ++i) {
        const auto& r = m.roads[static_cast<std::size_t>(i) % m.roads.size()];
        const cv::Point c(static_cast<int>(r.cx + (u(rng) - 0.5) * 0.8 * r.width),
                          static_cast<int>(r.cy + (u(rng) - 0.5) * 0.7 * r.height));
        const double v = u(rng) < 0.5 ? m.resin_level : std::min(1.0, m.road_level + 0.2);
        cv::ellipse(img, c, cv::Size(2 + static_cast<int>(u(rng) * 3), 1), u(rng) * 180, 0, 360,
                    v, cv::FILLED, cv::LINE_AA);
    }
    // Polishing scratches: long thin lines of either sign across everything.
    for (int i = 0; i < m.scratches; ++i) {
        const cv::Point a(static_cast<int>(u(rng) * m.width), 0), b(static_cast<int>(u(rng) * m.width), m.height - 1);
        cv::Mat line = cv::Mat::zeros(img.size(), CV_32F);
        cv::line(line, a, b, 1.0, 1, cv::LINE_AA);
        img += (i % 2 ? 0.15 : -0.15) * line;
    }
    if (m.bar) {
        const cv::Mat bar = coverage(m, true);
        img = img.mul(1.0 - bar) + 1.0 * bar;
        cv::putText(img, "200 um", cv::Point(static_cast<int>(m.bar->x), static_cast<int>(m.bar->y - 8)),
                    cv::FONT_HERSHEY_SIMPLEX, 0.5, 1.0, 1, cv::LINE_AA);
    }
    if (m.blur > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), m.blur);
    if (m.light != 0) {
        cv::Mat l(img.size(), CV_32F);
        for (int y = 0; y < img.rows; ++y)
            for (int x = 0; x < img.cols; ++x) {
                const double xs = 2.0 * x / img.cols - 1, ys = 2.0 * y / img.rows - 1;
                l.at<float>(y, x) = static_cast<float>(1.0 + 0.5 * m.light * xs - 0.25 * m.light * (xs * xs + ys * ys));
            }
        img = img.mul(l);
    }
    cv::Mat n(img.size(), CV_32F);
    cv::RNG grain(m.seed);
    grain.fill(n, cv::RNG::NORMAL, 0.0, m.noise);
    img += n;
    cv::Mat lo = cv::max(img, 0.0);
    return cv::min(lo, 1.0);
}

inline imaging::GreyImage to_grey(const cv::Mat& f) {
    const cv::Mat c = f.clone();
    return imaging::make_grey(c.cols, c.rows, c.ptr<float>());
}

}  // namespace roadfuse::test
