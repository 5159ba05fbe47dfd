// Element stress for output (fe::element_stress, OUTPUT_FE ELEMENT_STRESS=ON): the stored
// stresses brought to the global frame and averaged over each element's points. Physics, not
// plumbing: each test compares with an analytic state (statics, closed-form hyperelastic
// stresses, plane-stress Hooke, pure shear and its plastic flow) with the tolerance argued next
// to it; the measured errors go to docs/verification.md.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fe/shell_mesh.hpp"
#include "fe/solid_util.hpp"
#include "solver/fe/elements.hpp"
#include "solver/fe/fe.hpp"
#include "fe/solid_util.hpp"
#include "solver/fe/material.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "support/verification.hpp"

namespace {

namespace fe = occ::solver::fe;
using occ::solver::FunctionXY;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using fe::Formulation;

const std::vector<FunctionXY> kNoFunctions;
using occ_test::solid::isolin;
using occ_test::solid::mooney_rivlin;
using occ_test::solid::Rng;
using occ_test::solid::mr_principal;
constexpr double kPi = 3.14159265358979323846;

fe::Material isopla(double E, double nu, double rho, double yield) {
    fe::Material m = isolin(E, nu, rho);
    m.name = "/test/isopla";
    m.kind = fe::MaterialKind::IsoPla;
    m.yield_stress = yield;
    return m;
}
fe::Property solid_property(Formulation f) {
    fe::Property p;
    p.name = "/test/solid8";
    p.full_integration = f == Formulation::Solid8Full;
    return p;
}
const char* name_of(Formulation f) {
    switch (f) {
        case Formulation::Solid8Reduced: return "Solid8Reduced";
        case Formulation::Solid8Full: return "Solid8Full";
        case Formulation::Tetra4: return "Tetra4";
        default: return fe::formulation_name(f);
    }
}

Mat3 tensor(const double* s) {
    Mat3 m;
    m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
    return m;
}
// Largest component difference relative to `scale`.
double diff(const double* s, const Mat3& ref, double scale) { return (tensor(s) - ref).cwiseAbs().maxCoeff() / scale; }

// Every element's output record of block 0.
std::vector<double> output(const fe::KernelContext& ctx, const std::vector<double>& x, const fe::BlockState& bs) {
    std::vector<double> out(static_cast<std::size_t>(fe::kStressValues * ctx.block.count));
    fe::element_stress(ctx, x.data(), bs, out.data());
    return out;
}


}  // namespace

// ------------------------------------------------------------------------------------------
// 1. A free bar of one-point (and eight-point) hexahedra along an oblique axis d, pulled by
// end loads F d and -F d shared equally by the four nodes of each end face (ramped over
// T = 1000 / omega_1, then held for 40 / omega_1), with mass-proportional damping
// alpha = 2 omega_1 (omega_1 = pi c / L, its first axial mode; every excited mode then decays at
// least like exp(-omega_1 t)). Statics alone fixes the answer: the Cauchy stress is uniaxial,
// sigma = F / A d d^T, with A the CURRENT section (5 % nominal strain: F / A0 is wrong by 3 % or
// more, which the test sees) -- for ISOLIN (global Jaumann stress) and MOONEY_RIVLIN (stored in
// the polar frame) alike. A uniform state is exact for these elements (equal face loads are its
// consistent loads, no hourglass). What is left: the damping's body force alpha rho v during the
// ramp makes the bar non-uniform by about alpha rho L^2 eps' / (8 sigma) = pi^2 / (4 omega_1 T),
// and the path-dependent parts (hypoelastic rate form, incremental hourglass forces) keep at most
// a fraction eps = 0.05 of it once the load is held: tolerance 0.05 pi^2 / (4 omega_1 T) = 1.2e-4
// on every component of every element. (Applied suddenly the residue is 5e-5..6e-4.) The step is
// the default 0.9 of the reported one: before the step became a frequency bound (theory-fe.md
// section 9) this one-element-thick bar, all of whose nodes lie on edges, diverged at 0.8.
struct BarCase {
    Formulation f;
    bool rubber;
};
class ElementStressBar : public ::testing::TestWithParam<BarCase> {};

