// Verification of the cylinder contact geometry (solver/contact/geometry.cpp, "---- cylinders"):
// the support function against surface sampling; cylinder-plane depths against closed forms and
// the force point against the wet part's centroid integrated the other way round (across the axis
// first); cylinder-ellipsoid depths against closed forms (spheres) and a brute-force minimisation
// over directions; FE nodes against closed forms and surface sampling.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "solver/contact/geometry.hpp"
#include "support/random_geometry.hpp"
#include "support/verification.hpp"

namespace {

namespace ct = occ::solver::contact;
using occ_test::fibonacci;
using occ_test::random_rotation;
using occ_test::random_unit;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

const ct::Cylinder kCyl{0.1, 0.2};   // radius, half-length: every test's cylinder
const double kR = kCyl.radius, kL = kCyl.half_length;
const double kTolAxial = 4.1e-5 * kL, kTolLateral = 5.4e-5 * kR;   // cylinder_plane's quadrature (see Centroid...)

double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
double signed_distance(const Vec3& q) {   // of a local point to the cylinder's surface, exactly (< 0 inside)
    const double ax = std::abs(q[0]) - kL, rad = std::hypot(q[1], q[2]) - kR;
    return ax <= 0 && rad <= 0 ? std::max(ax, rad) : std::hypot(std::max(ax, 0.0), std::max(rad, 0.0));
}
// A super-ellipsoid's support function from its definition (dual exponent p = n / (n - 1)), its
// implicit function (1 on the surface) and its radial extent along a unit local direction.
double h_ell(const ct::Ellipsoid& e, const Vec3& d) {
    const double p = e.degree / (e.degree - 1.0);
    double s = 0;
    for (int i = 0; i < 3; ++i) s += std::pow(std::abs(e.semi_axis[i] * d[i]), p);
    return std::pow(s, 1 / p);
}
double implicit(const ct::Ellipsoid& e, const Vec3& x) {
    double f = 0;
    for (int i = 0; i < 3; ++i) f += std::pow(std::abs(x[i]) / e.semi_axis[i], e.degree);
    return f;
}
double radial_extent(const ct::Ellipsoid& e, const Vec3& u) { return 1 / std::pow(implicit(e, u), 1.0 / e.degree); }

// ---- support function --------------------------------------------------------------------------

// h(d) against max d.x over the sampled surface (side 41 x 3600 with the rims, faces 20 x 3600): a
// lower bound, and (a linear function peaks at a rim point) below h by <= r |d_yz| dphi^2 / 8. The
// support point: d.x = h, on the surface (1e-15 of the size), the sets' middles at the kinks. The
// Hessian against central differences (step 1e-6 where x(d) is smooth: ~1e-10 relative), H d = 0.
TEST(CylinderSupport, AgainstSurfaceSampling) {
    std::mt19937 rng(31);
    const int Na = 3600;
    const double dphi = 2 * M_PI / Na;
    std::vector<Vec3> pts;
    for (int j = 0; j < Na; ++j) {
        const Vec3 rad(0, std::cos(j * dphi), std::sin(j * dphi));
        for (int i = 0; i <= 40; ++i) pts.push_back(Vec3(-kL + 2 * kL * i / 40, 0, 0) + kR * rad);
        for (int i = 1; i <= 20; ++i)
            for (double s : {-1.0, 1.0}) pts.push_back(Vec3(s * kL, 0, 0) + kR * i / 20 * rad);
    }
    double worst = 0, worst_point = 0, worst_hess = 0;
    for (int k = 0; k < 64; ++k) {
        const Vec3 d = k < 4 ? Vec3(k == 0, k == 1 ? -2 : 0, k > 1) : Vec3(uniform(rng, 0.5, 2) * random_unit(rng));
        const double h = ct::support(kCyl, d), dyz = std::hypot(d[1], d[2]);
        double brute = -1e300;
        for (const Vec3& x : pts) brute = std::max(brute, d.dot(x));
        EXPECT_LE(brute, h * (1 + 1e-15));
        EXPECT_LE(h - brute, kR * dyz * dphi * dphi / 8 + 1e-15 * h);
        worst = std::max(worst, (h - brute) / (kR * d.norm()));
        Vec3 x;
        Mat3 H, fd;
        EXPECT_EQ(ct::support_hessian(kCyl, d, x, H), h);
        EXPECT_EQ(x, ct::support_point(kCyl, d));
        EXPECT_NEAR(d.dot(x), h, 1e-15 * h);
        worst_point = std::max(worst_point, std::abs(signed_distance(x)));
        if (std::abs(d[0]) < 0.1 * d.norm() || dyz < 0.1 * d.norm()) continue;
        for (int j = 0; j < 3; ++j) {
            Vec3 dp = d, dm = d;
            dp[j] += 1e-6, dm[j] -= 1e-6;
            fd.col(j) = (ct::support_point(kCyl, dp) - ct::support_point(kCyl, dm)) / 2e-6;
        }
        worst_hess = std::max(worst_hess, (H - fd).norm() / H.norm());
        EXPECT_LE((H * d).norm(), 1e-14 * H.norm());
    }
    EXPECT_LE(worst_point, 1e-15 * (kR + kL));
    EXPECT_LE(worst_hess, 1e-6);
    EXPECT_EQ(ct::support_point(kCyl, Vec3(-2.5, 0, 0)), Vec3(-kL, 0, 0));   // the face's centre
    EXPECT_DOUBLE_EQ(ct::support(kCyl, Vec3(-2.5, 0, 0)), 2.5 * kL);
    EXPECT_LE((ct::support_point(kCyl, Vec3(0, 3, 4)) - Vec3(0, 0.6 * kR, 0.8 * kR)).norm(), 1e-16);   // x = 0
    EXPECT_EQ(ct::support(kCyl, Vec3::Zero()), 0);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "cylinder support vs sampled max", worst, dphi * dphi / 8, "of r |d|");
    occ_test::record(t, "cylinder support point off the surface", worst_point, 1e-15 * (kR + kL), "m");
    occ_test::record(t, "cylinder support Hessian vs central differences", worst_hess, 1e-6, "relative");
}

// ---- cylinder against plane --------------------------------------------------------------------

