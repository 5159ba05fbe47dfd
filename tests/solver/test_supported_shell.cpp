// Shell (SHELL4) nodes SUPPORTed on a body: they move with it and take its angular velocity,
// their mass is the body's, and the support clamps the shell's rotations (a root row of
// supported nodes makes a cantilever, not a pinned strip).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/model/compile.hpp"
#include "solver/hybrid_run.hpp"
#include "support/verification.hpp"

namespace fs = std::filesystem;
using namespace occ::solver;

namespace {

using occ_test::HybridRun;
using occ_test::TempDeck;


// A flat nx x ny mesh of QUAD4 in the plane z = z0 from (x0, y0), SHELL4 ISOLIN; node id
// 1 + i + (nx + 1) j. `supports` is the SUPPORT line(s), `body` the bodies and joints.
std::string plate_deck(int nx, int ny, double lx, double ly, double x0, double y0, double z0, double thick, double E,
                       double nu, const std::string& control, const std::string& body, const std::string& supports,
                       const std::string& after_fe = "", const std::string& tail = "") {
    std::ostringstream o;
    o.precision(17);
    o << "<MADYMO RELEASE=\"R2021\">\n" << control << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n" << body
      << "    <FE_MODEL ID=\"1\" NAME=\"Plate\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
            o << "      " << 1 + i + (nx + 1) * j << " " << x0 + lx * i / nx << " " << y0 + ly * j / ny << " " << z0 << "\n";
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.QUAD4\"><![CDATA[\n      | ID PART N1 N2 N3 N4 |\n";
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int n = 1 + i + (nx + 1) * j;
            o << "      " << 1 + i + nx * j << " 1 " << n << " " << n + 1 << " " << n + nx + 2 << " " << n + nx + 1 << "\n";
        }
    o << "      ]]></TABLE>\n"
      << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Steel\" DENSITY=\"7800\" E=\"" << E << "\" NU=\"" << nu << "\"/>\n"
      << "      <PROPERTY.SHELL4 ID=\"1\" NAME=\"Shell\" THICK=\"" << thick << "\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Plate_prt\" MATERIAL=\"Steel\" PROPERTY=\"Shell\"/>\n"
      << supports << "    </FE_MODEL>\n" << after_fe << "  </SYSTEM.MODEL>\n" << tail << "</MADYMO>\n";
    return o.str();
}


Vec3 node_x(const std::vector<double>& x, int n) {
    return {x[3 * static_cast<std::size_t>(n)], x[3 * static_cast<std::size_t>(n) + 1], x[3 * static_cast<std::size_t>(n) + 2]};
}

}  // namespace

