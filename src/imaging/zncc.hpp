#pragma once
// Zero-mean normalised cross-correlation, method paper Eq. 23 ("2D Fusion Simulations and
// Experimental Confirmations of Print Paths Using Composite Particles with Particle Method for
// Fused Filament Fabrication", Sec. 4, Table 2):
//   S = sum (g - mean g)(f - mean f) / sqrt(sum (g - mean g)^2 sum (f - mean f)^2),
// and the comparison of a simulated silhouette with a photo: both brought to one pixel size,
// aligned over translation (and optionally a mirror) by normalised template matching.
#include <optional>

#include "imaging/image.hpp"

namespace roadfuse::imaging {

/// Eq. 23 over two images of the same size. Throws InputError when the sizes differ or
/// either image has no variance (ZNCC is undefined there). The result is clamped to [-1, 1].
double zncc(const GreyImage& g, const GreyImage& f);

/// `image` resampled by `factor` (area averaging when shrinking, bilinear when enlarging).
GreyImage resample(const GreyImage& image, double factor);

/// `image` mirrored left to right.
GreyImage mirrored(const GreyImage& image);

struct CompareOptions {
    std::optional<double> um_per_px_a;
    std::optional<double> um_per_px_b;
    bool try_mirror = false;
    double min_overlap = 0.5;  ///< smallest overlap tried, as a fraction of the smaller image
};

struct Comparison {
    double zncc;                    ///< Eq. 23 over the overlap at the best alignment
    int offset_x_px;                ///< position of A's top-left corner in B, in B's pixels
    int offset_y_px;
    std::optional<double> um_per_px;  ///< the common pixel size (B's), when known
    bool mirrored;                  ///< A was mirrored for the best match
    double scale_a;                 ///< factor A was resampled by
    int overlap_width_px;
    int overlap_height_px;
};

/// Compares A (a simulation) with B (a photo or its mask). A is resampled to B's pixel size
/// when both are known; then every translation that overlaps at least `min_overlap` of the
/// smaller image is scored, and the one with the largest |ZNCC| wins (so a contrast
/// inversion shows as a negative score instead of being hidden by a shifted match).
/// Throws InputError for an image without variance or too small to compare.
Comparison compare(const GreyImage& a, const GreyImage& b, const CompareOptions& options = {});

}  // namespace roadfuse::imaging
