// Shell and membrane kernels (kernels.hpp): SHELL4, SHELL3, MEM4, MEM3. Theory: docs/theory-fe.md.
//
// All four are rate forms in a co-rotational element frame rebuilt from the nodes at every
// evaluation (Belytschko, Lin & Tsay 1984, "Explicit algorithms for the nonlinear dynamics
// of shells", CMAME 42): the stress of each point is kept in that frame, so a rigid rotation
// of the element leaves it unchanged, and the material sees only the rate of deformation D.
//
// One evaluation (x = x(n+1), v = v(n+1/2), omega = omega(n+1/2)):
//  1. frame, shape-function gradients and D at the mid-step geometry x - dt/2 v (a velocity
//     field that is a rigid rotation there has an exactly antisymmetric gradient: D = 0, no
//     spurious strain however large the rotation);
//  2. stress update of every point of the batch in one material call (PlaneStress);
//  3. resultants, hourglass forces and internal forces (moments) at x(n+1).
//
// SHELL4: Belytschko-Tsay. Mindlin kinematics (fibre along the element normal): in-plane
//   velocity at height z: v^ + z (omega_y, -omega_x), so
//     D_xx = dv_x/dx + z dw_y/dx,  D_yy = dv_y/dy - z dw_x/dy,
//     2 D_xy = dv_x/dy + dv_y/dx + z (dw_y/dy - dw_x/dx),
//     2 D_zx = dv_z/dx + w_y,      2 D_yz = dv_z/dy - w_x        (BLT 1984, w = omega, local)
//   with one in-plane point (the uniform gradient of Flanagan & Belytschko 1981) and
//   thickness_points Gauss-Legendre points through the thickness (not Lobatto: Gauss
//   integrates the elastic bending moment exactly from 2 points on; LS-DYNA's default too).
//   The transverse shear resultants carry the factor 5/6. Forces and moments follow from
//   the virtual power A (N : d + M : k + Q . gamma). Hourglass control of Belytschko & Tsay
//   (1983/1984): generalised hourglass strain rates q = gamma . (v_x, v_y, v_z~, w_x, w_y),
//   their stresses integrated in time with the material's consistent modulus M (PointBatch::
//   modulus, mean over the thickness) and HOURGLASS_PAR r:
//     membrane  dQ = r M t A (b.b) / 8 dq          (BT 1984)
//     rotations dQ = r M t^3 A (b.b) / 192 dq      (BT 1984)
//     w         dQ = r kappa G t^3 A (b.b)^2 / 12 dq
//   (G = M (1 - nu) / 2). The w pattern h_I is also the nodal pattern of a physical twist
//   w = c x y, which the element carries through its rotations. So the transverse hourglass
//   rate is measured against the Kirchhoff modes: v_z~_I = v_zI + (x_I psi_xI + y_I psi_yI) / 2
//   with psi = (w_y, -w_x) (= -grad w for Kirchhoff) and x_I, y_I about the centroid. For any
//   quadratic w with psi = -grad w, gamma . w = -1/2 sum gamma_I r_I . psi_I (gamma is orthogonal
//   to linear fields), so q_w = 0 on every Kirchhoff mode (twist included) and on rigid
//   rotations, on any quad; the pure w hourglass (psi = 0) keeps q_w = gamma . w. Its stiffness
//   scales like bending (t^3), so cubic deflections are not shear-locked: on a square, r = 1
//   gives kappa times the Kirchhoff twisting stiffness 2 D (1 - nu) / A of the w pattern.
//   Warping: the nodes of a warped quad lie at z_I = +-w off the projection plane (the frame
//   is normal to both diagonals, so z = w h). The membrane strain is blind to it (b . h = 0),
//   but a rigid rotation about an in-plane axis would drive the membrane hourglass through
//   q = -4 w omega. The in-plane velocities of the hourglass therefore are those of the
//   projection points, joined to the nodes by rigid links (MacNeal 1978's warping
//   correction): v~_x = v_x + z dv_z/dx, v~_y = v_y + z dv_z/dy, i.e. q_m += z_gamma grad v_z
//   with z_gamma = gamma . z (the warping measure of Belytschko, Wong & Chiang 1992). The
//   Belytschko-Wong-Chiang curvature correction is not included: warped SHELL4 elements keep
//   BT's flat-projection bending (which fails the twisted-beam test), with the hourglass made
//   invariant to rigid rotations and the force system in equilibrium.
// SHELL3: C0 triangle in the same frame (constant membrane strain, constant curvature from
//   linear rotations, as Belytschko, Stolarski & Carpenter 1984), transverse shear from the
//   assumed field of MITC3 (Lee & Bathe 2004): the tangential shear of each edge, linear w and
//   the mean of the end rotations, defines gamma = a + b (-(y - yc), x - xc) (Raviart-Thomas);
//   the constant part a goes through the material, the zero-mean part b is elastic
//   (resultant kappa G t J b, J the polar moment of the triangle). Kirchhoff modes (w
//   quadratic, rotations linear) carry no shear: pure bending is exact.
// MEM4: SHELL4 without rotations (one point, plane stress, membrane hourglass with the rigid-
//   link warping term, the rotation of the links from the gradient of v_z).
// MEM3: the constant-strain triangle.
//
// Thickness: constant (no thinning from D_zz); the stable step uses the current geometry.
// Stable step: 2 / omega with an upper bound on the element's highest frequency, as the solids
// (solid8.cpp; Irons & Treharne 1971: it bounds the mesh's), times the damping factor
// sqrt(1 + r^2) - r of thesis eq. B.22 (see quad_bound / tri_in_plane_bound). The classical
// L_s / c (L_s = A / longest side, LS-DYNA's ISDO = 0) is exceeded by a lone quad 1.22 times at
// NU = 0.49, and the BLT quad's coupled w - rotation shear mode exceeded it at any NU
// (docs/theory-fe.md section 9); the L_s / c step remains the B.20 damping's Courant step.
#include "solver/fe/shell.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "parser/deck.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/kernels.hpp"

