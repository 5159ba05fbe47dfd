// Verification of the shell and membrane kernels (solver/fe/shell.cpp): patch tests,
// rigid-body rotations, cantilever frequencies (fe::step), hourglass modes, degenerate
// elements and a CalculiX cantilever.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fe/power_iteration.hpp"
#include "fe/shell_mesh.hpp"
#include "solver/fe/shell.hpp"
#include "support/verification.hpp"

namespace {

namespace fe = occ::solver::fe;
using namespace occ_test::shell;
using fe::Formulation;

constexpr double kE = 2.0e11, kNu = 0.3, kRho = 7800;

bool is_shell(Formulation f) { return f == Formulation::Shell4 || f == Formulation::Shell3; }

// In-plane stress tensor of a layer (local Voigt) rotated to the global frame.
Eigen::Matrix2d global_2d(const double frame[3][3], double xx, double yy, double xy) {
    Eigen::Matrix2d R;   // rows e1, e2 (x, y components: the test plates lie in z = 0)
    R << frame[0][0], frame[0][1], frame[1][0], frame[1][1];
    Eigen::Matrix2d S;
    S << xx, xy, xy, yy;
    return R.transpose() * S * R;
}

double max_abs(const std::vector<double>& a) {
    double m = 0;
    for (double x : a) m = std::max(m, std::abs(x));
    return m;
}

// Interior nodes of the plate() mesh.
std::vector<int> interior(int nx, int ny) {
    std::vector<int> r;
    for (int j = 1; j < ny; ++j)
        for (int i = 1; i < nx; ++i) r.push_back(i + j * (nx + 1));
    return r;
}

// ---------------------------------------------------------------------------------------------
// 1. Membrane patch test: a constant velocity gradient over a distorted mesh gives the exact
// plane-stress stress in every element and zero forces at the interior nodes. The one-point
// quad's A b_I is the exact integral of the shape-function gradient (Flanagan & Belytschko 1981)
// and gamma is orthogonal to linear fields, so both hold exactly for the linear (small
// increment) problem. The step is a strain increment eps = 1e-9: the stress, computed at the
// mid-step geometry (= x0 here), is exact to round-off (tolerance 1e-9: round-off 1e-16 times
// the B-matrix condition of the distorted cells, < 1e3); the forces are taken at x(n+1), where
// each element's co-rotational frame has turned by O(eps) relative to its neighbours', so the
// interior residual is O(eps) + round-off: tolerance 1e-7.
class MembranePatch : public ::testing::TestWithParam<Formulation> {};

TEST_P(MembranePatch, ConstantStrainIsExact) {
    const Formulation f = GetParam();
    const int nx = 4, ny = 4;
    const double t = 0.002;
    fe::FeModel m = plate(f, nx, ny, 0.1, 0.08, isolin(kE, kNu, kRho), property(t), 0.25);
    fe::BlockState bs;
    const fe::KernelContext ctx = fe::kernel_context(m, {}, 0);
    fe::init_block_state(ctx, m.x0.data(), bs);
    const double Lxx = 1.0e-3, Lyy = -0.4e-3, Lxy = 0.7e-3, Lyx = 0.1e-3, dt = 1e-6;   // strain increment 1e-9
    std::vector<double> v(m.x0.size()), x(m.x0.size());
    for (std::size_t i = 0; i < m.x0.size(); i += 3) {
        v[i] = Lxx * m.x0[i] + Lxy * m.x0[i + 1];
        v[i + 1] = Lyx * m.x0[i] + Lyy * m.x0[i + 1];
        v[i + 2] = 0;
        for (int k = 0; k < 3; ++k) x[i + k] = m.x0[i + k] + 0.5 * dt * v[i + k];   // mid-step geometry = x0
    }
    std::vector<double> omega(m.x0.size(), 0.0);
    ASSERT_EQ(evaluate(m, bs, x, v, is_shell(f) ? &omega : nullptr, dt), -1);

    const double c = kE / (1 - kNu * kNu), G = kE / (2 * (1 + kNu)), dxy = 0.5 * (Lxy + Lyx);
    Eigen::Matrix2d exact;
    exact << c * (Lxx + kNu * Lyy) * dt, 2 * G * dxy * dt, 2 * G * dxy * dt, c * (Lyy + kNu * Lxx) * dt;
    const double scale = exact.norm();
    double err = 0, shear = 0;
    for (int e = 0; e < m.blocks[0].count; ++e) {
        double frame[3][3];
        ASSERT_TRUE(fe::shell_frame(ctx, e, m.x0.data(), frame));
        for (int k = 0; k < bs.points_per_element; ++k) {
            const double* s = bs.stress.data() + 6 * (e * bs.points_per_element + k);
            err = std::max(err, (global_2d(frame, s[0], s[1], s[3]) - exact).norm() / scale);
            shear = std::max({shear, std::abs(s[4]) / scale, std::abs(s[5]) / scale});
        }
    }
    const std::vector<double> fn = assemble(m, bs);
    const double fscale = scale * t * 0.1 / nx;   // stress x thickness x cell size
    double fint = 0;
    for (int n : interior(nx, ny))
        for (int d = 0; d < 3; ++d) fint = std::max(fint, std::abs(fn[3 * n + d]) / fscale);
    double mint = 0;
    if (is_shell(f)) {
        const std::vector<double> mn = assemble(m, bs, true);
        for (int n : interior(nx, ny))
            for (int d = 0; d < 3; ++d) mint = std::max(mint, std::abs(mn[3 * n + d]) / (fscale * t));
    }
    const std::string name = occ_test::current_test();
    occ_test::record(name, "stress error", err, 1e-9, "relative");
    occ_test::record(name, "interior nodal force", fint, 1e-7, "relative to sigma t h");
    EXPECT_LT(err, 1e-9);
    EXPECT_LT(shear, 1e-12);
    EXPECT_LT(fint, 1e-7);
    EXPECT_LT(mint, 1e-7);
    // The boundary forces balance (no net force from a uniform stress).
    double sum[3] = {0, 0, 0};
    for (std::size_t i = 0; i < fn.size(); ++i) sum[i % 3] += fn[i];
    EXPECT_LT(std::abs(sum[0]) + std::abs(sum[1]) + std::abs(sum[2]), 1e-7 * fscale);
}

INSTANTIATE_TEST_SUITE_P(Shells, MembranePatch,
                         ::testing::Values(Formulation::Shell4, Formulation::Shell3, Formulation::Membrane4,
                                           Formulation::Membrane3),
                         [](const auto& tp) { return std::string(fe::formulation_name(tp.param)); });

// ---------------------------------------------------------------------------------------------
// 2. Bending patch: the rotation field of a constant curvature (k_xx = a, k_yy = b, 2 k_xy = c,
// with w = -(a x^2 + c x y + b y^2) / 2 so that the Kirchhoff shear vanishes) gives the exact
// Kirchhoff moments M = D (k + nu k') and M_xy = D (1 - nu) / 2 c in every element of a distorted
// mesh (linear rotations: the one-point curvature is exact; 3 Gauss points integrate z^2
// exactly). On a mesh of parallelograms (skewed, graded) the BT centre shear of that field
// vanishes too, and so does the Kirchhoff-corrected w hourglass rate (twist included), so the
// interior nodes carry no force or moment; the MITC3 triangle's assumed shear is zero for any
// Kirchhoff field, on the distorted mesh already. Moments: tolerance 1e-9 (round-off);
// interior residual: the increment (curvature 2e-8 1/m) tilts the element frames by O(1e-10) at
// x(n+1): tolerance 1e-7 as in the membrane patch.
struct BendingCase {
    Formulation f;
    bool distorted;
};
class BendingPatch : public ::testing::TestWithParam<BendingCase> {};

TEST_P(BendingPatch, ConstantCurvatureIsExact) {
    const auto [f, distorted] = GetParam();
    const int nx = 4, ny = 4;
    const double t = 0.004, a = 2e-2, b = -1e-2, c = 1.5e-2, dt = 1e-6;
    auto graded = [](double px, double py) -> std::array<double, 3> {
        const double gy = py + 2 * py * py;   // parallelograms of unequal sizes, skewed
        return {0.1 * std::pow(px / 0.1, 1.3) + 0.4 * gy, gy, 0.0};
    };
    fe::FeModel m = distorted ? plate(f, nx, ny, 0.1, 0.08, isolin(kE, kNu, kRho), property(t), 0.25)
                              : plate(f, nx, ny, 0.1, 0.08, isolin(kE, kNu, kRho), property(t), 0.0, graded);
    fe::BlockState bs;
    const fe::KernelContext ctx = fe::kernel_context(m, {}, 0);
    fe::init_block_state(ctx, m.x0.data(), bs);
    std::vector<double> v(m.x0.size(), 0.0), x(m.x0.size()), omega(m.x0.size(), 0.0);
    for (std::size_t i = 0; i < m.x0.size(); i += 3) {
        const double px = m.x0[i], py = m.x0[i + 1];
        omega[i + 1] = a * px + 0.5 * c * py;        // w_y:  dw_y/dx = a
        omega[i] = -(b * py + 0.5 * c * px);         // w_x: -dw_x/dy = b, dw_y/dy - dw_x/dx = c
        v[i + 2] = -0.5 * (a * px * px + c * px * py + b * py * py);   // grad v_z = -(w_y, -w_x)
        for (int k = 0; k < 3; ++k) x[i + k] = m.x0[i + k] + 0.5 * dt * v[i + k];
    }
    ASSERT_EQ(evaluate(m, bs, x, v, &omega, dt), -1);
    const double D = kE * t * t * t / (12 * (1 - kNu * kNu));
    Eigen::Matrix2d exact;
    exact << D * (a + kNu * b) * dt, D * (1 - kNu) / 2 * c * dt, D * (1 - kNu) / 2 * c * dt, D * (b + kNu * a) * dt;
    const double scale = exact.norm();
    double err = 0, qmax = 0;
    for (int e = 0; e < m.blocks[0].count; ++e) {
        double frame[3][3];
        ASSERT_TRUE(fe::shell_frame(ctx, e, m.x0.data(), frame));
        const fe::ShellResultants r = fe::shell_resultants(ctx, bs, e);
        err = std::max(err, (global_2d(frame, r.M[0], r.M[1], r.M[2]) - exact).norm() / scale);
        qmax = std::max({qmax, std::abs(r.Q[0]) * t / scale, std::abs(r.Q[1]) * t / scale});
    }
    const std::string name = occ_test::current_test();
    occ_test::record(name, "moment error", err, 1e-9, "relative");
    EXPECT_LT(err, 1e-9);
    const bool equilibrium = f == Formulation::Shell3 || !distorted;
    if (equilibrium) {
        EXPECT_LT(qmax, 1e-9);
        const std::vector<double> fn = assemble(m, bs), mn = assemble(m, bs, true);
        const double mscale = scale * 0.1 / nx;   // moment per length x cell size
        double res = 0;
        for (int n : interior(nx, ny))
            for (int d = 0; d < 3; ++d)
                res = std::max({res, std::abs(mn[3 * n + d]) / mscale, std::abs(fn[3 * n + d]) * t / mscale});
        occ_test::record(name, "interior nodal moment", res, 1e-7, "relative to M h");
        EXPECT_LT(res, 1e-7);
    }
}

INSTANTIATE_TEST_SUITE_P(Shells, BendingPatch,
                         ::testing::Values(BendingCase{Formulation::Shell4, true},
                                           BendingCase{Formulation::Shell4, false},
                                           BendingCase{Formulation::Shell3, true}),
                         [](const auto& tp) {
                             return std::string(fe::formulation_name(tp.param.f)) +
                                    (tp.param.distorted ? "_distorted" : "_parallelograms");
                         });

// ---------------------------------------------------------------------------------------------
// 3. Rigid-body rotation of a stressed (and, for quads, warped) patch: 90 degrees about a
// skew axis in 200 Cayley increments (x(n+1) - c = R (x(n) - c) exactly, v and omega the
// rigid rates). Mid-step gradients of a rigid velocity are exactly antisymmetric and the
// hourglass rates (with the rigid-link warping term) vanish, so the stresses, hourglass
// stresses and energies must not change and every element force must turn with R.
// Tolerance 1e-9 relative: 200 steps of round-off (the rigid velocities are differences of
// positions, relative round-off 1e-16 |x| / |dx| = 1e-14: a strain noise of 1e-16 per step
// against a pre-strain of 1e-3).
class RigidRotation : public ::testing::TestWithParam<Formulation> {};

TEST_P(RigidRotation, NoSpuriousStress) {
    const Formulation f = GetParam();
    const bool quad = fe::nodes_per_element(f) == 4;
    const double t = 0.003;
    auto warped = [quad](double px, double py) -> std::array<double, 3> {
        return {px, py, quad ? 0.6 * (px - 0.05) * (py - 0.04) : 0.2 * px * py};   // twisted surface
    };
    fe::FeModel m = plate(f, 3, 3, 0.1, 0.08, isolin(kE, kNu, kRho), property(t, 3, 0.1), 0.2, warped);
    fe::BlockState bs;
    const fe::KernelContext ctx = fe::kernel_context(m, {}, 0);
    fe::init_block_state(ctx, m.x0.data(), bs);
    const bool rot = is_shell(f);
    // Pre-stress: one step of an arbitrary (pseudo-random) velocity field and rotation rates.
    const double dt = 1e-6;
    std::vector<double> x = m.x0, v(x.size()), omega(x.size(), 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        v[i] = 30 * std::sin(7.1 * i + 0.3);   // strains ~1e-3
        if (rot) omega[i] = 1e3 * std::cos(3.7 * i + 1.1);
        x[i] += dt * v[i];
    }
    ASSERT_EQ(evaluate(m, bs, x, v, rot ? &omega : nullptr, dt), -1);
    const fe::BlockState ref = bs;
    ASSERT_GT(max_abs(ref.stress), 0);
    if (quad) {
        ASSERT_GT(max_abs(ref.element_state), 0);
    }

    const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized(), c(0.05, 0.04, 0.0);
    const int steps = 200;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2 / steps, axis).toRotationMatrix();
    const Eigen::Matrix3d W = 2 / dt * (R - Eigen::Matrix3d::Identity()) * (R + Eigen::Matrix3d::Identity()).inverse();
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    Eigen::Matrix3d total = Eigen::Matrix3d::Identity();
    for (int s = 0; s < steps; ++s) {
        for (std::size_t n = 0; n < x.size(); n += 3) {
            const Eigen::Vector3d p(x[n], x[n + 1], x[n + 2]);
            const Eigen::Vector3d q = c + R * (p - c);
            for (int k = 0; k < 3; ++k) {
                v[n + k] = (q[k] - p[k]) / dt;
                x[n + k] = q[k];
                if (rot) omega[n + k] = w[k];
            }
        }
        total = R * total;
        ASSERT_EQ(evaluate(m, bs, x, v, rot ? &omega : nullptr, dt), -1);
    }
    auto rel = [](const std::vector<double>& a, const std::vector<double>& b) {
        double d = 0, s = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            d = std::max(d, std::abs(a[i] - b[i]));
            s = std::max(s, std::abs(b[i]));
        }
        return s > 0 ? d / s : d;
    };
    const double stress_err = rel(bs.stress, ref.stress);
    const int es = bs.element_state_size, extra = es - 3;   // hourglass / MITC3 part, then the normal
    double hg = 0, hs = 0;
    for (int e = 0; e < m.blocks[0].count; ++e)
        for (int k = 0; k < extra; ++k) {
            hg = std::max(hg, std::abs(bs.element_state[e * es + k] - ref.element_state[e * es + k]));
            hs = std::max(hs, std::abs(ref.element_state[e * es + k]));
        }
    const double hg_err = hs > 0 ? hg / hs : hg;
    auto rotated = [&](const std::vector<double>& now, const std::vector<double>& before) {
        double d = 0, s = 0;
        for (std::size_t i = 0; i < now.size(); i += 3) {
            const Eigen::Vector3d a(now[i], now[i + 1], now[i + 2]), b(before[i], before[i + 1], before[i + 2]);
            d = std::max(d, (a - total * b).norm());
            s = std::max(s, b.norm());
        }
        return d / s;
    };
    const double force_err = rotated(bs.force, ref.force);
    const double moment_err = rot ? rotated(bs.moment, ref.moment) : 0;
    double energy = 0;
    for (int e = 0; e < m.blocks[0].count; ++e)
        energy = std::max({energy, std::abs(bs.internal_energy[e] - ref.internal_energy[e]),
                           std::abs(bs.hourglass_energy[e] - ref.hourglass_energy[e])});
    const std::string name = occ_test::current_test();
    occ_test::record(name, "stress change after 90 deg rigid rotation", stress_err, 1e-9, "relative");
    occ_test::record(name, "element force not rotating with the body", std::max(force_err, moment_err), 1e-9,
                     "relative");
    EXPECT_LT(stress_err, 1e-9);
    EXPECT_LT(hg_err, 1e-9);
    EXPECT_LT(force_err, 1e-9);
    EXPECT_LT(moment_err, 1e-9);
    EXPECT_LT(energy, 1e-9 * std::max(1e-30, max_abs(ref.internal_energy)));
}

