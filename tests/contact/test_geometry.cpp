// Verification of the contact geometry (solver/contact/geometry.cpp): the super-ellipsoid
// support function against surface sampling, ellipsoid-plane depths against closed forms,
// ellipsoid-ellipsoid penetration depths against brute-force minimisation over directions.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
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


// The implicit function sum (|x_i| / a_i)^n (1 on the surface).
double implicit(const ct::Ellipsoid& e, const Vec3& x) {
    double f = 0;
    for (int i = 0; i < 3; ++i) f += std::pow(std::abs(x[i]) / e.semi_axis[i], e.degree);
    return f;
}

// The surface point in the direction u from the centre (local frame): u / f(u)^(1/n).
Vec3 radial(const ct::Ellipsoid& e, const Vec3& u) { return u / std::pow(implicit(e, u), 1.0 / e.degree); }

double rel_err(double a, double b) { return std::abs(a - b) / std::abs(b); }

// ---- support function -------------------------------------------------------------------------

// h(d) against the maximum of d.x over 400 000 surface points (the radial projection of a
// Fibonacci lattice, smooth for even n: spacing theta ~ 5.6e-3 on the sphere, at most ~ 3
// times that on the surface where it is steep to the radial direction). The sampled maximum
// is a lower bound (never above h to round-off), and below it by second order in the spacing
// at the support point (d is normal there): (kappa / 2) (3 r theta)^2 ~ 1e-4 r for the
// smallest radius of curvature ~ r / 10 of the boxy n = 8; tolerance 2e-4 relative.
// The support point: on the surface (implicit = 1 to 1e-12), d.x = h, outward normal grad f ~ d.
TEST(ContactSupport, AgainstSurfaceSampling) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> len(0.5, 2.0);
    const int N = 400000;
    double worst_brute = 0, worst_surface = 0, worst_normal = 0;
    for (int n : {2, 4, 8}) {
        const ct::Ellipsoid e{Vec3(0.3, 0.2, 0.1), n};
        std::vector<Vec3> pts(N);
        for (int i = 0; i < N; ++i) pts[i] = radial(e, fibonacci(i, N));
        std::vector<Vec3> dirs = {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 2), Vec3(1, 0, -1), Vec3(0, 0.3, 1)};
        for (int k = 0; k < 40; ++k) dirs.push_back(len(rng) * random_unit(rng));
        for (const Vec3& d : dirs) {
            const double h = ct::support(e, d);
            double brute = -1e300;
            for (const Vec3& x : pts) brute = std::max(brute, d.dot(x));
            EXPECT_LE(brute, h * (1 + 1e-14)) << "n " << n;
            worst_brute = std::max(worst_brute, (h - brute) / h);

            const Vec3 x = ct::support_point(e, d);
            EXPECT_NEAR(d.dot(x), h, 1e-14 * h);
            worst_surface = std::max(worst_surface, std::abs(implicit(e, x) - 1));
            Vec3 grad;   // grad f = n sign(x_i) |x_i|^(n-1) / a_i^n
            for (int i = 0; i < 3; ++i)
                grad[i] = std::copysign(std::pow(std::abs(x[i]) / e.semi_axis[i], n - 1) / e.semi_axis[i], x[i]);
            worst_normal = std::max(worst_normal, grad.normalized().cross(d.normalized()).norm());
            EXPECT_GT(grad.dot(d), 0);
        }
    }
    EXPECT_LE(worst_brute, 2e-4);
    EXPECT_LE(worst_surface, 1e-12);
    EXPECT_LE(worst_normal, 1e-12);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "support vs sampled max (n = 2, 4, 8)", worst_brute, 2e-4, "relative");
    occ_test::record(t, "support point on the surface", worst_surface, 1e-12, "|f - 1|");
    occ_test::record(t, "surface normal at support point vs d", worst_normal, 1e-12, "sin angle");
}

