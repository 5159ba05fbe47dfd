// CONTACT.MB_MB against closed forms: a ball dropped on a plane rebounds to the height its
// characteristic's hysteresis leaves (elastic: the drop height); a ball on a tilted plane slides
// with g (sin a - mu cos a) when it cannot turn, and rolls with 5/7 g sin a when it can and
// friction holds it; two ellipsoids colliding in free space exchange momentum and angular
// momentum and never make any. Each tolerance is argued next to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "solver/contact/contact.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

using namespace occ::solver;
using occ::solver::testing::model_of;

namespace {

constexpr double kG = 9.81, kPi = 3.14159265358979323846;

// The contact tests step through the shared Stepper (restraints, point loads, contacts), and
// check after every step that the state stayed finite.
struct ContactStepper : occ::solver::testing::Stepper {
    using Stepper::Stepper;
    void step(double dt) {
        Stepper::step(dt);
        ASSERT_FALSE(st.failed);
    }
};

std::string head(double t_end, double dt, const char* method = "RUNGE_KUTTA") {
    char b[256];
    std::snprintf(b, sizeof b, "  <CONTROL_ANALYSIS.TIME TIME_END=\"%.17g\" TIME_STEP=\"%.17g\" INT_MTH=\"%s\"/>\n", t_end, dt,
                  method);
    return b;
}

const char* kBallShell =
    R"(<SURFACE.ELLIPSOID NAME="Shell" SEMI_AXIS="0.05 0.05 0.05"><CRDSYS_OBJECT_1.MB BODY="Ball"/></SURFACE.ELLIPSOID>)";

// A 1 kg ball of radius 0.05 m on a free joint, its centre `z0` above a plane z = 0 (a 2 m
// square in the reference space), gravity (gx, 0, gz); `chr` the contact characteristic, `fric`
// extra CONTACT.MB_MB attributes, `inertia` the ball's Ixx = Iyy = Izz. `shell` replaces the
// ball's surface (named "Shell", on body "Ball"), turned by `r2` about y.
std::string ball_deck(double t_end, double dt, double z0, const std::string& chr, double gx, double gz,
                      const std::string& fric = "", double inertia = 0.001, const std::string& shell = kBallShell,
                      double r2 = 0) {
    char b[4096];
    std::snprintf(b, sizeof b, R"(  <SYSTEM.REF_SPACE NAME="Ground">
    <SURFACE.PLANE NAME="Floor" POINT_1="-1 -1 0" POINT_2="1 -1 0" POINT_3="-1 1 0"/>
  </SYSTEM.REF_SPACE>
  <SYSTEM.MODEL NAME="S">
    <BODY.RIGID NAME="Ball" MASS="1" INERTIA="%.17g %.17g %.17g 0 0 0"/>
    <JOINT.FREE NAME="Free"><CRDSYS_OBJECT_2.MB BODY="Ball"/></JOINT.FREE>
    <INITIAL.JOINT_POS JOINT="Free" D3="%.17g" R2="%.17g"/>
    %s
  </SYSTEM.MODEL>
  <LOAD.SYSTEM_ACC AX_FUNC="gx" AZ_FUNC="gz" SYSTEM_LIST="S"/>
  <CONTACT.MB_MB NAME="Drop" MASTER_SURFACE="/Ground/Floor" SLAVE_SURFACE="/S/Shell" %s>
    <CONTACT_FORCE.CHAR CHAR="ball_chr"/>
  </CONTACT.MB_MB>
  <OUTPUT_CONTACT NAME="drop_force" CONTACT="Drop"/>
)",
                  inertia, inertia, inertia, z0, r2, shell.c_str(), fric.c_str());
    return head(t_end, dt) + occ::solver::testing::constant("gx", gx) + occ::solver::testing::constant("gz", gz) + chr + b;
}

std::string characteristic(double k, double k_unload) {
    std::string c = occ::solver::testing::linear("ball_load", k);
    char b[256];
    if (k_unload > 0)
        std::snprintf(b, sizeof b, "  <CHARACTERISTIC.CONTACT NAME=\"ball_chr\" LOAD_FUNC=\"ball_load\" HYS_MODEL=\"2\" HYS_SLOPE=\"%.17g\"/>\n",
                      k_unload);
    else
        std::snprintf(b, sizeof b, "  <CHARACTERISTIC.CONTACT NAME=\"ball_chr\" LOAD_FUNC=\"ball_load\"/>\n");
    return c + b;
}

// Steps a ball of radius r dropped from h0 above a floor at z = 0 until past the top of its
// first rebound: its deepest penetration and the rebound's height above touching.
struct Drop {
    double deepest = 0, peak = -1;
    bool bounced = false;
};
Drop drop_and_rebound(ContactStepper& s, double r, double h0, double dt) {
    Drop d;
    double z_prev = r + h0;
    for (int i = 0; i < 25000; ++i) {
        s.step(dt);
        const double z = s.st.body_pos[0].z();
        d.deepest = std::max(d.deepest, r - z);
        if (z < r) d.bounced = true;
        if (d.bounced && z > r) d.peak = std::max(d.peak, z - r);
        if (d.bounced && z > r && z < z_prev && d.peak > 0) break;   // past the rebound's top
        z_prev = z;
    }
    return d;
}