INSTANTIATE_TEST_SUITE_P(Shells, RigidRotation,
                         ::testing::Values(Formulation::Shell4, Formulation::Shell3, Formulation::Membrane4,
                                           Formulation::Membrane3),
                         [](const auto& tp) { return std::string(fe::formulation_name(tp.param)); });

// ---------------------------------------------------------------------------------------------
// 4. Cantilever plate strip, first bending frequency (fe::step with rotations) against
// Euler-Bernoulli: f1 = (beta L)^2 / (2 pi L^2) sqrt(E t^2 / (12 rho)), beta L = 1.87510
// (nu = 0: plate and beam bending stiffness coincide). Started in the beam's first mode shape
// (velocities and the Kirchhoff rotation rates), the period is read from the zero crossings
// of the tip deflection over ~2 periods. Tolerance 1 %: discretisation of a one-point
// (constant curvature) element O((beta h)^2 / 12) = 0.02 % at h = L/40, Timoshenko shear and
// rotary inertia (scaled to A/8 m) below 0.05 % at L/t = 50, the zero-crossing reading
// (dt / T ~ 1e-4) below 0.01 %; the margin covers the discrete mode shape of the start.
double mode_shape(double x, double L) {
    const double bl = 1.8751040687119611, b = bl / L;
    const double s = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
    return std::cosh(b * x) - std::cos(b * x) - s * (std::sinh(b * x) - std::sin(b * x));
}
double mode_slope(double x, double L) {
    const double bl = 1.8751040687119611, b = bl / L;
    const double s = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
    return b * (std::sinh(b * x) + std::sin(b * x) - s * (std::cosh(b * x) - std::cos(b * x)));
}

