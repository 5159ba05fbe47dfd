// FE-FE contact search (search.hpp): node against segment, and the bucket search.
//
// Node against segment. A triangle is flat: the projection onto its plane and its barycentric
// coordinates are closed forms. A quadrilateral is the bilinear patch
//   x(xi, eta) = a0 + a1 xi + a2 eta + a3 xi eta,
//   a0 = (x0 + x1 + x2 + x3) / 4, a1 = (-x0 + x1 + x2 - x3) / 4,
//   a2 = (-x0 - x1 + x2 + x3) / 4, a3 = (x0 - x1 + x2 - x3) / 4 (the warp),
// and the closest point of p minimises f = |x - p|^2 / 2: grad f = (r.x_xi, r.x_eta), r = x - p,
// Hessian [[x_xi.x_xi, x_xi.x_eta + r.a3], [.., x_eta.x_eta]] (x_xi_xi = x_eta_eta = 0). That
// is the local contact search of Hallquist, Goudreau & Benson (1985, sec. 3), solved here by
// Newton (Wriggers 2006, sec. 4.1) rather than their two-dimensional secant scheme: for a flat
// parallelogram (a3 = 0) f is quadratic and one step is exact; otherwise it converges
// quadratically from the centre while |r| is small against the patch's radii of curvature
// (~ size^2 / |a3|). Farther out the Hessian may be indefinite; there the Gauss-Newton matrix
// (without r.a3, positive definite for a non-degenerate patch) still descends. Iterates are
// kept in [-2, 2]^2, where a patch of moderate warp does not fold.
//
// Bucket search. Each build:
//   1. every master segment's bounding box, inflated by depth + margin (one pass);
//   2. the cells of a uniform grid (cell c, origin the least corner of the boxes) each box
//      covers: floor((lo - origin) / c) .. floor((hi - origin) / c) per axis. Cell (i, j, k)
//      hashes to bucket (i + sx j + sy k) mod B, sx = nx | 1, sy = (sx ny) | 1 (nx, ny the
//      grid's cells along x, y; odd strides so that the hash does not alias whole planes),
//      B = the power of two >= the number of (cell, segment) entries. The key is injective
//      on the grid's nx ny nz cells, so a grid of at most B cells (a sheet, two sheets) has no
//      collisions at all, and one along x stays in one cache line: the mesh's own order keeps
//      consecutive segments' buckets near each other.
//   3. a counting sort of the entries by bucket (count, prefix sum, fill): O(entries + B),
//      no keys stored. Distinct cells that share a bucket just give a node more segments to
//      test in step 4, never fewer (the keys are not needed for correctness: Teschner et al.
//      2003 do the same).
//   4. every slave node finds its one cell's bucket and keeps the segments whose inflated box
//      holds it (the floor is monotone, so such a box's cell range includes the node's cell).
// Each step is O(n) in the segments and nodes (B < 2 x entries; with the automatic cell a
// box of the mean size covers 2 cells per axis at most, and the entries are ~6 per segment
// on a sheet), with no sort and no search tree: per node the build costs nearly the same at
// any size, the growth being the caches' (bench/bench_search.cpp). A segment that would cover more than
// T = max(64, min(slave nodes, 4096)) cells (a node flung away, an element some 40 to 100
// times the mean size, a cell set far too small) is not binned but kept in big_ and tested
// against every slave node: ns box tests per build instead of more than T entries. A wild
// segment thus cannot blow up the memory, and no segment costs more than 4096 entries; only
// many such segments (a mesh of wildly mixed sizes) make a build O(ns x their number).
// Sizes: segments, slave nodes, entries and candidates must each stay below 2^31 (int32
// indices); an entry count beyond that (a cell set absurdly small) throws std::length_error.
#include "solver/contact/search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace occ::solver::contact {