// The closed form of a drop from h0 above touching onto a linear characteristic k (unloading
// slope k_u with HYS_MODEL 2, 0: elastic), gravity acting throughout (the test below says how).
struct Rebound {
    double deepest = 0, height = 0;
};
Rebound rebound(double m, double k, double ku, double h0) {
    Rebound r;
    r.deepest = (m * kG + std::sqrt(m * kG * m * kG + 2 * k * m * kG * h0)) / k;
    r.height = h0;
    if (ku > 0) {
        const double d = r.deepest, ds = d - k * d / ku;
        r.height = ((k * d) * (k * d) / (2 * ku) - m * kG * (d - ds)) / (m * kG) - ds;
    }
    return r;
}

}  // namespace

// Dropped from h0 = 0.1 m above touching onto a linear characteristic k = 1e5 N/m. Closed form
// (energy, gravity acting throughout): the deepest penetration d solves k d^2 / 2 = m g (h0 + d);
// elastic, the ball comes back to h0. With HYS_MODEL 2 (unloading slope k_u = 4 k) the force drops
// along k_u from (d, k d): it separates at d_s = d - k d / k_u having got back (k d)^2 / (2 k_u) -
// m g (d - d_s), and rises to that over m g, less d_s, above touching. Tolerance 1e-4: RK4 at
// omega dt = 0.006 is exact to 1e-9 inside the contact; what is left is the kink of the force at
// touching and separation, which a step straddles (an energy error at most of order
// k (v dt)^2 / 2 = 4e-5 J against 1 J per crossing, two crossings; measured 7e-7 relative).
// The deepest sample misses the deepest point by at most a dt^2 / 2 = 3e-7 m (a = k d / m):
// 2e-5 of d, tolerance 1e-4.
TEST(ContactMb, BallDroppedOnAPlaneReboundsToTheHeightItsHysteresisLeaves) {
    const double r = 0.05, h0 = 0.1, k = 1e5, m = 1, dt = 2e-5;
    double worst = 0;
    for (double ku : {0.0, 4e5}) {
        ContactStepper s(model_of(ball_deck(0.5, dt, r + h0, characteristic(k, ku), 0, -kG), "ball_drop"));
        const Rebound closed = rebound(m, k, ku, h0);
        const double d = closed.deepest, expect = closed.height;
        const Drop drop = drop_and_rebound(s, r, h0, dt);
        const double deepest = drop.deepest, peak = drop.peak;
        ASSERT_TRUE(drop.bounced);
        EXPECT_NEAR(deepest, d, 1e-4 * d) << "k_u " << ku;
        const double rel = std::abs(peak - expect) / expect;
        EXPECT_LT(rel, 1e-4) << "k_u " << ku << ": rebound " << peak << " m, closed form " << expect << " m";
        worst = std::max(worst, rel);
    }
    occ_test::record(occ_test::current_test(), "rebound height vs closed form (elastic and HYS_MODEL 2)", worst, 1e-4,
                     "relative");
}

// A ball resting on a plane tilted by a = 30 degrees (gravity tilted instead: g (sin a, 0, -cos a)),
// started at its static penetration. (1) It cannot turn (inertia 1e6 kg m^2) and mu = 0.2: it
// slides with x = g (sin a - mu cos a) t^2 / 2. (2) A solid ball (2/5 m r^2) with mu = 0.5 >
// 2/7 tan a: friction holds the contact point, it rolls with 5/7 g sin a and omega r = v.
// Tolerance 2e-3 relative on the distance after 0.3 s, from the friction regularisation
// (kFrictionSlip v_eps = 1 mm/s): the slider starts with less than full friction until it moves
// faster than v_eps, which loses the impulse mu g cos a v_eps / a per unit mass (the integral of
// 1 - s / sqrt(1 + s^2) over s > 0 is 1) and takes it mu g cos a v_eps T / a further: 1.1e-3 of
// the distance (measured 9.1e-4). Rolling, the contact point creeps at about v_eps times the
// friction it needs over mu F_n (measured 1.4e-4).
TEST(ContactMb, BallOnATiltedPlaneSlidesOrRollsAsCoulombSays) {
    const double r = 0.05, k = 1e6, a = 30 * kPi / 180, T = 0.3, dt = 2e-5;
    const double gx = kG * std::sin(a), gz = -kG * std::cos(a), d0 = -gz / k;
    double worst = 0;
    struct Case {
        double mu, inertia, accel;
        const char* name;
    };
    const Case cases[] = {{0.2, 1e6, kG * (std::sin(a) - 0.2 * std::cos(a)), "sliding"},
                          {0.5, 0.4 * r * r, 5.0 / 7.0 * kG * std::sin(a), "rolling"}};
    for (const Case& c : cases) {
        char fric[64];
        std::snprintf(fric, sizeof fric, "FRIC_COEF=\"%.17g\"", c.mu);
        ContactStepper s(model_of(ball_deck(T, dt, r - d0, characteristic(k, 0), gx, gz, fric, c.inertia), "ball_incline"));
        const int n = static_cast<int>(std::lround(T / dt));
        for (int i = 0; i < n; ++i) s.step(dt);
        const double x = s.st.body_pos[0].x(), expect = 0.5 * c.accel * T * T;
        const double rel = std::abs(x - expect) / expect;
        EXPECT_LT(rel, 2e-3) << c.name << ": " << x << " m, closed form " << expect << " m";
        EXPECT_NEAR(s.st.body_pos[0].z(), r - d0, 1e-6) << c.name << ": it stays on the plane";
        if (c.inertia < 1) {   // rolling: the contact point is at rest
            const double v = s.st.body_vel[0].x(), w = s.st.body_omega[0].y();
            EXPECT_NEAR(w * r, v, 2e-3 * v) << "omega r against v";
        }
        worst = std::max(worst, rel);
    }
    occ_test::record(occ_test::current_test(), "distance after 0.3 s vs closed form (sliding, rolling)", worst, 2e-3,
                     "relative");
}