// The SHELL4 / MEM4 lane vectors never cross a call boundary (their helpers are always
// inlined), so the AVX argument-passing ABI note does not apply; GCC 12 also warns "maybe
// uninitialized" on lane-by-lane stores into arrays of vectors (a known false positive; as solid8.cpp).
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace occ::solver::fe {

ThicknessRule thickness_rule(int n) {
    ThicknessRule r;
    r.n = std::clamp(n, 1, kMaxThicknessPoints);
    // Newton on the Legendre polynomial P_n, from Tricomi's initial guesses.
    for (int i = 0; i < r.n; ++i) {
        double z = std::cos(M_PI * (i + 0.75) / (r.n + 0.5)), dp = 1;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = z;
            for (int k = 2; k <= r.n; ++k) {
                const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = r.n == 1 ? 1.0 : r.n * (z * p1 - p0) / (z * z - 1);
            const double dz = p1 / dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        r.zeta[r.n - 1 - i] = z;
        r.weight[r.n - 1 - i] = 2 / ((1 - z * z) * dp * dp);
    }
    return r;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegenerate = 1e-12;   // |cross| below this times its edges' lengths: degenerate
constexpr double kKappa = kShellShearFactor;

inline void sub3(const double* a, const double* b, double* c) {
    c[0] = a[0] - b[0];
    c[1] = a[1] - b[1];
    c[2] = a[2] - b[2];
}
inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross3(const double* a, const double* b, double* c) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

// Co-rotational frame, rows e1 e2 e3 (global components).
struct Frame {
    double e[3][3];
    void local(const double* g, double* l) const {
        l[0] = dot3(e[0], g);
        l[1] = dot3(e[1], g);
        l[2] = dot3(e[2], g);
    }
    void global(const double* l, double* g) const {
        for (int i = 0; i < 3; ++i) g[i] = l[0] * e[0][i] + l[1] * e[1][i] + l[2] * e[2][i];
    }
};

// e1 from an in-plane direction s (projected on the plane of e3), e2 = e3 x e1.
inline bool complete_frame(double* s, Frame& f) {
    const double sn = dot3(s, f.e[2]);
    for (int k = 0; k < 3; ++k) s[k] -= sn * f.e[2][k];
    const double l2 = dot3(s, s);
    if (!(l2 > 0)) return false;
    const double inv = 1 / std::sqrt(l2);
    for (int k = 0; k < 3; ++k) f.e[0][k] = s[k] * inv;
    cross3(f.e[2], f.e[0], f.e[1]);
    return true;
}

struct Quad {
    Frame f;
    double x[4], y[4], z[4];   // local node coordinates about the centroid (z: warping)
    double area;
    double b1[4], b2[4];       // one-point gradients dN_I/dx, dN_I/dy (Flanagan & Belytschko 1981 eq. 18)
    double g[4];               // hourglass vector gamma_I = h_I - (h.x) b1_I - (h.y) b2_I, h = (1,-1,1,-1)
    double zg;                 // gamma . z (warping)
    double bb;                 // b1.b1 + b2.b2
    int negative_corners;      // corners turning the wrong way (2 or more: the quad crosses itself)
};

// False when the quad is degenerate (collinear, coincident nodes, non-finite). kCorners:
// also count the corners that turn the wrong way (the end-of-step check).
template <bool kCorners>
[[gnu::always_inline]] inline bool quad_geometry(const double* const p[4], Quad& q) {
    double r31[3], r42[3], n[3];
    sub3(p[2], p[0], r31);
    sub3(p[3], p[1], r42);
    cross3(r31, r42, n);
    const double nn2 = dot3(n, n);
    if (!(nn2 > kDegenerate * kDegenerate * dot3(r31, r31) * dot3(r42, r42))) return false;
    const double inn = 1 / std::sqrt(nn2);
    for (int k = 0; k < 3; ++k) q.f.e[2][k] = n[k] * inn;
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = p[1][k] + p[2][k] - p[0][k] - p[3][k];
    if (!complete_frame(s, q.f)) return false;
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
    for (int i = 0; i < 4; ++i) {
        double d[3];
        sub3(p[i], c, d);
        q.x[i] = dot3(q.f.e[0], d);
        q.y[i] = dot3(q.f.e[1], d);
        q.z[i] = dot3(q.f.e[2], d);
    }
    const double a2 = (q.x[2] - q.x[0]) * (q.y[3] - q.y[1]) + (q.x[1] - q.x[3]) * (q.y[2] - q.y[0]);
    if (!(a2 > 0)) return false;
    q.area = 0.5 * a2;
    const double inv = 1 / a2;
    q.b1[0] = (q.y[1] - q.y[3]) * inv;
    q.b1[1] = (q.y[2] - q.y[0]) * inv;
    q.b1[2] = (q.y[3] - q.y[1]) * inv;
    q.b1[3] = (q.y[0] - q.y[2]) * inv;
    q.b2[0] = (q.x[3] - q.x[1]) * inv;
    q.b2[1] = (q.x[0] - q.x[2]) * inv;
    q.b2[2] = (q.x[1] - q.x[3]) * inv;
    q.b2[3] = (q.x[2] - q.x[0]) * inv;
    const double hx = q.x[0] - q.x[1] + q.x[2] - q.x[3], hy = q.y[0] - q.y[1] + q.y[2] - q.y[3];
    static constexpr double h[4] = {1, -1, 1, -1};
    q.zg = q.bb = 0;
    q.negative_corners = 0;
    for (int i = 0; i < 4; ++i) {
        q.g[i] = h[i] - hx * q.b1[i] - hy * q.b2[i];
        q.zg += q.g[i] * q.z[i];
        q.bb += q.b1[i] * q.b1[i] + q.b2[i] * q.b2[i];
        if constexpr (kCorners) {
            const int nx = (i + 1) & 3, pv = (i + 3) & 3;
            const double cr = (q.x[nx] - q.x[i]) * (q.y[pv] - q.y[i]) - (q.y[nx] - q.y[i]) * (q.x[pv] - q.x[i]);
            if (cr < 0) ++q.negative_corners;
        }
    }
    return true;
}

struct Tri {
    Frame f;
    double x[3], y[3];     // local node coordinates about the centroid
    double area;
    double b1[3], b2[3];   // dN_I/dx, dN_I/dy
};

[[gnu::always_inline]] inline bool tri_geometry(const double* const p[3], Tri& t) {
    double s12[3], s13[3], n[3];
    sub3(p[1], p[0], s12);
    sub3(p[2], p[0], s13);
    cross3(s12, s13, n);
    const double nn2 = dot3(n, n);
    if (!(nn2 > kDegenerate * kDegenerate * dot3(s12, s12) * dot3(s13, s13))) return false;
    const double inn = 1 / std::sqrt(nn2);
    for (int k = 0; k < 3; ++k) t.f.e[2][k] = n[k] * inn;
    if (!complete_frame(s12, t.f)) return false;
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = (p[0][k] + p[1][k] + p[2][k]) / 3;
    for (int i = 0; i < 3; ++i) {
        double d[3];
        sub3(p[i], c, d);
        t.x[i] = dot3(t.f.e[0], d);
        t.y[i] = dot3(t.f.e[1], d);
    }
    const double a2 = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
    if (!(a2 > 0)) return false;
    t.area = 0.5 * a2;
    const double inv = 1 / a2;
    t.b1[0] = (t.y[1] - t.y[2]) * inv;
    t.b1[1] = (t.y[2] - t.y[0]) * inv;
    t.b1[2] = (t.y[0] - t.y[1]) * inv;
    t.b2[0] = (t.x[2] - t.x[1]) * inv;
    t.b2[1] = (t.x[0] - t.x[2]) * inv;
    t.b2[2] = (t.x[1] - t.x[0]) * inv;
    return true;
}

template <int NN>
double longest_side(const double* const p[NN]) {
    double m = 0;
    for (int i = 0; i < NN; ++i) {
        double d[3];
        sub3(p[(i + 1) % NN], p[i], d);
        m = std::max(m, dot3(d, d));
    }
    return std::sqrt(m);
}

// B.22 for the initial step (the force kernel uses the material's own damping_ratio): the
// damping stress gamma/E C:D with gamma = E d dt_e (B.20) or E d (B.21), r = gamma / (E dt_e).
double initial_damping_ratio(const Material& m, double dte) {
    if (m.damping == DampMethod::None || !(m.damp_coef > 0)) return 0;
    if (m.damping == DampMethod::ElementStep) return m.damp_coef;
    return dte > 0 ? m.damp_coef / dte : 0;
}
inline double damped(double dte, double r) { return r > 0 ? dte * (std::sqrt(1 + r * r) - r) : dte; }

// Largest eigenvalue of the 2x2 [[a, b], [b, c]].
inline double max_eig2(double a, double b, double c) {
    const double d = 0.5 * (a - c);
    return 0.5 * (a + c) + std::sqrt(d * d + b * b);   // (not hypot: no overflow at these scales, 5x cheaper)
}

// omega^2 rho bounds of a quad (element frame), lumped mass rho t A / 4 per node and rotational
// inertia alpha rho t A / 4. With G' = sum_I (b1, b2)_I (b1, b2)_I^T, lambda = NU M, mu = (1 - NU) M / 2
// (plane stress), each strain is a linear map of the nodal velocities whose mass-weighted norm
// Cauchy-Schwarz bounds:
//   in-plane  4 (lambda tr G' + 2 mu g') + HOURGLASS_PAR M b.b (gamma.gamma + z_gamma^2 b.b) / 2
//   out of plane (shells) a0 + a1 / alpha:
//     shear  gamma_s = sum w_I b_I + mean rotation:          kappa mu (4 g' + 1 / alpha)
//     bending, curvature sym(sum psi_I (x) b_I):            t^2 (lambda tr G' + 2 mu g') / (3 alpha)
//     w hourglass q = gamma . (w + (x theta_y - y theta_x) / 2), k = r kappa mu t^3 A bb^2 / 12:
//                                                           r kappa mu t^2 bb^2 (4 gg + sum g^2 r^2 / alpha) / 12
//     rotation hourglasses, k = r M t^3 A bb / 192:         r M t^2 bb gg / (48 alpha)
// (g' = lambda_max(G'), gg = gamma.gamma). The flat element's in-plane and out-of-plane motions
// do not couple (the warping link's z_gamma is counted in-plane), so omega^2 <= their maximum.
struct QuadBound {
    double in = 0, a0 = 0, a1 = 0;
    double out(double alpha) const { return a0 + a1 / alpha; }
};
QuadBound quad_bound(const Quad& q, double M, double nu, double t, double r, bool shell) {
    // mu and lambda from NU, not PointBatch::shear_modulus: the plane-stress materials (ISOLIN,
    // ISOTEN, ISOPLA) are elastic-isotropic in their stiffest state, and the compile-time
    // rotational inertia (quad_alpha) must use the same values
    const double mu = 0.5 * (1 - nu) * M, lam = nu * M;
    double s11 = 0, s22 = 0, s12 = 0, gg = 0, ggr = 0;
    for (int i = 0; i < 4; ++i) {
        s11 += q.b1[i] * q.b1[i];
        s22 += q.b2[i] * q.b2[i];
        s12 += q.b1[i] * q.b2[i];
        gg += q.g[i] * q.g[i];
        ggr += q.g[i] * q.g[i] * (q.x[i] * q.x[i] + q.y[i] * q.y[i]);
    }
    const double tr = s11 + s22, gmax = max_eig2(s11, s12, s22);
    QuadBound b;
    b.in = 4 * (lam * tr + 2 * mu * gmax) + 0.5 * r * M * q.bb * (gg + q.zg * q.zg * q.bb);
    if (shell) {
        const double bb2 = q.bb * q.bb;
        b.a0 = kKappa * mu * 4 * gmax + r * kKappa * mu * t * t * bb2 * 4 * gg / 12;
        b.a1 = kKappa * mu + t * t * (lam * tr + 2 * mu * gmax) / 3 + r * kKappa * mu * t * t * bb2 * ggr / 12 +
               r * M * t * t * q.bb * gg / 48;
    }
    return b;
}
// The quad's rotational inertia factor: the smallest alpha >= t^2 / 12 that keeps the out-of-plane
// bound under the in-plane one (rotational inertia scaling: the rotations never set the step);
// where no alpha can (a0 >= in), the old rule max(t^2 / 12, A / 8).
double quad_alpha(const QuadBound& b, double t, double area) {
    const double phys = t * t / 12;
    if (b.in > b.a0 * (1 + 1e-9)) return std::max(phys, b.a1 / (b.in - b.a0));
    return std::max(phys, area / 8);
}
// Triangles (one strain, mass rho t A / 3): 3 (lambda tr G' + 2 mu g').
double tri_in_plane_bound(const Tri& tr, double M, double nu) {
    const double mu = 0.5 * (1 - nu) * M, lam = nu * M;
    double s11 = 0, s22 = 0, s12 = 0;
    for (int i = 0; i < 3; ++i) {
        s11 += tr.b1[i] * tr.b1[i];
        s22 += tr.b2[i] * tr.b2[i];
        s12 += tr.b1[i] * tr.b2[i];
    }
    return 3 * (lam * (s11 + s22) + 2 * mu * max_eig2(s11, s12, s22));
}
// 2 / omega from omega^2 rho, then B.22 with r = beta / dt_courant rescaled to this step.
inline double bounded_step(double w2rho, double rho, double ratio, double dt_courant) {
    if (!(w2rho > 0) || !(rho > 0)) return kInf;
    const double dte = 2 / std::sqrt(w2rho / rho);
    return damped(dte, ratio > 0 && dt_courant > 0 ? ratio * dt_courant / dte : 0);
}
// The quad's own rotational inertia factor (ElementBlock::rot_alpha, set with the lumped mass).
inline double element_alpha(const KernelContext& ctx, int e, double t, double area) {
    const auto& a = ctx.block.rot_alpha;
    return a.empty() ? std::max(t * t / 12, area / 8) : a[static_cast<std::size_t>(e)];
}

// Rotational inertia factor alpha (I = alpha m_node, m_node = element mass / nodes). The
// transverse shear couples a uniform rotation of the element's nodes with stiffness
// kappa G t A / n per node, so omega^2 = kappa G / (rho alpha) <= kappa M / (2 rho alpha)
// (G = M (1 - nu) / 2 <= M / 2). Keeping it under the membrane limit 4 M / (rho L_s^2)
// needs alpha >= kappa L_s^2 / 8 = 0.104 L_s^2; L_s^2 <= A for any quad (square) and
// <= sqrt(3) A for any triangle (equilateral): alpha = A/8 (quads, Key & Beisinger's choice,
// as Belytschko, Lin & Tsay 1984) and A/4 (triangles); never below the physical t^2/12.
inline double rot_alpha(bool quad, double t, double area) { return std::max(t * t / 12, area / (quad ? 8 : 4)); }

// Square of the stable step of the rotational modes (they set it only for thick elements,
// where t^2/12 exceeds the scaled alpha): 4 / omega^2 with the Weyl bound of the bending
// (A M t^3 (b.b) / 4) plus shear (kappa G t A / n, triangles twice that for the MITC3
// rotational part) stiffness over the nodal inertia.
inline double rotational_step2(bool quad, double M, double G, double rho, double t, double area, double bb) {
    const double k = M * t * t * bb + (quad ? 1 : 2) * kKappa * G;
    return k > 0 ? 4 * rho * rot_alpha(quad, t, area) / k : kInf;
}
// Square of L_s / c, c^2 = M / rho.
inline double courant2(double Ls, double M, double rho) { return M > 0 && rho > 0 ? Ls * Ls * rho / M : kInf; }

// Power density of one layer: sigma : D (tensor D) with the shear factor on the transverse shears.
inline double layer_power(const double* s, const double* d) {
    return s[0] * d[0] + s[1] * d[1] + 2 * s[3] * d[3] + 2 * kKappa * (s[4] * d[4] + s[5] * d[5]);
}
template <class V>
[[gnu::always_inline]] inline V layer_power_v(const V* s, const V* d) {
    return s[0] * d[0] + s[1] * d[1] + 2 * s[3] * d[3] + 2 * kKappa * (s[4] * d[4] + s[5] * d[5]);
}

struct BlockSetup {
    int layers = 1;
    ThicknessRule rule;
    double t = 0, rho = 0, r_hg = 0, nu = 0;
    double M0 = 0;          // initial modulus (the element's undamped step for B.20)
    bool damped = false;
    int hist = 0;
};

// The Gauss rules for 1 .. kMaxThicknessPoints points, computed once.
const ThicknessRule& cached_rule(int n) {
    static const auto rules = [] {
        std::array<ThicknessRule, kMaxThicknessPoints + 1> r{};
        for (int k = 1; k <= kMaxThicknessPoints; ++k) r[static_cast<std::size_t>(k)] = thickness_rule(k);
        return r;
    }();
    return rules[static_cast<std::size_t>(std::clamp(n, 1, kMaxThicknessPoints))];
}

BlockSetup setup(const KernelContext& ctx, bool shell) {
    BlockSetup s;
    s.layers = shell ? std::clamp(ctx.property.thickness_points, 1, kMaxThicknessPoints) : 1;
    s.rule = cached_rule(s.layers);
    s.t = ctx.property.thickness;
    s.rho = ctx.material.density;
    s.r_hg = ctx.hourglass ? ctx.property.hourglass : 0;
    s.nu = std::clamp(ctx.material.nu, 0.0, 0.5);
    s.damped = ctx.material.damping != DampMethod::None && ctx.material.damp_coef > 0;
    if (s.damped) s.M0 = initial_modulus(ctx.material, ctx.functions, StressMode::PlaneStress);
    s.hist = history_size(ctx.material, StressMode::PlaneStress);
    return s;
}

inline double courant(double Ls, double M, double rho) { return M > 0 && rho > 0 ? Ls / std::sqrt(M / rho) : kInf; }

[[noreturn]] void bad_input(const KernelContext& ctx, const std::string& what) {
    throw parser::DeckError("PART \"" + ctx.part.name + "\" (" + formulation_name(ctx.block.formulation) + "): " + what,
                            ctx.property.loc);
}

// Sizes a shell / membrane block's state and stores the initial normals.
void init_surface(const KernelContext& ctx, const double* x0, BlockState& st, bool shell, int extra_state) {
    const int nn = nodes_per_element(ctx.block.formulation);
    if (!(ctx.property.thickness > 0)) bad_input(ctx, "THICK must be positive");
    if (shell && (ctx.property.thickness_points < 1 || ctx.property.thickness_points > kMaxThicknessPoints))
        bad_input(ctx, "INT_POINT = " + std::to_string(ctx.property.thickness_points) + " must lie in 1.." +
                           std::to_string(kMaxThicknessPoints));
    if (needs_stretch(ctx.material) || !supports_mode(ctx.material, StressMode::PlaneStress))
        bad_input(ctx, "the material \"" + ctx.material.name + "\" has no plane-stress (shell, membrane) kernel");
    const auto count = static_cast<std::size_t>(ctx.block.count);
    st.points_per_element = shell ? ctx.property.thickness_points : 1;
    st.history_per_point = history_size(ctx.material, StressMode::PlaneStress);
    const std::size_t points = count * static_cast<std::size_t>(st.points_per_element);
    st.stress.assign(6 * points, 0.0);
    st.history.assign(points * static_cast<std::size_t>(st.history_per_point), 0.0);
    st.element_state_size = extra_state + 3;   // + the last normal (flip detection)
    st.element_state.assign(count * static_cast<std::size_t>(st.element_state_size), 0.0);
    st.force.assign(count * 3 * nn, 0.0);
    if (shell) st.moment.assign(count * 3 * nn, 0.0);
    else st.moment.clear();
    st.dt_crit.assign(count, kInf);
    st.internal_energy.assign(count, 0.0);
    st.hourglass_energy.assign(count, 0.0);
    st.scratch.clear();   // the kernels' batch scratch lives on their stack (batches of one block may run
                          // on several threads at once)
    for (int e = 0; e < ctx.block.count; ++e) {
        const std::int32_t* nd = ctx.block.nodes.data() + static_cast<std::size_t>(e) * nn;
        double* normal = st.element_state.data() + static_cast<std::size_t>(e) * st.element_state_size + extra_state;
        if (nn == 4) {
            const double* p[4] = {x0 + 3 * nd[0], x0 + 3 * nd[1], x0 + 3 * nd[2], x0 + 3 * nd[3]};
            Quad q;
            if (quad_geometry<false>(p, q)) std::copy(q.f.e[2], q.f.e[2] + 3, normal);
        } else {
            const double* p[3] = {x0 + 3 * nd[0], x0 + 3 * nd[1], x0 + 3 * nd[2]};
            Tri t;
            if (tri_geometry(p, t)) std::copy(t.f.e[2], t.f.e[2] + 3, normal);
        }
    }
}

inline void gather(const double* x, const std::int32_t* nd, int nn, const double* out[]) {
    for (int i = 0; i < nn; ++i) out[i] = x + 3 * static_cast<std::ptrdiff_t>(nd[i]);
}

// ---------------------------------------------------------------------------------------------
// Quadrilaterals: SHELL4 (kShell) and MEM4.
//
// N elements at once, one per lane of a GCC vector of N doubles (as solid8.cpp's one-point
// hexahedron): N = 2 fills an SSE2 register, N = 4 an AVX register (chosen at run time where
// the CPU has AVX2), N = 1 is the plain scalar code. Every lane performs the same IEEE
// operations in the same order as the scalar code (no FMA contraction in ISO C++ mode), so all
// paths give bit-identical results. Lanes past the batch's end compute on a copy of the
// group's first element and are never stored. A group with a failing element (degenerate,
// crossed or flipped) is redone lane by lane with N = 1, so that the failure is reported at
// the same element, with the same state written before it, as element by element.
#define OCC_INLINE [[gnu::always_inline]] inline

template <int N>
struct QLanes {
    typedef double type __attribute__((vector_size(8 * N)));
    typedef long mask __attribute__((vector_size(8 * N)));
};
static_assert(kBatch % 4 == 0);

template <class V>
OCC_INLINE V vsqrt(V a) {
    V r;
    for (int l = 0; l < static_cast<int>(sizeof(V) / 8); ++l) r[l] = __builtin_sqrt(a[l]);
    return r;
}
template <class V>
OCC_INLINE V vmax(V a, V b) { return a < b ? b : a; }   // std::max(a, b), lane by lane
template <class V>
OCC_INLINE V vdot(const V* a, const V* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// quad_geometry (same operations, same order) without the early returns: the mask of the
// lanes whose quad is valid.
template <class V, class Mk>
struct QuadV {
    V e[3][3];
    V x[4], y[4], z[4];
    V area, b1[4], b2[4], g[4], zg, bb;
    Mk negative_corners;
};
template <class V, class Mk>
OCC_INLINE Mk quad_geometry_v(const V p[4][3], QuadV<V, Mk>& q) {
    V r31[3], r42[3], n[3];
    for (int k = 0; k < 3; ++k) {
        r31[k] = p[2][k] - p[0][k];
        r42[k] = p[3][k] - p[1][k];
    }
    n[0] = r31[1] * r42[2] - r31[2] * r42[1];
    n[1] = r31[2] * r42[0] - r31[0] * r42[2];
    n[2] = r31[0] * r42[1] - r31[1] * r42[0];
    const V nn2 = vdot(n, n);
    Mk ok = nn2 > kDegenerate * kDegenerate * vdot(r31, r31) * vdot(r42, r42);
    const V inn = 1 / vsqrt(nn2);
    for (int k = 0; k < 3; ++k) q.e[2][k] = n[k] * inn;
    V s[3];
    for (int k = 0; k < 3; ++k) s[k] = p[1][k] + p[2][k] - p[0][k] - p[3][k];
    const V sn = vdot(s, q.e[2]);
    for (int k = 0; k < 3; ++k) s[k] -= sn * q.e[2][k];
    const V l2 = vdot(s, s);
    ok &= l2 > 0;
    const V il = 1 / vsqrt(l2);
    for (int k = 0; k < 3; ++k) q.e[0][k] = s[k] * il;
    q.e[1][0] = q.e[2][1] * q.e[0][2] - q.e[2][2] * q.e[0][1];
    q.e[1][1] = q.e[2][2] * q.e[0][0] - q.e[2][0] * q.e[0][2];
    q.e[1][2] = q.e[2][0] * q.e[0][1] - q.e[2][1] * q.e[0][0];
    V c[3];
    for (int k = 0; k < 3; ++k) c[k] = 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
    for (int i = 0; i < 4; ++i) {
        V d[3];
        for (int k = 0; k < 3; ++k) d[k] = p[i][k] - c[k];
        q.x[i] = vdot(q.e[0], d);
        q.y[i] = vdot(q.e[1], d);
        q.z[i] = vdot(q.e[2], d);
    }
    const V a2 = (q.x[2] - q.x[0]) * (q.y[3] - q.y[1]) + (q.x[1] - q.x[3]) * (q.y[2] - q.y[0]);
    ok &= a2 > 0;
    q.area = 0.5 * a2;
    const V inv = 1 / a2;
    q.b1[0] = (q.y[1] - q.y[3]) * inv;
    q.b1[1] = (q.y[2] - q.y[0]) * inv;
    q.b1[2] = (q.y[3] - q.y[1]) * inv;
    q.b1[3] = (q.y[0] - q.y[2]) * inv;
    q.b2[0] = (q.x[3] - q.x[1]) * inv;
    q.b2[1] = (q.x[0] - q.x[2]) * inv;
    q.b2[2] = (q.x[1] - q.x[3]) * inv;
    q.b2[3] = (q.x[2] - q.x[0]) * inv;
    const V hx = q.x[0] - q.x[1] + q.x[2] - q.x[3], hy = q.y[0] - q.y[1] + q.y[2] - q.y[3];
    static constexpr double h[4] = {1, -1, 1, -1};
    q.zg = q.bb = V{};
    q.negative_corners = Mk{};
    for (int i = 0; i < 4; ++i) {
        q.g[i] = h[i] - hx * q.b1[i] - hy * q.b2[i];
        q.zg += q.g[i] * q.z[i];
        q.bb += q.b1[i] * q.b1[i] + q.b2[i] * q.b2[i];
        const int nx = (i + 1) & 3, pv = (i + 3) & 3;
        const V cr = (q.x[nx] - q.x[i]) * (q.y[pv] - q.y[i]) - (q.y[nx] - q.y[i]) * (q.x[pv] - q.x[i]);
        q.negative_corners -= cr < 0;   // a true comparison is -1
    }
    return ok;
}

// quad_bound, lane by lane (same expressions).
template <class V, class Mk>
OCC_INLINE void quad_bound_v(const QuadV<V, Mk>& q, V M, double nu, double t, double r, bool shell, V& in, V& a0,
                             V& a1) {
    const V mu = 0.5 * (1 - nu) * M, lam = nu * M;
    V s11{}, s22{}, s12{}, gg{}, ggr{};
    for (int i = 0; i < 4; ++i) {
        s11 += q.b1[i] * q.b1[i];
        s22 += q.b2[i] * q.b2[i];
        s12 += q.b1[i] * q.b2[i];
        gg += q.g[i] * q.g[i];
        ggr += q.g[i] * q.g[i] * (q.x[i] * q.x[i] + q.y[i] * q.y[i]);
    }
    const V d = 0.5 * (s11 - s22);
    const V tr = s11 + s22, gmax = 0.5 * (s11 + s22) + vsqrt(d * d + s12 * s12);   // max_eig2
    in = 4 * (lam * tr + 2 * mu * gmax) + 0.5 * r * M * q.bb * (gg + q.zg * q.zg * q.bb);
    a0 = a1 = V{};
    if (shell) {
        const V bb2 = q.bb * q.bb;
        a0 = kKappa * mu * 4 * gmax + r * kKappa * mu * t * t * bb2 * 4 * gg / 12;
        a1 = kKappa * mu + t * t * (lam * tr + 2 * mu * gmax) / 3 + r * kKappa * mu * t * t * bb2 * ggr / 12 +
             r * M * t * t * q.bb * gg / 48;
    }
}

// Batch scratch shared by the passes (no allocation; see init_surface).
struct QuadMid {
    double area, bb, p_old;
    double q[5];   // hourglass rates: membrane x, y; w; rotations x, y
};
struct QuadScratch {
    QuadMid mid[kBatch];
    double D[kBatch * kMaxThicknessPoints * 6];
    double modulus[kBatch * kMaxThicknessPoints], ratio[kBatch * kMaxThicknessPoints];
    double dte[kBatch * kMaxThicknessPoints];
};
struct QuadConst {
    BlockSetup S;
    int np, es;
    double t;
    double zk[kMaxThicknessPoints], wk[kMaxThicknessPoints];   // heights and weights (m)
    const double* omega;
};

// Pass 1 for the lanes j0 .. j0 + live - 1 of the batch: the rate of deformation at the
// mid-step geometry. Returns the first element whose geometry fails, -1 when none does.
template <bool kShell, int N>
OCC_INLINE int quad_rates(const KernelContext& ctx, const QuadConst& C, int begin, int j0, int live, const double* x,
                          const double* v, double dt, BlockState& st, QuadScratch& W) {
    using V = typename QLanes<N>::type;
    using Mk = typename QLanes<N>::mask;
    const int np = C.np;
    int el[N];   // the lanes' elements
    const std::int32_t* nd[N];
    for (int l = 0; l < N; ++l) {
        el[l] = begin + j0 + (l < live ? l : 0);
        nd[l] = ctx.block.nodes.data() + static_cast<std::size_t>(el[l]) * 4;
    }
    V pm[4][3], vg[4][3], wg[4][3];
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) {
            for (int l = 0; l < N; ++l) {
                vg[i][k][l] = v[3 * nd[l][i] + k];
                pm[i][k][l] = x[3 * nd[l][i] + k];
                wg[i][k][l] = C.omega ? C.omega[3 * nd[l][i] + k] : 0.0;
            }
            pm[i][k] = pm[i][k] - 0.5 * dt * vg[i][k];
        }
    QuadV<V, Mk> q;
    const Mk ok = quad_geometry_v(pm, q);
    for (int l = 0; l < live; ++l)
        if (!ok[l]) return begin + j0 + l;
    V vl[4][3], wl[4][3];
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c) {
            vl[i][c] = vdot(q.e[c], vg[i]);
            wl[i][c] = C.omega ? vdot(q.e[c], wg[i]) : V{};
        }
    V dxx{}, dyy{}, dxy2{}, dzx{}, dzy{};   // membrane, grad v_z
    V kxx{}, kyy{}, kxy2{}, wx{}, wy{};     // curvature rates, mean rotation rate
    V q0{}, q1{}, q2{}, q3{}, q4{};
    for (int i = 0; i < 4; ++i) {
        dxx += q.b1[i] * vl[i][0];
        dyy += q.b2[i] * vl[i][1];
        dxy2 += q.b2[i] * vl[i][0] + q.b1[i] * vl[i][1];
        dzx += q.b1[i] * vl[i][2];
        dzy += q.b2[i] * vl[i][2];
        q0 += q.g[i] * vl[i][0];
        q1 += q.g[i] * vl[i][1];
        if constexpr (kShell) {
            q2 += q.g[i] * (vl[i][2] + 0.5 * (q.x[i] * wl[i][1] - q.y[i] * wl[i][0]));
            kxx += q.b1[i] * wl[i][1];
            kyy -= q.b2[i] * wl[i][0];
            kxy2 += q.b2[i] * wl[i][1] - q.b1[i] * wl[i][0];
            wx += 0.25 * wl[i][0];
            wy += 0.25 * wl[i][1];
            q3 += q.g[i] * wl[i][0];
            q4 += q.g[i] * wl[i][1];
        } else {
            q2 += q.g[i] * vl[i][2];
        }
    }
    const V m0 = q0 + q.zg * dzx, m1 = q1 + q.zg * dzy;   // rigid-link warping term (header comment)
    const V gzx = dzx + wy, gyz = dzy - wx;               // engineering transverse shears
    V p_old{};
    for (int k = 0; k < np; ++k) {
        V dk[6];
        dk[0] = dxx + C.zk[k] * kxx;
        dk[1] = dyy + C.zk[k] * kyy;
        dk[2] = V{};
        dk[3] = 0.5 * (dxy2 + C.zk[k] * kxy2);
        dk[4] = kShell ? 0.5 * gyz : V{};
        dk[5] = kShell ? 0.5 * gzx : V{};
        V sk[6];
        for (int l = 0; l < N; ++l) {
            const double* s = st.stress.data() + 6 * (static_cast<std::size_t>(el[l]) * np + k);
            for (int c = 0; c < 6; ++c) sk[c][l] = s[c];
        }
        p_old += C.wk[k] * layer_power_v(sk, dk);
        for (int l = 0; l < live; ++l) {
            double* d = W.D + 6 * ((j0 + l) * np + k);
            for (int c = 0; c < 6; ++c) d[c] = dk[c][l];
        }
    }
    V de{};
    if (C.S.damped) {
        V m{};
        for (int i = 0; i < 4; ++i) {
            V d[3];
            for (int k = 0; k < 3; ++k) d[k] = pm[(i + 1) % 4][k] - pm[i][k];
            m = vmax(m, vdot(d, d));
        }
        // courant(A / longest_side, M0, rho)
        de = C.S.M0 > 0 && C.S.rho > 0 ? q.area / vsqrt(m) / std::sqrt(C.S.M0 / C.S.rho) : V{} + kInf;
    }
    for (int l = 0; l < live; ++l) {
        const int j = j0 + l;
        QuadMid& md = W.mid[j];
        md.area = q.area[l];
        md.bb = q.bb[l];
        md.q[0] = m0[l];
        md.q[1] = m1[l];
        md.q[2] = q2[l];   // already with the Kirchhoff correction (header comment)
        md.q[3] = q3[l];
        md.q[4] = q4[l];
        md.p_old = p_old[l];
        if (C.S.damped)
            for (int k = 0; k < np; ++k) W.dte[j * np + k] = de[l];
    }
    return -1;
}

// Pass 3 for the lanes j0 .. j0 + live - 1: resultants, hourglass and internal forces at
// x(n+1), energies and the stable step. Returns the first failing element (its state and
// that of the lanes after it untouched) or -1; with N > 1, -2 when some lane fails before
// anything was written (the caller redoes the group lane by lane).
template <bool kShell, int N>
OCC_INLINE int quad_resultants(const KernelContext& ctx, const QuadConst& C, int begin, int j0, int live,
                               const double* x, double dt, BlockState& st, QuadScratch& W) {
    using V = typename QLanes<N>::type;
    using Mk = typename QLanes<N>::mask;
    const int np = C.np;
    const double t = C.t;
    const BlockSetup& S = C.S;
    int el[N];
    V p[4][3];
    for (int l = 0; l < N; ++l) {
        el[l] = begin + j0 + (l < live ? l : 0);
        const std::int32_t* nd = ctx.block.nodes.data() + static_cast<std::size_t>(el[l]) * 4;
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 3; ++k) p[i][k][l] = x[3 * nd[i] + k];
    }
    QuadV<V, Mk> q;
    const Mk ok = quad_geometry_v(p, q);
    V normal[3];
    for (int l = 0; l < N; ++l) {
        const double* nl = st.element_state.data() + static_cast<std::size_t>(el[l]) * C.es + (kShell ? 5 : 2);
        for (int k = 0; k < 3; ++k) normal[k][l] = nl[k];
    }
    const Mk fail = ~ok | (q.negative_corners >= 2) | (vdot(q.e[2], normal) < 0);
    for (int l = 0; l < live; ++l)
        if (fail[l]) return N > 1 ? -2 : begin + j0 + l;

    V N0{}, N1{}, N2{}, M0{}, M1{}, M2{}, Q0{}, Q1{}, p_new{}, Mavg{}, Mmax{}, rmax{};
    for (int k = 0; k < np; ++k) {
        V sk[6], dk[6], Mk_{}, rk{};
        for (int l = 0; l < N; ++l) {
            const int j = el[l] - begin;
            const double* s = st.stress.data() + 6 * (static_cast<std::size_t>(el[l]) * np + k);
            const double* d = W.D + 6 * (j * np + k);
            for (int c = 0; c < 6; ++c) {
                sk[c][l] = s[c];
                dk[c][l] = d[c];
            }
            Mk_[l] = W.modulus[j * np + k];
            rk[l] = W.ratio[j * np + k];
        }
        const double wk = C.wk[k], zk = C.zk[k];
        N0 += wk * sk[0];
        N1 += wk * sk[1];
        N2 += wk * sk[3];
        if constexpr (kShell) {
            M0 += wk * zk * sk[0];
            M1 += wk * zk * sk[1];
            M2 += wk * zk * sk[3];
            Q0 += wk * sk[5];
            Q1 += wk * sk[4];
        }
        p_new += wk * layer_power_v(sk, dk);
        Mavg += Mk_;
        Mmax = vmax(Mmax, Mk_);
        rmax = vmax(rmax, rk);
    }
    Mavg /= static_cast<double>(np);
    Q0 *= kKappa;
    Q1 *= kKappa;
    V area{}, bb{}, p_old{}, mq[5], dte0{}, alpha{};
    for (int l = 0; l < N; ++l) {
        const QuadMid& m = W.mid[el[l] - begin];
        area[l] = m.area;
        bb[l] = m.bb;
        p_old[l] = m.p_old;
        for (int c = 0; c < 5; ++c) mq[c][l] = m.q[c];
        dte0[l] = S.damped ? W.dte[(el[l] - begin) * np] : 0.0;
        if (!ctx.block.rot_alpha.empty()) alpha[l] = ctx.block.rot_alpha[static_cast<std::size_t>(el[l])];
    }
    const V de = 0.5 * dt * area * (p_old + p_new);

    // Hourglass stresses (element frame), rate form with the consistent modulus.
    V H[5] = {};
    V whg{};
    constexpr int nh = kShell ? 5 : 2;
    if (S.r_hg > 0) {
        const V base = S.r_hg * Mavg * area * bb;
        V k5[5];
        k5[0] = k5[1] = base * t / 8;
        k5[2] = base * kKappa * 0.5 * (1 - S.nu) * t * t * t * bb / 12;
        k5[3] = k5[4] = base * t * t * t / 192;
        for (int c = 0; c < nh; ++c) {
            V old;
            for (int l = 0; l < N; ++l) old[l] = st.element_state[static_cast<std::size_t>(el[l]) * C.es + c];
            H[c] = old + dt * k5[c] * mq[c];
            whg += 0.5 * (old + H[c]) * mq[c];
        }
    }

    const V A = q.area;
    V fg[4][3], mg[4][3];
    for (int i = 0; i < 4; ++i) {
        const V b1 = q.b1[i], b2 = q.b2[i], g = q.g[i];
        V fl[3];
        fl[0] = A * (N0 * b1 + N2 * b2) + g * H[0];
        fl[1] = A * (N1 * b2 + N2 * b1) + g * H[1];
        fl[2] = A * (Q0 * b1 + Q1 * b2) + g * H[2] + q.zg * (H[0] * b1 + H[1] * b2);
        for (int c = 0; c < 3; ++c) fg[i][c] = fl[0] * q.e[0][c] + fl[1] * q.e[1][c] + fl[2] * q.e[2][c];
        if constexpr (kShell) {
            V ml[3];
            ml[0] = A * (-M1 * b2 - M2 * b1 - 0.25 * Q1) + g * (H[3] - 0.5 * q.y[i] * H[2]);
            ml[1] = A * (M0 * b1 + M2 * b2 + 0.25 * Q0) + g * (H[4] + 0.5 * q.x[i] * H[2]);
            ml[2] = V{};   // no drilling stiffness (Belytschko-Tsay)
            for (int c = 0; c < 3; ++c) mg[i][c] = ml[0] * q.e[0][c] + ml[1] * q.e[1][c] + ml[2] * q.e[2][c];
        }
    }
    V in, a0, a1;
    quad_bound_v(q, Mmax, S.nu, t, S.r_hg, kShell, in, a0, a1);
    if (ctx.block.rot_alpha.empty()) alpha = vmax(V{} + t * t / 12, A / 8);   // element_alpha
    const V w2 = kShell ? vmax(in, a0 + a1 / alpha) : in;
    // bounded_step(w2, rho, rmax, dte0)
    const V dtb = 2 / vsqrt(w2 / S.rho);
    const V r = (rmax > 0) & (dte0 > 0) ? rmax * dte0 / dtb : V{};
    const V damped_dt = r > 0 ? dtb * (vsqrt(1 + r * r) - r) : dtb;
    const V step = (w2 > 0) & (S.rho > 0 ? ~Mk{} : Mk{}) ? damped_dt : V{} + kInf;

    for (int l = 0; l < live; ++l) {
        const auto e = static_cast<std::size_t>(el[l]);
        double* es_e = st.element_state.data() + e * C.es;
        for (int k = 0; k < 3; ++k) es_e[(kShell ? 5 : 2) + k] = q.e[2][k][l];
        st.internal_energy[e] += de[l];
        if (S.r_hg > 0) {
            for (int c = 0; c < nh; ++c) es_e[c] = H[c][l];
            st.hourglass_energy[e] += dt * whg[l];
        }
        double* f = st.force.data() + e * 12;
        for (int i = 0; i < 4; ++i)
            for (int c = 0; c < 3; ++c) f[3 * i + c] = fg[i][c][l];
        if constexpr (kShell) {
            double* mo = st.moment.data() + e * 12;
            for (int i = 0; i < 4; ++i)
                for (int c = 0; c < 3; ++c) mo[3 * i + c] = mg[i][c][l];
        }
        st.dt_crit[e] = step[l];
    }
    return -1;
}

template <bool kShell, int N>
OCC_INLINE BatchResult quad_forces_lanes(const KernelContext& ctx, int begin, int end, const double* x,
                                         const double* v, double dt, BlockState& st) {
    QuadConst C{setup(ctx, kShell), 0, st.element_state_size, 0, {}, {}, kShell ? ctx.omega : nullptr};
    C.np = C.S.layers;
    C.t = C.S.t;
    for (int k = 0; k < C.np; ++k) {
        C.zk[k] = 0.5 * C.t * C.S.rule.zeta[k];
        C.wk[k] = 0.5 * C.t * C.S.rule.weight[k];
    }
    const int np = C.np, ne = end - begin;
    QuadScratch W;

    // ---- 1. rate of deformation at the mid-step geometry ----
    for (int j0 = 0; j0 < ne; j0 += N) {
        const int bad = quad_rates<kShell, N>(ctx, C, begin, j0, std::min(N, ne - j0), x, v, dt, st, W);
        if (bad >= 0) return {bad};
    }

    // ---- 2. stresses ----
    PointBatch pb;
    pb.n = ne * np;
    pb.dt = dt;
    pb.mode = StressMode::PlaneStress;
    pb.D = W.D;
    pb.dt_element = C.S.damped ? W.dte : nullptr;
    pb.stress = st.stress.data() + 6 * static_cast<std::size_t>(begin) * np;
    pb.history = C.S.hist > 0 ? st.history.data() + static_cast<std::size_t>(begin) * np * C.S.hist : nullptr;
    pb.modulus = W.modulus;
    pb.damping_ratio = W.ratio;
    update_stress(ctx.material, ctx.functions, pb);

    // ---- 3. forces at x(n+1) ----
    for (int j0 = 0; j0 < ne; j0 += N) {
        const int live = std::min(N, ne - j0);
        int bad = quad_resultants<kShell, N>(ctx, C, begin, j0, live, x, dt, st, W);
        for (int l = 0; bad == -2 && l < live; ++l) {   // a failing lane: element by element
            const int b1 = quad_resultants<kShell, 1>(ctx, C, begin, j0 + l, 1, x, dt, st, W);
            if (b1 >= 0) return {b1};
            if (l == live - 1) bad = -1;
        }
        if (bad >= 0) return {bad};
    }
    return {};
}

__attribute__((target("avx2"))) BatchResult quad_forces_avx2(bool shell, const KernelContext& ctx, int begin, int end,
                                                             const double* x, const double* v, double dt,
                                                             BlockState& st) {
    return shell ? quad_forces_lanes<true, 4>(ctx, begin, end, x, v, dt, st)
                 : quad_forces_lanes<false, 4>(ctx, begin, end, x, v, dt, st);
}
BatchResult quad_forces_sse2(bool shell, const KernelContext& ctx, int begin, int end, const double* x,
                             const double* v, double dt, BlockState& st) {
    return shell ? quad_forces_lanes<true, 2>(ctx, begin, end, x, v, dt, st)
                 : quad_forces_lanes<false, 2>(ctx, begin, end, x, v, dt, st);
}
bool cpu_has_avx2() {
    static const bool yes = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return yes;
}
template <bool kShell>
BatchResult quad_forces(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                        BlockState& st) {
    return cpu_has_avx2() ? quad_forces_avx2(kShell, ctx, begin, end, x, v, dt, st)
                          : quad_forces_sse2(kShell, ctx, begin, end, x, v, dt, st);
}
#undef OCC_INLINE
// ---------------------------------------------------------------------------------------------
// Triangles: SHELL3 (kShell) and MEM3.
template <bool kShell>
BatchResult tri_forces(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                       BlockState& st) {
    const BlockSetup S = setup(ctx, kShell);
    const int np = S.layers;
    const int es = st.element_state_size;
    const double t = S.t;
    double zk[kMaxThicknessPoints], wk[kMaxThicknessPoints];
    for (int k = 0; k < np; ++k) {
        zk[k] = 0.5 * t * S.rule.zeta[k];
        wk[k] = 0.5 * t * S.rule.weight[k];
    }
    const double* omega = kShell ? ctx.omega : nullptr;

    struct Mid {
        double area, p_old, brate, J;   // brate: rate of the MITC3 rotational shear part; J: polar moment
    };
    Mid mid[kBatch];
    double D[kBatch * kMaxThicknessPoints * 6];
    double modulus[kBatch * kMaxThicknessPoints], ratio[kBatch * kMaxThicknessPoints];
    double dte[kBatch * kMaxThicknessPoints];

    for (int e = begin; e < end; ++e) {
        const int j = e - begin;
        const std::int32_t* nd = ctx.block.nodes.data() + static_cast<std::size_t>(e) * 3;
        double pm[3][3];
        const double* p[3];
        for (int i = 0; i < 3; ++i) {
            const double* xi = x + 3 * nd[i];
            const double* vi = v + 3 * nd[i];
            for (int k = 0; k < 3; ++k) pm[i][k] = xi[k] - 0.5 * dt * vi[k];
            p[i] = pm[i];
        }
        Tri tr;
        if (!tri_geometry(p, tr)) return {e};
        double vl[3][3], wl[3][3] = {};
        for (int i = 0; i < 3; ++i) {
            tr.f.local(v + 3 * nd[i], vl[i]);
            if (omega) tr.f.local(omega + 3 * nd[i], wl[i]);
        }
        double dxx = 0, dyy = 0, dxy2 = 0, kxx = 0, kyy = 0, kxy2 = 0;
        for (int i = 0; i < 3; ++i) {
            dxx += tr.b1[i] * vl[i][0];
            dyy += tr.b2[i] * vl[i][1];
            dxy2 += tr.b2[i] * vl[i][0] + tr.b1[i] * vl[i][1];
            if constexpr (kShell) {
                kxx += tr.b1[i] * wl[i][1];
                kyy -= tr.b2[i] * wl[i][0];
                kxy2 += tr.b2[i] * wl[i][1] - tr.b1[i] * wl[i][0];
            }
        }
        Mid& m = mid[j];
        m.area = tr.area;
        double gzx = 0, gyz = 0;
        if constexpr (kShell) {
            // MITC3 assumed shear: covariant edge strains e_k = gamma . s_k with psi = (w_y, -w_x).
            double ek[3], ck[3], sx[3], sy[3];
            for (int k = 0; k < 3; ++k) {
                const int a = k, b = (k + 1) % 3;
                sx[k] = tr.x[b] - tr.x[a];
                sy[k] = tr.y[b] - tr.y[a];
                ek[k] = vl[b][2] - vl[a][2] + 0.5 * ((wl[a][1] + wl[b][1]) * sx[k] - (wl[a][0] + wl[b][0]) * sy[k]);
                ck[k] = tr.x[a] * sy[k] - tr.y[a] * sx[k];
            }
            const double b = (ek[0] + ek[1] + ek[2]) / (2 * tr.area);
            const double e0 = ek[0] - b * ck[0], e2 = ek[2] - b * ck[2];
            const double det = sx[0] * sy[2] - sy[0] * sx[2];
            gzx = (e0 * sy[2] - e2 * sy[0]) / det;
            gyz = (sx[0] * e2 - sx[2] * e0) / det;
            m.brate = b;
            m.J = tr.area / 12 *
                  (tr.x[0] * tr.x[0] + tr.x[1] * tr.x[1] + tr.x[2] * tr.x[2] + tr.y[0] * tr.y[0] + tr.y[1] * tr.y[1] +
                   tr.y[2] * tr.y[2]);
        }
        const double* s = st.stress.data() + 6 * static_cast<std::size_t>(e) * np;
        double* d = D + 6 * j * np;
        double p_old = 0;
        for (int k = 0; k < np; ++k) {
            double* dk = d + 6 * k;
            dk[0] = dxx + zk[k] * kxx;
            dk[1] = dyy + zk[k] * kyy;
            dk[2] = 0;
            dk[3] = 0.5 * (dxy2 + zk[k] * kxy2);
            dk[4] = 0.5 * gyz;
            dk[5] = 0.5 * gzx;
            p_old += wk[k] * layer_power(s + 6 * k, dk);
        }
        m.p_old = p_old;
        if (S.damped) {
            const double de = courant(2 * tr.area / longest_side<3>(p), S.M0, S.rho);
            for (int k = 0; k < np; ++k) dte[j * np + k] = de;
        }
    }

    PointBatch pb;
    pb.n = (end - begin) * np;
    pb.dt = dt;
    pb.mode = StressMode::PlaneStress;
    pb.D = D;
    pb.dt_element = S.damped ? dte : nullptr;
    pb.stress = st.stress.data() + 6 * static_cast<std::size_t>(begin) * np;
    pb.history = S.hist > 0 ? st.history.data() + static_cast<std::size_t>(begin) * np * S.hist : nullptr;
    pb.modulus = modulus;
    pb.damping_ratio = ratio;
    update_stress(ctx.material, ctx.functions, pb);

    for (int e = begin; e < end; ++e) {
        const int j = e - begin;
        const Mid& m = mid[j];
        const std::int32_t* nd = ctx.block.nodes.data() + static_cast<std::size_t>(e) * 3;
        const double* p[3];
        gather(x, nd, 3, p);
        Tri tr;
        double* es_e = st.element_state.data() + static_cast<std::size_t>(e) * es;
        double* normal = es_e + (kShell ? 1 : 0);
        if (!tri_geometry(p, tr) || dot3(tr.f.e[2], normal) < 0) return {e};
        std::copy(tr.f.e[2], tr.f.e[2] + 3, normal);

        const double* s = st.stress.data() + 6 * static_cast<std::size_t>(e) * np;
        const double* d = D + 6 * j * np;
        double N0 = 0, N1 = 0, N2 = 0, M0 = 0, M1 = 0, M2 = 0, Q0 = 0, Q1 = 0, p_new = 0, Mavg = 0, Mmax = 0,
               rmax = 0;
        for (int k = 0; k < np; ++k) {
            const double* sk = s + 6 * k;
            N0 += wk[k] * sk[0];
            N1 += wk[k] * sk[1];
            N2 += wk[k] * sk[3];
            if constexpr (kShell) {
                M0 += wk[k] * zk[k] * sk[0];
                M1 += wk[k] * zk[k] * sk[1];
                M2 += wk[k] * zk[k] * sk[3];
                Q0 += wk[k] * sk[5];
                Q1 += wk[k] * sk[4];
            }
            p_new += wk[k] * layer_power(sk, d + 6 * k);
            const double Mk = modulus[j * np + k];
            Mavg += Mk;
            Mmax = std::max(Mmax, Mk);
            rmax = std::max(rmax, ratio[j * np + k]);
        }
        Mavg /= np;
        Q0 *= kKappa;
        Q1 *= kKappa;
        double energy = 0.5 * dt * m.area * (m.p_old + p_new);
        double Rb = 0;
        if constexpr (kShell) {
            // Zero-mean (rotational) part of the MITC3 shear field: elastic, G from the consistent modulus.
            const double old = es_e[0];
            es_e[0] = old + dt * kKappa * 0.5 * (1 - S.nu) * Mavg * t * m.J * m.brate;
            energy += 0.5 * dt * (old + es_e[0]) * m.brate;
            Rb = es_e[0];
        }
        st.internal_energy[static_cast<std::size_t>(e)] += energy;

        const double A = tr.area;
        double fl[3][3] = {}, ml[3][3] = {};
        for (int i = 0; i < 3; ++i) {
            const double b1 = tr.b1[i], b2 = tr.b2[i];
            fl[i][0] = A * (N0 * b1 + N2 * b2);
            fl[i][1] = A * (N1 * b2 + N2 * b1);
            if constexpr (kShell) {
                ml[i][0] = A * (-M1 * b2 - M2 * b1);
                ml[i][1] = A * (M0 * b1 + M2 * b2);
            }
        }
        if constexpr (kShell) {
            // Transpose of (w, psi) -> edge strains -> (a, b): P = A Q . a + R_b b.
            double ck[3], sx[3], sy[3];
            for (int k = 0; k < 3; ++k) {
                const int a = k, b = (k + 1) % 3;
                sx[k] = tr.x[b] - tr.x[a];
                sy[k] = tr.y[b] - tr.y[a];
                ck[k] = tr.x[a] * sy[k] - tr.y[a] * sx[k];
            }
            const double det = sx[0] * sy[2] - sy[0] * sx[2];
            const double g1 = A * (Q0 * sy[2] - Q1 * sx[2]) / det, g2 = A * (sx[0] * Q1 - sy[0] * Q0) / det;
            const double beta = (Rb - g1 * ck[0] - g2 * ck[2]) / (2 * A);
            const double F[3] = {g1 + beta, beta, g2 + beta};
            for (int k = 0; k < 3; ++k) {
                const int a = k, b = (k + 1) % 3;
                fl[b][2] += F[k];
                fl[a][2] -= F[k];
                const double mx = -0.5 * F[k] * sy[k], my = 0.5 * F[k] * sx[k];
                ml[a][0] += mx;
                ml[b][0] += mx;
                ml[a][1] += my;
                ml[b][1] += my;
            }
        }
        double* f = st.force.data() + static_cast<std::size_t>(e) * 9;
        for (int i = 0; i < 3; ++i) tr.f.global(fl[i], f + 3 * i);
        if constexpr (kShell) {
            double* mo = st.moment.data() + static_cast<std::size_t>(e) * 9;
            for (int i = 0; i < 3; ++i) tr.f.global(ml[i], mo + 3 * i);
        }
        double bb = 0;
        for (int i = 0; i < 3; ++i) bb += tr.b1[i] * tr.b1[i] + tr.b2[i] * tr.b2[i];
        const double w2 = tri_in_plane_bound(tr, Mmax, S.nu);
        double step = bounded_step(w2, S.rho, rmax, S.damped ? dte[j * np] : 0);
        if constexpr (kShell)   // the rotational modes' step, its B.22 ratio rescaled to it as well
            step = std::min(step, bounded_step(4 * S.rho / rotational_step2(false, Mmax, 0.5 * (1 - S.nu) * Mmax, S.rho, t, A, bb),
                                               S.rho, rmax, S.damped ? dte[j * np] : 0));
        st.dt_crit[static_cast<std::size_t>(e)] = step;
    }
    return {};
}

// Initial stable steps (initial modulus, geometry x).
template <int NN, bool kShell>
void surface_time_steps(const KernelContext& ctx, const double* x, BlockState& st) {
    const double M = initial_modulus(ctx.material, ctx.functions, StressMode::PlaneStress);
    const double rho = ctx.material.density, t = ctx.property.thickness;
    const double nu = std::clamp(ctx.material.nu, 0.0, 0.5);
    st.dt_crit.assign(static_cast<std::size_t>(ctx.block.count), kInf);
    for (int e = 0; e < ctx.block.count; ++e) {
        const double* p[NN];
        gather(x, ctx.block.nodes.data() + static_cast<std::size_t>(e) * NN, NN, p);
        // the Courant step L_s / c is what the B.20 damping is defined with
        const double hg = ctx.hourglass ? ctx.property.hourglass : 0;
        double dt = kInf;
        if constexpr (NN == 4) {
            Quad q;
            if (!quad_geometry<false>(p, q)) continue;
            const double dtc = std::sqrt(courant2(q.area / longest_side<4>(p), M, rho));
            const QuadBound qb = quad_bound(q, M, nu, t, hg, kShell);
            const double w2 = kShell ? std::max(qb.in, qb.out(element_alpha(ctx, e, t, q.area))) : qb.in;
            dt = bounded_step(w2, rho, initial_damping_ratio(ctx.material, dtc), dtc);
        } else {
            Tri tr;
            if (!tri_geometry(p, tr)) continue;
            const double dtc = std::sqrt(courant2(2 * tr.area / longest_side<3>(p), M, rho));
            const double r = initial_damping_ratio(ctx.material, dtc);
            double bb = 0;
            for (int i = 0; i < 3; ++i) bb += tr.b1[i] * tr.b1[i] + tr.b2[i] * tr.b2[i];
            dt = bounded_step(tri_in_plane_bound(tr, M, nu), rho, r, dtc);
            if constexpr (kShell)
                dt = std::min(dt, bounded_step(4 * rho / rotational_step2(false, M, 0.5 * (1 - nu) * M, rho, t, tr.area, bb),
                                               rho, r, dtc));
        }
        st.dt_crit[static_cast<std::size_t>(e)] = dt;
    }
}

// Area x thickness; a quad that crosses itself reports minus its area (compile: "inside out").
template <int NN>
double surface_volume(const KernelContext& ctx, int element, const double* x) {
    const double* p[NN];
    gather(x, ctx.block.nodes.data() + static_cast<std::size_t>(element) * NN, NN, p);
    if constexpr (NN == 4) {
        Quad q;
        if (!quad_geometry<true>(p, q)) return 0;
        return (q.negative_corners >= 2 ? -q.area : q.area) * ctx.property.thickness;
    } else {
        Tri tr;
        if (!tri_geometry(p, tr)) return 0;
        return tr.area * ctx.property.thickness;
    }
}

}  // namespace

