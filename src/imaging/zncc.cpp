#include "imaging/zncc.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace roadfuse::imaging {
namespace {

cv::Mat view(const GreyImage& g) {
    return cv::Mat(g.height, g.width, CV_32F, const_cast<float*>(g.pixels.data()));
}

GreyImage from(const cv::Mat& m) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    return make_grey(c.cols, c.rows, c.ptr<float>());
}

// Eq. 23 in double precision over two equally sized float matrices; nullopt without variance.
std::optional<double> zncc_mats(const cv::Mat& g, const cv::Mat& f) {
    const double mg = cv::mean(g)[0], mf = cv::mean(f)[0];
    double sgf = 0, sgg = 0, sff = 0;
    for (int y = 0; y < g.rows; ++y) {
        const float* pg = g.ptr<float>(y);
        const float* pf = f.ptr<float>(y);
        for (int x = 0; x < g.cols; ++x) {
            const double dg = pg[x] - mg, df = pf[x] - mf;
            sgf += dg * df;
            sgg += dg * dg;
            sff += df * df;
        }
    }
    const double n = static_cast<double>(g.total());
    // Variance below (1e-4 of full scale)^2 per pixel is treated as none.
    if (sgg <= 1e-8 * n || sff <= 1e-8 * n) return std::nullopt;
    return std::clamp(sgf / std::sqrt(sgg * sff), -1.0, 1.0);
}

void require_variance(const cv::Mat& m, const char* which) {
    cv::Scalar mean, sd;
    cv::meanStdDev(m, mean, sd);
    if (!(sd[0] > 1e-4))
        throw InputError(std::string("image ") + which +
                         " has no variance (a uniform grey): ZNCC is undefined for it");
}

struct Match {
    double score = 0;  // signed ZNCC
    cv::Point offset;  // top-left of the template in the search image
};

// Best |ZNCC| of `t` over `s` at every offset where the overlap covers at least `min_overlap`
// of the smaller extent in each direction. Both are padded so that partial overlaps count; a
// window without variance is skipped, and the final score is Eq. 23 on the overlap alone.
Match best_match(const cv::Mat& t, const cv::Mat& s, double min_overlap) {
    const int px = static_cast<int>(std::floor((1.0 - min_overlap) * std::min(t.cols, s.cols)));
    const int py = static_cast<int>(std::floor((1.0 - min_overlap) * std::min(t.rows, s.rows)));
    // Search image padded so the template can hang over each side by (px, py), and also be
    // placed anywhere when it is larger than the search image.
    const int ex = std::max(0, t.cols - s.cols), ey = std::max(0, t.rows - s.rows);
    const double fill = cv::mean(s)[0];
    cv::Mat padded;
    cv::copyMakeBorder(s, padded, py + ey, py + ey, px + ex, px + ex, cv::BORDER_CONSTANT,
                       cv::Scalar(fill));
    cv::Mat r;
    cv::matchTemplate(padded, t, r, cv::TM_CCOEFF_NORMED);
    std::vector<std::pair<double, cv::Point>> ranked;
    for (int y = 0; y < r.rows; ++y)
        for (int x = 0; x < r.cols; ++x) {
            const float v = r.at<float>(y, x);
            if (std::isfinite(v)) ranked.push_back({std::abs(v), {x, y}});
        }
    std::sort(ranked.begin(), ranked.end(), [](auto& a, auto& b) { return a.first > b.first; });
    Match best;
    double best_abs = -1;
    // The padded correlation ranks the offsets; the few best are rescored on the overlap.
    for (std::size_t k = 0; k < std::min<std::size_t>(ranked.size(), 8); ++k) {
        const cv::Point o = ranked[k].second - cv::Point(px + ex, py + ey);
        const cv::Rect in_s = cv::Rect(o.x, o.y, t.cols, t.rows) & cv::Rect(0, 0, s.cols, s.rows);
        if (in_s.area() == 0) continue;
        const cv::Rect in_t = in_s - o;
        const auto z = zncc_mats(t(in_t), s(in_s));
        if (z && std::abs(*z) > best_abs) {
            best_abs = std::abs(*z);
            best = {*z, o};
        }
    }
    if (best_abs < 0) throw InputError("no overlap of the two images has variance in both");
    return best;
}

}  // namespace

double zncc(const GreyImage& g, const GreyImage& f) {
    if (g.width != f.width || g.height != f.height)
        throw InputError("ZNCC needs images of one size: " + std::to_string(g.width) + " x " +
                         std::to_string(g.height) + " and " + std::to_string(f.width) + " x " +
                         std::to_string(f.height) + " px");
    require_variance(view(g), "A");
    require_variance(view(f), "B");
    const auto z = zncc_mats(view(g), view(f));
    if (!z) throw InputError("an image has no variance: ZNCC is undefined");
    return *z;
}

GreyImage resample(const GreyImage& image, double factor) {
    if (!(factor > 0) || !std::isfinite(factor))
        throw InputError("resampling factor must be positive");
    const int w = std::max(1, static_cast<int>(std::lround(image.width * factor)));
    const int h = std::max(1, static_cast<int>(std::lround(image.height * factor)));
    cv::Mat out;
    cv::resize(view(image), out, cv::Size(w, h), 0, 0,
               factor < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
    return from(out);
}

GreyImage mirrored(const GreyImage& image) {
    cv::Mat out;
    cv::flip(view(image), out, 1);
    return from(out);
}

Comparison compare(const GreyImage& a_in, const GreyImage& b, const CompareOptions& o) {
    Comparison c{};
    c.scale_a = 1.0;
    if (o.um_per_px_a && o.um_per_px_b) c.scale_a = *o.um_per_px_a / *o.um_per_px_b;
    c.um_per_px = o.um_per_px_b ? o.um_per_px_b : o.um_per_px_a;
    const GreyImage a = c.scale_a == 1.0 ? a_in : resample(a_in, c.scale_a);
    if (std::min({a.width, a.height, b.width, b.height}) < 4)
        throw InputError("images must be at least 4 x 4 px at the common pixel size");
    require_variance(view(a), "A");
    require_variance(view(b), "B");
    const double min_overlap = std::clamp(o.min_overlap, 0.05, 1.0);
    Match m = best_match(view(a), view(b), min_overlap);
    c.mirrored = false;
    if (o.try_mirror) {
        const GreyImage am = mirrored(a);
        const Match mm = best_match(view(am), view(b), min_overlap);
        if (std::abs(mm.score) > std::abs(m.score)) {
            m = mm;
            c.mirrored = true;
        }
    }
    c.zncc = m.score;
    c.offset_x_px = m.offset.x;
    c.offset_y_px = m.offset.y;
    const cv::Rect in_b = cv::Rect(m.offset.x, m.offset.y, a.width, a.height) &
                          cv::Rect(0, 0, b.width, b.height);
    c.overlap_width_px = in_b.width;
    c.overlap_height_px = in_b.height;
    return c;
}

}  // namespace roadfuse::imaging