TEST_P(ElementStressBar, UniaxialStressIsForceOverCurrentArea) {
    const auto [f, rubber] = GetParam();
    const int nx = 6;
    const double L = 0.12, h = 0.02;
    fe::BoxMesh m = fe::box_mesh(nx, 1, 1, {L, h, h});
    const Mat3 Q0 = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
    for (std::size_t i = 0; i < m.x.size(); i += 3) {
        const Vec3 p = Q0 * Vec3(m.x[i], m.x[i + 1], m.x[i + 2]);
        for (int k = 0; k < 3; ++k) m.x[i + static_cast<std::size_t>(k)] = p(k);
    }
    const Vec3 d = Q0 * Vec3::UnitX();
    const fe::Material mat = rubber ? mooney_rivlin(0.4e6, 0.1e6, 0.47, 1000) : isolin(1e6, 0.3, 1000);
    fe::FeModel model = fe::single_block_model(m.x, m.hexa, f, mat, solid_property(f));
    fe::FeState st;
    fe::init(model, kNoFunctions, st);
    const double F = 0.05 * mat.E * h * h;   // nominal strain about 5 %
    auto load = [&](double fraction) {
        for (int j = 0; j <= 1; ++j)
            for (int k = 0; k <= 1; ++k)
                for (int k3 = 0; k3 < 3; ++k3) {
                    const double fk = 0.25 * fraction * F * d(k3);
                    st.f_ext[3 * static_cast<std::size_t>(m.node(0, j, k)) + static_cast<std::size_t>(k3)] = -fk;
                    st.f_ext[3 * static_cast<std::size_t>(m.node(nx, j, k)) + static_cast<std::size_t>(k3)] = fk;
                }
    };
    const double omega1 = kPi * std::sqrt(mat.E / mat.density) / L;
    st.mass_damping = {2 * omega1};
    const double dt = 0.9 * st.dt_stable, ramp = 1000 / omega1, T = ramp + 40 / omega1;
    const int steps = static_cast<int>(std::ceil(T / dt));
    for (int s = 0; s < steps; ++s) {
        load(std::min(1.0, (s + 1) * dt / ramp));
        fe::step(model, kNoFunctions, st, dt);
    }
    ASSERT_FALSE(st.failed) << st.failure;

    // The current section: the end face (a parallelogram under the uniform stretch).
    auto node = [&](int i, int j, int k) {
        const auto n = static_cast<std::size_t>(m.node(i, j, k));
        return Vec3(st.x[3 * n], st.x[3 * n + 1], st.x[3 * n + 2]);
    };
    const double A = (node(nx, 1, 0) - node(nx, 0, 0)).cross(node(nx, 0, 1) - node(nx, 0, 0)).norm();
    const double sigma = F / A;
    std::vector<double> out(static_cast<std::size_t>(fe::kStressValues * model.blocks[0].count));
    fe::element_stress(model, kNoFunctions, st, 0, out);
    const Mat3 ref = sigma * d * d.transpose();
    double err = 0;
    for (int e = 0; e < model.blocks[0].count; ++e)
        err = std::max(err, diff(out.data() + fe::kStressValues * e, ref, sigma));
    const double area_change = std::abs(h * h / A - 1);
    const double tol = 0.05 * kPi * kPi / (4 * omega1 * ramp);   // the ramp's residue (header comment)
    const std::string t = occ_test::current_test();
    occ_test::record(t, "element stress vs F / A (current area), worst component", err, tol, "relative to F / A");
    EXPECT_LT(err, tol) << steps << " steps";
    EXPECT_GT(area_change, 0.01) << "the section hardly changed: F / A0 would pass too";
    // The von Mises stress of a uniaxial state is its magnitude.
    EXPECT_NEAR(fe::von_mises(out.data()), sigma, tol * sigma);
}

INSTANTIATE_TEST_SUITE_P(ElementStress, ElementStressBar,
                         ::testing::Values(BarCase{Formulation::Solid8Reduced, false},
                                           BarCase{Formulation::Solid8Full, false},
                                           BarCase{Formulation::Solid8Reduced, true},
                                           BarCase{Formulation::Solid8Full, true}),
                         [](const auto& p) {
                             return std::string(name_of(p.param.f)) + (p.param.rubber ? "_MooneyRivlin" : "_Isolin");
                         });