struct Plane {
    Vec3 p1, e1, e2;
    Vec3 n() const { return e1.cross(e2).normalized(); }
    Vec3 at(double s, double t) const { return p1 + s * e1 + t * e2; }
    bool inside(const Vec3& x) const {   // x's projection in the parallelogram (dual basis)
        const Vec3 m = e1.cross(e2), q = x - p1;
        const double s = q.dot(e2.cross(m)) / m.squaredNorm(), t = q.dot(m.cross(e1)) / m.squaredNorm();
        return s >= 0 && s <= 1 && t >= 0 && t <= 1;
    }
    Vec3 project(const Vec3& x) const { return x - n().dot(x - p1) * n(); }
    ct::ContactPoint solve(const Vec3& c, const Mat3& R) const { return ct::cylinder_plane(c, R, kCyl, p1, e1, e2); }
};
Plane random_plane(std::mt19937& rng) {   // a skew parallelogram, 2 x 1.5, anywhere
    const Mat3 Q = random_rotation(rng);
    return {Q * Vec3(0.3, -0.2, 0.1), Q * Vec3(2, 0, 0), Q * Vec3(0.5, 1.5, 0)};
}
// A cylinder frame, the axis at the angle theta to n leaning towards t1 (unit, normal to n), turned
// by omega about the axis.
Mat3 tilted(const Vec3& n, const Vec3& t1, double theta, double omega) {
    const Vec3 a = std::sin(theta) * t1 + std::cos(theta) * n, b = std::cos(theta) * t1 - std::sin(theta) * n;
    Mat3 R;
    R.col(0) = a;
    R.col(1) = std::cos(omega) * b + std::sin(omega) * a.cross(b);
    R.col(2) = a.cross(R.col(1));
    return R;
}

// The reference: the part below the plane integrated across the axis first. The cylinder's line at
// transverse coordinates (y, z) (y along u, the normal's part normal to the axis) is wet where
// alpha s < w0 - k y (s axial; alpha = n.a, k = |n - alpha a|, w0 the centre's depth): an interval of
// closed-form length and moment, integrated over the disc (y = r sin th, weight 2 r^2 cos^2 th) by
// 2-point Gauss on 2000 panels, split where the interval's ends reach -+l: smooth in each piece,
// so good to ~ panel^4 ~ 1e-13 relative.
struct Wet {
    double volume;
    Vec3 centroid;
};
Wet wet_part(const Vec3& c, const Mat3& R, const Vec3& n, const Vec3& p1) {
    const Vec3 a = R.col(0), np = n - n.dot(a) * a;
    const double w0 = -n.dot(c - p1), alpha = n.dot(a), k = np.norm();
    const Vec3 u = k > 0 ? Vec3(np / k) : Vec3(R.col(1));
    std::vector<double> cut = {-M_PI / 2, M_PI / 2};
    for (double y : {(w0 - alpha * kL) / k, (w0 + alpha * kL) / k, w0 / k})
        if (k > 0 && std::abs(y) < kR) cut.push_back(std::asin(y / kR));
    std::sort(cut.begin(), cut.end());
    double V = 0, Ms = 0, My = 0;
    for (size_t p = 0; p + 1 < cut.size(); ++p) {
        const double hstep = (cut[p + 1] - cut[p]) / 2000;
        for (int i = 0; i < 4000; ++i) {
            const double th = cut[p] + (i / 2 + 0.5 + (i % 2 ? 0.5 : -0.5) / std::sqrt(3.0)) * hstep;
            const double y = kR * std::sin(th), b = w0 - k * y, w = hstep * kR * kR * std::cos(th) * std::cos(th);
            double lo = -kL, hi = kL;
            if (alpha > 0) hi = std::min(hi, b / alpha);
            else if (alpha < 0) lo = std::max(lo, b / alpha);
            else if (!(b > 0)) hi = lo;
            if (hi > lo) V += w * (hi - lo), Ms += w * 0.5 * (hi * hi - lo * lo), My += w * y * (hi - lo);
        }
    }
    return {V, c + Ms / V * a + My / V * u};
}

// Random poses, the centre at 1 - 2f times the extent h = l |cos theta| + r |sin theta| (theta the
// axis's angle to n: the lowest point is a rim point, the side line lying flat, the face upright)
// over the plane, f from 1e-6 to 0.999: penetration = 2 f h (round-off, 1e-15 m). The force point
// against wet_part's centroid (projected); the reference first against the closed-form volumes
// lying flat (2 l x the segment area) and upright (pi r^2 x the depth), 1e-12. The code's tolerance:
// where a section turns wholly wet or dry its area A(t) and moment M(t) (r = 1) have (1 -+ t)^(3/2)
// endpoint singularities; 8-point Gauss-Legendre over pieces [-1, c], [c, 1], [-1, 1] gets A to
// 6.3e-6, t A to 2.8e-5 and M to 5.4e-5 of the integral of |f| (worst over c, against scipy's quad),
// so the centroid is good to kTolAxial = 4.1e-5 l along the axis (t A, and A times the mean) and
// kTolLateral = 5.4e-5 r across it (M / V).
TEST(CylinderPlane, CentroidAgainstTransverseIntegration) {
    std::mt19937 rng(42);
    const Plane pl0 = random_plane(rng);
    const Vec3 n0 = pl0.n(), t0 = pl0.e1.normalized();
    const double seg = kR * kR * (M_PI - std::acos(-0.3)) - 0.3 * kR * std::sqrt(kR * kR - 0.09 * kR * kR);
    EXPECT_NEAR(wet_part(pl0.at(0.5, 0.5) + 0.3 * kR * n0, tilted(n0, t0, M_PI / 2, 0.4), n0, pl0.p1).volume,
                2 * kL * seg, 1e-12 * 2 * kL * seg);
    EXPECT_NEAR(wet_part(pl0.at(0.5, 0.5) + 0.1 * n0, tilted(n0, t0, 0, 0.4), n0, pl0.p1).volume,
                M_PI * kR * kR * 0.1, 1e-12 * M_PI * kR * kR * 0.1);
    double worst = 0, worst_depth = 0;
    const double fs[] = {1e-6, 1e-3, 0.05, 0.3, 0.5, 0.7, 0.95, 0.999};
    for (int k = 0; k < 64; ++k) {
        const Plane pl = random_plane(rng);
        const Vec3 n = pl.n();
        const Mat3 R = random_rotation(rng);
        const double ca = std::abs(n.dot(R.col(0))), h = kL * ca + kR * std::sqrt(std::max(0.0, 1 - ca * ca));
        const double f = k < 8 ? fs[k] : uniform(rng, 0, 1);
        const Vec3 c = pl.at(0.5, 0.5) + h * (1 - 2 * f) * n;
        const auto cp = pl.solve(c, R);
        const Wet ref = wet_part(c, R, n, pl.p1);
        const double err = (cp.point_master - pl.project(ref.centroid)).norm() / (kTolAxial + kTolLateral);
        EXPECT_LE(err, 1) << "case " << k << " f " << f;
        worst = std::max(worst, err);
        worst_depth = std::max(worst_depth, std::abs(cp.penetration - 2 * f * h));
        EXPECT_LE((cp.normal - n).norm(), 1e-15);
        EXPECT_NEAR(n.dot(cp.point_master - pl.p1), 0, 1e-15);
        EXPECT_LE((cp.point_slave - (cp.point_master - cp.penetration * n)).norm(), 1e-15);
        EXPECT_EQ(cp.touching, pl.inside(ref.centroid));
    }
    EXPECT_LE(worst_depth, 1e-15);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "cylinder on plane: depth vs closed form", worst_depth, 1e-15, "m");
    occ_test::record(t, "cylinder on plane: force point vs wet centroid", worst, 1, "of 4.1e-5 l + 5.4e-5 r");
}