// The Hessian dx/dd against central differences of support_point (step 1e-6 |d|: truncation
// ~ 1e-12, round-off ~ 1e-10 relative), directions with all components away from zero.
TEST(ContactSupport, HessianMatchesFiniteDifferences) {
    std::mt19937 rng(3);
    double worst = 0;
    for (int n : {2, 4, 8}) {
        const ct::Ellipsoid e{Vec3(0.3, 0.2, 0.1), n};
        for (int k = 0; k < 20; ++k) {
            const Vec3 d = random_unit(rng);
            Vec3 x;
            Mat3 H, fd;
            ct::support_hessian(e, d, x, H);
            const double eps = 1e-6;
            for (int j = 0; j < 3; ++j) {
                Vec3 dp = d, dm = d;
                dp[j] += eps;
                dm[j] -= eps;
                fd.col(j) = (ct::support_point(e, dp) - ct::support_point(e, dm)) / (2 * eps);
            }
            worst = std::max(worst, (H - fd).norm() / H.norm());
            EXPECT_LE((H * d).norm(), 1e-12 * H.norm());   // h is 1-homogeneous: x(d) is constant along d
        }
    }
    EXPECT_LE(worst, 1e-6);
    occ_test::record(occ_test::current_test(), "support Hessian vs central differences", worst, 1e-6, "relative");
}

// ---- ellipsoid against plane ------------------------------------------------------------------

struct Plane {
    Vec3 p1, e1, e2;
    Vec3 n() const { return e1.cross(e2).normalized(); }
    Vec3 at(double s, double t) const { return p1 + s * e1 + t * e2; }
};

Plane random_plane(std::mt19937& rng) {   // a skew parallelogram, 2 x 1.5, anywhere
    const Mat3 Q = random_rotation(rng);
    return {Q * Vec3(0.3, -0.2, 0.1), Q * Vec3(2, 0, 0), Q * Vec3(0.5, 1.5, 0)};
}

// A sphere of radius r with its centre at height s over a plane (random pose): penetration
// r - s to round-off, normal n, the points c - r n and c - s n.
TEST(ContactPlane, SphereDepthIsRadiusMinusDistance) {
    std::mt19937 rng(5);
    const double r = 0.1;
    const ct::Ellipsoid ball{Vec3(r, r, r), 2};
    double worst = 0;
    for (int k = 0; k < 20; ++k) {
        const Plane pl = random_plane(rng);
        const Vec3 n = pl.n();
        const double s = 0.01 + 0.085 * k / 19;
        const Vec3 c = pl.at(0.4, 0.6) + s * n;
        const auto cp = ct::ellipsoid_plane(c, random_rotation(rng), ball, pl.p1, pl.e1, pl.e2);
        EXPECT_TRUE(cp.touching);
        worst = std::max(worst, std::abs(cp.penetration - (r - s)));
        EXPECT_LE((cp.normal - n).norm(), 1e-15);
        EXPECT_LE((cp.point_slave - (c - r * n)).norm(), 1e-15);
        EXPECT_LE((cp.point_master - (c - s * n)).norm(), 1e-15);
    }
    EXPECT_LE(worst, 1e-15);
    occ_test::record(occ_test::current_test(), "sphere on plane: depth vs r - s", worst, 1e-15, "m");
}

// A rotated ellipsoid: h_E(-n) = sqrt(n^T R A^2 R^T n) (A = diag(a, b, c)), the deepest point
// c - R A^2 R^T n / h; tolerance 1e-14 relative (round-off of the two evaluations).
TEST(ContactPlane, RotatedEllipsoidClosedForm) {
    std::mt19937 rng(6);
    const ct::Ellipsoid e{Vec3(0.3, 0.2, 0.1), 2};
    const Mat3 A2 = e.semi_axis.cwiseAbs2().asDiagonal();
    double worst = 0;
    for (int k = 0; k < 20; ++k) {
        const Plane pl = random_plane(rng);
        const Vec3 n = pl.n();
        const Mat3 R = random_rotation(rng);
        const double h = std::sqrt(n.dot(R * A2 * R.transpose() * n)), s = 0.5 * h;
        const Vec3 c = pl.at(0.5, 0.5) + s * n;
        const auto cp = ct::ellipsoid_plane(c, R, e, pl.p1, pl.e1, pl.e2);
        EXPECT_TRUE(cp.touching);
        worst = std::max(worst, rel_err(cp.penetration, h - s));
        EXPECT_LE((cp.point_slave - (c - R * A2 * R.transpose() * n / h)).norm(), 1e-14 * h);
        EXPECT_NEAR(n.dot(cp.point_master - pl.p1), 0, 1e-14);
    }
    EXPECT_LE(worst, 1e-14);
    occ_test::record(occ_test::current_test(), "rotated ellipsoid on plane vs closed form", worst, 1e-14, "relative");
}

