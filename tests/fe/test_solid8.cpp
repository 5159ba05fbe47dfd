// Solid element kernels (solver/fe/solid8.cpp): the one-point hexahedron with FB hourglass
// control, the selective-reduced eight-point hexahedron and the constant-strain tetrahedron.
// Each test has an analytic or independent reference (a 2x2x2 Gauss integration written here,
// closed forms, CalculiX) and a tolerance argued next to it; measured errors are recorded for
// docs/verification.md.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "solver/fe/elements.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/material.hpp"
#include "fe/power_iteration.hpp"
#include "fe/solid_util.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "support/verification.hpp"

namespace fe = occ::solver::fe;
using occ::solver::FunctionXY;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

namespace {

const std::vector<FunctionXY> kNoFunctions;
using occ_test::solid::isolin;
using occ_test::solid::mooney_rivlin;
using occ_test::solid::Rng;
using occ_test::solid::mr_principal;
constexpr double kPi = 3.14159265358979323846;


fe::Property solid_property(bool full, double hourglass = 0.1) {
    fe::Property p;
    p.name = "/test/solid8";
    p.full_integration = full;
    p.hourglass = hourglass;
    return p;
}

const char* name_of(fe::Formulation f) {
    switch (f) {
        case fe::Formulation::Solid8Reduced: return "Solid8Reduced";
        case fe::Formulation::Solid8Full: return "Solid8Full";
        case fe::Formulation::Tetra4: return "Tetra4";
        default: return "?";
    }
}

// Hooke's law sigma = lambda tr(D) 1 + 2 mu D for a 3x3 D.
Mat3 hooke(double E, double nu, const Mat3& eps) {
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    return lambda * eps.trace() * Mat3::Identity() + 2 * mu * eps;
}
Mat3 from_voigt(const double* s) {
    Mat3 m;
    m << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
    return m;
}

// Independent reference: volume and mean gradient of a trilinear hexahedron by 2x2x2 Gauss
// quadrature of the standard shape functions (exact: det J is of degree 2 per direction).
double gauss_hex_volume(const double* xe, double* B = nullptr, double* min_det = nullptr) {
    static const int s[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const double g = 1 / std::sqrt(3.0);
    double V = 0;
    if (B) std::fill(B, B + 24, 0.0);
    for (int p = 0; p < 8; ++p) {
        const double xi[3] = {s[p][0] * g, s[p][1] * g, s[p][2] * g};
        double dN[8][3];
        for (int I = 0; I < 8; ++I)
            for (int a = 0; a < 3; ++a) {
                double v = 0.125 * s[I][a];
                for (int b = 0; b < 3; ++b)
                    if (b != a) v *= 1 + s[I][b] * xi[b];
                dN[I][a] = v;
            }
        Mat3 J = Mat3::Zero();
        for (int I = 0; I < 8; ++I)
            for (int i = 0; i < 3; ++i)
                for (int a = 0; a < 3; ++a) J(i, a) += xe[3 * I + i] * dN[I][a];
        const double w = J.determinant();
        V += w;
        if (min_det) *min_det = p == 0 ? w : std::min(*min_det, w);
        if (B) {
            const Mat3 Jit = J.inverse().transpose();
            for (int I = 0; I < 8; ++I) {
                const Vec3 gx = Jit * Vec3(dN[I][0], dN[I][1], dN[I][2]);
                for (int i = 0; i < 3; ++i) B[3 * I + i] += w * gx(i);
            }
        }
    }
    return V;
}

// Test fixture data: one model, its state and the kernel context of block 0.
struct FeRun {
    fe::FeModel model;
    fe::FeState st;
    explicit FeRun(fe::FeModel m) : model(std::move(m)) { fe::init(model, kNoFunctions, st); }
    void step(double dt) { fe::step(model, kNoFunctions, st, dt); }
    const fe::BlockState& block() const { return st.blocks[0]; }
};

// A distorted mesh: every node of a regular nx x ny x nz box moved by up to `amp` of the
// element size in each direction (warped faces, no two faces parallel).
fe::BoxMesh distorted_box(int n, double amp, Rng& rng) {
    fe::BoxMesh m = fe::box_mesh(n, n, n, {1.0, 1.0, 1.0});
    const double h = 1.0 / n;
    for (double& c : m.x) c += amp * h * rng();
    return m;
}

std::vector<std::int32_t> connectivity(const fe::BoxMesh& m, fe::Formulation f) {
    return f == fe::Formulation::Tetra4 ? fe::hexa_to_tetra(m.hexa, m.x) : m.hexa;
}

}  // namespace

// ------------------------------------------------------------------------------------------
// 0. Geometry: the exact volume and FB's B_iI = dV/dx_iI against the independent Gauss
// integration. Both are exact for the trilinear map, so they agree to round-off (1e-12
// relative); B is read from the nodal forces of a hydrostatic stress p (f_I = p B_I).
TEST(Solid8, VolumeAndGradientMatchGaussIntegration) {
    Rng rng;
    const fe::BoxMesh m = distorted_box(1, 0.25, rng);
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full}) {
        fe::FeModel model = fe::single_block_model(m.x, m.hexa, f, isolin(1e9, 0.3, 1000),
                                                   solid_property(f == fe::Formulation::Solid8Full));
        const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
        fe::BlockState bs;
        fe::init_block_state(ctx, model.x0.data(), bs);
        double xe[24], Bref[24];
        for (int I = 0; I < 8; ++I)
            for (int i = 0; i < 3; ++i) xe[3 * I + i] = model.x0[3 * static_cast<size_t>(m.hexa[I]) + i];
        const double Vref = gauss_hex_volume(xe, Bref);
        const double V = fe::element_volume(ctx, 0, model.x0.data());
        const double p = 1e6;
        for (size_t k = 0; k < bs.stress.size(); ++k) bs.stress[k] = (k % 6) < 3 ? p : 0.0;
        std::vector<double> v(model.x0.size(), 0.0);
        fe::element_forces(ctx, 0, 1, model.x0.data(), v.data(), 0.0, bs);
        double err = 0, scale = 0;
        for (int k = 0; k < 24; ++k) {
            err = std::max(err, std::fabs(bs.force[static_cast<size_t>(k)] - p * Bref[k]));
            scale = std::max(scale, std::fabs(p * Bref[k]));
        }
        const std::string t = occ_test::current_test() + "." + name_of(f);
        occ_test::record(t, "volume error", std::fabs(V - Vref) / Vref, 1e-12, "relative");
        occ_test::record(t, "B = dV/dx error", err / scale, 1e-12, "relative");
        EXPECT_NEAR(V, Vref, 1e-12 * Vref);
        EXPECT_LT(err, 1e-12 * scale);
    }
}

// ------------------------------------------------------------------------------------------
// 1. Patch test: a distorted 2x2x2 patch (all 27 nodes moved up to 12 % of the element size)
// with the linear velocity field v = L x0 on the 26 boundary nodes, the centre node free with
// the same initial velocity. A linear field is represented exactly by every formulation, so:
// the stress is uniform and, after one step, equal to C : sym(L') dt with L' = L (1 + dt/2 L)^-1
// (the kernel's velocity gradient at the mid-step geometry x0 + dt/2 L x0) to round-off; the
// centre node's force is zero to round-off, so it stays on the linear field; FB's gamma vectors
// are orthogonal to linear fields, so no hourglass force or energy appears.
// Round-off bound: 1e-10 relative (a few hundred operations on numbers of order 1).
class PatchTest : public ::testing::TestWithParam<fe::Formulation> {};

