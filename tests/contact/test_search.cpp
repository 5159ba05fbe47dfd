// Verification of the FE-FE contact search (solver/contact/search.cpp): node against segment
// against closed-form projections and against dense sampling of warped quads; the bucket
// search against brute force over every (node, segment) pair, at the build and over many
// cycles of moving nodes (the Verlet criterion), for a deformed quad grid, a closed surface of
// triangles and a folded sheet in self contact.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <new>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "solver/contact/search.hpp"
#include "support/random_geometry.hpp"
#include "support/verification.hpp"

#include "support/allocation_counter.hpp"

namespace {

namespace ct = occ::solver::contact;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using ct::Segment;
using occ_test::random_rotation;

Vec3 at(const std::vector<double>& x, int i) { return Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }
int add(std::vector<double>& x, const Vec3& p) {
    x.insert(x.end(), {p.x(), p.y(), p.z()});
    return static_cast<int>(x.size() / 3) - 1;
}

// The bilinear patch of a quad and its tangents.
struct Bilinear {
    Vec3 a0, a1, a2, a3;
    explicit Bilinear(const Vec3 c[4])
        : a0(0.25 * (c[0] + c[1] + c[2] + c[3])), a1(0.25 * (-c[0] + c[1] + c[2] - c[3])),
          a2(0.25 * (-c[0] - c[1] + c[2] + c[3])), a3(0.25 * (c[0] - c[1] + c[2] - c[3])) {}
    Vec3 operator()(double xi, double eta) const { return a0 + xi * a1 + eta * a2 + xi * eta * a3; }
    Vec3 dxi(double eta) const { return a1 + eta * a3; }
    Vec3 deta(double xi) const { return a2 + xi * a3; }
};

// Each measured value within its tolerance (EXPECT), and recorded in the verification log.
struct Measured {
    std::string quantity;
    double value, tolerance;
    const char* unit;
};
void expect_and_record(std::initializer_list<Measured> ms) {
    const std::string tn = occ_test::current_test();
    for (const Measured& m : ms) {
        EXPECT_LE(m.value, m.tolerance) << m.quantity;
        occ_test::record(tn, m.quantity, m.value, m.tolerance, m.unit);
    }
}

Vec3 weighted(const std::vector<double>& x, const Segment& s, const std::array<double, 4>& w) {
    Vec3 q = Vec3::Zero();
    for (int a = 0; a < (ct::is_triangle(s) ? 3 : 4); ++a) q += w[a] * at(x, s[a]);
    return q;
}

// ---- node against segment --------------------------------------------------------------------

// Flat triangles (random shape with angles above ~15 deg, size ~1, rotated and moved ~1 from the
// origin) against the closed form: p = x0 + u e1 + v e2 + g n is built from chosen (u, v, g),
// so the gap is g, the projection x0 + u e1 + v e2 and the weights (1 - u - v, u, v). The
// inputs carry round-off ~1e-16 |x|, amplified by the barycentric solve's condition (~1 /
// sin of the smallest angle < 4): 1e-14 absolute on unit sizes, and the weights reproduce
// the point (sum w_i x_i = point) to 1e-14 relative (a few roundings of |x| ~ 2).
TEST(ContactNodeSegment, FlatTriangleClosedForm) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(0, 1), S(-1, 1);
    double worst_gap = 0, worst_point = 0, worst_w = 0, worst_sum = 0;
    int tested = 0;
    while (tested < 2000) {
        const Mat3 R = random_rotation(rng);
        const Vec3 t(S(rng), S(rng), S(rng));
        std::vector<double> x;
        const Vec3 c0 = R * Vec3(0, 0, 0) + t, c1 = R * Vec3(1 + 0.3 * S(rng), 0.2 * S(rng), 0) + t,
                   c2 = R * Vec3(0.5 * S(rng), 0.8 + 0.3 * S(rng), 0) + t;
        const Vec3 e1 = c1 - c0, e2 = c2 - c0;
        if (std::asin(e1.cross(e2).norm() / (e1.norm() * e2.norm())) < 0.26) continue;   // ~15 deg
        add(x, c0), add(x, c1), add(x, c2);
        const Segment seg = tested % 2 ? Segment{0, 1, 2, -1} : Segment{0, 1, 2, 2};
        const Vec3 n = e1.cross(e2).normalized();
        double u = U(rng), v = U(rng);
        if (u + v > 1) u = 1 - u, v = 1 - v;
        const double g = S(rng);
        const Vec3 p = c0 + u * e1 + v * e2 + g * n;
        const ct::SegmentHit h = ct::node_segment(x.data(), seg, p);
        ASSERT_TRUE(h.inside);
        EXPECT_LE((h.normal - n).norm(), 1e-15 * 4);
        worst_gap = std::max(worst_gap, std::abs(h.gap - g));
        worst_point = std::max(worst_point, (h.point - (c0 + u * e1 + v * e2)).norm());
        worst_point = std::max(worst_point, (h.point - (p - g * n)).norm());
        worst_w = std::max({worst_w, std::abs(h.w[0] - (1 - u - v)), std::abs(h.w[1] - u), std::abs(h.w[2] - v)});
        EXPECT_EQ(h.w[3], 0);
        EXPECT_NEAR(h.w[0] + h.w[1] + h.w[2], 1, 1e-15);
        worst_sum = std::max(worst_sum, (weighted(x, seg, h.w) - h.point).norm() / h.point.norm());
        ++tested;
    }
    expect_and_record({{"triangle: gap vs closed form", worst_gap, 1e-14, "of size"},
                       {"triangle: projection vs closed form", worst_point, 1e-14, "of size"},
                       {"triangle: weights vs barycentric", worst_w, 1e-14, ""},
                       {"triangle: sum w_i x_i vs projection", worst_sum, 1e-14, "relative"}});
}