// The bounds of the parallelogram (skew edges): the deepest point's projection 1e-3 inside
// each edge touches, 1e-3 outside does not; the sphere's overlap with the plane is the same.
TEST(ContactPlane, ParallelogramBounds) {
    std::mt19937 rng(8);
    const double r = 0.1, eps = 1e-3;
    const ct::Ellipsoid ball{Vec3(r, r, r), 2};
    const Plane pl = random_plane(rng);
    const Vec3 n = pl.n();
    const double st[4][2] = {{0, 0.5}, {1, 0.5}, {0.5, 0}, {0.5, 1}};
    for (const auto& edge : st) {
        for (double side : {-1.0, 1.0}) {   // -1: inside, +1: outside
            double s = edge[0], t = edge[1];
            if (s == 0 || s == 1) s += side * eps * (s == 0 ? -1 : 1);
            if (t == 0 || t == 1) t += side * eps * (t == 0 ? -1 : 1);
            const auto cp = ct::ellipsoid_plane(pl.at(s, t) + 0.05 * n, Mat3::Identity(), ball, pl.p1, pl.e1, pl.e2);
            EXPECT_NEAR(cp.penetration, 0.05, 1e-15);
            EXPECT_EQ(cp.touching, side < 0) << "s " << s << " t " << t;
        }
    }
}

// The rule for the back side: touching while 0 < penetration < h(n) + h(-n), i.e. while some of
// the ellipsoid is in front of the plane. A centre behind with part in front still touches
// (deep penetration is pushed back), a body wholly behind or through does not.
TEST(ContactPlane, BackSideDoesNotTouch) {
    std::mt19937 rng(9);
    const ct::Ellipsoid e{Vec3(0.3, 0.2, 0.1), 4};
    const Plane pl = random_plane(rng);
    const Vec3 n = pl.n();
    const Mat3 R = random_rotation(rng);
    const double h = ct::support(e, R.transpose() * n);
    struct Case {
        double s;   // height of the centre over the plane, in units of h
        bool touching;
    };
    for (const Case& k : {Case{1.01, false}, Case{0.99, true}, Case{0.2, true}, Case{-0.5, true}, Case{-0.99, true},
                          Case{-1.01, false}, Case{-3, false}}) {
        const auto cp = ct::ellipsoid_plane(pl.at(0.5, 0.5) + k.s * h * n, R, e, pl.p1, pl.e1, pl.e2);
        EXPECT_NEAR(cp.penetration, (1 - k.s) * h, 1e-14);
        EXPECT_EQ(cp.touching, k.touching) << "centre at " << k.s << " h";
    }
}

// A cube-like super-ellipsoid (n = 4, 8; half-height 0.05) resting flat on the plane, turned
// about the plane normal: the support along a local axis is exactly the semi-axis, so the
// penetration is the half-height minus the centre's height to round-off. The deepest point is
// the face centre at its height to round-off, but sideways only to a (eps a / c)^(1/(n-1)):
// the support point is infinitely sensitive to the direction at a flat face (x_i ~ d_i^(1/(n-1))),
// and the local direction carries eps ~ 1e-16 (allowed: 1e-14) from R^T n. For n = 8 that is
// ~1e-3 of the size: where a flat face rests on a plane the force point is ill-defined.
TEST(ContactPlane, BoxyResting) {
    std::mt19937 rng(10);
    double worst = 0, wobble[2] = {0, 0};
    for (int n : {4, 8}) {
        const ct::Ellipsoid box{Vec3(0.1, 0.08, 0.05), n};
        const Plane pl = random_plane(rng);
        const Vec3 nz = pl.n(), nx = pl.e1.normalized(), ny = nz.cross(nx);
        for (double turn : {0.0, 0.3, 1.2}) {
            Mat3 R;   // local z along the plane normal, turned by `turn` about it
            R.col(0) = std::cos(turn) * nx + std::sin(turn) * ny;
            R.col(1) = -std::sin(turn) * nx + std::cos(turn) * ny;
            R.col(2) = nz;
            const Vec3 c = pl.at(0.5, 0.5) + 0.046 * nz;
            const auto cp = ct::ellipsoid_plane(c, R, box, pl.p1, pl.e1, pl.e2);
            EXPECT_TRUE(cp.touching);
            worst = std::max(worst, std::abs(cp.penetration - 0.004));
            const Vec3 r = cp.point_slave - (c - 0.05 * nz);
            EXPECT_NEAR(r.dot(nz), 0, 1e-15);
            EXPECT_LE(r.norm(), 0.1 * std::pow(1e-14 * 0.1 / 0.05, 1.0 / (n - 1)));
            EXPECT_LE((cp.point_master - (cp.point_slave + cp.penetration * nz)).norm(), 1e-15);
            wobble[n == 8] = std::max(wobble[n == 8], r.norm());
        }
    }
    EXPECT_LE(worst, 1e-15);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "boxy (n = 4, 8) resting: depth vs half-height - height", worst, 1e-15, "m");
    occ_test::record(t, "n = 4 resting: deepest point off the face centre", wobble[0], 2.7e-6, "m");
    occ_test::record(t, "n = 8 resting: deepest point off the face centre", wobble[1], 1.1e-3, "m");
}

