// CONTACT.MB_FE against independent references: a rigid plate (a body on a translational
// joint) strikes an FE foam block standing on a fixed base. The block is a column of
// uniaxial stress (FOAM has no lateral coupling and the plate is frictionless), so the
// one-dimensional solution from the foam's curve is the reference:
//   M x'' = -F,  F = A0 |sigma_N(ln(1 - u / L0))|,  x = u + F / (A0 k_s)
// (x the plate's travel since touching, u the block's crush, sigma_N the nominal stress against
// log strain of the deck's curve, k_s the contact's STRESS stiffness in series), integrated
// here with RK4 at a step 20 times finer than the run's. Each tolerance is argued next to it.
#include <random>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "solver/contact/contact_fe.hpp"
#include "solver/coupling.hpp"
#include "solver/hybrid_run.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

using namespace occ::solver;
using occ::solver::testing::model_of;

namespace {

struct Crush {
    int n = 4;                      // elements per edge of the cube
    double L = 0.05;                // edge (m)
    double density = 360;           // the DoTSID arm foam's
    double mass = 10;               // plate (kg)
    double v0 = 2;                  // plate speed (m/s)
    double gap = 5e-4;              // plate above the block at t = 0 (m)
    double k_s = 1e10;              // contact stress per penetration (Pa/m)
    // contact stress per penetration rate (Pa s/m): half the critical damping of a top node on its
    // contact spring (c = 2 sqrt(k_s A m) per node; A / m is the same for every top node). Undamped,
    // the light top nodes chatter on the stiff springs at about 10 kHz with +-50 % of the force
    // (measured): the plate's motion averages it out, a force output shows it. Damping, as decks use
    // it, takes it out; its loss is in the rebound speed, within the tolerance below (measured 1e-4).
    double damping = 1.5e5;
    double h = 2e-5;                // multibody step (s)
    double t_end = 0.08;
    std::string contact_attrs;      // extra CONTACT.MB_FE attributes
    std::string chr = "Plate_chr";  // CONTACT_FORCE.CHAR CHAR ("" none: the material's penalty)
    bool cylinder_face = false;     // the plate's surface: the end face of a SURFACE.CYLINDER (radius 0.1 m)
    std::string foam_attrs;         // extra MATERIAL.FOAM attributes (hysteresis)
    std::string fe_control;         // CONTROL_FE_TIME_STEP attributes ("" none)
};

// The figure B.3 foam (nominal stress against log strain), as in the FE tests.
const char* kFoamRows = "-2.0 -16e6\n-1.2 -1.0e6\n-0.6 -0.2e6\n-0.05 -0.1e6\n0 0\n";

std::string crush_deck(const Crush& c) {
    const fe::BoxMesh mesh = fe::box_mesh(c.n, c.n, c.n, {c.L, c.L, c.L}, {-c.L / 2, -c.L / 2, 0});
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << c.t_end << "\" TIME_STEP=\"" << c.h << "\" INT_MTH=\"EULER\"/>\n"
      << "  <CONTROL_OUTPUT TIME_STEP=\"" << 5 * c.h << "\"/>\n"
      << occ::solver::testing::function("foam_curve", kFoamRows)
      << occ::solver::testing::function("contact_stress", "0 0\n1 " + std::to_string(c.k_s) + "\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"Plate_chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"contact_stress\" DAMP_COEF=\"" << c.damping << "\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"Rig\">\n"
      << "    <BODY.RIGID NAME=\"Base\" MASS=\"1\" INERTIA=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
      << "    <JOINT.BRAC NAME=\"Base_jnt\"><CRDSYS_OBJECT_2.MB BODY=\"Base\"/></JOINT.BRAC>\n"
      << "    <BODY.RIGID NAME=\"Plate\" MASS=\"" << c.mass << "\" INERTIA=\"0.01 0.01 0.01 0 0 0\"/>\n"
      << "    <ORIENTATION.SUCCESSIVE_ROT NAME=\"Down\" AXIS_1=\"Y\" R1=\"pi/2\"/>\n"
      << "    <JOINT.TRAN NAME=\"Plate_jnt\"><CRDSYS_OBJECT_1.MB POS=\"0 0 " << c.L + c.gap
      << "\" ORIENT=\"Down\"/><CRDSYS_OBJECT_2.MB BODY=\"Plate\" ORIENT=\"Down\"/></JOINT.TRAN>\n"
      << "    <INITIAL.JOINT_VEL JOINT=\"Plate_jnt\" V1=\"" << c.v0 << "\"/>\n"
      // normal (P2 - P1) x (P3 - P1) = -z: towards the block
      << (c.cylinder_face   // its axis turned down (local x to -z), above the body's origin, its lower face there
              ? "    <SURFACE.CYLINDER NAME=\"Plate_srf\" RADIUS=\"0.1\" LENGTH=\"0.04\"><CRDSYS_OBJECT_1.MB BODY=\"Plate\" POS=\"0 0 0.02\" ORIENT=\"Down\"/></SURFACE.CYLINDER>\n"
              : "    <SURFACE.PLANE NAME=\"Plate_srf\" BODY=\"Plate\" POINT_1=\"-0.1 -0.1 0\" POINT_2=\"-0.1 0.1 0\" POINT_3=\"0.1 -0.1 0\"/>\n")
      << "    <FE_MODEL NAME=\"Foam_fem\">\n"
      << (c.fe_control.empty() ? "" : "      <CONTROL_FE_TIME_STEP " + c.fe_control + "/>\n")
      << occ_test::box_tables(mesh)
      << "      <MATERIAL.FOAM NAME=\"Foam_mat\" DENSITY=\"" << c.density << "\" LOAD_FUNC=\"foam_curve\" " << c.foam_attrs << "/>\n"
      // no bulk viscosity: the reference is elastic (its heat would be 0.2 % of the work at 2 m/s)
      << "      <PROPERTY.SOLID8 NAME=\"Solid_prp\" BULK_VISC_QUAD=\"0\" BULK_VISC_LIN=\"0\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Foam_prt\" MATERIAL=\"Foam_mat\" PROPERTY=\"Solid_prp\"/>\n"
      << "      <GROUP_FE NAME=\"Foam_grp\" PART_LIST=\"Foam_prt\"/>\n"
      << "      <SUPPORT NAME=\"Base_sup\" BODY=\"Base\" NODE_LIST=\"";
    for (int j = 0; j <= c.n; ++j)
        for (int i = 0; i <= c.n; ++i) o << (i || j ? " " : "") << mesh.node(i, j, 0) + 1;
    o << "\"/>\n    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.MB_FE NAME=\"Crush\" MASTER_SURFACE=\"/Rig/Plate_srf\" SLAVE_SURFACE=\"/Rig/Foam_fem/Foam_grp\" " << c.contact_attrs << ">\n"
      << (c.chr.empty() ? "" : "    <CONTACT_FORCE.CHAR CHAR=\"" + c.chr + "\"/>\n") << "  </CONTACT.MB_FE>\n"
      << "  <OUTPUT_CONTACT NAME=\"crush_force\" CONTACT=\"Crush\"/>\n";
    return o.str();
}

// The one-dimensional reference: the plate's travel x(t) since touching, until it leaves.
struct Reference {
    double x_max = 0, t_max = 0, F_max = 0, v_out = 0, t_out = 0;
    std::vector<double> t, F;   // the force history
};

// The mean of F over [t0 - w / 2, t0 + w / 2].
double window_mean(const std::vector<double>& t, const std::vector<double>& F, double t0, double w) {
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < t.size(); ++i)
        if (std::abs(t[i] - t0) <= w / 2) sum += F[i], ++n;
    return n ? sum / n : 0.0;
}

Reference one_dimensional(const Crush& c, const FunctionXY& curve) {
    const double A0 = c.L * c.L;
    auto force = [&](double u) { return u > 0 ? -A0 * curve(std::log1p(-u / c.L)) : 0.0; };
    auto crush = [&](double x) {   // u + F(u) / (A0 k_s) = x: increasing in u, bisection
        if (x <= 0) return 0.0;
        double lo = 0, hi = std::min(x, 0.999 * c.L);
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (mid + force(mid) / (A0 * c.k_s) < x ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    auto acc = [&](double x) { return -force(crush(x)) / c.mass; };
    Reference r;
    double x = 0, v = c.v0, t = 0;
    const double dt = c.h / 20;   // RK4: its error (dt omega)^4 ~ 1e-10 at the contact's stiffest
    while (t < 1.0) {
        const double k1x = v, k1v = acc(x);
        const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x);
        const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x);
        const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x);
        x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        t += dt;
        if (x > r.x_max) r.x_max = x, r.t_max = t;
        if (x < 0) break;
        r.t.push_back(t);
        r.F.push_back(force(crush(x)));
    }
    r.F_max = force(crush(r.x_max));
    r.v_out = -v;
    r.t_out = t;
    return r;
}

int body_index(const Model& m, const std::string& name) {
    for (size_t i = 0; i < m.bodies.size(); ++i)
        if (m.bodies[i].name == name) return static_cast<int>(i);
    return -1;
}

struct Measured {
    double x_max = 0, t_max = 0, F_max = 0, v_out = 0, t_out = 0;
    double penetration_max = 0;   // the deepest node below the plate
    double penalty_k = 0;         // the penalty springs of the block's top face summed (no characteristic)
    int cycles_max = 0;
    std::vector<double> t, F;     // the force on the nodes
    bool left = false;
};

// Steps the deck until the plate has left the block, measuring what Reference predicts.
Measured run_crush(const Crush& c) {
    occ_test::HybridRun r(model_of(crush_deck(c), "crush"));
    const int plate = body_index(r.model, "/Rig/Plate");
    EXPECT_GE(plate, 0);
    const double z_touch = c.L;
    Measured m;
    const auto steps = static_cast<long>(std::llround(c.t_end / c.h));
    const FeSurface& S = r.model.fe_surfaces.at(0);
    const double dt_penalty = r.cs.fe_penalty_dt.at(0);
    for (const std::int32_t n : S.nodes)
        if (std::abs(r.fe.x[3 * static_cast<size_t>(n) + 2] - c.L) < 1e-9)
            m.penalty_k += occ::solver::contact::kPenaltyScale * r.model.fe.mass[static_cast<size_t>(n)] / (dt_penalty * dt_penalty);
    for (long i = 0; i < steps && !r.fe.failed; ++i) {
        m.cycles_max = std::max(m.cycles_max, r.step());
        const double t = r.mb.time - c.gap / c.v0;   // since touching
        const double x = z_touch - r.mb.body_pos[static_cast<size_t>(plate)].z();
        const double F = -r.cs.fe_resultant[0].z();   // the plate pushes the nodes down
        if (x > m.x_max) m.x_max = x, m.t_max = t;
        m.F_max = std::max(m.F_max, F);
        m.t.push_back(t);
        m.F.push_back(F);
        for (const std::int32_t n : S.nodes)
            m.penetration_max = std::max(m.penetration_max, r.fe.x[3 * static_cast<size_t>(n) + 2] - r.mb.body_pos[static_cast<size_t>(plate)].z());
        if (m.x_max > 0 && x < 0) {
            m.left = true;
            m.t_out = t;
            m.v_out = r.mb.body_vel[static_cast<size_t>(plate)].z();
            break;
        }
    }
    return m;
}

}  // namespace