// Flat quads: a parallelogram (warp a3 = 0: the patch is affine, (xi, eta) are closed forms,
// Newton is exact in one step) and a trapezoid (planar, but the patch is not affine: Newton
// inverts the bilinear map). p = x(xi, eta) + g n from chosen (xi, eta, g): gap = g, point =
// p - g n, the local coordinates recovered. Round-off as for triangles (the Jacobian's
// condition < 3 for these shapes): 1e-14 on gap and point, 1e-13 on (xi, eta) (they span 2).
// The normal of a flat quad is (x2 - x0) x (x3 - x1) normalised everywhere.
TEST(ContactNodeSegment, FlatQuadClosedForm) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> S(-1, 1);
    double worst_gap = 0, worst_point = 0, worst_local = 0, worst_sum = 0;
    for (int k = 0; k < 2000; ++k) {
        const Mat3 R = random_rotation(rng);
        const Vec3 t(S(rng), S(rng), S(rng));
        const double skew = 0.3 * S(rng), taper = k % 2 ? 0.3 * S(rng) : 0.0;   // odd k: trapezoids
        const Vec3 c[4] = {R * Vec3(-0.5, -0.5, 0) + t, R * Vec3(0.5, -0.5, 0) + t,
                           R * Vec3(0.5 + skew - taper, 0.5, 0) + t, R * Vec3(-0.5 + skew + taper, 0.5, 0) + t};
        std::vector<double> x;
        for (const Vec3& ci : c) add(x, ci);
        const Segment seg{0, 1, 2, 3};
        const Bilinear B(c);
        const Vec3 n = (c[2] - c[0]).cross(c[3] - c[1]).normalized();
        EXPECT_LE(B.dxi(0.3).cross(B.deta(-0.7)).normalized().cross(n).norm(), 1e-14);   // flat: one normal
        const double xi = 0.95 * S(rng), eta = 0.95 * S(rng), g = 0.5 * S(rng);
        const Vec3 q = B(xi, eta), p = q + g * n;
        const ct::SegmentHit h = ct::node_segment(x.data(), seg, p);
        ASSERT_TRUE(h.inside);
        EXPECT_LE((h.normal - n).norm(), 1e-14);
        worst_gap = std::max(worst_gap, std::abs(h.gap - g));
        worst_point = std::max(worst_point, (h.point - q).norm());
        worst_local = std::max({worst_local, std::abs(h.s[0] - xi), std::abs(h.s[1] - eta)});
        worst_sum = std::max(worst_sum, (weighted(x, seg, h.w) - h.point).norm() / h.point.norm());
        EXPECT_NEAR(h.w[0] + h.w[1] + h.w[2] + h.w[3], 1, 1e-15);
    }
    expect_and_record({{"flat quad: gap vs closed form", worst_gap, 1e-14, "of size"},
                       {"flat quad: projection vs closed form", worst_point, 1e-14, "of size"},
                       {"flat quad: (xi, eta) recovered", worst_local, 1e-13, ""},
                       {"flat quad: sum w_i x_i vs projection", worst_sum, 1e-14, "relative"}});
}