// ---- ellipsoid against ellipsoid --------------------------------------------------------------

struct Pair {
    Vec3 cm, cs;
    Mat3 Rm, Rs;
    ct::Ellipsoid em, es;
    double g(const Vec3& d) const {   // the Minkowski-difference support function (geometry.hpp)
        return ct::support(em, Rm.transpose() * d) + ct::support(es, -(Rs.transpose() * d)) - d.dot(cs - cm);
    }
    ct::ContactPoint solve(const Vec3& guess = Vec3::Zero()) const {
        return ct::ellipsoid_ellipsoid(cm, Rm, em, cs, Rs, es, guess);
    }
    double size() const { return em.semi_axis.maxCoeff() + es.semi_axis.maxCoeff(); }
};

// A random pair overlapping by construction: the centres lie along u at `f` times the sum of the
// radial extents along u, so the segment between them is covered by the two bodies (f < 1).
Pair random_pair(std::mt19937& rng, int nm, int ns, double f) {
    std::uniform_real_distribution<double> axis(0.05, 0.3);
    Pair p;
    p.em = {Vec3(axis(rng), axis(rng), axis(rng)), nm};
    p.es = {Vec3(axis(rng), axis(rng), axis(rng)), ns};
    p.Rm = random_rotation(rng);
    p.Rs = random_rotation(rng);
    const Vec3 u = random_unit(rng);
    p.cm = Vec3(0.1, -0.2, 0.3);
    const double extent = radial(p.em, p.Rm.transpose() * u).norm() + radial(p.es, -(p.Rs.transpose() * u)).norm();
    p.cs = p.cm + f * extent * u;
    return p;
}

// Brute force: the least g over a 20 000-point Fibonacci lattice (spacing theta_c ~ 0.025), then
// over a 201 x 201 tangent grid of half-width 3 theta_c around the best (spacing 7.5e-4).
struct Brute {
    double g;
    Vec3 d;
    double spacing;
};
Brute brute_min(const Pair& p) {
    const int N = 20000;
    const double theta_c = std::sqrt(4 * M_PI / N);
    Brute b{1e300, Vec3::Zero(), 3 * theta_c / 100};
    for (int i = 0; i < N; ++i) {
        const Vec3 d = fibonacci(i, N);
        const double g = p.g(d);
        if (g < b.g) b = {g, d, b.spacing};
    }
    const Vec3 d0 = b.d, u = d0.unitOrthogonal(), v = d0.cross(u);
    for (int i = -100; i <= 100; ++i)
        for (int j = -100; j <= 100; ++j) {
            const Vec3 d = (d0 + b.spacing * (i * u + j * v)).normalized();
            const double g = p.g(d);
            if (g < b.g) b = {g, d, b.spacing};
        }
    return b;
}

// The brute force's resolution: g(d) - g* <= C theta^p for a direction error theta, p = n/(n-1)
// of the boxier body (the support function of degree n is C^{1, p-1}: |t|^p at a flat face;
// p = 2 for ellipsoids, whose Hessian on the sphere is bounded by the largest radii of
// curvature), with C = sum of a_max^2 / a_min (those radii for n = 2).
double brute_tolerance(const Pair& p, const Brute& b) {
    const int n = std::max(p.em.degree, p.es.degree);
    double C = 0;
    for (const auto* e : {&p.em, &p.es}) C += e->semi_axis.maxCoeff() * e->semi_axis.maxCoeff() / e->semi_axis.minCoeff();
    return C * std::pow(b.spacing, n / (n - 1.0));
}