// Continuity as the tilt vanishes. On an end, its centre F over q0, tilted by theta towards t1, rim
// depth p (the face all wet): the wet part is a slab of axial thickness tau_c + y tan(theta) over the
// face (y towards the deep side, tau_c = (p - r sin theta) / cos theta), so exactly (mean y^2 = r^2/4)
// its centroid is F + h_c a + y_c b, y_c = tan(theta) r^2 / (4 tau_c), h_c = (tau_c^2 + tan^2(theta)
// r^2/4) / (2 tau_c): the force point is q0 + (h_c sin theta + y_c cos theta) t1, -> q0 like theta.
// Tolerance (quadrature, above) 5.4e-5 y_c + kTolAxial sin(theta) + 1e-15 m. Lying flat (centre
// fixed), tilting by alpha moves it along the axis by (chord / segment area) (l^2/3) alpha (the
// sections' depth linear along the axis) and across by < r alpha, to first order: that bound (x2).
// At theta = 0 and alpha = 0 exactly (a slab on the axis; a prism symmetric about the centre's
// normal plane) the points are q0 to round-off (1e-15 m).
TEST(CylinderPlane, PointContinuousAsTiltVanishes) {
    std::mt19937 rng(43);
    const Plane pl = random_plane(rng);
    const Vec3 n = pl.n(), t1 = pl.e1.normalized(), q0 = pl.at(0.5, 0.5);
    const double p = 0.02;
    double worst = 0;
    for (double theta : {3e-2, 1e-2, 1e-3, 1e-5, 1e-8, 1e-12, 1e-15, 0.0}) {
        const Mat3 R = tilted(n, t1, theta, 0.7);
        const auto cp = pl.solve(q0 + (kR * std::sin(theta) - p) * n + kL * R.col(0), R);
        const double tn = std::tan(theta), tau = (p - kR * std::sin(theta)) / std::cos(theta);
        const double yc = tn * kR * kR / (4 * tau), hc = (tau * tau + tn * tn * kR * kR / 4) / (2 * tau);
        const double err = (cp.point_master - (q0 + (hc * std::sin(theta) + yc * std::cos(theta)) * t1)).norm();
        const double tol = 5.4e-5 * yc + kTolAxial * std::sin(theta) + 1e-15;
        EXPECT_NEAR(cp.penetration, p, 1e-15);
        EXPECT_LE(err, tol) << "theta " << theta;
        worst = std::max(worst, err / tol);
    }
    const double s = 0.05, chord = 2 * std::sqrt(kR * kR - s * s);
    const double seg = kR * kR * (M_PI - std::acos(-s / kR)) - s * std::sqrt(kR * kR - s * s);
    const auto lying = pl.solve(q0 + s * n, tilted(n, t1, M_PI / 2, 0.3));   // the prism's middle
    const Vec3 flat = lying.point_master;
    EXPECT_NEAR(lying.penetration, kR - s, 1e-15);
    EXPECT_LE((flat - q0).norm(), 1e-15);
    for (double alpha : {1e-2, 1e-4, 1e-7, 1e-10}) {
        const Mat3 R = tilted(n, t1, M_PI / 2 - alpha, 0.3);
        const auto cp = pl.solve(q0 + s * n, R);
        EXPECT_LE((cp.point_master - flat).norm(), 2 * alpha * (chord / seg * kL * kL / 3 + kR)) << "alpha " << alpha;
        EXPECT_LE((cp.point_master - pl.project(wet_part(q0 + s * n, R, n, pl.p1).centroid)).norm(),
                  kTolAxial + kTolLateral);
    }
    occ_test::record(occ_test::current_test(), "tilted on an end: force point vs exact slab centroid", worst, 1,
                     "of the quadrature bound");
}

