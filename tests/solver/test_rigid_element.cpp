// RIGID_ELEMENT: groups of FE nodes moving as one rigid body (solver/fe/fe.cpp rigid_step,
// solver/model/compile_fe.cpp). A free one is a 6-dof body of its nodes' lumped masses; one
// with a supported node moves with that node's body. References: conservation laws, the
// lumped point masses' inertia in closed form, Euler's equations integrated here by RK4, and
// the fixed-free bar with a tip mass. Measured errors go to docs/verification.md.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/model/summary.hpp"
#include "solver/hybrid_run.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

using namespace occ::solver;
using occ::solver::testing::model_of;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Mesh {
    fe::BoxMesh box;
    std::vector<int> part;   // per element: PART id
};

std::string tables(const Mesh& m) { return occ_test::box_tables(m.box, m.part); }

// ---- a free block: 3 x 2 x 1 steel hexahedra, 0.3 x 0.2 x 0.1 m, off the origin ----
// Elements i = 0, 1 are part 1, i = 2 part 2; RIGID_ELEMENTs "A" (part 1) and "B" (part 2)
// share the face between them, so they are one rigid body.
const int kNx = 3, kNy = 2, kNz = 1;
const double kLx = 0.3, kLy = 0.2, kLz = 0.1, kRho = 7800;

std::string block_deck() {
    Mesh m{fe::box_mesh(kNx, kNy, kNz, {kLx, kLy, kLz}, {0.5, -0.2, 0.1}), {}};
    for (int e = 0; e < kNx * kNy * kNz; ++e) m.part.push_back(e % kNx == kNx - 1 ? 2 : 1);
    std::ostringstream o;
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.1\" TIME_STEP=\"1e-4\"/>\n"
      << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n"
      << "    <FE_MODEL ID=\"1\" NAME=\"Block\">\n"
      << tables(m)
      << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Steel\" DENSITY=\"" << kRho << "\" E=\"2e11\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 ID=\"1\" NAME=\"Solid\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Left\" MATERIAL=\"Steel\" PROPERTY=\"Solid\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Right\" MATERIAL=\"Steel\" PROPERTY=\"Solid\"/>\n"
      << "      <GROUP_FE NAME=\"Left_grp\" PART_LIST=\"Left\"/>\n"
      << "      <GROUP_FE NAME=\"Right_grp\" PART_LIST=\"Right\"/>\n"
      << "      <RIGID_ELEMENT NAME=\"A\" GROUP_LIST=\"Left_grp\"/>\n"
      << "      <RIGID_ELEMENT NAME=\"B\" GROUP_LIST=\"Right_grp\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n";
    return o.str();
}

// Second moment sum m x^2 (about the centre) of the lumped masses of a uniform line of n
// elements of total length l and mass M: the trapezoidal rule of the integral, exact for x^2
// up to its error term, M l^2 / 12 (1 + 2 / n^2).
double lumped_second_moment(double M, double l, int n) { return M * l * l / 12 * (1 + 2.0 / (n * n)); }

Mat3 block_inertia() {
    const double M = kRho * kLx * kLy * kLz;
    const double sx = lumped_second_moment(M, kLx, kNx), sy = lumped_second_moment(M, kLy, kNy),
                 sz = lumped_second_moment(M, kLz, kNz);
    return Vec3(sy + sz, sx + sz, sx + sy).asDiagonal();   // the masses are products of 1-D weights
}


// The elements' elastic stable step. A block wholly inside one rigid element computes no
// forces and has no step of its own (ElementBlock::inert); its rigid motion still needs a
// step, and this one keeps the tests' step-size arguments.
double elastic_step(const Model& model) {
    double best = std::numeric_limits<double>::infinity();
    for (int b = 0; b < static_cast<int>(model.fe.blocks.size()); ++b) {
        const fe::KernelContext ctx = fe::kernel_context(model.fe, model.functions, b);
        fe::BlockState bs;
        fe::init_block_state(ctx, model.fe.x0.data(), bs);
        fe::initial_time_steps(ctx, model.fe.x0.data(), bs);
        for (double d : bs.dt_crit) best = std::min(best, d);
    }
    return best;
}