TEST_P(PatchTest, LinearFieldGivesUniformStressAndNoInteriorForce) {
    const fe::Formulation f = GetParam();
    Rng rng;
    const fe::BoxMesh m = distorted_box(2, 0.12, rng);
    const double E = 1e9, nu = 0.3;
    FeRun run(fe::single_block_model(m.x, connectivity(m, f), f, isolin(E, nu, 1000),
                                   solid_property(f == fe::Formulation::Solid8Full)));
    const int centre = m.node(1, 1, 1);
    Mat3 L;
    L << 1.0, 0.3, -0.2, 0.1, -0.5, 0.4, 0.25, -0.15, 0.7;
    L *= 10.0;   // 1/s
    for (int i = 0; i < run.model.node_count(); ++i) {
        const Vec3 x0(run.model.x0[3 * i], run.model.x0[3 * i + 1], run.model.x0[3 * i + 2]);
        const Vec3 v = L * x0;
        for (int k = 0; k < 3; ++k) run.st.v[3 * i + k] = v(k);
        run.st.prescribed[i] = i != centre;
    }
    const double dt = 0.5 * run.st.dt_stable;
    run.step(dt);
    const Mat3 Lp = L * (Mat3::Identity() + 0.5 * dt * L).inverse();
    const Mat3 ref = hooke(E, nu, 0.5 * (Lp + Lp.transpose()) * dt);
    const double sref = ref.norm();
    double err1 = 0;
    for (size_t q = 0; q < run.block().stress.size() / 6; ++q)
        err1 = std::max(err1, (from_voigt(run.block().stress.data() + 6 * q) - ref).norm() / sref);
    // More steps: the stress stays uniform, the centre stays on the field, no hourglass.
    const int steps = 200;
    for (int n = 1; n < steps; ++n) run.step(dt);
    const fe::BlockState& bs = run.block();
    const Mat3 s0 = from_voigt(bs.stress.data());
    double spread = 0;
    for (size_t q = 0; q < bs.stress.size() / 6; ++q)
        spread = std::max(spread, (from_voigt(bs.stress.data() + 6 * q) - s0).norm());
    spread /= s0.norm();
    const double h = 0.5;
    const double fscale = s0.norm() * h * h;   // a stress times an element face
    const Vec3 fc(run.st.f_int[3 * centre], run.st.f_int[3 * centre + 1], run.st.f_int[3 * centre + 2]);
    const Vec3 x0c(run.model.x0[3 * centre], run.model.x0[3 * centre + 1], run.model.x0[3 * centre + 2]);
    const Vec3 xc(run.st.x[3 * centre], run.st.x[3 * centre + 1], run.st.x[3 * centre + 2]);
    const double drift = (xc - (x0c + run.st.time * (L * x0c))).norm() / ((L * x0c).norm() * run.st.time);
    double ehg = 0, eint = 0;
    for (double e : bs.hourglass_energy) ehg += std::fabs(e);
    for (double e : bs.internal_energy) eint += e;
    const std::string t = occ_test::current_test();
    occ_test::record(t, "one-step stress error", err1, 1e-10, "relative");
    occ_test::record(t, "stress spread over the patch", spread, 1e-10, "relative");
    occ_test::record(t, "centre node force", fc.norm() / fscale, 1e-10, "relative to stress x face");
    occ_test::record(t, "centre node drift off the linear field", drift, 1e-10, "relative");
    occ_test::record(t, "hourglass / internal energy", ehg / eint, 1e-12, "ratio");
    EXPECT_LT(err1, 1e-10);
    EXPECT_LT(spread, 1e-10);
    EXPECT_LT(fc.norm(), 1e-10 * fscale);
    EXPECT_LT(drift, 1e-10);
    EXPECT_LT(ehg, 1e-12 * eint);
    EXPECT_GT(eint, 0);
}

INSTANTIATE_TEST_SUITE_P(Solid8, PatchTest,
                         ::testing::Values(fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full,
                                           fe::Formulation::Tetra4),
                         [](const auto& p) { return std::string(name_of(p.param)); });

// ------------------------------------------------------------------------------------------
// 2. Objectivity: a pre-stressed, distorted element turned rigidly by 90 degrees about an
// oblique axis in 1000 steps (nodes placed exactly on the rotated positions, v = dx / dt).
// The rate of deformation at the mid-step geometry of a rigid motion is exactly zero and the
// Cayley rotation of the spin is exactly the step's rotation, so the stress must come out as
// R sigma0 R^T and the nodal forces as R f0 to round-off accumulated over 1000 steps (1e-10);
// no internal or hourglass energy may appear.
class RotationTest : public ::testing::TestWithParam<fe::Formulation> {};

TEST_P(RotationTest, PrestressRotatesObjectively) {
    const fe::Formulation f = GetParam();
    Rng rng;
    const fe::BoxMesh m = distorted_box(1, 0.2, rng);
    std::vector<std::int32_t> conn = connectivity(m, f);
    if (f == fe::Formulation::Tetra4) conn.resize(4);
    fe::FeModel model =
        fe::single_block_model(m.x, conn, f, isolin(1e9, 0.3, 1000), solid_property(f == fe::Formulation::Solid8Full));
    const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
    fe::BlockState bs;
    fe::init_block_state(ctx, model.x0.data(), bs);
    const double s0[6] = {1e6, -3e5, 2e5, 4e5, -1e5, 2.5e5};
    for (size_t q = 0; q < bs.stress.size() / 6; ++q)
        for (int k = 0; k < 6; ++k) bs.stress[6 * q + k] = s0[k];
    const int n = model.node_count();
    std::vector<double> x = model.x0, xn(x.size()), v(x.size(), 0.0);
    fe::element_forces(ctx, 0, 1, x.data(), v.data(), 0.0, bs);
    const std::vector<double> f0 = bs.force;
    const Vec3 axis = Vec3(1, 2, 3).normalized();
    const Vec3 c(0.5, 0.5, 0.5);
    const int steps = 1000;
    const double dt = 1e-4;
    for (int s = 1; s <= steps; ++s) {
        const Mat3 R = Eigen::AngleAxisd(0.5 * kPi * s / steps, axis).toRotationMatrix();
        for (int i = 0; i < n; ++i) {
            const Vec3 p = c + R * (Vec3(model.x0[3 * i], model.x0[3 * i + 1], model.x0[3 * i + 2]) - c);
            for (int k = 0; k < 3; ++k) {
                xn[3 * i + k] = p(k);
                v[3 * i + k] = (p(k) - x[3 * i + k]) / dt;
            }
        }
        x = xn;
        ASSERT_EQ(fe::element_forces(ctx, 0, 1, x.data(), v.data(), dt, bs).inverted, -1);
    }
    const Mat3 R = Eigen::AngleAxisd(0.5 * kPi, axis).toRotationMatrix();
    const Mat3 ref = R * from_voigt(s0) * R.transpose();
    double serr = 0;
    for (size_t q = 0; q < bs.stress.size() / 6; ++q)
        serr = std::max(serr, (from_voigt(bs.stress.data() + 6 * q) - ref).norm() / ref.norm());
    double ferr = 0, fmax = 0;
    for (size_t I = 0; I < f0.size() / 3; ++I) {
        const Vec3 fr = R * Vec3(f0[3 * I], f0[3 * I + 1], f0[3 * I + 2]);
        ferr = std::max(ferr, (Vec3(bs.force[3 * I], bs.force[3 * I + 1], bs.force[3 * I + 2]) - fr).norm());
        fmax = std::max(fmax, fr.norm());
    }
    const double V = fe::element_volume(ctx, 0, model.x0.data());
    const double escale = from_voigt(s0).norm() * V;   // the stress times the volume: energy scale
    const std::string t = occ_test::current_test();
    occ_test::record(t, "stress error after 90 deg", serr, 1e-10, "relative");
    occ_test::record(t, "nodal force error after 90 deg", ferr / fmax, 1e-10, "relative");
    occ_test::record(t, "spurious internal energy", std::fabs(bs.internal_energy[0]) / escale, 1e-10,
                     "relative to |s| V");
    EXPECT_LT(serr, 1e-10);
    EXPECT_LT(ferr, 1e-10 * fmax);
    EXPECT_LT(std::fabs(bs.internal_energy[0]), 1e-10 * escale);
    EXPECT_LT(std::fabs(bs.hourglass_energy[0]), 1e-10 * escale);
}

INSTANTIATE_TEST_SUITE_P(Solid8, RotationTest,
                         ::testing::Values(fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full,
                                           fe::Formulation::Tetra4),
                         [](const auto& p) { return std::string(name_of(p.param)); });