// Touching only while 0 < penetration < h(n) + h(-n) and the force point (the wet centroid's
// projection, not the deepest point) is inside. Tilted 0.2 rad, 0.06 deep, the wet part reaches
// ~0.3 up the axis and its centroid lies ~0.1 from the deepest point: with the deepest point 0.03
// beyond an edge (lower end outwards) or inside it (lower end inwards) only one of the two is inside,
// and the flag follows the centroid (wet_part decides; >= 5e-3 from the edge). Degenerate plane: never.
TEST(CylinderPlane, TouchingRules) {
    std::mt19937 rng(44);
    const Plane pl = random_plane(rng);
    const Vec3 n = pl.n(), t1 = pl.e1.normalized(), edge = pl.at(1, 0.5);   // +t1 leaves through s = 1
    for (double lean : {1.0, -1.0}) {
        const Mat3 R = tilted(n, -lean * t1, M_PI / 2 - 0.2, 0.0);
        const Vec3 deep = R * ct::support_point(kCyl, -(R.transpose() * n));
        for (double shift : {lean * 0.03, -0.3, 0.3}) {   // the deepest point's distance beyond the edge
            const Vec3 c = edge - (0.06 + n.dot(deep)) * n + (shift - t1.dot(deep)) * t1;
            const auto cp = pl.solve(c, R);
            const Vec3 wet = wet_part(c, R, n, pl.p1).centroid;
            EXPECT_NEAR(cp.penetration, 0.06, 1e-15);
            EXPECT_GT(std::abs(t1.dot(wet - edge)), 5e-3);
            EXPECT_EQ(cp.touching, pl.inside(wet)) << "lean " << lean << " shift " << shift;
            if (std::abs(shift) < 0.1) {
                EXPECT_NE(pl.inside(wet), pl.inside(c + deep)) << "lean " << lean;
            }
        }
    }
    const Mat3 R = random_rotation(rng);
    const double h = ct::support(kCyl, R.transpose() * n);
    for (double sh : {1.01, 0.99, -0.99, -1.01, -3.0})   // apart; touching (also centre behind); through
        EXPECT_EQ(pl.solve(pl.at(0.5, 0.5) + sh * h * n, R).touching, std::abs(sh) < 1) << sh;
    EXPECT_FALSE(ct::cylinder_plane(pl.at(0.5, 0.5), R, kCyl, pl.p1, pl.e1, 2 * pl.e1).touching);
}

// ---- cylinder against ellipsoid ----------------------------------------------------------------

struct CE {
    Vec3 cc, ce;
    Mat3 Rc, Re;
    ct::Ellipsoid el;
    double g(const Vec3& d) const {   // the Minkowski difference's support function, from the definitions
        const Vec3 q = Rc.transpose() * d;
        return kL * std::abs(q[0]) + kR * std::hypot(q[1], q[2]) + h_ell(el, -(Re.transpose() * d)) - d.dot(ce - cc);
    }
    Vec3 dir(double beta, double psi) const {   // beta from the cylinder's axis, psi about it
        return std::cos(beta) * Rc.col(0) + std::sin(beta) * (std::cos(psi) * Rc.col(1) + std::sin(psi) * Rc.col(2));
    }
    ct::ContactPoint solve(const Vec3& guess = Vec3::Zero()) const {
        return ct::cylinder_ellipsoid(cc, Rc, kCyl, ce, Re, el, guess);
    }
    double size() const { return kR + kL + el.semi_axis.maxCoeff(); }
};

template <class F>
double golden(const F& f, double a, double b, double& x) {   // golden section to 1e-12 in the argument
    const double q = 0.5 * (std::sqrt(5.0) - 1);
    double x1 = b - q * (b - a), x2 = a + q * (b - a), f1 = f(x1), f2 = f(x2);
    while (b - a > 1e-12) {
        if (f1 <= f2) b = x2, x2 = x1, f2 = f1, x1 = b - q * (b - a), f1 = f(x1);
        else a = x1, x1 = x2, f1 = f2, x2 = a + q * (b - a), f2 = f(x2);
    }
    x = f1 <= f2 ? x1 : x2;
    return std::min(f1, f2);
}
// The least f over N samples of [lo, hi] (periodic: hi excluded), each sampled local minimum refined
// by golden section over its two neighbouring intervals.
template <class F>
double scan_min(const F& f, double lo, double hi, int N, bool periodic, double& xbest) {
    const double h = (hi - lo) / (periodic ? N : N - 1), inf = std::numeric_limits<double>::infinity();
    std::vector<double> v(N);
    for (int i = 0; i < N; ++i) v[i] = f(lo + i * h);
    double best = inf, x;
    for (int i = 0; i < N; ++i) {
        if (v[i] < best) best = v[i], xbest = lo + i * h;
        const double prev = i > 0 ? v[i - 1] : periodic ? v[N - 1] : inf;
        if (v[i] > prev || v[i] > (i + 1 < N ? v[i + 1] : periodic ? v[0] : inf)) continue;
        const double a = lo + (i - 1) * h, b = lo + (i + 1) * h;
        const double fx = golden(f, periodic ? a : std::max(a, lo), periodic ? b : std::min(b, hi), x);
        if (fx < best) best = fx, xbest = x;
    }
    return best;
}

// Brute force, none of the code's candidates or Newton: min g in the cylinder's polar coordinates,
// nested: for each beta the least over psi (256 samples + golden), minimised over beta (181 samples
// on [0, pi] + golden). At fixed beta g is smooth in psi; the least over psi is smooth in beta but
// for the ridge's V at beta = pi/2 (a sample, to cos(pi/2) ~ 6e-17) and the cone points at the
// poles (samples): a kink minimum is sampled exactly, a smooth one refined to 1e-12 rad (value
// ~ curvature x 1e-24, x 1e-16 at a flat point of n = 4). So the result, g at a unit direction (an
// upper bound of min g), is above it by round-off only.
struct Ref {
    double g, beta;
};
Ref brute_min(const CE& p) {
    auto over_psi = [&](double beta) {
        double psi = 0;
        if (std::sin(beta) == 0) return p.g(p.dir(beta, 0));   // a pole: g does not depend on psi
        return scan_min([&](double s) { return p.g(p.dir(beta, s)); }, 0, 2 * M_PI, 256, true, psi);
    };
    double beta = 0;
    const double g = scan_min(over_psi, 0, M_PI, 181, false, beta);
    return {g, beta};
}
double lattice_min(const CE& p) {   // the least g over 20 000 directions: an upper bound of min g
    double m = 1e300;
    for (int i = 0; i < 20000; ++i) m = std::min(m, p.g(fibonacci(i, 20000)));
    return m;
}