// The plate at 2 m/s crushes the block to about 60 % and is thrown back. Tolerances:
// - travel, peak force and rebound speed: 1 %. The reference leaves out the block's own
//   inertia; its kinetic energy is at most 1/2 m_block v0^2 = 0.45 % of the plate's (block
//   0.045 kg, plate 10 kg), so the plate's energy, and with it the travel through the stiff
//   end of the curve and the rebound speed, differ by less than that; the force's 1 % also
//   covers the foam's elastic waves ringing at the contact (rho c v0 = 54 kPa at impact
//   against a plateau of 100 kPa, damped out by the time of the peak);
// - the time of the deepest crush: 2 %: it is flat in x there, so the 0.45 % of energy moves it
//   by about the square root of that relative to the crush's duration;
// - elastic and frictionless, the plate leaves with its impact speed (energy within 1 %, the
//   issue's bound, here set by the same 0.45 % of the block's own kinetic energy).
void expect_one_dimensional(const Crush& c) {
    const Model model = model_of(crush_deck(c), "crush");
    const FunctionXY& curve = model.functions.at(0);
    ASSERT_NE(curve.name.find("foam_curve"), std::string::npos);
    const Reference ref = one_dimensional(c, curve);
    const Measured m = run_crush(c);
    ASSERT_TRUE(m.left) << "the plate did not leave the block within " << c.t_end << " s";
    const double ex = std::abs(m.x_max - ref.x_max) / ref.x_max;
    // the force about the deepest crush, averaged over 1 ms: the top nodes ring on the stiff
    // contact springs (undamped, at about 10 kHz: sqrt(k A / m_node)) around the block's force
    const double w = 1e-3;
    const double F_run = window_mean(m.t, m.F, m.t_max, w), F_ref = window_mean(ref.t, ref.F, ref.t_max, w);
    const double eF = std::abs(F_run - F_ref) / F_ref;
    const double et = std::abs(m.t_max - ref.t_max) / ref.t_out;
    const double ev = std::abs(m.v_out - ref.v_out) / ref.v_out;
    const double eE = std::abs(m.v_out * m.v_out - c.v0 * c.v0) / (c.v0 * c.v0);
    EXPECT_LT(ex, 0.01) << "travel " << m.x_max << " m, 1-D " << ref.x_max << " m";
    EXPECT_LT(eF, 0.01) << "force at the deepest crush " << F_run << " N, 1-D " << F_ref << " N (the run's peak " << m.F_max << " N)";
    EXPECT_LT(et, 0.02) << "deepest at " << m.t_max << " s, 1-D " << ref.t_max << " s";
    EXPECT_LT(ev, 0.01) << "rebound " << m.v_out << " m/s, 1-D " << ref.v_out << " m/s";
    EXPECT_LT(eE, 0.01) << "plate energy after / before - 1";
    EXPECT_GT(ref.x_max / c.L, 0.5) << "the test must crush deep into the curve";
    const std::string t = occ_test::current_test();
    occ_test::record(t, "plate travel vs 1-D solution", ex, 0.01, "relative");
    occ_test::record(t, "contact force at the deepest crush (1 ms mean) vs 1-D", eF, 0.01, "relative");
    occ_test::record(t, "time of deepest crush vs 1-D (of the contact time)", et, 0.02, "relative");
    occ_test::record(t, "rebound speed vs 1-D solution", ev, 0.01, "relative");
    occ_test::record(t, "frictionless elastic contact: plate energy after vs before", eE, 0.01, "relative");
}

TEST(ContactMbFe, FoamBlockStruckByARigidPlateFollowsTheOneDimensionalSolution) { expect_one_dimensional(Crush{}); }

// The same impact with the plate's surface the end face of a cylinder (the LGI probe's face,
// radius 0.1 m over the 0.05 m block): every top node is under the face, so it is the same
// problem, the same reference and the same tolerances; the nodes are pushed out through the
// face by point_in_cylinder.
TEST(ContactMbFe, FoamBlockStruckByACylinderFaceFollowsTheOneDimensionalSolution) {
    Crush c;
    c.cylinder_face = true;
    expect_one_dimensional(c);
}

// A 10 m/s impact (a 0.5 kg plate: the block crushes to about 2/3 within 6 ms): the penalty
// holds the nodes at the depth the characteristic gives for the stress they carry, so no node
// tunnels through the plate. The mean contact stress at its peak, F_max / A0, needs the depth
// F_max / (A0 k_s); a node may carry more than the mean while the impact's wave crosses the
// block and overshoot its static depth (by at most 2 for a step load on an undamped spring):
// bound 2 F_max / (A0 k_s), and a tenth of an element's edge.
TEST(ContactMbFe, TenMetresPerSecondImpactPenetrationIsBoundedByTheCharacteristic) {
    Crush c;
    c.v0 = 10;
    c.mass = 0.5;
    c.h = 5e-6;
    c.t_end = 0.02;
    const Measured m = run_crush(c);
    ASSERT_GT(m.x_max, 0.4 * c.L) << "the impact must crush deep";
    const double depth = m.F_max / (c.L * c.L * c.k_s);
    const double ratio = m.penetration_max / depth;
    EXPECT_LT(ratio, 2.0);
    EXPECT_LT(m.penetration_max, 0.1 * c.L / c.n);
    occ_test::record(occ_test::current_test(), "deepest node / (F_max / (A0 k_s))", ratio, 2.0, "-");
}

namespace {

// A 1 kg rigid ball (an ellipsoid of radius 0.03 m on a free joint) at 5 m/s strikes the top of
// a free foam block 4 mm off its axis; no gravity, no support: only the contact acts.
std::string ball_block_deck(double t_end, double h) {
    const Crush c;
    const fe::BoxMesh mesh = fe::box_mesh(c.n, c.n, c.n, {c.L, c.L, c.L}, {-c.L / 2, -c.L / 2, 0});
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << t_end << "\" TIME_STEP=\"" << h << "\" INT_MTH=\"EULER\"/>\n"
      << "  <CONTROL_OUTPUT TIME_STEP=\"" << 10 * h << "\"/>\n"
      << occ::solver::testing::function("foam_curve", kFoamRows)
      << occ::solver::testing::function("contact_stress", "0 0\n1 1e10\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"Ball_chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"contact_stress\" DAMP_COEF=\"1e5\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n"
      << "    <BODY.RIGID NAME=\"Ball\" MASS=\"1\" INERTIA=\"3.6e-4 3.6e-4 3.6e-4 0 0 0\"/>\n"
      << "    <JOINT.FREE NAME=\"Ball_jnt\"><CRDSYS_OBJECT_2.MB BODY=\"Ball\"/></JOINT.FREE>\n"
      << "    <INITIAL.JOINT_POS JOINT=\"Ball_jnt\" D1=\"0.004\" D3=\"" << c.L + 0.031 << "\"/>\n"
      << "    <INITIAL.JOINT_VEL JOINT=\"Ball_jnt\" V3=\"-5\"/>\n"
      << "    <SURFACE.ELLIPSOID NAME=\"Ball_srf\" SEMI_AXIS=\"0.03 0.03 0.03\"><CRDSYS_OBJECT_1.MB BODY=\"Ball\"/></SURFACE.ELLIPSOID>\n"
      << "    <FE_MODEL NAME=\"Foam_fem\">\n"
      << occ_test::box_tables(mesh)
      << "      <MATERIAL.FOAM NAME=\"Foam_mat\" DENSITY=\"" << c.density << "\" LOAD_FUNC=\"foam_curve\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Solid_prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Foam_prt\" MATERIAL=\"Foam_mat\" PROPERTY=\"Solid_prp\"/>\n"
      << "      <GROUP_FE NAME=\"Foam_grp\" PART_LIST=\"Foam_prt\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.MB_FE NAME=\"Hit\" MASTER_SURFACE=\"/S/Ball_srf\" SLAVE_SURFACE=\"/S/Foam_fem/Foam_grp\">\n"
      << "    <CONTACT_FORCE.CHAR CHAR=\"Ball_chr\"/>\n  </CONTACT.MB_FE>\n"
      << "  <OUTPUT_CONTACT NAME=\"hit_force\" CONTACT=\"Hit\"/>\n";
    return o.str();
}

Vec3 fe_momentum(const Model& model, const fe::FeState& fe) {
    Vec3 p = Vec3::Zero();
    for (size_t i = 0; i < model.fe.node_ids.size(); ++i)
        for (int k = 0; k < 3; ++k) p[k] += model.fe.mass[i] * fe.v[3 * i + k];
    return p;
}

}  // namespace

// Momentum: the nodes receive the contact's impulse sum F dt over the FE cycles, the ball the
// same impulse as the cycles' mean force over the next multibody step, so once the ball has
// left, ball + block hold the initial momentum to round-off (tolerance 1e-12 of it), although
// during the contact the ball lags the nodes by one step.
// Energy: the ball's kinetic energy changes by exactly the contact work the hook integrated on it
// (the Euler step's trapezoid is exact for a body under a held force: tolerance 1e-9 of the
// impact energy). So the recorder's balance through simulate() (kinetic + internal + hourglass +
// contact - external) is the FE model's own balance error (its energies against the work of the
// forces on its nodes, the elements' quadrature: measured 1e-5 of the impact energy) and
// nothing more: the two agree within 1e-4 of the impact energy, signed. External work stays 0
// (the contact's work on the ball and on the nodes is internal) and the contact energy, what
// its damping and the one-step lag took, is a positive part of the ball's 12.5 J.
TEST(ContactMbFe, BallStrikingAFreeFoamBlockConservesMomentumAndBalancesEnergy) {
    const double h = 1e-5, t_end = 0.03, E0 = 0.5 * 1.0 * 25;
    double fe_balance = 0;
    {
        occ_test::HybridRun r(model_of(ball_block_deck(t_end, h), "ball_block"));
        const Vec3 p0 = 1.0 * Vec3(0, 0, -5);
        double touched = 0;
        for (long i = 0; i < std::llround(t_end / h); ++i) {
            r.step();
            touched = std::max(touched, r.cs.fe_resultant[0].norm());
        }
        ASSERT_GT(touched, 100) << "the ball never struck";
        EXPECT_LT(r.cs.fe_resultant[0].norm(), 1e-12) << "the ball has not left by the end";
        const Vec3 p = r.model.bodies[0].mass * r.mb.body_vel[0] + fe_momentum(r.model, r.fe);
        const double e = (p - p0).norm() / p0.norm();
        EXPECT_LT(e, 1e-12) << "momentum " << p.transpose() << " of " << p0.transpose();
        EXPECT_GT(-r.mb.body_vel[0].z(), 0) << "the block must be thrown, not the ball stopped dead";
        const double dT = 0.5 * r.model.bodies[0].mass * r.mb.body_vel[0].squaredNorm() - E0;
        const double e_ball = std::abs(dT - r.cs.work) / E0;
        EXPECT_LT(e_ball, 1e-9) << "ball energy change " << dT << " J, contact work on it " << r.cs.work << " J";
        fe_balance = fe::energies(r.model.fe, r.fe).balance_error();
        const std::string t = occ_test::current_test();
        occ_test::record(t, "momentum after the impact vs before", e, 1e-12, "relative");
        occ_test::record(t, "ball's energy change vs the contact work on it", e_ball, 1e-9, "of the impact energy");
    }
    const auto run = occ::solver::testing::run_deck(ball_block_deck(t_end, h), "ball_block");
    ASSERT_TRUE(run.result.completed) << run.result.message;
    const std::vector<double> bal = run.file.read_doubles("/energy/balance_error");
    const std::vector<double> ext = run.file.read_doubles("/energy/external_work");
    const std::vector<double> con = run.file.read_doubles("/energy/contact");
    const double beyond = std::abs(bal.back() - fe_balance) / E0;
    EXPECT_LT(beyond, 1e-4) << "balance " << bal.back() << " J, the FE model's own " << fe_balance << " J";
    EXPECT_LT(occ::solver::testing::max_abs(ext), 1e-9 * E0) << "contact work leaked into external work";
    EXPECT_GT(con.back(), 0) << "the damping took nothing";
    EXPECT_LT(con.back(), E0);
    occ_test::record(occ_test::current_test(), "energy balance beyond the FE model's own / impact energy", beyond, 1e-4,
                     "relative");
}

// Without a characteristic the contact is the penalty k = s m / dt^2 of the FE cycle's step
// (contact_fe.hpp). Here the cycle is the multibody step, 20 us, against the foam elements'
// stable step of 150 us at rest and 20 us densified: k is 0.25 (150 / 20)^2 = 14 times a node's
// own element stiffness at rest, as stiff at the densest, so a node penetrates less than its
// element compresses under the same force: no node goes deeper than one element's share of the
// crush (x_max / n, the column's n elements in series), and the plate's travel exceeds the stiff
// contact's 1-D solution by no more than that penetration. Elastic and undamped, the plate
// leaves with its impact speed (energy within the issue's 1 %).
TEST(ContactMbFe, PenaltyHoldsThePlate) {
    Crush c;
    c.chr = "";
    const Model model = model_of(crush_deck(c), "crush");
    const Reference ref = one_dimensional(c, model.functions.at(0));
    const Measured m = run_crush(c);
    ASSERT_TRUE(m.left) << "the plate did not leave the block";
    const double share = m.x_max / c.n;
    EXPECT_LT(m.penetration_max, share) << "deepest node " << m.penetration_max << " m";
    EXPECT_LT(std::abs(m.x_max - ref.x_max), m.penetration_max) << "travel " << m.x_max << " m, 1-D " << ref.x_max << " m";
    const double eE = std::abs(m.v_out * m.v_out - c.v0 * c.v0) / (c.v0 * c.v0);
    EXPECT_LT(eE, 0.01);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "deepest node / one element's share of the crush", m.penetration_max / share, 1, "-");
    occ_test::record(t, "plate energy after vs before", eE, 0.01, "relative");
}