struct FreeRun {
    Model model;
    fe::FeState st;
    explicit FreeRun(const std::string& tag) : model(model_of(block_deck(), tag)) {
        fe::init(model.fe, model.functions, st);
    }
    double dt() const { return std::isfinite(st.dt_stable) ? 0.9 * st.dt_stable : 0.9 * elastic_step(model); }
    void step(double h) {
        fe::step(model.fe, model.functions, st, h);
        ASSERT_FALSE(st.failed) << st.failure;
    }
    Vec3 x(int n) const { return {st.x[3 * n], st.x[3 * n + 1], st.x[3 * n + 2]}; }
};

}  // namespace

// The two RIGID_ELEMENTs are one body; its mass is the block's and its inertia that of the
// lumped point masses (closed form above); `check` lists it.
TEST(FeRigidElement, SharedNodesMergeAndMassPropertiesAreTheLumpedOnes) {
    const Model m = model_of(block_deck(), "merge");
    ASSERT_EQ(m.fe.rigid_elements.size(), 1u);
    const fe::RigidElement& r = m.fe.rigid_elements[0];
    EXPECT_TRUE(r.free);
    EXPECT_EQ(r.name, "/Sys/Block/A");
    ASSERT_EQ(r.merged.size(), 1u);
    EXPECT_EQ(r.merged[0], "/Sys/Block/B");
    EXPECT_EQ(r.nodes.size(), static_cast<std::size_t>(m.fe.node_count()));
    const double M = kRho * kLx * kLy * kLz;
    EXPECT_NEAR(r.mass, M, 1e-12 * M);
    EXPECT_LT((r.com0 - Vec3(0.5 + kLx / 2, -0.2 + kLy / 2, 0.1 + kLz / 2)).norm(), 1e-15);
    const double err = (r.inertia - block_inertia()).norm() / block_inertia().norm();
    occ_test::record(occ_test::current_test(), "inertia error", err, 1e-12, "relative");
    EXPECT_LT(err, 1e-12);
    const std::string s = model_summary(m);
    EXPECT_NE(s.find("/Sys/Block/A + B: 24 nodes, 46.8 kg, centre of mass 0.65 -0.1 0.15 m, free"), std::string::npos) << s;
}

// 1. A free rigid block thrown with a spin: no force acts, so the linear momentum m V, the
// angular momentum about the origin m c x V + L and the kinetic energy are constant, and the
// node distances too. The update keeps L and the rotational energy exactly (Simo & Wong's
// midpoint rule), the distances by construction (x = c + R offset): only round-off remains,
// about 1e-16 per step, growing like sqrt(steps) (2e4 steps): tolerance 1e-12.
TEST(FeRigidElement, FreeBodyKeepsMomentaEnergyAndDistances) {
    FreeRun r("free");
    const Vec3 v0(1.0, -0.5, 0.3), w0(20, 35, -10);
    fe::set_rigid_velocity(r.model.fe, r.st, 0, v0, w0);
    const fe::RigidElement& re = r.model.fe.rigid_elements[0];
    auto momentum = [&] { return Vec3(re.mass * r.st.rigid_v[0]); };
    auto angular = [&] { return Vec3(re.mass * r.st.rigid_c[0].cross(r.st.rigid_v[0]) + r.st.rigid_l[0]); };
    const Vec3 p0 = momentum(), h0 = angular();
    const double e0 = fe::energies(r.model.fe, r.st).kinetic;
    EXPECT_NEAR(e0, 0.5 * re.mass * v0.squaredNorm() + 0.5 * w0.dot(block_inertia() * w0), 1e-12 * e0);
    const int n = r.model.fe.node_count();
    std::vector<double> d0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) d0.push_back((r.x(i) - r.x(j)).norm());
    const double dt = r.dt();
    const int steps = static_cast<int>(std::lround(0.3 / dt));   // ~ 1.5 turns
    double dp = 0, dh = 0, de = 0, dd = 0, balance = 0, turned = 0;
    for (int s = 1; s <= steps; ++s) {
        r.step(dt);
        turned += r.st.rigid_omega[0].norm() * dt;
        if (s % 100 && s != steps) continue;
        dp = std::max(dp, (momentum() - p0).norm() / p0.norm());
        dh = std::max(dh, (angular() - h0).norm() / h0.norm());
        const fe::FeEnergies e = fe::energies(r.model.fe, r.st);
        de = std::max(de, std::abs(e.kinetic - e0) / e0);
        balance = std::max(balance, std::abs(e.balance_error() - e0) / e0);   // starts at e0 (set by hand)
        std::size_t k = 0;
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) dd = std::max(dd, std::abs((r.x(i) - r.x(j)).norm() - d0[k++]) / kLx);
    }
    EXPECT_GT(turned, 2 * kPi);   // it really turned (|w0| = 41.5 rad/s for 0.3 s)
    for (auto [what, value] : {std::pair{"linear momentum drift", dp}, {"angular momentum drift", dh},
                               {"kinetic energy drift", de}, {"node distance drift", dd}, {"energy balance drift", balance}}) {
        occ_test::record(occ_test::current_test(), what, value, 1e-12, "relative");
        EXPECT_LT(value, 1e-12) << what;
    }
    // The internal forces of the block's own elements stay at round-off (rigid motion is
    // exact for the kernels with the chord velocities): the elements store no energy.
    const fe::FeEnergies e = fe::energies(r.model.fe, r.st);
    EXPECT_LT(std::abs(e.internal + e.hourglass), 1e-12 * e0);
}