// The error of delta estimated from the optimality residual: the tangential part r of
// grad g = point_master - point_slave and the Hessian on the sphere B^T (hess g) B - g I
// (support_hessian): g - g* ~ r^T H^-1 r / 2.
double delta_error_estimate(const Pair& p, const ct::ContactPoint& cp) {
    const Vec3 d = cp.normal, u = d.unitOrthogonal(), v = d.cross(u);
    Vec3 x;
    Mat3 Hm, Hs;
    ct::support_hessian(p.em, p.Rm.transpose() * d, x, Hm);
    ct::support_hessian(p.es, -(p.Rs.transpose() * d), x, Hs);
    const Mat3 H = p.Rm * Hm * p.Rm.transpose() + p.Rs * Hs * p.Rs.transpose();
    Eigen::Matrix<double, 3, 2> B;
    B << u, v;
    const Eigen::Matrix2d Ht = B.transpose() * H * B - cp.penetration * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d r = B.transpose() * (cp.point_master - cp.point_slave);
    return 0.5 * r.dot(Ht.ldlt().solve(r));
}

// Two spheres (random rotations): delta = r1 + r2 - |dc| and the normal dc / |dc| to round-off;
// the force points on the line of centres.
TEST(ContactEllipsoids, TwoSpheres) {
    std::mt19937 rng(21);
    double worst = 0;
    for (int k = 0; k < 20; ++k) {
        const double r1 = 0.1, r2 = 0.15;
        const Vec3 u = random_unit(rng), cm(0.3, 0.1, -0.2);
        const double dist = 0.02 + 0.22 * k / 19;
        const Pair p{cm, cm + dist * u, random_rotation(rng), random_rotation(rng), {Vec3(r1, r1, r1), 2},
                     {Vec3(r2, r2, r2), 2}};
        for (const Vec3& guess : {Vec3(Vec3::Zero()), Vec3((u + 0.3 * u.unitOrthogonal()).eval())}) {
            const auto cp = p.solve(guess);
            EXPECT_TRUE(cp.touching);
            worst = std::max(worst, std::abs(cp.penetration - (r1 + r2 - dist)));
            EXPECT_LE((cp.normal - u).norm(), 1e-8);
            EXPECT_LE((cp.point_master - (cm + r1 * cp.normal)).norm(), 1e-14);
            EXPECT_LE((cp.point_slave - (p.cs - r2 * cp.normal)).norm(), 1e-14);
        }
    }
    EXPECT_LE(worst, 1e-15);
    occ_test::record(occ_test::current_test(), "two spheres: delta vs r1 + r2 - |dc|", worst, 1e-15, "m");
}

// Overlapping random pairs of degrees (2,2), (2,4), (4,4), (2,8), (8,8), at three depths: Newton's
// delta is g at some direction, so it can not be below the true minimum; it must not be above
// the brute force's (to round-off: 1e-15 size), which it can only be when Newton stops in
// another local minimum or short of convergence; and the brute force must be within its
// resolution of it (brute_tolerance).
// Where the minimiser is away from flat faces (n = 2) Newton's own optimality residual gives
// the delta error: <= 1e-12 relative.
TEST(ContactEllipsoids, OverlappingVsBruteForce) {
    std::mt19937 rng(22);
    const int degrees[5][2] = {{2, 2}, {2, 4}, {4, 4}, {2, 8}, {8, 8}};
    double worst_below = -1e300, worst_res = 0, worst_conv = 0;
    for (const auto& nn : degrees) {
        for (int k = 0; k < 12; ++k) {
            const Pair p = random_pair(rng, nn[0], nn[1], k % 3 == 0 ? 0.5 : k % 3 == 1 ? 0.8 : 0.95);
            const Brute b = brute_min(p);
            const auto cp = p.solve();
            const double L = p.size(), tol = brute_tolerance(p, b);
            ASSERT_GT(b.g, 0);
            EXPECT_TRUE(cp.touching);
            EXPECT_LE(cp.penetration, b.g + 1e-15 * L) << "degrees " << nn[0] << "," << nn[1] << " case " << k;
            EXPECT_LE(b.g - cp.penetration, tol);
            EXPECT_NEAR(cp.penetration, p.g(cp.normal), 1e-15 * L);
            worst_below = std::max(worst_below, (cp.penetration - b.g) / L);
            worst_res = std::max(worst_res, (b.g - cp.penetration) / tol);
            EXPECT_NEAR(cp.normal.norm(), 1, 1e-15);
            // the force points are on their surfaces
            EXPECT_NEAR(implicit(p.em, p.Rm.transpose() * (cp.point_master - p.cm)), 1, 1e-12);
            EXPECT_NEAR(implicit(p.es, p.Rs.transpose() * (cp.point_slave - p.cs)), 1, 1e-12);
            if (nn[0] == 2 && nn[1] == 2) {
                const double e = delta_error_estimate(p, cp) / cp.penetration;
                EXPECT_LE(e, 1e-12);
                worst_conv = std::max(worst_conv, e);
            }
        }
    }
    const std::string t = occ_test::current_test();
    occ_test::record(t, "Newton delta above brute force (worst)", std::max(worst_below, 0.0), 1e-15, "of size");
    occ_test::record(t, "brute force above Newton / grid resolution", worst_res, 1, "fraction of bound");
    occ_test::record(t, "n = 2: delta error from optimality residual", worst_conv, 1e-12, "relative");
}