// A bound of the tangential residual r_t of grad g = X_C - X_E - D at the code's normal: the Newton
// stop (geometry.hpp) gives r_t^T Ht^-1 r_t <= 1e-13 |g| + 1e-16 L, Ht the Hessian on the sphere
// (support_hessian, less g, plus the Levenberg shift 0.01 L where indefinite): |r_t| <= sqrt(that x
// lambda_max). point_master = point_slave + delta normal is X_C moved by r_t: off a rim by <= |r_t|,
// off the side by |r_t|^2 / 2r (along the circle's tangent), on a face not at all.
double residual_bound(const CE& p, const ct::ContactPoint& cp) {
    const Vec3 d = cp.normal, u = d.unitOrthogonal(), v = d.cross(u);
    Vec3 x;
    Mat3 Hc, He;
    ct::support_hessian(kCyl, p.Rc.transpose() * d, x, Hc);
    ct::support_hessian(p.el, -(p.Re.transpose() * d), x, He);
    const Mat3 H = p.Rc * Hc * p.Rc.transpose() + p.Re * He * p.Re.transpose();
    Eigen::Matrix<double, 3, 2> B;
    B << u, v;
    const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(B.transpose() * H * B).eigenvalues();
    const double L = std::hypot(kR, kL) + p.el.semi_axis.norm() + (p.ce - p.cc).norm();
    const double lam = ev[1] - cp.penetration + std::max(0.0, cp.penetration - ev[0]) + 0.01 * L;
    return std::sqrt(lam * (1e-13 * std::abs(cp.penetration) + 1e-16 * L));
}

const ct::Ellipsoid kBodies[4] = {{Vec3(0.05, 0.05, 0.05), 2}, {Vec3(0.12, 0.04, 0.03), 2},
                                  {Vec3(0.1, 0.05, 0.03), 4}, {Vec3(0.05, 0.05, 0.05), 4}};
enum Kind { kSide, kEnd, kRim };

// Overlapping by construction: the ellipsoid's centre lies along the outward e from a point P of the
// surface (on the side; on a face within 0.7 r of the axis; on a rim, e diagonal) at (1 - f) times its
// radial extent along -e, so it covers the segment from P to f times that extent inside the cylinder.
CE overlapping(std::mt19937& rng, Kind kind, const ct::Ellipsoid& el, double f) {
    CE p{Vec3(0.3, -0.1, 0.2), Vec3::Zero(), random_rotation(rng), random_rotation(rng), el};
    const double phi = uniform(rng, 0, 2 * M_PI), sgn = uniform(rng, -1, 1) < 0 ? -1 : 1, gam = uniform(rng, 0.2, 1.37);
    const Vec3 radial(0, std::cos(phi), std::sin(phi)), end(sgn, 0, 0);
    const Vec3 P = kind == kSide ? Vec3(uniform(rng, -0.6, 0.6) * kL * end + kR * radial)
                   : kind == kEnd ? Vec3(kL * end + uniform(rng, 0, 0.7) * kR * radial) : Vec3(kL * end + kR * radial);
    const Vec3 e = kind == kSide ? radial : kind == kEnd ? end : Vec3(std::cos(gam) * end + std::sin(gam) * radial);
    const Vec3 ew = p.Rc * e;
    p.ce = p.cc + p.Rc * P + (1 - f) * radial_extent(el, -(p.Re.transpose() * ew)) * ew;
    return p;
}

// Spheres (radius rho) in closed form: rho less the centre's distance to the cylinder (outside), rho
// plus its distance to the nearer of side and face (inside): side r + rho - dist, end l + rho - axial
// distance, rim rho - distance to the rim circle. Tolerance: the minimisations stop at a decrement of
// 1e-13 |g| (geometry.hpp), plus round-off of O(0.3 m) terms: 1e-13 depth + 1e-15 m; the normal
// (radial, axial, from the rim point) to sqrt(2 tol / kappa), kappa the curvature of g there (the
// centre's distance to the nearest cylinder point; the radial distance on the ridge). Cold, warm
// from the exact normal and from 0.2 off it.
TEST(CylinderEllipsoid, SphereClosedForms) {
    std::mt19937 rng(51);
    const double rho = 0.05;
    const Vec3 cc(0.1, 0.2, -0.3);
    double worst = 0, worst_n = 0;
    for (int k = 0; k < 80; ++k) {
        const Mat3 Rc = random_rotation(rng);
        const double phi = uniform(rng, 0, 2 * M_PI), sgn = k % 2 ? 1 : -1, u1 = uniform(rng, 0.1, 0.95);
        const double u2 = uniform(rng, -0.9, 0.9), gam = uniform(rng, 0.1, 1.47);
        const Vec3 rad(0, std::cos(phi), std::sin(phi)), ax(sgn, 0, 0);
        Vec3 q, nl;   // the centre and the normal, local
        double depth, kappa;
        if (k % 4 == 0) {   // side
            q = u2 * kL * ax + (kR + u1 * rho) * rad, nl = rad, depth = (1 - u1) * rho, kappa = kR + u1 * rho;
        } else if (k % 4 == 1) {   // end
            q = (kL + u1 * rho) * ax + std::abs(u2) * kR * rad, nl = ax, depth = (1 - u1) * rho, kappa = u1 * rho;
        } else if (k % 4 == 2) {   // rim
            nl = std::cos(gam) * ax + std::sin(gam) * rad;
            q = kL * ax + kR * rad + u1 * rho * nl, depth = (1 - u1) * rho, kappa = u1 * rho;
        } else {   // centre inside, nearer the side or the face
            const double side = 0.09 * u1, end = 0.19 * std::abs(u2) + 0.01;
            if (std::abs(side - end) < 1e-3) continue;
            q = (kL - end) * ax + (kR - side) * rad, nl = side < end ? rad : ax;
            depth = rho + std::min(side, end), kappa = kR - side;
        }
        const CE p{cc, cc + Rc * q, Rc, random_rotation(rng), {Vec3::Constant(rho), 2}};
        const double tol = 1e-13 * depth + 1e-15, ntol = std::sqrt(2 * tol / kappa);
        for (const Vec3& guess : {Vec3(Vec3::Zero()), Vec3(Rc * nl), Vec3(Rc * (nl + 0.2 * nl.unitOrthogonal()))}) {
            const auto cp = p.solve(guess);
            EXPECT_TRUE(cp.touching);
            EXPECT_NEAR(cp.penetration, depth, tol) << "case " << k;
            EXPECT_LE((cp.normal - Rc * nl).norm(), ntol) << "case " << k;
            worst = std::max(worst, std::abs(cp.penetration - depth) / tol);
            worst_n = std::max(worst_n, (cp.normal - Rc * nl).norm() / ntol);
            EXPECT_LE((cp.point_slave - (p.ce - rho * cp.normal)).norm(), 1e-15);
            EXPECT_LE((cp.point_master - (cp.point_slave + cp.penetration * cp.normal)).norm(), 1e-15);
        }
    }
    const std::string t = occ_test::current_test();
    occ_test::record(t, "sphere on cylinder: depth vs closed form", worst, 1, "of 1e-13 depth + 1e-15 m");
    occ_test::record(t, "sphere on cylinder: normal vs closed form", worst_n, 1, "of sqrt(2 tol / kappa)");
}