namespace {

// Euler's equations of the torque-free body in its frame, J w' = (J w) x w, by RK4.
Vec3 euler_rate(const Mat3& J, const Mat3& Jinv, const Vec3& w) { return Jinv * (J * w).cross(w); }
Vec3 rk4(const Mat3& J, const Mat3& Jinv, const Vec3& w, double h) {
    const Vec3 k1 = euler_rate(J, Jinv, w), k2 = euler_rate(J, Jinv, w + h / 2 * k1), k3 = euler_rate(J, Jinv, w + h / 2 * k2),
               k4 = euler_rate(J, Jinv, w + h * k3);
    return w + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// Largest |w_body(t_n) - w_ref(t_n)| / |w0| over [0, T] with FE step h; w_body = J^-1 R^T L
// of the solver, w_ref Euler's equations with the closed-form J, RK4 at h / 8.
double spin_error(double T, double h_fraction, double* h_out = nullptr) {
    FreeRun r("spin");
    const double h = h_fraction * r.dt();
    if (h_out) *h_out = h;
    const Vec3 w0(1, 30, 1);   // near the intermediate axis (y): it flips
    fe::set_rigid_velocity(r.model.fe, r.st, 0, Vec3::Zero(), w0);
    const Mat3 J = block_inertia(), Jinv = J.inverse();
    Vec3 w = w0;
    double worst = 0, min_wy = w0.y();
    const int steps = static_cast<int>(std::lround(T / h));
    for (int s = 1; s <= steps; ++s) {
        r.step(h);
        for (int k = 0; k < 8; ++k) w = rk4(J, Jinv, w, h / 8);
        const Mat3 R = r.st.rigid_q[0].toRotationMatrix();
        const Vec3 wb = R.transpose() * fe::rigid_angular_velocity(r.model.fe, r.st, 0);
        worst = std::max(worst, (wb - w).norm() / w0.norm());
        min_wy = std::min(min_wy, w.y());
    }
    EXPECT_LT(min_wy, -0.9 * w0.y());   // the reference flipped (Dzhanibekov): a demanding case
    return worst;
}

}  // namespace

// 2. Torque-free asymmetric body spun near its intermediate axis, w0 = (1, 30, 1) rad/s: over
// T = 1.4 s it flips (w_y from +30 to below -27 rad/s; Dzhanibekov). The solver's body-frame
// angular velocity against Euler's equations. The rotation update is a midpoint rule, second
// order: halving the step must divide the error by 4 (accepted 3 to 5). Its size: a local
// error below (|w| h)^3 per step gives (|w| h)^2 |w| T, which the flip's instability can
// amplify at most by |w0| / |w0_perpendicular| = 21 before it saturates: that bound.
TEST(FeRigidElement, TorqueFreeSpinFollowsEulersEquations) {
    const double T = 1.4;
    double h = 0;
    const double e1 = spin_error(T, 1.0, &h), e2 = spin_error(T, 0.5);
    const double w = std::sqrt(902.0), bound = (w * h) * (w * h) * w * T * w / std::sqrt(2.0);
    occ_test::record(occ_test::current_test(), "angular velocity error (FE step)", e1, bound, "of |w0|");
    occ_test::record(occ_test::current_test(), "error ratio at half the step (second order: 4)", std::abs(e1 / e2 - 4), 1,
                     "|ratio - 4|");
    EXPECT_LT(e1, bound);
    EXPECT_GT(e1 / e2, 3.0);
    EXPECT_LT(e1 / e2, 5.0);
}

namespace {

// ---- a rigid mass on an elastic bar: the bar (nx hexahedra along x, nu = 0) is supported at
// x = 0 on a fixed body; PART 2, a dense block beyond x = L, is a RIGID_ELEMENT ----
const int kBar = 10, kBlock = 2;
const double kL = 0.5, kA = 0.05, kE = 1e7, kRhoBar = 1000, kRhoBlock = 1e5;

std::string spring_deck() {
    const double h = kL / kBar;
    Mesh m{fe::box_mesh(kBar + kBlock, 1, 1, {h * (kBar + kBlock), kA, kA}, {0, -kA / 2, -kA / 2}), {}};
    for (int e = 0; e < kBar + kBlock; ++e) m.part.push_back(e < kBar ? 1 : 2);
    std::string root;
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= 1; ++j) root += (root.empty() ? "" : " ") + std::to_string(m.box.node(0, j, k) + 1);
    std::ostringstream o;
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"1\" TIME_STEP=\"2e-4\"/>\n"
      << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n"
      << "    <BODY.RIGID ID=\"1\" NAME=\"Wall\" MASS=\"1\" INERTIA=\"0.1 0.1 0.1 0 0 0\"/>\n"
      << "    <JOINT.BRAC ID=\"1\" NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Wall\"/></JOINT.BRAC>\n"
      << "    <FE_MODEL ID=\"1\" NAME=\"Bar\">\n"
      << tables(m)
      << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Rubber\" DENSITY=\"" << kRhoBar << "\" E=\"" << kE << "\" NU=\"0\"/>\n"
      << "      <MATERIAL.ISOLIN ID=\"2\" NAME=\"Heavy\" DENSITY=\"" << kRhoBlock << "\" E=\"" << kE << "\" NU=\"0\"/>\n"
      << "      <PROPERTY.SOLID8 ID=\"1\" NAME=\"Solid\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Bar_prt\" MATERIAL=\"Rubber\" PROPERTY=\"Solid\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Mass_prt\" MATERIAL=\"Heavy\" PROPERTY=\"Solid\"/>\n"
      << "      <GROUP_FE NAME=\"Mass_grp\" PART_LIST=\"Mass_prt\"/>\n"
      << "      <RIGID_ELEMENT NAME=\"Mass_rig\" GROUP_LIST=\"Mass_grp\"/>\n"
      << "      <SUPPORT NAME=\"Root\" BODY=\"Wall\" NODE_LIST=\"" << root << "\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n";
    return o.str();
}


}  // namespace