// A 3 x 3 SHELL4 steel plate, every node supported on a free body spinning about a tilted axis
// (no gravity, RUNGE_KUTTA). Mass: body + plate exactly; the body's inertia about its new
// centre is the deck's (shifted) plus the nodes' point masses (independent recombination).
// Motion: each node sits at body_pos + R X0 after every multibody step (the secant velocity
// (x_body(t+h) - x(t)) / h summed over k cycles of h / k lands there up to k ulps of |x|:
// tolerance 1e-12 m on a 0.1 m plate), and st.omega of every node is the body's omega
// (the secant rate log(R(t+h) R(t)^T) / h, equal on all nodes). The plate stores no energy: within a step its nodes move on chords
// (strain ~ (omega h)^2 / 8), back to a rigid pose at the step's end; bound E V (omega h)^4 / 128
// relative to the kinetic energy (argued below). The body is torque-free, so its kinetic
// energy and angular momentum about the centre are constant (tolerance argued at the check).
TEST(SupportedShell, PlateOnSpinningBodyMovesRigidly) {
    const int nx = 3, ny = 3;
    const double lx = 0.1, ly = 0.1, x0 = 0.05, y0 = -0.05, z0 = 0.02, t = 0.005, E = 2e11, nu = 0.3;
    const double h = 1e-4, t_end = 0.1;
    std::ostringstream ctl, body;
    ctl << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << t_end << "\" TIME_STEP=\"" << h << "\" INT_MTH=\"RUNGE_KUTTA\"/>\n"
        << "  <CONTROL_OUTPUT TIME_STEP=\"0.01\"/>\n";
    body << "    <BODY.RIGID ID=\"1\" NAME=\"Base\" MASS=\"2\" CENTRE_OF_GRAVITY=\"0 0 0\" INERTIA=\"0.002 0.003 0.004 0 0 0\"/>\n"
         << "    <JOINT.FREE ID=\"1\" NAME=\"Base_jnt\"><CRDSYS_OBJECT_2.MB BODY=\"Base\"/></JOINT.FREE>\n"
         << "    <INITIAL.JOINT_VEL JOINT=\"Base_jnt\" V1=\"0.5\" V3=\"-0.2\" V4=\"15\" V5=\"-25\" V6=\"30\"/>\n";
    const int nn = (nx + 1) * (ny + 1);
    const std::string sup = "      <SUPPORT NAME=\"All\" BODY=\"Base\" NODE_LIST=\"1:" + std::to_string(nn) + "\"/>\n";
    TempDeck d(plate_deck(nx, ny, lx, ly, x0, y0, z0, t, E, nu, ctl.str(), body.str(), sup));
    HybridRun r(d.path);
    const Model& m = r.model;
    ASSERT_FALSE(r.fe.omega.empty());
    ASSERT_FALSE(m.fe.rot_inertia.empty());

    // Mass properties: the plate's mass and its nodes' point masses are on the body.
    const double plate = 7800 * lx * ly * t;
    double fe_total = 0;
    for (double x : m.fe.mass) fe_total += x;
    EXPECT_NEAR(fe_total, plate, 1e-12 * plate);
    const Body& b = m.bodies[0];
    EXPECT_NEAR(b.fe.mass, plate, 1e-12 * plate);
    EXPECT_NEAR(b.mass, 2 + plate, 1e-12);
    Vec3 c = Vec3::Zero();
    for (int n = 0; n < nn; ++n) c += m.fe.mass[static_cast<std::size_t>(n)] * node_x(m.fe.x0, n);
    c /= 2 + plate;   // the deck's centre is the origin
    EXPECT_LT((b.com - c).norm(), 1e-15);
    Mat3 I = Vec3(0.002, 0.003, 0.004).asDiagonal().toDenseMatrix() + 2 * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    double rot = 0;
    for (int n = 0; n < nn; ++n) {
        const Vec3 q = node_x(m.fe.x0, n) - c;
        I += m.fe.mass[static_cast<std::size_t>(n)] * (q.squaredNorm() * Mat3::Identity() - q * q.transpose());
        rot += m.fe.rot_inertia[static_cast<std::size_t>(n)];
    }
    const double ierr = (b.inertia - I).norm() / I.norm();
    occ_test::record(occ_test::current_test(), "body inertia vs deck + nodal point masses", ierr, 1e-12, "relative");
    EXPECT_LT(ierr, 1e-12);
    // The shell nodes' lumped rotational inertia (sum of rot_inertia) is not on the body: the
    // body carries the point masses only. It is recorded to show its size against the body's.
    occ_test::record(occ_test::current_test(), "shell rotational inertia not on the body (sum / trace I / 3)",
                     rot / (I.trace() / 3), 1.0, "ratio");

    // Momenta of the (torque-free) body about its centre.
    auto body_state = [&](Vec3& L, double& ke) {
        const Mat3& R = r.mb.body_rot[0];
        const Vec3& w = r.mb.body_omega[0];
        const Vec3 vc = r.mb.body_vel[0] + w.cross(R * b.com);
        const Mat3 Iw = R * b.inertia * R.transpose();
        L = Iw * w;
        ke = 0.5 * b.mass * vc.squaredNorm() + 0.5 * w.dot(Iw * w);
    };
    Vec3 L0;
    double ke0 = 0;
    body_state(L0, ke0);
    const double wmax = r.mb.body_omega[0].norm();
    ASSERT_GT(wmax, 40.0);
    double pos = 0, stored = 0, dl = 0, dke = 0;
    bool omega_equal = true;
    int cycles = 0;
    const int steps = static_cast<int>(std::lround(t_end / h));
    double wsec = 0, wbody = 0, wdot = 0;
    for (int s = 0; s < steps; ++s) {
        const Mat3 R0 = r.mb.body_rot[0];
        const Vec3 w0 = r.mb.body_omega[0];
        cycles = r.step();
        const Eigen::AngleAxisd aa(Mat3(r.mb.body_rot[0] * R0.transpose()));
        const Vec3 ws = aa.angle() / h * aa.axis();
        wdot = std::max(wdot, (r.mb.body_omega[0] - w0).norm());
        ASSERT_FALSE(r.fe.failed) << r.fe.failure;
        for (int n = 0; n < nn; ++n) {
            const Vec3 target = r.mb.body_pos[0] + r.mb.body_rot[0] * node_x(m.fe.x0, n);
            pos = std::max(pos, (node_x(r.fe.x, n) - target).norm());
            const Vec3 wn = node_x(r.fe.omega, n);
            wsec = std::max(wsec, (wn - ws).norm() / wmax);
            wbody = std::max(wbody, (wn - r.mb.body_omega[0]).norm());
            for (int k = 0; k < 3; ++k) omega_equal = omega_equal && r.fe.omega[3 * n + k] == r.fe.omega[k];
        }
        const fe::FeEnergies e = fe::energies(m.fe, r.fe);
        stored = std::max(stored, std::abs(e.internal + e.hourglass) / ke0);
        Vec3 L;
        double ke = 0;
        body_state(L, ke);
        dl = std::max(dl, (L - L0).norm() / L0.norm());
        dke = std::max(dke, std::abs(ke - ke0) / ke0);
    }
    EXPECT_GE(cycles, 1);
    occ_test::record(occ_test::current_test(), "node distance from its place on the body", pos, 1e-12, "m");
    EXPECT_LT(pos, 1e-12);
    EXPECT_TRUE(omega_equal) << "the supported shell nodes turn at different rates";
    // Their rate is the body's over the step (the secant rate of R(t) -> R(t+h), as the
    // positions' secant velocity): round-off of the axis-angle, 1e-12 of |omega|; and that
    // is the body's omega(t+h) up to the change of omega over the step (O(h domega/dt)).
    occ_test::record(occ_test::current_test(), "shell omega vs the body's secant rate", wsec, 1e-12, "of |omega|");
    EXPECT_LT(wsec, 1e-12);
    occ_test::record(occ_test::current_test(), "shell omega vs body omega(t+h) / its change over a step", wbody / wdot, 1.0,
                     "ratio");
    EXPECT_LT(wbody, wdot);
    // The chord's strain (omega h)^2 / 8 at most (half a step), E V eps^2 / 2 of energy.
    const double wh = wmax * h, bound = E * lx * ly * t * std::pow(wh * wh / 8, 2) / 2 / ke0;
    occ_test::record(occ_test::current_test(), "plate internal + hourglass energy", stored, bound, "of the kinetic energy");
    EXPECT_LT(stored, bound);
    // Not the RK4 error: without the support loads the same body keeps both to 2e-12. Within
    // a step the k cycles move the nodes on chords, strained by ~(omega h)^2 / 8; those
    // self-equilibrated reactions are applied at the nodes' step-end places on the body, which
    // leaves a small net torque (measured 3e-5 / 5e-5 over 0.1 s): 1e-4.
    occ_test::record(occ_test::current_test(), "body angular momentum drift", dl, 1e-4, "relative");
    occ_test::record(occ_test::current_test(), "body kinetic energy drift", dke, 1e-4, "relative");
    EXPECT_LT(dl, 1e-4);
    EXPECT_LT(dke, 1e-4);
}