// ------------------------------------------------------------------------------------------
// 5. Hourglass: a unit-cube element (side h) given the xi1 xi2 hourglass mode in z,
// u_I = a Lambda_12,I e_z (no mean strain: the stress stays zero). FB stiffness control with
// k = kappa M B_iI B_iI / (8 V) = (3/16) kappa M h for the cube gives q = 8 a, the force
// f_I = 8 k a Lambda_12,I e_z and the energy 32 k a^2 exactly; the element's geometry changes
// by a / h = 1e-6, which bounds the error (tolerance 1e-5). Rigid translation and rotation
// (prescribed exactly) must produce no hourglass force or energy (round-off, 1e-12). Freely
// vibrating in the mode, kinetic + hourglass energy is conserved (central difference: to
// O((w dt)^2)) and the period is 2 pi / w with w^2 = 8 k / m_node (to (w dt)^2 / 24).
TEST(Solid8, HourglassModeResistanceAndEnergy) {
    const double h = 0.1, E = 1e7, nu = 0.3, rho = 1000, kappa = 0.1;
    const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    const double k = 3.0 / 16.0 * kappa * M * h;
    const fe::BoxMesh m = fe::box_mesh(1, 1, 1, {h, h, h});
    // Lambda_12 at the element's nodes 1..8, written by global node index (the box numbers
    // its nodes lexicographically, not in the element's order)
    int Lam12[8];
    {
        const int local[8] = {1, -1, 1, -1, 1, -1, 1, -1};
        for (int I = 0; I < 8; ++I) Lam12[m.hexa[I]] = local[I];
    }
    const std::string t = occ_test::current_test();
    {   // prescribed hourglass displacement
        FeRun run(fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Reduced, isolin(E, nu, rho),
                                         solid_property(false, kappa)));
        const double a = 1e-6 * h;
        const int steps = 100;
        const double dt = 0.5 * run.st.dt_stable;
        for (int i = 0; i < 8; ++i) {
            run.st.prescribed[i] = 1;
            run.st.v[3 * i + 2] = Lam12[i] * a / (steps * dt);
        }
        for (int s = 0; s < steps; ++s) run.step(dt);
        double ferr = 0;
        for (int i = 0; i < 8; ++i) ferr = std::max(ferr, std::fabs(run.st.f_int[3 * i + 2] - 8 * k * a * Lam12[i]));
        const double eref = 32 * k * a * a;
        const double eerr = std::fabs(run.block().hourglass_energy[0] - eref) / eref;
        double smax = 0;
        for (double s : run.block().stress) smax = std::max(smax, std::fabs(s));
        occ_test::record(t, "hourglass force error", ferr / (8 * k * a), 1e-5, "relative");
        occ_test::record(t, "hourglass energy error", eerr, 1e-5, "relative");
        occ_test::record(t, "stress from the hourglass mode", smax / (M * a / h), 1e-5, "relative to M a / h");
        EXPECT_LT(ferr, 1e-5 * 8 * k * a);
        EXPECT_LT(eerr, 1e-5);
        EXPECT_LT(smax, 1e-5 * M * a / h);
    }
    {   // rigid motion: translation plus rotation, positions exact
        fe::FeModel model = fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Reduced, isolin(E, nu, rho),
                                                   solid_property(false, kappa));
        const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
        fe::BlockState bs;
        fe::init_block_state(ctx, model.x0.data(), bs);
        std::vector<double> x = model.x0, v(x.size());
        const Vec3 axis = Vec3(-1, 0.5, 2).normalized();
        const int steps = 500;
        const double dt = 1e-5;
        for (int s = 1; s <= steps; ++s) {
            const Mat3 R = Eigen::AngleAxisd(1.0 * s / steps, axis).toRotationMatrix();
            for (int i = 0; i < 8; ++i) {
                const Vec3 p = Vec3(0.3, -0.2, 0.1) * s / steps +
                               R * Vec3(model.x0[3 * i], model.x0[3 * i + 1], model.x0[3 * i + 2]);
                for (int kk = 0; kk < 3; ++kk) {
                    v[3 * i + kk] = (p(kk) - x[3 * i + kk]) / dt;
                    x[3 * i + kk] = p(kk);
                }
            }
            fe::element_forces(ctx, 0, 1, x.data(), v.data(), dt, bs);
        }
        double Qmax = 0, fmax = 0;
        for (int kk = 0; kk < 12; ++kk) Qmax = std::max(Qmax, std::fabs(bs.element_state[static_cast<size_t>(kk)]));
        for (double fv : bs.force) fmax = std::max(fmax, std::fabs(fv));
        const double fscale = M * h * h;   // the force of a unit strain on a face
        occ_test::record(t, "rigid-motion hourglass force", fmax / fscale, 1e-12, "relative to M h^2");
        EXPECT_LT(fmax, 1e-12 * fscale);
        EXPECT_LT(Qmax, 1e-12 * fscale);
        EXPECT_LT(std::fabs(bs.hourglass_energy[0]), 1e-12 * fscale * h);
    }
    {   // free vibration in the mode: bounded, energy conserved, period from k
        FeRun run(fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Reduced, isolin(E, nu, rho),
                                         solid_property(false, kappa)));
        const double v0 = 1e-4;
        for (int i = 0; i < 8; ++i) run.st.v[3 * i + 2] = v0 * Lam12[i];
        const double mnode = rho * h * h * h / 8;
        const double w = std::sqrt(8 * k / mnode);
        const double dt = 0.1 * run.st.dt_stable;
        const double e0 = 0.5 * 8 * mnode * v0 * v0;
        double emax = 0, emin = 1e300;
        std::vector<double> up;   // upward zero crossings of node 0's z velocity... of its displacement
        double zprev = 0;
        while (run.st.time < 6 * 2 * kPi / w) {
            run.step(dt);
            const fe::FeEnergies en = fe::energies(run.model, run.st);
            const double etot = en.kinetic + en.hourglass + en.internal;
            emax = std::max(emax, etot);
            emin = std::min(emin, etot);
            const double z = run.st.x[2] - run.model.x0[2];
            if (zprev < 0 && z >= 0) up.push_back(run.st.time - dt * z / (z - zprev));
            zprev = z;
        }
        ASSERT_GE(up.size(), 4u);
        const double T = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
        const double Terr = std::fabs(T - 2 * kPi / w) / (2 * kPi / w);
        const double wdt = w * dt, wdt2 = wdt * wdt;
        // energy: the sum of the mid-step kinetic energy and the end-of-step hourglass energy
        // differs from the central difference's conserved energy 1/2 m v^2 + 1/2 k x_n x_n+1 by
        // 1/2 k x v dt, at most E0 w dt / 2: the sum swings by w dt (1 + w dt) at most and
        // must not grow. The period error of central difference is (w dt)^2 / 24, plus the
        // linear interpolation of the crossings (1e-3).
        occ_test::record(t, "free hourglass energy fluctuation", (emax - emin) / e0, wdt * (1 + wdt), "relative");
        occ_test::record(t, "free hourglass period error", Terr, wdt2 / 24 + 1e-3, "relative");
        EXPECT_LT(emax - emin, wdt * (1 + wdt) * e0);
        EXPECT_LT(Terr, wdt2 / 24 + 1e-3);
    }
}

// ------------------------------------------------------------------------------------------
// 7. Inversion: two elements side by side, all nodes fixed except the two top nodes of the
// second element's far edge, driven down at constant speed. The volume of the second element
// reaches zero when the edge has moved d* (found here by bisection on the independent Gauss
// volume); the step must fail with that element (index 1), within one step of the crossing
// (the kernel also checks the mid-step volume, half a step earlier).
TEST(Solid8, InversionIsReportedWithTheElement) {
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full}) {
        const double h = 0.01;
        const fe::BoxMesh m = fe::box_mesh(2, 1, 1, {2 * h, h, h});
        FeRun run(fe::single_block_model(m.x, m.hexa, f, isolin(1e7, 0.3, 1000),
                                         solid_property(f == fe::Formulation::Solid8Full)));
        const int moved[2] = {m.node(2, 0, 1), m.node(2, 1, 1)};
        const double speed = 1.0;
        for (int i = 0; i < run.model.node_count(); ++i) run.st.prescribed[i] = 1;
        for (int i : moved) run.st.v[3 * i + 2] = -speed;
        // d*: Gauss volume of element 1 with the edge moved down by d
        auto volume = [&](double d) {
            double xe[24];
            for (int I = 0; I < 8; ++I) {
                const int node = m.hexa[8 + I];
                for (int i = 0; i < 3; ++i) xe[3 * I + i] = m.x[3 * node + i];
                if (node == moved[0] || node == moved[1]) xe[3 * I + 2] -= d;
            }
            double dmin = 0;
            const double V = gauss_hex_volume(xe, nullptr, &dmin);
            return f == fe::Formulation::Solid8Full ? dmin : V;
        };
        double lo = 0, hi = 10 * h;
        for (int it = 0; it < 100; ++it) ((volume(0.5 * (lo + hi)) > 0) ? lo : hi) = 0.5 * (lo + hi);
        const double tstar = lo / speed;
        const double dt = 0.2 * run.st.dt_stable;
        int steps = 0;
        while (!run.st.failed && steps < 100000) {
            run.step(dt);
            ++steps;
        }
        ASSERT_TRUE(run.st.failed) << name_of(f);
        EXPECT_EQ(run.st.failed_block, 0);
        EXPECT_EQ(run.st.failed_element, 1) << name_of(f);
        const double terr = std::fabs(run.st.time - tstar) / dt;
        occ_test::record(occ_test::current_test() + "." + name_of(f), "failure time error", terr, 1.0, "steps");
        EXPECT_LE(terr, 1.0) << name_of(f);
        // and the kernel itself reports the index within the block
        const fe::KernelContext ctx = fe::kernel_context(run.model, kNoFunctions, 0);
        fe::BlockState bs = run.block();
        EXPECT_EQ(fe::element_forces(ctx, 0, 2, run.st.x.data(), run.st.v.data(), 0.0, bs).inverted, 1);
    }
}

// ------------------------------------------------------------------------------------------
// 3. Longitudinal wave speed: a bar of 200 one-point hexahedra (1 x 1 cross-section, nu = 0,
// so the bar wave speed is c = sqrt(E / rho) = sqrt(M / rho) and no lateral coupling exists),
// free at the far end, its near end given a step velocity v0. The reflection doubles the
// velocity at the free end: its mean velocity crosses v0 when the front (its 50 % level)
// arrives, at L / c. The lumped-mass lattice at Courant number 0.9 spreads the front over a few
// elements (an Airy-function head growing like N^(1/3)) but keeps its 50 % point travelling at
// c to within about one element in 200: tolerance 1 %.
TEST(Solid8, BarWaveSpeed) {
    const int n = 200;
    const double h = 0.01, E = 2e8, rho = 2000, v0 = 0.01;
    const fe::BoxMesh m = fe::box_mesh(n, 1, 1, {n * h, h, h});
    FeRun run(fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Reduced, isolin(E, 0.0, rho),
                                     solid_property(false)));
    std::vector<int> far;
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= 1; ++j) {
            const int near = m.node(0, j, k);
            run.st.prescribed[near] = 1;
            run.st.v[3 * near] = v0;
            far.push_back(m.node(n, j, k));
        }
    const double c = std::sqrt(E / rho), tref = n * h / c;
    const double dt = 0.9 * run.st.dt_stable;
    double tcross = -1, vprev = 0;
    while (run.st.time < 1.5 * tref && tcross < 0) {
        run.step(dt);
        double vf = 0;
        for (int i : far) vf += 0.25 * run.st.v[3 * i];
        // v is the mid-step velocity, at t - dt/2
        if (vprev < v0 && vf >= v0) tcross = run.st.time - 0.5 * dt - dt * (vf - v0) / (vf - vprev);
        vprev = vf;
    }
    ASSERT_GT(tcross, 0);
    const double err = std::fabs(tcross - tref) / tref;
    occ_test::record(occ_test::current_test(), "arrival time error", err, 0.01, "relative");
    EXPECT_LT(err, 0.01);
}

