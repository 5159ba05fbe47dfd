#pragma once
// Multibody contact geometry: super-ellipsoids and cylinders against bounded planes, against
// each other (a cylinder against an ellipsoid; two cylinders are not built), and FE nodes.
// Everything is expressed through the support function h(d) = max_{x in E} d.x of a convex
// body (Schneider, "Convex Bodies: The Brunn-Minkowski Theory", ch. 1): the support function
// of a super-ellipsoid has a closed form, and the penetration depth (minimum translational
// distance, Cameron & Culley 1986) of two convex bodies is the minimum over unit directions
// of the support function of their Minkowski difference.
// No function here allocates: they run at every integrator stage.
#include "solver/model/function.hpp"   // Vec3, Mat3

namespace occ::solver::contact {

// A super-ellipsoid in its own frame: (|x|/a)^n + (|y|/b)^n + (|z|/c)^n = 1, n = degree >= 2
// (MADYMO SURFACE.ELLIPSOID SEMI_AXIS DEGREE).
struct Ellipsoid {
    Vec3 semi_axis;
    int degree = 2;
};

// A right circular cylinder in its own frame (MADYMO SURFACE.CYLINDER RADIUS LENGTH): the
// axis is local x, |x| <= half_length, y^2 + z^2 <= radius^2, flat ends.
struct Cylinder {
    double radius = 0, half_length = 0;
};

// Support function and support point, d in the ellipsoid's own frame, any length (h is
// positively homogeneous of degree 1). With p = n / (n - 1) (the dual exponent, 1/p + 1/n = 1):
//   h(d) = (sum_i |a_i d_i|^p)^(1/p),   x_i = a_i sign(d_i) (|a_i d_i| / h)^(1/(n-1)).
// n = 2 is the ellipsoid h = |A d|, x = A^2 d / h. d = 0 gives h = 0, x = 0.
double support(const Ellipsoid& e, const Vec3& d);
Vec3 support_point(const Ellipsoid& e, const Vec3& d);

// Both at once and the Hessian of h, H = dx/dd (symmetric, H d = 0), for the minimisation:
//   H = q (diag(a_i |x_i| / |a_i d_i|) - x x^T / h),  q = 1 / (n - 1).
// For n > 2 the diagonal is unbounded where a component d_i -> 0 (the flat face of a boxy
// body has zero curvature, so its normal-to-point map is infinitely steep); it is frozen
// below |a_i d_i| = tau_n h, tau_n = (1e-14)^((n-1)/n) (geometry.cpp says why).
double support_hessian(const Ellipsoid& e, const Vec3& d, Vec3& x, Mat3& H);

// The cylinder's: the Minkowski sum of the axis segment and the end disc, so
//   h(d) = l |d_x| + r |d_yz|,   x = (l sign(d_x), r d_yz / |d_yz|),
//   H = r (P - q q^T) / |d_yz|,  P = diag(0, 1, 1), q = d_yz / |d_yz|.
// h is not differentiable where d_x = 0 (the side: the support set is a segment) nor where
// d_yz = 0 (the ends: a disc); there x takes the middle of the set (d_x = 0: x = 0; d_yz = 0:
// the face's centre) and H is frozen at |d_yz| = 1e-6 |d|.
double support(const Cylinder& c, const Vec3& d);
Vec3 support_point(const Cylinder& c, const Vec3& d);
double support_hessian(const Cylinder& c, const Vec3& d, Vec3& x, Mat3& H);

// The result of a pair test. `penetration` > 0: overlapping by that depth along `normal`;
// <= 0: apart (for the ellipsoid-ellipsoid case its magnitude is a lower bound of the gap, only
// its sign matters). `normal` (unit, world frame) points from the master surface into the slave
// (the direction the slave is pushed). point_master / point_slave: world points on each surface
// where the forces act (point_slave = the point of the slave deepest inside the master,
// point_master = the point of the master deepest inside the slave); the force on the slave is
// +F normal at point_slave, on the master -F normal at point_master.
struct ContactPoint {
    bool touching = false;   // penetration > 0 and (planes) within the plane's bounds
    double penetration = 0;
    Vec3 normal = Vec3::Zero(), point_master = Vec3::Zero(), point_slave = Vec3::Zero();
};

// Ellipsoid (slave; centre c, rotation R = world-from-local) against a bounded plane (master):
// the parallelogram p1 + s e1 + t e2, s, t in [0, 1], contact side n = e1 x e2 / |e1 x e2|
// (MADYMO SURFACE.PLANE, e1 = P2 - P1, e2 = P3 - P1). penetration = h_E(-n) - n.(c - p1), the
// depth of the ellipsoid's deepest point below the plane. Touching when
//   0 < penetration < h_E(n) + h_E(-n)   (some of the ellipsoid is still in front: a body that
//                                          has passed wholly through, or lies behind, is free)
// and the deepest point projected onto the plane lies inside the parallelogram. A centre
// behind the plane with part of the body still in front touches (deep penetration keeps
// being pushed back out). point_slave = the deepest point, point_master = its projection onto
// the plane, normal = n. The fields are filled whether touching or not; a degenerate plane
// (e1 x e2 = 0) never touches.
ContactPoint ellipsoid_plane(const Vec3& c, const Mat3& R, const Ellipsoid& e, const Vec3& p1, const Vec3& e1,
                             const Vec3& e2);

// Cylinder (slave; centre c, axes R) against a bounded plane (master), as ellipsoid_plane:
// penetration = h_C(-n) - n.(c - p1), the depth of its deepest point (a rim point; the whole
// side line when it lies flat, the whole face when it stands on an end). The force acts on the
// normal line through the centroid of the part below the plane (so a cylinder lying flat is
// pushed at its middle and one standing on an end at the face's centre, and the line moves
// continuously as it tilts): point_master is that centroid projected onto the plane,
// point_slave = point_master - penetration n. Touching when 0 < penetration < h_C(n) + h_C(-n)
// and point_master lies inside the parallelogram. The centroid is integrated over the axis,
// the sections being circular segments of closed-form area and moment (geometry.cpp): 8-point
// Gauss between the stations where a section turns wholly wet or dry, so the line's place
// across the axis is good to about 5e-5 r (the section's (1 - t^2)^(3/2) behaviour at its ends).
ContactPoint cylinder_plane(const Vec3& c, const Mat3& R, const Cylinder& cyl, const Vec3& p1, const Vec3& e1,
                            const Vec3& e2);

// Ellipsoid master (cm, Rm) against ellipsoid slave (cs, Rs). The Minkowski difference
// K = M - S = {m - s} has the support function, over world directions d,
//   g(d) = h_M(d) + h_S(-d) - d.(cs - cm),   h_M(d) = support(em, Rm^T d),
// and delta = min_{|d| = 1} g(d) is the signed distance of the origin inside K: delta > 0 iff
// the bodies overlap, and then it is the smallest translation separating them, the minimiser
// d* the normal (master -> slave); delta < 0 is minus their distance.
// g is minimised by damped Newton in a tangent chart of the sphere (geometry.cpp). It stops at
// a Newton decrement of 1e-13 |g| (+ round-off), after at most 50 steps, or as soon as some
// direction has g < 0 (then the bodies are apart: penetration = that g, whose magnitude is a
// lower bound of the gap). Delta is then converged to ~1e-13 relative when the minimiser is
// not at a flat face of a boxy body (n > 2, where g is not twice differentiable and the last
// digits come more slowly; 1e-12 in the tests).
// - `guess` non-zero (warm start: the previous step's normal): one minimisation from it, which
//   follows the minimum it starts in, so the normal stays continuous in time; ~0.5 us for
//   ellipsoids, ~1.5 us for n = 4, 8 (one step's motion away).
// - `guess` zero (cold): g has local minima (deep overlaps, the faces of boxy bodies), so up to
//   20 steps from each of 13 seeds (the line of centres, +- the principal axes of both bodies;
//   31 with the edge-edge directions when both are boxy), then up to 50 from the least:
//   ~15 us for ellipsoids, 100-300 us for boxy bodies. Keep the normal of a touching pair and
//   pass it back: cold starts are for first contact.
// point_master = cm + Rm support_point(em, Rm^T d*), point_slave = cs + Rs support_point(es, -Rs^T d*).
ContactPoint ellipsoid_ellipsoid(const Vec3& cm, const Mat3& Rm, const Ellipsoid& em, const Vec3& cs, const Mat3& Rs,
                                 const Ellipsoid& es, const Vec3& guess = Vec3::Zero());

// Cylinder master (cc, Rc) against an ellipsoid slave (ce, Re): the same depth
// delta = min_{|d| = 1} g(d), g(d) = h_C(Rc^T d) + h_E(-Re^T d) - d.(ce - cc), but g has a ridge
// where d is normal to the axis (side contact) and a cone point at d = +- the axis (end face
// contact), and minimisers sit on them over whole ranges of poses. So the minimum is taken
// over three candidates: g at the two axis directions; the least g on the great circle normal
// to the axis, where h_C = r and g is smooth (Newton in the angle, from the warm start's
// projection, else from the best of 16 samples); and damped Newton on the sphere from the warm
// start (cold: from the line of centres and +- the ellipsoid's axes), which finds rim
// contacts. A side or end candidate is a local minimum of g exactly when the ellipsoid's
// deepest point lies over the side (its axial coordinate within +- l) or over the face (its
// distance from the axis within r); with a warm start on the ridge the Newton search runs only
// when the candidate is not one, started just off the ridge towards where g falls. point_slave =
// the ellipsoid's deepest point, point_master = point_slave + delta d* (on the cylinder's
// surface to the minimisation's tolerance: a few nm at a rim). Apart: penetration < 0 as
// ellipsoid_ellipsoid.
ContactPoint cylinder_ellipsoid(const Vec3& cc, const Mat3& Rc, const Cylinder& cyl, const Vec3& ce, const Mat3& Re,
                                const Ellipsoid& es, const Vec3& guess = Vec3::Zero());

// A point p (an FE node) against a cylinder master (c, R), exactly: outside, its distance to
// the nearest surface point (on the side, a face or a rim); inside, to the nearer of the side
// and the faces. radius > 0 as point_in_ellipsoid (a ball around p).
ContactPoint point_in_cylinder(const Vec3& c, const Mat3& R, const Cylinder& cyl, const Vec3& p, double radius = 0);

// A point p (an FE node) against an ellipsoid master (c, R): its penetration depth is the
// ellipsoid-ellipsoid depth with a slave of zero size (h_S = 0), min over unit d of
// h_M(d) - d.(p - c): for a point inside, its distance to the surface along the normal d*.
// point_master = the surface point p is pushed to, point_slave = p. Warm-start it from the
// pair's stored normal (the separating direction while apart): from an arbitrary guess a point
// deep inside can settle in a local minimum; a cold start (zero guess) always finds the least.
// radius > 0: a ball of that radius around p (a shell node with half its thickness): the
// slave is the sphere, h_S = radius, so the depth is the point's plus the radius exactly, and
// point_slave = p - radius d* (the ball's deepest point).
ContactPoint point_in_ellipsoid(const Vec3& c, const Mat3& R, const Ellipsoid& e, const Vec3& p,
                                const Vec3& guess = Vec3::Zero(), double radius = 0);

}  // namespace occ::solver::contact