class Cantilever : public ::testing::TestWithParam<Formulation> {};

TEST_P(Cantilever, FirstBendingFrequency) {
    const Formulation f = GetParam();
    const double L = 0.2, b = 0.02, t = 0.004, E = 2.1e11, rho = 7850;
    const int nx = 40, ny = 4;
    fe::FeModel m = plate(f, nx, ny, L, b, isolin(E, 0.0, rho), property(t, 3, 0.1));
    fe::FeState st;
    fe::init(m, {}, st);
    ASSERT_FALSE(st.omega.empty());
    const double v0 = 1e-3;   // m/s at the tip: amplitude ~ 2e-6 m, linear
    std::vector<int> tip;
    for (std::size_t n = 0; n < m.x0.size() / 3; ++n) {
        const double px = m.x0[3 * n];
        if (px < 1e-12) st.prescribed[n] = 1;   // clamped: v = omega = 0
        if (px > L - 1e-12) tip.push_back(static_cast<int>(n));
        if (st.prescribed[n]) continue;
        st.v[3 * n + 2] = v0 * mode_shape(px, L) / mode_shape(L, L);
        st.omega[3 * n + 1] = -v0 * mode_slope(px, L) / mode_shape(L, L);   // w_y = -dv_z/dx
    }
    const double e_start = fe::energies(m, st).kinetic;   // the start: kinetic energy, no work yet
    const double dt = 0.9 * st.dt_stable;
    const double f_eb =
        1.8751040687119611 * 1.8751040687119611 / (2 * M_PI * L * L) * std::sqrt(E * t * t / (12 * rho));
    const int steps = static_cast<int>(2.3 / f_eb / dt);
    double prev = 0, first = -1, last = -1;
    int crossings = 0;   // zero crossings both ways: half periods
    for (int s = 0; s < steps; ++s) {
        fe::step(m, {}, st, dt);
        ASSERT_FALSE(st.failed) << st.failure;
        double w = 0;
        for (int n : tip) w += st.x[3 * n + 2] / tip.size();
        if (s > 0 && (prev < 0) != (w < 0)) {
            const double tc = st.time - dt * w / (w - prev);
            if (first < 0) {
                first = tc;
            } else {
                last = tc;
                ++crossings;
            }
        }
        prev = w;
    }
    ASSERT_GE(crossings, 3);
    const double freq = 0.5 * crossings / (last - first);
    const double err = std::abs(freq - f_eb) / f_eb;
    occ_test::record(occ_test::current_test(), "first bending frequency error vs Euler-Bernoulli", err, 0.01,
                     "relative");
    EXPECT_LT(err, 0.01) << "f = " << freq << " Hz, Euler-Bernoulli " << f_eb << " Hz";
    // Energy balance of the free vibration (the clamp does no work: v = omega = 0).
    const fe::FeEnergies en = fe::energies(m, st);
    EXPECT_LT(std::abs(en.balance_error() - e_start), 0.01 * e_start);
}

