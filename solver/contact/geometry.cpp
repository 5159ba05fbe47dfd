// Contact geometry of super-ellipsoids (geometry.hpp).
//
// Ellipsoid-ellipsoid: delta = min_{|d|=1} g(d), g the support function of the Minkowski
// difference (geometry.hpp). g is convex and positively homogeneous of degree 1 in R^3, with
//   grad g = X_M(d) - X_S(d) (the vector between the two support points; d.grad g = g),
//   hess g = Rm H_M Rm^T + Rs H_S Rs^T   (H the Hessians of the local support functions),
// and on the sphere, in the chart d(t) = (d + B t) / |d + B t| (B = [u v], an orthonormal
// tangent basis), it has the gradient B^T grad g and the Hessian B^T (hess g) B - g I. The
// latter is positive where the principal radii of curvature of the boundary of K exceed the
// depth g (always when apart, g < 0); where it is not, it is shifted (Levenberg) to 0.01 L
// (L the size of the pair). Damped Newton: the step is capped at 0.5 (27 deg) and halved until
// it satisfies Armijo's condition.
//
// The minimisation stops at a Newton decrement -grad.s (~ 2 (g - min g)) below 1e-13 |g| +
// 1e-16 L. At a flat face of a boxy body (n > 2) the support function grows like |t|^p,
// p = n/(n-1) < 2, in the tangent coordinates t, so its Hessian is unbounded there; frozen
// below tau_n (evaluate) it stays finite, and tau_n = (1e-14)^((n-1)/n) is the direction
// error at which the excess h |t|^p of g is ~ 1e-14 h: a frozen Hessian larger than that
// would make the decrement under-estimate what is left, and a start exactly on a face normal
// (a principal-axis seed, a warm start from a flat contact) would report convergence at once.
#include "solver/contact/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occ::solver::contact {

namespace {

constexpr int kMaxNewton = 50;       // Newton steps of one minimisation (ellipsoids take 3-10, boxy bodies 10-50)
constexpr int kScanSteps = 20;       // Newton steps from each seed of a cold start
constexpr int kMaxLineSearch = 20;   // halvings of one line search
constexpr double kTol = 1e-13;       // Newton decrement / |g| at which a minimisation stops
constexpr double kShift = 1e-2;      // the least curvature (times L) of a shifted Hessian

// h(d); with x, x(d); with H, the Hessian dx/dd (geometry.hpp).
double evaluate(const Ellipsoid& e, const Vec3& d, Vec3* x_out, Mat3* H) {
    const Vec3& a = e.semi_axis;
    const Vec3 ad = a.cwiseProduct(d);
    Vec3 x = Vec3::Zero();
    double h = 0;
    if (e.degree == 2) {   // the ellipsoid: h = |A d|, x = A^2 d / h, H = (A^2 - x x^T) / h
        h = ad.norm();
        if (h > 0) x = a.cwiseProduct(ad) / h;
        if (H) *H = h > 0 ? Mat3((Mat3(a.cwiseAbs2().asDiagonal()) - x * x.transpose()) / h) : Mat3::Zero();
    } else {
        // r_i = |a_i d_i|^q, q = 1/(n-1), so that |a_i d_i|^p = |a_i d_i| r_i (p = 1 + q), S = h^p
        // and h^-q = h / S: x_i = a_i sign(d_i) r_i h / S.
        const double q = 1.0 / (e.degree - 1);
        Vec3 r;
        double S = 0;
        for (int i = 0; i < 3; ++i) {
            const double w = std::abs(ad[i]);
            r[i] = std::pow(w, q);
            S += w * r[i];
        }
        if (S > 0) {
            h = std::pow(S, 1 / (1 + q));
            for (int i = 0; i < 3; ++i) x[i] = std::copysign(a[i] * r[i] * h / S, d[i]);
        }
        if (H && S > 0) {   // H = q (diag(a_i^2 |a_i d_i|^(q-1) h / S) - x x^T / h)
            const double floor = std::pow(1e-14, 1 / (1 + q)) * h;   // tau_n h (the file's head)
            Vec3 diag;
            for (int i = 0; i < 3; ++i) {
                const double w = std::abs(ad[i]);
                diag[i] = a[i] * a[i] * h / S * (w >= floor ? r[i] / w : std::pow(floor, q - 1));
            }
            *H = q * (Mat3(diag.asDiagonal()) - x * x.transpose() / h);
        } else if (H) {
            H->setZero();
        }
    }
    if (x_out) *x_out = x;
    return h;
}

// g(d) of a pair, its derivatives, and its minimisation from one start.
struct Pair {
    const Mat3 &Rm, &Rs;
    const Ellipsoid &em, &es;
    Vec3 D;                          // cs - cm
    double L;                        // the size of g's terms, for round-off

