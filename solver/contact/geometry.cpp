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

// The cylinder's h, x and H (geometry.hpp).
double evaluate(const Cylinder& c, const Vec3& d, Vec3* x_out, Mat3* H) {
    double rho = std::hypot(d[1], d[2]);
    if (rho <= 1e-14 * std::abs(d[0])) rho = 0;   // on the axis to round-off (a turned frame's axis): the face
    const double h = c.half_length * std::abs(d[0]) + c.radius * rho;
    if (x_out) {
        const double sx = d[0] > 0 ? 1.0 : d[0] < 0 ? -1.0 : 0.0;   // on the side: the segment's middle
        *x_out = rho > 0 ? Vec3(c.half_length * sx, c.radius * d[1] / rho, c.radius * d[2] / rho)
                         : Vec3(c.half_length * sx, 0, 0);           // on an end: the face's centre
    }
    if (H) {
        const double floor = 1e-6 * d.norm();
        H->setZero();
        if (rho > floor) {
            const double qy = d[1] / rho, qz = d[2] / rho;
            (*H)(1, 1) = 1 - qy * qy;
            (*H)(2, 2) = 1 - qz * qz;
            (*H)(1, 2) = (*H)(2, 1) = -qy * qz;
            *H *= c.radius / rho;
        } else if (floor > 0) {   // frozen: the disc's curvature at |d_yz| = floor, any tangent
            (*H)(1, 1) = (*H)(2, 2) = c.radius / floor;
        }
    }
    return h;
}

// The radius of a ball around the centre that holds the body.
double reach_of(const Ellipsoid& e) { return e.degree == 2 ? e.semi_axis.maxCoeff() : e.semi_axis.norm(); }
double reach_of(const Cylinder& c) { return std::hypot(c.radius, c.half_length); }

// g(d) of a pair, its derivatives, and its minimisation from one start. The master is an
// ellipsoid or a cylinder, the slave an ellipsoid.
template <class Master>
struct Pair {
    const Mat3 &Rm, &Rs;
    const Master& em;
    const Ellipsoid& es;
    Vec3 D;                          // cs - cm
    double L;                        // the size of g's terms, for round-off

    Pair(const Mat3& Rm_, const Mat3& Rs_, const Master& em_, const Ellipsoid& es_, const Vec3& D_)
        : Rm(Rm_), Rs(Rs_), em(em_), es(es_), D(D_), L(reach_of(em) + reach_of(es) + D.norm()) {}