INSTANTIATE_TEST_SUITE_P(Shells, Cantilever, ::testing::Values(Formulation::Shell4, Formulation::Shell3),
                         [](const auto& tp) { return std::string(fe::formulation_name(tp.param)); });

// ---------------------------------------------------------------------------------------------
// 6. Hourglass modes of a free square element: each pattern h_I = (1, -1, 1, -1) (membrane
// u_x, Shell4 w and rotation) has no stiffness in the one-point quadrature; the hourglass
// control gives it the stiffness k |gamma|^2 (gamma = h on a square, |gamma|^2 = 4), so the
// mode oscillates at omega^2 = 4 k / m_node with k of shell.cpp's header:
//   membrane  k = r M t A (b.b) / 8           -> omega^2 = 4 r M / (rho L^2)
//   w         k = r kappa G t^3 A (b.b)^2 / 12 -> omega^2 = 16/3 r kappa G t^2 / (rho L^4) (b.b = 2/L^2)
//   rotation  k = r M t^3 A (b.b) / 192       -> omega^2 = r M t^2 (b.b) / (12 rho alpha)
// Run with fe::step at dt = 0.05 of the stable step (central-difference frequency error
// (omega dt)^2 / 24 < 1e-4), small amplitude (geometric effects ~1e-8): the period within 0.5 %,
// the mode bounded (energy conserved to 0.5 %), and rigid translations / rotations of the
// element get no hourglass force (checked in RigidRotation; here: a translation).
// The w hourglass is measured against the Kirchhoff mode (v_z + r . psi / 2), so its force
// comes with nodal moments that set the rotations going: the pure pattern is not a normal mode.
// For it the one-step stiffness is checked exactly instead (Q_w = k dt q, f_z = gamma Q_w,
// moments gamma r Q_w / 2), and the free motion only for boundedness.
struct HourglassCase {
    Formulation f;
    int kind;   // 0 membrane x, 1 w, 2 rotation x
};
const char* kind_name(int kind) { return kind == 0 ? "membrane" : kind == 1 ? "w" : "rotation"; }

class Hourglass : public ::testing::TestWithParam<HourglassCase> {};