    Pair(const Mat3& Rm_, const Mat3& Rs_, const Ellipsoid& em_, const Ellipsoid& es_, const Vec3& D_)
        : Rm(Rm_), Rs(Rs_), em(em_), es(es_), D(D_), L(em.semi_axis.maxCoeff() + es.semi_axis.maxCoeff() + D.norm()) {}

    double g(const Vec3& d) const { return support(em, Rm.transpose() * d) + support(es, -(Rs.transpose() * d)) - d.dot(D); }

    double g(const Vec3& d, Vec3& xm, Vec3& xs, Vec3& grad, Mat3& hess) const {
        Mat3 Hm, Hs;
        const double hm = evaluate(em, Rm.transpose() * d, &xm, &Hm);
        const double hs = evaluate(es, -(Rs.transpose() * d), &xs, &Hs);
        grad = Rm * xm - Rs * xs - D;
        hess = Rm * Hm * Rm.transpose() + Rs * Hs * Rs.transpose();
        return hm + hs - d.dot(D);
    }

    struct Min {
        double g;
        Vec3 d, xm, xs;   // the direction, the support points (local)
    };

    // Damped Newton from the unit direction d (the file's head); stops at g < 0 (apart).
    Min minimise(Vec3 d, int max_steps) const {
        Vec3 xm, xs, grad;
        Mat3 hess;
        double g = this->g(d, xm, xs, grad, hess);
        for (int it = 0; it < max_steps && g >= 0; ++it) {
            const Vec3 u = d.unitOrthogonal(), v = d.cross(u);
            const Eigen::Vector2d gt(u.dot(grad), v.dot(grad));
            const double b = u.dot(hess * v);
            Eigen::Matrix2d Ht;
            Ht << u.dot(hess * u) - g, b, b, v.dot(hess * v) - g;
            const double mean = 0.5 * (Ht(0, 0) + Ht(1, 1)), rad = std::hypot(0.5 * (Ht(0, 0) - Ht(1, 1)), Ht(0, 1));
            if (mean - rad <= 0) Ht.diagonal().array() += rad - mean + kShift * L;
            Eigen::Vector2d s = -Ht.inverse() * gt;   // 2x2, positive definite: the explicit inverse is fine
            if (s.norm() > 0.5) s *= 0.5 / s.norm();
            const double slope = gt.dot(s);   // < 0; -slope is the Newton decrement, ~ 2 (g - min g)
            if (-slope <= kTol * std::abs(g) + 1e-16 * L) break;
            const Vec3 step = s[0] * u + s[1] * v;
            bool accepted = false;
            double alpha = 1;
            for (int k = 0; k < kMaxLineSearch; ++k, alpha /= 2) {
                const Vec3 dt = (d + alpha * step).normalized();
                if (this->g(dt) <= g + 1e-4 * alpha * slope) {
                    d = dt;
                    accepted = true;
                    break;
                }
            }
            if (!accepted) break;   // at round-off: no trial decreases g
            g = this->g(d, xm, xs, grad, hess);
        }
        return {g, d, xm, xs};
    }
};

}  // namespace

double support(const Ellipsoid& e, const Vec3& d) { return evaluate(e, d, nullptr, nullptr); }

Vec3 support_point(const Ellipsoid& e, const Vec3& d) {
    Vec3 x;
    evaluate(e, d, &x, nullptr);
    return x;
}

double support_hessian(const Ellipsoid& e, const Vec3& d, Vec3& x, Mat3& H) { return evaluate(e, d, &x, &H); }