// A hysteretic foam (HYS_MODEL 2) unloads on a steeper slope than it loaded, and its elements
// stiffen as they crush: as long as the penalty followed the elements' stiffness, it gave back
// more than it took here (the total form: 1.9 % of the impact energy at h -> 0). Its k now comes
// from the cycle's step (contact_fe.hpp) and the law gives back no more than it took. What the
// run still measures below zero is the coupling's: the contact's reactions reach the plate one
// multibody step late (coupling.hpp), a loading force a step too little and an unloading one a
// step too long, an overdraw proportional to the step h. So the contact's lowest energy (the work
// its forces took from the plate and the nodes, through loading, unloading and the plate's
// departure) is taken at h and h / 4 and extrapolated to h -> 0 (Richardson, first order): what
// is left is the law's own, bounded at 1e-3 of the 20 J impact (a quarter of the first-order
// term at h).
TEST(ContactMbFe, PenaltyNeverGivesBackMoreThanItTook) {
    auto lowest_energy = [](double h) {
        Crush c;
        c.chr = "";
        c.foam_attrs = "HYS_MODEL=\"2\"";
        c.h = h;
        occ_test::HybridRun r(model_of(crush_deck(c), "crush"));
        const int plate = body_index(r.model, "/Rig/Plate");
        double lowest = 0, highest = 0;
        bool left = false;
        const auto steps = static_cast<long>(std::llround(c.t_end / c.h));
        for (long i = 0; i < steps && !r.fe.failed; ++i) {
            r.step();
            const double e = occ::solver::contact::contact_energy(r.cs);
            lowest = std::min(lowest, e);
            highest = std::max(highest, e);
            if (c.L - r.mb.body_pos[static_cast<size_t>(plate)].z() < -1e-3 && highest > 0) {
                left = true;
                break;
            }
        }
        const double E0 = 0.5 * c.mass * c.v0 * c.v0;
        EXPECT_FALSE(r.fe.failed);
        EXPECT_TRUE(left) << "the plate did not leave the block (h " << h << ")";
        EXPECT_GT(highest, 1e-4 * E0) << "the contact never loaded";
        return lowest / E0;
    };
    const double coarse = lowest_energy(2e-5), fine = lowest_energy(5e-6);
    const double law = (4 * fine - coarse) / 3;
    const std::string t = occ_test::current_test();
    std::printf("lowest contact energy / E0: %.3g at h 2e-5, %.3g at 5e-6, %.3g at h -> 0\n", coarse, fine, law);
    occ_test::record(t, "-(lowest contact energy) / impact energy, at h -> 0", std::max(-law, 0.0), 1e-3, "relative");
    EXPECT_GT(law, -1e-3) << "lowest contact energy / E0: " << coarse << " at h 2e-5, " << fine << " at 5e-6";
}

// A Cowper-Symonds foam's modulus follows its strain rate, which jumps from cycle to cycle in
// the struck elements (x 20 at 100 1/s). While the penalty followed the elements' stiffness, its
// k fell and rose again many times in one impact: applied in increments it lost its force at
// every fall for good, and the plate sank 9.8 mm into the 50 mm block and stopped dead. With k
// from the cycle's step (contact_fe.hpp) the springs are elastic: the plate leaves, and the
// deepest node is the springs' own compression under the plate's peak force. Each top node's
// k = s m / dt^2 is proportional to its mass, so to its share of the face, and a uniform pressure
// compresses every spring alike: F_max / sum(k). Bound at 1.5 times that for the uneven pressure
// of a crushing block (edge and corner nodes, the elements' shear).
TEST(ContactMbFe, PenaltyHoldsARateStiffenedFoam) {
    Crush c;
    c.chr = "";
    c.foam_attrs = "RATE_MODEL=\"COWPER_SYMONDS\" RATE_D=\"0.1\" RATE_P=\"2.3\"";
    const Measured m = run_crush(c);
    ASSERT_TRUE(m.left) << "the plate did not leave the block";
    const double uniform = m.F_max / m.penalty_k;
    std::printf("crush %.4g m, deepest node %.4g m, uniform compression %.4g m, plate out at %.4g m/s\n", m.x_max,
                m.penetration_max, uniform, m.v_out);
    EXPECT_LT(m.penetration_max, 1.5 * uniform);
    occ_test::record(occ_test::current_test(), "deepest node / the springs' uniform compression at the peak force",
                     m.penetration_max / uniform, 1.5, "-");
}

// MAX_STEP (CONTROL_FE_TIME_STEP) makes the penalty a property of the FE model: made for its own
// step, not for the cycle the multibody step leaves it (docs/dotsid.md 10.3: the DoTSID LGI's
// TIME_STEP moved TTI(d) 20 / 29 / 41 g at 20 / 10 / 5 us through that). The block's elements
// allow about 40 us, so without MAX_STEP it runs one cycle per multibody step and its springs
// stiffen 4 x from h = 20 to 10 us: the deepest node, the springs' compression under the plate's
// peak force, goes 4 x less deep. With MAX_STEP 5 us both steps run 5 us cycles and the same
// springs; what remains of h is the coupling's one-step reaction lag, first order in h (0.46 %
// of the energy at 20 us, ContactMbFe.PenaltyNeverGivesBackMoreThanItTook), so the peak force
// and with it the deepest node agree within 2 %.
TEST(ContactMbFe, PenaltyWithMaxStepDoesNotChangeWithTheMultibodyStep) {
    auto run = [](double h, const std::string& control) {
        Crush c;
        c.chr = "";
        c.h = h;
        c.fe_control = control;
        const Measured m = run_crush(c);
        EXPECT_TRUE(m.left) << "h " << h << ": the plate did not leave the block";
        return m;
    };
    const Measured free20 = run(2e-5, ""), free10 = run(1e-5, "");
    const Measured max20 = run(2e-5, "MAX_STEP=\"5e-6\""), max10 = run(1e-5, "MAX_STEP=\"5e-6\"");
    const double free_ratio = free20.penetration_max / free10.penetration_max;
    const double max_ratio = max20.penetration_max / max10.penetration_max;
    std::printf("deepest node: without MAX_STEP %.4g / %.4g m (k %.4g / %.4g N/m), with %.4g / %.4g m (k %.4g / %.4g N/m)\n",
                free20.penetration_max, free10.penetration_max, free20.penalty_k, free10.penalty_k,
                max20.penetration_max, max10.penetration_max, max20.penalty_k, max10.penalty_k);
    EXPECT_GT(free_ratio, 3) << "without MAX_STEP the springs should stiffen 4 x with the step halved: the test shows nothing";
    EXPECT_DOUBLE_EQ(max20.penalty_k, max10.penalty_k);
    EXPECT_NEAR(max_ratio, 1, 0.02);
    EXPECT_NEAR(max20.F_max / max10.F_max, 1, 0.02);
    occ_test::record(occ_test::current_test(), "deepest node at h = 20 us / at 10 us, MAX_STEP 5 us", std::abs(max_ratio - 1), 0.02, "relative");
}

// The penalty's law by itself (penalty_force), on prescribed stiffness and penetration paths.
namespace penalty_law {

using occ::solver::contact::PenaltyHistory;
using occ::solver::contact::penalty_force;

// Loads (or unloads) from the history's penetration to d in n equal steps at stiffness k;
// returns the work the forces took, by the trapezoidal rule on the forces returned.
double move(PenaltyHistory& p, double k, double d, int n = 200) {
    const double d0 = p.delta, f0 = p.force;
    double work = 0, f_prev = f0, x_prev = d0;
    for (int i = 1; i <= n; ++i) {
        const double x = d0 + (d - d0) * i / n;
        const double f = penalty_force(p, k, x);
        work += 0.5 * (f_prev + f) * (x - x_prev);
        f_prev = f, x_prev = x;
    }
    return work;
}

}  // namespace penalty_law

// k constant: the force is k delta wherever the penetration goes (the total form).
TEST(ContactPenalty, ConstantStiffnessIsTheTotalForm) {
    using namespace penalty_law;
    PenaltyHistory p;
    const double k = 3e5;
    double worst = 0;
    for (int i = 1; i < 2000; ++i) {
        const double d = 1e-3 * (1.5 + std::sin(0.37 * i) + 0.3 * std::sin(2.9 * i));   // in and out, always > 0
        worst = std::max(worst, std::abs(penalty_force(p, k, d) - k * d) / (k * 1e-3));
    }
    occ_test::record(occ_test::current_test(), "force against k delta / k 1 mm", worst, 1e-12, "relative");
    EXPECT_LT(worst, 1e-12);
}

// k rising fourfold as the node turns back (a hysteretic foam's steeper unloading): the force
// doubles (sqrt(4)), not fourfold, and the unloading on the new k returns the work the loading
// put in, no more, reaching zero force half-way out (2 k d0 / 4 k = d0 / 2). As the total form
// it would have returned four times that.
TEST(ContactPenalty, StiffnessRisingAsTheNodeComesOutReturnsOnlyWhatItHeld) {
    using namespace penalty_law;
    PenaltyHistory p;
    const double k = 1e5, d0 = 2e-3;
    const double taken = move(p, k, d0);
    const double dd = d0 / 1000;
    double returned = 0, zero_at = 0;
    double f_prev = p.force, x_prev = d0;
    for (int i = 1; i <= 1000; ++i) {
        const double x = d0 - i * dd;
        const double f = penalty_force(p, 4 * k, x);
        if (i == 1) {
            EXPECT_NEAR(f, 2 * k * d0, 4 * k * dd);
        }
        returned += 0.5 * (f_prev + f) * (x_prev - x);
        if (f == 0 && zero_at == 0) zero_at = x;
        f_prev = f, x_prev = x;
    }
    EXPECT_LT(returned, taken + 4 * k * dd * dd / 8);   // at most one cycle's overdraw (contact_fe.cpp)
    EXPECT_GT(returned, taken * (1 - 1e-3));
    EXPECT_NEAR(zero_at, d0 / 2, 2 * dd);
    occ_test::record(occ_test::current_test(), "work returned vs taken", std::abs(returned - taken) / taken, 1e-3, "relative");
}

// k falling to a fifth and rising again at a fixed penetration (a rate factor relaxing, then
// loading again): the force follows it down and comes back to k delta (the incremental form
// stayed at a fifth).
TEST(ContactPenalty, StiffnessFallingAndRisingAgainRecoversTheForce) {
    using namespace penalty_law;
    PenaltyHistory p;
    const double k = 1e5, d0 = 2e-3;
    move(p, k, d0);
    EXPECT_NEAR(penalty_force(p, k / 5, d0), k * d0 / 5, 1e-9 * k * d0);
    EXPECT_NEAR(penalty_force(p, k, d0), k * d0, 1e-9 * k * d0);
}

// Any stiffness and penetration paths (pseudo-random, reproducible; k jumping x 0.2 .. x 4.5 every
// step): over each contact episode, from the first touch to the node's leaving, the forces never
// give back more work than they took, but one cycle's overdraw each time the spring runs out
// (k' dd^2 / 8 with the k of the last force, contact_fe.cpp).
TEST(ContactPenalty, NeverGivesBackMoreThanItTook) {
    using namespace penalty_law;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    int ran_out = 0;
    for (int e = 0; e < 400; ++e) {
        PenaltyHistory p;
        double work = 0, f_prev = 0, k_prev = 0, x = 0, allowance = 0, lowest = 0;
        const double dd = 1e-5 * (0.2 + u(rng));
        for (int i = 0; i < 5000; ++i) {
            const double k = 1e5 * std::exp(3 * (u(rng) - 0.5));
            const double step = dd * (u(rng) < 0.55 ? 1 : -1);
            const double x_new = x + step;
            if (x_new <= 0) break;   // apart: the episode ends (update_slot resets the history)
            const double f = penalty_force(p, k, x_new);
            work += 0.5 * (f_prev + f) * step;
            if (p.energy == 0 && f_prev > 0) allowance += k_prev * dd * dd / 8, ++ran_out;
            lowest = std::min(lowest, work + allowance);
            f_prev = f, k_prev = k, x = x_new;
        }
        worst = std::min(worst, lowest);
    }
    std::printf("the spring ran out %d times\n", ran_out);
    EXPECT_GE(worst, 0) << "an episode gave back more than it took, beyond one cycle's overdraw";
}