// Warped quads (unit size, in-plane jitter 0.1, corners lifted by up to +-0.25: warp angles to
// ~30 deg) and points within 0.3 of them, against the minimum of f = |x(xi, eta) - p|^2 / 2 over
// a 1001 x 1001 grid of [-1, 1]^2 (spacing D = 2e-3). The grid's minimum f_s is never below
// the true minimum f*, and above it by at most (1/2) dt^T H dt, |dt|_inf <= D / 2 the offset of
// the nearest sample, H the Hessian of f: f_s - f* <= lambda_max(H) D^2 / 4, lambda_max <=
// max(h11, h22) + |h12| (Gershgorin), times 1.5 for the higher-order terms of the quartic f
// over so short a step. The test: f* <= f_s + 1e-15 (Newton's point is the global minimum,
// not another stationary point) and (f_s - f*) / bound <= 1. Also, at Newton's point, the
// stationarity residuals (r.x_xi, r.x_eta) vanish to round-off (1e-14 on unit sizes) and
// |gap| = |p - point| (p - point is along the normal).
TEST(ContactNodeSegment, WarpedQuadAgainstSampling) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> S(-1, 1);
    const int M = 1001;
    const double D = 2.0 / (M - 1);
    double worst_below = 0, worst_ratio = 0, worst_res = 0, worst_gap = 0;
    int tested = 0;
    for (int k = 0; k < 60; ++k) {
        const Mat3 R = random_rotation(rng);
        Vec3 c[4] = {Vec3(-0.5, -0.5, 0), Vec3(0.5, -0.5, 0), Vec3(0.5, 0.5, 0), Vec3(-0.5, 0.5, 0)};
        for (Vec3& ci : c) ci = R * (ci + Vec3(0.1 * S(rng), 0.1 * S(rng), 0.25 * S(rng)));
        std::vector<double> x;
        for (const Vec3& ci : c) add(x, ci);
        const Bilinear B(c);
        const double xi0 = 0.8 * S(rng), eta0 = 0.8 * S(rng);
        const Vec3 p = B(xi0, eta0) + 0.3 * S(rng) * B.dxi(eta0).cross(B.deta(xi0)).normalized();
        const ct::SegmentHit h = ct::node_segment(x.data(), Segment{0, 1, 2, 3}, p);
        if (!h.inside) continue;
        ++tested;
        const double xi = h.s[0], eta = h.s[1];
        const Vec3 r = B(xi, eta) - p, t1 = B.dxi(eta), t2 = B.deta(xi);
        worst_res = std::max({worst_res, std::abs(r.dot(t1)), std::abs(r.dot(t2))});
        worst_gap = std::max(worst_gap, std::abs(std::abs(h.gap) - (p - h.point).norm()));
        const double f = 0.5 * (h.point - p).squaredNorm();
        double fs = 1e300;
        for (int i = 0; i < M; ++i)
            for (int j = 0; j < M; ++j) fs = std::min(fs, 0.5 * (B(-1 + i * D, -1 + j * D) - p).squaredNorm());
        const double h12 = std::abs(t1.dot(t2) + r.dot(B.a3));
        const double bound = 1.5 * (std::max(t1.squaredNorm(), t2.squaredNorm()) + h12) * D * D / 4;
        worst_below = std::max(worst_below, f - fs);
        worst_ratio = std::max(worst_ratio, (fs - f) / bound);
    }
    EXPECT_GE(tested, 50);
    expect_and_record({{"warped quad: Newton f* above sampled minimum", std::max(worst_below, 0.0), 1e-15, "m^2"},
                       {"warped quad: sampled minimum above f* / sampling bound", worst_ratio, 1, "fraction"},
                       {"warped quad: stationarity residual", worst_res, 1e-14, "m^2"},
                       {"warped quad: |gap| vs |p - point|", worst_gap, 1e-14, "m"}});
}