ContactPoint ellipsoid_plane(const Vec3& c, const Mat3& R, const Ellipsoid& e, const Vec3& p1, const Vec3& e1,
                             const Vec3& e2) {
    ContactPoint cp;
    const Vec3 m = e1.cross(e2);
    const double area = m.norm();
    if (!(area > 0)) return cp;
    const Vec3 n = m / area;
    Vec3 x;
    const double h = evaluate(e, -(R.transpose() * n), &x, nullptr);   // h_E(-n) = h_E(n): symmetric body
    cp.normal = n;
    cp.penetration = h - n.dot(c - p1);
    cp.point_slave = c + R * x;
    cp.point_master = cp.point_slave + cp.penetration * n;
    // Coordinates in the parallelogram: r = s e1 + t e2, solved with the dual basis (e2 x n, n x e1) / area.
    const Vec3 r = cp.point_master - p1;
    const double s = r.dot(e2.cross(n)) / area, t = r.dot(n.cross(e1)) / area;
    cp.touching = cp.penetration > 0 && cp.penetration < 2 * h && s >= 0 && s <= 1 && t >= 0 && t <= 1;
    return cp;
}

ContactPoint ellipsoid_ellipsoid(const Vec3& cm, const Mat3& Rm, const Ellipsoid& em, const Vec3& cs, const Mat3& Rs,
                                 const Ellipsoid& es, const Vec3& guess) {
    // Bounding spheres first: a super-ellipsoid lies inside its box [-a, a], within |a| of its
    // centre (an ellipsoid within max a_i). Farther apart than the two radii, the line of
    // centres n separates them, g(n) < 0 is a lower bound of the gap (as the header promises)
    // and the support points along it are the surface points: no Newton step is needed.
    const Vec3 dc = cs - cm;
    auto radius = [](const Ellipsoid& e) { return e.degree == 2 ? e.semi_axis.maxCoeff() : e.semi_axis.norm(); };
    const double reach = radius(em) + radius(es), dist2 = dc.squaredNorm();
    if (dist2 > reach * reach) {
        ContactPoint apart;
        apart.normal = dc / std::sqrt(dist2);
        const Vec3 dm = Rm.transpose() * apart.normal, ds = -(Rs.transpose() * apart.normal);
        apart.penetration = support(em, dm) + support(es, ds) - apart.normal.dot(dc);
        apart.point_master = cm + Rm * support_point(em, dm);
        apart.point_slave = cs + Rs * support_point(es, ds);
        return apart;
    }
    const Pair pair(Rm, Rs, em, es, dc);
    Pair::Min best{std::numeric_limits<double>::infinity(), Vec3::UnitX(), Vec3::Zero(), Vec3::Zero()};
    if (guess.squaredNorm() > 0) {
        best = pair.minimise(guess.normalized(), kMaxNewton);
    } else {
        // Cold: g has local minima (deep overlaps; the faces of boxy bodies), so a short search
        // from each seed: the line of centres, +- the principal axes of both bodies and, for two
        // boxy bodies, +- the edge-edge directions (the candidate axes of the separating-axis
        // test for boxes); the least is polished. Apart (g < 0) from any seed: done.
        const double dist = pair.D.norm();
        const int seeds = em.degree > 2 && es.degree > 2 ? 31 : 13;
        for (int i = 0; i < seeds && !(best.g < 0); ++i) {
            Vec3 d;
            if (i == 0) {
                if (!(dist > 1e-12 * pair.L)) continue;
                d = pair.D / dist;
            } else if (i <= 12) {
                d = (i % 2 ? 1.0 : -1.0) * (i <= 6 ? Rm.col((i - 1) / 2) : Rs.col((i - 7) / 2));
            } else {
                const Vec3 c = Rm.col((i - 13) / 6).cross(Rs.col((i - 13) / 2 % 3));
                if (c.norm() < 1e-6) continue;   // parallel axes: their faces are seeds already
                d = (i % 2 ? 1.0 : -1.0) * c.normalized();
            }
            const Pair::Min m = pair.minimise(d, kScanSteps);
            if (m.g < best.g) best = m;
        }
        if (best.g >= 0) best = pair.minimise(best.d, kMaxNewton);
    }
    ContactPoint cp;
    cp.touching = best.g > 0;
    cp.penetration = best.g;
    cp.normal = best.d;
    cp.point_master = cm + Rm * best.xm;
    cp.point_slave = cs + Rs * best.xs;
    return cp;
}

ContactPoint point_in_ellipsoid(const Vec3& c, const Mat3& R, const Ellipsoid& e, const Vec3& p, const Vec3& guess,
                                double radius) {
    const Ellipsoid ball{Vec3::Constant(radius), 2};
    return ellipsoid_ellipsoid(c, R, e, p, Mat3::Identity(), ball, guess);
}

}  // namespace occ::solver::contact