namespace {

// Two ISOLIN bars (NU 0: one-dimensional) along x, A left of B with a 0.5 mm gap, both in one
// FE model (or B in a second one, of Young's modulus E_b); CONTACT.FE_FE with A's nodes
// against B's faces.
std::string two_bars_deck(int n, double L, double t_end, double h, double k_s, double damping, bool two_models = false,
                          double E_b = 1e7) {
    const double a = 0.01, gap = 5e-4;
    const fe::BoxMesh A = fe::box_mesh(n, 1, 1, {L, a, a}, {-L - gap, -a / 2, -a / 2});
    const fe::BoxMesh B = fe::box_mesh(n, 1, 1, {L, a, a}, {0, -a / 2, -a / 2});
    const int na = A.node_count();
    const size_t ne = A.hexa.size() / 8;
    std::ostringstream o;
    o.precision(17);
    auto tables = [&](int bar, const fe::BoxMesh& mesh, bool both) {
        o << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
        for (int b = bar; b < (both ? 2 : bar + 1); ++b) {
            const fe::BoxMesh& q = b == 0 ? A : B;
            for (int i = 0; i < na; ++i)
                o << "      " << b * na + i + 1 << " " << q.x[3 * i] << " " << q.x[3 * i + 1] << " " << q.x[3 * i + 2] << "\n";
        }
        o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.HEXA8\"><![CDATA[\n      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
        for (int b = bar; b < (both ? 2 : bar + 1); ++b)
            for (size_t e = 0; e < ne; ++e) {
                o << "      " << b * ne + e + 1 << " " << b + 1;
                for (int k = 0; k < 8; ++k) o << " " << mesh.hexa[8 * e + k] + 1 + b * na;
                o << "\n";
            }
        o << "      ]]></TABLE>\n"
          << "      <MATERIAL.ISOLIN NAME=\"Mat\" DENSITY=\"1000\" E=\"" << (bar == 1 ? E_b : 1e7) << "\" NU=\"0\"/>\n"
          << "      <MATERIAL.ISOLIN NAME=\"Mat_b\" DENSITY=\"1000\" E=\"" << E_b << "\" NU=\"0\"/>\n"
          << "      <PROPERTY.SOLID8 NAME=\"Prp\" BULK_VISC_QUAD=\"0\" BULK_VISC_LIN=\"0\"/>\n";
        if (bar == 0) o << "      <PART ID=\"1\" NAME=\"A_prt\" MATERIAL=\"Mat\" PROPERTY=\"Prp\"/>\n";
        if (bar == 1 || both) o << "      <PART ID=\"2\" NAME=\"B_prt\" MATERIAL=\"Mat_b\" PROPERTY=\"Prp\"/>\n";
        if (bar == 0) o << "      <GROUP_FE NAME=\"A_grp\" PART_LIST=\"A_prt\"/>\n";
        if (bar == 1 || both) o << "      <GROUP_FE NAME=\"B_grp\" PART_LIST=\"B_prt\"/>\n";
    };
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << t_end << "\" TIME_STEP=\"" << h << "\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::function("contact_stress", "0 0\n1 " + std::to_string(k_s) + "\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"Bar_chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"contact_stress\" DAMP_COEF=\""
      << damping << "\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"Bars\">\n";
    tables(0, A, !two_models);
    o << "    </FE_MODEL>\n";
    if (two_models) {
        o << "    <FE_MODEL NAME=\"Bars_b\">\n";
        tables(1, B, false);
        o << "    </FE_MODEL>\n";
    }
    o << "  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"Bump\" MASTER_SURFACE=\"/S/" << (two_models ? "Bars_b" : "Bars")
      << "/B_grp\" SLAVE_SURFACE=\"/S/Bars/A_grp\">\n"
      << "    <CONTACT_FORCE.CHAR CHAR=\"Bar_chr\"/>\n  </CONTACT.FE_FE>\n"
      << "  <OUTPUT_CONTACT NAME=\"bump_force\" CONTACT=\"Bump\"/>\n";
    return o.str();
}

}  // namespace

// Two identical elastic bars, one striking the other at rest at v0: by the one-dimensional wave
// solution (Goldsmith, Impact, 1960, ch. 4) they touch for 2 L / c and then have swapped their
// velocities, the striker at rest and the struck bar moving at v0. Both sides are FE nodes in
// the same cycle, so momentum is exchanged exactly at every cycle (tolerance 1e-12).
// The discrete contact differs from the wave solution through its end nodes: their lumped mass
// (rho A l / 2) rides on the contact spring, damped at half its critical value (undamped it
// chatters and can part early: at 20 elements the bars separated after 0.875 of 2 L / c,
// measured), so the striker keeps some velocity and the damping takes some energy, both in
// proportion to the element length. The test shows that: refining 10 -> 20 -> 40 elements,
// each error falls (by at least a fifth per halving; measured about 0.6 per halving), and at
// 40 elements the velocities are within 2 % of the swap, the contact time within 2 % of 2 L / c
// and the energy after the bars part within the issue's 1 % of the impact's.
TEST(ContactFeFe, TwoElasticBarsSwapTheirVelocities) {
    const double L = 0.1, v0 = 1, c = std::sqrt(1e7 / 1000.0), h = 2e-6, t_end = 4 * L / c;
    const int resolutions[3] = {10, 20, 40};
    double err_v[3], err_t[3], err_e[3];
    for (int q = 0; q < 3; ++q) {
        const int n = resolutions[q];
        const double k_s = 1e10, damping = 0.5 * 2 * std::sqrt(k_s * 1000 * (L / n) / 2);   // per area
        occ_test::HybridRun r(model_of(two_bars_deck(n, L, t_end, h, k_s, damping), "two_bars"));
        const size_t na = static_cast<size_t>((n + 1) * 2 * 2);
        for (size_t i = 0; i < na; ++i) r.fe.v[3 * i] = v0;   // bar A moves
        const double m_bar = 1000 * L * 0.01 * 0.01, E0 = 0.5 * m_bar * v0 * v0;
        double t_first = -1, t_last = -1, worst_p = 0;
        for (long i = 0; i < std::llround(t_end / h); ++i) {
            r.step();
            const double t = (i + 1) * h;
            if (r.cs.fe_resultant[0].norm() > 0) {
                if (t_first < 0) t_first = t;
                t_last = t;
            }
            worst_p = std::max(worst_p, std::abs(fe_momentum(r.model, r.fe).x() - m_bar * v0) / (m_bar * v0));
        }
        ASSERT_GT(t_first, 0) << "the bars never touched";
        EXPECT_LT(worst_p, 1e-12) << n << " elements";
        double pa = 0, pb = 0;
        for (size_t i = 0; i < 2 * na; ++i) (i < na ? pa : pb) += r.model.fe.mass[i] * r.fe.v[3 * i];
        const double va = pa / m_bar, vb = pb / m_bar;
        const fe::FeEnergies e = fe::energies(r.model.fe, r.fe);
        err_v[q] = std::max(std::abs(va), std::abs(vb - v0)) / v0;
        err_t[q] = std::abs((t_last - t_first) - 2 * L / c) / (2 * L / c);
        err_e[q] = std::abs(e.kinetic + e.internal + e.hourglass - E0) / E0;
        if (q == 0) occ_test::record(occ_test::current_test(), "momentum, worst over the run", worst_p, 1e-12, "relative");
    }
    for (int q = 1; q < 3; ++q) {
        EXPECT_LT(err_v[q], 0.8 * err_v[q - 1]) << resolutions[q] << " elements";
        EXPECT_LT(err_t[q], 0.8 * err_t[q - 1]) << resolutions[q] << " elements";
        EXPECT_LT(err_e[q], 0.8 * err_e[q - 1]) << resolutions[q] << " elements";
    }
    EXPECT_LT(err_v[2], 0.02);
    EXPECT_LT(err_t[2], 0.02);
    EXPECT_LT(err_e[2], 0.01);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "velocities after vs the swap (40 elements)", err_v[2], 0.02, "of v0");
    occ_test::record(t, "contact time vs 2 L / c (40 elements)", err_t[2], 0.02, "relative");
    occ_test::record(t, "energy after vs before (40 elements)", err_e[2], 0.01, "relative");
    occ_test::record(t, "velocity error 40 / 20 elements", err_v[2] / err_v[1], 0.8, "ratio");
}

// Self contact: the two bars of the test above as one GROUP_FE in contact with itself (every
// surface node a slave against every segment but its own; the bars' faces then push both
// ways). A node never pushes off its own segments or its neighbours that face the same way,
// so the bars at rest beside themselves feel nothing until they meet, and then swap their
// velocities as with two groups: within 2 % at 40 elements, energy within 1 %, momentum to
// round-off, and the faces never cross by more than a tenth of an element.
TEST(ContactFeFe, SelfContactOfOneGroupStopsTheBarsAsTwoGroupsDo) {
    const int n = 40;
    const double L = 0.1, v0 = 1, h = 2e-6, t_end = 0.004, k_s = 1e10;
    const double damping = 0.5 * 2 * std::sqrt(k_s * 1000 * (L / n) / 2);
    std::string d = two_bars_deck(n, L, t_end, h, k_s, damping);
    const std::string a = "<GROUP_FE NAME=\"A_grp\" PART_LIST=\"A_prt\"/>", m = "MASTER_SURFACE=\"/S/Bars/B_grp\"";
    d.replace(d.find(a), a.size(), "<GROUP_FE NAME=\"A_grp\" PART_LIST=\"A_prt B_prt\"/>");
    d.replace(d.find(m), m.size(), "MASTER_SURFACE=\"/S/Bars/A_grp\"");
    occ_test::HybridRun r(model_of(d, "self_bars"));
    ASSERT_TRUE(r.model.contacts[0].self);
    const size_t na = static_cast<size_t>((n + 1) * 2 * 2);
    for (size_t i = 0; i < na; ++i) r.fe.v[3 * i] = v0;
    const double m_bar = 1000 * L * 0.01 * 0.01, E0 = 0.5 * m_bar * v0 * v0;
    double worst_p = 0, crossed = 0;
    for (long i = 0; i < std::llround(t_end / h); ++i) {
        r.step();
        worst_p = std::max(worst_p, std::abs(fe_momentum(r.model, r.fe).x() - m_bar * v0) / (m_bar * v0));
        double a_right = -1, b_left = 1;   // A's front face and B's back face
        for (size_t k = 0; k < na; ++k) a_right = std::max(a_right, r.fe.x[3 * k]);
        for (size_t k = na; k < 2 * na; ++k) b_left = std::min(b_left, r.fe.x[3 * k]);
        crossed = std::max(crossed, a_right - b_left);
    }
    double pa = 0, pb = 0;
    for (size_t i = 0; i < 2 * na; ++i) (i < na ? pa : pb) += r.model.fe.mass[i] * r.fe.v[3 * i];
    const double err_v = std::max(std::abs(pa / m_bar), std::abs(pb / m_bar - v0)) / v0;
    const fe::FeEnergies e = fe::energies(r.model.fe, r.fe);
    const double err_e = std::abs(e.kinetic + e.internal + e.hourglass - E0) / E0;
    EXPECT_LT(worst_p, 1e-12);
    EXPECT_LT(err_v, 0.02);
    EXPECT_LT(err_e, 0.01);
    EXPECT_LT(crossed, 0.1 * L / n) << "the faces crossed by " << crossed << " m";
    const std::string t = occ_test::current_test();
    occ_test::record(t, "velocities after vs the swap", err_v, 0.02, "of v0");
    occ_test::record(t, "energy after vs before", err_e, 0.01, "relative");
    occ_test::record(t, "deepest crossing of the faces / element length", crossed / (L / n), 0.1, "-");
}

// FE models in contact share one step: bar B in a second FE model, four times stiffer (its
// stable step half of A's; A's own is bounded by its contact springs). Alone, each model would
// take its own cycles; joined by the contact, both take the group's most, so the contact forces on both sides act in the
// same cycle and momentum is exchanged exactly (1e-12). The energy after the bars part is the
// impact's less what the contact damping took (the end nodes damped at half their critical
// value as in the test above, where it took 0.6 % at 40 elements; bound 2 %, the stiffer bar's
// end node being damped harder against its spring). The struck bar is stiffer, so the
// velocities do not simply swap.
TEST(ContactFeFe, FeModelsInContactShareOneStep) {
    const int n = 40;
    const double L = 0.1, v0 = 1, h = 2e-5, t_end = 0.004, k_s = 1e10;
    const double damping = 0.5 * 2 * std::sqrt(k_s * 1000 * (L / n) / 2);
    occ_test::HybridRun r(model_of(two_bars_deck(n, L, t_end, h, k_s, damping, true, 4e7), "two_models"));
    ASSERT_EQ(r.fe.ranges.size(), 2u);
    ASSERT_EQ(r.c.groups.size(), 1u) << "the contact must join the two FE models";
    const size_t na = static_cast<size_t>((n + 1) * 2 * 2);
    for (size_t i = 0; i < na; ++i) r.fe.v[3 * i] = v0;
    const double m_bar = 1000 * L * 0.01 * 0.01, E0 = 0.5 * m_bar * v0 * v0;
    double worst_p = 0;
    for (long i = 0; i < std::llround(t_end / h); ++i) {
        r.step();
        EXPECT_EQ(r.c.model_cycles_now[0], r.c.model_cycles_now[1]);
        worst_p = std::max(worst_p, std::abs(fe_momentum(r.model, r.fe).x() - m_bar * v0) / (m_bar * v0));
    }
    const fe::FeEnergies e = fe::energies(r.model.fe, r.fe);
    const double err_e = std::abs(e.kinetic + e.internal + e.hourglass - E0) / E0;
    EXPECT_NE(r.c.model_cycles[0], r.c.model_cycles[1]) << "alone, the two models would take different cycles";
    EXPECT_EQ(r.c.model_cycles_now[0], std::max(r.c.model_cycles[0], r.c.model_cycles[1])) << "joined, the most of them";
    // `occusim check` says so: the two models' own cycles, then the step they share
    const std::string summary = coupling_summary(r.model);
    EXPECT_NE(summary.find("FE models /S/Bars and /S/Bars_b: " + std::to_string(std::max(r.c.model_cycles[0], r.c.model_cycles[1])) +
                           " (one step: CONTACT.FE_FE joins them)"),
              std::string::npos)
        << summary;
    EXPECT_LT(worst_p, 1e-12);
    EXPECT_LT(err_e, 0.02);
    const std::string t = occ_test::current_test();
    occ_test::record(t, "momentum, worst over the run", worst_p, 1e-12, "relative");
    occ_test::record(t, "energy after vs before", err_e, 0.02, "relative");
}