TEST_P(Hourglass, ModeIsStiffAndBounded) {
    const auto [f, kind] = GetParam();
    const double Ls = 0.01, t = 0.001, r = 0.1;
    fe::FeModel m = single_block(f, {0, 0, 0, Ls, 0, 0, Ls, Ls, 0, 0, Ls, 0}, {0, 1, 2, 3}, isolin(kE, kNu, kRho),
                                 property(t, 3, r));
    fe::FeState st;
    fe::init(m, {}, st);
    const double h[4] = {1, -1, 1, -1};
    const double M = kE / (1 - kNu * kNu), G = kE / (2 * (1 + kNu)), bb = 2 / (Ls * Ls);
    double w2 = 0;
    const double amp_rate = 1e-3;
    for (int i = 0; i < 4; ++i) {
        if (kind == 0) st.v[3 * i] = amp_rate * h[i];
        if (kind == 1) st.v[3 * i + 2] = amp_rate * h[i];
        if (kind == 2) st.omega[3 * i] = amp_rate / Ls * h[i];
    }
    if (kind == 0) w2 = 4 * r * M / (kRho * Ls * Ls);
    if (kind == 1) w2 = 16.0 / 3 * r * fe::kShellShearFactor * G * t * t / (kRho * Ls * Ls * Ls * Ls);
    // the element's own rotational inertia factor, as lumped (shell.cpp quad_alpha)
    if (kind == 2) w2 = r * M * t * t * bb / (12 * kRho * m.blocks[0].rot_alpha.at(0));
    const double period = 2 * M_PI / std::sqrt(w2);
    const double dt = std::min(0.05 * st.dt_stable, period / 2000);   // staggered-energy wobble omega dt / 2 < 2e-3
    const int steps = static_cast<int>(3.3 * period / dt);
    auto coordinate = [&]() {
        double q = 0;
        for (int i = 0; i < 4; ++i) {
            if (kind == 0) q += h[i] * (st.x[3 * i] - m.x0[3 * i]);
            if (kind == 1) q += h[i] * st.x[3 * i + 2];
            if (kind == 2) q += h[i] * st.omega[3 * i];   // rates: the crossings of the rate work as well
        }
        return q;
    };
    double prev = coordinate(), first = -1, last = -1, peak = 0;
    int crossings = 0;
    double e0 = -1, emax = 0, emin = 1e300;
    for (int s = 0; s < steps; ++s) {
        fe::step(m, {}, st, dt);
        ASSERT_FALSE(st.failed) << st.failure;
        const double q = coordinate();
        peak = std::max(peak, std::abs(q));
        if (prev < 0 && q >= 0) {
            const double tc = st.time - dt * q / (q - prev);
            if (first < 0) {
                first = tc;
            } else {
                last = tc;
                ++crossings;
            }
        }
        prev = q;
        const fe::FeEnergies en = fe::energies(m, st);
        const double etot = en.kinetic + en.hourglass + en.internal;
        if (s == 10) e0 = etot;
        if (s > 10) {
            emax = std::max(emax, etot);
            emin = std::min(emin, etot);
        }
    }
    const std::string name = occ_test::current_test();
    EXPECT_LT((emax - emin) / e0, 5e-3);
    if (kind != 1) {
        ASSERT_GE(crossings, 2);
        const double measured = (last - first) / crossings;
        const double err = std::abs(measured - period) / period;
        occ_test::record(name, "hourglass period error", err, 5e-3, "relative");
        EXPECT_LT(err, 5e-3) << "period " << measured << " s, expected " << period << " s";
        // All of that energy is hourglass energy: the pattern has no physical strain.
        const fe::FeEnergies en = fe::energies(m, st);
        EXPECT_LT(std::abs(en.internal), 1e-9 * e0);
    } else {
        fe::FeModel m1 = m;
        fe::BlockState b1;
        fe::KernelContext c1 = fe::kernel_context(m1, {}, 0);
        fe::init_block_state(c1, m1.x0.data(), b1);
        std::vector<double> v1(12, 0.0), w1(12, 0.0), x1 = m1.x0;
        const double dt1 = 1e-9;
        for (int i = 0; i < 4; ++i) {
            v1[3 * i + 2] = amp_rate * h[i];
            x1[3 * i + 2] += dt1 * v1[3 * i + 2];
        }
        c1.omega = w1.data();
        ASSERT_EQ(fe::element_forces(c1, 0, 1, x1.data(), v1.data(), dt1, b1).inverted, -1);
        const double k = r * M * Ls * Ls * bb * fe::kShellShearFactor * 0.5 * (1 - kNu) * t * t * t * bb / 12;
        const double Qw = k * dt1 * 4 * amp_rate;
        const double qerr = std::abs(b1.element_state[2] - Qw) / Qw;
        double ferr = 0;
        const double xl[4] = {-Ls / 2, Ls / 2, Ls / 2, -Ls / 2}, yl[4] = {-Ls / 2, -Ls / 2, Ls / 2, Ls / 2};
        for (int i = 0; i < 4; ++i) {
            ferr = std::max(ferr, std::abs(b1.force[3 * i + 2] - h[i] * Qw) / Qw);
            ferr = std::max(ferr, std::abs(b1.moment[3 * i] + 0.5 * h[i] * yl[i] * Qw) / (Qw * Ls));
            ferr = std::max(ferr, std::abs(b1.moment[3 * i + 1] - 0.5 * h[i] * xl[i] * Qw) / (Qw * Ls));
        }
        occ_test::record(name, "w hourglass stiffness error", std::max(qerr, ferr), 1e-6, "relative");
        EXPECT_LT(qerr, 1e-6);   // the geometry moved by 1e-12 m: first-order terms ~1e-10
        EXPECT_LT(ferr, 1e-6);
    }

    // A rigid translation of the hourglass-stressed element changes nothing.
    fe::BlockState& bs = st.blocks[0];
    const std::vector<double> f_before = bs.force, hg_before = bs.element_state;
    std::vector<double> x = st.x, v(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        v[i] = (i % 3 == 0 ? 3.0 : -2.0);
        x[i] += 1e-7 * v[i];
    }
    fe::KernelContext ctx = fe::kernel_context(m, {}, 0);
    std::vector<double> zero(x.size(), 0.0);
    if (!st.omega.empty()) ctx.omega = zero.data();
    // Hold the nodal rotations still for the check: zero rates.
    ASSERT_EQ(fe::element_forces(ctx, 0, 1, x.data(), v.data(), 1e-7, bs).inverted, -1);
    double d = 0;
    for (int k = 0; k < 5 && k < bs.element_state_size - 3; ++k)
        d = std::max(d, std::abs(bs.element_state[k] - hg_before[k]));
    EXPECT_LT(d, 1e-12 * std::max(1e-30, max_abs(hg_before)));
}

INSTANTIATE_TEST_SUITE_P(Shells, Hourglass,
                         ::testing::Values(HourglassCase{Formulation::Membrane4, 0},
                                           HourglassCase{Formulation::Shell4, 0}, HourglassCase{Formulation::Shell4, 1},
                                           HourglassCase{Formulation::Shell4, 2}),
                         [](const auto& tp) {
                             return std::string(fe::formulation_name(tp.param.f)) + "_" + kind_name(tp.param.kind);
                         });

