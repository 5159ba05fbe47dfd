// Contact geometry of super-ellipsoids (geometry.hpp).
//
// Ellipsoid-ellipsoid: delta = min_{|d|=1} g(d), g the support function of the Minkowski
// difference (geometry.hpp). g is convex and positively homogeneous of degree 1 in R^3, with
//   grad g = X_M(d) - X_S(d) (the vector between the two support points; d.grad g = g),
//   hess g = Rm H_M Rm^T + Rs H_S Rs^T   (H the Hessians of the local support functions),
// and on the sphere, in the chart d(t) = (d + B t) / |d + B t| (B = [u v], an orthonormal
// tangent basis), it has the gradient B^T grad g and the Hessian B^T (hess g) B - g I. The
// latter is positive where the principal radii of curvature of the boundary of K exceed the
// depth g (always when apart, g < 0). Damped Newton: where it is not positive definite it is
// shifted (Levenberg) and the step is capped at 0.5 (about 27 deg), then an Armijo backtracking
// line search.
//
// The line search's first trials are alpha = 1 and alpha = 1/(n - 1) for each degree n > 2:
// near a flat face of a boxy body the support function grows like |t|^p, p = n/(n-1) < 2, in
// the tangent coordinates t, and for any even p-homogeneous function Newton's step is exactly
// (n - 1) times too long (Euler: H t = (p - 1) grad), so alpha = 1/(n - 1) lands on the face
// direction in one step where plain halving converges only linearly.
#include "solver/contact/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace occ::solver::contact {

namespace {

constexpr int kMaxNewton = 50;       // steps of the minimisation (10 are typical, smooth cases 3-6)
constexpr int kMaxLineSearch = 20;   // trials of one line search
constexpr double kFloor = 1e-20;     // |a_i d_i| / h below which the Hessian's diagonal is frozen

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
            const double floor = kFloor * h;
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

// g(d) of the pair and, for the Newton step, its support points (local) and derivatives.
struct Pair {
    const Mat3 &Rm, &Rs;
    const Ellipsoid &em, &es;
    Vec3 D;   // cs - cm

    double g(const Vec3& d) const { return support(em, Rm.transpose() * d) + support(es, -(Rs.transpose() * d)) - d.dot(D); }

    double g(const Vec3& d, Vec3& xm, Vec3& xs, Vec3& grad, Mat3& hess) const {
        Mat3 Hm, Hs;
        const double hm = evaluate(em, Rm.transpose() * d, &xm, &Hm);
        const double hs = evaluate(es, -(Rs.transpose() * d), &xs, &Hs);
        grad = Rm * xm - Rs * xs - D;
        hess = Rm * Hm * Rm.transpose() + Rs * Hs * Rs.transpose();
        return hm + hs - d.dot(D);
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
    const Pair pair{Rm, Rs, em, es, cs - cm};
    const double dist = pair.D.norm();
    const double L = em.semi_axis.maxCoeff() + es.semi_axis.maxCoeff() + dist;   // the size of g's terms
    Vec3 d;
    if (guess.squaredNorm() > 0) {
        d = guess.normalized();
    } else if (dist > 1e-12 * L) {
        d = pair.D / dist;
    } else {   // coincident centres: g is even, start from the principal axis where it is least
        d = Rm.col(0);
        for (int i = 0; i < 6; ++i) {
            const Vec3 a = i < 3 ? Rm.col(i) : Rs.col(i - 3);
            if (pair.g(a) < pair.g(d)) d = a;
        }
    }
    // Line-search trials: 1, 1/(n-1) per degree n > 2 (largest first), then halving.
    const int n_lo = std::min(em.degree, es.degree), n_hi = std::max(em.degree, es.degree);
    double trial[kMaxLineSearch];
    int k = 0;
    trial[k++] = 1;
    if (n_lo > 2) trial[k++] = 1.0 / (n_lo - 1);
    if (n_hi > n_lo) trial[k++] = 1.0 / (n_hi - 1);
    if (k == 1) trial[k++] = 0.5;
    for (; k < kMaxLineSearch; ++k) trial[k] = trial[k - 1] / 2;

    Vec3 xm, xs, grad;
    Mat3 hess;
    double g = pair.g(d, xm, xs, grad, hess);
    for (int it = 0; it < kMaxNewton && g >= 0; ++it) {
        const Vec3 u = d.unitOrthogonal(), v = d.cross(u);
        const Eigen::Vector2d gt(u.dot(grad), v.dot(grad));
        Eigen::Matrix2d Ht;
        Ht << u.dot(hess * u) - g, u.dot(hess * v), v.dot(hess * u), v.dot(hess * v) - g;
        Ht(0, 1) = Ht(1, 0) = 0.5 * (Ht(0, 1) + Ht(1, 0));
        const double mean = 0.5 * (Ht(0, 0) + Ht(1, 1)), rad = std::hypot(0.5 * (Ht(0, 0) - Ht(1, 1)), Ht(0, 1));
        if (mean - rad <= 0) Ht.diagonal().array() += rad - mean + 1e-3 * (std::abs(mean + rad) + L);
        Eigen::Vector2d s = -Ht.inverse() * gt;   // 2x2, positive definite: the explicit inverse is fine
        if (s.norm() > 0.5) s *= 0.5 / s.norm();
        const double slope = gt.dot(s);   // < 0, -slope the Newton decrement when not shifted or capped
        if (-slope <= 1e-13 * std::abs(g) + 1e-16 * L) break;
        const Vec3 step = s[0] * u + s[1] * v;
        bool accepted = false;
        for (double alpha : trial) {
            const Vec3 dt = (d + alpha * step).normalized();
            if (pair.g(dt) <= g + 1e-4 * alpha * slope) {
                d = dt;
                accepted = true;
                break;
            }
        }
        if (!accepted) break;   // at round-off: no trial decreases g
        g = pair.g(d, xm, xs, grad, hess);
    }
    ContactPoint cp;
    cp.touching = g > 0;
    cp.penetration = g;
    cp.normal = d;
    cp.point_master = cm + Rm * xm;
    cp.point_slave = cs + Rs * xs;
    return cp;
}

}  // namespace occ::solver::contact