ShellResultants shell_resultants(const KernelContext& ctx, const BlockState& state, int element) {
    ShellResultants r;
    const bool shell = ctx.block.formulation == Formulation::Shell4 || ctx.block.formulation == Formulation::Shell3;
    const int np = state.points_per_element;
    const ThicknessRule& rule = cached_rule(np);
    const double t = ctx.property.thickness;
    const double* s = state.stress.data() + 6 * static_cast<std::size_t>(element) * np;
    for (int k = 0; k < np; ++k) {
        const double w = 0.5 * t * rule.weight[k], z = 0.5 * t * rule.zeta[k];
        const double* sk = s + 6 * k;
        r.N[0] += w * sk[0];
        r.N[1] += w * sk[1];
        r.N[2] += w * sk[3];
        if (!shell) continue;
        r.M[0] += w * z * sk[0];
        r.M[1] += w * z * sk[1];
        r.M[2] += w * z * sk[3];
        r.Q[0] += kKappa * w * sk[5];
        r.Q[1] += kKappa * w * sk[4];
    }
    return r;
}

bool shell_frame(const KernelContext& ctx, int element, const double* x, double frame[3][3]) {
    const int nn = nodes_per_element(ctx.block.formulation);
    const Frame* f = nullptr;
    Quad q;
    Tri tr;
    if (nn == 4) {
        const double* p[4];
        gather(x, ctx.block.nodes.data() + static_cast<std::size_t>(element) * 4, 4, p);
        if (!quad_geometry<false>(p, q)) return false;
        f = &q.f;
    } else {
        const double* p[3];
        gather(x, ctx.block.nodes.data() + static_cast<std::size_t>(element) * 3, 3, p);
        if (!tri_geometry(p, tr)) return false;
        f = &tr.f;
    }
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) frame[a][b] = f->e[a][b];
    return true;
}