// Two free ellipsoids (semi-axes 0.1 0.06 0.05 m, 1 kg, isotropic inertia 0.002 kg m^2 so that
// angular momentum is I omega exactly) collide off-centre at 2 m/s without gravity, elastic
// characteristic 1e5 N/m. Every stage's forces are equal, opposite and act at one point, so the
// total momentum and the angular momentum about the origin stay what they were to round-off
// (1e-12 and 1e-10 of their size: a few ulp per step over 20 000 steps; a force pair off one
// line would change the angular momentum by its couple, of order 1e-3 here); the kinetic
// energy after they separate is the one before, to the kink error of the touching and
// separating steps (k (v dt)^2 / 2 = 2e-5 of it per crossing: tolerance 5e-5).
namespace {

// Two free 1 kg bodies A and B (isotropic inertia 0.002 kg m^2) without gravity, A at
// (-0.2, 0.03, 0) turned by r2_a about y and 0.3 about z, moving at 2 m/s along x and spinning
// at 1 rad/s about z, B at (0.2, 0, 0) turned by -0.2 about z, at rest; `surface_a` and
// `surface_b` their surfaces (named EA and EB, CHAR "ell_chr": linear, 1e5 N/m), A the master.
// Steps 0.2 s and measures the worst momentum and angular momentum changes over the run and the
// kinetic energy after against before.
struct Collision {
    bool touched = false, touching_at_end = false;
    double dP = 0, dL = 0, dT = 0, vb = 0, contact_energy = 0;
};
Collision collide(const std::string& surface_a, const std::string& surface_b, double r2_a, const std::string& tag) {
    const double dt = 1e-5;
    std::string d = head(0.2, dt);
    d += occ::solver::testing::linear("ell_load", 1e5);
    d += "  <CHARACTERISTIC.CONTACT NAME=\"ell_chr\" LOAD_FUNC=\"ell_load\"/>\n  <SYSTEM.MODEL NAME=\"S\">\n";
    for (const char* b : {"A", "B"}) {
        const bool a = b[0] == 'A';
        d += std::string("    <BODY.RIGID NAME=\"") + b + "\" MASS=\"1\" INERTIA=\"0.002 0.002 0.002 0 0 0\"/>\n" +
             "    <JOINT.FREE NAME=\"J" + b + "\"><CRDSYS_OBJECT_2.MB BODY=\"" + b + "\"/></JOINT.FREE>\n" +
             "    <INITIAL.JOINT_POS JOINT=\"J" + b + "\" D1=\"" + (a ? "-0.2" : "0.2") + "\" D2=\"" + (a ? "0.03" : "0") +
             "\" R2=\"" + std::to_string(a ? r2_a : 0.0) + "\" R3=\"" + (a ? "0.3" : "-0.2") + "\"/>\n" +
             (a ? "    <INITIAL.JOINT_VEL JOINT=\"JA\" V1=\"2\" V6=\"1\"/>\n" : "") + "    " + (a ? surface_a : surface_b) + "\n";
    }
    d += "  </SYSTEM.MODEL>\n  <CONTACT.MB_MB NAME=\"Hit\" MASTER_SURFACE=\"/S/EA\" SLAVE_SURFACE=\"/S/EB\"/>\n";
    ContactStepper s(model_of(d, tag));
    auto momentum = [&](Vec3& P, Vec3& L, double& T) {
        P = L = Vec3::Zero();
        T = 0;
        for (size_t b = 0; b < 2; ++b) {
            const Vec3 v = s.st.body_vel[b] + s.st.body_omega[b].cross(s.st.body_com[b] - s.st.body_pos[b]);
            P += v;
            L += s.st.body_com[b].cross(v) + 0.002 * s.st.body_omega[b];
            T += 0.5 * v.squaredNorm() + 0.5 * 0.002 * s.st.body_omega[b].squaredNorm();
        }
    };
    Vec3 P0, L0, P, L;
    double T0, T;
    momentum(P0, L0, T0);
    Collision c;
    for (int i = 0; i < 20000; ++i) {
        s.step(dt);
        momentum(P, L, T);
        c.dP = std::max(c.dP, (P - P0).norm() / P0.norm());
        c.dL = std::max(c.dL, (L - L0).norm() / std::max(L0.norm(), 1e-3));
        c.touched = c.touched || s.cs.out[0].point.touching;
    }
    c.touching_at_end = s.cs.out[0].point.touching;
    c.vb = s.st.body_vel[1].x();
    c.dT = std::abs(T - T0) / T0;
    c.contact_energy = std::abs(contact::contact_energy(s.cs)) / T0;
    return c;
}

void expect_conserved(const Collision& c) {
    ASSERT_TRUE(c.touched) << "the bodies never met";
    EXPECT_FALSE(c.touching_at_end) << "still in contact at the end";
    EXPECT_GT(c.vb, 0.5) << "the struck body hardly moved";
    EXPECT_LT(c.dP, 1e-12);
    EXPECT_LT(c.dL, 1e-10);
    EXPECT_LT(c.dT, 5e-5) << "kinetic energy after vs before";
    EXPECT_LT(c.contact_energy, 5e-5) << "the contact gave back what it took";
    occ_test::record(occ_test::current_test(), "momentum change (relative)", c.dP, 1e-12, "relative");
    occ_test::record(occ_test::current_test(), "angular momentum change (relative)", c.dL, 1e-10, "relative");
    occ_test::record(occ_test::current_test(), "kinetic energy after separation vs before", c.dT, 5e-5, "relative");
}

const char* kEllipsoidA =
    R"(<SURFACE.ELLIPSOID NAME="EA" SEMI_AXIS="0.1 0.06 0.05" CHAR="ell_chr"><CRDSYS_OBJECT_1.MB BODY="A"/></SURFACE.ELLIPSOID>)";
const char* kEllipsoidB =
    R"(<SURFACE.ELLIPSOID NAME="EB" SEMI_AXIS="0.1 0.06 0.05" CHAR="ell_chr"><CRDSYS_OBJECT_1.MB BODY="B"/></SURFACE.ELLIPSOID>)";

}  // namespace

