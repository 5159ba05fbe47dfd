// Loads and sensors: constraint loads (load cells), accelerometers, prescribed motions,
// locked joints, the load hook, the energy bookkeeping, and no allocation in step().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numbers>

#include "common/error.hpp"
#include "test_deck_util.hpp"
#include "test_mb_util.hpp"

#include "support/allocation_counter.hpp"

namespace occ::solver::mb {
namespace {

using testing::diag;
constexpr double kG = 9.81;

TEST(MbLoads, HangingChainAtRestCarriesTheWeightBelow) {
    // Three bodies on SPHE joints hanging straight down from (0, 0, 2); centres of gravity
    // on the vertical through the joints. Load cell k = weight of bodies k.. up, no moment.
    const double m[3] = {3.0, 2.0, 1.5}, l[3] = {0.5, 0.4, 0.3};
    ModelBuilder b;
    for (int i = 0; i < 3; ++i) {
        const int body = b.add_body("link" + std::to_string(i), m[i], {0, 0, -l[i] / 2}, diag(0.05, 0.04, 0.01));
        b.add_joint("j" + std::to_string(i), JointType::Sphe, i - 1, body,
                    make_frame(i == 0 ? Vec3(0, 0, 2) : Vec3(0, 0, -l[i - 1])));
    }
    b.add_gravity({0, 0, -kG});
    b.model.control.method = IntegrationMethod::RungeKutta4;
    MbState st;
    init(b.model, st);
    for (int pass = 0; pass < 2; ++pass) {
        for (int k = 0; k < 3; ++k) {
            double below = 0;
            for (int i = k; i < 3; ++i) below += m[i] * kG;
            // Sums and products of O(10) numbers: round-off 1e-13 N; the torques are moments
            // of forces on a vertical line about a point of it: round-off 1e-13 N m.
            EXPECT_LT((st.joint_force[k] - Vec3(0, 0, below)).norm(), 1e-12) << "joint " << k;
            EXPECT_LT(st.joint_torque[k].norm(), 1e-12) << "joint " << k;
            const JointLoad on_parent = joint_load(st, k, false);
            EXPECT_EQ((on_parent.force + st.joint_force[k]).norm(), 0.0);
        }
        for (int i = 0; i < 100; ++i) step(b.model, st, 1e-3);  // equilibrium: stays
    }
    std::printf("hanging chain: joint 0 force %.15g N (weight %.15g N)\n", st.joint_force[0].z(), (m[0] + m[1] + m[2]) * kG);
}

// Newton-Euler of every subtree: the joint load plus the external loads on the subtree
// equal the rate of change of its momentum and angular momentum (about the joint origin).
void check_subtree_balance(const Model& model, const MbState& st, double tol) {
    const size_t nb = model.bodies.size();
    for (size_t j = 0; j < model.joints.size(); ++j) {
        const Vec3 p = st.joint_origin[j];
        Vec3 F = Vec3::Zero(), N = Vec3::Zero();
        double scale = 0;
        for (size_t b = 0; b < nb; ++b) {
            // Is b in the subtree of joint j's child?
            int c = static_cast<int>(b);
            bool in = false;
            while (c >= 0) {
                if (c == model.joints[j].child) {
                    in = true;
                    break;
                }
                c = model.joints[static_cast<size_t>(st.body_joint[static_cast<size_t>(c)])].parent;
            }
            if (!in) continue;
            const Body& B = model.bodies[b];
            const PointKinematics pk = point_kinematics(model, st, static_cast<int>(b), B.com);
            const Mat3& E = st.body_rot[b];
            const Mat3 Iw = E * B.inertia * E.transpose();
            const Vec3 w = st.body_omega[b], al = st.body_alpha[b];
            const Vec3 g = Vec3(0, 0, -kG);
            const Vec3 f = B.mass * pk.acc - B.mass * g - st.body_force[b];  // what the joints must supply
            const Vec3 n = Iw * al + w.cross(Iw * w) - st.body_torque[b];
            F += f;
            N += n + (pk.pos - p).cross(f);
            scale = std::max({scale, B.mass * pk.acc.norm(), B.mass * kG, st.body_force[b].norm()});
        }
        EXPECT_LT((F - st.joint_force[j]).norm(), tol * scale) << model.joints[j].name;
        EXPECT_LT((N - st.joint_torque[j]).norm(), tol * scale) << model.joints[j].name;
    }
}

TEST(MbLoads, ConstraintLoadsBalanceEverySubtreeInMotion) {
    // The 20-body tree in motion under gravity and generic loads, both integrators.
    for (const auto method : {IntegrationMethod::Euler, IntegrationMethod::RungeKutta4}) {
        const Model model = dummy_tree_model(method);
        MbState st;
        init(model, st);
        for (int i = 0; i < 200; ++i) {
            clear_loads(st);
            for (size_t b = 0; b < model.bodies.size(); ++b) {
                st.body_force[b] = Vec3(std::sin(0.3 * b + st.time), 2 * std::cos(b + 3 * st.time), 0.5);
                st.body_torque[b] = Vec3(0.1, -0.05 * b, 0.02);
            }
            step(model, st, 1e-3);
        }
        ASSERT_FALSE(st.failed);
        // Independent Newton-Euler sums over up to 20 bodies of O(1) m lever arms: round-off
        // 1e-12 of the largest load.
        check_subtree_balance(model, st, 1e-12);
    }
}

TEST(MbLoads, AccelerometerOnABodySpinningAboutARevoJoint) {
    // REVO axis = reference z (parent joint frame x axis turned onto z), MOTION.JOINT_VEL
    // constant w: a point at distance r from the axis accelerates w^2 r towards the axis.
    const double w = 10.0, r = 0.3, m = 1.2;
    for (const auto method : {IntegrationMethod::Euler, IntegrationMethod::RungeKutta4}) {
        ModelBuilder b;
        const Vec3 com(0.1, 0.05, 0.02);
        const int body = b.add_body("rotor", m, com, diag(0.1, 0.08, 0.05));
        const int j = b.add_joint("axle", JointType::Revo, -1, body, make_frame({0.5, 0.5, 0}, rot_y(-std::numbers::pi / 2)));
        b.model.joints[static_cast<size_t>(j)].q0[R1] = 0.2;
        b.add_motion(j, R1, MotionKind::Velocity, b.add_constant("w", w));
        b.model.control.method = method;
        MbState st;
        init(b.model, st);
        const Vec3 point(0.0, r, 0.0);  // body frame: distance r from the joint x axis
        double err = 0, qerr = 0, ferr = 0;
        for (int i = 0; i < 500; ++i) {
            step(b.model, st, 1e-3);
            const PointKinematics pk = point_kinematics(b.model, st, body, point);
            Vec3 radial = pk.pos - Vec3(0.5, 0.5, pk.pos.z());
            err = std::max(err, (pk.acc + w * w * radial).norm());
            EXPECT_NEAR(radial.norm(), r, 1e-14);
            qerr = std::max(qerr, std::abs(st.joint_pos[0][0] - (0.2 + w * st.time)));
            // The joint carries the centripetal force of the centre of gravity.
            const Vec3 c = st.body_com[0];
            ferr = std::max(ferr, (st.joint_force[0] + m * w * w * (c - Vec3(0.5, 0.5, c.z()))).norm());
        }
        std::printf("accelerometer (%s): |a + w^2 r| max %.2e m/s^2 of %.1f; angle error %.1e rad\n",
                    method == IntegrationMethod::Euler ? "Euler" : "RK4", err, w * w * r, qerr);
        // Constant rate: exact kinematics, round-off of O(30) m/s^2 values: 1e-12.
        EXPECT_LT(err, 1e-12 * w * w * r * 10);
        EXPECT_LT(qerr, 1e-12);  // q = q0 + w t is integrated exactly by both schemes
        EXPECT_LT(ferr, 1e-12 * m * w * w);
    }
}

TEST(MbLoads, PrescribedPositionFollowsASineAndTheJointCarriesMaPlusMg) {
    // TRAN along the reference z, MOTION.JOINT_POS D1 = A sin(w t) tabulated with spacing h.
    const double A = 0.05, w = 2 * std::numbers::pi * 5, h = 1e-3, m = 3.0, dt = 1e-4;
    std::vector<double> x, y;
    for (double t = -0.01; t < 0.32; t += h) x.push_back(t), y.push_back(A * std::sin(w * t));
    for (const auto method : {IntegrationMethod::Euler, IntegrationMethod::RungeKutta4}) {
        ModelBuilder b;
        const int body = b.add_body("shaker", m, Vec3::Zero(), diag(0.1, 0.1, 0.1));
        const int j = b.add_joint("tran", JointType::Tran, -1, body, make_frame({0, 0, 1}, rot_y(-std::numbers::pi / 2)));
        const int f = b.add_function("sine", x, y);
        b.add_motion(j, D1, MotionKind::Position, f);
        b.add_gravity({0, 0, -kG});
        b.model.control.method = method;
        MbState st;
        init(b.model, st);
        const FunctionXY& F = b.model.functions[static_cast<size_t>(f)];
        double follow = 0, sine = 0, newton = 0, load = 0;
        for (int i = 0; i < 3000; ++i) {
            step(b.model, st, dt);
            const double t = st.time;
            follow = std::max(follow, std::abs(st.joint_pos[0][0] - F(t)));
            sine = std::max(sine, std::abs(st.joint_pos[0][0] - A * std::sin(w * t)));
            newton = std::max(newton, std::abs(st.joint_force[0].z() - m * (st.joint_acc[0][0] + kG)));
            load = std::max(load, std::abs(st.joint_force[0].z() - m * (-A * w * w * std::sin(w * t) + kG)));
            EXPECT_LT(st.joint_force[0].head<2>().norm() + st.joint_torque[0].norm(), 1e-12);
        }
        const double interp = A * w * w * h * h / 8;                 // |f - L f| <= h^2/8 max|f''|
        const double accel = 5.0 / 24.0 * A * w * w * w * w * h * h;  // see below
        std::printf("JOINT_POS sine (%s): |q - table| %.1e, |q - A sin| %.2e (bound %.2e), |F - m(a+g)| %.1e, "
                    "|F - m(-A w^2 sin + g)| %.3e N (bound %.3e)\n",
                    method == IntegrationMethod::Euler ? "Euler" : "RK4", follow, sine, interp, newton, load, m * accel);
        EXPECT_LT(follow, 1e-15);          // the coordinate is set, not integrated
        EXPECT_LE(sine, interp + 1e-15);
        EXPECT_LT(newton, 1e-12 * m * (A * w * w + kG));  // the load is m (qdd + g) to round-off
        // The acceleration is the table's second difference over h, i.e. between nodes the
        // linear interpolation of sampled second differences: error <= A w^4 h^2 / 12 (the
        // difference formula) + A w^4 h^2 / 8 (interpolating a function of second derivative
        // bounded by A w^4) = 5/24 A w^4 h^2.
        EXPECT_LE(load, m * accel + 1e-12);
    }
}

TEST(MbLoads, PrescribedVelocityIsIntegratedExactlyByRk4) {
    // MOTION.JOINT_VEL with a piecewise-linear table whose nodes are step boundaries: RK4
    // (Simpson's rule for q' = f(t)) integrates each linear piece exactly.
    ModelBuilder b;
    const int body = b.add_body("b", 1.0, Vec3::Zero(), diag(0.1, 0.1, 0.1));
    const int j = b.add_joint("revo", JointType::Revo, -1, body);
    const int f = b.add_function("v", {0, 0.1, 0.25, 0.4}, {0, 3, -1, 2});
    b.add_motion(j, R1, MotionKind::Velocity, f);
    b.model.control.method = IntegrationMethod::RungeKutta4;
    MbState st;
    init(b.model, st);
    const FunctionXY& F = b.model.functions[static_cast<size_t>(f)];
    auto integral = [&](double t) {  // exact integral of the piecewise-linear f from 0
        double s = 0;
        for (size_t i = 1; i < F.x.size() && F.x[i - 1] < t; ++i) {
            const double t1 = std::min(t, F.x[i]);
            s += 0.5 * (F(F.x[i - 1]) + F(t1)) * (t1 - F.x[i - 1]);
        }
        return s;
    };
    for (int i = 0; i < 400; ++i) {
        step(b.model, st, 1e-3);
        ASSERT_NEAR(st.joint_pos[0][0], integral(st.time), 1e-13);
        ASSERT_EQ(st.joint_vel[0][0], F(st.time));
        ASSERT_EQ(st.joint_acc[0][0], F.slope(st.time));
    }
}

TEST(MbLoads, LockedJointStaysAndCarriesTheGravityMoment) {
    ModelBuilder b;
    const Vec3 com(0, 0.1, -0.4);
    const int body = b.add_body("arm", 2.0, com, diag(0.05, 0.05, 0.01));
    const int j = b.add_joint("pivot", JointType::Revo, -1, body);
    b.model.joints[static_cast<size_t>(j)].q0[R1] = 0.3;
    b.model.joints[static_cast<size_t>(j)].locked = true;
    b.add_gravity({0, 0, -kG});
    for (const auto method : {IntegrationMethod::Euler, IntegrationMethod::RungeKutta4}) {
        b.model.control.method = method;
        MbState st;
        init(b.model, st);
        const Vec3 x0 = st.body_pos[0];
        for (int i = 0; i < 100; ++i) step(b.model, st, 1e-3);
        EXPECT_EQ(st.joint_pos[0][0], 0.3);
        EXPECT_EQ(st.joint_vel[0][0], 0.0);
        EXPECT_EQ((st.body_pos[0] - x0).norm(), 0.0);
        // Statics: the joint's torque about its origin balances the weight's moment.
        const Vec3 c = st.body_com[0];
        EXPECT_LT((st.joint_torque[0] + c.cross(Vec3(0, 0, -2.0 * kG))).norm(), 1e-13);
        EXPECT_LT((st.joint_force[0] - Vec3(0, 0, 2.0 * kG)).norm(), 1e-13);
    }
    b.add_motion(j, R1, MotionKind::Position, b.add_constant("c", 0.1));
    MbState st;
    EXPECT_THROW(init(b.model, st), UserError);
}

TEST(MbLoads, EnergyBalanceWithASledPulse) {
    // A sled (TRAN along x) with MOTION.JOINT_ACC (a trapezoidal deceleration pulse) carrying
    // a pendulum (REVO about y) under gravity: T - T0 = W_motion + W_gravity + W_external.
    for (const auto method : {IntegrationMethod::RungeKutta4, IntegrationMethod::Euler}) {
        ModelBuilder b;
        const int sled = b.add_body("sled", 20.0, Vec3::Zero(), diag(1, 1, 1));
        const int arm = b.add_body("arm", 4.0, {0, 0, -0.5}, diag(0.1, 0.1, 0.02));
        const int js = b.add_joint("rail", JointType::Tran, -1, sled);
        const int ja = b.add_joint("pivot", JointType::Revo, sled, arm, make_frame({0, 0, 0}, rot_z(std::numbers::pi / 2)),
                                   make_frame({0, 0, 0}, rot_z(std::numbers::pi / 2)));
        b.model.joints[static_cast<size_t>(js)].v0[0] = 10.0;
        b.model.joints[static_cast<size_t>(ja)].q0[R1] = 0.1;
        b.add_motion(js, D1, MotionKind::Acceleration, b.add_function("pulse", {0, 0.01, 0.05, 0.06, 1}, {0, -100, -100, 0, 0}));
        b.add_gravity({0, 0, -kG});
        b.model.control.method = method;
        MbState st;
        init(b.model, st);
        const double dt = 1e-4, scale = st.energy.kinetic;
        double worst = 0;
        for (int i = 0; i < 1000; ++i) {
            step(b.model, st, dt);
            worst = std::max(worst, std::abs(energy_balance_error(st)) / scale);
        }
        std::printf("sled energy balance (%s): max |T - T0 - W| / T0 = %.2e, W_motion %.1f J, W_gravity %.2f J\n",
                    method == IntegrationMethod::Euler ? "Euler" : "RK4", worst, st.energy.work_motion,
                    st.energy.work_system_acc);
        EXPECT_LT(st.energy.work_motion, -0.5 * 20.0 * 10.0 * 10.0 * 0.5);  // the pulse removed energy
        if (method == IntegrationMethod::RungeKutta4) {
            // The pulse's nodes are step boundaries, so RK4 keeps its order; pendulum rate
            // ~ sqrt(g_eff/L) ~ 15 rad/s, (w dt)^4 = 5e-10 per unit of the energy scale.
            EXPECT_LT(worst, 1e-8);
        } else {
            // First order: O(w dt) = 1.5e-3 of the exchanged energy.
            EXPECT_LT(worst, 5e-3);
        }
    }
}

// A linear spring on a TRAN coordinate through the load hook (as restraints will do).
struct Spring {
    double k;
};
void spring_hook(const Model&, MbState& st, double, const double* q, const double*, void* user) {
    const double k = static_cast<Spring*>(user)->k;
    st.stage_tau[0] = -k * q[0];
}

double oscillator_error(IntegrationMethod method, double dt, double* work_err) {
    const double m = 2.0, k = 800.0, x0 = 0.1, w = std::sqrt(k / m);
    ModelBuilder b;
    const int body = b.add_body("mass", m, Vec3::Zero(), diag(0.1, 0.1, 0.1));
    const int j = b.add_joint("tran", JointType::Tran, -1, body);
    b.model.joints[static_cast<size_t>(j)].q0[D1] = x0;
    b.model.control.method = method;
    MbState st;
    init(b.model, st);
    Spring s{k};
    st.hook = spring_hook;
    st.hook_user = &s;
    const int n = static_cast<int>(std::lround(1.0 / dt));
    for (int i = 0; i < n; ++i) step(b.model, st, dt);
    // Work of the spring = minus the change of its energy.
    const double x = st.joint_pos[0][0];
    *work_err = std::abs(st.energy.work_external + 0.5 * k * (x * x - x0 * x0)) / (0.5 * k * x0 * x0);
    return std::abs(x - x0 * std::cos(w * st.time)) / x0;
}

TEST(MbLoads, HookSpringConvergenceOrders) {
    double w1, w2;
    const double r1 = oscillator_error(IntegrationMethod::RungeKutta4, 2e-3, &w1);
    const double r2 = oscillator_error(IntegrationMethod::RungeKutta4, 1e-3, &w2);
    const double e1 = oscillator_error(IntegrationMethod::Euler, 2e-3, &w1);
    const double e2 = oscillator_error(IntegrationMethod::Euler, 1e-3, &w1);
    std::printf("spring via hook, error at t = 1 s: RK4 %.2e / %.2e (order %.2f), spring work %.1e; "
                "Euler %.2e / %.2e (order %.2f)\n",
                r1, r2, std::log2(r1 / r2), w2, e1, e2, std::log2(e1 / e2));
    // The orders of the schemes, from two step sizes (w dt = 0.04 and 0.02: asymptotic range).
    EXPECT_NEAR(std::log2(r1 / r2), 4.0, 0.3);
    EXPECT_NEAR(std::log2(e1 / e2), 1.0, 0.3);
    EXPECT_LT(w2, 1e-6);  // RK4 work integral: same order as the solution, (w dt)^4 = 1.6e-7
}

TEST(MbLoads, ForceAtAPointOnAFreeBody) {
    ModelBuilder b;
    const Mat3 Ic = diag(0.2, 0.3, 0.4);
    const int body = b.add_body("box", 5.0, {0.1, 0, 0}, Ic);
    b.add_joint("free", JointType::Free, -1, body, make_frame({0, 0, 1}));
    MbState st;
    init(b.model, st);
    const Vec3 F(0, 10, 0), p = st.body_com[0] + Vec3(0, 0, 0.2);
    add_force_at_point(b.model, st, body, F, p);
    EXPECT_LT((st.body_force[0] - F).norm() + (st.body_torque[0] - Vec3(0, 0, 0.2).cross(F)).norm(), 1e-15);
    forward(b.model, st);
    // At rest: a_com = F / m, alpha = Ic^-1 ((p - c) x F) (body axes = reference axes here).
    const PointKinematics c = point_kinematics(b.model, st, body, Vec3(0.1, 0, 0));
    EXPECT_LT((c.acc - F / 5.0).norm(), 1e-14);
    EXPECT_LT((st.body_alpha[0] - Ic.inverse() * Vec3(0, 0, 0.2).cross(F)).norm(), 1e-13);
}

TEST(MbLoads, NonFiniteStateFailsNamingTheJoint) {
    Model model = dummy_tree_model(IntegrationMethod::Euler);
    MbState st;
    init(model, st);
    st.body_force[7] = Vec3(std::nan(""), 0, 0);
    step(model, st, 1e-4);
    EXPECT_TRUE(st.failed);
    EXPECT_GE(st.failed_joint, 0);
}

void noop_hook(const Model&, MbState& st, double, const double*, const double*, void*) { st.stage_force[3].x() += 1.0; }

TEST(MbLoads, StepDoesNotAllocate) {
    {   // Is the counter above the operator new in use?
        const long before = occ_test::g_allocations.load();
        void* probe = ::operator new(32);  // a direct call: not elided like a new-expression
        ::operator delete(probe);
        if (occ_test::g_allocations.load() == before) GTEST_SKIP() << "another replacement of operator new is linked";
    }
    for (const auto method : {IntegrationMethod::Euler, IntegrationMethod::RungeKutta4}) {
        for (const Outputs out : {Outputs::Full, Outputs::Kinematics}) {
            Model model = dummy_tree_model(method);
            // A prescribed coordinate too (FREE translation and a knee position).
            model.functions.push_back(FunctionXY{"p", {0, 1}, {1.0, 0.5}});
            model.motions.push_back(Motion{0, D3, MotionKind::Position, static_cast<int>(model.functions.size()) - 1, {}});
            MbState st;
            init(model, st);
            st.outputs = out;
            st.hook = noop_hook;
            for (int i = 0; i < 5; ++i) step(model, st, 1e-4);
            const long before = occ_test::g_allocations.load();
            for (int i = 0; i < 200; ++i) {
                clear_loads(st);
                add_force_at_point(model, st, 2, Vec3(1, 2, 3), st.body_pos[2]);
                step(model, st, 1e-4);
                (void)point_kinematics(model, st, 5, Vec3(0.1, 0, 0));
            }
            EXPECT_EQ(occ_test::g_allocations.load() - before, 0);
            ASSERT_FALSE(st.failed);
        }
    }
}

// The restraint hook does not allocate either: every restraint kind (JOINT, JOINT_STOP,
// KELVIN, SIX_DOF, CARDAN, POINT) and a point load, both integrators, both output modes, plus
// forward() (which commits the histories).
TEST(MbLoads, StepWithRestraintsDoesNotAllocate) {
    {
        const long before = occ_test::g_allocations.load();
        void* probe = ::operator new(32);
        ::operator delete(probe);
        if (occ_test::g_allocations.load() == before) GTEST_SKIP() << "another replacement of operator new is linked";
    }
    std::string d = occ::solver::testing::linear("k", 50) + occ::solver::testing::constant("f", 2);
    d += R"(  <CHARACTERISTIC.LOAD NAME="k" LOAD_FUNC="k" DAMP_COEF="0.1"/>
  <CHARACTERISTIC.LOAD NAME="h" LOAD_FUNC="k" HYS_MODEL="2" HYS_SLOPE="200"/>
  <SYSTEM.MODEL NAME="S">
    <BODY.RIGID NAME="A" MASS="2" CENTRE_OF_GRAVITY="0 0 -0.2" INERTIA="0.02 0.03 0.025 0 0 0"/>
    <BODY.RIGID NAME="B" MASS="1" INERTIA="0.01 0.01 0.01 0 0 0"/>
    <BODY.RIGID NAME="C" MASS="1" CENTRE_OF_GRAVITY="0 0 -0.1" INERTIA="0.01 0.01 0.01 0 0 0"/>
    <JOINT.FREE NAME="JA"><CRDSYS_OBJECT_2.MB BODY="A"/></JOINT.FREE>
    <JOINT.SPHE NAME="JB"><CRDSYS_OBJECT_1.MB BODY="A" POS="0.2 0 0"/><CRDSYS_OBJECT_2.MB BODY="B"/></JOINT.SPHE>
    <JOINT.REVO NAME="JC"><CRDSYS_OBJECT_1.MB BODY="B" POS="0 0.1 0"/><CRDSYS_OBJECT_2.MB BODY="C"/></JOINT.REVO>
    <INITIAL.JOINT_VEL JOINT="JA" V4="1" V5="-2" V6="0.5"/>
    <INITIAL.JOINT_VEL JOINT="JC" V1="8"/>
    <CRDSYS_OBJECT.MB NAME="CA" BODY="A"/>
    <CRDSYS_OBJECT.MB NAME="CB" BODY="B"/>
    <RESTRAINT.JOINT NAME="RB" JOINT="JB" Q1_CHAR="k" Q2_CHAR="k" Q3_CHAR="h"/>
    <RESTRAINT.JOINT_STOP NAME="SC" JOINT="JC" DOF="R1" MIN="-0.1" MAX="0.1" CHAR="h"/>
    <RESTRAINT.SIX_DOF NAME="XB" JOINT="JB"><COMP_SIX_DOF DOF_TYPE="R1" COUPLING_DOF="R2" CHAR="k"/></RESTRAINT.SIX_DOF>
    <RESTRAINT.CARDAN NAME="CAB" CRDSYS_1="CA" CRDSYS_2="CB" R3_CHAR="k"/>
    <RESTRAINT.POINT NAME="PAC" X_CHAR="k" Z_CHAR="h" CRDSYS="OBJECT_1">
      <POINT_OBJECT_1.MB BODY="A" POS="0 0.1 -0.1"/><POINT_OBJECT_2.MB BODY="C" POS="0 0 -0.1"/>
    </RESTRAINT.POINT>
    <RESTRAINT.KELVIN NAME="K" STIFFNESS="30"><POINT_OBJECT_1.MB POS="0 0 0.5"/><POINT_OBJECT_2.MB BODY="A"/></RESTRAINT.KELVIN>
    <LOAD.POINT NAME="L" FX_FUNC="f" MY_FUNC="f" CRDSYS="OBJECT_1"><POINT_OBJECT_1.MB BODY="C" POS="0 0 -0.1"/></LOAD.POINT>
  </SYSTEM.MODEL>)";
    for (const char* method : {"EULER", "RUNGE_KUTTA"}) {
        for (const Outputs out : {Outputs::Full, Outputs::Kinematics}) {
            const std::string deck = std::string("  <CONTROL_ANALYSIS.TIME TIME_END=\"1\" TIME_STEP=\"1e-4\" INT_MTH=\"") + method + "\"/>\n" + d;
            occ::solver::testing::Stepper s(occ::solver::testing::model_of(deck, "alloc"));
            s.st.outputs = out;
            for (int i = 0; i < 5; ++i) s.step(1e-4);
            const long before = occ_test::g_allocations.load();
            for (int i = 0; i < 200; ++i) {
                s.step(1e-4);
                if (i % 50 == 0) forward(s.model, s.st);
            }
            EXPECT_EQ(occ_test::g_allocations.load() - before, 0) << method;
            ASSERT_FALSE(s.st.failed);
        }
    }
}

}  // namespace
}  // namespace occ::solver::mb