// ---------------------------------------------------------------------------------------------
// 7. Degenerate and inverted elements are reported (BatchResult::inverted, and by fe::step
// as a failure naming the element); a quad crossing itself has negative volume at check.
TEST(ShellDegenerate, InvertedAndCollapsedElementsAreReported) {
    const fe::Material mat = isolin(kE, kNu, kRho);
    // Quad flipped (nodes 2 and 4 exchanged: the element turned over within one step).
    {
        fe::FeModel m = single_block(Formulation::Shell4, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 1, 2, 3}, mat,
                                     property(0.01));
        fe::BlockState bs;
        fe::init_block_state(fe::kernel_context(m, {}, 0), m.x0.data(), bs);
        std::vector<double> x = {0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0}, v(12, 0.0), w(12, 0.0);
        EXPECT_EQ(evaluate(m, bs, x, v, &w, 0.0), 0);
        // A bow-tie (node 3 moved across the diagonal): negative volume at check.
        std::vector<double> bow = {0, 0, 0, 1, 0, 0, 0.2, 1, 0, 1, 1.2, 0};
        EXPECT_LT(fe::element_volume(fe::kernel_context(m, {}, 0), 0, bow.data()), 0);
        // Collinear nodes: zero volume, and the kernel reports it.
        std::vector<double> line = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};
        EXPECT_EQ(fe::element_volume(fe::kernel_context(m, {}, 0), 0, line.data()), 0);
        EXPECT_EQ(evaluate(m, bs, line, v, &w, 0.0), 0);
    }
    // Triangles (shell and membrane): node 3 pushed through edge 1-2.
    for (Formulation f : {Formulation::Shell3, Formulation::Membrane3}) {
        fe::FeModel m = single_block(f, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}, mat, property(0.01));
        fe::BlockState bs;
        fe::init_block_state(fe::kernel_context(m, {}, 0), m.x0.data(), bs);
        std::vector<double> x = {0, 0, 0, 1, 0, 0, 0, -0.2, 0}, v(9, 0.0), w(9, 0.0);
        EXPECT_EQ(evaluate(m, bs, x, v, &w, 0.0), 0) << fe::formulation_name(f);
    }
    // fe::step: a membrane whose node 3 is driven through the opposite edge fails, naming it.
    {
        fe::FeModel m = plate(Formulation::Membrane4, 2, 1, 2, 1, mat, property(0.01));
        fe::FeState st;
        fe::init(m, {}, st);
        const int node = 4;   // (1, 1): shared top node; push it down through the bottom edge
        st.prescribed[node] = 1;
        st.v[3 * node + 1] = -1.0;
        const double dt = 0.05;   // 1.5 s to cross: a few dozen steps
        for (int s = 0; s < 60 && !st.failed; ++s) fe::step(m, {}, st, dt);
        EXPECT_TRUE(st.failed);
        EXPECT_EQ(st.failed_block, 0);
        EXPECT_TRUE(st.failed_element == 0 || st.failed_element == 1);
    }
}

