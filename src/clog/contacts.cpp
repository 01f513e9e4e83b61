#include "clog/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace roadfuse::clog {

SegmentPair closest_points(const Rod& a, double ha, const Rod& b, double hb) {
    const Eigen::Vector3d d1 = ha * a.p, d2 = hb * b.p, r = a.x - b.x;
    const double aa = d1.squaredNorm(), e = d2.squaredNorm(), bb = d1.dot(d2);
    const double c = d1.dot(r), f = d2.dot(r);
    const double denom = aa * e - bb * bb;
    double u = denom > 1e-12 * aa * e ? std::clamp((bb * f - c * e) / denom, -1.0, 1.0) : 0.0;
    double v = (bb * u + f) / e;
    if (v < -1.0 || v > 1.0) {
        v = std::clamp(v, -1.0, 1.0);
        u = std::clamp((bb * v - c) / aa, -1.0, 1.0);
    }
    const double dist = (r + u * d1 - v * d2).norm();
    return {u * ha, v * hb, dist};
}

WallHit wall_overlap(const Profile& wall, const Eigen::Vector3d& q, double radius) {
    const double r = std::hypot(q.x(), q.y());
    const double big_r = wall.radius(q.z());
    const double s = wall.slope(q.z());
    const double nrm = std::sqrt(1.0 + s * s);
    WallHit h;
    h.depth = radius - (big_r - r) / nrm;
    const Eigen::Vector3d er = r > 0.0 ? Eigen::Vector3d(q.x() / r, q.y() / r, 0.0)
                                       : Eigen::Vector3d(1.0, 0.0, 0.0);
    h.normal = -(er - s * Eigen::Vector3d::UnitZ()) / nrm;
    return h;
}

std::vector<std::pair<int, int>> candidate_pairs(const std::vector<Rod>& rods, const RodModel& m,
                                                 double margin_m, const std::vector<int>& query) {
    std::vector<std::pair<int, int>> out;
    if (rods.size() < 2 || query.empty()) return out;
    const double h = m.half_segment;
    const int nc = std::max(1, static_cast<int>(std::ceil(2.0 * h / (8.0 * m.radius))));
    const double rho = h / nc + m.radius;
    const double reach = 2.0 * rho + margin_m;
    const std::size_t n = rods.size();
    std::vector<Eigen::Vector3d> chunk(n * nc);
    Eigen::Vector3d lo = rods[0].x, hi = rods[0].x;
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < nc; ++k) {
            const double s = -h + (k + 0.5) * (2.0 * h / nc);
            chunk[i * nc + k] = rods[i].x + s * rods[i].p;
            lo = lo.cwiseMin(chunk[i * nc + k]);
            hi = hi.cwiseMax(chunk[i * nc + k]);
        }
    }
    const Eigen::Array3i dims = (((hi - lo) / reach).array().floor().cast<int>() + 1);
    auto cell_of = [&](const Eigen::Vector3d& c) {
        return Eigen::Array3i(((c - lo) / reach).array().floor().cast<int>().min(dims - 1));
    };
    auto index = [&](const Eigen::Array3i& k) {
        return (static_cast<long>(k.z()) * dims.y() + k.y()) * dims.x() + k.x();
    };
    const long ncell = static_cast<long>(dims.x()) * dims.y() * dims.z();
    std::vector<int> start(ncell + 1, 0), order(chunk.size());
    std::vector<long> cell(chunk.size());
    for (std::size_t q = 0; q < chunk.size(); ++q) {
        cell[q] = index(cell_of(chunk[q]));
        ++start[cell[q] + 1];
    }
    for (long c = 0; c < ncell; ++c) start[c + 1] += start[c];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t q = 0; q < chunk.size(); ++q) order[fill[cell[q]]++] = static_cast<int>(q);
    std::vector<char> queried(n, 0);
    for (int i : query) queried[i] = 1;
    std::vector<int> seen(n, -1);
    const double reach2 = reach * reach;
    for (int i : query) {
        for (int k = 0; k < nc; ++k) {
            const Eigen::Vector3d& a = chunk[static_cast<std::size_t>(i) * nc + k];
            const Eigen::Array3i ca = cell_of(a);
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const Eigen::Array3i cb = ca + Eigen::Array3i(dx, dy, dz);
                        if ((cb < 0).any() || (cb >= dims).any()) continue;
                        const long id = index(cb);
                        for (int q = start[id]; q < start[id + 1]; ++q) {
                            const int j = order[q] / nc;
                            if (j == i || seen[j] == i || (queried[j] && j < i)) continue;
                            if ((a - chunk[order[q]]).squaredNorm() > reach2) continue;
                            seen[j] = i;
                            out.emplace_back(std::min(i, j), std::max(i, j));
                        }
                    }
        }
    }
    return out;
}