namespace {

// Element stress of a shell or membrane block (elements.hpp element_stress): the layers'
// co-rotational stresses s_k at the thickness points zeta_k (Gauss weights w_k, sum 2) give
// the mean a = sum w_k s_k / 2 and the linear part b = 3/2 sum w_k zeta_k s_k (the L2
// projection of s(zeta) on 1 and zeta over [-1, 1]); bottom = a - b, top = a + b. Each is
// turned to the global frame, sigma = E^T s E with E's rows the frame e1 e2 e3 at x.
void local_to_global(const double frame[3][3], const double* s, double* g) {
    const double S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
    double T[3][3];   // T = S E
    for (int a = 0; a < 3; ++a)
        for (int j = 0; j < 3; ++j) T[a][j] = S[a][0] * frame[0][j] + S[a][1] * frame[1][j] + S[a][2] * frame[2][j];
    auto G = [&](int i, int j) { return frame[0][i] * T[0][j] + frame[1][i] * T[1][j] + frame[2][i] * T[2][j]; };
    g[0] = G(0, 0), g[1] = G(1, 1), g[2] = G(2, 2), g[3] = G(0, 1), g[4] = G(1, 2), g[5] = G(2, 0);
}

void surface_stress(const KernelContext& ctx, const double* x, const BlockState& st, double* out) {
    const int np = st.points_per_element, hist = st.history_per_point;
    const bool plastic = ctx.material.kind == MaterialKind::IsoPla && hist > 0;   // history[0]: eps_p
    const ThicknessRule& rule = cached_rule(np);
    for (int e = 0; e < ctx.block.count; ++e) {
        double* o = out + static_cast<std::ptrdiff_t>(kStressValues) * e;
        double frame[3][3];
        if (!shell_frame(ctx, e, x, frame)) {
            std::fill(o, o + kStressValues, std::numeric_limits<double>::quiet_NaN());
            continue;
        }
        const double* s = st.stress.data() + 6 * static_cast<std::size_t>(e) * np;
        const double* h = st.history.data() + static_cast<std::size_t>(e) * np * hist;
        double a[6] = {0, 0, 0, 0, 0, 0}, b[6] = {0, 0, 0, 0, 0, 0}, ep = 0;
        for (int k = 0; k < np; ++k) {
            const double w = np == 1 ? 2.0 : rule.weight[k], z = np == 1 ? 0.0 : rule.zeta[k];
            for (int c = 0; c < 6; ++c) {
                a[c] += 0.5 * w * s[6 * k + c];
                b[c] += 1.5 * w * z * s[6 * k + c];
            }
            if (plastic) ep += 0.5 * w * h[static_cast<std::size_t>(k) * hist];
        }
        double bottom[6], top[6];
        for (int c = 0; c < 6; ++c) {
            bottom[c] = a[c] - b[c];
            top[c] = a[c] + b[c];
        }
        local_to_global(frame, a, o);
        local_to_global(frame, bottom, o + 6);
        local_to_global(frame, top, o + 12);
        o[18] = ep;
    }
}

}  // namespace