// ------------------------------------------------------------------------------------------
// 4. Cantilever first bending frequency. A square beam, L / h = 10, clamped at x = 0, meshed
// with 40 x 2 x 4 cubic one-point hexahedra (4 through the thickness: one-point elements carry
// only the mean strain of their layer, 1 - 1/n^2 of the bending energy, the rest comes from
// the hourglass stiffness, which for a cube at kappa = 0.1 is 9 kappa M / E = 1.2 times the
// missing physical part, so the mesh is about 1.3 % stiff, +0.7 % in frequency). Started with
// the Euler-Bernoulli first mode shape as velocity (small: linear), the tip's zero crossings
// give the period. Reference: Euler-Bernoulli f1 = 1.8751^2 / (2 pi L^2) sqrt(E I / (rho A)).
// Differences expected: +0.7 % (hourglass, above), -0.6 % (Timoshenko shear and rotary inertia
// at L / h = 10), lumped mass and 40 elements along the length < 0.3 %: tolerance 3 %.
TEST(Solid8, CantileverFirstBendingFrequency) {
    const double L = 1.0, h = 0.1, E = 1e7, nu = 0.3, rho = 1000;
    const fe::BoxMesh m = fe::box_mesh(40, 2, 4, {L, h, h});
    FeRun run(
        fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Reduced, isolin(E, nu, rho), solid_property(false)));
    const double bl = 1.87510407, sig = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
    auto mode = [&](double xx) {
        const double b = bl * xx / L;
        return std::cosh(b) - std::cos(b) - sig * (std::sinh(b) - std::sin(b));
    };
    const double v0 = 1e-3;
    for (int i = 0; i < run.model.node_count(); ++i) {
        const double xx = run.model.x0[3 * i];
        if (xx < 1e-12)
            run.st.prescribed[i] = 1;
        else
            run.st.v[3 * i + 2] = v0 * mode(xx) / mode(L);
    }
    const double f1 = bl * bl / (2 * kPi * L * L) * std::sqrt(E * h * h / 12 / rho);
    const double dt = 0.9 * run.st.dt_stable;
    std::vector<int> tip;
    for (int k = 0; k <= 4; ++k)
        for (int j = 0; j <= 2; ++j) tip.push_back(m.node(40, j, k));
    auto tip_w = [&]() {
        double w = 0;
        for (int i : tip) w += (run.st.x[3 * i + 2] - run.model.x0[3 * i + 2]) / static_cast<double>(tip.size());
        return w;
    };
    std::vector<double> cross;
    double wprev = 0;
    while (run.st.time < 3.3 / f1) {
        run.step(dt);
        const double w = tip_w();
        if ((wprev > 0) != (w > 0) && run.st.time > 0.1 / f1) cross.push_back(run.st.time - dt * w / (w - wprev));
        wprev = w;
    }
    ASSERT_GE(cross.size(), 5u);
    const double T = 2 * (cross.back() - cross.front()) / static_cast<double>(cross.size() - 1);
    const double err = std::fabs(1 / T - f1) / f1;
    occ_test::record(occ_test::current_test(), "first bending frequency error", err, 0.03, "relative");
    EXPECT_LT(err, 0.03) << "f = " << 1 / T << " Hz, Euler-Bernoulli " << f1 << " Hz";
}

// ------------------------------------------------------------------------------------------
// 8. Energy: a distorted 3x3x3 block, its bottom face fixed, its top face driven in shear and
// compression by a smooth velocity history (sin^2 ramp up and down), the rest free. The work
// of the driven nodes, integrated here with the trapezoidal rule on their reaction forces
// (sum 1/2 (f_n + f_n+1) . dx), must equal internal + hourglass + kinetic energy. The kernels'
// midpoint stress power (at the mid-step volume) and the trapezoidal work are both second
// order: with dt / T = 1/2000 the residual is O((dt / T)^2) = 2.5e-7 times the loading's
// shape factors: tolerance 1e-5. fe::step's own work_prescribed pairs f_int(n) with v(n+1/2),
// a lag of half a step: first order, about (dt / T) |int f . dv| / W ~ 1e-3: tolerance
// 4 dt / T = 2e-3.
TEST(Solid8, EnergyBalanceUnderBoundaryMotion) {
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full, fe::Formulation::Tetra4}) {
        Rng rng;
        const fe::BoxMesh m = distorted_box(3, 0.15, rng);
        FeRun run(fe::single_block_model(m.x, connectivity(m, f), f, isolin(1e7, 0.3, 1000),
                                         solid_property(f == fe::Formulation::Solid8Full)));
        std::vector<int> top, bottom;
        for (int j = 0; j <= 3; ++j)
            for (int i = 0; i <= 3; ++i) {
                top.push_back(m.node(i, j, 3));
                bottom.push_back(m.node(i, j, 0));
            }
        for (int i : bottom) run.st.prescribed[i] = 1;
        for (int i : top) run.st.prescribed[i] = 1;
        const double dt = 0.5 * run.st.dt_stable;
        const int steps = 2000;
        const double T = steps * dt;
        const Vec3 vmax(0.02, 0.01, -0.015);   // m/s: about 1 % strain at the end
        double work = 0;
        std::vector<double> f_prev(run.st.f_int);
        for (int s = 0; s < steps; ++s) {
            const double tm = (s + 0.5) * dt;
            const double shape = std::sin(kPi * tm / T);
            for (int i : top)
                for (int k = 0; k < 3; ++k) run.st.v[3 * i + k] = vmax(k) * shape * shape;
            std::vector<double> x_prev(run.st.x);
            run.step(dt);
            ASSERT_FALSE(run.st.failed);
            for (int i : top)
                for (int k = 0; k < 3; ++k)
                    work +=
                        0.5 * (f_prev[3 * i + k] + run.st.f_int[3 * i + k]) * (run.st.x[3 * i + k] - x_prev[3 * i + k]);
            f_prev = run.st.f_int;
        }
        const fe::FeEnergies en = fe::energies(run.model, run.st);
        const double total = en.internal + en.hourglass + en.kinetic;
        const double err = std::fabs(total - work) / work;
        const double err_fe = std::fabs(total - en.work_prescribed) / work;
        const std::string t = occ_test::current_test() + "." + name_of(f);
        occ_test::record(t, "energy balance error", err, 1e-5, "relative to the work");
        occ_test::record(t, "energy balance error (fe::step work)", err_fe, 4.0 / steps, "relative to the work");
        EXPECT_LT(err, 1e-5) << name_of(f);
        EXPECT_LT(err_fe, 4.0 / steps) << name_of(f);
        EXPECT_GT(work, 0);
    }
}

// ------------------------------------------------------------------------------------------
// 6. Against CalculiX (independent code): a square cantilever (L = 1 m, h = b = 0.1 m,
// E = 10 MPa, nu = 0.3) clamped at x = 0, a tip load P = 0.8 EI / L^2 in -z spread over the
// tip face as consistent nodal loads (fixed direction in both codes): a large deflection,
// about 25 % of L (Bisshopp-Drucker elastica). CalculiX: C3D8I (incompatible modes, accurate
// in bending) with NLGEOM, static. occusim: the same 40 x 4 x 4 mesh of one-point hexahedra,
// the load ramped smoothly over two first-mode periods with mass-proportional damping
// (zeta ~ 0.7 on the first mode) and held two more periods: quasi-static. Tip deflection =
// mean vertical displacement of the tip-face nodes. Differences expected: the one-point mesh
// with 4 elements through the thickness is about 1.3 % stiff (the cantilever frequency test's
// argument), C3D8I within 0.5 % of the continuum, Jaumann-hypoelastic vs St. Venant-Kirchhoff
// material at 4 % peak strain O(eps^2) on the bending moment (< 0.3 %), the damped dynamic
// residue < 0.1 %: tolerance 3 %.
namespace {

bool have_ccx() { return std::system("command -v ccx > /dev/null 2>&1") == 0; }

// The last displacement block of a CalculiX .dat file: node id -> (ux, uy, uz).
std::vector<std::array<double, 4>> ccx_last_displacements(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::vector<std::array<double, 4>> block, last;
    bool in_block = false;
    while (std::getline(in, line)) {
        if (line.find("displacements") != std::string::npos) {
            in_block = true;
            block.clear();
            continue;
        }
        if (!in_block) continue;
        std::istringstream ss(line);
        std::array<double, 4> r{};
        if (ss >> r[0] >> r[1] >> r[2] >> r[3]) {
            block.push_back(r);
            last = block;
        } else if (!block.empty()) {
            in_block = false;
        }
    }
    return last;
}

}  // namespace