namespace {

struct WallContact { int rod; double s; };

// Removes the tangential slip of a contact point pair (relative displacement `slip` over the
// step) up to mu x depth, along t = -slip_t / |slip_t|.
void friction(const RodModel& m, Rod& a, double sa, Rod* b, double sb, const Eigen::Vector3d& n,
              const Eigen::Vector3d& slip, double limit) {
    const Eigen::Vector3d st = slip - slip.dot(n) * n;
    const double mag = st.norm();
    if (mag <= 0.0 || limit <= 0.0) return;
    const Eigen::Vector3d t = -st / mag;
    const double corr = std::min(mag, limit);
    const double w = point_mobility(m, a, sa, t) + (b ? point_mobility(m, *b, sb, t) : 0.0);
    const double lambda = corr / w;
    apply_impulse(m, a, sa, t, lambda);
    if (b) apply_impulse(m, *b, sb, -t, lambda);
}

double sweep_wall(std::vector<Rod>& rods, const std::vector<Rod>& start,
                  const std::vector<WallContact>& wc, const RodModel& m, const Profile& wall,
                  const ContactParams& p) {
    double worst = 0.0;
    for (const auto& c : wc) {
        Rod& r = rods[c.rod];
        const WallHit h = wall_overlap(wall, r.x + c.s * r.p, m.radius);
        if (h.depth <= 0.0) continue;
        worst = std::max(worst, h.depth);
        apply_impulse(m, r, c.s, h.normal, h.depth / point_mobility(m, r, c.s, h.normal));
        const Rod& r0 = start[c.rod];
        const Eigen::Vector3d slip = (r.x + c.s * r.p) - (r0.x + c.s * r0.p);
        friction(m, r, c.s, nullptr, 0.0, h.normal, slip, p.friction_wall * h.depth);
    }
    return worst;
}

double sweep_rods(std::vector<Rod>& rods, const std::vector<Rod>& start,
                  const std::vector<std::pair<int, int>>& pairs, const RodModel& m,
                  const ContactParams& p) {
    double worst = 0.0;
    const double d = 2.0 * m.radius;
    for (const auto& [i, j] : pairs) {
        Rod& a = rods[i];
        Rod& b = rods[j];
        const SegmentPair sp = closest_points(a, m.half_segment, b, m.half_segment);
        if (sp.distance >= d) continue;
        const Eigen::Vector3d pa = a.x + sp.s * a.p, pb = b.x + sp.t * b.p;
        Eigen::Vector3d n = pa - pb;
        if (sp.distance > 1e-12 * d) n /= sp.distance;
        else n = a.p.cross(Eigen::Vector3d::UnitZ()).normalized();
        const double depth = d - sp.distance;
        worst = std::max(worst, depth);
        const double w = point_mobility(m, a, sp.s, n) + point_mobility(m, b, sp.t, n);
        apply_impulse(m, a, sp.s, n, depth / w);
        apply_impulse(m, b, sp.t, -n, depth / w);
        const Rod &a0 = start[i], &b0 = start[j];
        const Eigen::Vector3d slip = ((a.x + sp.s * a.p) - (a0.x + sp.s * a0.p)) -
                                     ((b.x + sp.t * b.p) - (b0.x + sp.t * b0.p));
        friction(m, a, sp.s, &b, sp.t, n, slip, p.friction_rod * depth);
    }
    return worst;
}

}  // namespace

ProjectionStats project_contacts(std::vector<Rod>& rods, const std::vector<Rod>& start,
                                 const std::vector<std::pair<int, int>>& candidates,
                                 const RodModel& m, const Profile& wall, const ContactParams& p) {
    const double d = 2.0 * m.radius;
    const double guard = 0.5 * d;
    // Active sets: pairs and wall points near contact, ordered downstream first.
    std::vector<std::pair<int, int>> pairs;
    for (const auto& c : candidates) {
        if (closest_points(rods[c.first], m.half_segment, rods[c.second], m.half_segment)
                .distance < d + guard)
            pairs.push_back(c);
    }
    std::sort(pairs.begin(), pairs.end(), [&](const auto& u, const auto& v) {
        return rods[u.first].x.z() + rods[u.second].x.z() >
               rods[v.first].x.z() + rods[v.second].x.z();
    });
    std::vector<WallContact> wc;
    const double spacing = 0.25 * wall.radius(wall.z_max());
    const int ns = 2 + static_cast<int>(2.0 * m.half_segment / spacing);
    for (int i = 0; i < static_cast<int>(rods.size()); ++i) {
        for (int k = 0; k < ns; ++k) {
            const double s = -m.half_segment + 2.0 * m.half_segment * k / (ns - 1);
            if (wall_overlap(wall, rods[i].x + s * rods[i].p, m.radius).depth > -guard)
                wc.push_back({i, s});
        }
    }
    std::sort(wc.begin(), wc.end(), [&](const auto& u, const auto& v) {
        return rods[u.rod].x.z() > rods[v.rod].x.z();
    });
    ProjectionStats st;
    st.contacts = pairs.size() + wc.size();
    for (st.sweeps = 1; st.sweeps <= p.max_sweeps; ++st.sweeps) {
        st.max_overlap = std::max(sweep_wall(rods, start, wc, m, wall, p),
                                  sweep_rods(rods, start, pairs, m, p));
        if (st.max_overlap < p.tolerance * d) break;
    }
    st.sweeps = std::min(st.sweeps, p.max_sweeps);
    return st;
}

}  // namespace roadfuse::clog