void compute_rotational_inertia(FeModel& fe, const std::vector<FunctionXY>& functions) {
    bool any = false;
    for (const ElementBlock& b : fe.blocks)
        any = any || b.formulation == Formulation::Shell4 || b.formulation == Formulation::Shell3;
    fe.rot_inertia.clear();
    if (!any) return;
    fe.rot_inertia.assign(static_cast<std::size_t>(fe.node_count()), 0.0);
    for (int b = 0; b < static_cast<int>(fe.blocks.size()); ++b) {
        const ElementBlock& blk = fe.blocks[static_cast<std::size_t>(b)];
        const bool quad = blk.formulation == Formulation::Shell4;
        if (!quad && blk.formulation != Formulation::Shell3) continue;
        const KernelContext ctx = kernel_context(fe, functions, b);
        const int nn = quad ? 4 : 3;
        const double t = ctx.property.thickness;
        const double M0 = initial_modulus(ctx.material, functions, StressMode::PlaneStress);
        const double nu = std::clamp(ctx.material.nu, 0.0, 0.5);
        const double hg = ctx.hourglass ? ctx.property.hourglass : 0;
        std::vector<double>& alphas = fe.blocks[static_cast<std::size_t>(b)].rot_alpha;
        alphas.assign(quad ? static_cast<std::size_t>(blk.count) : 0, 0.0);
        for (int e = 0; e < blk.count; ++e) {
            const double vol = std::abs(element_volume(ctx, e, fe.x0.data()));
            const double area = t > 0 ? vol / t : 0;
            double alpha = rot_alpha(quad, t, area);
            if (quad) {
                const double* p[4];
                gather(fe.x0.data(), blk.nodes.data() + static_cast<std::size_t>(e) * 4, 4, p);
                Quad q;
                if (quad_geometry<false>(p, q)) alpha = quad_alpha(quad_bound(q, M0, nu, t, hg, true), t, area);
                alphas[static_cast<std::size_t>(e)] = alpha;
            }
            // Selective mass scaling multiplies the element's density: its rotations must follow, or
            // their frequency would not drop with the translational ones (unstable beyond f ~ 1.2).
            const double scale = blk.mass_scale.empty() ? 1.0 : blk.mass_scale[static_cast<std::size_t>(e)];
            const double inertia = scale * ctx.material.density * vol / nn * alpha;
            for (int k = 0; k < nn; ++k)
                fe.rot_inertia[static_cast<std::size_t>(blk.nodes[static_cast<std::size_t>(e * nn + k)])] += inertia;
        }
    }
}