// ---------------------------------------------------------------------------------------------
// ISOTEN membranes carry no compression (thesis B.2.2: negative principal stresses dropped):
// a compressed membrane patch has no stress and no nodal force; a stretched one the ISOLIN
// stress. Exact by construction (tolerance: round-off, 1e-12 of E eps).
TEST(MembraneIsoten, CarriesNoCompression) {
    fe::Material mat = isolin(kE, kNu, kRho);
    mat.kind = fe::MaterialKind::IsoTen;
    for (Formulation f : {Formulation::Membrane4, Formulation::Membrane3}) {
        for (double sign : {-1.0, 1.0}) {
            fe::FeModel m = plate(f, 3, 3, 0.1, 0.08, mat, property(0.001), 0.2);
            fe::BlockState bs;
            const fe::KernelContext ctx = fe::kernel_context(m, {}, 0);
            fe::init_block_state(ctx, m.x0.data(), bs);
            const double eps = sign * 1e-3;
            std::vector<double> v(m.x0.size(), 0.0), x(m.x0.size());
            for (std::size_t i = 0; i < m.x0.size(); i += 3) {
                v[i] = eps * m.x0[i];
                v[i + 1] = 0.5 * eps * m.x0[i + 1];
                for (int k = 0; k < 3; ++k) x[i + k] = m.x0[i + k] + 0.5 * v[i + k];
            }
            ASSERT_EQ(evaluate(m, bs, x, v, nullptr, 1.0), -1);
            const double c = kE / (1 - kNu * kNu), sxx = c * (1 + 0.5 * kNu) * std::abs(eps);
            double smax = 0;
            for (std::size_t e = 0; e < static_cast<std::size_t>(m.blocks[0].count); ++e) {
                double frame[3][3];
                fe::shell_frame(ctx, static_cast<int>(e), m.x0.data(), frame);
                const double* s = bs.stress.data() + 6 * e;
                const Eigen::Matrix2d g = global_2d(frame, s[0], s[1], s[3]);
                if (sign < 0) smax = std::max(smax, g.norm() / sxx);
                else smax = std::max(smax, std::abs(g(0, 0) - sxx) / sxx);
            }
            occ_test::record(
                occ_test::current_test(),
                std::string(fe::formulation_name(f)) + (sign < 0 ? " compression stress" : " tension error"), smax,
                1e-12, "relative to E eps");
            EXPECT_LT(smax, 1e-12) << fe::formulation_name(f) << " sign " << sign;
            if (sign < 0) {
                EXPECT_LT(max_abs(bs.force), 1e-12 * sxx * 0.001 * 0.03);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Selective mass scaling (MIN_STEP) multiplies an element's density by f: its nodes'
// rotational inertia must grow by the same factor, or the rotations (omega^2 = kappa G /
// (rho alpha), just under the membrane limit) would be unstable at the scaled step, which
// grows by sqrt(f). A free plate with a fourfold step (f = 16) run at 0.9 of it from a random
// start: its energy stays bounded. (Staggered kinetic + potential energy is not conserved
// exactly for modes near omega dt = 2, by up to 1 / (1 - (omega dt / 2)^2) ~ 5: bounded means
// the largest energy of the last 1000 of 4000 steps within 10 % of the first 1000's; an
// unstable mode grows by orders of magnitude. With the unscaled inertia the same run blows up.)
TEST(ShellMassScaling, RotationsFollowTheScaledMass) {
    fe::FeModel m = plate(Formulation::Shell4, 6, 4, 0.06, 0.04, isolin(kE, kNu, kRho), property(0.002, 3, 0.1));
    const std::vector<double> inertia0 = m.rot_inertia;
    fe::FeState probe;
    fe::init(m, {}, probe);
    m.models[0].min_step = 4 * probe.dt_stable * m.models[0].reduction_factor;
    fe::apply_mass_scaling(m, {});
    ASSERT_FALSE(m.blocks[0].mass_scale.empty());
    double worst = 0;
    for (std::size_t n = 0; n < inertia0.size(); ++n)
        worst = std::max(worst, std::abs(m.rot_inertia[n] / inertia0[n] - 16) / 16);
    EXPECT_LT(worst, 1e-9);   // a uniform mesh: every element scaled by 16
    fe::FeState st;
    fe::init(m, {}, st);
    EXPECT_NEAR(st.dt_stable, 4 * probe.dt_stable, 1e-9 * probe.dt_stable);
    for (std::size_t i = 0; i < st.v.size(); ++i) {
        st.v[i] = 1e-3 * std::sin(3.1 * i);
        st.omega[i] = 1e-1 * std::cos(1.7 * i);
    }
    const fe::FeState start = st;
    auto growth = [&](fe::FeState s0, const fe::FeModel& mm) {
        const double dt = 0.9 * s0.dt_stable;
        double first = 0, last = 0;
        for (int s = 0; s < 4000; ++s) {
            fe::step(mm, {}, s0, dt);
            if (s0.failed) return 1e300;
            const fe::FeEnergies en = fe::energies(mm, s0);
            const double e = en.kinetic + en.internal + en.hourglass;
            if (!std::isfinite(e)) return 1e300;
            (s < 1000 ? first : last) = std::max(s < 1000 ? first : last, s >= 3000 || s < 1000 ? e : 0.0);
        }
        return last / first - 1;
    };
    const double g = growth(start, m);
    occ_test::record(occ_test::current_test(), "energy growth at the mass-scaled step", g, 0.1, "relative");
    EXPECT_LT(g, 0.1);
    fe::FeModel unscaled = m;
    unscaled.rot_inertia = inertia0;
    EXPECT_GT(growth(start, unscaled), 10.0);   // the instability this guards against
}

// ---------------------------------------------------------------------------------------------
// The through-thickness rule is Gauss-Legendre: n points integrate z^k exactly up to
// k = 2n - 1 (int_-1^1 z^k = 2 / (k + 1) for even k, 0 for odd). Tolerance 1e-14 (round-off).
TEST(ShellThicknessRule, GaussLegendreIsExact) {
    double worst = 0;
    for (int n = 1; n <= fe::kMaxThicknessPoints; ++n) {
        const fe::ThicknessRule r = fe::thickness_rule(n);
        for (int k = 0; k <= 2 * n - 1; ++k) {
            double s = 0;
            for (int i = 0; i < n; ++i) s += r.weight[i] * std::pow(r.zeta[i], k);
            worst = std::max(worst, std::abs(s - (k % 2 ? 0.0 : 2.0 / (k + 1))));
        }
        for (int i = 1; i < n; ++i) EXPECT_LT(r.zeta[i - 1], r.zeta[i]);   // bottom to top
    }
    occ_test::record(occ_test::current_test(), "moment integration error", worst, 1e-14, "absolute");
    EXPECT_LT(worst, 1e-14);
}

// ---------------------------------------------------------------------------------------------
// 7. Stable step: an upper bound on the element's highest frequency (shell.cpp quad_bound,
// tri_in_plane_bound; docs/theory-fe.md section 9) against the real highest frequency of lone
// elements and small plates, thin and thick, regular and distorted (power_iteration.hpp). The
// classical L_s / c, which this replaced, was exceeded 1.22 times by a lone quad at NU = 0.49.
TEST(ShellTimeStep, BoundHoldsForTheHighestFrequency) {
    double worst = 0, lone_slack = 0;
    for (Formulation f : {Formulation::Shell4, Formulation::Shell3, Formulation::Membrane4, Formulation::Membrane3})
        for (int n : {1, 3})
            for (double t : {0.002, 0.02})
                for (double nu : {0.0, 0.3, 0.45, 0.49})
                    for (double distort : {0.0, 0.25}) {
                        if (n == 1 && distort > 0) continue;
                        fe::FeModel m = plate(f, n, n, 0.1, 0.08, isolin(kE, nu, kRho), property(t, 3, 0.1), distort);
                        fe::FeState st;
                        fe::init(m, {}, st);
                        const double ratio = st.dt_stable * occ_test::highest_frequency(m, 1500) / 2;
                        worst = std::max(worst, ratio);
                        EXPECT_LE(ratio, 1 + 1e-6) << fe::formulation_name(f) << " " << n << "x" << n << " t " << t
                                                   << " NU " << nu << " distortion " << distort;
                    }
    // Attained (each Cauchy-Schwarz step is an equality for the square's extreme mode): by the
    // lone thin square BLT quad (its w - rotation shear mode) and the lone right triangles at
    // NU = 0 (their uniform strain); 1e-3 is the power iteration's convergence on 4 nodes.
    for (Formulation f : {Formulation::Shell4, Formulation::Shell3, Formulation::Membrane3}) {
        fe::FeModel m = plate(f, 1, 1, 0.1, 0.1, isolin(kE, 0.0, kRho), property(0.002, 3, 0.1));
        fe::FeState st;
        fe::init(m, {}, st);
        lone_slack = std::max(lone_slack, 1 - st.dt_stable * occ_test::highest_frequency(m, 1500) / 2);
    }
    occ_test::record(occ_test::current_test(), "largest dt_stable omega_max / 2 (must be <= 1)", worst, 1 + 1e-6,
                     "ratio");
    occ_test::record(occ_test::current_test() + ".attained", "1 - dt_stable omega_max / 2 where the bound is exact",
                     lone_slack, 1e-3, "relative");
    EXPECT_LE(lone_slack, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// 8. CalculiX: the same cantilever plate (0.2 x 0.04 x 0.004 m, nu = 0.3, 20 x 4 elements,
// clamped at x = 0, 10 N shared by the tip nodes, consistent with a uniform edge load) in ccx
// with S4 elements (*SHELL SECTION; ccx expands them to C3D8I bricks) against occusim's
// quasi-static tip deflection (fe::step with critical mass-proportional damping of the first
// mode, 40 of its time constants). Both are discretisations of the same plate
// problem at h = L/20, each O(1 %) from the converged plate deflection (the one-point BT
// element: constant curvature per element, error (h/L)^2-like ~0.3 %; C3D8I: incompatible modes,
// exact in pure bending, with a 3-D Poisson effect through the thickness of O(nu^2 t^2/L^2)):
// tolerance 3 %. The Timoshenko beam deflections with E (anticlastic curvature free) and with
// E / (1 - nu^2) (cylindrical bending) bound the plate result: checked too.
TEST(ShellCalculix, CantileverTipLoad) {
    if (!std::filesystem::exists("/usr/bin/ccx")) GTEST_SKIP() << "ccx (CalculiX) not installed";
    const double L = 0.2, b = 0.04, t = 0.004, E = 2.1e11, nu = 0.3, rho = 7850, P = 10;
    const int nx = 20, ny = 4;
    fe::FeModel m = plate(Formulation::Shell4, nx, ny, L, b, isolin(E, nu, rho), property(t, 3, 0.1));
    const int nn = (nx + 1) * (ny + 1);
    auto tip_share = [&](int j) { return (j == 0 || j == ny) ? 0.5 * P / ny : P / ny; };

    // --- ccx ---
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("occ_ccx_shell_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        std::ofstream in(dir / "cant.inp");
        in.precision(17);
        in << "*NODE, NSET=NALL\n";
        for (int n = 0; n < nn; ++n) in << n + 1 << ", " << m.x0[3 * n] << ", " << m.x0[3 * n + 1] << ", 0\n";
        in << "*ELEMENT, TYPE=S4, ELSET=EALL\n";
        for (int e = 0; e < m.blocks[0].count; ++e) {
            in << e + 1;
            for (int k = 0; k < 4; ++k) in << ", " << m.blocks[0].nodes[4 * e + k] + 1;
            in << "\n";
        }
        in << "*NSET, NSET=ROOT\n";
        for (int j = 0; j <= ny; ++j) in << j * (nx + 1) + 1 << "\n";
        in << "*NSET, NSET=TIP\n";
        for (int j = 0; j <= ny; ++j) in << j * (nx + 1) + nx + 1 << "\n";
        in << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << E << ", " << nu << "\n*DENSITY\n" << rho << "\n";
        in << "*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL\n" << t << "\n";
        in << "*BOUNDARY\nROOT, 1, 6\n*STEP\n*STATIC\n*CLOAD\n";
        for (int j = 0; j <= ny; ++j) in << j * (nx + 1) + nx + 1 << ", 3, " << tip_share(j) << "\n";
        in << "*NODE PRINT, NSET=TIP\nU\n*END STEP\n";
    }
    const std::string cmd = "cd '" + dir.string() + "' && /usr/bin/ccx -i cant > ccx.log 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "ccx failed; see " << (dir / "ccx.log");
    double ccx_w = 0;
    int ccx_n = 0;
    {
        std::ifstream dat(dir / "cant.dat");
        std::string line;
        bool in_block = false;
        while (std::getline(dat, line)) {
            if (line.find("displacements") != std::string::npos) {
                in_block = true;
                continue;
            }
            if (!in_block) continue;
            std::istringstream ls(line);
            int id;
            double ux, uy, uz;
            if (ls >> id >> ux >> uy >> uz) {
                ccx_w += uz;
                ++ccx_n;
            }
        }
    }
    ASSERT_EQ(ccx_n, ny + 1) << "could not read the tip displacements from " << (dir / "cant.dat");
    ccx_w /= ccx_n;
    std::filesystem::remove_all(dir);

    // --- occusim, dynamic relaxation ---
    fe::FeState st;
    fe::init(m, {}, st);
    std::vector<int> tip;
    for (int n = 0; n < nn; ++n) {
        if (m.x0[3 * n] < 1e-12) st.prescribed[n] = 1;
        if (m.x0[3 * n] > L - 1e-12) tip.push_back(n);
    }
    for (int j = 0; j <= ny; ++j) st.f_ext[3 * (j * (nx + 1) + nx) + 2] = tip_share(j);
    const double I = b * t * t * t / 12;
    const double f1 = 1.8751 * 1.8751 / (2 * M_PI * L * L) * std::sqrt(E / (1 - nu * nu) * I / (rho * b * t));
    const double dt = 0.9 * st.dt_stable, decay = 1 - 2 * (2 * M_PI * f1) * dt;   // critical damping of mode 1
    auto tip_w = [&]() {
        double w = 0;
        for (int n : tip) w += st.x[3 * n + 2] / tip.size();
        return w;
    };
    // 40 time constants of mode 1 (its transient decays below e^-40). What is left creeps with
    // the drilling rotations, which BT gives no stiffness: ~1e-4 of w over 0.5 s; checked below.
    const int steps = static_cast<int>(40 / (2 * M_PI * f1) / dt);
    double w_before = 0;
    for (int s = 0; s < steps; ++s) {
        fe::step(m, {}, st, dt);
        ASSERT_FALSE(st.failed) << st.failure;
        for (double& x : st.v) x *= decay;
        for (double& x : st.omega) x *= decay;
        if (s == steps * 9 / 10) w_before = tip_w();
    }
    const double occ_w = tip_w();
    EXPECT_LT(std::abs(occ_w - w_before), 1e-4 * std::abs(occ_w)) << "not quasi-static";
    // Timoshenko beam bounds: free anticlastic curvature (modulus E) above, the plate strip in
    // cylindrical bending (E / (1 - nu^2)) below; a plate of b/L = 0.2 lies between.
    const double G = E / (2 * (1 + nu)), shear = P * L / (fe::kShellShearFactor * G * b * t);
    const double w_beam = P * L * L * L / (3 * E * I) + shear;
    const double w_strip = P * L * L * L * (1 - nu * nu) / (3 * E * I) + shear;
    const double err = std::abs(occ_w - ccx_w) / std::abs(ccx_w);
    const double outside = std::max({0.0, w_strip - occ_w, occ_w - w_beam}) / w_beam;
    const std::string name = occ_test::current_test();
    occ_test::record(name, "tip deflection vs CalculiX S4", err, 0.03, "relative");
    occ_test::record(name, "tip deflection outside the Timoshenko strip/beam bounds", outside, 0.0, "relative");
    EXPECT_LT(err, 0.03) << "occusim " << occ_w << " m, ccx " << ccx_w << " m, beam " << w_beam << ", strip "
                         << w_strip;
    EXPECT_EQ(outside, 0.0);
}

}  // namespace