// A shell master whose elements were meshed with opposite node orders is turned to agree with
// its neighbours (warned); a Moebius strip cannot be (tests/malformed/contact_fe_fe_moebius.xml).
TEST(ContactFeFe, ShellMasterIsOrientedConsistently) {
    const std::string d = R"(  <CONTROL_ANALYSIS.TIME TIME_END="0.001" TIME_STEP="1e-5"/>
  <SYSTEM.MODEL NAME="S">
    <FE_MODEL NAME="F">
      <TABLE TYPE="COORDINATE.CARTESIAN"><![CDATA[
      | ID X Y Z |
      1 0 0 0
      2 0.01 0 0
      3 0.02 0 0
      4 0 0.01 0
      5 0.01 0.01 0
      6 0.02 0.01 0
      ]]></TABLE>
      <TABLE TYPE="ELEMENT.QUAD4"><![CDATA[
      | ID PART N1 N2 N3 N4 |
      1 1 1 2 5 4
      2 1 2 5 6 3
      ]]></TABLE>
      <MATERIAL.ISOLIN NAME="Steel" DENSITY="7800" E="2.1e11" NU="0.3"/>
      <PROPERTY.SHELL4 NAME="Prp" THICK="0.001"/>
      <PART ID="1" NAME="Sheet" MATERIAL="Steel" PROPERTY="Prp"/>
      <GROUP_FE NAME="Sheet_grp" PART_LIST="Sheet"/>
    </FE_MODEL>
  </SYSTEM.MODEL>
  <CONTACT.FE_FE NAME="Self" MASTER_SURFACE="/S/F/Sheet_grp" SLAVE_SURFACE="/S/F/Sheet_grp"/>
)";
    const Model m = model_of(d, "oriented");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("1 shell segment(s)"), std::string::npos) << m.warnings[0];
    const FeSurface& S = m.fe_surfaces.at(0);
    auto normal = [&](size_t s) {
        auto X = [&](int n) { return Vec3(m.fe.x0[3 * n], m.fe.x0[3 * n + 1], m.fe.x0[3 * n + 2]); };
        const auto& g = S.segments[s];
        return Vec3((X(g[2]) - X(g[0])).cross(X(g[3]) - X(g[1])));
    };
    EXPECT_GT(normal(0).dot(normal(1)), 0) << "the two shells must face the same way";
}

namespace {

// Two 4 x 4 SHELL4 sheets of 10 mm, 2 mm thick, 1 mm apart: every node of the upper one starts
// 1 mm deep in the lower one. `initial` the INITIAL_TYPE.
std::string overlapping_sheets(const std::string& initial) {
    std::ostringstream o;
    const int n = 4, nn = (n + 1) * (n + 1);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"1e-4\" TIME_STEP=\"1e-6\"/>\n"
      << occ::solver::testing::function("stress", "0 0\n1 1e9\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"stress\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"F\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\">| ID X Y Z |\n";
    for (int s = 0; s < 2; ++s)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) o << s * nn + i + (n + 1) * j + 1 << " " << 0.01 * i << " " << 0.01 * j << " " << 0.001 * s << "\n";
    o << "      </TABLE>\n      <TABLE TYPE=\"ELEMENT.QUAD4\">| ID PART N1 N2 N3 N4 |\n";
    int e = 0;
    for (int s = 0; s < 2; ++s)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = s * nn + i + (n + 1) * j + 1;
                o << ++e << " " << s + 1 << " " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
            }
    o << "      </TABLE>\n      <MATERIAL.ISOLIN NAME=\"Steel\" DENSITY=\"7800\" E=\"2.1e11\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SHELL4 NAME=\"Prp\" THICK=\"0.002\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Lower\" MATERIAL=\"Steel\" PROPERTY=\"Prp\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Upper\" MATERIAL=\"Steel\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"Lower_grp\" PART_LIST=\"Lower\"/>\n      <GROUP_FE NAME=\"Upper_grp\" PART_LIST=\"Upper\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"C\" MASTER_SURFACE=\"/S/F/Lower_grp\" SLAVE_SURFACE=\"/S/F/Upper_grp\" INITIAL_TYPE=\""
      << initial << "\"><CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.FE_FE>\n";
    return o.str();
}

}  // namespace

// INITIAL_TYPE with sheets that start 1 mm into each other: NONE pushes them apart at once, with
// the characteristic's stress at 1 mm on every node (1e9 Pa/m x 1 mm x the sheet's 0.0016 m^2
// = 1.6 kN in all); IGNORE leaves them alone (they never separate here, so never touch); REMOVE
// starts from zero force (the 1 mm is the offset) and pushes only deeper than that.
TEST(ContactFeFe, InitialPenetrationsFollowInitialType) {
    double first[3];
    const char* types[3] = {"NONE", "IGNORE", "REMOVE"};
    for (int q = 0; q < 3; ++q) {
        occ_test::HybridRun r(model_of(overlapping_sheets(types[q]), std::string("initial_") + types[q]));
        r.step();
        first[q] = r.cs.fe_resultant[0].z();
    }
    EXPECT_NEAR(first[0], 1e9 * 1e-3 * 0.04 * 0.04, 1e-6 * 1.6e3) << "NONE";
    // `occusim check` reports them: all 25 upper nodes, 1 mm deep (2 mm of half thicknesses, 1 mm apart)
    const std::string summary = contact::contact_summary(model_of(overlapping_sheets("IGNORE"), "initial_check"));
    EXPECT_NE(summary.find("INITIAL_TYPE IGNORE; 25 node(s) start penetrating, the deepest by 0.001 m"), std::string::npos) << summary;
    EXPECT_EQ(first[1], 0.0) << "IGNORE";
    EXPECT_EQ(first[2], 0.0) << "REMOVE";
    occ_test::record(occ_test::current_test(), "NONE: initial force vs the characteristic's (N)",
                     std::abs(first[0] - 1.6e3), 1.6e-3, "N");
}

// The reaction goes to the segment's nodes by the projection's weights: the slave's force F at
// x_s and -w_i F at the master nodes x_i have the moment (x_s - sum w_i x_i) x F = gap n x F, zero
// for a frictionless contact (F along n) exactly when the weights reproduce the projection
// point. The central difference keeps sum m x(n) x v(n+1/2) when the forces at x(n) have no
// net moment, so angular momentum is conserved to round-off. Here the bars' meshes do not
// match (2 x 2 against 3 x 3 elements across, the striker 2 mm off the axis), so the nodes
// land inside the faces with weights of every kind; a wrong share would show as a moment.
TEST(ContactFeFe, MismatchedMeshesExchangeAngularMomentumExactly) {
    const double L = 0.06, a = 0.012, gap = 5e-4;
    const fe::BoxMesh A = fe::box_mesh(6, 2, 2, {L, a, a}, {-L - gap, -a / 2 + 0.002, -a / 2});
    const fe::BoxMesh B = fe::box_mesh(6, 3, 3, {L, a, a}, {0, -a / 2, -a / 2});
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.002\" TIME_STEP=\"2e-6\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::function("contact_stress", "0 0\n1 1e10\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"contact_stress\" DAMP_COEF=\"1e5\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"F\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
    const int na = A.node_count();
    for (int i = 0; i < na; ++i) o << "      " << i + 1 << " " << A.x[3 * i] << " " << A.x[3 * i + 1] << " " << A.x[3 * i + 2] << "\n";
    for (int i = 0; i < B.node_count(); ++i)
        o << "      " << na + i + 1 << " " << B.x[3 * i] << " " << B.x[3 * i + 1] << " " << B.x[3 * i + 2] << "\n";
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.HEXA8\"><![CDATA[\n      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
    int e = 0;
    for (size_t k = 0; k < A.hexa.size() / 8; ++k) {
        o << "      " << ++e << " 1";
        for (int q = 0; q < 8; ++q) o << " " << A.hexa[8 * k + q] + 1;
        o << "\n";
    }
    for (size_t k = 0; k < B.hexa.size() / 8; ++k) {
        o << "      " << ++e << " 2";
        for (int q = 0; q < 8; ++q) o << " " << B.hexa[8 * k + q] + 1 + na;
        o << "\n";
    }
    o << "      ]]></TABLE>\n      <MATERIAL.ISOLIN NAME=\"Mat\" DENSITY=\"1000\" E=\"1e7\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"A_prt\" MATERIAL=\"Mat\" PROPERTY=\"Prp\"/>\n"
      << "      <PART ID=\"2\" NAME=\"B_prt\" MATERIAL=\"Mat\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"A_grp\" PART_LIST=\"A_prt\"/>\n      <GROUP_FE NAME=\"B_grp\" PART_LIST=\"B_prt\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"Bump\" MASTER_SURFACE=\"/S/F/B_grp\" SLAVE_SURFACE=\"/S/F/A_grp\">"
      << "<CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.FE_FE>\n";
    occ_test::HybridRun r(model_of(o.str(), "mismatched"));
    for (int i = 0; i < na; ++i) r.fe.v[3 * static_cast<size_t>(i)] = 1;
    auto angular = [&] {
        Vec3 l = Vec3::Zero();
        for (size_t i = 0; i < r.model.fe.node_ids.size(); ++i)
            l += r.model.fe.mass[i] * Vec3(r.fe.x[3 * i], r.fe.x[3 * i + 1], r.fe.x[3 * i + 2])
                                          .cross(Vec3(r.fe.v[3 * i], r.fe.v[3 * i + 1], r.fe.v[3 * i + 2]));
        return l;
    };
    const Vec3 l0 = angular();
    double worst = 0, touched = 0, odd_weights = 0;
    for (int i = 0; i < 1000; ++i) {
        r.step();
        worst = std::max(worst, (angular() - l0).norm() / l0.norm());
        touched = std::max(touched, r.cs.fe_resultant[0].norm());
        // a master force that is neither the whole nor nothing: a weight strictly inside (0, 1)
        for (size_t k = 0; k + 1 < r.cs.fe_forced.size(); ++k)
            if (r.cs.fe_forced[k].norm() > 0) {
                const double ratio = r.cs.fe_forced[k + 1].norm() / r.cs.fe_forced[k].norm();
                if (ratio > 0.01 && ratio < 0.99) odd_weights = 1;
            }
    }
    ASSERT_GT(touched, 1.0) << "the bars never touched";
    EXPECT_EQ(odd_weights, 1.0) << "no node landed inside a face: the weights were not exercised";
    EXPECT_LT(worst, 1e-12) << "angular momentum drifted";
    occ_test::record(occ_test::current_test(), "angular momentum, worst over the run", worst, 1e-12, "relative");
}