TEST(Solid8, CantileverLargeDeflectionAgainstCalculix) {
    if (!have_ccx()) GTEST_SKIP() << "CalculiX (ccx) is not installed: scripts/setup.sh installs Debian's calculix-ccx";
    const double L = 1.0, h = 0.1, E = 1e7, nu = 0.3, rho = 1000;
    const int nx = 40, ny = 4, nz = 4;
    const fe::BoxMesh m = fe::box_mesh(nx, ny, nz, {L, h, h});
    const double EI = E * h * h * h * h / 12;
    const double P = 0.8 * EI / (L * L);
    // consistent nodal loads of a uniform traction on the tip face (bilinear faces)
    std::vector<std::pair<int, double>> loads;
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j) {
            const double wj = (j == 0 || j == ny) ? 0.5 : 1.0, wk = (k == 0 || k == nz) ? 0.5 : 1.0;
            loads.emplace_back(m.node(nx, j, k), P * wj * wk / (ny * nz));
        }
    std::vector<int> fixed;
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j) fixed.push_back(m.node(0, j, k));

    // ---- CalculiX
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("occ_ccx_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        std::ofstream f(dir / "cantilever.inp");
        f.precision(17);
        f << "*HEADING\noccusim test: cantilever, tip load, NLGEOM\n*NODE, NSET=NALL\n";
        for (int i = 0; i < m.node_count(); ++i)
            f << i + 1 << ", " << m.x[3 * i] << ", " << m.x[3 * i + 1] << ", " << m.x[3 * i + 2] << "\n";
        f << "*ELEMENT, TYPE=C3D8I, ELSET=EALL\n";
        for (size_t e = 0; e < m.hexa.size() / 8; ++e) {
            f << e + 1;
            for (int I = 0; I < 8; ++I) f << ", " << m.hexa[8 * e + I] + 1;
            f << "\n";
        }
        f << "*NSET, NSET=FIX\n";
        for (size_t i = 0; i < fixed.size(); ++i)
            f << fixed[i] + 1 << ((i % 8 == 7 || i + 1 == fixed.size()) ? ",\n" : ", ");
        f << "*NSET, NSET=TIP\n";
        for (size_t i = 0; i < loads.size(); ++i)
            f << loads[i].first + 1 << ((i % 8 == 7 || i + 1 == loads.size()) ? ",\n" : ", ");
        f << "*BOUNDARY\nFIX, 1, 3\n*MATERIAL, NAME=MAT\n*ELASTIC\n"
          << E << ", " << nu << "\n*DENSITY\n"
          << rho << "\n";
        f << "*SOLID SECTION, ELSET=EALL, MATERIAL=MAT\n*STEP, NLGEOM, INC=1000\n*STATIC\n0.05, 1.0, 1e-5, "
             "0.1\n*CLOAD\n";
        for (const auto& [node, p] : loads) f << node + 1 << ", 3, " << -p << "\n";
        f << "*NODE PRINT, NSET=TIP\nU\n*END STEP\n";
    }
    const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx -i cantilever > ccx.log 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_EQ(rc, 0) << "ccx failed, see " << (dir / "ccx.log");
    const auto disp = ccx_last_displacements((dir / "cantilever.dat").string());
    ASSERT_EQ(disp.size(), loads.size()) << "no displacements in " << (dir / "cantilever.dat");
    double w_ccx = 0;
    for (const auto& r : disp) w_ccx += r[3] / static_cast<double>(disp.size());

    // ---- occusim: quasi-static explicit
    FeRun run(
        fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Reduced, isolin(E, nu, rho), solid_property(false)));
    for (int i : fixed) run.st.prescribed[i] = 1;
    const double f1 = 1.87510407 * 1.87510407 / (2 * kPi * L * L) * std::sqrt(E * h * h / 12 / rho);
    const double T1 = 1 / f1, Tramp = 2 * T1, Tend = 4 * T1;
    const double cdamp = 2 * 0.7 * 2 * kPi * f1;   // mass-proportional damping coefficient (1/s)
    const double dt = 0.9 * run.st.dt_stable;
    while (run.st.time < Tend) {
        const double tt = std::min(1.0, (run.st.time + 0.5 * dt) / Tramp);
        const double ramp = std::sin(0.5 * kPi * tt) * std::sin(0.5 * kPi * tt);
        for (int i = 0; i < run.model.node_count(); ++i)
            for (int k = 0; k < 3; ++k) run.st.f_ext[3 * i + k] = -cdamp * run.model.mass[i] * run.st.v[3 * i + k];
        for (const auto& [node, p] : loads) run.st.f_ext[3 * node + 2] -= ramp * p;
        run.step(dt);
        ASSERT_FALSE(run.st.failed) << run.st.failure;
    }
    double w_occ = 0;
    for (const auto& lp : loads)
        w_occ += (run.st.x[3 * lp.first + 2] - run.model.x0[3 * lp.first + 2]) / static_cast<double>(loads.size());
    const double err = std::fabs(w_occ - w_ccx) / std::fabs(w_ccx);
    occ_test::record(occ_test::current_test(), "tip deflection vs CalculiX C3D8I", err, 0.03, "relative");
    std::printf("tip deflection: occusim %.6g m, CalculiX %.6g m (%.4g L)\n", w_occ, w_ccx, w_ccx / L);
    EXPECT_LT(err, 0.03) << "occusim " << w_occ << " m, CalculiX " << w_ccx << " m (" << w_ccx / L << " L)";
    std::filesystem::remove_all(dir);
}

// ------------------------------------------------------------------------------------------
// Nearly incompressible MOONEY_RIVLIN (NU = 0.4985, close to the B.30 limit) on the
// selective-reduced hexahedron (stretch path: F-bar, polar decomposition, U to the material).

// Uniaxial tension of one element to a stretch of 1.5: symmetry rollers on the x = 0, y = 0,
// z = 0 faces, the x = h face pulled slowly (lateral faces free, light damping), so the
// deformation is homogeneous and the element's stress must be the closed form at its stretch,
// with the lateral stretch that makes sigma_yy = 0 (solved here by bisection). The residue of
// the dynamics (pull 100 times slower than the element's shear period, damping forces 1e-4 of
// the load) bounds the error: tolerance 1e-3 on sigma_xx, 1e-4 on the lateral stretch.
// No locking: a bending mode u_x = a xi1 xi3 has a Gauss-point dilatation 2 a / h xi3 of zero
// mean; the selective-reduced element's energy is the deviatoric part alone, mu0 (14/9) a^2 h
// (sum over the 8 points of |dev eps|^2 w_p), while plain 2x2x2 integration would add
// (2/3) lambda0 a^2 h, 140 times more at this NU. With a / h = 1e-4 the nonlinear terms are
// O(a / h) and the volumetric penalty O(lambda0 / mu0 (a / h)^2): tolerance 1e-3.
TEST(Solid8, MooneyRivlinNearlyIncompressibleFullIntegration) {
    const double A = 0.4e6, B = 0.1e6, nu = 0.4985, rho = 1000, h = 0.01;
    const double mu0 = 2 * (A + B);
    const std::string t = occ_test::current_test();
    const fe::BoxMesh m = fe::box_mesh(1, 1, 1, {h, h, h});
    for (fe::Formulation f : {fe::Formulation::Solid8Full, fe::Formulation::Solid8Reduced}) {
        FeRun run(fe::single_block_model(m.x, m.hexa, f, mooney_rivlin(A, B, nu, rho),
                                         solid_property(f == fe::Formulation::Solid8Full)));
        const double Tpull = 0.1, lfinal = 1.5;
        const double vpull = (lfinal - 1) * h / Tpull;
        const double cdamp = 0.1 * 2 * std::sqrt(mu0 / rho) / h;   // 1/s, a tenth of the shear frequency
        // the element thins as it stretches and its modulus grows: the stable step falls
        // (V / A_max, M), so the step follows it (TIME_STEP_MTH=VARIABLE), never past the end
        while (run.st.time < Tpull - 1e-12) {
            const double dt = std::min(0.9 * run.st.dt_stable, Tpull - run.st.time);
            for (int i = 0; i < 8; ++i) {
                const double* x0 = run.model.x0.data() + 3 * i;
                for (int k = 0; k < 3; ++k) {
                    double& fx = run.st.f_ext[3 * i + k];
                    fx = -cdamp * run.model.mass[i] * run.st.v[3 * i + k];
                    const bool roller = x0[k] < 0.5 * h, pulled = k == 0 && x0[0] > 0.5 * h;
                    if (roller || pulled) {   // keep this component's velocity: cancel its force
                        run.st.v[3 * i + k] = pulled ? vpull : 0.0;
                        fx = run.st.f_int[3 * i + k];
                    }
                }
            }
            run.step(dt);
            ASSERT_FALSE(run.st.failed) << run.st.failure;
        }
        const fe::BlockState& bs = run.block();
        double sxx = 0, syy = 0;
        for (int p = 0; p < static_cast<int>(bs.stress.size() / 6); ++p) {
            sxx += bs.stress[6 * p] / 8;
            syy += 0.5 * (bs.stress[6 * p + 1] + bs.stress[6 * p + 2]) / 8;
        }
        const int corner = m.node(1, 1, 1);
        const double l1 = run.st.x[3 * corner] / h, l2 = run.st.x[3 * corner + 1] / h;
        double lo = 0.5, hi = 1.0;   // sigma_2 rises with l2
        for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            (mr_principal(A, B, nu, l1, mid)[1] > 0 ? hi : lo) = mid;
        }
        const double l2ref = 0.5 * (lo + hi);
        const double sref = mr_principal(A, B, nu, l1, l2ref)[0];
        const double lerr = std::fabs(l2 - l2ref) / l2ref;
        const std::string tf = t + "." + name_of(f);
        const int np = static_cast<int>(bs.stress.size() / 6);
        sxx *= 8.0 / np, syy *= 8.0 / np;
        occ_test::record(tf, "uniaxial sigma_xx vs closed form at stretch 1.5", std::fabs(sxx - sref) / sref, 1e-3,
                         "relative");
        occ_test::record(tf, "lateral stretch vs closed form", lerr, 1e-4, "relative");
        occ_test::record(tf, "lateral stress", std::fabs(syy) / sref, 1e-3, "relative to sigma_xx");
        EXPECT_NEAR(l1, lfinal, 1e-9);
        EXPECT_LT(std::fabs(sxx - sref), 1e-3 * sref)
            << name_of(f) << ": sigma_xx " << sxx << " Pa, closed form " << sref;
        EXPECT_LT(lerr, 1e-4) << "lateral stretch " << l2 << ", closed form " << l2ref;
        EXPECT_LT(std::fabs(syy), 1e-3 * sref);
    }
    {
        FeRun run(fe::single_block_model(m.x, m.hexa, fe::Formulation::Solid8Full, mooney_rivlin(A, B, nu, rho),
                                         solid_property(true)));
        const double a = 1e-4 * h;
        const int steps = 200;
        const double dt = 0.5 * run.st.dt_stable;
        const int s13[8] = {1, -1, -1, 1, -1, 1, 1, -1};   // Lambda_13 at the element's nodes 1..8
        for (int I = 0; I < 8; ++I) {
            const int node = m.hexa[I];
            run.st.prescribed[node] = 1;
            run.st.v[3 * node] = s13[I] * a / (steps * dt);
        }
        for (int s = 0; s < steps; ++s) run.step(dt);
        const double eref = mu0 * 14.0 / 9.0 * a * a * h;
        const double err = std::fabs(run.block().internal_energy[0] - eref) / eref;
        occ_test::record(t, "bending-mode energy vs deviatoric-only (no volumetric locking)", err, 1e-3, "relative");
        EXPECT_LT(err, 1e-3) << "energy " << run.block().internal_energy[0] << " J, deviatoric " << eref
                             << " J, locked " << eref + 2.0 / 3.0 * 4 * (A + B) * nu / (1 - 2 * nu) * a * a * h;
    }
}