// Translating the slave by delta along the normal makes the pair just touch: the recomputed
// penetration (cold start and warm start) is 0 to 1e-9 of the size; 1e-6 of the size further
// they are apart, 1e-6 less they overlap.
TEST(ContactEllipsoids, TranslatingByDeltaJustTouches) {
    std::mt19937 rng(23);
    double worst = 0;
    for (int n : {2, 4, 8}) {
        for (int k = 0; k < 10; ++k) {
            Pair p = random_pair(rng, 2 + (k % 2) * (n - 2), n, 0.7);
            const auto cp = p.solve();
            const double L = p.size();
            const Vec3 cs0 = p.cs;
            p.cs = cs0 + cp.penetration * cp.normal;
            for (const Vec3& guess : {Vec3(Vec3::Zero()), cp.normal}) {
                const auto c2 = p.solve(guess);
                worst = std::max(worst, std::abs(c2.penetration) / L);
                EXPECT_LE(std::abs(c2.penetration), 1e-9 * L) << "n " << n << " case " << k;
            }
            p.cs = cs0 + (cp.penetration + 1e-6 * L) * cp.normal;
            EXPECT_FALSE(p.solve(cp.normal).touching);
            EXPECT_FALSE(p.solve().touching);
            p.cs = cs0 + (cp.penetration - 1e-6 * L) * cp.normal;
            EXPECT_TRUE(p.solve(cp.normal).touching);
            EXPECT_TRUE(p.solve().touching);
        }
    }
    occ_test::record(occ_test::current_test(), "|penetration| after translating by delta", worst, 1e-9, "of size");
}

// Separated pairs (the centres further apart along u than the supports: g(u) < 0): not
// touching, and -penetration a lower bound of the gap -min g (brute force, to its resolution).
TEST(ContactEllipsoids, SeparatedAreApart) {
    std::mt19937 rng(24);
    for (int n : {2, 4, 8}) {
        for (int k = 0; k < 10; ++k) {
            Pair p = random_pair(rng, n, 2, 0.5);
            const Vec3 u = (p.cs - p.cm).normalized();
            const double hsum = ct::support(p.em, p.Rm.transpose() * u) + ct::support(p.es, -(p.Rs.transpose() * u));
            p.cs = p.cm + (hsum * (1.001 + 0.5 * k)) * u;
            const auto cp = p.solve();
            EXPECT_FALSE(cp.touching);
            EXPECT_LT(cp.penetration, 0);
            const Brute b = brute_min(p);
            EXPECT_LE(-cp.penetration, -b.g + brute_tolerance(p, b));
        }
    }
}

// A warm start from a guess 0.2 rad off the answer converges to the same delta (1e-13 relative)
// and normal (1e-6: the direction is determined to sqrt of the delta accuracy).
TEST(ContactEllipsoids, WarmStartConvergesToSameAnswer) {
    std::mt19937 rng(25);
    double worst = 0;
    for (int n : {2, 4, 8}) {
        for (int k = 0; k < 10; ++k) {
            const Pair p = random_pair(rng, n, n, 0.8);
            const auto cold = p.solve();
            const Vec3 off = (cold.normal + 0.2 * random_unit(rng).cross(cold.normal)).normalized();
            const auto warm = p.solve(off);
            worst = std::max(worst, rel_err(warm.penetration, cold.penetration));
            EXPECT_LE(rel_err(warm.penetration, cold.penetration), 1e-13) << "n " << n << " case " << k;
            EXPECT_LE((warm.normal - cold.normal).norm(), 1e-6);
        }
    }
    occ_test::record(occ_test::current_test(), "warm start 0.2 rad off: delta vs cold start", worst, 1e-13, "relative");
}