// 3. The rigid block on the bar, thrown along the bar at 0.1 m/s: a mass on a spring. Closed
// form: the fixed-free bar (mass m_bar, wave speed c) with a tip mass M vibrates at
// omega = beta c / L with beta tan(beta) = m_bar / M (the exact continuum frequency; Rayleigh's
// k / (M + m_bar / 3) is within 3e-5 of it here, m_bar / M = 0.05). M is the block's mass:
// the bar's nodes on the interface carry the bar's own mass. What separates the model from it:
// the lumped bar (the trapezoidal rule of the bar's kinetic energy, relative error
// (m_bar / 3M) (1 / 2 nx^2) ~ 1e-4 on omega^2), the central difference ((omega dt)^2 / 24 ~ 1e-5),
// the weakly excited higher bar modes (their frequency ~ 15 x omega moves the zero crossings,
// averaged over 6 periods) and the 2 % of the last bar element's mass that is rigid (the
// interface nodes' half of it, as the continuum puts it in the bar): tolerance 0.5 %.
// Energy balance (kinetic + internal + hourglass - external work) within 1 % of the start: the
// kinetic energy is of the mid-step velocities (t + dt/2), the internal of t + dt, a stagger of
// order omega dt / 2 = 0.4 % of the energy that halves with the step (measured), not a drift.
TEST(FeRigidElement, MassOnElasticBarHasTheSpringMassFrequency) {
    occ_test::HybridRun r(model_of(spring_deck(), "spring"));
    ASSERT_EQ(r.model.fe.rigid_elements.size(), 1u);
    const fe::RigidElement& re = r.model.fe.rigid_elements[0];
    ASSERT_TRUE(re.free);
    const double m_bar = kRhoBar * kL * kA * kA, M = kRhoBlock * (kL / kBar * kBlock) * kA * kA;
    // The rigid element: the block and the interface nodes' share of the last bar element.
    EXPECT_NEAR(re.mass, M + m_bar / kBar / 2, 1e-12 * M);
    const double v0 = 0.1;
    fe::set_rigid_velocity(r.model.fe, r.fe, 0, Vec3(v0, 0, 0), Vec3::Zero());
    const double e0 = fe::energies(r.model.fe, r.fe).kinetic;
    // beta tan beta = m_bar / M by Newton.
    double beta = std::sqrt(m_bar / M);
    for (int i = 0; i < 50; ++i) beta -= (beta * std::tan(beta) - m_bar / M) / (std::tan(beta) + beta / std::pow(std::cos(beta), 2));
    const double c = std::sqrt(kE / kRhoBar), omega = beta * c / kL;
    const double rayleigh = std::sqrt(kE * kA * kA / kL / (M + m_bar / 3));
    const double period = 2 * kPi / omega;
    double u_prev = 0, t_prev = 0, balance = 0;
    std::vector<double> up;   // upward zero crossings of the centre's displacement
    const double h = r.model.control.time_step;
    const int steps = static_cast<int>(std::lround(6.3 * period / h));
    for (int s = 1; s <= steps; ++s) {
        r.step();
        const double t = s * h, u = r.fe.rigid_c[0].x() - re.com0.x();
        if (u_prev < 0 && u >= 0) up.push_back(t_prev + (t - t_prev) * (-u_prev) / (u - u_prev));
        u_prev = u;
        t_prev = t;
        balance = std::max(balance, std::abs(fe::energies(r.model.fe, r.fe).balance_error() - e0) / e0);
    }
    ASSERT_GE(up.size(), 6u);
    const double measured = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
    const double err = std::abs(measured - period) / period;
    occ_test::record(occ_test::current_test(), "period error (bar with tip mass, beta tan beta = m_bar / M)", err, 5e-3,
                     "relative");
    occ_test::record(occ_test::current_test(), "Rayleigh frequency against the exact one", std::abs(rayleigh - omega) / omega,
                     1e-4, "relative");
    occ_test::record(occ_test::current_test(), "energy balance defect", balance, 0.01, "of the initial kinetic energy");
    EXPECT_LT(err, 5e-3);
    EXPECT_LT(std::abs(rayleigh - omega) / omega, 1e-4);
    EXPECT_LT(balance, 0.01);
    // The block stays rigid while the bar deforms; the bar stored energy (it worked as a spring).
    EXPECT_GT(fe::energies(r.model.fe, r.fe).internal, 0.0);
    // The heavy block's elements lie inside the rigid element: they set no step, the bar does.
    for (const fe::ElementBlock& b : r.model.fe.blocks)
        EXPECT_EQ(b.inert, r.model.fe.parts[static_cast<std::size_t>(b.part)].name.find("Mass_prt") != std::string::npos);
    Model bar_only = r.model;
    for (fe::ElementBlock& b : bar_only.fe.blocks) b.inert = false;   // as before: the block counted too
    fe::FeState with_block;
    fe::init(bar_only.fe, bar_only.functions, with_block);
    fe::FeState now;
    fe::init(r.model.fe, r.model.functions, now);
    EXPECT_GE(now.dt_stable, with_block.dt_stable);
}