TEST(ContactMb, TwoEllipsoidsCollidingKeepMomentumAngularMomentumAndEnergy) {
    expect_conserved(collide(kEllipsoidA, kEllipsoidB, 0, "ellipsoids"));
}

// CONTACT_TYPE=COMBINED: the floor's and the ball's characteristics in series. Reference: for
// any force F the combined curve's penetration is the sum of the two curves' own (each inverted
// by hand here), checked at the rows of both and between them, to round-off; and the ball
// dropped from 0.1 m onto two linear springs (1e5 and 3e5 N/m) penetrates as one spring of
// k1 k2 / (k1 + k2) = 7.5e4 N/m: k d^2 / 2 = m g (h0 + d), within 1e-4 (the RK4 step at
// omega dt = 0.005 resolves the deepest point to (omega dt)^2 / 8 = 3e-6).
TEST(ContactMb, CombinedCharacteristicsActInSeries) {
    const std::string chars = occ::solver::testing::function("floor_load", "0 0\n 0.01 1000\n 0.02 3000\n") +
                              occ::solver::testing::linear("ball_load", 2e5) +
                              "  <CHARACTERISTIC.CONTACT NAME=\"floor_chr\" LOAD_FUNC=\"floor_load\"/>\n"
                              "  <CHARACTERISTIC.CONTACT NAME=\"ball_chr\" LOAD_FUNC=\"ball_load\"/>\n";
    auto deck = [&](const std::string& c) {
        std::string d = ball_deck(0.3, 2e-5, 0.15, c, 0, -kG);
        d.replace(d.find("POINT_3=\"-1 1 0\""), 16, "POINT_3=\"-1 1 0\" CHAR=\"floor_chr\"");
        d.replace(d.find("SEMI_AXIS=\"0.05 0.05 0.05\""), 26, "SEMI_AXIS=\"0.05 0.05 0.05\" CHAR=\"ball_chr\"");
        d.replace(d.find("<CONTACT_FORCE.CHAR CHAR=\"ball_chr\"/>"), 37, "<CONTACT_FORCE.CHAR CONTACT_TYPE=\"COMBINED\"/>");
        return d;
    };
    const Model m = model_of(deck(chars), "combined");
    const Characteristic& c = m.characteristics[static_cast<size_t>(m.contacts[0].pairs[0].characteristic)];
    auto floor_share = [](double F) { return F <= 1000 ? F / 1e5 : 0.01 + (F - 1000) / 2e5; };
    double worst = 0;
    for (double F : {0.0, 250.0, 1000.0, 1700.0, 3000.0, 4500.0}) {
        const double d = floor_share(F) + F / 2e5;
        worst = std::max(worst, std::abs(c.load[0](d) - F) / std::max(F, 1.0));
    }
    EXPECT_LT(worst, 1e-12);

    const std::string linear2 = occ::solver::testing::linear("floor_load", 1e5) + occ::solver::testing::linear("ball_load", 3e5) +
                                "  <CHARACTERISTIC.CONTACT NAME=\"floor_chr\" LOAD_FUNC=\"floor_load\"/>\n"
                                "  <CHARACTERISTIC.CONTACT NAME=\"ball_chr\" LOAD_FUNC=\"ball_load\"/>\n";
    ContactStepper s(model_of(deck(linear2), "combined_drop"));
    double deepest = 0;
    for (int i = 0; i < 9000; ++i) {
        s.step(2e-5);
        deepest = std::max(deepest, 0.05 - s.st.body_pos[0].z());
    }
    const double k = 1e5 * 3e5 / 4e5, h0 = 0.1;
    const double d = (kG + std::sqrt(kG * kG + 2 * k * kG * h0)) / k;
    const double rel = std::abs(deepest - d) / d;
    EXPECT_LT(rel, 1e-4) << deepest << " m, closed form " << d << " m";
    occ_test::record(occ_test::current_test(), "combined curve: force at the summed penetrations", worst, 1e-12, "relative");
    occ_test::record(occ_test::current_test(), "deepest penetration on two springs in series", rel, 1e-4, "relative");
}