// ------------------------------------------------------------------------------------------
// 2. The frame of the stored stress, exercised: a distorted element (every solid formulation)
// is deformed homogeneously to F1 = Rz(0.6) diag(l1, l2, l2) along the path
// F(s) = Rz(0.6 s) (1 + s (diag - 1)) in 200 steps, then turned rigidly by 90 degrees about an
// oblique axis (R) in 500 steps. MOONEY_RIVLIN and FOAM store sigma^ = R_p^T sigma R_p in the
// polar frame of F = R_p U (here R_p = Rz(0.6), then R Rz(0.6)): the output must be the global
// tensor, Rz diag(s1, s2, s2) Rz^T with the principal stresses in closed form (MR: from the
// strain energy; FOAM: the curve's nominal stress at ln l_k times l_k / J), and after the
// rotation exactly R sigma1 R^T. Both are total-form materials on an exactly homogeneous F:
// round-off only, tolerance 1e-9 of |sigma| (the polar iteration converges to round-off).
// ISOLIN (Jaumann, stored global) has no closed form on this rotating path; its output must
// turn by R to 1e-10 (RotationTest's bound for the stored stress).
struct FrameCase {
    Formulation f;
    fe::MaterialKind kind;
};
class ElementStressFrame : public ::testing::TestWithParam<FrameCase> {};

TEST_P(ElementStressFrame, StretchedThenRotatedBlockGivesTheRotatedTensor) {
    const auto [f, kind] = GetParam();
    Rng rng;
    fe::BoxMesh m = fe::box_mesh(1, 1, 1, {1.0, 1.0, 1.0});
    for (double& c : m.x) c += 0.2 * rng();
    std::vector<std::int32_t> conn = f == Formulation::Tetra4 ? fe::hexa_to_tetra(m.hexa, m.x) : m.hexa;
    if (f == Formulation::Tetra4) conn.resize(4);
    const double A = 0.4e6, B = 0.1e6, nu = 0.48;
    const std::vector<FunctionXY> functions = {occ_test::solid::figure_b3_curve()};
    const fe::Material mat = kind == fe::MaterialKind::MooneyRivlin ? mooney_rivlin(A, B, nu, 1000)
                             : kind == fe::MaterialKind::Foam       ? occ_test::solid::figure_b3_foam()
                                                                    : isolin(1e7, 0.3, 1000);
    const double l1 = kind == fe::MaterialKind::Foam ? 0.6 : 1.25, l2 = kind == fe::MaterialKind::Foam ? 0.97 : 0.92;
    fe::FeModel model = fe::single_block_model(m.x, conn, f, mat, solid_property(f), functions);
    const fe::KernelContext ctx = fe::kernel_context(model, functions, 0);
    fe::BlockState bs;
    fe::init_block_state(ctx, model.x0.data(), bs);
    std::vector<double> x = model.x0, v(x.size());
    const double dt = 1e-4;
    auto move_to = [&](const Mat3& F) { return occ_test::solid::deform_element_to(model, ctx, bs, x, v, F, dt); };
    const Mat3 U = Eigen::Vector3d(l1, l2, l2).asDiagonal();
    for (int s = 1; s <= 200; ++s) {
        const double a = s / 200.0;
        const Mat3 Rs = Eigen::AngleAxisd(0.6 * a, Vec3::UnitZ()).toRotationMatrix();
        ASSERT_EQ(move_to(Rs * (Mat3::Identity() + a * (U - Mat3::Identity()))), -1);
    }
    const Mat3 R1 = Eigen::AngleAxisd(0.6, Vec3::UnitZ()).toRotationMatrix();
    const std::vector<double> o1 = output(ctx, x, bs);
    const Mat3 s1 = tensor(o1.data());
    const double scale = s1.norm();
    const std::string t = occ_test::current_test();
    if (kind != fe::MaterialKind::IsoLin) {
        std::array<double, 3> p{};
        if (kind == fe::MaterialKind::MooneyRivlin) {
            const auto mr = mr_principal(A, B, nu, l1, l2);
            p = {mr[0], mr[1], mr[1]};
        } else {
            const double J = l1 * l2 * l2;
            p = {functions[0](std::log(l1)) * l1 / J, functions[0](std::log(l2)) * l2 / J,
                 functions[0](std::log(l2)) * l2 / J};
        }
        const Mat3 ref = R1 * Vec3(p[0], p[1], p[2]).asDiagonal() * R1.transpose();
        const double err = (s1 - ref).norm() / ref.norm();
        // What the store holds is not that: the rotation back matters (R1 is 34 degrees).
        const double raw = (tensor(bs.stress.data()) - ref).norm() / ref.norm();
        occ_test::record(t, "global stress vs closed form, stretched", err, 1e-9, "relative");
        EXPECT_LT(err, 1e-9);
        EXPECT_GT(raw, 0.05);   // the stress the store holds differs by O(1)
    }
    const Vec3 axis = Vec3(2, -1, 1).normalized();
    for (int s = 1; s <= 500; ++s)
        ASSERT_EQ(move_to(Eigen::AngleAxisd(0.5 * kPi * s / 500, axis).toRotationMatrix() * R1 * U), -1);
    const Mat3 R = Eigen::AngleAxisd(0.5 * kPi, axis).toRotationMatrix();
    const std::vector<double> o2 = output(ctx, x, bs);
    const double err = (tensor(o2.data()) - R * s1 * R.transpose()).norm() / scale;
    const double tol = kind == fe::MaterialKind::IsoLin ? 1e-10 : 1e-9;
    occ_test::record(t, "global stress after 90 deg vs R sigma R^T", err, tol, "relative");
    EXPECT_LT(err, tol);
    EXPECT_GT(scale, 1e4);
    EXPECT_NEAR(fe::von_mises(o2.data()), fe::von_mises(o1.data()), 1e-9 * scale);   // an invariant
}