namespace {

constexpr int kMaxNewton = 12;         // Newton steps of a quad projection (3-5 near the surface)
constexpr double kNewtonTol = 1e-13;   // step (in xi, eta) at which it stops: the next would be ~1e-26
constexpr double kParamBound = 2;      // iterates stay in [-2, 2]^2
constexpr std::int64_t kMaxCell = std::int64_t(1) << 40;   // cell coordinates are clamped to [0, 2^40]
constexpr double kSlack = 1.25;        // capacity reserved beyond a build's sizes

Vec3 node(const double* x, std::int32_t i) { return Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }

// The nearest point to p of the closed polygon c[0] .. c[n - 1] (straight edges): on edge
// i -> i + 1 (mod n), at c[i] + t (c[i + 1] - c[i]), t in [0, 1]. Returns i, sets t.
int nearest_edge(const Vec3* c, int n, const Vec3& p, double& t) {
    double best = std::numeric_limits<double>::infinity();
    int edge = 0;
    for (int i = 0; i < n; ++i) {
        const Vec3 e = c[(i + 1) % n] - c[i];
        const double ee = e.squaredNorm();
        const double ti = ee > 0 ? std::clamp((p - c[i]).dot(e) / ee, 0.0, 1.0) : 0.0;
        const double dist = (c[i] + ti * e - p).squaredNorm();
        if (dist < best) best = dist, edge = i, t = ti;
    }
    return edge;
}

SegmentHit triangle(const double* x, const Segment& seg, const Vec3& p, double tol) {
    SegmentHit h;
    const Vec3 x0 = node(x, seg[0]), e1 = node(x, seg[1]) - x0, e2 = node(x, seg[2]) - x0;
    const Vec3 nn = e1.cross(e2);
    const double a2 = nn.squaredNorm();
    if (!(a2 > 0)) return h;
    h.normal = nn / std::sqrt(a2);
    // d = u e1 + v e2 + gap n: e1 x d = v nn and d x e2 = u nn (the normal part drops out).
    const Vec3 d = p - x0;
    double u = d.cross(e2).dot(nn) / a2, v = e1.cross(d).dot(nn) / a2;
    h.inside = 1 - u - v >= -tol && u >= -tol && v >= -tol;
    if (!h.inside) {   // the nearest point of the boundary (a closed set's nearest point to an outside point)
        const Vec3 c[3] = {x0, x0 + e1, x0 + e2};
        double t = 0;
        const int i = nearest_edge(c, 3, p, t);
        double b[3] = {0, 0, 0};
        b[i] = 1 - t;
        b[(i + 1) % 3] = t;
        u = b[1];
        v = b[2];
    }
    h.w = {1 - u - v, u, v, 0};
    h.s = {u, v};
    h.point = x0 + u * e1 + v * e2;
    h.gap = h.normal.dot(p - h.point);
    return h;
}

SegmentHit quadrilateral(const double* x, const Segment& seg, const Vec3& p, double tol) {
    const Vec3 x0 = node(x, seg[0]), x1 = node(x, seg[1]), x2 = node(x, seg[2]), x3 = node(x, seg[3]);
    const Vec3 a0 = 0.25 * (x0 + x1 + x2 + x3), a1 = 0.25 * (-x0 + x1 + x2 - x3), a2 = 0.25 * (-x0 - x1 + x2 + x3),
               a3 = 0.25 * (x0 - x1 + x2 - x3);
    double xi = 0, eta = 0;
    for (int it = 0; it < kMaxNewton; ++it) {
        const Vec3 t1 = a1 + eta * a3, t2 = a2 + xi * a3;
        const Vec3 r = a0 + xi * a1 + eta * a2 + xi * eta * a3 - p;
        const double g1 = r.dot(t1), g2 = r.dot(t2), h11 = t1.squaredNorm(), h22 = t2.squaredNorm();
        double h12 = t1.dot(t2) + r.dot(a3);
        double det = h11 * h22 - h12 * h12;
        if (!(det > 1e-12 * h11 * h22)) {   // indefinite (far from a warped patch): Gauss-Newton
            h12 = t1.dot(t2);
            det = h11 * h22 - h12 * h12;
            if (!(det > 0)) break;   // degenerate patch
        }
        const double dxi = -(h22 * g1 - h12 * g2) / det, deta = -(h11 * g2 - h12 * g1) / det;
        xi = std::clamp(xi + dxi, -kParamBound, kParamBound);
        eta = std::clamp(eta + deta, -kParamBound, kParamBound);
        if (std::max(std::abs(dxi), std::abs(deta)) < kNewtonTol) break;
    }
    SegmentHit h;
    h.inside = std::abs(xi) <= 1 + tol && std::abs(eta) <= 1 + tol;
    if (!h.inside) {   // the nearest point of the four (straight) edges
        const Vec3 c[4] = {x0, x1, x2, x3};
        // Along edge i -> i + 1, t in [0, 1]: (xi, eta) = start + t dir.
        static constexpr double kStart[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        static constexpr double kDir[4][2] = {{2, 0}, {0, 2}, {-2, 0}, {0, -2}};
        double t = 0;
        const int i = nearest_edge(c, 4, p, t);
        xi = kStart[i][0] + t * kDir[i][0];
        eta = kStart[i][1] + t * kDir[i][1];
    }
    const Vec3 nn = (a1 + eta * a3).cross(a2 + xi * a3);
    const double len = nn.norm();
    if (!(len > 0)) return SegmentHit{};
    h.normal = nn / len;
    h.w = {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
           0.25 * (1 - xi) * (1 + eta)};
    h.s = {xi, eta};
    h.point = h.w[0] * x0 + h.w[1] * x1 + h.w[2] * x2 + h.w[3] * x3;
    h.gap = h.normal.dot(p - h.point);
    return h;
}

// The cell coordinate of v: floor((v - origin) / c), clamped to [0, kMaxCell] (monotone in v, so
// lo <= v <= hi gives cell(lo) <= cell(v) <= cell(hi); NaN goes to 0).
inline std::int64_t cell_of(double v, double origin, double inv_cell) {
    const double t = (v - origin) * inv_cell;
    if (!(t > 0)) return 0;
    return t < double(kMaxCell) ? static_cast<std::int64_t>(t) : kMaxCell;
}

// L_inf displacement of the nodes since ref (3 per node, gathered).
double max_displacement(const double* x, const std::vector<std::int32_t>& nodes, const std::vector<double>& ref) {
    double d = 0;
    const std::size_t n = nodes.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double* xi = x + 3 * static_cast<std::size_t>(nodes[i]);
        const double* ri = ref.data() + 3 * i;
        d = std::max(d, std::max(std::abs(xi[0] - ri[0]), std::max(std::abs(xi[1] - ri[1]), std::abs(xi[2] - ri[2]))));
    }
    return d;
}

void gather(const double* x, const std::vector<std::int32_t>& nodes, std::vector<double>& ref) {
    ref.resize(3 * nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (int c = 0; c < 3; ++c) ref[3 * i + c] = x[3 * static_cast<std::size_t>(nodes[i]) + c];
}

template <class T>
void reserve_slack(std::vector<T>& v) {
    if (v.capacity() < v.size() * kSlack) v.reserve(static_cast<std::size_t>(v.size() * kSlack) + 16);
}

}  // namespace

SegmentHit node_segment(const double* x, const Segment& seg, const Vec3& p, double edge_tol) {
    return is_triangle(seg) ? triangle(x, seg, p, edge_tol) : quadrilateral(x, seg, p, edge_tol);
}

void fill_nodes(SurfaceMesh& m) {
    m.nodes.clear();
    for (const Segment& s : m.segments)
        for (int a = 0; a < (is_triangle(s) ? 3 : 4); ++a) m.nodes.push_back(s[a]);
    std::sort(m.nodes.begin(), m.nodes.end());
    m.nodes.erase(std::unique(m.nodes.begin(), m.nodes.end()), m.nodes.end());
}

EdgeHit edge_edge(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
    // minimise |P - Q|^2 over (s, t): the 2 x 2 normal equations (Ericson, Real-Time Collision
    // Detection, 2005, 5.1.8) [a -b; b -e] (s, t) = (-c, -f)
    EdgeHit h;
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
    const double det = a * e - b * b;
    if (!(det > 1e-20 * a * e)) return h;   // |d1 x d2|^2 = det: parallel to 1e-10
    h.parallel = false;
    h.s = (b * f - c * e) / det;
    h.t = (a * f - b * c) / det;
    h.P = p0 + h.s * d1;
    h.Q = q0 + h.t * d2;
    return h;
}

void BucketSearch::init(const SurfaceMesh& master, std::span<const std::int32_t> slave_nodes, bool self, SearchParams p,
                        const double* x, const double* xs) {
    SurfaceMesh m{master.segments, {}};
    fill_nodes(m);
    seg_ = std::move(m.segments);
    master_nodes_ = std::move(m.nodes);
    slave_.assign(slave_nodes.begin(), slave_nodes.end());
    self_ = self;
    rebuilds_ = 0;
    // L: the mean longest edge of the segments' boxes.
    double sum = 0;
    for (const Segment& s : seg_) {
        Vec3 lo = node(x, s[0]), hi = lo;
        for (int a = 1; a < (is_triangle(s) ? 3 : 4); ++a) {
            lo = lo.cwiseMin(node(x, s[a]));
            hi = hi.cwiseMax(node(x, s[a]));
        }
        sum += (hi - lo).maxCoeff();
    }
    size_ = seg_.empty() ? 0 : sum / seg_.size();
    if (!(size_ > 0) || !std::isfinite(size_)) size_ = 1;   // no or degenerate segments: any cell is correct
    if (!(p.depth > 0)) p.depth = 0.5 * size_;
    if (!(p.margin > 0)) p.margin = 0.25 * size_;
    if (!(p.cell > 0)) p.cell = size_ + 2 * (p.depth + p.margin);
    p.depth += p.reach;
    p.cell += 2 * p.reach;
    p.reach = 0;   // taken in
    params_ = p;
    rebuild(x, xs);
    reserve_slack(entry_);
    reserve_slack(cand_);
    reserve_slack(big_);
    if (start_.capacity() < 2 * start_.size()) start_.reserve(2 * start_.size());   // one doubling of B
}

bool BucketSearch::update(const double* x, const double* xs) {
    const double ds = max_displacement(xs ? xs : x, slave_, xs_ref_);
    const double dm = max_displacement(x, master_nodes_, xm_ref_);
    if (ds + dm <= params_.margin) return false;
    rebuild(x, xs);
    return true;
}

void BucketSearch::rebuild(const double* x, const double* xs) {
    gather(xs ? xs : x, slave_, xs_ref_);
    gather(x, master_nodes_, xm_ref_);
    bin(x, xs ? xs : x);
    ++rebuilds_;
}

void BucketSearch::bin(const double* x, const double* xs) {
    const std::size_t nseg = seg_.size(), ns = slave_.size();
    const double r = params_.depth + params_.margin, inv = 1 / params_.cell;
    // 1. inflated boxes and their least corner
    box_.resize(nseg);
    double o[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
    double top[3] = {-o[0], -o[1], -o[2]};
    for (std::size_t s = 0; s < nseg; ++s) {
        const Segment& g = seg_[s];
        const int na = is_triangle(g) ? 3 : 4;
        std::array<double, 6>& b = box_[s];
        for (int c = 0; c < 3; ++c) b[c] = b[3 + c] = x[3 * static_cast<std::size_t>(g[0]) + c];
        for (int a = 1; a < na; ++a)
            for (int c = 0; c < 3; ++c) {
                const double v = x[3 * static_cast<std::size_t>(g[a]) + c];
                b[c] = std::min(b[c], v);
                b[3 + c] = std::max(b[3 + c], v);
            }
        for (int c = 0; c < 3; ++c) {
            b[c] -= r;
            b[3 + c] += r;
            o[c] = std::min(o[c], b[c]);
            top[c] = std::max(top[c], b[3 + c]);
        }
    }
    std::uint64_t n[3] = {1, 1, 1};
    for (int c = 0; c < 3; ++c) {
        origin_[c] = std::isfinite(o[c]) ? o[c] : 0;
        n[c] = static_cast<std::uint64_t>(cell_of(top[c], origin_[c], inv)) + 1;
    }
    stride_[0] = n[0] | 1;
    stride_[1] = (stride_[0] * n[1]) | 1;   // wraps for absurd grids: then only a hash

    // 2. count the entries; segments covering too many cells go to big_
    const double limit = std::max<double>(64, std::min<double>(static_cast<double>(ns), 4096));
    auto range = [&](std::size_t s, std::int64_t lo[3], std::int64_t hi[3]) {
        const std::array<double, 6>& b = box_[s];
        double cells = 1;
        for (int c = 0; c < 3; ++c) {
            lo[c] = cell_of(b[c], origin_[c], inv);
            hi[c] = cell_of(b[3 + c], origin_[c], inv);
            cells *= static_cast<double>(hi[c] - lo[c] + 1);
        }
        return cells <= limit;
    };
    big_.clear();
    std::size_t entries = 0;
    for (std::size_t s = 0; s < nseg; ++s) {
        std::int64_t lo[3], hi[3];
        if (range(s, lo, hi))
            entries += static_cast<std::size_t>((hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1));
        else
            big_.push_back(static_cast<std::int32_t>(s));
    }
    if (entries >= std::size_t(1) << 31) throw std::length_error("contact search: more than 2^31 grid entries (cell too small)");
    const std::size_t buckets = std::bit_ceil(std::max<std::size_t>(entries, 1));
    mask_ = buckets - 1;
    const std::uint64_t sx = stride_[0], sy = stride_[1], mask = mask_;
    auto for_cells = [&](std::size_t s, auto&& f) {
        std::int64_t lo[3], hi[3];
        if (!range(s, lo, hi)) return;
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
            for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
                const std::uint64_t row = sx * static_cast<std::uint64_t>(j) + sy * static_cast<std::uint64_t>(k);
                for (std::int64_t i = lo[0]; i <= hi[0]; ++i) f((row + static_cast<std::uint64_t>(i)) & mask);
            }
    };
    // 3. counting sort: start_[b] = the end of bucket b, then filled backwards so that it ends
    // at the start, each bucket's segments ascending
    start_.assign(buckets + 1, 0);
    for (std::size_t s = 0; s < nseg; ++s) for_cells(s, [&](std::uint64_t b) { ++start_[b]; });
    std::int32_t acc = 0;
    for (std::size_t b = 0; b < buckets; ++b) start_[b] = acc += start_[b];
    start_[buckets] = acc;
    entry_.resize(entries);
    for (std::size_t s = nseg; s-- > 0;)
        for_cells(s, [&](std::uint64_t b) { entry_[--start_[b]] = static_cast<std::int32_t>(s); });

    // 4. each slave node against its cell's bucket
    first_.resize(ns + 1);
    cand_.clear();
    first_[0] = 0;
    auto holds = [&](std::int32_t s, const double* p, std::int32_t me) {
        const std::array<double, 6>& b = box_[s];
        if (!(p[0] >= b[0] && p[0] <= b[3] && p[1] >= b[1] && p[1] <= b[4] && p[2] >= b[2] && p[2] <= b[5]))
            return false;
        const Segment& g = seg_[s];
        return !self_ || (g[0] != me && g[1] != me && g[2] != me && g[3] != me);
    };
    for (std::size_t k = 0; k < ns; ++k) {
        const std::int32_t me = slave_[k];
        const double* p = xs + 3 * static_cast<std::size_t>(me);
        const std::uint64_t key = static_cast<std::uint64_t>(cell_of(p[0], origin_[0], inv)) +
                                  sx * static_cast<std::uint64_t>(cell_of(p[1], origin_[1], inv)) +
                                  sy * static_cast<std::uint64_t>(cell_of(p[2], origin_[2], inv));
        const std::uint64_t b = key & mask;
        std::int32_t prev = -1;
        for (std::int32_t e = start_[b], end = start_[b + 1]; e < end; ++e) {
            const std::int32_t s = entry_[e];
            if (s == prev) continue;   // two of its cells in this bucket (adjacent: filled segment by segment)
            prev = s;
            if (holds(s, p, me)) cand_.push_back(s);
        }
        for (const std::int32_t s : big_)
            if (holds(s, p, me)) cand_.push_back(s);
        first_[k + 1] = static_cast<std::int32_t>(cand_.size());
    }
}

std::size_t BucketSearch::memory_bytes() const {
    return seg_.capacity() * sizeof(Segment) +
           (master_nodes_.capacity() + slave_.capacity() + start_.capacity() + entry_.capacity() + big_.capacity() +
            first_.capacity() + cand_.capacity()) *
               sizeof(std::int32_t) +
           (xs_ref_.capacity() + xm_ref_.capacity()) * sizeof(double) + box_.capacity() * sizeof(box_[0]);
}

}  // namespace occ::solver::contact