// Designed overlaps (side, end, rim; a sphere, an elongated ellipsoid, n = 4 bodies; shallow to centre
// inside), cold, against the brute force: |delta - ref| <= 1e-12 of the size (the decrement stop and
// n = 4 flat points, geometry.hpp); never above the lattice minimum (no argument needed: both are g
// at unit directions); delta = g(normal) (own g, 1e-15 m); point_slave on the ellipsoid (1e-12);
// point_master = point_slave + delta normal, on the cylinder as residual_bound allows (+1e-15 m).
// Each kind of minimiser (the reference's beta pi/2; 0 or pi; between) occurs at least 8 times. Then
// after a small motion (1e-3 of the size, 1e-3 rad) warm (the last normal) and cold both give the
// brute force's depth (1e-12 of the size), where the centre is outside (f < 1: one shallow overlap;
// with the centre inside, two opposite minima can swap, and a warm start follows its own by design).
TEST(CylinderEllipsoid, AgainstBruteForce) {
    std::mt19937 rng(52);
    double worst = 0, worst_warm = 0, worst_surf[2] = {0, 0};
    int kinds[3] = {0, 0, 0};
    for (Kind kind : {kSide, kEnd, kRim})
        for (const ct::Ellipsoid& el : kBodies)
            for (double f : {0.1, 0.3, 0.6, 0.9, 1.5}) {
                const CE p = overlapping(rng, kind, el, f);
                const Ref ref = brute_min(p);
                const auto cp = p.solve();
                ASSERT_GT(ref.g, 0);
                EXPECT_LE(ref.g, lattice_min(p) + 1e-15);
                EXPECT_TRUE(cp.touching);
                EXPECT_LE(std::abs(cp.penetration - ref.g), 1e-12 * p.size())
                    << "kind " << kind << " axes " << el.semi_axis.transpose() << " n " << el.degree << " f " << f;
                worst = std::max(worst, std::abs(cp.penetration - ref.g) / p.size());
                EXPECT_NEAR(cp.normal.norm(), 1, 1e-15);
                EXPECT_NEAR(cp.penetration, p.g(cp.normal), 1e-15);
                EXPECT_NEAR(implicit(el, p.Re.transpose() * (cp.point_slave - p.ce)), 1, 1e-12);
                EXPECT_LE((cp.point_master - cp.point_slave - cp.penetration * cp.normal).norm(), 1e-15);
                const double sd = signed_distance(p.Rc.transpose() * (cp.point_master - p.cc)), cb = std::cos(ref.beta);
                const int which = std::abs(cb) < 1e-9 ? 0 : std::abs(cb) > 1 - 1e-12 ? 1 : 2;
                const double res = residual_bound(p, cp);
                const double bound = (which == 0 ? res * res / (2 * kR) : which == 1 ? 0 : res) + 1e-15;
                EXPECT_LE(std::abs(sd), bound) << "kind " << kind << " f " << f << " minimiser " << which;
                EXPECT_NEAR(ct::point_in_cylinder(p.cc, p.Rc, kCyl, cp.point_master).penetration, -sd, 1e-15);
                worst_surf[which == 2] = std::max(worst_surf[which == 2], std::abs(sd) / bound);
                ++kinds[which];
                if (f > 1) continue;   // centre inside: opposite minima can swap, a warm start follows its own
                CE q = p;
                q.ce += 1e-3 * p.size() * random_unit(rng);
                q.Re = Eigen::AngleAxisd(1e-3, random_unit(rng)).toRotationMatrix() * p.Re;
                const double ref2 = brute_min(q).g, warm = q.solve(cp.normal).penetration;
                EXPECT_LE(std::abs(warm - ref2), 1e-12 * p.size()) << "warm: kind " << kind << " f " << f;
                EXPECT_LE(std::abs(q.solve().penetration - ref2), 1e-12 * p.size()) << "cold: kind " << kind;
                worst_warm = std::max(worst_warm, std::abs(warm - ref2) / p.size());
            }
    for (int k = 0; k < 3; ++k) EXPECT_GE(kinds[k], 8) << "minimiser kind " << k;
    const std::string t = occ_test::current_test();
    occ_test::record(t, "cylinder-ellipsoid delta vs brute force (cold)", worst, 1e-12, "of size");
    occ_test::record(t, "after a small motion, warm-started: delta vs brute force", worst_warm, 1e-12, "of size");
    occ_test::record(t, "side / end minimisers: point_master off the cylinder", worst_surf[0], 1, "of the bound");
    occ_test::record(t, "rim minimisers: point_master off the cylinder", worst_surf[1], 1, "of the bound");
}