// 4. A RIGID_ELEMENT with a supported node moves with that body. The bar of the spring deck
// on a FREE body thrown at 1 m/s, the body's SUPPORT on the first face and a RIGID_ELEMENT of
// the first two node layers: both layers are then supported (their mass is the body's: total
// mass conserved exactly), and the second layer keeps its place in the body frame (1e-9, as
// the supports of FeCoupling do).
TEST(FeRigidElement, SupportedNodeTakesTheRigidElementOntoItsBody) {
    std::string deck = spring_deck();
    auto replace = [&](const std::string& a, const std::string& b) {
        const auto at = deck.find(a);
        ASSERT_NE(at, std::string::npos) << a;
        deck.replace(at, a.size(), b);
    };
    replace("<JOINT.BRAC ID=\"1\" NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Wall\"/></JOINT.BRAC>",
            "<JOINT.FREE ID=\"1\" NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Wall\"/></JOINT.FREE>\n"
            "    <INITIAL.JOINT_VEL JOINT=\"Fix\" V1=\"1\" V2=\"0.5\"/>");
    // Layers i = 0 and 1 of the bar (box_mesh numbering: node(i, j, k) = i + 13 (j + 2 k)).
    std::string layers;
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= 1; ++j)
            for (int i = 0; i <= 1; ++i) layers += (layers.empty() ? "" : " ") + std::to_string(i + 13 * (j + 2 * k) + 1);
    replace("      <RIGID_ELEMENT NAME=\"Mass_rig\"",
            "      <GROUP_FE NAME=\"Root_grp\" NODE_LIST=\"" + layers + "\"/>\n"
            "      <RIGID_ELEMENT NAME=\"Root_rig\" GROUP_LIST=\"Root_grp\"/>\n      <RIGID_ELEMENT NAME=\"Mass_rig\"");
    occ_test::HybridRun r(model_of(deck, "onbody"));
    const Model& m = r.model;
    ASSERT_EQ(m.fe.rigid_elements.size(), 2u);
    const fe::RigidElement& on = m.fe.rigid_elements[0];
    EXPECT_FALSE(on.free);
    EXPECT_EQ(on.body, 0);
    EXPECT_TRUE(m.fe.rigid_elements[1].free);
    const double m_bar = kRhoBar * kL * kA * kA, me = m_bar / kBar, M = kRhoBlock * (kL / kBar * kBlock) * kA * kA;
    EXPECT_NEAR(m.bodies[0].fe.mass, me / 2 + me, 1e-12);   // layer 0 (half an element) and layer 1 (one)
    double free_mass = 0;
    for (int n = 0; n < m.fe.node_count(); ++n)
        if (!m.fe.node_supported[static_cast<std::size_t>(n)]) free_mass += m.fe.mass[static_cast<std::size_t>(n)];
    EXPECT_NEAR(m.bodies[0].mass + free_mass, 1 + m_bar + M, 1e-12 * M);
    const std::string s = model_summary(m);
    EXPECT_NE(s.find("/Sys/Bar/Root_rig: 8 nodes"), std::string::npos) << s;
    EXPECT_NE(s.find("on /Sys/Wall"), std::string::npos) << s;
    // The second layer rides on the body.
    std::vector<int> second;
    for (int k = 0; k <= 1; ++k)
        for (int j = 0; j <= 1; ++j) second.push_back(1 + 13 * (j + 2 * k));
    std::vector<Vec3> local;
    for (int n : second) local.push_back(Vec3(m.fe.x0[3 * n], m.fe.x0[3 * n + 1], m.fe.x0[3 * n + 2]) - r.mb.body_pos[0]);
    double drift = 0;
    for (int step = 0; step < 500; ++step) {
        r.step();
        for (std::size_t i = 0; i < second.size(); ++i) {
            const auto n = static_cast<std::size_t>(second[i]);
            const Vec3 x(r.fe.x[3 * n], r.fe.x[3 * n + 1], r.fe.x[3 * n + 2]);
            drift = std::max(drift, (r.mb.body_rot[0].transpose() * (x - r.mb.body_pos[0]) - local[i]).norm());
        }
    }
    EXPECT_GT(r.mb.body_pos[0].norm(), 5e-3);   // it moved (dragging the bar and the 25 kg block)
    occ_test::record(occ_test::current_test(), "supported rigid node off its place on the body", drift, 1e-9, "m");
    EXPECT_LT(drift, 1e-9);
}