INSTANTIATE_TEST_SUITE_P(ElementStress, ElementStressFrame,
                         ::testing::Values(FrameCase{Formulation::Solid8Reduced, fe::MaterialKind::MooneyRivlin},
                                           FrameCase{Formulation::Solid8Full, fe::MaterialKind::MooneyRivlin},
                                           FrameCase{Formulation::Tetra4, fe::MaterialKind::MooneyRivlin},
                                           FrameCase{Formulation::Solid8Reduced, fe::MaterialKind::Foam},
                                           FrameCase{Formulation::Solid8Full, fe::MaterialKind::Foam},
                                           FrameCase{Formulation::Tetra4, fe::MaterialKind::Foam},
                                           FrameCase{Formulation::Solid8Reduced, fe::MaterialKind::IsoLin},
                                           FrameCase{Formulation::Solid8Full, fe::MaterialKind::IsoLin},
                                           FrameCase{Formulation::Tetra4, fe::MaterialKind::IsoLin}),
                         [](const auto& p) {
                             const char* k = p.param.kind == fe::MaterialKind::MooneyRivlin ? "_MooneyRivlin"
                                             : p.param.kind == fe::MaterialKind::Foam       ? "_Foam"
                                                                                            : "_Isolin";
                             return std::string(name_of(p.param.f)) + k;
                         });

// ------------------------------------------------------------------------------------------
// 3. Shells and membranes (stored in their co-rotational frame) on a distorted plate in the
// plane tilted 30 degrees about x (in-plane axes u = e_x, w = (0, cos 30, sin 30), normal
// n = u x w). (a) Uniaxial membrane tension along a = cos 20 u + sin 20 w, which is no element
// edge: the in-plane rate D = r (a a - nu b b) (b = n x a) gives plane-stress Hooke's
// sigma = E r dt a a (sigma_bb = 0 exactly), the same at the mean, the bottom and the top. (b)
// Pure bending of the shells (the BendingPatch field in the tilted plane: curvature rates a, b,
// c): mean 0, surfaces -+ t/2 (E' (k_uu + nu k_ww) u u + E' (k_ww + nu k_uu) w w + G k_uw (u w +
// w u)) dt, which the three Gauss layers' linear part gives exactly. One step with a strain
// increment of 1e-9 as MembranePatch: exact to O(1e-9); tolerance 1e-8 of the stress.
class ElementStressShell : public ::testing::TestWithParam<Formulation> {};