// The stretch path (MOONEY_RIVLIN) of every formulation: a distorted element stretched
// homogeneously (x = F1 X, F1 non-symmetric), then turned rigidly by 90 degrees about an
// oblique axis in 500 steps. The material sees only U, which the rotation leaves unchanged, so
// the stress stored in the polar frame must not change and the nodal forces must turn with
// the rotation, f = R f1, to round-off (1e-10; the polar decomposition converges to round-off).
class PolarRotationTest : public ::testing::TestWithParam<fe::Formulation> {};

TEST_P(PolarRotationTest, StretchedRubberRotatesObjectively) {
    const fe::Formulation f = GetParam();
    Rng rng;
    const fe::BoxMesh m = distorted_box(1, 0.2, rng);
    std::vector<std::int32_t> conn = connectivity(m, f);
    if (f == fe::Formulation::Tetra4) conn.resize(4);
    fe::FeModel model = fe::single_block_model(m.x, conn, f, mooney_rivlin(0.4e6, 0.1e6, 0.48, 1000),
                                               solid_property(f == fe::Formulation::Solid8Full));
    const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
    fe::BlockState bs;
    fe::init_block_state(ctx, model.x0.data(), bs);
    Mat3 F1;
    F1 << 1.2, 0.1, 0.0, -0.05, 0.9, 0.08, 0.02, 0.0, 0.95;
    std::vector<double> x = model.x0, v(x.size());
    auto move_to = [&](const Mat3& F, double dt) { return occ_test::solid::deform_element_to(model, ctx, bs, x, v, F, dt); };
    const double dt = 1e-4;
    for (int s = 1; s <= 100; ++s) ASSERT_EQ(move_to(Mat3::Identity() + (F1 - Mat3::Identity()) * (s / 100.0), dt), -1);
    const std::vector<double> f1 = bs.force, s1 = bs.stress;
    const Vec3 axis = Vec3(2, -1, 1).normalized();
    for (int s = 1; s <= 500; ++s)
        ASSERT_EQ(move_to(Eigen::AngleAxisd(0.5 * kPi * s / 500, axis).toRotationMatrix() * F1, dt), -1);
    const Mat3 R = Eigen::AngleAxisd(0.5 * kPi, axis).toRotationMatrix();
    double ferr = 0, fmax = 0, serr = 0, smax = 0;
    for (size_t I = 0; I < f1.size() / 3; ++I) {
        const Vec3 fr = R * Vec3(f1[3 * I], f1[3 * I + 1], f1[3 * I + 2]);
        ferr = std::max(ferr, (Vec3(bs.force[3 * I], bs.force[3 * I + 1], bs.force[3 * I + 2]) - fr).norm());
        fmax = std::max(fmax, fr.norm());
    }
    for (size_t k = 0; k < s1.size(); ++k) {
        serr = std::max(serr, std::fabs(bs.stress[k] - s1[k]));
        smax = std::max(smax, std::fabs(s1[k]));
    }
    const std::string t = occ_test::current_test();
    occ_test::record(t, "nodal force error after 90 deg", ferr / fmax, 1e-10, "relative");
    occ_test::record(t, "polar-frame stress change", serr / smax, 1e-10, "relative");
    EXPECT_LT(ferr, 1e-10 * fmax);
    EXPECT_LT(serr, 1e-10 * smax);
    EXPECT_GT(smax, 1e4);
}

INSTANTIATE_TEST_SUITE_P(Solid8, PolarRotationTest,
                         ::testing::Values(fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full,
                                           fe::Formulation::Tetra4),
                         [](const auto& p) { return std::string(name_of(p.param)); });

// Critical step: a distorted 4x4x4 block (tetrahedra: its 384-element split), random initial
// velocities (every mode excited), stepped 5000 times at 0.9 of the reported stable step (the
// default REDUCTION_FACTOR). Stable: the energy stays bounded (the mid-step energy swings by
// O(w dt) near the limit: up to ~1.2 measured); unstable: it grows exponentially (at 1.1 the
// tetrahedra reach 1e8 within 50 steps, at 1.3 every formulation fails). Tolerance: a factor 2.
TEST(Solid8, ReportedStableStepIsStable) {
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full, fe::Formulation::Tetra4}) {
        fe::BoxMesh m = fe::box_mesh(4, 4, 4, {1.0, 1.0, 1.0});
        for (size_t i = 0; i < m.x.size(); ++i) m.x[i] += 0.03 * std::sin(7.3 * static_cast<double>(i));
        FeRun run(fe::single_block_model(m.x, connectivity(m, f), f, isolin(1e7, 0.3, 1000),
                                         solid_property(f == fe::Formulation::Solid8Full)));
        Rng rng;
        for (double& vv : run.st.v) vv = 1e-3 * rng();
        const double dt = 0.9 * run.st.dt_stable;
        double e0 = 0, emax = 0;
        for (int s = 0; s < 5000 && !run.st.failed; ++s) {
            run.step(dt);
            const fe::FeEnergies en = fe::energies(run.model, run.st);
            const double e = en.kinetic + en.internal + en.hourglass;
            if (s == 10) e0 = e;
            if (s > 10) emax = std::max(emax, e);
        }
        ASSERT_FALSE(run.st.failed) << name_of(f);
        occ_test::record(occ_test::current_test() + "." + name_of(f), "energy growth at 0.9 dt_stable", emax / e0, 2.0,
                         "ratio");
        EXPECT_LT(emax / e0, 2.0) << name_of(f);
    }
}

// ------------------------------------------------------------------------------------------
// The element step bound (solid8.cpp header, docs/theory-fe.md section 9) against the mesh's
// real highest frequency (power_iteration.hpp: from below, so "the estimated step is no longer
// than 2 / omega_max" cannot pass by a slow convergence). The lone element
// is the case the old L_c / c estimate failed worst (its uniform expansion: 1 + 2 lambda / M
// times too stiff for it), and it attains the bound for the one-point and the eight-point
// hexahedron, so the test also shows the bound is not loose there.
namespace {

struct NamedMaterial {
    const char* name;
    fe::Material m;
};
// The step tests' materials: rising Poisson ratio (the free corners' uniform expansion) and rubber.
std::vector<NamedMaterial> step_test_materials() {
    return {{"NU 0.30", isolin(1e7, 0.30, 1000)},
            {"NU 0.45", isolin(1e7, 0.45, 1000)},
            {"NU 0.49", isolin(1e7, 0.49, 1000)},
            {"MOONEY_RIVLIN NU 0.49", mooney_rivlin(3e5, 1.5e5, 0.49, 1068)}};
}

struct BoundCase {
    const char* name;
    int n;          // elements per side
    double amp;     // nodal distortion (fraction of the element size)
};

}  // namespace