// The contact energy in the energy balance, with both integrators: the ball-drop example deck
// run through simulate(). /energy/contact is internal, so external_work stays zero, and
// kinetic + potential + contact = the start's (balance_error): RK4 to round-off of its
// quadrature (measured 1e-10 J of 1.47 J; tolerance 1e-8 J), EULER to its own first-order
// error (the contact's stiffness at omega dt = 0.006 over the bounces: measured 1.4e-4 J;
// tolerance 1e-3 of the energy). After the bounces the contact energy holds what the
// hysteresis kept: between 0 and the drop's 1.47 J.
TEST(ContactMb, BallDropDeckBalancesItsEnergyWithBothIntegrators) {
    for (const char* method : {"RUNGE_KUTTA", "EULER"}) {
        std::ifstream in(std::string(OCC_TEST_DATA) + "/../decks/examples/ball_drop.xml");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_FALSE(text.empty());
        const std::string rk = "INT_MTH=\"RUNGE_KUTTA\"";
        text.replace(text.find(rk), rk.size(), std::string("INT_MTH=\"") + method + "\"");
        occ::parser::Deck deck = occ::parser::read_deck_text(text, "ball_drop.xml");
        occ::parser::DeckIndex ix(deck);
        const auto r = occ::solver::testing::run(compile(ix), std::string("ball_drop_") + method);
        ASSERT_TRUE(r.result.completed) << r.result.message;
        const std::vector<double> bal = r.file.read_doubles("/energy/balance_error");
        const std::vector<double> ext = r.file.read_doubles("/energy/external_work");
        const std::vector<double> con = r.file.read_doubles("/energy/contact");
        const std::vector<double> tot = r.file.read_doubles("/energy/total");
        const double worst = occ::solver::testing::max_abs(bal);
        const bool rk4 = method[0] == 'R';
        EXPECT_LT(worst, rk4 ? 1e-8 : 1e-3 * tot.front()) << method;
        EXPECT_LT(occ::solver::testing::max_abs(ext), 1e-12) << method << ": contact work leaked into external work";
        EXPECT_GT(con.back(), 0.5) << method << ": the hysteresis kept nothing";
        EXPECT_LT(con.back(), tot.front()) << method;
        occ_test::record(occ_test::current_test() + "." + method, "energy balance error (J)", worst, rk4 ? 1e-8 : 1e-3 * tot.front(), "J");
    }
}

// A GROUP_MB on both sides (self contact among a dummy's segments, say) lists each pair of
// surfaces once: the pair (A, B) and (B, A) would push twice, and OUTPUT_CONTACT's resultant
// on the slaves would sum +F and -F to zero. Surfaces on the same body are left out (warned).
TEST(ContactMb, AGroupOnBothSidesMakesEachPairOnce) {
    std::string d = head(0.01, 1e-5);
    d += occ::solver::testing::linear("ell_load", 1e5);
    d += "  <CHARACTERISTIC.CONTACT NAME=\"ell_chr\" LOAD_FUNC=\"ell_load\"/>\n  <SYSTEM.MODEL NAME=\"S\">\n";
    for (const char* b : {"A", "B", "C"})
        d += std::string("    <BODY.RIGID NAME=\"") + b + "\" MASS=\"1\" INERTIA=\"0.002 0.002 0.002 0 0 0\"/>\n" +
             "    <JOINT.FREE NAME=\"J" + b + "\"><CRDSYS_OBJECT_2.MB BODY=\"" + b + "\"/></JOINT.FREE>\n" +
             "    <SURFACE.ELLIPSOID NAME=\"E" + b + "\" SEMI_AXIS=\"0.1 0.06 0.05\" CHAR=\"ell_chr\"><CRDSYS_OBJECT_1.MB BODY=\"" + b +
             "\"/></SURFACE.ELLIPSOID>\n";
    d += "    <SURFACE.ELLIPSOID NAME=\"EA2\" SEMI_AXIS=\"0.05 0.05 0.05\" CHAR=\"ell_chr\"><CRDSYS_OBJECT_1.MB BODY=\"A\"/></SURFACE.ELLIPSOID>\n";
    d += "    <GROUP_MB NAME=\"All\" SURFACE_LIST=\"EA EB EC EA2\"/>\n  </SYSTEM.MODEL>\n";
    d += "  <CONTACT.MB_MB NAME=\"Self\" MASTER_SURFACE=\"/S/All\" SLAVE_SURFACE=\"/S/All\"/>\n";
    const Model m = model_of(d, "group_self");
    ASSERT_EQ(m.contacts.size(), 1u);
    // pairs among A (EA, EA2), B, C on different bodies: EA-EB EA-EC EB-EC EB-EA2 EC-EA2
    EXPECT_EQ(m.contacts[0].pairs.size(), 5u);
    for (size_t i = 0; i < m.contacts[0].pairs.size(); ++i)
        for (size_t j = 0; j < i; ++j) {
            const ContactPair &p = m.contacts[0].pairs[i], &q = m.contacts[0].pairs[j];
            EXPECT_FALSE((p.master == q.master && p.slave == q.slave) || (p.master == q.slave && p.slave == q.master));
        }
    EXPECT_FALSE(m.warnings.empty()) << "EA and EA2 share a body: warned";
}