// Coincident centres: finite results; two spheres give r1 + r2, other pairs the brute force's
// minimum (g is even then: the least over +-d).
TEST(ContactEllipsoids, CoincidentCentres) {
    std::mt19937 rng(26);
    const Pair spheres{Vec3(1, 2, 3), Vec3(1, 2, 3), Mat3::Identity(), Mat3::Identity(), {Vec3(0.1, 0.1, 0.1), 2},
                       {Vec3(0.2, 0.2, 0.2), 2}};
    const auto cs = spheres.solve();
    EXPECT_NEAR(cs.penetration, 0.3, 1e-15);
    EXPECT_NEAR(cs.normal.norm(), 1, 1e-15);
    EXPECT_TRUE(cs.point_master.allFinite() && cs.point_slave.allFinite());
    for (int n : {2, 4, 8}) {
        for (int k = 0; k < 5; ++k) {
            Pair p = random_pair(rng, n, 2, 0.5);
            p.cs = p.cm;
            const auto cp = p.solve();
            ASSERT_TRUE(std::isfinite(cp.penetration) && cp.normal.allFinite() && cp.point_master.allFinite() &&
                        cp.point_slave.allFinite());
            const Brute b = brute_min(p);
            EXPECT_LE(cp.penetration, b.g + 1e-15 * p.size()) << "n " << n << " case " << k;
            EXPECT_LE(b.g - cp.penetration, brute_tolerance(p, b));
        }
    }
}

// Boxy faces (the minimiser at a flat face: g is not twice differentiable there, the case for
// the line search's 1/(n-1) trial). A sphere over the top face of a cube-like n = 4 / n = 8 body
// at a small lateral offset, and two identical aligned n = 8 bodies (their Minkowski difference
// is the same body doubled), all in a random common pose. Reference: the depth of the sphere
// centre (resp. the centre offset) under the top surface z(x, y) = c (1 - |x/a|^n - |y/b|^n)^(1/n)
// of the cube (resp. doubled body), measured vertically; the true distance differs by
// ~ depth slope^2 / 2 < 1e-15 (the face's slope there is < 1e-7).
TEST(ContactEllipsoids, BoxyFaces) {
    std::mt19937 rng(27);
    auto top = [](const Vec3& a, int n, double x, double y) {
        return a.z() * std::pow(1 - std::pow(std::abs(x / a.x()), n) - std::pow(std::abs(y / a.y()), n), 1.0 / n);
    };
    double worst = 0;
    for (int n : {4, 8}) {
        const Mat3 Q = random_rotation(rng);
        const Vec3 c0(0.2, 0.1, -0.3), a(0.1, 0.08, 0.05);
        const ct::Ellipsoid box{a, n};
        const double r = 0.04;
        const Vec3 off = n == 4 ? Vec3(5e-4, -4e-4, 0.08) : Vec3(0.01, -0.008, 0.08);   // slopes < 1e-7
        const Pair sphere{c0, c0 + Q * off, Q, random_rotation(rng), box, {Vec3(r, r, r), 2}};
        const double ref_sphere = r - (off.z() - top(a, n, off.x(), off.y()));
        if (n == 8) {
            const Pair twins{c0, c0 + Q * off, Q, Q, box, box};
            const double ref_twins = top(2 * a, n, off.x(), off.y()) - off.z();
            for (const Vec3& guess : {Vec3(Vec3::Zero()), Vec3(Q.col(2))}) {
                const auto cp = twins.solve(guess);
                worst = std::max(worst, rel_err(cp.penetration, ref_twins));
                EXPECT_LE(rel_err(cp.penetration, ref_twins), 1e-12);
                EXPECT_GT(cp.normal.dot(Q.col(2)), 1 - 1e-10);
            }
        }
        for (const Vec3& guess : {Vec3(Vec3::Zero()), Vec3(Q.col(2)), Vec3((Q * Vec3(0.3, 0.2, 1)).normalized())}) {
            const auto cp = sphere.solve(guess);
            worst = std::max(worst, rel_err(cp.penetration, ref_sphere));
            EXPECT_LE(rel_err(cp.penetration, ref_sphere), 1e-12) << "n " << n;
            EXPECT_GT(cp.normal.dot(Q.col(2)), 1 - 1e-10);
        }
    }
    occ_test::record(occ_test::current_test(), "boxy faces (n = 4, 8): delta vs face depth", worst, 1e-12, "relative");
}

}  // namespace