// Near the edges of the unit square (0,0)-(1,1) in z = 0 and of the triangle (0,0), (1,0),
// (0,1): a projection within edge_tol (1e-6, in local coordinates: xi = 2 x - 1 on the
// square, the weights on the triangle) is inside, one 1e-5 beyond is not. Outside, the point
// is the nearest point of the boundary, closed form here, and the gap its normal component.
// The right-hand rule: nodes counter-clockwise seen from +z give the normal +z.
TEST(ContactNodeSegment, InsideOutsideNearEdges) {
    const std::vector<double> x = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const Segment quad{0, 1, 2, 3}, tri{0, 1, 3, -1};
    for (const Segment& s : {quad, tri}) {
        const ct::SegmentHit h = ct::node_segment(x.data(), s, Vec3(0.2, 0.3, 0.5));
        EXPECT_TRUE(h.inside);
        EXPECT_EQ(h.normal, Vec3(0, 0, 1));
        EXPECT_DOUBLE_EQ(h.gap, 0.5);
        const ct::SegmentHit below = ct::node_segment(x.data(), s, Vec3(0.2, 0.3, -0.1));
        EXPECT_DOUBLE_EQ(below.gap, -0.1);   // penetrating
    }
    // quad: the edge x = 1 (xi = 1) and the corner; the triangle: its hypotenuse x + y = 1
    for (double d : {-1e-5, -1e-8, 0.0, 1e-8, 2e-7}) {   // xi = 1 + 2 d: inside while 2 d <= 1e-6
        EXPECT_TRUE(ct::node_segment(x.data(), quad, Vec3(1 + d, 0.5, 0.1)).inside) << d;
        EXPECT_TRUE(ct::node_segment(x.data(), quad, Vec3(1 + d, 1 + d, 0.1)).inside) << d;
        // on the hypotenuse the weight w0 = 1 - x - y = -2 d / sqrt 2 ... along its normal
        EXPECT_TRUE(ct::node_segment(x.data(), tri, Vec3(0.5 + d, 0.5 + d, 0.1)).inside) << d;
        EXPECT_TRUE(ct::node_segment(x.data(), tri, Vec3(-d, 0.5, 0.1)).inside) << d;
    }
    for (double d : {1e-5, 1e-3, 0.5}) {
        EXPECT_FALSE(ct::node_segment(x.data(), quad, Vec3(1 + d, 0.5, 0.1)).inside) << d;
        EXPECT_FALSE(ct::node_segment(x.data(), quad, Vec3(0.5, -d, 0.1)).inside) << d;
        EXPECT_FALSE(ct::node_segment(x.data(), tri, Vec3(0.5 + d, 0.5 + d, 0.1)).inside) << d;
        EXPECT_FALSE(ct::node_segment(x.data(), tri, Vec3(0.3, -d, 0.1)).inside) << d;
    }
    // outside: the nearest boundary point
    ct::SegmentHit h = ct::node_segment(x.data(), quad, Vec3(1.5, 0.25, 0.2));
    EXPECT_NEAR((h.point - Vec3(1, 0.25, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR(h.gap, 0.2, 1e-15);
    EXPECT_NEAR(h.w[1], 0.75, 1e-15);
    EXPECT_NEAR(h.w[2], 0.25, 1e-15);
    h = ct::node_segment(x.data(), quad, Vec3(-1, 2, -0.3));   // beyond the corner (0, 1)
    EXPECT_NEAR((h.point - Vec3(0, 1, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR(h.w[3], 1, 1e-15);
    EXPECT_NEAR(h.gap, -0.3, 1e-15);
    h = ct::node_segment(x.data(), tri, Vec3(1, 1, 0.4));      // beyond the hypotenuse
    EXPECT_FALSE(h.inside);
    EXPECT_NEAR((h.point - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR(h.w[1], 0.5, 1e-15);
    EXPECT_NEAR(h.w[2], 0.5, 1e-15);
    EXPECT_NEAR(h.gap, 0.4, 1e-15);
    // clockwise: the normal flips
    EXPECT_EQ(ct::node_segment(x.data(), Segment{0, 3, 2, 1}, Vec3(0.5, 0.5, 1)).normal, Vec3(0, 0, -1));
    EXPECT_EQ(ct::node_segment(x.data(), Segment{0, 3, 1, -1}, Vec3(0.2, 0.2, 1)).normal, Vec3(0, 0, -1));
    // a degenerate segment never touches
    const std::vector<double> line = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};
    EXPECT_FALSE(ct::node_segment(line.data(), quad, Vec3(1, 0, 0)).inside);
    EXPECT_FALSE(ct::node_segment(line.data(), tri, Vec3(1, 0, 0)).inside);
}

// ---- bucket search against brute force --------------------------------------------------------

struct Case {
    std::vector<double> x;
    ct::SurfaceMesh master;
    std::vector<std::int32_t> slave;
    bool self = false;
    ct::SearchParams params;
};

// The segments whose bounding box, inflated by r, holds slave node k: every pair, no grid.
// The same arithmetic as search.cpp (min/max of the coordinates, then -r, +r), so that at a
// build the two sets agree exactly.
std::vector<std::vector<std::int32_t>> brute_force(const Case& c, double r) {
    std::vector<std::vector<std::int32_t>> out(c.slave.size());
    for (std::size_t s = 0; s < c.master.segments.size(); ++s) {
        const Segment& g = c.master.segments[s];
        double lo[3], hi[3];
        for (int d = 0; d < 3; ++d) lo[d] = hi[d] = c.x[3 * g[0] + d];
        for (int a = 1; a < (ct::is_triangle(g) ? 3 : 4); ++a)
            for (int d = 0; d < 3; ++d) {
                lo[d] = std::min(lo[d], c.x[3 * g[a] + d]);
                hi[d] = std::max(hi[d], c.x[3 * g[a] + d]);
            }
        for (int d = 0; d < 3; ++d) lo[d] -= r, hi[d] += r;
        for (std::size_t k = 0; k < c.slave.size(); ++k) {
            const int i = c.slave[k];
            if (c.self && (g[0] == i || g[1] == i || g[2] == i || g[3] == i)) continue;
            bool in = true;
            for (int d = 0; d < 3; ++d) in = in && c.x[3 * i + d] >= lo[d] && c.x[3 * i + d] <= hi[d];
            if (in) out[k].push_back(static_cast<std::int32_t>(s));
        }
    }
    return out;
}

std::vector<std::int32_t> sorted(std::span<const std::int32_t> s) {
    std::vector<std::int32_t> v(s.begin(), s.end());
    std::sort(v.begin(), v.end());
    return v;
}

struct Tally {
    long pairs = 0, missed = 0, extra_at_build = 0, own = 0, wrong_decisions = 0, updates = 0, rebuilds = 0;
    long candidates = 0;
    long stale_missed = 0;   // by a list never rebuilt after init (the control)
};

double linf(const std::vector<double>& x, const std::vector<double>& ref, const std::vector<std::int32_t>& nodes) {
    double d = 0;
    for (int i : nodes)
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(x[3 * i + c] - ref[3 * i + c]));
    return d;
}

// Builds the search, checks it at the build (the candidates are exactly the brute-force pairs
// for boxes inflated by depth + margin), then moves the nodes `steps` times (uniform random
// displacements of each component in [-jitter, jitter] plus drift(i) for node i) and checks
// after each update that every brute-force pair for boxes inflated by depth is a candidate,
// and that update rebuilt exactly when d_s + d_m > margin (the max-norm displacements of the
// slave and master nodes since the last build, measured here). The control: a second search,
// never updated after init, must miss pairs once the nodes have moved beyond its margin, or
// the check would not tell a good criterion from a bad one.
Tally run_case(Case& c, int steps, double jitter, const std::vector<Vec3>& drift, std::mt19937& rng) {
    Tally t;
    ct::BucketSearch bs;
    bs.init(c.master, c.slave, c.self, c.params, c.x.data());
    ct::BucketSearch stale;
    stale.init(c.master, c.slave, c.self, c.params, c.x.data());
    const ct::SearchParams p = bs.params();
    EXPECT_GT(p.depth, 0);
    EXPECT_GT(p.margin, 0);
    EXPECT_GT(p.cell, 0);
    std::vector<std::int32_t> master_nodes = c.master.nodes;
    std::vector<double> ref = c.x;
    auto check = [&](bool built) {
        const auto must = brute_force(c, p.depth);
        const auto at_build = built ? brute_force(c, p.depth + p.margin) : decltype(must){};
        for (std::size_t k = 0; k < c.slave.size(); ++k) {
            const auto have = sorted(bs.candidates(static_cast<int>(k)));
            t.candidates += static_cast<long>(have.size());
            t.pairs += static_cast<long>(must[k].size());
            for (int s : must[k]) t.missed += !std::binary_search(have.begin(), have.end(), s);
            const auto old = sorted(stale.candidates(static_cast<int>(k)));
            for (int s : must[k]) t.stale_missed += !std::binary_search(old.begin(), old.end(), s);
            if (built) t.extra_at_build += have != at_build[k];
            for (int s : have) {
                const Segment& g = c.master.segments[s];
                t.own += c.self && std::find(g.begin(), g.end(), c.slave[k]) != g.end();
            }
        }
    };
    check(true);
    std::uniform_real_distribution<double> J(-jitter, jitter);
    for (int step = 0; step < steps; ++step) {
        for (std::size_t i = 0; i < c.x.size() / 3; ++i)
            for (int d = 0; d < 3; ++d) c.x[3 * i + d] += J(rng) + drift[i][d];
        const bool expect = linf(c.x, ref, c.slave) + linf(c.x, ref, master_nodes) > p.margin;
        const bool rebuilt = bs.update(c.x.data());
        t.wrong_decisions += rebuilt != expect;
        ++t.updates;
        if (rebuilt) ref = c.x, ++t.rebuilds;
        check(rebuilt);
    }
    EXPECT_EQ(bs.rebuilds(), t.rebuilds + 1);
    return t;
}

void report(const Tally& t, const std::string& what, bool self) {
    EXPECT_GT(t.pairs, 1000) << what;        // the test has something to find
    EXPECT_GT(t.rebuilds, 5) << what;         // both branches of update were exercised
    EXPECT_LT(t.rebuilds, t.updates / 2) << what;
    EXPECT_GT(t.stale_missed, 100) << what;   // the control
    expect_and_record({{what + ": pairs missed (of " + std::to_string(t.pairs) + " brute-force pairs, " +
                            std::to_string(t.updates) + " updates; never rebuilt, " + std::to_string(t.stale_missed) +
                            ")",
                        double(t.missed), 0, "pairs"},
                       {what + ": slave nodes whose candidates differ from brute force at a build",
                        double(t.extra_at_build), 0, "nodes"},
                       {what + ": rebuild decisions not d_s + d_m > margin (" + std::to_string(t.rebuilds) + " rebuilds)",
                        double(t.wrong_decisions), 0, "updates"}});
    if (self) expect_and_record({{what + ": nodes paired with their own segment", double(t.own), 0, "pairs"}});
    else EXPECT_EQ(t.own, 0);
}

// A 25 x 25 grid of quads, spacing 1, wavy (z = 0.4 sin) and jittered 0.2 in every direction,
// and 1500 slave points in a slab around it (|z| < 1.5: most within the capture distance of
// some segment). The automatic parameters (L = 1.21: depth 0.60, margin 0.30, cell 3.0).
TEST(ContactBucketSearch, DeformedQuadGridAgainstBruteForce) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> S(-1, 1);
    Case c;
    const int n = 26;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            add(c.x, Vec3(i + 0.2 * S(rng), j + 0.2 * S(rng), 0.4 * std::sin(0.5 * i) * std::cos(0.3 * j) + 0.2 * S(rng)));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i)
            c.master.segments.push_back({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i});
    ct::fill_nodes(c.master);
    for (int k = 0; k < 1500; ++k)
        c.slave.push_back(add(c.x, Vec3(-1 + 27 * (S(rng) + 1) / 2, -1 + 27 * (S(rng) + 1) / 2, 1.5 * S(rng))));
    // the slave points drift towards the sheet, the sheet jitters
    std::vector<Vec3> drift(c.x.size() / 3, Vec3::Zero());
    for (int i : c.slave) drift[i] = Vec3(0.003, 0, -0.005 * std::copysign(1.0, c.x[3 * i + 2]));
    report(run_case(c, 200, 0.01, drift, rng), "quad grid", false);
}

// A closed surface of triangles: the icosahedron subdivided three times (642 nodes, 1280
// triangles) with its radius jittered by 5 %, half the triangles written as four-node records
// with nodes[3] == nodes[2]; 1200 slave points in the shell 0.8 < r < 1.2, breathing in and
// out. Explicit margin, the automatic depth and cell.
TEST(ContactBucketSearch, TriangulatedSphereAgainstBruteForce) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> S(-1, 1);
    Case c;
    const double g = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                           {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                         {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                         {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                         {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < 3; ++level) {
        std::vector<std::array<int, 3>> next;
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(0.5 * (v[a] + v[b]));
            return mid[key] = static_cast<int>(v.size()) - 1;
        };
        for (const auto& t : f) {
            const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
            next.insert(next.end(), {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
        }
        f = std::move(next);
    }
    ASSERT_EQ(f.size(), 1280u);
    for (const Vec3& p : v) add(c.x, (1 + 0.05 * S(rng)) * p.normalized());
    for (std::size_t i = 0; i < f.size(); ++i)
        c.master.segments.push_back({f[i][0], f[i][1], f[i][2], i % 2 ? -1 : f[i][2]});
    ct::fill_nodes(c.master);
    EXPECT_EQ(c.master.nodes.size(), 642u);
    std::normal_distribution<double> N;
    for (int k = 0; k < 1200; ++k)
        c.slave.push_back(add(c.x, (1 + 0.2 * S(rng)) * Vec3(N(rng), N(rng), N(rng)).normalized()));
    c.params.margin = 0.03;
    std::vector<Vec3> drift(c.x.size() / 3, Vec3::Zero());
    for (std::size_t i = 0; i < drift.size(); ++i) drift[i] = 0.001 * at(c.x, static_cast<int>(i));   // expanding
    report(run_case(c, 200, 0.002, drift, rng), "sphere", false);
}

// A sheet folded over itself (a U: two flat layers 0.64 apart joined by a half cylinder, 32 x 8
// quads of 0.25) in self contact: the slave nodes are the sheet's own, the capture distance
// 0.7 reaches across the fold. The upper layer comes down by 0.3 and slides 1 along the
// lower one (crushing and shearing the fold).
TEST(ContactBucketSearch, FoldedSheetSelfContact) {
    std::mt19937 rng(25);
    std::uniform_real_distribution<double> S(-1, 1);
    Case c;
    c.self = true;
    const int ns = 33, nt = 9;
    const double R = 1 / M_PI;
    for (int j = 0; j < nt; ++j)
        for (int i = 0; i < ns; ++i) {
            const double s = 0.25 * i, t = 0.25 * j;
            Vec3 p;
            if (s < 3.5) p = Vec3(s, t, 0);
            else if (s <= 4.5) p = Vec3(3.5 + R * std::sin(M_PI * (s - 3.5)), t, R - R * std::cos(M_PI * (s - 3.5)));
            else p = Vec3(3.5 - (s - 4.5), t, 2 * R);
            add(c.x, p + 0.02 * Vec3(S(rng), S(rng), S(rng)));
        }
    for (int j = 0; j + 1 < nt; ++j)
        for (int i = 0; i + 1 < ns; ++i)
            c.master.segments.push_back({j * ns + i, j * ns + i + 1, (j + 1) * ns + i + 1, (j + 1) * ns + i});
    ct::fill_nodes(c.master);
    c.slave = c.master.nodes;
    c.params.depth = 0.7;
    std::vector<Vec3> drift(c.x.size() / 3, Vec3::Zero());
    for (std::size_t i = 0; i < drift.size(); ++i)
        if (c.x[3 * i + 2] > R) drift[i] = (c.x[3 * i + 2] - R) / R * Vec3(0.005, 0, -0.0015);
    report(run_case(c, 200, 0.002, drift, rng), "folded sheet", true);
}

// One master node flung 1e6 sizes away: its segments' boxes cover ~1e11 cells, more than
// max(64, slave nodes); they are kept aside and tested against every slave node, and still
// found (the brute force says which), and the memory stays that of the grid (binned, the four
// boxes would take gigabytes).
TEST(ContactBucketSearch, OversizedSegmentIsFound) {
    Case c;
    const int n = 11;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) add(c.x, Vec3(i, j, 0));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i)
            c.master.segments.push_back({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i});
    ct::fill_nodes(c.master);
    for (int k = 0; k < 100; ++k) c.slave.push_back(add(c.x, Vec3(0.1 * k, 0.1 * k, 0.2)));
    ct::BucketSearch bs;
    bs.init(c.master, c.slave, false, {}, c.x.data());
    const std::size_t memory = bs.memory_bytes();
    c.x[3 * 60 + 2] = 1e6;   // node (5, 5) flies off
    c.x[3 * 60 + 1] = -1e6;
    bs.rebuild(c.x.data());
    EXPECT_LE(bs.memory_bytes(), 2 * memory);
    const auto must = brute_force(c, bs.params().depth + bs.params().margin);
    long pairs = 0, differ = 0;
    for (std::size_t k = 0; k < c.slave.size(); ++k) {
        pairs += static_cast<long>(must[k].size());
        differ += sorted(bs.candidates(static_cast<int>(k))) != must[k];
    }
    EXPECT_GT(pairs, 100);
    EXPECT_EQ(differ, 0);
}

// Empty inputs: no segments (every node has no candidates), no slave nodes, all segments
// degenerate (L = 0: the automatic sizes fall back to 1, still correct).
TEST(ContactBucketSearch, EmptyAndDegenerateInputs) {
    const std::vector<double> x = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0.1};
    const std::vector<std::int32_t> slave = {3};
    ct::BucketSearch bs;
    bs.init(ct::SurfaceMesh{}, slave, false, {}, x.data());
    EXPECT_TRUE(bs.candidates(0).empty());
    EXPECT_FALSE(bs.update(x.data()));
    ct::SurfaceMesh m{{{0, 1, 2, 3}}, {}};
    bs.init(m, {}, false, {}, x.data());
    EXPECT_EQ(bs.candidate_count(), 0u);
    ct::SurfaceMesh point{{{0, 0, 0, -1}}, {}};
    bs.init(point, slave, false, {}, x.data());
    EXPECT_EQ(bs.segment_size(), 1);
    ASSERT_EQ(bs.candidates(0).size(), 1u);   // 0.1 from the collapsed segment, within depth 0.5
    bs.init(m, slave, true, {}, x.data());    // self: node 3 is the quad's own
    EXPECT_TRUE(bs.candidates(0).empty());
}

// update() allocates nothing once the vectors have their size: a quad grid and slave points
// above it, every node oscillating (amplitude 0.3, period 40 cycles, its own phase and
// direction: the sizes stay bounded, unlike a random walk that roughens the mesh for ever),
// 50 cycles to settle, then 300 cycles (with their rebuilds) counted.
TEST(ContactBucketSearch, UpdateDoesNotAllocate) {
    {   // Is the counter above the operator new in use?
        const long before = occ_test::g_allocations.load();
        void* probe = ::operator new(32);   // a direct call: not elided like a new-expression
        ::operator delete(probe);
        if (occ_test::g_allocations.load() == before) GTEST_SKIP() << "another replacement of operator new is linked";
    }
    std::mt19937 rng(27);
    std::uniform_real_distribution<double> S(-1, 1);
    Case c;
    const int n = 41;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) add(c.x, Vec3(i, j, 0.3 * std::sin(0.4 * i)));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i)
            c.master.segments.push_back({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i});
    ct::fill_nodes(c.master);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) c.slave.push_back(add(c.x, Vec3(i + 0.5, j + 0.5, 0.4)));
    ct::BucketSearch bs;
    bs.init(c.master, c.slave, false, {}, c.x.data());
    const std::vector<double> x0 = c.x;
    std::vector<double> phase(c.x.size());
    for (double& f : phase) f = M_PI * S(rng);
    int t = 0;
    auto cycle = [&] {
        ++t;
        for (std::size_t i = 0; i < c.x.size(); ++i) c.x[i] = x0[i] + 0.3 * std::sin(2 * M_PI * t / 40 + phase[i]);
        bs.update(c.x.data());
    };
    for (int i = 0; i < 50; ++i) cycle();
    const int built = bs.rebuilds();
    const long before = occ_test::g_allocations.load();
    for (int i = 0; i < 300; ++i) cycle();
    EXPECT_EQ(occ_test::g_allocations.load() - before, 0);
    EXPECT_GT(bs.rebuilds() - built, 10);
}

// End to end: nodes placed at depth g < depth (0.45 < 0.5) below random points of a wavy quad
// sheet (radius of curvature > 10 against segments of 1) are found: their own segment is among
// their candidates, and node_segment finds a candidate with the node inside and the gap -g
// (the construction's point is the patch's closest point: round-off, 1e-12 on sizes ~30).
TEST(ContactBucketSearch, PenetratingNodesAreFound) {
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> U(0, 1);
    Case c;
    const int n = 31;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) add(c.x, Vec3(i, j, 0.5 * std::sin(0.3 * i + 0.2 * j)));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i)
            c.master.segments.push_back({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i});
    ct::fill_nodes(c.master);
    std::vector<double> depth;
    std::vector<int> home;
    for (int k = 0; k < 2000; ++k) {
        const int s = static_cast<int>(U(rng) * (n - 1) * (n - 1));
        const Segment& g = c.master.segments[s];
        Vec3 corner[4];
        for (int a = 0; a < 4; ++a) corner[a] = at(c.x, g[a]);
        const Bilinear B(corner);
        const double xi = 2 * U(rng) - 1, eta = 2 * U(rng) - 1, d = 0.45 * U(rng);   // depth auto = 0.5
        c.slave.push_back(add(c.x, B(xi, eta) - d * B.dxi(eta).cross(B.deta(xi)).normalized()));
        depth.push_back(d);
        home.push_back(s);
    }
    ct::BucketSearch bs;
    bs.init(c.master, c.slave, false, {}, c.x.data());
    EXPECT_NEAR(bs.params().depth, 0.5, 1e-12);
    double worst = 0;
    int lost = 0, home_found = 0;
    for (std::size_t k = 0; k < c.slave.size(); ++k) {
        double best = 1e300;
        for (int s : bs.candidates(static_cast<int>(k))) {
            const ct::SegmentHit h = ct::node_segment(c.x.data(), c.master.segments[s], at(c.x, c.slave[k]));
            if (h.inside && h.gap < 0) best = std::min(best, std::abs(h.gap + depth[k]));
            home_found += s == home[k];
        }
        lost += best > 1e299;
        worst = std::max(worst, best);
    }
    EXPECT_EQ(home_found, static_cast<int>(c.slave.size()));
    expect_and_record({{"penetrating nodes not found (of 2000)", double(lost), 0, "nodes"},
                       {"gap vs construction depth", worst, 1e-12, "m"}});
}

}  // namespace