// The pre-stressed start (INITIAL.FE_MODEL) settles the rigid element too (the same mass
// damping on its centre and angular momentum): pulled along the bar by an acceleration g, the
// mass ends at the static elongation g L (M + m_bar / 2) / (E A), which the lumped nodal
// values reproduce exactly for this 1-D problem; the strain is 0.2 %, so large-deformation
// kinematics change it by ~0.1 %, and the settling leaves e^-10 of the motion: tolerance 1 %.
// It starts at rest.
TEST(FeRigidElement, SettlesToTheStaticElongation) {
    const double g = 2.0;
    std::string deck = spring_deck();
    deck.insert(deck.find("    <FE_MODEL"), "    <INITIAL.FE_MODEL FE_MODEL=\"Bar\" SETTLE_TIME=\"1\"/>\n");
    deck += occ::solver::testing::constant("G", g) + "  <LOAD.SYSTEM_ACC NAME=\"Pull\" AX_FUNC=\"G\" SYSTEM_LIST=\"Sys\"/>\n";
    occ_test::HybridRun r(model_of(deck, "settle"));
    occ::solver::settle(r.model, r.mb, r.fe, r.c);
    const double m_bar = kRhoBar * kL * kA * kA, M = kRhoBlock * (kL / kBar * kBlock) * kA * kA;
    const double expected = g * kL * (M + m_bar / 2) / (kE * kA * kA);
    const double u = r.fe.rigid_c[0].x() - r.model.fe.rigid_elements[0].com0.x();
    const double err = std::abs(u - expected) / expected;
    occ_test::record(occ_test::current_test(), "settled elongation error", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << u << " " << expected;
    EXPECT_EQ(r.fe.rigid_v[0].norm() + r.fe.rigid_l[0].norm(), 0.0);
}

// Errors name the RIGID_ELEMENT's line: supported on two bodies, no mass, a line of nodes.
TEST(FeRigidElement, RefusedRigidElementsNameTheirLine) {
    auto error_of = [](const std::string& body) {
        try {
            model_of(body, "bad");
        } catch (const occ::UserError& e) {
            return std::string(e.what());
        }
        return std::string("compiled");
    };
    // The block's group with a second body supporting its far face.
    std::string two = spring_deck();
    two.insert(two.find("    <FE_MODEL"),
               "    <BODY.RIGID ID=\"2\" NAME=\"Other\" MASS=\"1\" INERTIA=\"0.1 0.1 0.1 0 0 0\"/>\n"
               "    <JOINT.BRAC ID=\"2\" NAME=\"Fix2\"><CRDSYS_OBJECT_2.MB BODY=\"Other\"/></JOINT.BRAC>\n");
    two.insert(two.find("    </FE_MODEL>"), "      <SUPPORT NAME=\"Far\" BODY=\"Other\" NODE_LIST=\"13\"/>\n"
                                           "      <SUPPORT NAME=\"Near\" BODY=\"Wall\" NODE_LIST=\"12\"/>\n");
    const std::string e = error_of(two);
    EXPECT_NE(e.find("RIGID_ELEMENT \"Mass_rig\": node 12 is supported on BODY \"Wall\""), std::string::npos) << e;
    EXPECT_NE(e.find("node 13 on BODY \"Other\""), std::string::npos) << e;
    EXPECT_NE(e.find("one body"), std::string::npos) << e;
    EXPECT_EQ(e.rfind("bad.xml:", 0), 0u) << e;
}

// A free rigid plate of SHELL4 elements: the shell nodes' rotational inertia is part of the
// body's (on the diagonal), their omega is the body's, and a spin about a tilted axis keeps the
// kinetic energy and the angular momentum to round-off while the shells store no energy
// (a rigid rotation bends nothing). Tolerance as the block's (1e-12).
TEST(FeRigidElement, ShellPlateSpinsRigidly) {
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.1\" TIME_STEP=\"1e-4\"/>\n"
      << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n    <FE_MODEL ID=\"1\" NAME=\"Plate\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 2; ++i) o << "      " << 1 + i + 3 * j << " " << 0.1 * i << " " << 0.05 * j << " 0\n";
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.QUAD4\"><![CDATA[\n      | ID PART N1 N2 N3 N4 |\n";
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const int n = 1 + i + 3 * j;
            o << "      " << 1 + i + 2 * j << " 1 " << n << " " << n + 1 << " " << n + 4 << " " << n + 3 << "\n";
        }
    o << "      ]]></TABLE>\n"
      << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Steel\" DENSITY=\"7800\" E=\"2e11\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SHELL4 ID=\"1\" NAME=\"Shell\" THICK=\"0.005\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Plate_prt\" MATERIAL=\"Steel\" PROPERTY=\"Shell\"/>\n"
      << "      <GROUP_FE NAME=\"All\" PART_LIST=\"Plate_prt\"/>\n"
      << "      <RIGID_ELEMENT NAME=\"Plate_rig\" GROUP_LIST=\"All\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n";
    Model m = model_of(o.str(), "plate");
    ASSERT_FALSE(m.fe.rot_inertia.empty());
    const fe::RigidElement& re = m.fe.rigid_elements[0];
    {   // the inertia: point masses + the rotational inertia of the shell nodes
        double rot = 0;
        for (double I : m.fe.rot_inertia) rot += I;
        Mat3 J = Mat3::Zero();
        for (int n = 0; n < m.fe.node_count(); ++n) {
            const Vec3 r = Vec3(m.fe.x0[3 * n], m.fe.x0[3 * n + 1], m.fe.x0[3 * n + 2]) - re.com0;
            J += m.fe.mass[static_cast<std::size_t>(n)] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
        }
        EXPECT_LT((re.inertia - J - rot * Mat3::Identity()).norm(), 1e-14 * J.norm());
    }
    fe::FeState st;
    fe::init(m.fe, m.functions, st);
    fe::set_rigid_velocity(m.fe, st, 0, Vec3(0.2, 0, -0.1), Vec3(15, -25, 30));
    const double e0 = fe::energies(m.fe, st).kinetic;
    const Vec3 l0 = st.rigid_l[0];
    // its elements lie inside the rigid element: they compute nothing and set no step
    EXPECT_TRUE(m.fe.blocks[0].inert);
    EXPECT_FALSE(std::isfinite(st.dt_stable));
    const double dt = 0.9 * elastic_step(m);
    double de = 0, stored = 0;
    for (int s = 0; s < 5000; ++s) {
        fe::step(m.fe, m.functions, st, dt);
        ASSERT_FALSE(st.failed) << st.failure;
        const fe::FeEnergies e = fe::energies(m.fe, st);
        de = std::max(de, std::abs(e.kinetic - e0) / e0);
        stored = std::max(stored, std::abs(e.internal + e.hourglass) / e0);
    }
    EXPECT_LT((st.rigid_l[0] - l0).norm(), 1e-12 * l0.norm());
    occ_test::record(occ_test::current_test(), "kinetic energy drift", de, 1e-12, "relative");
    EXPECT_LT(de, 1e-12);
    EXPECT_LT(stored, 1e-12);
    // Its shell nodes turn with it.
    for (int k = 0; k < 3; ++k) EXPECT_EQ(st.omega[3 * 4 + k], st.rigid_omega[0][k]);
}