// FRIC_FUNC: a friction coefficient that grows with the sliding speed, mu(v) = 0.1 + 0.1 v / (1
// m/s), on the tilted plane of the test above (a ball that cannot turn). The slider obeys
// dv/dt = A - B v with A = g (sin a - 0.1 cos a), B = 0.1 g cos a: x(T) = A / B (T - (1 -
// exp(-B T)) / B). Tolerance 1e-3: the regularisation's start-up, argued as there, costs
// mu0 g cos a v_eps T / (A x(T)) = 3.7e-4 here (a constant mu = 0.1 would be 8.8 % off).
TEST(ContactMb, FrictionFunctionOfTheSlidingSpeed) {
    const double r = 0.05, k = 1e6, a = 30 * kPi / 180, T = 0.3, dt = 2e-5;
    const double gx = kG * std::sin(a), gz = -kG * std::cos(a), d0 = -gz / k;
    std::string d = ball_deck(T, dt, r - d0, characteristic(k, 0), gx, gz, "FRIC_FUNC=\"mu_fun\"", 1e6);
    d = occ::solver::testing::function("mu_fun", "0 0.1\n 1 0.2\n") + d;
    ContactStepper s(model_of(d, "ball_fric_func"));
    for (int i = 0; i < static_cast<int>(std::lround(T / dt)); ++i) s.step(dt);
    const double A = kG * (std::sin(a) - 0.1 * std::cos(a)), B = 0.1 * kG * std::cos(a);
    const double expect = A / B * (T - (1 - std::exp(-B * T)) / B);
    const double rel = std::abs(s.st.body_pos[0].x() - expect) / expect;
    EXPECT_LT(rel, 1e-3) << s.st.body_pos[0].x() << " m, closed form " << expect << " m";
    occ_test::record(occ_test::current_test(), "distance with mu(v) vs closed form", rel, 1e-3, "relative");
}