// A rubber cube (four 5 mm elements across) falls at 1 m/s onto a fixed steel sheet of shells
// (5 mm elements) of thickness T: the cube's nodes touch the sheet's face at T / 2 above its
// mid-surface and are stopped there, for a thin and for thick sheets (the search's capture
// depth takes the thicknesses in: a sheet thicker than it would be met already penetrated and
// passed through). Bound: the cube's lowest node stays above T / 2 less 0.5 mm (a tenth of an
// element; the contact's stiffness 1e10 Pa/m gives about 0.01 mm at the cube's deceleration),
// and the cube leaves upwards.
namespace {

// A rubber cube (four 5 mm elements across, 8 g) 1 mm above the face of a fixed steel sheet of
// 6 x 6 shells (5 mm) of thickness T, mid-surface z = 0, the cube's group the slave; a linear
// STRESS k_s with DAMP_COEF.
std::string cube_on_sheet_deck(double T, double k_s, double damping) {
    const fe::BoxMesh cube = fe::box_mesh(4, 4, 4, {0.02, 0.02, 0.02}, {0.005, 0.005, T / 2 + 0.001});
    const int nc = cube.node_count(), ns = 7 * 7;
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.004\" TIME_STEP=\"2e-6\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::function("contact_stress", "0 0\n1 " + std::to_string(k_s) + "\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"contact_stress\" DAMP_COEF=\"" << damping << "\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <BODY.RIGID NAME=\"Ground\" MASS=\"1\" INERTIA=\"1 1 1 0 0 0\"/>\n"
      << "    <JOINT.BRAC NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Ground\"/></JOINT.BRAC>\n    <FE_MODEL NAME=\"F\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
    for (int i = 0; i < nc; ++i) o << "      " << i + 1 << " " << cube.x[3 * i] << " " << cube.x[3 * i + 1] << " " << cube.x[3 * i + 2] << "\n";
    for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 7; ++i) o << "      " << nc + i + 7 * j + 1 << " " << 0.005 * i << " " << 0.005 * j << " 0\n";
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.HEXA8\"><![CDATA[\n      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
    for (size_t k = 0; k < cube.hexa.size() / 8; ++k) {
        o << "      " << k + 1 << " 1";
        for (int q = 0; q < 8; ++q) o << " " << cube.hexa[8 * k + q] + 1;
        o << "\n";
    }
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.QUAD4\"><![CDATA[\n      | ID PART N1 N2 N3 N4 |\n";
    int e = 100;
    std::string sheet_nodes;
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) {
            const int a = nc + i + 7 * j + 1;
            o << "      " << ++e << " 2 " << a << " " << a + 1 << " " << a + 8 << " " << a + 7 << "\n";
        }
    for (int k = 0; k < ns; ++k) sheet_nodes += (k ? " " : "") + std::to_string(nc + k + 1);
    o << "      ]]></TABLE>\n      <MATERIAL.ISOLIN NAME=\"Rubber\" DENSITY=\"1000\" E=\"1e6\" NU=\"0.3\"/>\n"
      << "      <MATERIAL.ISOLIN NAME=\"Steel\" DENSITY=\"7800\" E=\"2.1e11\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Solid\"/>\n      <PROPERTY.SHELL4 NAME=\"Sheet\" THICK=\"" << T << "\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Cube\" MATERIAL=\"Rubber\" PROPERTY=\"Solid\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Plate\" MATERIAL=\"Steel\" PROPERTY=\"Sheet\"/>\n"
      << "      <GROUP_FE NAME=\"Cube_grp\" PART_LIST=\"Cube\"/>\n      <GROUP_FE NAME=\"Plate_grp\" PART_LIST=\"Plate\"/>\n"
      << "      <SUPPORT NAME=\"Fix_sup\" BODY=\"Ground\" NODE_LIST=\"" << sheet_nodes << "\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"Drop\" MASTER_SURFACE=\"/S/F/Plate_grp\" SLAVE_SURFACE=\"/S/F/Cube_grp\">"
      << "<CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.FE_FE>\n";
    return o.str();
}

}  // namespace

TEST(ContactFeFe, ShellThicknessHoldsASolidAtItsFace) {
    for (const double T : {0.002, 0.006, 0.01}) {
        const int nc = fe::box_mesh(4, 4, 4, {0.02, 0.02, 0.02}).node_count();
        const std::string deck = cube_on_sheet_deck(T, 1e10, 1e5);
        occ_test::HybridRun r(model_of(deck, "shell_thickness"));
        for (int i = 0; i < nc; ++i) r.fe.v[3 * static_cast<size_t>(i) + 2] = -1;
        double lowest = 1;
        for (int i = 0; i < 2000; ++i) {
            r.step();
            for (int k = 0; k < nc; ++k) lowest = std::min(lowest, r.fe.x[3 * static_cast<size_t>(k) + 2]);
        }
        double pz = 0, m = 0;
        for (int k = 0; k < nc; ++k) pz += r.model.fe.mass[static_cast<size_t>(k)] * r.fe.v[3 * static_cast<size_t>(k) + 2], m += r.model.fe.mass[static_cast<size_t>(k)];
        EXPECT_GT(lowest, T / 2 - 5e-4) << "T = " << T << ": the cube went down to " << lowest << " m";
        EXPECT_GT(pz / m, 0) << "T = " << T << ": the cube did not bounce";
        occ_test::record(occ_test::current_test() + ".T" + std::to_string(static_cast<int>(std::lround(T * 1000))) + "mm",
                         "deepest below the sheet's face (m)", std::max(0.0, T / 2 - lowest), 5e-4, "m");
    }
}