// Apart, the bounding balls overlapping (no early exit): the ellipsoid beyond a plane of normal e
// (diagonal over a rim), its centre h_C(e) + gap + h_E(-e) along e, so g(e) = -gap. penetration < 0,
// not touching, = g(normal) (the header's lower bound of the gap), cold and warm from e, the axis and
// a radial direction (normals an end or side contact would have stored). A sphere rho + gap from a
// rim point (leaning to the side: inside the reach): -penetration <= gap.
TEST(CylinderEllipsoid, ApartPairs) {
    std::mt19937 rng(54);
    int inside_reach = 0;
    for (int k = 0; k < 80; ++k) {
        const ct::Ellipsoid& el = kBodies[k % 4];
        const Mat3 Rc = random_rotation(rng);
        const double phi = uniform(rng, 0, 2 * M_PI), gam = uniform(rng, 0.15, 1.4), sgn = k % 2 ? 1 : -1;
        const Vec3 rad = Rc * Vec3(0, std::cos(phi), std::sin(phi)), ax = sgn * Rc.col(0);
        const Vec3 e = std::cos(gam) * ax + std::sin(gam) * rad;
        CE p{Vec3(0.3, -0.1, 0.2), Vec3::Zero(), Rc, random_rotation(rng), el};
        const double gap = k % 3 == 0 ? 1e-4 : 1e-2;
        p.ce = p.cc + (ct::support(kCyl, Rc.transpose() * e) + gap + h_ell(el, p.Re.transpose() * e)) * e;
        const double reach = std::hypot(kR, kL) + (el.degree == 2 ? el.semi_axis.maxCoeff() : el.semi_axis.norm());
        inside_reach += (p.ce - p.cc).norm() < reach;
        for (const Vec3& guess : {Vec3(Vec3::Zero()), e, ax, rad}) {
            const auto cp = p.solve(guess);
            EXPECT_LT(cp.penetration, 0) << "case " << k << " guess " << guess.transpose();
            EXPECT_FALSE(cp.touching);
            EXPECT_NEAR(cp.penetration, p.g(cp.normal), 1e-15);
        }
        const double g2 = k % 2 ? 1.45 : 1.2;
        const CE s{p.cc, p.cc + kL * ax + kR * rad + (0.05 + gap) * (std::cos(g2) * ax + std::sin(g2) * rad), Rc, p.Re,
                   {Vec3::Constant(0.05), 2}};
        EXPECT_LT((s.ce - s.cc).norm(), std::hypot(kR, kL) + 0.05);
        for (const Vec3& guess : {Vec3(Vec3::Zero()), ax, rad}) {
            const auto cp = s.solve(guess);
            EXPECT_LT(cp.penetration, 0) << "sphere case " << k;
            EXPECT_LE(-cp.penetration, gap + 1e-15);
        }
    }
    EXPECT_GE(inside_reach, 40);
}

// Sliding at 0.04 from the cylinder along the side, around the rim, across the end face (and back),
// 5e-4 a step, warm-started from the last normal. A sphere (rho 0.05): depth 0.01 (1e-13 depth +
// 1e-15 m, as above), the normal as the closed form (sqrt(2 tol / 0.04)), turning per step by at most
// the path's angle (5e-4 / 0.04 around the rim) + 2 x that. A roundish ellipsoid (radii of curvature
// >= R = 0.045^2 / 0.055): the depth is 1-Lipschitz in the translation (+ 2e-12 size), and as the
// body is (Blaschke) a ball of radius R plus a convex body, the normal is the direction from a convex
// set at distance R - delta: |d normal| <= 2 step / (R - delta); and warm = cold (1e-12 size).
TEST(CylinderEllipsoid, ContinuousAroundTheRim) {
    std::mt19937 rng(55);
    const Mat3 Rc = random_rotation(rng), Re = random_rotation(rng);
    const Vec3 cc(0.1, 0.2, -0.3);
    const double gap = 0.04, ds = 5e-4;
    std::vector<Vec3> path, normal;   // local
    for (double x = kL - 0.1; x < kL; x += ds) path.push_back(Vec3(x, kR + gap, 0)), normal.push_back(Vec3::UnitY());
    for (double th = 0; th < M_PI / 2; th += ds / gap)
        path.push_back(Vec3(kL + gap * std::sin(th), kR + gap * std::cos(th), 0)),
            normal.push_back(Vec3(std::sin(th), std::cos(th), 0));
    for (double y = kR; y > kR - 0.05; y -= ds) path.push_back(Vec3(kL + gap, y, 0)), normal.push_back(Vec3::UnitX());
    const ct::Ellipsoid ball{Vec3::Constant(0.05), 2}, el{Vec3(0.055, 0.05, 0.045), 2};
    const double R = 0.045 * 0.045 / 0.055, tol = 1e-13 * 0.01 + 1e-15, ntol = std::sqrt(2 * tol / gap);
    double worst = 0, worst_turn = 0;
    for (int pass = 0; pass < 4; ++pass) {   // sphere, ellipsoid; forwards, backwards
        const bool sphere = pass < 2, back = pass % 2;
        ct::ContactPoint prev;
        for (size_t j = 0; j < path.size(); ++j) {
            const size_t i = back ? path.size() - 1 - j : j;
            const CE p{cc, cc + Rc * path[i], Rc, Re, sphere ? ball : el};
            const auto cp = p.solve(j ? prev.normal : Vec3::Zero());
            const double turn = j ? (cp.normal - prev.normal).norm() : 0;
            if (sphere) {
                EXPECT_LE(std::abs(cp.penetration - 0.01), tol) << "pass " << pass << " point " << i;
                EXPECT_LE((cp.normal - Rc * normal[i]).norm(), ntol) << "pass " << pass << " point " << i;
                EXPECT_LE(turn, ds / gap + 2 * ntol) << "pass " << pass << " point " << i;
                worst = std::max(worst, std::abs(cp.penetration - 0.01));
                worst_turn = std::max(worst_turn, turn / (ds / gap + 2 * ntol));
            } else {
                ASSERT_TRUE(cp.penetration > 0 && cp.penetration < 0.6 * R) << cp.penetration;
                EXPECT_NEAR(cp.penetration, p.solve().penetration, 1e-12 * p.size()) << "pass 3, point " << i;
                EXPECT_LE(std::abs(cp.penetration - prev.penetration), j ? ds + 2e-12 * p.size() : 1) << "point " << i;
                EXPECT_LE(turn, 2 * ds / (R - std::max(cp.penetration, prev.penetration))) << "point " << i;
            }
            prev = cp;
        }
    }
    const std::string t = occ_test::current_test();
    occ_test::record(t, "sphere around the rim and back: depth vs constant 0.01", worst, tol, "m");
    occ_test::record(t, "sphere around the rim and back: normal turn per step", worst_turn, 1, "of the bound");
}

