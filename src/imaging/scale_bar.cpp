#include "imaging/scale_bar.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace roadfuse::imaging {
namespace {

struct Candidate {
    cv::Rect box;
    bool bright;
};

// Bars in one polarity of a global Otsu split: thin, long, nearly fully filled boxes whose
// four corners belong to the object (a rounded road leaves its corners empty).
void collect(const cv::Mat& mask, bool bright, std::vector<Candidate>& out) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
    for (int i = 1; i < n; ++i) {
        const cv::Rect r(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        const double fill = stats.at<int>(i, cv::CC_STAT_AREA) / static_cast<double>(r.area());
        if (r.height < 2 || r.width < 6 * r.height || r.width < mask.cols / 25) continue;
        if (r.height > mask.rows / 10 || fill < 0.9) continue;
        // Corners checked two pixels in (one row in), so that blurred ends still count.
        const int xa = r.x + 2, xb = r.x + r.width - 3;
        const int ya = r.y + (r.height > 3 ? 1 : 0), yb = r.y + r.height - (r.height > 3 ? 2 : 1);
        const bool corners = labels.at<int>(ya, xa) == i && labels.at<int>(ya, xb) == i &&
                             labels.at<int>(yb, xa) == i && labels.at<int>(yb, xb) == i;
        if (corners) out.push_back({r, bright});
    }
}

// Sub-pixel position where `p` crosses `level` between indices `from` and `to` (stepping
// toward `to`), or `to` when it does not.
double crossing(const std::vector<double>& p, int from, int to, double level) {
    const int step = to > from ? 1 : -1;
    for (int i = from; i != to; i += step) {
        const double a = p[i] - level, b = p[i + step] - level;
        if ((a <= 0) != (b <= 0)) return i + step * (a / (a - b));
    }
    return to;
}

double mean_of(const std::vector<double>& p, int from, int to) {
    double s = 0;
    for (int i = from; i < to; ++i) s += p[i];
    return to > from ? s / (to - from) : 0.0;
}

double measure_length(const cv::Mat& f, const cv::Rect& r) {
    const int margin = 6;
    const int x0 = std::max(0, r.x - margin), x1 = std::min(f.cols, r.x + r.width + margin);
    const int y0 = r.height > 2 ? r.y + 1 : r.y, y1 = r.height > 2 ? r.y + r.height - 1 : r.y + r.height;
    std::vector<double> p(static_cast<std::size_t>(x1 - x0));
    for (int x = x0; x < x1; ++x) {
        double s = 0;
        for (int y = y0; y < y1; ++y) s += f.at<float>(y, x);
        p[static_cast<std::size_t>(x - x0)] = s / (y1 - y0);
    }
    const int in0 = r.x - x0 + 2, in1 = r.x - x0 + r.width - 2;
    std::vector<double> inside(p.begin() + in0, p.begin() + in1);
    std::nth_element(inside.begin(), inside.begin() + static_cast<long>(inside.size() / 2), inside.end());
    const double level_in = inside[inside.size() / 2];
    const int n = static_cast<int>(p.size());
    const int left_out = r.x - x0, right_out = n - (r.x - x0 + r.width);
    const double out_l = left_out >= 2 ? mean_of(p, 0, left_out - 1) : p.front();
    const double out_r = right_out >= 2 ? mean_of(p, n - right_out + 1, n) : p.back();
    const double left = crossing(p, 0, in0, 0.5 * (level_in + out_l));
    const double right = crossing(p, n - 1, in1, 0.5 * (level_in + out_r));
    return right - left;
}

}  // namespace

std::optional<ScaleBar> find_scale_bar(const GreyImage& image) {
    if (image.width < 16 || image.height < 16) return std::nullopt;
    const cv::Mat f(image.height, image.width, CV_32F, const_cast<float*>(image.pixels.data()));
    cv::Mat smooth, u8, bright;
    cv::GaussianBlur(f, smooth, cv::Size(0, 0), 0.8);
    double lo = 0, hi = 0;
    cv::minMaxLoc(smooth, &lo, &hi);
    if (!(hi - lo > 1e-3)) return std::nullopt;
    smooth.convertTo(u8, CV_8U, 255.0 / (hi - lo), -255.0 * lo / (hi - lo));
    cv::threshold(u8, bright, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    std::vector<Candidate> found;
    collect(bright, true, found);
    collect(~bright, false, found);
    if (found.empty()) return std::nullopt;
    const auto best = std::max_element(found.begin(), found.end(), [](auto& a, auto& b) {
        return a.box.width < b.box.width;
    });
    const cv::Rect r = best->box;
    return ScaleBar{measure_length(f, r), {r.x, r.y, r.x + r.width, r.y + r.height}};
}

}  // namespace roadfuse::imaging