// A point inside an ellipsoid (an FE node against a multibody surface): its depth is its
// distance to the surface. Reference: a sphere, r - |p - c| exactly; rotated ellipsoids of
// degree 2 and 4, the distance to a dense surface sampling (the sampling's nearest point is an
// upper bound within the lattice spacing of the true nearest point). Points outside give a
// negative depth.
TEST(ContactPoint, DepthInsideIsTheDistanceToTheSurface) {
    std::mt19937 rng(7);
    const ct::Ellipsoid sphere{Vec3(0.1, 0.1, 0.1), 2};
    double worst_sphere = 0, worst = 0;
    for (int k = 0; k < 50; ++k) {
        const Vec3 c = 0.1 * random_unit(rng), p = c + 0.09 * (k + 1) / 51.0 * random_unit(rng);
        const ct::ContactPoint cp = ct::point_in_ellipsoid(c, random_rotation(rng), sphere, p);
        ASSERT_TRUE(cp.touching);
        worst_sphere = std::max(worst_sphere, std::abs(cp.penetration - (0.1 - (p - c).norm())));
        EXPECT_NEAR((cp.point_master - cp.point_slave).norm(), cp.penetration, 1e-12);
    }
    EXPECT_LT(worst_sphere, 1e-14);   // Newton stops at a decrement of 1e-13 |g|: ~5e-15 m here
    for (int degree : {2, 4}) {
        const ct::Ellipsoid e{Vec3(0.12, 0.07, 0.05), degree};
        const int N = 200000;
        std::vector<Vec3> surface(N);
        for (int i = 0; i < N; ++i) {   // the surface point in direction u of the lattice
            const Vec3 u = fibonacci(i, N);
            surface[static_cast<size_t>(i)] = u / std::pow(implicit(e, u), 1.0 / degree);
        }
        for (int k = 0; k < 20; ++k) {
            const Mat3 R = random_rotation(rng);
            const Vec3 local = 0.6 * Vec3(0.12, 0.07, 0.05).cwiseProduct(random_unit(rng)) * (k + 1) / 21.0;
            const Vec3 p = R * local;
            const ct::ContactPoint cp = ct::point_in_ellipsoid(Vec3::Zero(), R, e, p);
            ASSERT_TRUE(cp.touching) << "degree " << degree;
            double best = 1e30;
            for (const Vec3& x : surface) best = std::min(best, (x - local).norm());
            // The sampled nearest distance overshoots the true one by about s^2 / (2 depth), s the
            // lattice spacing (at most ~2e-3 m on a surface of area < 4 pi 0.12^2, N = 2e5) and
            // the depth at least 0.4 x 0.05 m (the points are within 60 % of the semi-axes):
            // 1e-4 m.
            EXPECT_LE(cp.penetration, best + 1e-12) << "degree " << degree;
            EXPECT_GT(cp.penetration, best - 1e-4) << "degree " << degree;
            worst = std::max(worst, best - cp.penetration);
        }
    }
    for (double x : {0.15, 0.2}) {   // just outside (the Newton exit), and beyond the bounding sphere
        const ct::ContactPoint out = ct::point_in_ellipsoid(Vec3::Zero(), Mat3::Identity(), sphere, Vec3(x, 0, 0));
        EXPECT_FALSE(out.touching) << x;
        EXPECT_NEAR(out.penetration, 0.1 - x, 1e-12) << x;   // a sphere: minus the gap exactly
    }
    occ_test::record(occ_test::current_test(), "point in a sphere: depth vs radius less the distance", worst_sphere, 1e-14, "m");
    occ_test::record(occ_test::current_test(), "point in ellipsoids: sampled nearest distance - depth (>= 0)", worst, 1e-4, "m");
}