// CONTACT_MODEL=STRESS between a ball and a plane: the force is the stress times the section's
// area, pi (2 R d - d^2) for a sphere (contact.cpp section_area). With a linear stress k d the
// deepest penetration solves m g (h0 + d) = pi k (2 R d^3 / 3 - d^4 / 4) (energy, bisected here),
// and the elastic ball comes back to h0. Tolerances as the FORCE drop above (1e-4), whose
// arguments (RK4 inside the contact, the kinks at touching) hold for this smoother force.
TEST(ContactMb, BallDroppedWithAStressCharacteristicPressesAsItsSectionSays) {
    const double r = 0.05, h0 = 0.1, k = 2e9, m = 1, dt = 2e-5;
    const std::string chr = occ::solver::testing::linear("ball_load", k) +
                            "  <CHARACTERISTIC.CONTACT NAME=\"ball_chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"ball_load\"/>\n";
    ContactStepper s(model_of(ball_deck(0.5, dt, r + h0, chr, 0, -kG), "ball_stress"));
    auto work = [&](double d) { return kPi * k * (2 * r * d * d * d / 3 - d * d * d * d / 4) - m * kG * (h0 + d); };
    double lo = 0, hi = r;
    for (int i = 0; i < 200; ++i) (work(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
    const double d = 0.5 * (lo + hi);
    const Drop drop = drop_and_rebound(s, r, h0, dt);
    const double deepest = drop.deepest, peak = drop.peak;
    ASSERT_TRUE(drop.bounced);
    const double e_d = std::abs(deepest - d) / d, e_h = std::abs(peak - h0) / h0;
    EXPECT_LT(e_d, 1e-4) << "deepest " << deepest << " m, closed form " << d << " m";
    EXPECT_LT(e_h, 1e-4) << "rebound " << peak << " m";
    const std::string t = occ_test::current_test();
    occ_test::record(t, "deepest penetration vs energy closed form", e_d, 1e-4, "relative");
    occ_test::record(t, "rebound height vs drop height", e_h, 1e-4, "relative");
}

// ---- SURFACE.CYLINDER ---------------------------------------------------------------------------

namespace {

// The body of ball_deck given a cylinder of radius 0.05 m and length 0.2 m along its x axis.
const char* kCylinderShell =
    R"(<SURFACE.CYLINDER NAME="Shell" RADIUS="0.05" LENGTH="0.2"><CRDSYS_OBJECT_1.MB BODY="Ball"/></SURFACE.CYLINDER>)";

}  // namespace

// A cylinder lying flat (axis horizontal) or standing on an end, dropped from h0 = 0.1 m above
// touching, falls exactly as the ball of BallDropped...: its penetration is the depth of its
// lowest line or face, the force the characteristic's, and it acts on the vertical through the
// centre (the wet part's centroid lies below the centre by symmetry), so the body never turns.
// The closed forms and the tolerances (1e-4) are the ball's, with the same arguments. The
// angular velocity stays at round-off: 1e-9 rad/s bounds the sum of the stage-by-stage
// round-off torques, 1e-16 N m per step over 7500 steps, on the inertia 1e-3 kg m^2.
TEST(ContactMb, CylinderDroppedFlatOrOnItsEndFallsAsTheBallDoes) {
    const double h0 = 0.1, k = 1e5, m = 1, dt = 2e-5;
    double worst = 0;
    for (const bool upright : {false, true}) {
        const double rest = upright ? 0.1 : 0.05;   // the centre's height when it touches
        for (double ku : {0.0, 4e5}) {
            ContactStepper s(model_of(ball_deck(0.5, dt, rest + h0, characteristic(k, ku), 0, -kG, "", 0.001,
                                                kCylinderShell, upright ? kPi / 2 : 0),
                                      "cylinder_drop"));
            const Rebound closed = rebound(m, k, ku, h0);
            const double d = closed.deepest, expect = closed.height;
            const Drop drop = drop_and_rebound(s, rest, h0, dt);
            ASSERT_TRUE(drop.bounced);
            const std::string what = std::string(upright ? "on its end" : "lying flat") + ", k_u " + std::to_string(ku);
            EXPECT_NEAR(drop.deepest, d, 1e-4 * d) << what;
            const double rel = std::abs(drop.peak - expect) / expect;
            EXPECT_LT(rel, 1e-4) << what << ": rebound " << drop.peak << " m, closed form " << expect << " m";
            EXPECT_LT(s.st.body_omega[0].norm(), 1e-9) << what << ": the contact turned the body";
            worst = std::max(worst, rel);
        }
    }
    occ_test::record(occ_test::current_test(), "rebound height vs closed form (flat, on an end; elastic, HYS_MODEL 2)", worst,
                     1e-4, "relative");
}

// Tilted by 30 degrees, the cylinder lands on its rim and is sent spinning. Elastic and
// frictionless, its kinetic and potential energy after it has left the floor is what it was
// dropped with, within the issue's 1 % for frictionless elastic contact. That bound is not
// free: the force (the characteristic of the deepest rim point's depth) acts through the wet
// part's centroid, which keeps the push continuous as a cylinder tilts away from lying flat
// but is not the deepest point, so the contact is not exactly conservative when the body
// turns during it (docs/theory-contact.md section 1). Measured in the test and recorded.
TEST(ContactMb, TiltedCylinderLandingOnItsRimKeepsItsEnergy) {
    const double h0 = 0.1, k = 1e5, m = 1, I = 0.001, dt = 1e-5, tilt = kPi / 6;
    const double rest = 0.1 * std::sin(tilt) + 0.05 * std::cos(tilt);
    ContactStepper s(model_of(ball_deck(0.5, dt, rest + h0, characteristic(k, 0), 0, -kG, "", I, kCylinderShell, tilt),
                              "cylinder_rim"));
    const double E0 = m * kG * (rest + h0);
    bool touched = false, left = false;
    for (int i = 0; i < 50000 && !left; ++i) {
        s.step(dt);
        const bool now = s.cs.out[0].point.touching;
        touched = touched || now;
        left = touched && !now;
    }
    ASSERT_TRUE(left) << "the cylinder did not leave the floor";
    const double T = 0.5 * m * s.st.body_vel[0].squaredNorm() + 0.5 * I * s.st.body_omega[0].squaredNorm();
    const double E = T + m * kG * s.st.body_pos[0].z();
    const double rel = std::abs(E - E0) / E0;
    EXPECT_GT(s.st.body_omega[0].norm(), 1.0) << "a rim strike must set it turning";
    EXPECT_LT(rel, 0.01) << "energy after " << E << " J, dropped with " << E0 << " J";
    occ_test::record(occ_test::current_test(), "energy after the rim strike vs before", rel, 0.01, "relative");
}

namespace {

// A 1 kg ball of radius 0.04 m, weightless, shot at `v` from `x0` at a cylinder of radius 0.05 m
// and length 0.2 m fixed in the reference space along x; the cylinder is the master or the slave.
std::string ball_at_cylinder(const Vec3& x0, const Vec3& v, bool cylinder_master) {
    char b[2048];
    std::snprintf(b, sizeof b, R"(  <SYSTEM.REF_SPACE NAME="Ground">
    <SURFACE.CYLINDER NAME="Pole" RADIUS="0.05" LENGTH="0.2"><CRDSYS_OBJECT_1.MB/></SURFACE.CYLINDER>
  </SYSTEM.REF_SPACE>
  <SYSTEM.MODEL NAME="S">
    <BODY.RIGID NAME="Ball" MASS="1" INERTIA="0.001 0.001 0.001 0 0 0"/>
    <JOINT.FREE NAME="Free"><CRDSYS_OBJECT_2.MB BODY="Ball"/></JOINT.FREE>
    <INITIAL.JOINT_POS JOINT="Free" D1="%.17g" D2="%.17g" D3="%.17g"/>
    <INITIAL.JOINT_VEL JOINT="Free" V1="%.17g" V2="%.17g" V3="%.17g"/>
    <SURFACE.ELLIPSOID NAME="Shell" SEMI_AXIS="0.04 0.04 0.04"><CRDSYS_OBJECT_1.MB BODY="Ball"/></SURFACE.ELLIPSOID>
  </SYSTEM.MODEL>
  <CONTACT.MB_MB NAME="Hit" MASTER_SURFACE="%s" SLAVE_SURFACE="%s"><CONTACT_FORCE.CHAR CHAR="ball_chr"/></CONTACT.MB_MB>
)",
                  x0.x(), x0.y(), x0.z(), v.x(), v.y(), v.z(), cylinder_master ? "/Ground/Pole" : "/S/Shell",
                  cylinder_master ? "/S/Shell" : "/Ground/Pole");
    return head(0.2, 1e-5) + characteristic(1e6, 0) + b;
}

}  // namespace

// A frictionless elastic ball bounces off a fixed cylinder as off its surface normal at the
// point it strikes: on the side, with an axial component of velocity (kept) and the radial one
// reversed; on an end face, the axial one reversed; and head-on against the rim along the
// normal from the rim point (45 degrees between the side and the face), the whole velocity
// reversed (the force stays on that line by symmetry). The ball is the slave, then the master
// (the reversed pair). Tolerance 1e-4 of the speed: the energy error of a step straddling
// touching or separation, k (v dt)^2 / 2 = 2e-6 J per crossing against 2 J, and the normal's
// turning on the side strike while the ball slides 2 mm along it (none: the side's normal does
// not change along the axis); measured about 1e-7.
TEST(ContactMb, BallBouncesOffACylinderAsOffItsSurfaceNormal) {
    const double s2 = std::sqrt(0.5);
    struct Case {
        const char* where;
        Vec3 x0, v, out;
    };
    const Case cases[] = {
        {"side", {0.02, 0, 0.1}, {0.5, 0, -2}, {0.5, 0, 2}},
        {"end face", {0.15, 0.01, -0.01}, {-2, 0, 0}, {2, 0, 0}},
        {"rim", Vec3(0.1, 0, 0.05) + 0.06 * Vec3(s2, 0, s2), -2 * Vec3(s2, 0, s2), 2 * Vec3(s2, 0, s2)},
    };
    double worst = 0;
    for (const Case& c : cases)
        for (const bool master : {true, false}) {
            ContactStepper s(model_of(ball_at_cylinder(c.x0, c.v, master), "ball_cylinder"));
            bool touched = false;
            for (int i = 0; i < 20000; ++i) {
                s.step(1e-5);
                touched = touched || s.cs.out[0].point.touching;
            }
            ASSERT_TRUE(touched) << c.where << ": the ball missed";
            ASSERT_FALSE(s.cs.out[0].point.touching) << c.where << ": still touching";
            const double err = (s.st.body_vel[0] - c.out).norm() / c.out.norm();
            EXPECT_LT(err, 1e-4) << c.where << (master ? " (cylinder master)" : " (cylinder slave)") << ": velocity "
                                 << s.st.body_vel[0].transpose() << ", expected " << c.out.transpose();
            worst = std::max(worst, err);
        }
    occ_test::record(occ_test::current_test(), "rebound velocity vs reflection about the surface normal", worst, 1e-4,
                     "relative");
}

// A free cylinder striking a free ellipsoid off-centre, spinning: as for two ellipsoids, the
// pair's forces are equal, opposite and on one line (through the midpoint of the two surface
// points), so momentum and angular momentum are exchanged exactly (1e-12, 1e-10: round-off over
// 20 000 steps), and elastic, frictionless and on the normal line through the ellipsoid's
// deepest point the contact gives back what it took (kinetic energy 5e-5, the two ellipsoids'
// bound: the kinks at touching and separation).
TEST(ContactMb, CylinderAndEllipsoidCollidingKeepMomentumAngularMomentumAndEnergy) {
    const char* cylinder =
        R"(<SURFACE.CYLINDER NAME="EA" RADIUS="0.05" LENGTH="0.16" CHAR="ell_chr"><CRDSYS_OBJECT_1.MB BODY="A"/></SURFACE.CYLINDER>)";
    expect_conserved(collide(cylinder, kEllipsoidB, 0.5, "cylinder_ellipsoid"));
}

// A GROUP_MB on both sides (a model's surfaces against each other) holding one cylinder makes its
// pairs with the others; the cylinder against itself is the same surface (left out), and two
// cylinders met inside groups are left out with a warning, not a refused contact (named as the
// contact's two sides they are an error: tests/malformed/contact_two_cylinders.xml).
TEST(ContactMb, GroupsWithCylindersPairThemWithTheOthers) {
    auto deck = [](bool second_cylinder) {
        std::string d = head(0.01, 1e-5) + occ::solver::testing::linear("ell_load", 1e5);
        d += "  <CHARACTERISTIC.CONTACT NAME=\"ell_chr\" LOAD_FUNC=\"ell_load\"/>\n  <SYSTEM.MODEL NAME=\"S\">\n";
        for (const char* b : {"A", "B", "C"})
            d += std::string("    <BODY.RIGID NAME=\"") + b + "\" MASS=\"1\" INERTIA=\"0.002 0.002 0.002 0 0 0\"/>\n" +
                 "    <JOINT.FREE NAME=\"J" + b + "\"><CRDSYS_OBJECT_2.MB BODY=\"" + b + "\"/></JOINT.FREE>\n";
        d += "    <SURFACE.ELLIPSOID NAME=\"EA\" SEMI_AXIS=\"0.1 0.06 0.05\" CHAR=\"ell_chr\"><CRDSYS_OBJECT_1.MB BODY=\"A\"/></SURFACE.ELLIPSOID>\n"
             "    <SURFACE.CYLINDER NAME=\"CB\" RADIUS=\"0.05\" LENGTH=\"0.2\" CHAR=\"ell_chr\"><CRDSYS_OBJECT_1.MB BODY=\"B\"/></SURFACE.CYLINDER>\n";
        if (second_cylinder)
            d += "    <SURFACE.CYLINDER NAME=\"CC\" RADIUS=\"0.02\" LENGTH=\"0.1\" CHAR=\"ell_chr\"><CRDSYS_OBJECT_1.MB BODY=\"C\"/></SURFACE.CYLINDER>\n";
        d += std::string("    <GROUP_MB NAME=\"All\" SURFACE_LIST=\"EA CB") + (second_cylinder ? " CC" : "") + "\"/>\n  </SYSTEM.MODEL>\n";
        return d + "  <CONTACT.MB_MB NAME=\"Self\" MASTER_SURFACE=\"/S/All\" SLAVE_SURFACE=\"/S/All\"/>\n";
    };
    const Model one = model_of(deck(false), "group_cylinder");
    EXPECT_EQ(one.contacts[0].pairs.size(), 1u);
    const Model two = model_of(deck(true), "group_cylinders");
    EXPECT_EQ(two.contacts[0].pairs.size(), 2u) << "EA with CB and with CC; CB with CC left out";
    EXPECT_TRUE(std::any_of(two.warnings.begin(), two.warnings.end(),
                            [](const std::string& w) { return w.find("both cylinders") != std::string::npos; }));
}