namespace kernels {

// SHELL4: element_state = hourglass stresses (membrane x, y; w; rotations x, y) and the normal.
void init_shell4(const KernelContext& ctx, const double* x0, BlockState& state) {
    init_surface(ctx, x0, state, true, 5);
}
BatchResult forces_shell4(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                          BlockState& state) {
    return quad_forces<true>(ctx, begin, end, x, v, dt, state);
}
void time_steps_shell4(const KernelContext& ctx, const double* x, BlockState& state) {
    surface_time_steps<4, true>(ctx, x, state);
}
double volume_shell4(const KernelContext& ctx, int element, const double* x) {
    return surface_volume<4>(ctx, element, x);
}
void stress_shell4(const KernelContext& ctx, const double* x, const BlockState& state, double* out) {
    surface_stress(ctx, x, state, out);
}

// MEM4: element_state = membrane hourglass stresses (x, y) and the normal.
void init_membrane4(const KernelContext& ctx, const double* x0, BlockState& state) {
    init_surface(ctx, x0, state, false, 2);
}
BatchResult forces_membrane4(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                             BlockState& state) {
    return quad_forces<false>(ctx, begin, end, x, v, dt, state);
}
void time_steps_membrane4(const KernelContext& ctx, const double* x, BlockState& state) {
    surface_time_steps<4, false>(ctx, x, state);
}
double volume_membrane4(const KernelContext& ctx, int element, const double* x) {
    return surface_volume<4>(ctx, element, x);
}
void stress_membrane4(const KernelContext& ctx, const double* x, const BlockState& state, double* out) {
    surface_stress(ctx, x, state, out);
}

// SHELL3: element_state = the MITC3 rotational shear resultant and the normal.
void init_shell3(const KernelContext& ctx, const double* x0, BlockState& state) {
    init_surface(ctx, x0, state, true, 1);
}
BatchResult forces_shell3(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                          BlockState& state) {
    return tri_forces<true>(ctx, begin, end, x, v, dt, state);
}
void time_steps_shell3(const KernelContext& ctx, const double* x, BlockState& state) {
    surface_time_steps<3, true>(ctx, x, state);
}
double volume_shell3(const KernelContext& ctx, int element, const double* x) {
    return surface_volume<3>(ctx, element, x);
}
void stress_shell3(const KernelContext& ctx, const double* x, const BlockState& state, double* out) {
    surface_stress(ctx, x, state, out);
}

// MEM3: element_state = the normal.
void init_membrane3(const KernelContext& ctx, const double* x0, BlockState& state) {
    init_surface(ctx, x0, state, false, 0);
}
BatchResult forces_membrane3(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                             BlockState& state) {
    return tri_forces<false>(ctx, begin, end, x, v, dt, state);
}
void time_steps_membrane3(const KernelContext& ctx, const double* x, BlockState& state) {
    surface_time_steps<3, false>(ctx, x, state);
}
double volume_membrane3(const KernelContext& ctx, int element, const double* x) {
    return surface_volume<3>(ctx, element, x);
}
void stress_membrane3(const KernelContext& ctx, const double* x, const BlockState& state, double* out) {
    surface_stress(ctx, x, state, out);
}

}  // namespace kernels
}  // namespace occ::solver::fe