// Friction on FE nodes: a stiff rubber cube resting on a plane tilted by 30 degrees (gravity
// tilted instead) with mu = 0.2 slides with g (sin a - mu cos a), as a rigid block does. The
// contact is damped (the nodes settle onto their springs within a millisecond) and the cube
// is stiff (its sag under its weight, 1e-6 m, moves nothing). Tolerance 1 % on the distance
// after 0.1 s: the regularisation's start-up (kFrictionSlip, as for MB_MB: 1e-3 of the distance)
// and the settling's first millisecond, when the normal force still rings (measured below).
TEST(ContactMbFe, RubberCubeSlidesDownATiltedPlaneAsCoulombSays) {
    const double a = 30 * 3.14159265358979323846 / 180, mu = 0.2, T = 0.1, h = 1e-5;
    const fe::BoxMesh cube = fe::box_mesh(3, 3, 3, {0.03, 0.03, 0.03}, {-0.015, -0.015, 0});
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << T << "\" TIME_STEP=\"" << h << "\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::constant("gx", 9.81 * std::sin(a)) << occ::solver::testing::constant("gz", -9.81 * std::cos(a))
      << occ::solver::testing::function("contact_stress", "0 0\n1 1e9\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"contact_stress\" DAMP_COEF=\"2e5\"/>\n"
      << "  <SYSTEM.REF_SPACE NAME=\"Ground\">\n"
      << "    <SURFACE.PLANE NAME=\"Floor\" POINT_1=\"-1 -1 0\" POINT_2=\"1 -1 0\" POINT_3=\"-1 1 0\"/>\n  </SYSTEM.REF_SPACE>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"F\">\n" << occ_test::box_tables(cube)
      << "      <MATERIAL.ISOLIN NAME=\"Rubber\" DENSITY=\"1000\" E=\"1e8\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Prp\"/>\n      <PART ID=\"1\" NAME=\"Cube\" MATERIAL=\"Rubber\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"Cube_grp\" PART_LIST=\"Cube\"/>\n    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <LOAD.SYSTEM_ACC AX_FUNC=\"gx\" AZ_FUNC=\"gz\" SYSTEM_LIST=\"S\"/>\n"
      << "  <CONTACT.MB_FE NAME=\"Slide\" MASTER_SURFACE=\"/Ground/Floor\" SLAVE_SURFACE=\"/S/F/Cube_grp\" FRIC_COEF=\"" << mu
      << "\"><CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.MB_FE>\n";
    occ_test::HybridRun r(model_of(o.str(), "slide"));
    auto centre_x = [&] {
        double s = 0, m = 0;
        for (size_t i = 0; i < r.model.fe.node_ids.size(); ++i) s += r.model.fe.mass[i] * r.fe.x[3 * i], m += r.model.fe.mass[i];
        return s / m;
    };
    const double x0 = centre_x();
    for (long i = 0; i < std::llround(T / h); ++i) r.step();
    const double expected = 0.5 * 9.81 * (std::sin(a) - mu * std::cos(a)) * T * T;
    const double err = std::abs(centre_x() - x0 - expected) / expected;
    EXPECT_LT(err, 0.01) << "slid " << centre_x() - x0 << " m, Coulomb " << expected << " m";
    occ_test::record(occ_test::current_test(), "distance after 0.1 s vs g (sin a - mu cos a) t^2 / 2", err, 0.01, "relative");
}

namespace {

// Two rubber cubes (edge 20 mm, n^3 hexahedra each, 8 g) turned to present an edge to each
// other: A by 45 degrees about x (its lowest edge along x), B about y (its highest along y),
// A above B with `gap` between the edges, which cross at their middles; one FE model, A's group
// the slave, B's the master (self: both cubes one group in contact with itself). A linear FORCE
// characteristic k (N per node, or per edge pair). B may be turned by psi about z and moved by
// (ox, oy), so that the crossing is off the edges' middles and slides along them.
struct Crossing {
    int n = 3;
    bool edges = true, self = false;
    double psi = 0, ox = 0, oy = 0;
    double vx = 0;   // A's sliding speed along its edge
};
std::string crossed_cubes_deck(const Crossing& cfg, double gap, double k, double t_end, double h) {
    const int n = cfg.n;
    const bool edges = cfg.edges, self = cfg.self;
    const double a = 0.02, s2 = std::sqrt(0.5), lift = a * s2 + 0.5 * gap, turn = cfg.psi, shift[2] = {cfg.ox, cfg.oy};
    const fe::BoxMesh cube = fe::box_mesh(n, n, n, {a, a, a}, {-a / 2, -a / 2, -a / 2});
    std::vector<fe::BoxMesh> cubes(2, cube);
    for (int c = 0; c < 2; ++c)
        for (int i = 0; i < cube.node_count(); ++i) {
            const double x = cube.x[3 * i], y = cube.x[3 * i + 1], z = cube.x[3 * i + 2];
            Vec3 p = c == 0 ? Vec3(x, s2 * (y - z), s2 * (y + z) + lift)    // about x
                            : Vec3(s2 * (x + z), y, s2 * (z - x) - lift);   // about y
            if (c == 1) p = Eigen::AngleAxisd(turn, Vec3::UnitZ()) * p + Vec3(shift[0], shift[1], 0);
            for (int q = 0; q < 3; ++q) cubes[static_cast<size_t>(c)].x[3 * i + q] = p[q];
        }
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << t_end << "\" TIME_STEP=\"" << h << "\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::function("edge_force", "0 0\n1 " + std::to_string(k) + "\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"Edge_chr\" LOAD_FUNC=\"edge_force\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"Cubes\">\n"
      << occ_test::boxes_tables(cubes)
      << "      <MATERIAL.ISOLIN NAME=\"Rubber\" DENSITY=\"1000\" E=\"1e7\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Prp\" FULL_INT=\"ON\"/>\n"
      << "      <PART ID=\"1\" NAME=\"A_prt\" MATERIAL=\"Rubber\" PROPERTY=\"Prp\"/>\n"
      << "      <PART ID=\"2\" NAME=\"B_prt\" MATERIAL=\"Rubber\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"A_grp\" PART_LIST=\"A_prt\"/>\n      <GROUP_FE NAME=\"B_grp\" PART_LIST=\"B_prt\"/>\n"
      << "      <GROUP_FE NAME=\"AB_grp\" PART_LIST=\"A_prt B_prt\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"Cross\" MASTER_SURFACE=\"/S/Cubes/" << (self ? "AB" : "B")
      << "_grp\" SLAVE_SURFACE=\"/S/Cubes/" << (self ? "AB" : "A") << "_grp\" EDGE_TO_EDGE=\""
      << (edges ? "ON" : "OFF") << "\">\n    <CONTACT_FORCE.CHAR CHAR=\"Edge_chr\"/>\n  </CONTACT.FE_FE>\n";
    return o.str();
}

}  // namespace

namespace {

struct Outcome {
    double deepest = 0, dP = 0, dL = 0, va = 0, vb = 0, energy = 0;
};
// Cube A falls at v0 (and slides at x.vx); after t_end: the deepest crossing of A's lowest node
// below B's highest, the worst momentum and angular momentum changes, the cubes' mean vertical
// speeds, the energy against the impact's.
Outcome run_crossed(const Crossing& x, double v0, double k, double h, double t_end, double gap) {
    occ_test::HybridRun r(model_of(crossed_cubes_deck(x, gap, k, t_end, h), "crossed_cubes"));
    const size_t nn = r.model.fe.node_ids.size(), half = nn / 2;
    for (size_t i = 0; i < half; ++i) r.fe.v[3 * i + 2] = -v0, r.fe.v[3 * i] = x.vx;   // cube A falls
    auto moments = [&](Vec3& P, Vec3& L) {
        P = L = Vec3::Zero();
        for (size_t i = 0; i < nn; ++i) {
            const Vec3 pos(r.fe.x[3 * i], r.fe.x[3 * i + 1], r.fe.x[3 * i + 2]), v(r.fe.v[3 * i], r.fe.v[3 * i + 1], r.fe.v[3 * i + 2]);
            P += r.model.fe.mass[i] * v;
            L += r.model.fe.mass[i] * pos.cross(v);
        }
    };
    Vec3 P0, L0, P, L;
    moments(P0, L0);
    Outcome out;
    const double m_cube = 1000 * 0.02 * 0.02 * 0.02;
    for (long i = 0; i < std::llround(t_end / h) && !r.fe.failed; ++i) {
        r.step();
        double low = 1e9, top = -1e9;   // A's lowest and B's highest node
        for (size_t q = 0; q < nn; ++q) (q < half ? low : top) = q < half ? std::min(low, r.fe.x[3 * q + 2]) : std::max(top, r.fe.x[3 * q + 2]);
        out.deepest = std::max(out.deepest, top - low);
        moments(P, L);
        out.dP = std::max(out.dP, (P - P0).norm() / (m_cube * v0));
        out.dL = std::max(out.dL, (L - L0).norm() / (m_cube * v0 * 0.02));
    }
    for (size_t q = 0; q < nn; ++q) (q < half ? out.va : out.vb) += r.model.fe.mass[q] * r.fe.v[3 * q + 2] / m_cube;
    const fe::FeEnergies e = fe::energies(r.model.fe, r.fe);
    out.energy = (e.kinetic + e.internal + e.hourglass) / (0.5 * m_cube * (v0 * v0 + x.vx * x.vx)) - 1;
    return out;
}

}  // namespace

// Edge to edge: cube A falls at v0 = 1 m/s onto cube B at rest, edge across edge. No node of
// either meets a face of the other (the crossing is mid-element: n = 3), so node to segment
// sees nothing until the cubes are a third of an element into each other, and with one
// element per cube (its nodes the corners) half the cube: they pass through. With
// EDGE_TO_EDGE the edges push apart at the crossing:
// - the deepest crossing against the contact spring's: a rigid pair of reduced mass mu = m / 2
//   on the spring k stops within v0 sqrt(mu / k) = 0.80 mm; the rubber's own give at the edge
//   adds (its local stiffness, about E times the element's size, is ten times k), so bound 1.5
//   times that; without the edges the same run goes past 3 mm (checked, so the test can fail);
// - the cubes swap their velocities as rigid bodies would (equal masses, the force through both
//   centres by symmetry): the contact lasts pi sqrt(mu / k) = 2.5 ms, six times the cubes'
//   lowest period (about 2 a / c = 0.4 ms), so little is left ringing: 3 % of v0;
// - momentum and angular momentum exactly (the four nodes' forces are along P - Q): 1e-12, 1e-10;
// - frictionless and elastic, the energy after they part is the impact's, within the issue's 1 %.
// The same with both cubes one group in self contact: each pair of edges is taken once, so the
// deepest crossing is the two groups' within 5 % (taken twice, the spring doubles: 1 / sqrt(2)).
TEST(ContactFeFe, EdgesCrossingWhereNoNodeMeetsAFacePushApart) {
    const double v0 = 1, k = 6.3e3, h = 1e-5, t_end = 6e-3, gap = 2e-4;
    Crossing x;
    const Outcome on = run_crossed(x, v0, k, h, t_end, gap);
    x.edges = false;
    const Outcome off = run_crossed(x, v0, k, h, t_end, gap);
    x.edges = x.self = true;
    const Outcome self = run_crossed(x, v0, k, h, t_end, gap);
    const double mu = 0.5 * 1000 * 0.02 * 0.02 * 0.02, rigid = v0 * std::sqrt(mu / k);
    EXPECT_GT(off.deepest, 3e-3) << "without EDGE_TO_EDGE the edges were still stopped: the test shows nothing";
    EXPECT_LT(on.deepest, 1.5 * rigid) << "the edges crossed by " << on.deepest << " m; the contact spring's " << rigid << " m";
    EXPECT_GT(on.deepest, 0.5 * rigid) << "they hardly touched";
    const double swap = std::max(std::abs(on.va), std::abs(on.vb + v0)) / v0;
    EXPECT_LT(swap, 0.03) << "A " << on.va << " m/s, B " << on.vb << " m/s after; rigid: 0 and " << -v0;
    EXPECT_LT(on.dP, 1e-12);
    EXPECT_LT(on.dL, 1e-10);
    EXPECT_LT(std::abs(on.energy), 0.01);
    EXPECT_NEAR(self.deepest / on.deepest, 1, 0.05) << "self contact: the edges crossed by " << self.deepest << " m";
    EXPECT_LT(std::max(std::abs(self.va), std::abs(self.vb + v0)) / v0, 0.03) << "self contact";
    EXPECT_LT(std::abs(self.energy), 0.01) << "self contact";
    EXPECT_LT(self.dL, 1e-10) << "self contact";
    const std::string t = occ_test::current_test();
    occ_test::record(t, "energy after vs before", std::abs(on.energy), 0.01, "relative");
    occ_test::record(t, "deepest crossing / the contact spring's (rigid) depth", on.deepest / rigid, 1.5, "ratio");
    occ_test::record(t, "velocities after vs the rigid swap", swap, 0.03, "of v0");
    occ_test::record(t, "momentum, worst over the run", on.dP, 1e-12, "relative");
    occ_test::record(t, "angular momentum, worst over the run", on.dL, 1e-10, "relative");
}

// EDGE_TO_EDGE between shell sheets (which have no solid edges) is a warning with the
// contact's line, not silence: the option would do nothing.
TEST(ContactFeFe, EdgeToEdgeWithoutSolidEdgesIsWarned) {
    std::string deck = overlapping_sheets("NONE");
    const std::string key = "INITIAL_TYPE=\"NONE\"";
    deck.replace(deck.find(key), key.size(), key + " EDGE_TO_EDGE=\"ON\"");
    const Model m = model_of(deck, "edge_sheets");
    const bool warned = std::any_of(m.warnings.begin(), m.warnings.end(), [](const std::string& w) {
        return w.find("EDGE_TO_EDGE") != std::string::npos && w.find("does nothing") != std::string::npos;
    });
    EXPECT_TRUE(warned);
}

// The pre-stressed start with contact: a foam column (0.1 m tall, 2 x 2 x 8 hexahedra, NU 0, so
// one-dimensional) standing on a floor (CONTACT.MB_FE, a linear STRESS k_s) under gravity
// settles onto the floor before TIME_START. Closed form of the column under its own weight on
// the contact springs: the bottom carries rho g H, the springs give rho g H / k_s, the column
// shortens by rho g H^2 / (2 E); a linear element's nodal displacements are exact for that
// (the body force lumped as the consistent one), so the top sinks by their sum within what the
// settling leaves of its motion (e^-10 of the first sag: 1e-4; tolerance 1e-3). The floor then
// carries the column's weight (1e-3), and the run starts at rest: no node moves faster than
// 1 mm/s over the first 20 ms (falling unsettled for that long: 0.2 m/s).
// Without contact during the settling the column falls through the floor's place for 50 ms.
TEST(ContactMbFe, ColumnSettlesOntoItsFloorBeforeTheStart) {
    const double H = 0.1, a = 0.02, rho = 100, E = 1e6, k_s = 1e7, g = 9.81, h = 1e-4;
    const fe::BoxMesh mesh = fe::box_mesh(2, 2, 8, {a, a, H}, {-a / 2, -a / 2, 0});
    std::ostringstream o;
    o.precision(17);
    // half the critical damping of a bottom node on its spring, per area (as the plate tests)
    const double node_mass_per_area = rho * H / 8 / 2, damping = 0.5 * 2 * std::sqrt(k_s * node_mass_per_area);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.02\" TIME_STEP=\"" << h << "\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::constant("gz", -g)
      << occ::solver::testing::function("floor_stress", "0 0\n1 " + std::to_string(k_s) + "\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"Floor_chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"floor_stress\" DAMP_COEF=\"" << damping << "\"/>\n"
      << "  <SYSTEM.REF_SPACE NAME=\"Ground\">\n"
      << "    <SURFACE.PLANE NAME=\"Floor\" POINT_1=\"-1 -1 0\" POINT_2=\"1 -1 0\" POINT_3=\"-1 1 0\" CHAR=\"Floor_chr\"/>\n"
      << "  </SYSTEM.REF_SPACE>\n  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"Column_fem\">\n"
      << occ_test::box_tables(mesh)
      << "      <MATERIAL.ISOLIN NAME=\"Foam\" DENSITY=\"" << rho << "\" E=\"" << E << "\" NU=\"0\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Column_prt\" MATERIAL=\"Foam\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"Column_grp\" PART_LIST=\"Column_prt\"/>\n"
      << "    </FE_MODEL>\n    <INITIAL.FE_MODEL FE_MODEL=\"Column_fem\" SETTLE_TIME=\"0.05\"/>\n  </SYSTEM.MODEL>\n"
      << "  <LOAD.SYSTEM_ACC AZ_FUNC=\"gz\" SYSTEM_LIST=\"S\"/>\n"
      << "  <CONTACT.MB_FE NAME=\"Stand\" MASTER_SURFACE=\"/Ground/Floor\" SLAVE_SURFACE=\"/S/Column_fem/Column_grp\"/>\n";
    occ_test::HybridRun r(model_of(o.str(), "settled_column"));
    ASSERT_GT(occ::solver::settle(r.model, r.mb, r.fe, r.c, &r.cs), 0);
    const int top = mesh.node(1, 1, 8);
    const double sink = -r.fe.x[3 * static_cast<size_t>(top) + 2] + H;
    const double expect = rho * g * H / k_s + rho * g * H * H / (2 * E);
    const double weight = rho * a * a * H * g;
    const double e_sink = std::abs(sink - expect) / expect, e_weight = std::abs(r.cs.fe_resultant[0].z() - weight) / weight;
    EXPECT_LT(e_sink, 1e-3) << "the top sank " << sink << " m; closed form " << expect << " m";
    EXPECT_LT(e_weight, 1e-3) << "the floor carries " << r.cs.fe_resultant[0].z() << " N of " << weight << " N";
    double fastest = 0;
    for (int i = 0; i < 200 && !r.fe.failed; ++i) {
        r.step();
        for (size_t q = 0; q < r.fe.v.size(); ++q) fastest = std::max(fastest, std::abs(r.fe.v[q]));
    }
    EXPECT_LT(fastest, 1e-3) << "the settled column moved at " << fastest << " m/s";
    const std::string t = occ_test::current_test();
    occ_test::record(t, "settled sink of the top vs closed form", e_sink, 1e-3, "relative");
    occ_test::record(t, "floor's force after settling vs the weight", e_weight, 1e-3, "relative");
    occ_test::record(t, "fastest node over 20 ms after the start (m/s)", fastest, 1e-3, "m/s");
}

// OUTPUT_CONTACT of a CONTACT.FE_FE through the recorder (simulate, the HDF5 file): a foam block
// (20 mm cube, 2 x 2 x 2) resting on a base block whose nodes are supported on a fixed body,
// both in one FE model, settled under gravity by the pre-stressed start. At rest the contact
// carries the block's weight m g, so every sample of the output's Z and RES is m g within the
// settling's remnant (e^-10 of the first sag's force swing: 1e-4; tolerance 1e-3), X and Y are
// 0 to round-off (1e-9 of m g), and the run's energy balance stays within 1e-6 J (nothing moves).
TEST(ContactFeFe, OutputContactOfARestingBlockIsItsWeightInTheFile) {
    const double a = 0.02, rho = 200, g = 9.81, k_s = 1e8;
    const fe::BoxMesh base = fe::box_mesh(2, 2, 1, {a, a, 0.004}, {-a / 2, -a / 2, -0.004});   // thinner than the capture depth
    const fe::BoxMesh top = fe::box_mesh(2, 2, 2, {a, a, a}, {-a / 2, -a / 2, 0});
    const double node_mass_per_area = rho * a / 2 / 2, damping = 0.5 * 2 * std::sqrt(k_s * node_mass_per_area);
    std::ostringstream o;
    o.precision(17);
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.01\" TIME_STEP=\"1e-4\" INT_MTH=\"EULER\"/>\n"
      << "  <CONTROL_OUTPUT TIME_STEP=\"1e-3\"/>\n"
      << occ::solver::testing::constant("gz", -g)
      << occ::solver::testing::function("rest_stress", "0 0\n1 " + std::to_string(k_s) + "\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"Rest_chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"rest_stress\" DAMP_COEF=\"" << damping << "\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n"
      << "    <BODY.RIGID NAME=\"Ground_bod\" MASS=\"1\" INERTIA=\"1e-3 1e-3 1e-3 0 0 0\"/>\n"
      << "    <JOINT.BRAC NAME=\"Ground_jnt\"><CRDSYS_OBJECT_2.MB BODY=\"Ground_bod\"/></JOINT.BRAC>\n"
      << "    <FE_MODEL NAME=\"Blocks_fem\">\n"
      << occ_test::boxes_tables({base, top})
      << "      <MATERIAL.ISOLIN NAME=\"Foam\" DENSITY=\"" << rho << "\" E=\"1e6\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Base_prt\" MATERIAL=\"Foam\" PROPERTY=\"Prp\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Top_prt\" MATERIAL=\"Foam\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"Base_grp\" PART_LIST=\"Base_prt\"/>\n      <GROUP_FE NAME=\"Top_grp\" PART_LIST=\"Top_prt\"/>\n"
      << "      <SUPPORT NAME=\"Base_sup\" BODY=\"Ground_bod\" NODE_LIST=\"";
    for (int i = 0; i < base.node_count(); ++i) o << (i ? " " : "") << i + 1;
    o << "\"/>\n    </FE_MODEL>\n    <INITIAL.FE_MODEL FE_MODEL=\"Blocks_fem\" SETTLE_TIME=\"0.05\"/>\n  </SYSTEM.MODEL>\n"
      << "  <LOAD.SYSTEM_ACC AZ_FUNC=\"gz\" SYSTEM_LIST=\"S\"/>\n"
      << "  <CONTACT.FE_FE NAME=\"Rest\" MASTER_SURFACE=\"/S/Blocks_fem/Base_grp\" SLAVE_SURFACE=\"/S/Blocks_fem/Top_grp\">\n"
      << "    <CONTACT_FORCE.CHAR CHAR=\"Rest_chr\"/>\n  </CONTACT.FE_FE>\n"
      << "  <OUTPUT_CONTACT NAME=\"rest_force\" CONTACT=\"Rest\"/>\n";
    // `occusim check` sees no initial penetration: the block's nodes lie on the base's top face, and
    // the base's bottom faces 4 mm below them (within the search's 5 mm capture) do not face them
    const std::string summary = contact::contact_summary(model_of(o.str(), "resting_block_check"));
    EXPECT_EQ(summary.find("start penetrating"), std::string::npos) << summary;
    const auto r = occ::solver::testing::run(model_of(o.str(), "resting_block"), "resting_block");
    ASSERT_TRUE(r.result.completed) << r.result.message;
    const double weight = rho * a * a * a * g;
    const std::vector<double> X = r.file.component("rest_force", "X"), Y = r.file.component("rest_force", "Y"),
                              Z = r.file.component("rest_force", "Z"), R = r.file.component("rest_force", "RES");
    ASSERT_EQ(Z.size(), 11u);
    double worst = 0, side = 0;
    for (size_t i = 0; i < Z.size(); ++i) {
        worst = std::max({worst, std::abs(Z[i] - weight) / weight, std::abs(R[i] - weight) / weight});
        side = std::max({side, std::abs(X[i]) / weight, std::abs(Y[i]) / weight});
    }
    EXPECT_LT(worst, 1e-3) << "the contact carries " << Z.front() << " N of " << weight << " N";
    EXPECT_LT(side, 1e-9);
    const double balance = occ::solver::testing::max_abs(r.file.read_doubles("/energy/balance_error"));
    EXPECT_LT(balance, 1e-6);
    occ_test::record(occ_test::current_test(), "OUTPUT_CONTACT Z and RES vs the resting block's weight", worst, 1e-3, "relative");
}

// A shell is two-sided, and a node touching it keeps the side it came from. The cube of
// ShellThicknessHoldsASolidAtItsFace falls at 1 m/s on a 10 mm sheet held by a soft contact
// (k_s = 2e5 Pa/m: over the cube's 4e-4 m^2 the undamped rigid cube would stop 1/2 k d^2 =
// 1/2 m v^2 at d = 10 mm below the face, 5 mm past the mid-surface). Its nodes do cross the
// mid-surface (checked), and are still pushed back up: the cube leaves upwards with its impact
// speed (elastic, undamped: energy within the issue's 1 %). A node that took the side it now
// is on would be pushed on through the sheet.
TEST(ContactFeFe, ANodePastAShellsMidSurfaceIsPushedBackToItsSide) {
    const double T = 0.01, v0 = 1;
    const int nc = fe::box_mesh(4, 4, 4, {0.02, 0.02, 0.02}).node_count();
    std::string deck = cube_on_sheet_deck(T, 2e5, 0);
    const std::string time = "TIME_END=\"0.004\" TIME_STEP=\"2e-6\"";   // the contact lasts pi sqrt(m / k) = 31 ms
    deck.replace(deck.find(time), time.size(), "TIME_END=\"0.04\" TIME_STEP=\"2e-5\"");
    const std::string steel = "NAME=\"Steel\"";   // rigid: its shells' 1 us step would set the run's
    deck.replace(deck.find(steel), steel.size(), steel + " RIGID=\"ON\"");
    occ_test::HybridRun r(model_of(deck, "shell_side"));
    for (int i = 0; i < nc; ++i) r.fe.v[3 * static_cast<size_t>(i) + 2] = -v0;
    double lowest = 1;
    for (int i = 0; i < 2000 && !r.fe.failed; ++i) {
        r.step();
        for (int k = 0; k < nc; ++k) lowest = std::min(lowest, r.fe.x[3 * static_cast<size_t>(k) + 2]);
    }
    double pz = 0, m = 0, T_kin = 0;
    for (int k = 0; k < nc; ++k) {
        const auto q = static_cast<size_t>(k);
        pz += r.model.fe.mass[q] * r.fe.v[3 * q + 2];
        m += r.model.fe.mass[q];
        for (int c = 0; c < 3; ++c) T_kin += 0.5 * r.model.fe.mass[q] * r.fe.v[3 * q + static_cast<size_t>(c)] * r.fe.v[3 * q + static_cast<size_t>(c)];
    }
    const fe::FeEnergies e = fe::energies(r.model.fe, r.fe);
    const double E0 = 0.5 * m * v0 * v0, energy = std::abs(e.kinetic + e.internal + e.hourglass - E0) / E0;
    EXPECT_LT(lowest, 0) << "the nodes never crossed the mid-surface: the test shows nothing";
    EXPECT_GT(pz / m, 0.9 * v0) << "the cube was not sent back up (" << pz / m << " m/s)";
    EXPECT_LT(energy, 0.01);
    occ_test::record(occ_test::current_test(), "energy after the rebound vs before", energy, 0.01, "relative");
}

// The crossing slides along the edges: cube B turned about z and moved off the middles, so the
// master edge the crossing sits on changes during the contact; and cube A sliding along its
// own edge at 2 m/s, so the slave edge changes. The crossing is handed on from edge to edge:
// - the edges hold the cubes: shallower than node to segment alone, which catches them only
//   once nodes meet faces (measured 1.3 against 4.3 mm, 1.0 against 3.4 mm);
// - momentum and angular momentum exact;
// - the energy: before the hand-on a crossing that left its edges was dropped already deep, and
//   a node contact caught the cubes deep inside each other: +101 % (turned case). With it,
//   +1.9 % and -6.9 % (node to segment alone loses 4.4 % in the sliding case): near a slave
//   node the node's contact and the edge's act together. The issue's 1 % is not met by sliding
//   crossings (open: docs/theory-contact.md section 6); the bound here, 10 %, is what says the
//   crossing is never lost.
TEST(ContactFeFe, AnEdgeCrossingSlidingAlongTheEdgesIsHandedOn) {
    const double v0 = 1, k = 6.3e3, h = 1e-5, t_end = 8e-3, gap = 2e-4;
    Crossing turned;
    turned.psi = 0.5, turned.ox = 0.004, turned.oy = -0.003;
    Crossing sliding;
    sliding.vx = -2;
    double worst = 0;
    for (const Crossing& x : {turned, sliding}) {
        const Outcome on = run_crossed(x, v0, k, h, t_end, gap);
        Crossing no_edges = x;
        no_edges.edges = false;
        const Outcome off = run_crossed(no_edges, v0, k, h, t_end, gap);
        const std::string what = "psi " + std::to_string(x.psi) + ", vx " + std::to_string(x.vx);
        EXPECT_LT(on.deepest, 0.5 * off.deepest) << what;
        EXPECT_LT(std::abs(on.energy), 0.1) << what;
        EXPECT_LT(on.dP, 1e-12) << what;
        EXPECT_LT(on.dL, 1e-10) << what;
        worst = std::max(worst, std::abs(on.energy));
    }
    occ_test::record(occ_test::current_test(), "energy after vs before (sliding crossings; open: 1 % not met)", worst, 0.1, "relative");
}

// Self contact of a thin part: a 40 x 40 x 2 mm plate of 4 x 4 x 1 hexahedra in contact with
// itself, at rest, no load. Each node of one face lies 2 mm behind the other face, through the
// plate's own material, within the search's capture depth (half a 10 mm segment): an initial
// penetration that no contact should push. In self contact INITIAL_TYPE NONE leaves it alone,
// so the plate stays at rest (every node below 1e-9 m/s after 1 ms; found by review: the plate
// was thrown at 16 m/s).
TEST(ContactFeFe, AThinPartInSelfContactStaysAtRest) {
    const fe::BoxMesh plate = fe::box_mesh(4, 4, 1, {0.04, 0.04, 0.002});
    std::ostringstream o;
    o << "  <CONTROL_ANALYSIS.TIME TIME_END=\"1e-3\" TIME_STEP=\"1e-5\" INT_MTH=\"EULER\"/>\n"
      << occ::solver::testing::function("stress", "0 0\n1 1e9\n")
      << "  <CHARACTERISTIC.CONTACT NAME=\"chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"stress\"/>\n"
      << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"F\">\n" << occ_test::box_tables(plate)
      << "      <MATERIAL.ISOLIN NAME=\"Foam\" DENSITY=\"100\" E=\"1e6\" NU=\"0.3\"/>\n      <PROPERTY.SOLID8 NAME=\"Prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Plate\" MATERIAL=\"Foam\" PROPERTY=\"Prp\"/>\n      <GROUP_FE NAME=\"Plate_grp\" PART_LIST=\"Plate\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"Self\" MASTER_SURFACE=\"/S/F/Plate_grp\" SLAVE_SURFACE=\"/S/F/Plate_grp\" EDGE_TO_EDGE=\"ON\">"
         "<CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.FE_FE>\n";
    occ_test::HybridRun r(model_of(o.str(), "thin_self"));
    double fastest = 0;
    for (int i = 0; i < 100 && !r.fe.failed; ++i) {
        r.step();
        for (const double v : r.fe.v) fastest = std::max(fastest, std::abs(v));
    }
    EXPECT_LT(fastest, 1e-9) << "the plate at rest moved at " << fastest << " m/s";
}

// A NULL-material mesh supported on a body is that body's contact surface (the source's way to
// give a rigid body an accurate shape): the sheet of cube_on_sheet_deck made NULL (massless,
// no stiffness) and carried by a free 10 g body (its centre of gravity under the cube's, so it
// is struck square and does not turn), struck by the 8 g rubber cube at 1 m/s. The
// contact's reactions on the supported nodes reach the body through the supports, so once the
// cube has left, cube + body hold the impact's momentum (the supports' extrapolated loads add up
// to the reactions' impulse when the contact starts and ends at zero: round-off, 1e-9 of it),
// the body moves off downwards (a rigid elastic pair: 2 m_c / (m_c + m_b) v0 = 0.89 m/s; less
// here, as the cube keeps some of the energy ringing: bound half the plastic pair's speed) and
// the two part, the cube left slower than the body.
TEST(ContactFeFe, ANullMeshOnAFreeBodyIsItsContactSurface) {
    const double v0 = 1, m_body = 0.01;
    std::string deck = cube_on_sheet_deck(0.002, 1e9, 0);
    auto replace = [&](const std::string& from, const std::string& to) {
        const auto at = deck.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        deck.replace(at, from.size(), to);
    };
    replace("TIME_END=\"0.004\" TIME_STEP=\"2e-6\"", "TIME_END=\"0.01\" TIME_STEP=\"2e-6\"");
    replace("<BODY.RIGID NAME=\"Ground\" MASS=\"1\" INERTIA=\"1 1 1 0 0 0\"/>",
            "<BODY.RIGID NAME=\"Ground\" MASS=\"" + std::to_string(m_body) +
                "\" CENTRE_OF_GRAVITY=\"0.015 0.015 0\" INERTIA=\"1e-6 1e-6 1e-6 0 0 0\"/>");   // under the cube's centre
    replace("<JOINT.BRAC NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Ground\"/></JOINT.BRAC>",
            "<JOINT.FREE NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Ground\"/></JOINT.FREE>");
    replace("<MATERIAL.ISOLIN NAME=\"Steel\" DENSITY=\"7800\" E=\"2.1e11\" NU=\"0.3\"/>", "<MATERIAL.NULL NAME=\"Steel\"/>");
    occ_test::HybridRun r(model_of(deck, "null_sheet"));
    const int nc = fe::box_mesh(4, 4, 4, {0.02, 0.02, 0.02}).node_count();
    double m_cube = 0;
    for (int i = 0; i < nc; ++i) {
        r.fe.v[3 * static_cast<size_t>(i) + 2] = -v0;
        m_cube += r.model.fe.mass[static_cast<size_t>(i)];
    }
    double touched = 0;
    for (int i = 0; i < 5000 && !r.fe.failed; ++i) {
        r.step();
        touched = std::max(touched, r.cs.fe_resultant[0].norm());
    }
    ASSERT_GT(touched, 0) << "the cube never touched the NULL sheet";
    ASSERT_EQ(r.cs.fe_resultant[0].norm(), 0) << "still in contact at the end";
    double pc = 0;
    for (int i = 0; i < nc; ++i) pc += r.model.fe.mass[static_cast<size_t>(i)] * r.fe.v[3 * static_cast<size_t>(i) + 2];
    const double pb = m_body * r.mb.body_vel[0].z(), p0 = -m_cube * v0;
    const double err = std::abs(pc + pb - p0) / std::abs(p0);
    EXPECT_LT(err, 1e-9) << "cube " << pc << ", body " << pb << " kg m/s; impact " << p0;
    EXPECT_LT(r.mb.body_vel[0].z(), -0.5 * m_cube * v0 / (m_cube + m_body)) << "the body hardly moved";
    EXPECT_GT(pc / m_cube, r.mb.body_vel[0].z()) << "the cube follows the body faster than it: they have not parted";
    occ_test::record(occ_test::current_test(), "momentum of cube + body after the impact vs before", err, 1e-9, "relative");
}