TEST(Solid8, StepBoundHoldsForTheMeshsHighestFrequency) {
    const BoundCase cases[] = {{"lone cube", 1, 0.0}, {"lone distorted", 1, 0.3}, {"3x3x3 block", 3, 0.0},
                               {"distorted 3x3x3", 3, 0.2}};
    const std::vector<NamedMaterial> mats = step_test_materials();
    double worst = 0, lone_min = 1;
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full, fe::Formulation::Tetra4})
        for (const BoundCase& c : cases)
            for (const NamedMaterial& mat : mats) {
                Rng rng;
                fe::BoxMesh m = fe::box_mesh(c.n, c.n, c.n, {1.0, 1.0, 1.0});
                for (double& x : m.x) x += c.amp * rng() / c.n;
                for (double hg : {0.1, 0.5}) {
                    fe::Property p = solid_property(f == fe::Formulation::Solid8Full, hg);
                    if (f != fe::Formulation::Solid8Reduced && hg != 0.1) continue;
                    const fe::FeModel model = fe::single_block_model(m.x, connectivity(m, f), f, mat.m, p);
                    fe::FeState st;
                    fe::init(model, kNoFunctions, st);
                    const double w = occ_test::highest_frequency(model, 1500);
                    const double ratio = st.dt_stable * w / 2;   // <= 1: the step is stable
                    worst = std::max(worst, ratio);
                    if (c.n == 1 && c.amp == 0 && f != fe::Formulation::Tetra4 && hg == 0.1)
                        lone_min = std::min(lone_min, ratio);
                    EXPECT_LE(ratio, 1 + 1e-6) << name_of(f) << " " << c.name << " " << mat.name << " HOURGLASS_PAR "
                                               << hg;
                }
            }
    occ_test::record(occ_test::current_test(), "largest dt_stable omega_max / 2 (must be <= 1)", worst, 1 + 1e-6,
                     "ratio");
    // the lone hexahedra attain it (up to the hourglass term the one-point element adds)
    // (tolerance: the hourglass term, kappa tr G / (lambda tr G + 2 mu g) <= 0.2 at HOURGLASS_PAR 0.1,
    // costs at most 1 - 1 / sqrt(1.2) = 0.087 of the step; 0.1 allowed)
    occ_test::record(occ_test::current_test() + ".lone_cube", "1 - dt_stable omega_max / 2, lone cubes (slack)",
                     1 - lone_min, 0.1, "relative");
    EXPECT_LE(1 - lone_min, 0.1);
}

// The defect this bound fixed: a free 16 x 4 x 4 block with random nodal velocities blew up at
// 0.9 x the old estimate at NU = 0.45. Now every formulation stays bounded at the default
// REDUCTION_FACTOR 0.9 up to NU = 0.49 and for Mooney-Rivlin rubber (energy bound as in
// ReportedStableStepIsStable: an unstable mode grows by orders of magnitude within 5000 steps).
TEST(Solid8, FreeBlockWithRandomVelocitiesIsStableAtReductionFactor09) {
    const std::vector<NamedMaterial> mats = step_test_materials();
    double worst = 0;
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full, fe::Formulation::Tetra4})
        for (const NamedMaterial& mat : mats) {
            fe::BoxMesh m = fe::box_mesh(16, 4, 4, {4.0, 1.0, 1.0});
            FeRun run(fe::single_block_model(m.x, connectivity(m, f), f, mat.m,
                                             solid_property(f == fe::Formulation::Solid8Full)));
            Rng rng;
            for (double& vv : run.st.v) vv = 1e-4 * rng();
            double e0 = 0, emax = 0;
            for (int s = 0; s < 5000 && !run.st.failed; ++s) {
                run.step(0.9 * run.st.dt_stable);
                const fe::FeEnergies en = fe::energies(run.model, run.st);
                const double e = en.kinetic + en.internal + en.hourglass;
                if (s == 10) e0 = e;
                if (s > 10) emax = std::max(emax, e);
            }
            ASSERT_FALSE(run.st.failed) << name_of(f) << " " << mat.name << ": " << run.st.failure;
            worst = std::max(worst, emax / e0);
            EXPECT_LT(emax / e0, 2.0) << name_of(f) << " " << mat.name;
        }
    occ_test::record(occ_test::current_test(), "largest energy growth at 0.9 dt_stable", worst, 2.0, "ratio");
}

namespace {

const std::vector<FunctionXY> kFoamCurve = {occ_test::solid::figure_b3_curve()};

// A block of foam between a fixed base (z = 0) and a plate (z = L) moving down at v; both
// plates hold their nodes (bonded). The mesh is n_lat x n_lat x n_z elements.
struct FoamCrush {
    fe::FeModel model;
    fe::FeState st;
    double L = 0.08, v = 0;
    FoamCrush(fe::Formulation f, int n_lat, int n_z, double speed, const fe::Property& p) : v(speed) {
        fe::BoxMesh b = fe::box_mesh(n_lat, n_lat, n_z, {L, L, L});
        model = fe::single_block_model(b.x, connectivity(b, f), f, occ_test::solid::figure_b3_foam(), p, kFoamCurve);
        fe::init(model, kFoamCurve, st);
        for (int i = 0; i < model.node_count(); ++i) {
            const double z = model.x0[3 * static_cast<std::size_t>(i) + 2];
            if (z > 1e-12 && z < L - 1e-12) continue;
            st.prescribed[static_cast<std::size_t>(i)] = 1;
            st.v[3 * static_cast<std::size_t>(i) + 2] = z > L / 2 ? -v : 0.0;
        }
    }
    // Crushes to `fraction` of L at REDUCTION_FACTOR 0.9; the largest |balance error| / work.
    double crush(double fraction, double* work_out) {
        const double t_end = fraction * L / v;
        double t = 0, worst = 0, work = 0;
        while (t < t_end && !st.failed) {
            const double dt = std::min(0.9 * st.dt_stable, t_end - t);
            fe::step(model, kFoamCurve, st, dt);
            t += dt;
            const fe::FeEnergies e = fe::energies(model, st);
            work = std::max(work, std::abs(e.work_prescribed));
            worst = std::max(worst, std::abs(e.balance_error()));
        }
        *work_out = work;
        return work > 0 ? worst / work : 0;
    }
};

// Strain energy per unit reference volume of uniaxial strain to the stretch lam of a foam
// whose nominal stress is s(ln lambda): int_lam^1 -s(ln l) dl = int_{ln lam}^0 -s(e) e^e de
// (no Poisson coupling: the lateral stretches stay 1). Simpson's rule on 20 000 intervals.
double uniaxial_strain_energy(const FunctionXY& s, double lam) {
    const int n = 20000;
    const double a = std::log(lam), h = -a / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
        const double e = a + i * h;
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * -s(e) * std::exp(e);
    }
    return sum * h / 3;
}

}  // namespace

// A FOAM block (8 x 8 x 8 one-point hexahedra, the curve of thesis figure B.3) squeezed
// between a fixed base and a plate moving at 1 m/s to 5 % (the curve's linear part, E0 = 2 MPa,
// no Poisson coupling), at the default REDUCTION_FACTOR 0.9. The layers the compression wave
// has not reached are at rest: their stretch is the identity up to rounding, whose eigen
// decomposition gave NaN before (MaterialEigen.ClosedFormAgainstEigen). Energy balance: the
// work through the plate = internal + kinetic + hourglass energy within 1 % of the work (the
// staggered kinetic energy and the prescribed work's trapezoid, both O(omega dt) per wave
// reflection: 0.54 % measured, 0.66 % before the bulk viscosity).
TEST(Solid8, FoamBlockSqueezedBetweenPlatesStaysFiniteAndBalanced) {
    FoamCrush rig(fe::Formulation::Solid8Reduced, 8, 8, 1.0, solid_property(false));
    double work = 0;
    const double balance = rig.crush(0.05, &work);
    ASSERT_FALSE(rig.st.failed) << rig.st.failure;
    ASSERT_GT(work, 0.5);   // ~ E0 eps^2 / 2 x volume = 1.3 J
    occ_test::record(occ_test::current_test(), "energy balance defect / work through the plate", balance, 0.01,
                     "relative");
    EXPECT_LT(balance, 0.01);
}


// A column of foam (1 x 1 x 8 elements, every formulation, the figure B.3 curve) crushed
// between plates to 90 % at 2, 6.7 (the LGI) and 10 m/s. The plate drives a compaction front
// through the plateau into densification, where the stiffness grows 10-fold: without the bulk
// viscosity (PROPERTY.SOLID8 BULK_VISC_QUAD / _LIN) the front rang, threw elements from the
// plateau into densification within a step, and the one-point column inverted at 2 m/s and
// lost 47 % of the work at 10 m/s (measured). References: the energy balance (work through
// the plate = internal + hourglass + kinetic, the viscous heat in the internal energy) within
// 1 %, and at 2 m/s, a crush slow against the plateau's wave speed (~20 m/s), the plate's work
// against the strain energy of the uniform state (uniaxial_strain_energy, a quadrature of the
// curve): within 1 % (kinetic energy and the front's heat are O(v / c) of it).
TEST(Solid8, FoamColumnCrushedTo90PercentKeepsItsEnergyBalance) {
    double worst = 0, worst_static = 0;
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full, fe::Formulation::Tetra4})
        for (double v : {2.0, 6.7, 10.0}) {
            FoamCrush rig(f, 1, 8, v, solid_property(f == fe::Formulation::Solid8Full));
            double work = 0;
            const double balance = rig.crush(0.9, &work);
            ASSERT_FALSE(rig.st.failed) << name_of(f) << " at " << v << " m/s: " << rig.st.failure;
            EXPECT_LT(balance, 0.01) << name_of(f) << " at " << v << " m/s";
            worst = std::max(worst, balance);
            if (v == 2.0) {
                const double U = uniaxial_strain_energy(kFoamCurve[0], 0.1) * rig.L * rig.L * rig.L;
                const double rel = std::abs(work - U) / U;
                EXPECT_LT(rel, 0.01) << name_of(f) << ": plate work " << work << " J, strain energy " << U << " J";
                worst_static = std::max(worst_static, rel);
            }
        }
    occ_test::record(occ_test::current_test(), "energy balance defect / plate work (90 % crush, 2-10 m/s)", worst,
                     0.01, "relative");
    occ_test::record(occ_test::current_test(), "plate work vs uniform strain energy (2 m/s)", worst_static, 0.01,
                     "relative");
}