// A cantilever strip (nx x 1 SHELL4) whose root row (x = 0) is supported on a body fixed in
// space, under gravity along -z, settled (INITIAL.FE_MODEL SETTLE_TIME) to its static state.
// With nu = 0 and one element across, it is the Euler-Bernoulli cantilever under a uniform
// load: w_tip = q L^4 / (8 E I) = 12 rho g L^4 / (8 E t^2). Errors: the one-point elements with
// lumped loads, O(1/nx^2) (nx = 20: ~0.3 %); Mindlin shear, (E/G)(t/L)^2/(3 kappa) = 1e-4;
// geometry, (w/L)^2 ~ 1e-6; the settling's residual motion (critically damped first mode,
// e^-omega1 T with omega1 T = 20): tolerance 1 %. With nu = 0.3 the one-element strip lies
// between the beam (E) and the plate strip (E / (1 - nu^2)): w between 0.99 x the plate's and
// 1.01 x the beam's. A support that held the root translations but left its rotations free
// would make a pinned strip, a mechanism: it would fall and never settle.
TEST(SupportedShell, RootRowSupportClampsTheStrip) {
    const int nx = 20;
    const double L = 0.2, bw = 0.02, t = 0.002, E = 2e11, rho = 7800, g = 9.81;
    // First bending mode omega1 = 1.875^2 sqrt(E t^2 / (12 rho)) / L^2; damping alpha = 2 omega1
    // (critical for that mode), settling over T = 20 / omega1.
    const double w1 = 1.875 * 1.875 * std::sqrt(E * t * t / (12 * rho)) / (L * L);
    const double T = 20 / w1;
    auto tip = [&](double nu, const std::string& name, double& w_root) {
        std::ostringstream ctl, tail, init;
        ctl.precision(17);
        init.precision(17);
        ctl << "  <CONTROL_ANALYSIS.TIME TIME_END=\"1e-3\" TIME_STEP=\"1e-5\"/>\n  <CONTROL_OUTPUT TIME_STEP=\"1e-4\"/>\n"
            << "  <FUNCTION.XY NAME=\"G\"><TABLE TYPE=\"XY_PAIR\"><![CDATA[\n | XI YI |\n 0 " << -g << "\n 1 " << -g
            << "\n ]]></TABLE></FUNCTION.XY>\n";
        const std::string body = "    <BODY.RIGID ID=\"1\" NAME=\"Wall\" MASS=\"1\" INERTIA=\"0.1 0.1 0.1 0 0 0\"/>\n"
                                 "    <JOINT.BRAC ID=\"1\" NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Wall\"/></JOINT.BRAC>\n";
        const std::string sup = "      <SUPPORT NAME=\"Root\" BODY=\"Wall\" NODE_LIST=\"1 " + std::to_string(nx + 2) + "\"/>\n";
        init << "    <INITIAL.FE_MODEL FE_MODEL=\"Plate\" SETTLE_TIME=\"" << T << "\" SETTLE_DAMPING=\"" << 2 * w1 << "\"/>\n";
        tail << "  <LOAD.SYSTEM_ACC NAME=\"Gravity\" AZ_FUNC=\"G\" SYSTEM_LIST=\"Sys\"/>\n";
        TempDeck d(plate_deck(nx, 1, L, bw, 0, 0, 0, t, E, nu, ctl.str(), body, sup, init.str(), tail.str()), name);
        HybridRun r(d.path);
        settle(r.model, r.mb, r.fe, r.c);
        EXPECT_FALSE(r.fe.failed) << r.fe.failure;
        // The first element's slope at the root: its rotation must be that of the clamp (0).
        w_root = (r.fe.x[3 * 1 + 2] + r.fe.x[3 * (nx + 2) + 2]) / 2;   // nodes 2 and nx + 3 (x = L / nx)
        return -(r.fe.x[3 * nx + 2] + r.fe.x[3 * (2 * nx + 1) + 2]) / 2;   // nodes nx + 1, 2 nx + 2 (x = L)
    };
    const double beam = 12 * rho * g * std::pow(L, 4) / (8 * E * t * t);
    double root0 = 0, root3 = 0;
    const double w0 = tip(0.0, "nu0.xml", root0);
    const double err = std::abs(w0 - beam) / beam;
    occ_test::record(occ_test::current_test(), "tip deflection error, nu = 0 (vs q L^4 / 8 E I)", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << w0 << " vs " << beam;
    // Clamped: the first node's deflection is the beam's w(L/nx) = q x^2 (6 L^2 - 4 L x + x^2) / (24 E I),
    // ~ (6 / nx^2) / 3 of the tip's; a pinned root would give a slope, w(L/nx) ~ w_tip / nx.
    const double xr = L / nx, wr = beam * 8 * xr * xr * (6 * L * L - 4 * L * xr + xr * xr) / (24 * std::pow(L, 4));
    const double root_err = std::abs(-root0 - wr) / wr;
    occ_test::record(occ_test::current_test(), "first-node deflection error (clamp), nu = 0", root_err, 0.1, "relative");
    EXPECT_LT(root_err, 0.1) << -root0 << " vs " << wr;
    const double w3 = tip(0.3, "nu03.xml", root3);
    const double plate = beam * (1 - 0.3 * 0.3);
    occ_test::record(occ_test::current_test(), "tip deflection nu = 0.3 / beam's", w3 / beam, 1.01, "ratio (>= 0.91 x 0.99)");
    EXPECT_GT(w3, 0.99 * plate);
    EXPECT_LT(w3, 1.01 * beam);
}