    double g(const Vec3& d) const {
        return evaluate(em, Rm.transpose() * d, nullptr, nullptr) + support(es, -(Rs.transpose() * d)) - d.dot(D);
    }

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

namespace {
// The unit normal n and the area |e1 x e2| of the parallelogram on e1, e2; false when it is degenerate.
bool plane_normal(const Vec3& e1, const Vec3& e2, Vec3& n, double& area) {
    const Vec3 m = e1.cross(e2);
    area = m.norm();
    if (!(area > 0)) return false;
    n = m / area;
    return true;
}

// Whether p1 + q lies in the parallelogram p1 + s e1 + t e2, s, t in [0, 1] (n its unit normal,
// area |e1 x e2|): the coordinates from the dual basis (e2 x n, n x e1) / area.
bool in_parallelogram(const Vec3& q, const Vec3& e1, const Vec3& e2, const Vec3& n, double area) {
    const double s = q.dot(e2.cross(n)) / area, t = q.dot(n.cross(e1)) / area;
    return s >= 0 && s <= 1 && t >= 0 && t <= 1;
}

template <class Shape>
Vec3 point_of(const Shape& s, const Vec3& d) {
    Vec3 x;
    evaluate(s, d, &x, nullptr);
    return x;
}
}  // namespace

double support(const Ellipsoid& e, const Vec3& d) { return evaluate(e, d, nullptr, nullptr); }
Vec3 support_point(const Ellipsoid& e, const Vec3& d) { return point_of(e, d); }
double support_hessian(const Ellipsoid& e, const Vec3& d, Vec3& x, Mat3& H) { return evaluate(e, d, &x, &H); }
double support(const Cylinder& c, const Vec3& d) { return evaluate(c, d, nullptr, nullptr); }
Vec3 support_point(const Cylinder& c, const Vec3& d) { return point_of(c, d); }
double support_hessian(const Cylinder& c, const Vec3& d, Vec3& x, Mat3& H) { return evaluate(c, d, &x, &H); }

ContactPoint ellipsoid_plane(const Vec3& c, const Mat3& R, const Ellipsoid& e, const Vec3& p1, const Vec3& e1,
                             const Vec3& e2) {
    ContactPoint cp;
    Vec3 n;
    double area;
    if (!plane_normal(e1, e2, n, area)) return cp;
    Vec3 x;
    const double h = evaluate(e, -(R.transpose() * n), &x, nullptr);   // h_E(-n) = h_E(n): symmetric body
    cp.normal = n;
    cp.penetration = h - n.dot(c - p1);
    cp.point_slave = c + R * x;
    cp.point_master = cp.point_slave + cp.penetration * n;
    cp.touching = cp.penetration > 0 && cp.penetration < 2 * h && in_parallelogram(cp.point_master - p1, e1, e2, n, area);
    return cp;
}

ContactPoint ellipsoid_ellipsoid(const Vec3& cm, const Mat3& Rm, const Ellipsoid& em, const Vec3& cs, const Mat3& Rs,
                                 const Ellipsoid& es, const Vec3& guess) {
    // Bounding spheres first: a super-ellipsoid lies inside its box [-a, a], within |a| of its
    // centre (an ellipsoid within max a_i). Farther apart than the two radii, the line of
    // centres n separates them, g(n) < 0 is a lower bound of the gap (as the header promises)
    // and the support points along it are the surface points: no Newton step is needed.
    const Vec3 dc = cs - cm;
    const double reach = reach_of(em) + reach_of(es), dist2 = dc.squaredNorm();
    if (dist2 > reach * reach) {
        ContactPoint apart;
        apart.normal = dc / std::sqrt(dist2);
        const Vec3 dm = Rm.transpose() * apart.normal, ds = -(Rs.transpose() * apart.normal);
        apart.penetration = support(em, dm) + support(es, ds) - apart.normal.dot(dc);
        apart.point_master = cm + Rm * support_point(em, dm);
        apart.point_slave = cs + Rs * support_point(es, ds);
        return apart;
    }
    const Pair<Ellipsoid> pair(Rm, Rs, em, es, dc);
    Pair<Ellipsoid>::Min best{std::numeric_limits<double>::infinity(), Vec3::UnitX(), Vec3::Zero(), Vec3::Zero()};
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
            const Pair<Ellipsoid>::Min m = pair.minimise(d, kScanSteps);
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

// ---- cylinders ---------------------------------------------------------------------------------

namespace {

// Gauss-Legendre, 8 points on [-1, 1] (Abramowitz & Stegun 25.4.30).
constexpr double kGaussX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kGaussW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// The part y < t of a disc of radius r (a circular segment): its area and its first moment about
// the line y = 0,
//   A(t) = r^2 (pi - acos(t / r)) + t sqrt(r^2 - t^2),   M(t) = -(2/3) (r^2 - t^2)^(3/2),
// so dA/dt is the chord 2 sqrt(r^2 - t^2); t clamped to [-r, r].
void disc_segment(double r, double t, double& area, double& moment) {
    const double kPi = 3.14159265358979323846;
    t = std::clamp(t, -r, r);
    const double c = std::sqrt(std::max(0.0, r * r - t * t));
    area = r * r * (kPi - std::acos(t / r)) + t * c;
    moment = -2.0 / 3.0 * c * c * c;
}

// Apart beyond the bounding balls: the line of centres separates the pair (ellipsoid_ellipsoid).
template <class Master>
bool apart_by_reach(const Vec3& cm, const Mat3& Rm, const Master& em, const Vec3& cs, const Mat3& Rs, const Ellipsoid& es,
                    ContactPoint& apart) {
    const Vec3 dc = cs - cm;
    const double reach = reach_of(em) + reach_of(es), dist2 = dc.squaredNorm();
    if (!(dist2 > reach * reach)) return false;
    apart = ContactPoint{};
    apart.normal = dc / std::sqrt(dist2);
    const Vec3 dm = Rm.transpose() * apart.normal, ds = -(Rs.transpose() * apart.normal);
    Vec3 xm, xs;
    apart.penetration = evaluate(em, dm, &xm, nullptr) + evaluate(es, ds, &xs, nullptr) - apart.normal.dot(dc);
    apart.point_master = cm + Rm * xm;
    apart.point_slave = cs + Rs * xs;
    return true;
}

using CylinderPair = Pair<Cylinder>;

// The least g on the great circle normal to the cylinder's axis, d(psi) = cos psi u + sin psi v
// (u, v its local y and z): there h_C = r, so g = r + h_E(-Rs^T d) - d.D is smooth, with
//   g' = grad f . t,  g'' = t^T (Rs H_E Rs^T) t - grad f . d,   grad f = -Rs x_E - D,
// t = d'(psi). Newton (a gradient step where g'' <= 0), capped at 0.5 rad, with Armijo.
CylinderPair::Min equator_minimum(const CylinderPair& P, const Vec3& guess) {
    const Vec3 u = P.Rm.col(1), v = P.Rm.col(2);
    auto dir = [&](double psi) { return Vec3(std::cos(psi) * u + std::sin(psi) * v); };
    double psi = 0;
    if (std::hypot(guess.dot(u), guess.dot(v)) > 1e-3 * guess.norm()) {
        psi = std::atan2(guess.dot(v), guess.dot(u));
    } else {   // no usable start: the best of 16 samples
        double least = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 16; ++i) {
            const double a = 2 * 3.14159265358979323846 * i / 16, gi = P.g(dir(a));
            if (gi < least) least = gi, psi = a;
        }
    }
    Vec3 d = dir(psi);
    double g = P.g(d);
    for (int it = 0; it < kMaxNewton; ++it) {
        Vec3 xs;
        Mat3 Hs;
        evaluate(P.es, -(P.Rs.transpose() * d), &xs, &Hs);
        const Vec3 grad = -(P.Rs * xs) - P.D, t = -std::sin(psi) * u + std::cos(psi) * v;
        const double g1 = grad.dot(t), g2 = t.dot(P.Rs * Hs * P.Rs.transpose() * t) - grad.dot(d);
        double step = g2 > 0 ? -g1 / g2 : (g1 > 0 ? -0.5 : 0.5);
        step = std::clamp(step, -0.5, 0.5);
        const double slope = g1 * step;   // <= 0
        if (-slope <= kTol * std::abs(g) + 1e-16 * P.L) break;
        bool accepted = false;
        for (double alpha = 1; alpha > 1e-6; alpha /= 2) {
            const Vec3 dt = dir(psi + alpha * step);
            const double gt = P.g(dt);
            if (gt <= g + 1e-4 * alpha * slope) {
                psi += alpha * step, d = dt, g = gt, accepted = true;
                break;
            }
        }
        if (!accepted) break;
    }
    return {g, d, Vec3::Zero(), Vec3::Zero()};
}

// Whether a candidate on the ridge (d normal to the axis) or at an end (d along it) is a local
// minimum of g over the sphere: the one-sided slopes off it, l -+ w (side) and r - rho (end),
// are not negative, w and rho being the axial and radial coordinates of the ellipsoid's deepest
// point in the cylinder's frame.
// The ellipsoid's deepest point along -d in the cylinder's frame.
Vec3 deepest_local(const CylinderPair& P, const Vec3& d) {
    return P.Rm.transpose() * (P.Rs * support_point(P.es, -(P.Rs.transpose() * d)) + P.D);
}

bool ridge_is_minimum(const CylinderPair& P, const Vec3& d, bool end) {
    const Vec3 q = deepest_local(P, d);
    const double slack = 1e-12 * P.L;
    return end ? std::hypot(q[1], q[2]) <= P.em.radius + slack : std::abs(q[0]) <= P.em.half_length + slack;
}

// A start for Newton off a ridge or end candidate that is not a minimum: turned by 1e-3 rad
// towards where g falls (towards the deepest point's radial direction from an end, its axial
// side from the side). On the kink itself the support point is the middle of its set and the
// Newton model points nowhere useful (a step uphill, every line search failing).
Vec3 off_ridge(const CylinderPair& P, const Vec3& d, bool end) {
    const Vec3 q = deepest_local(P, d);
    Vec3 towards;
    if (end) {
        const double rho = std::hypot(q[1], q[2]);
        if (!(rho > 0)) return d;
        towards = P.Rm * Vec3(0, q[1] / rho, q[2] / rho);
    } else {
        towards = (q[0] > 0 ? 1.0 : -1.0) * P.Rm.col(0);
    }
    return (std::cos(1e-3) * d + std::sin(1e-3) * towards).normalized();
}

}  // namespace

ContactPoint cylinder_plane(const Vec3& c, const Mat3& R, const Cylinder& cyl, const Vec3& p1, const Vec3& e1,
                            const Vec3& e2) {
    ContactPoint cp;
    Vec3 n;
    double area;
    if (!plane_normal(e1, e2, n, area)) return cp;
    const double h = support(cyl, R.transpose() * n);   // h_C(-n) = h_C(n): symmetric body
    const double w0 = -n.dot(c - p1);                    // the centre's depth below the plane
    cp.normal = n;
    cp.penetration = h + w0;
    // The part below the plane: the section at axial s is the disc part y_u < t(s), t = (w0 -
    // alpha s) / k, with alpha = n.a (a the axis), k = |n - alpha a| and u = (n - alpha a) / k
    // pointing up the plane's normal. Its volume and moments are integrated over s, split where
    // a section becomes wholly wet or dry (t = -+r), where the integrand has its kinks.
    const Vec3 a = R.col(0);
    const double alpha = n.dot(a), r = cyl.radius, l = cyl.half_length;
    const Vec3 np = n - alpha * a;
    const double k = np.norm();
    const bool upright = !(k * r > 1e-14 * (r + l));
    const Vec3 u = upright ? Vec3::Zero() : Vec3(np / k);
    auto section = [&](double s, double& A, double& M) {
        const double wet = w0 - alpha * s;
        if (upright) {
            A = wet > 0 ? 3.14159265358979323846 * r * r : 0;
            M = 0;
            return;
        }
        disc_segment(r, wet / k, A, M);
    };
    double cuts[4] = {-l, l, l, l};
    int nc = 1;
    if (std::abs(alpha) > 0)
        for (double sgn : {-1.0, 1.0}) {
            const double s = (w0 + sgn * k * r) / alpha;
            if (s > -l && s < l) cuts[nc++] = s;
        }
    cuts[nc++] = l;
    for (int i = 1; i < nc; ++i)   // at most four: insertion
        for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
    double V = 0, Ms = 0, Mu = 0;
    for (int i = 0; i + 1 < nc; ++i) {
        const double mid = 0.5 * (cuts[i] + cuts[i + 1]), half = 0.5 * (cuts[i + 1] - cuts[i]);
        for (int j = 0; j < 8; ++j) {
            const double s = mid + (j % 2 ? -1 : 1) * half * kGaussX[j / 2], w = half * kGaussW[j / 2];
            double A, M;
            section(s, A, M);
            V += w * A, Ms += w * A * s, Mu += w * M;
        }
    }
    Vec3 centroid;
    if (V > 0) {
        centroid = c + Ms / V * a + Mu / V * u;
    } else {   // shallower than the quadrature resolves: the deepest point
        Vec3 x;
        evaluate(cyl, -(R.transpose() * n), &x, nullptr);
        centroid = c + R * x;
    }
    cp.point_master = centroid - n.dot(centroid - p1) * n;
    cp.point_slave = cp.point_master - cp.penetration * n;
    cp.touching = cp.penetration > 0 && cp.penetration < 2 * h && in_parallelogram(cp.point_master - p1, e1, e2, n, area);
    return cp;
}

ContactPoint cylinder_ellipsoid(const Vec3& cc, const Mat3& Rc, const Cylinder& cyl, const Vec3& ce, const Mat3& Re,
                                const Ellipsoid& es, const Vec3& guess) {
    ContactPoint cp;
    if (apart_by_reach(cc, Rc, cyl, ce, Re, es, cp)) return cp;
    const CylinderPair P(Rc, Re, cyl, es, ce - cc);
    const Vec3 axis = Rc.col(0);
    CylinderPair::Min best{std::numeric_limits<double>::infinity(), axis, Vec3::Zero(), Vec3::Zero()};
    enum { kEnd, kSide, kRim } where = kEnd;
    auto consider = [&](const CylinderPair::Min& m, decltype(where) w) {
        if (m.g < best.g) best = m, where = w;
    };
    for (double sgn : {1.0, -1.0}) consider({P.g(sgn * axis), sgn * axis, Vec3::Zero(), Vec3::Zero()}, kEnd);
    consider(equator_minimum(P, guess), kSide);
    const bool warm = guess.squaredNorm() > 0;
    if (warm) {
        const Vec3 gd = guess.normalized();
        consider({P.g(gd), gd, Vec3::Zero(), Vec3::Zero()}, kRim);
        const double along = std::abs(gd.dot(axis));
        const bool on_ridge = along < 1e-9 || along > 1 - 1e-12;
        if (best.g >= 0 && (!on_ridge || where == kRim || !ridge_is_minimum(P, best.d, where == kEnd)))
            consider(P.minimise(on_ridge && where != kRim ? off_ridge(P, best.d, where == kEnd) : gd, kMaxNewton), kRim);
        // a Newton run from a rim direction can stop next to an end's cone point or on the ridge
        // where g has no minimum (its model points uphill there): once more from just off it
        if (best.g >= 0) {
            const double al = std::abs(best.d.dot(axis));
            const bool near_end = al > 1 - 1e-9, near_side = al < 1e-6;
            if ((near_end || near_side) && !ridge_is_minimum(P, best.d, near_end))
                consider(P.minimise(off_ridge(P, best.d, near_end), kMaxNewton), kRim);
        }
    } else if (best.g >= 0) {
        // cold: rim contacts from the line of centres and +- the ellipsoid's axes, the least polished
        CylinderPair::Min rim{std::numeric_limits<double>::infinity(), axis, Vec3::Zero(), Vec3::Zero()};
        const double dist = P.D.norm();
        for (int i = 0; i < 7 && !(rim.g < 0); ++i) {
            if (i == 0 && !(dist > 1e-12 * P.L)) continue;
            const Vec3 d = i == 0 ? Vec3(P.D / dist) : Vec3((i % 2 ? 1.0 : -1.0) * Re.col((i - 1) / 2));
            const CylinderPair::Min m = P.minimise(d, kScanSteps);
            if (m.g < rim.g) rim = m;
        }
        if (rim.g >= 0) rim = P.minimise(rim.d, kMaxNewton);
        consider(rim, kRim);
    }
    const Vec3 xs = support_point(es, -(Re.transpose() * best.d));
    cp.touching = best.g > 0;
    cp.penetration = best.g;
    cp.normal = best.d;
    cp.point_slave = ce + Re * xs;
    cp.point_master = cp.point_slave + best.g * best.d;
    return cp;
}

ContactPoint point_in_cylinder(const Vec3& c, const Mat3& R, const Cylinder& cyl, const Vec3& p, double radius) {
    ContactPoint cp;
    const Vec3 q = R.transpose() * (p - c);
    const double rho = std::hypot(q[1], q[2]), l = cyl.half_length, r = cyl.radius;
    const Vec3 radial = rho > 0 ? Vec3(0, q[1] / rho, q[2] / rho) : Vec3::UnitY();   // on the axis: any
    Vec3 surface, normal;
    double depth;
    if (std::abs(q[0]) <= l && rho <= r) {   // inside: out through the nearer of the side and the faces
        const double side = r - rho, end = l - std::abs(q[0]);
        if (side < end) {
            surface = Vec3(q[0], r * radial[1], r * radial[2]);
            normal = radial;
            depth = side;
        } else {
            const double sx = q[0] >= 0 ? 1.0 : -1.0;
            surface = Vec3(sx * l, q[1], q[2]);
            normal = Vec3(sx, 0, 0);
            depth = end;
        }
    } else {   // outside: the nearest point of the solid cylinder
        // over a face (rho <= r) the nearest point keeps q's own y, z (rescaling them by rho / rho
        // leaves a round-off residue that tilts the normal of a point just off the face)
        surface = rho <= r ? Vec3(std::clamp(q[0], -l, l), q[1], q[2])
                           : Vec3(std::clamp(q[0], -l, l), r * radial[1], r * radial[2]);
        const Vec3 gap = q - surface;
        const double dist = gap.norm();
        normal = gap / dist;
        depth = -dist;
    }
    cp.penetration = depth + radius;
    cp.touching = cp.penetration > 0;
    cp.normal = R * normal;
    cp.point_master = c + R * surface;
    cp.point_slave = p - radius * cp.normal;
    return cp;
}

}  // namespace occ::solver::contact