// The eight-point hexahedron with FOAM is the plain displacement element (no F-bar: a foam
// has no Poisson coupling and cannot lock). That keeps it a conforming Galerkin discretization:
// its stiffness is the continuum's second variation on the mesh, positive wherever the body is
// stable. Reference: a 2 x 2 x 8 block, bonded to its plates, crushed homogeneously to 80 % and
// 84 % (the material stays strongly elliptic to 89 % with this curve); its tangent stiffness
// by finite differences of the assembled forces (the bulk viscosity off: it is a damping),
// mass-normalized, has no negative eigenvalue. With F-bar the same block had -2.5e5 and
// -1.1e7 1/s^2 (spurious folding modes); the positive margin measured is 5e6 1/s^2, against
// a finite-difference noise below 1 1/s^2 (a free block's zero modes came out at +-0.02).
TEST(Solid8, FullyIntegratedFoamIsStableInDeepHomogeneousCrush) {
    fe::Property p = solid_property(true);
    p.bulk_quadratic = p.bulk_linear = 0;
    double lowest = std::numeric_limits<double>::infinity();
    int negative = 0;
    for (double crush : {0.80, 0.84}) {
        FoamCrush rig(fe::Formulation::Solid8Full, 2, 8, 1.0, p);
        const int n = rig.model.node_count();
        const double lam = 1 - crush;
        for (int i = 0; i < n; ++i) rig.st.x[3 * static_cast<std::size_t>(i) + 2] *= lam;
        for (double& vv : rig.st.v) vv = 0;
        const double dtk = 1e-6, h = 1e-9;
        fe::FeState base = rig.st;
        fe::update_forces(rig.model, kFoamCurve, base, dtk);
        ASSERT_FALSE(base.failed) << base.failure;
        std::vector<int> dofs;
        for (int i = 0; i < n; ++i)
            if (!rig.st.prescribed[static_cast<std::size_t>(i)])
                for (int k = 0; k < 3; ++k) dofs.push_back(3 * i + k);
        const int m = static_cast<int>(dofs.size());
        Eigen::MatrixXd K(m, m);
        for (int a = 0; a < m; ++a) {
            fe::FeState s = rig.st;
            // x and v together: the hourglass-free element has no rate state, the material's
            // look-ahead only widens its modulus (which stresses do not use)
            s.x[static_cast<std::size_t>(dofs[a])] += h;
            s.v[static_cast<std::size_t>(dofs[a])] = h / dtk;
            fe::update_forces(rig.model, kFoamCurve, s, dtk);
            for (int b = 0; b < m; ++b) {
                const double df = s.f_int[static_cast<std::size_t>(dofs[b])] - base.f_int[static_cast<std::size_t>(dofs[b])];
                const double mass = std::sqrt(rig.model.mass[static_cast<std::size_t>(dofs[a] / 3)] *
                                              rig.model.mass[static_cast<std::size_t>(dofs[b] / 3)]);
                K(b, a) = df / h / mass;   // f_int: the element forces' resultant, K u
            }
        }
        const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Ks, Eigen::EigenvaluesOnly);
        const double low = eig.eigenvalues()(0);
        EXPECT_GT(low, 0.0) << "crush " << crush << ": a negative stiffness mode";
        lowest = std::min(lowest, low);
        for (int k = 0; k < m; ++k) negative += eig.eigenvalues()(k) < 0;
    }
    RecordProperty("lowest omega^2 (1/s^2)", std::to_string(lowest));
    occ_test::record(occ_test::current_test(), "negative stiffness modes at 80 % and 84 % crush (lowest omega^2 " +
                     std::to_string(lowest) + " 1/s^2)", negative, 0, "modes");
}

// The bulk viscosity against its closed form (solid8.cpp bulk_pressure, bounded_step). A cube
// of side L (ISOLIN, NU = 0: no lateral stress) whose top moves down at v, all nodes
// prescribed, so the motion is exactly uniaxial: height h(t) = L - v t, tr D = -v / h, the
// Courant length l = V / A_max = h, rho = rho0 L / h, c^2 = E / rho0. Its heat rate is
//   q |tr D| V = rho0 L (C_quad h |tr D| + C_lin c) |tr D|^2 L^2 h,
// integrated here by Simpson's rule. The kernels take the rate and the density at the step's
// middle and l at its end (the Courant length of the new geometry, as the step bound), a shift
// of v dt / 2 in l: relative v dt / (2 h) = 2.6e-5 per power of l, so up to 8e-5 (measured
// 4.7e-5, first order in dt; tolerance 1e-4). The heat is the internal
// energy with the viscosity on minus the same run with it off (the stored stress is the same).
// Pulled apart, the block makes no heat, bit for bit. The step: the viscosity's ratio
// r = rho0 l (C_quad l |tr D| + C_lin c) / (E dt_e) against dt_e, the undamped bound, gives
// dt = dt_e (sqrt(1 + r^2) - r) (LS-DYNA's l / (Q + sqrt(Q^2 + c^2)) for this element), to 1e-12.
TEST(Solid8, BulkViscosityHeatsAndDampsAsItsClosedForm) {
    const double L = 0.1, E = 1e6, rho0 = 1000, v = 5.0, T = 2e-3;   // to 10 % compression
    const int n = 2000;
    const double dt = T / n, c = std::sqrt(E / rho0);
    double worst_heat = 0, worst_step = 0;
    for (fe::Formulation f : {fe::Formulation::Solid8Reduced, fe::Formulation::Solid8Full}) {
        fe::BoxMesh b = fe::box_mesh(1, 1, 1, {L, L, L});
        auto run = [&](double speed, bool viscous, double* dt_ratio_check) {
            fe::Property p = solid_property(f == fe::Formulation::Solid8Full);
            if (!viscous) p.bulk_quadratic = p.bulk_linear = 0;
            FeRun r(fe::single_block_model(b.x, b.hexa, f, isolin(E, 0.0, rho0), p));
            for (int i = 0; i < r.model.node_count(); ++i) {
                r.st.prescribed[static_cast<std::size_t>(i)] = 1;
                r.st.v[3 * static_cast<std::size_t>(i) + 2] = r.model.x0[3 * static_cast<std::size_t>(i) + 2] > L / 2 ? -speed : 0.0;
            }
            for (int s = 0; s < n; ++s) r.step(dt);
            EXPECT_FALSE(r.st.failed) << r.st.failure;
            if (dt_ratio_check) *dt_ratio_check = r.st.dt_stable;
            return fe::energies(r.model, r.st).internal;
        };
        double dt_on = 0, dt_off = 0;
        const double heat = run(v, true, &dt_on) - run(v, false, &dt_off);
        double expect = 0;
        const int m = 20000;
        for (int k = 0; k <= m; ++k) {
            const double t = T * k / m, h = L - v * t, tr = v / h;
            const double w = (k == 0 || k == m) ? 1 : (k % 2 ? 4 : 2);
            expect += w * rho0 * L * (1.5 * h * tr + 0.06 * c) * tr * tr * L * L * h;
        }
        expect *= T / m / 3;
        const double rel = std::abs(heat - expect) / expect;
        EXPECT_LT(rel, 1e-4) << name_of(f) << ": heat " << heat << " J, closed form " << expect << " J";
        worst_heat = std::max(worst_heat, rel);
        EXPECT_EQ(run(-v, true, nullptr), run(-v, false, nullptr)) << name_of(f) << ": heat in expansion";
        // the last step's rates: l = h(T), |tr D| = v / h at the step's midpoint
        const double h1 = L - v * T, hm = L - v * (T - dt / 2), ntr = v / hm;
        const double r = rho0 * h1 * (1.5 * h1 * ntr + 0.06 * c) / (E * dt_off);
        const double ratio = dt_on / dt_off, ratio_expect = std::sqrt(1 + r * r) - r;
        EXPECT_NEAR(ratio, ratio_expect, 1e-12) << name_of(f);
        worst_step = std::max(worst_step, std::abs(ratio - ratio_expect));
    }
    occ_test::record(occ_test::current_test(), "bulk viscosity heat vs closed form", worst_heat, 1e-4, "relative");
    occ_test::record(occ_test::current_test(), "damped step ratio vs sqrt(1 + r^2) - r", worst_step, 1e-12, "absolute");
}