// edge_edge: for random skew edges, built from a known closest pair (P, Q = P - g m, m normal to
// both directions, P and Q at chosen parameters s, t), the function returns those parameters
// and points to round-off (1e-12 of the edges' size: a 2 x 2 solve of condition about
// 1 / sin^2 of the angle between the edges, kept above 0.1 here); near-parallel edges report
// parallel.
TEST(EdgeEdge, ClosestPointsOfSkewEdges) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1), par(-0.5, 1.5);
    double worst = 0;
    int tried = 0;
    while (tried < 2000) {
        const Vec3 d1(u(rng), u(rng), u(rng)), d2(u(rng), u(rng), u(rng));
        const Vec3 c = d1.cross(d2);
        if (c.norm() < 0.1 * d1.norm() * d2.norm()) continue;
        ++tried;
        const Vec3 m = c.normalized(), P(u(rng), u(rng), u(rng));
        const double s = par(rng), t = par(rng), g = u(rng);
        const Vec3 Q = P - g * m, p0 = P - s * d1, q0 = Q - t * d2;
        const ct::EdgeHit h = ct::edge_edge(p0, p0 + d1, q0, q0 + d2);
        ASSERT_FALSE(h.parallel);
        worst = std::max({worst, std::abs(h.s - s), std::abs(h.t - t), (h.P - P).norm(), (h.Q - Q).norm()});
    }
    EXPECT_LT(worst, 1e-12);
    const Vec3 a(0, 0, 0), b(1, 0, 0);
    EXPECT_TRUE(ct::edge_edge(a, b, Vec3(0, 1, 0), Vec3(1, 1, 1e-12)).parallel);
    EXPECT_FALSE(ct::edge_edge(a, b, Vec3(0, 1, 0), Vec3(1, 1, 1e-3)).parallel);
    occ_test::record(occ_test::current_test(), "closest points of skew edges vs construction", worst, 1e-12, "absolute");
}