TEST_P(ElementStressShell, TiltedPlateGivesTheGlobalTensor) {
    using namespace occ_test::shell;
    const Formulation f = GetParam();
    const bool shell = f == Formulation::Shell4 || f == Formulation::Shell3;
    const double E = 2e11, nu = 0.3, th = 0.003, c30 = std::cos(kPi / 6), s30 = std::sin(kPi / 6);
    const Vec3 u = Vec3::UnitX(), w(0, c30, s30), nrm = u.cross(w);
    auto tilt = [&](double px, double py) -> std::array<double, 3> {
        const Vec3 p = px * u + py * w;
        return {p(0), p(1), p(2)};
    };
    fe::FeModel model = plate(f, 4, 3, 0.1, 0.08, ::isolin(E, nu, 7800), property(th), 0.25, tilt);
    const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
    const double dt = 1e-6, r = 1e-3;   // strain increment r dt = 1e-9
    const Vec3 a = std::cos(kPi / 9) * u + std::sin(kPi / 9) * w, b = nrm.cross(a);
    const Mat3 Lm = r * (a * a.transpose() - nu * b * b.transpose());
    const std::size_t nv = model.x0.size();
    std::vector<double> v(nv), x(nv), omega(nv, 0.0);
    for (std::size_t i = 0; i < nv; i += 3) {
        const Vec3 p(model.x0[i], model.x0[i + 1], model.x0[i + 2]);
        const Vec3 vi = Lm * p;
        for (int k = 0; k < 3; ++k) {
            v[i + static_cast<std::size_t>(k)] = vi(k);
            x[i + static_cast<std::size_t>(k)] = p(k) + 0.5 * dt * vi(k);   // mid-step geometry = x0
        }
    }
    fe::BlockState bs;
    fe::init_block_state(ctx, model.x0.data(), bs);
    ASSERT_EQ(evaluate(model, bs, x, v, shell ? &omega : nullptr, dt), -1);
    const double sigma = E * r * dt;
    const Mat3 ref = sigma * a * a.transpose();
    std::vector<double> out = output(ctx, x, bs);
    double err = 0;
    for (int e = 0; e < model.blocks[0].count; ++e)
        for (int part = 0; part < 3; ++part)
            err = std::max(err, diff(out.data() + fe::kStressValues * e + 6 * part, ref, sigma));
    const std::string t = occ_test::current_test();
    occ_test::record(t, "membrane tension: global tensor (mean, bottom, top)", err, 1e-8, "relative");
    EXPECT_LT(err, 1e-8);
    EXPECT_NEAR(fe::von_mises(out.data()), sigma, 1e-8 * sigma);
    if (!shell) return;

    // (b) pure bending in the tilted plane, on parallelograms (skewed, graded): there the BT centre
    // shear of the Kirchhoff field vanishes (BendingPatch), so the layers hold bending alone
    auto skew = [&](double px, double py) { return tilt(0.1 * std::pow(px / 0.1, 1.3) + 0.4 * py, py); };
    model = plate(f, 4, 3, 0.1, 0.08, ::isolin(E, nu, 7800), property(th), 0.0, skew);
    const fe::KernelContext bctx = fe::kernel_context(model, kNoFunctions, 0);
    const double ka = 2e-2, kb = -1e-2, kc = 1.5e-2;
    for (std::size_t i = 0; i < nv; i += 3) {
        const Vec3 p(model.x0[i], model.x0[i + 1], model.x0[i + 2]);
        const double pu = p.dot(u), pw = p.dot(w);
        const Vec3 om = -(kb * pw + 0.5 * kc * pu) * u + (ka * pu + 0.5 * kc * pw) * w;
        const Vec3 vi = -0.5 * (ka * pu * pu + kc * pu * pw + kb * pw * pw) * nrm;
        for (int k = 0; k < 3; ++k) {
            omega[i + static_cast<std::size_t>(k)] = om(k);
            v[i + static_cast<std::size_t>(k)] = vi(k);
            x[i + static_cast<std::size_t>(k)] = p(k) + 0.5 * dt * vi(k);
        }
    }
    fe::BlockState bb;
    fe::init_block_state(bctx, model.x0.data(), bb);
    ASSERT_EQ(evaluate(model, bb, x, v, &omega, dt), -1);
    const double Ep = E / (1 - nu * nu), G = E / (2 * (1 + nu)), z = 0.5 * th;
    const Mat3 uu = u * u.transpose(), ww = w * w.transpose(), uw = u * w.transpose() + w * u.transpose();
    const Mat3 top = z * dt * (Ep * (ka + nu * kb) * uu + Ep * (kb + nu * ka) * ww + G * kc * uw);
    const double bscale = top.cwiseAbs().maxCoeff();
    out = output(bctx, x, bb);
    double berr = 0;
    for (int e = 0; e < model.blocks[0].count; ++e) {
        const double* o = out.data() + fe::kStressValues * e;
        berr = std::max({berr, diff(o, Mat3::Zero(), bscale), diff(o + 6, -top, bscale), diff(o + 12, top, bscale)});
    }
    occ_test::record(t, "pure bending: surface stresses (global)", berr, 1e-8, "relative");
    EXPECT_LT(berr, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(ElementStress, ElementStressShell,
                         ::testing::Values(Formulation::Shell4, Formulation::Shell3, Formulation::Membrane4,
                                           Formulation::Membrane3),
                         [](const auto& p) { return std::string(fe::formulation_name(p.param)); });

// A truss along an oblique axis n, stretched by one increment: sigma = E e n n^T.
TEST(ElementStress, TrussAxialStressInTheGlobalFrame) {
    using namespace occ_test::shell;
    const Vec3 n = Vec3(1, 2, -2) / 3.0;
    fe::FeModel model = truss_chain(3, 0.3, {n(0), n(1), n(2)}, ::isolin(2e11, 0.3, 7800), 1e-4);
    const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
    const double dt = 1e-6, r = 1e-3;
    std::vector<double> v(model.x0.size()), x(model.x0.size());
    for (std::size_t i = 0; i < model.x0.size(); i += 3) {
        const Vec3 vi = r * n * n.dot(Vec3(model.x0[i], model.x0[i + 1], model.x0[i + 2]));   // v = r (n.x) n
        for (int k = 0; k < 3; ++k) {
            v[i + static_cast<std::size_t>(k)] = vi(k);
            x[i + static_cast<std::size_t>(k)] = model.x0[i + static_cast<std::size_t>(k)] + 0.5 * dt * vi(k);
        }
    }
    fe::BlockState bs;
    fe::init_block_state(ctx, model.x0.data(), bs);
    ASSERT_EQ(evaluate(model, bs, x, v, nullptr, dt), -1);
    const double sigma = 2e11 * r * dt;
    const std::vector<double> out = output(ctx, x, bs);
    double err = 0;
    for (int e = 0; e < 3; ++e) err = std::max(err, diff(out.data() + fe::kStressValues * e, sigma * n * n.transpose(), sigma));
    occ_test::record(occ_test::current_test(), "axial stress as global tensor", err, 1e-8, "relative");
    EXPECT_LT(err, 1e-8);
}

// ------------------------------------------------------------------------------------------
// 4. Von Mises of pure shear is sqrt(3) tau. (a) The formula on pure shear tau turned to an
// arbitrary frame (its invariants do not change): round-off, 1e-12. (b) Elements in pure shear,
// v = L x with L = g (e_x e_y + e_y e_x) symmetric (no spin), the velocities such that the mid-
// step geometry's gradient is exactly L; ISOLIN: sigma_xy = tau = 2 G g t, every other
// component 0, von Mises sqrt(3) tau. ISOPLA (perfect plasticity, YIELD_STRESS sy) driven to a
// shear 3 times the yield strain: the stress sits on the yield surface, tau = sy / sqrt(3)
// (radial return, exact), von Mises = sy, and the mean equivalent plastic strain output is
// (2 / sqrt 3) (g t - tau / 2G) (the flow direction never changes: the increments add exactly).
// Round-off over 300 steps: tolerance 1e-9 relative.
TEST(ElementStress, VonMisesOfPureShearIsSqrt3Tau) {
    const double tau = 1.7e6;
    const Mat3 Rq = Eigen::AngleAxisd(1.1, Vec3(0.3, -1, 2).normalized()).toRotationMatrix();
    Mat3 S = Mat3::Zero();
    S(0, 1) = S(1, 0) = tau;
    const Mat3 Sr = Rq * S * Rq.transpose();
    const double sv[6] = {Sr(0, 0), Sr(1, 1), Sr(2, 2), Sr(0, 1), Sr(1, 2), Sr(2, 0)};
    const double err0 = std::abs(fe::von_mises(sv) / (std::sqrt(3.0) * tau) - 1);
    occ_test::record(occ_test::current_test(), "formula on a turned pure shear", err0, 1e-12, "relative");
    EXPECT_LT(err0, 1e-12);

    for (Formulation f : {Formulation::Solid8Reduced, Formulation::Solid8Full, Formulation::Tetra4}) {
        for (bool plastic : {false, true}) {
            Rng rng;
            fe::BoxMesh m = fe::box_mesh(1, 1, 1, {0.01, 0.01, 0.01});
            for (double& c : m.x) c += 0.001 * rng();
            std::vector<std::int32_t> conn = f == Formulation::Tetra4 ? fe::hexa_to_tetra(m.hexa, m.x) : m.hexa;
            const double E = 2e11, nu = 0.3, G = E / (2 * (1 + nu)), sy = 250e6;
            const fe::Material mat = plastic ? isopla(E, nu, 7800, sy) : isolin(E, nu, 7800);
            fe::FeModel model = fe::single_block_model(m.x, conn, f, mat, solid_property(f));
            const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
            fe::BlockState bs;
            fe::init_block_state(ctx, model.x0.data(), bs);
            const double dt = 1e-6, eps_y = sy / std::sqrt(3.0) / (2 * G);   // tensor shear strain at yield
            const int steps = 300;
            const double g = (plastic ? 3 * eps_y : 0.5 * eps_y) / (steps * dt);
            Mat3 L = Mat3::Zero();
            L(0, 1) = L(1, 0) = g;
            // v = L x_mid with x_mid = x + dt/2 v: v = (1 - dt/2 L)^-1 L x
            const Mat3 K = (Mat3::Identity() - 0.5 * dt * L).inverse() * L;
            std::vector<double> x = model.x0, v(x.size());
            for (int s = 0; s < steps; ++s) {
                for (std::size_t i = 0; i < x.size(); i += 3) {
                    const Vec3 vi = K * Vec3(x[i], x[i + 1], x[i + 2]);
                    for (int k = 0; k < 3; ++k) v[i + static_cast<std::size_t>(k)] = vi(k);
                }
                for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt * v[i];
                for (int e = 0; e < ctx.block.count; e += fe::kBatch)
                    ASSERT_EQ(fe::element_forces(ctx, e, std::min(e + fe::kBatch, ctx.block.count), x.data(),
                                                 v.data(), dt, bs).inverted, -1);
            }
            const double shear = g * steps * dt;   // integrated D_xy
            const double t_ref = plastic ? sy / std::sqrt(3.0) : 2 * G * shear;
            const double ep_ref = plastic ? 2 / std::sqrt(3.0) * (shear - t_ref / (2 * G)) : 0;
            Mat3 ref = Mat3::Zero();
            ref(0, 1) = ref(1, 0) = t_ref;
            const std::vector<double> out = output(ctx, x, bs);
            double err = 0, vm_err = 0, ep_err = 0;
            for (int e = 0; e < ctx.block.count; ++e) {
                const double* o = out.data() + fe::kStressValues * e;
                err = std::max(err, diff(o, ref, t_ref));
                vm_err = std::max(vm_err, std::abs(fe::von_mises(o) / (std::sqrt(3.0) * t_ref) - 1));
                ep_err = std::max(ep_err, plastic ? std::abs(o[18] / ep_ref - 1) : std::abs(o[18]));
            }
            const std::string what = std::string(name_of(f)) + (plastic ? " ISOPLA" : " ISOLIN");
            occ_test::record(occ_test::current_test(), what + ": von Mises vs sqrt(3) tau", vm_err, 1e-9, "relative");
            EXPECT_LT(err, 1e-9) << what;
            EXPECT_LT(vm_err, 1e-9) << what;
            if (plastic) {
                occ_test::record(occ_test::current_test(), what + ": equivalent plastic strain", ep_err, 1e-9,
                                 "relative");
                EXPECT_GT(ep_ref, 1e-3) << what;
            }
            EXPECT_LT(ep_err, 1e-9) << what;
        }
    }
}

// Rigid and NULL parts carry no stress: zeros (the compiler refuses them in ELEMENT_STRESS).
TEST(ElementStress, RigidPartGivesZeros) {
    fe::BoxMesh m = fe::box_mesh(2, 1, 1, {0.2, 0.1, 0.1});
    fe::Material mat = isolin(1e9, 0.3, 1000);
    mat.rigid = true;
    fe::FeModel model = fe::single_block_model(m.x, m.hexa, Formulation::Solid8Reduced, mat,
                                               solid_property(Formulation::Solid8Reduced));
    fe::FeState st;
    fe::init(model, kNoFunctions, st);
    std::vector<double> out(2 * fe::kStressValues, 1.0);
    fe::element_stress(model, kNoFunctions, st, 0, out);
    for (double o : out) EXPECT_EQ(o, 0.0);
    std::vector<double> small(fe::kStressValues);
    EXPECT_THROW(fe::element_stress(model, kNoFunctions, st, 0, small), std::invalid_argument);
}