// ---- FE node against cylinder ------------------------------------------------------------------

// Points (random pose) inside, beyond the side, a face, a rim: the depth against the closed form
// (signed_distance, 1e-15 m) and the nearest of sampled surface points (side 400 x 1000, faces
// 100 x 1000, cell centres: above the true distance by at most half a cell's diagonal, < 6e-4 m);
// point_master on the surface at p + penetration normal, |normal| = 1 (so it is a nearest point, at
// the exact distance); a ball of radius 0.03 adds 0.03 and moves point_slave to p - 0.03 normal.
TEST(CylinderPoint, ClosedFormsAndSampling) {
    std::mt19937 rng(61);
    std::vector<Vec3> surf;
    for (int j = 0; j < 1000; ++j) {
        const Vec3 rad(0, std::cos(2 * M_PI * j / 1000), std::sin(2 * M_PI * j / 1000));
        for (int i = 0; i < 400; ++i) surf.push_back(Vec3(-kL + 2 * kL * (i + 0.5) / 400, 0, 0) + kR * rad);
        for (int i = 0; i < 100; ++i)
            for (double s : {-1.0, 1.0}) surf.push_back(Vec3(s * kL, 0, 0) + kR * (i + 0.5) / 100 * rad);
    }
    double worst = 0, worst_brute = 0;
    for (int k = 0; k < 60; ++k) {
        const Mat3 R = random_rotation(rng);
        const Vec3 c(0.2, -0.1, 0.05);
        const double phi = uniform(rng, 0, 2 * M_PI), sgn = k % 2 ? 1 : -1;
        const bool beyond_face = k % 4 >= 2, beyond_side = k % 2 == 1;
        const Vec3 q = Vec3(beyond_face ? sgn * uniform(rng, 1.05, 1.5) * kL : uniform(rng, -0.95, 0.95) * kL, 0, 0) +
                       kR * (beyond_side ? uniform(rng, 1.05, 2) : uniform(rng, 0.05, 0.95)) *
                           Vec3(0, std::cos(phi), std::sin(phi));
        const Vec3 p = c + R * q;
        const auto cp = ct::point_in_cylinder(c, R, kCyl, p);
        const double sd = signed_distance(q);
        worst = std::max(worst, std::abs(cp.penetration + sd));
        double brute = 1e300;
        for (const Vec3& x : surf) brute = std::min(brute, (x - q).norm());
        EXPECT_LE(brute - std::abs(sd), 6e-4) << "case " << k;
        EXPECT_GE(brute - std::abs(sd), -1e-15);
        worst_brute = std::max(worst_brute, brute - std::abs(sd));
        EXPECT_EQ(cp.touching, sd < 0);
        EXPECT_NEAR(signed_distance(R.transpose() * (cp.point_master - c)), 0, 1e-15);
        EXPECT_NEAR(cp.normal.norm(), 1, 1e-15);
        EXPECT_LE((cp.point_master - (p + cp.penetration * cp.normal)).norm(), 1e-15) << "case " << k;
        EXPECT_EQ(cp.point_slave, p);
        const auto ball = ct::point_in_cylinder(c, R, kCyl, p, 0.03);
        EXPECT_NEAR(ball.penetration, cp.penetration + 0.03, 1e-15);
        EXPECT_EQ(ball.touching, cp.penetration + 0.03 > 0);
        EXPECT_LE((ball.point_slave - (p - 0.03 * ball.normal)).norm(), 1e-15);
        EXPECT_LE((ball.normal - cp.normal).norm(), 1e-15);
    }
    EXPECT_LE(worst, 1e-15);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "point in cylinder: depth vs closed form", worst, 1e-15, "m");
    occ_test::record(t, "point in cylinder: sampled distance - exact", worst_brute, 6e-4, "m");
}

}  // namespace

// Regressions found by review. (1) A warm start from a rim direction whose Newton run ends next
// to an end's cone point, where g has no minimum (the ellipsoid's deepest point lies beyond the
// face's radius): the depth must be the cold start's (to the minimisation's 1e-13, here 1e-12 of
// the size), not the cone point's (3.2e-5 m deeper before the fix). (2) A point 4.4e-16 m off an
// end face, with a ball radius: its normal is the face's exactly, not tilted by the round-off of
// rescaling its radial offset (0.06 rad before the fix).
TEST(CylinderEllipsoid, WarmStartNextToAnEndThatIsNoMinimum) {
    const ct::Cylinder cyl{0.05, 0.1};
    const ct::Ellipsoid e{Vec3(0.04907295583617638, 0.02950894843153009, 0.029207933886764494), 4};
    const Vec3 ce(-0.04570406673452921, 0.089062847057590627, 0.11438288241267604);
    const Vec3 guess(-0.3298682277019761, 0.65419581712396446, 0.68059884308619423);
    const Mat3 Rc = Eigen::Quaterniond(0.57686949711377533, 0.72499588132891946, -0.038473235292593833, -0.37432922076953085)
                        .normalized().toRotationMatrix();
    const Mat3 Re = Eigen::Quaterniond(-0.43572684646729914, 0.58179558453290914, 0.35062522735532925, 0.59052346526424926)
                        .normalized().toRotationMatrix();
    const ct::ContactPoint warm = ct::cylinder_ellipsoid(Vec3::Zero(), Rc, cyl, ce, Re, e, guess);
    const ct::ContactPoint cold = ct::cylinder_ellipsoid(Vec3::Zero(), Rc, cyl, ce, Re, e);
    EXPECT_NEAR(warm.penetration, cold.penetration, 1e-12 * 0.3);
    EXPECT_LT((warm.normal - cold.normal).norm(), 1e-6);
}

TEST(CylinderPoint, JustOffAFaceThePushIsTheFacesNormal) {
    const ct::Cylinder cyl{1, 2};
    const ct::ContactPoint cp = ct::point_in_cylinder(Vec3::Zero(), Mat3::Identity(), cyl, Vec3(2 + 4.4e-16, 0.2, 0.3), 1e-3);
    EXPECT_TRUE(cp.touching);
    EXPECT_LT((cp.normal - Vec3::UnitX()).norm(), 1e-12) << cp.normal.transpose();
}
