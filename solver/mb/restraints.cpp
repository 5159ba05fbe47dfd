// Restraints through the kernel's LoadHook: measure the deflections of each restraint at the
// stage, evaluate the characteristics, apply the loads as generalised joint forces (JOINT,
// JOINT_STOP) or body loads (KELVIN, SIX_DOF, CARDAN, POINT), and keep the bookkeeping that
// integrates the work and the dissipation with the integrator's own quadrature; the point
// loads (LOAD.POINT) ride on the same hook. docs/theory-restraints.md.
#include "solver/mb/restraints.hpp"

#include <algorithm>
#include <cmath>

#include "solver/mb/multibody.hpp"

namespace occ::solver::mb {

namespace {

constexpr double kTiny = 1e-12;   // below this a direction (KELVIN line, coupled resultant) is undefined
const Mat3 kIdentity3 = Mat3::Identity();
const Vec3 kZero3 = Vec3::Zero();

}  // namespace

// atan2 for the restraint angles, a few times cheaper than the C library's (which checks for
// every special case of IEEE arithmetic): Cephes atan.c (S. L. Moshier), the rational
// approximation P(z)/Q(z), z = x^2, of degree 4/5 on |x| <= 0.66 after the reductions
// atan x = pi/4 + atan((x-1)/(x+1)) (0.66 < x <= tan 3pi/8) and pi/2 - atan(1/x) (beyond),
// relative error 1.8e-16; the quadrant from the signs. Finite arguments only (the kernel stops
// on non-finite states). Checked against std::atan2 by Restraints.FastAtan2MatchesTheLibrary.
double restraint_atan2(double y, double x) {
    constexpr double kPio2 = 1.57079632679489661923, kPio4 = 0.785398163397448309616, kPi = 3.14159265358979323846;
    constexpr double kT3p8 = 2.41421356237309504880, kMorebits = 6.123233995736765886130e-17;
    if (x == 0) return y > 0 ? kPio2 : (y < 0 ? -kPio2 : (std::signbit(x) ? (std::signbit(y) ? -kPi : kPi) : y));
    if (y == 0) return x > 0 ? y : (std::signbit(y) ? -kPi : kPi);
    double t = y / x;
    const bool neg = t < 0;
    if (neg) t = -t;
    double base = 0, more = 0;
    if (t > kT3p8) {
        base = kPio2, more = kMorebits;
        t = -1 / t;
    } else if (t > 0.66) {
        base = kPio4, more = 0.5 * kMorebits;
        t = (t - 1) / (t + 1);
    }
    const double z = t * t;
    const double P = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
                      1.228866684490136173410e2) * z - 6.485021904942025371773e1;
    const double Q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
                      4.853903996359136964868e2) * z + 1.945506571482613964425e2;
    double a = base + ((t * (z * P / Q) + t) + more);
    if (neg) a = -a;
    if (x < 0) a += y < 0 || (y == 0 && std::signbit(y)) ? -kPi : kPi;
    return a;
}

namespace {

// Deflections and rates of one restraint by Dof (KELVIN: index 0), and what applying its
// loads needs.
// cos and sin of the angles r2, r3 that B depends on.
struct Trig {
    double c2 = 1, s2 = 0, c3 = 1, s3 = 0;
};

// B^-1 w (the x-y-z angle rates) and B^-T q (the torque of generalised loads q), with
// cos r2 clamped away from the gimbal lock.
Vec3 rates_of(const Trig& t, const Vec3& w) {
    const double cb = std::max(t.c2, 1e-9);
    const double a1 = (t.c3 * w.x() - t.s3 * w.y()) / cb;
    return {a1, t.s3 * w.x() + t.c3 * w.y(), w.z() - t.s2 * a1};
}
Vec3 torque_of(const Trig& t, const Vec3& q) {
    const double cb = std::max(t.c2, 1e-9);
    const double X = (q.x() - t.s2 * q.z()) / cb;
    return {t.c3 * X + t.s3 * q.y(), -t.s3 * X + t.c3 * q.y(), q.z()};
}

// (Only x and v are initialised: each kind sets what its apply() reads.)
struct Measure {
    std::array<double, 6> x{}, v{};
    Trig trig;                    // of the x-y-z angles of the rotation (for B)
    // SIX_DOF, CARDAN: the two frames' axes (reference space); POINT: EFp the axes of the components.
    Mat3 EFp, EFc;
    Vec3 pc;                      // child-side joint origin (SIX_DOF), reference space
    std::array<Vec3, 2> p;        // KELVIN, POINT end points
    Vec3 n;                       // KELVIN unit vector from end 1 to end 2
};

Vec3 point_velocity(const MbState& st, int body, const Vec3& p) {
    if (body < 0) return Vec3::Zero();
    const auto b = static_cast<size_t>(body);
    return st.body_vel[b] + st.body_omega[b].cross(p - st.body_pos[b]);
}

Vec3 point_position(const MbState& st, int body, const Vec3& r) {
    if (body < 0) return r;
    const auto b = static_cast<size_t>(body);
    return st.body_pos[b] + st.body_rot[b] * r;
}

// The x-y-z angles of a rotation R (angles_xyz: the same formulas) and their rates from the
// relative angular velocity omega_c (child axes), from the entries R00 R01 R02 R12 R22 alone;
// `full` gives R(i, j) for the gimbal lock (r2 = +-90 deg), where R11 and R21 are needed.
template <class Full>
void angles_and_rates(double R00, double R01, double R02, double R12, double R22, const Vec3& omega_c, Measure& m,
                      const Full& full) {
    // cos, sin of r2 and r3 from R itself (R02 = sin r2, R00 = cos r2 cos r3, R01 = -cos r2
    // sin r3), consistent with angles_xyz, which sets r3 = 0 at the gimbal lock.
    Trig& t = m.trig;
    t.s2 = std::clamp(R02, -1.0, 1.0);
    t.c2 = std::sqrt(R12 * R12 + R22 * R22);
    double a1, a3;
    if (t.c2 > 1e-12) {
        a1 = restraint_atan2(-R12, R22);
        a3 = restraint_atan2(-R01, R00);
        t.c3 = R00 / t.c2;
        t.s3 = -R01 / t.c2;
    } else {
        a1 = std::atan2(full(2, 1), full(1, 1));
        a3 = 0;
        t.c3 = 1;
        t.s3 = 0;
    }
    const Vec3 ad = rates_of(t, omega_c);
    m.x[R1] = a1;
    m.x[R2] = restraint_atan2(t.s2, t.c2);
    m.x[R3] = a3;
    for (int i = 0; i < 3; ++i) m.v[static_cast<size_t>(R1 + i)] = ad[i];
}

// The same for the rotation of a unit quaternion (w x y z), its entries as Eigen's
// toRotationMatrix computes them.
void angles_and_rates(const double* qq, const Vec3& omega_c, Measure& m) {
    const double w = qq[0], x = qq[1], y = qq[2], z = qq[3];
    const double tx = 2 * x, ty = 2 * y, tz = 2 * z;
    const double twx = tx * w, twy = ty * w, twz = tz * w, txx = tx * x, txy = ty * x, txz = tz * x;
    const double tyy = ty * y, tyz = tz * y, tzz = tz * z;
    const double R00 = 1 - (tyy + tzz), R01 = txy - twz, R02 = txz + twy, R12 = tyz - twx, R22 = 1 - (txx + tyy);
    // At the gimbal lock only R11 and R21 are asked for.
    angles_and_rates(R00, R01, R02, R12, R22, omega_c, m, [&](int i, int) { return i == 1 ? 1 - (txx + tzz) : tyz + twx; });
}

// The pose of frame b (on body bb) relative to frame a (on body ba; -1 the reference space):
// with translations the relative translation d = EFa^T (p_b - p_a) and its rate, seen from a
// (docs/theory-restraints.md section 4); always the x-y-z angles of EFa^T EFb and their rates.
void measure_frames(const MbState& st, int ba, const Frame& fa, int bb, const Frame& fb, bool translations, Measure& m) {
    const bool root = ba < 0;
    const auto A = static_cast<size_t>(root ? 0 : ba), B = static_cast<size_t>(bb);
    const Mat3& EA = root ? kIdentity3 : st.body_rot[A];
    const Vec3& wA = root ? kZero3 : st.body_omega[A];
    m.EFp.noalias() = EA * fa.rot;
    m.EFc.noalias() = st.body_rot[B] * fb.rot;
    if (translations) {
        const Vec3 pp = root ? fa.origin : Vec3(st.body_pos[A] + EA * fa.origin);
        m.pc = st.body_pos[B] + st.body_rot[B] * fb.origin;
        const Vec3 r = m.pc - pp;
        const Vec3 d = m.EFp.transpose() * r;
        const Vec3 dd = m.EFp.transpose() * (point_velocity(st, bb, m.pc) - point_velocity(st, ba, pp) - wA.cross(r));
        for (int i = 0; i < 3; ++i) {
            m.x[static_cast<size_t>(i)] = d[i];
            m.v[static_cast<size_t>(i)] = dd[i];
        }
    }
    // R = EFp^T EFc entry by entry (only five are needed): R(i, j) = EFp.col(i) . EFc.col(j).
    auto R = [&](int i, int j) { return m.EFp.col(i).dot(m.EFc.col(j)); };
    angles_and_rates(R(0, 0), R(0, 1), R(0, 2), R(1, 2), R(2, 2), m.EFc.transpose() * (st.body_omega[B] - wA), m, R);
}

void measure(const Model& model, const MbState& st, const double* q, const double* u, const Restraint& R, double length0,
             Measure& m) {
    switch (R.kind) {
        case RestraintKind::Joint:
        case RestraintKind::JointStop: {
            const detail::JointLayout& J = st.joints[static_cast<size_t>(R.joint)];
            const double* qj = q + J.qofs;
            const double* uj = u + J.uofs;
            if (J.type == JointType::Sphe || J.type == JointType::Free) {
                const int o = J.type == JointType::Free ? 3 : 0;
                for (int k = 0; k < o; ++k) {
                    m.x[static_cast<size_t>(k)] = qj[k];
                    m.v[static_cast<size_t>(k)] = uj[k];
                }
                const double* qq = qj + o;
                const double n = 1 / std::sqrt(qq[0] * qq[0] + qq[1] * qq[1] + qq[2] * qq[2] + qq[3] * qq[3]);
                const double qn[4] = {qq[0] * n, qq[1] * n, qq[2] * n, qq[3] * n};
                angles_and_rates(qn, Vec3(uj[o], uj[o + 1], uj[o + 2]), m);
            } else {
                for (int k = 0; k < J.ndof; ++k) {
                    m.x[static_cast<size_t>(J.dof[static_cast<size_t>(k)])] = qj[k];
                    m.v[static_cast<size_t>(J.dof[static_cast<size_t>(k)])] = uj[k];
                }
            }
            break;
        }
        case RestraintKind::SixDof: {
            const Joint& J = model.joints[static_cast<size_t>(R.joint)];
            measure_frames(st, J.parent, J.parent_frame, J.child, J.child_frame, true, m);
            break;
        }
        case RestraintKind::Cardan:
            measure_frames(st, R.body[0], R.frame[0], R.body[1], R.frame[1], false, m);
            break;
        case RestraintKind::Point: {
            // d = A^T (p2 - p1): A the reference axes (rate: v2(p2) - v1(p1)) or point 1's body
            // axes (rate seen from that body: A^T (v2(p2) - v1(p2)), v1(p2) of the body-1 point at p2).
            for (size_t e = 0; e < 2; ++e) m.p[e] = point_position(st, R.body[e], R.point[e]);
            const Vec3 r = m.p[1] - m.p[0];
            const Vec3 v2 = point_velocity(st, R.body[1], m.p[1]);
            Vec3 d, dd;
            if (R.body_axes && R.body[0] >= 0) {
                m.EFp = st.body_rot[static_cast<size_t>(R.body[0])];
                d = m.EFp.transpose() * r;
                dd = m.EFp.transpose() * (v2 - point_velocity(st, R.body[0], m.p[1]));
            } else {
                m.EFp.setIdentity();
                d = r;
                dd = v2 - point_velocity(st, R.body[0], m.p[0]);
            }
            for (int i = 0; i < 3; ++i) {
                m.x[static_cast<size_t>(i)] = d[i];
                m.v[static_cast<size_t>(i)] = dd[i];
            }
            break;
        }
        case RestraintKind::Kelvin: {
            for (int e = 0; e < 2; ++e) m.p[static_cast<size_t>(e)] = point_position(st, R.body[static_cast<size_t>(e)], R.point[static_cast<size_t>(e)]);
            const Vec3 r = m.p[1] - m.p[0];
            const double l = r.norm();
            m.n = l > kTiny ? Vec3(r / l) : Vec3::Zero();
            m.x[0] = l - length0;
            m.v[0] = m.n.dot(point_velocity(st, R.body[1], m.p[1]) - point_velocity(st, R.body[0], m.p[0]));
            break;
        }
    }
}

// Evaluates the components of restraint r at m: generalised loads Q (= -load along each
// coordinate), their damping part Qd, the outputs; with commit, the histories are committed
// at the deflections (end of an accepted step).
void evaluate_components(const Model& model, const Restraint& R, RestraintState& rs, size_t r, const Measure& m,
                         bool commit, std::array<double, 6>& Q, std::array<double, 6>& Qd) {
    Q.fill(0.0);
    Qd.fill(0.0);
    auto& out = rs.out[r];
    for (auto& o : out) o.load = 0;
    static const CharHistory kNoHistory{};
    const int c0 = rs.first[r];
    for (int ci = c0; ci < rs.first[r + 1]; ++ci) {
        const RestraintComponent& k = R.components[static_cast<size_t>(ci - c0)];
        const auto i = static_cast<size_t>(k.dof);
        const bool coupled = k.coupled_dof >= 0;
        const auto j = static_cast<size_t>(coupled ? k.coupled_dof : k.dof);
        const Characteristic* ch = k.characteristic >= 0 ? &model.characteristics[static_cast<size_t>(k.characteristic)] : nullptr;
        if (k.stop) {
            // JOINT_STOP: the characteristic on the penetration beyond [stop_min, stop_max];
            // its damping only in contact, and the load never pulls the joint into the stop
            // (the clipped part counts as damping: it is dissipative, since it only clips a
            // damping load that opposes the rebound). docs/theory-restraints.md section 4.2.
            const double x = m.x[i];
            const double pen = x > k.stop_max ? x - k.stop_max : (x < k.stop_min ? x - k.stop_min : 0.0);
            CharHistory& h = rs.history[static_cast<size_t>(ci)];
            double F = 0, Fd = 0;
            if (pen != 0) {
                const double Fe = char_elastic(*ch, h, pen, rs.hint[static_cast<size_t>(ci)]);
                F = Fe + char_damping(model, *ch, m.v[i]);
                if (pen > 0 ? F < 0 : F > 0) F = 0;
                Fd = F - Fe;
            }
            if (commit) {
                char_commit(*ch, h, pen);
                rs.committed[static_cast<size_t>(ci)] = pen;
            }
            out[i].deflection = pen;
            out[i].rate = m.v[i];
            out[i].load += F;
            Q[i] -= F;
            Qd[i] -= Fd;
            continue;
        }
        out[i].deflection = m.x[i];
        out[i].rate = m.v[i];
        out[j].deflection = m.x[j];
        out[j].rate = m.v[j];
        double di = 1, dj = 0;   // direction of the load in the (i, j) plane
        double F = 0, Fd = 0;
        if (k.damping) {
            // LOAD_TYPE DAMPING: the characteristic is a function of the rate (coupled: of the
            // resultant rate, along the velocity).
            double s = m.v[i];
            if (coupled) {
                s = std::hypot(m.v[i], m.v[j]);
                di = s > kTiny ? m.v[i] / s : 0;
                dj = s > kTiny ? m.v[j] / s : 0;
            }
            F = Fd = char_elastic(*ch, kNoHistory, s) + char_damping(model, *ch, s);
        } else {
            double x = m.x[i], v = m.v[i];
            if (coupled) {
                x = std::hypot(m.x[i], m.x[j]);
                di = x > kTiny ? m.x[i] / x : 0;
                dj = x > kTiny ? m.x[j] / x : 0;
                v = di * m.v[i] + dj * m.v[j];
            }
            CharHistory& h = rs.history[static_cast<size_t>(ci)];
            double Fe;
            if (ch) {
                Fe = char_elastic(*ch, h, x, rs.hint[static_cast<size_t>(ci)]);
                Fd = char_damping(model, *ch, v);
            } else {
                Fe = k.stiffness * x;
            }
            Fd += k.damp_coef * v;
            F = Fe + Fd;
            if (commit) {
                if (ch) char_commit(*ch, h, x);
                rs.committed[static_cast<size_t>(ci)] = x;
            }
        }
        Q[i] -= F * di;
        Qd[i] -= Fd * di;
        out[i].load += F * di;
        if (coupled) {
            Q[j] -= F * dj;
            Qd[j] -= Fd * dj;
            out[j].load += F * dj;
        }
    }
}

void add_body_load(MbState& st, RestraintState& rs, int body, const Vec3& F, const Vec3& p, const Vec3& T) {
    if (body < 0) return;   // the reference space takes it
    const auto b = static_cast<size_t>(body);
    const Vec3 torque = (p - st.body_com[b]).cross(F) + T;
    st.stage_force[b] += F;
    st.stage_torque[b] += torque;
    if (!rs.keep_loads) return;
    rs.load_force[b] += F;
    rs.load_torque[b] += torque;
}

void add_tau(MbState& st, RestraintState& rs, int ui, double tau) {
    st.stage_tau[static_cast<size_t>(ui)] += tau;
    if (rs.keep_loads) rs.load_tau[static_cast<size_t>(ui)] += tau;
}

void apply(const Model& model, MbState& st, RestraintState& rs, const Restraint& R, const Measure& m,
           const std::array<double, 6>& Q) {
    switch (R.kind) {
        case RestraintKind::Joint:
        case RestraintKind::JointStop: {
            const detail::JointLayout& J = st.joints[static_cast<size_t>(R.joint)];
            if (J.type == JointType::Sphe || J.type == JointType::Free) {
                const int o = J.type == JointType::Free ? 3 : 0;
                for (int k = 0; k < o; ++k) add_tau(st, rs, J.uofs + k, Q[static_cast<size_t>(k)]);
                const Vec3 t = torque_of(m.trig, Vec3(Q[R1], Q[R2], Q[R3]));
                for (int k = 0; k < 3; ++k) add_tau(st, rs, J.uofs + o + k, t[k]);
            } else {
                for (int k = 0; k < J.ndof; ++k)
                    add_tau(st, rs, J.uofs + k, Q[static_cast<size_t>(J.dof[static_cast<size_t>(k)])]);
            }
            break;
        }
        case RestraintKind::SixDof: {
            const Joint& J = model.joints[static_cast<size_t>(R.joint)];
            const Vec3 F = m.EFp * Vec3(Q[D1], Q[D2], Q[D3]);
            const Vec3 T = m.EFc * torque_of(m.trig, Vec3(Q[R1], Q[R2], Q[R3]));
            add_body_load(st, rs, J.child, F, m.pc, T);
            add_body_load(st, rs, J.parent, -F, m.pc, -T);
            break;
        }
        case RestraintKind::Cardan: {
            // Equal and opposite torques whose power is Q . r_dot (B^-T, as SIX_DOF).
            const Vec3 T = m.EFc * torque_of(m.trig, Vec3(Q[R1], Q[R2], Q[R3]));
            for (int e = 0; e < 2; ++e) {
                if (R.body[static_cast<size_t>(e)] < 0) continue;
                const auto b = static_cast<size_t>(R.body[static_cast<size_t>(e)]);
                st.stage_torque[b] += e ? T : Vec3(-T);
                if (rs.keep_loads) rs.load_torque[b] += e ? T : Vec3(-T);
            }
            break;
        }
        case RestraintKind::Point: {
            // On point 2 at p2; on body 1 at the point whose velocity the rate used (p1 with
            // reference axes, the body-1 point at p2 with body axes): power Q . d_dot.
            const Vec3 F = m.EFp * Vec3(Q[D1], Q[D2], Q[D3]);
            add_body_load(st, rs, R.body[1], F, m.p[1], Vec3::Zero());
            add_body_load(st, rs, R.body[0], -F, R.body_axes ? m.p[1] : m.p[0], Vec3::Zero());
            break;
        }
        case RestraintKind::Kelvin: {
            // Q[0] = -load: a positive (tensile) load pulls end 1 towards end 2 and back.
            const Vec3 F = -Q[0] * m.n;
            add_body_load(st, rs, R.body[0], F, m.p[0], Vec3::Zero());
            add_body_load(st, rs, R.body[1], -F, m.p[1], Vec3::Zero());
            break;
        }
    }
}

// Power of the restraint loads in rs.load_* (or the given per-body loads) with the
// velocities in st and u, computed as the kernel computes the power of its loads.

void commit(const Model& model, const MbState& st, RestraintState& rs) {
    std::array<double, 6> Q, Qd;
    for (size_t r = 0; r < model.restraints.size(); ++r) {
        Measure m;
        measure(model, st, st.q.data(), st.u.data(), model.restraints[r], rs.length0[r], m);
        evaluate_components(model, model.restraints[r], rs, r, m, true, Q, Qd);
    }
}

}  // namespace

Vec3 xyz_rates(double r2, double r3, const Vec3& w) {
    return rates_of({std::cos(r2), std::sin(r2), std::cos(r3), std::sin(r3)}, w);
}

Vec3 xyz_torque(double r2, double r3, const Vec3& q) {
    return torque_of({std::cos(r2), std::sin(r2), std::cos(r3), std::sin(r3)}, q);
}

void apply_restraint_loads(const Model& model, MbState& st, const double* q, const double* u, RestraintState& rs) {
    if (rs.keep_loads) {
        for (auto& f : rs.load_force) f.setZero();
        for (auto& t : rs.load_torque) t.setZero();
        std::fill(rs.load_tau.begin(), rs.load_tau.end(), 0.0);
    }
    std::array<double, 6> Q, Qd;
    double dissipation = 0, pw = 0;
    for (size_t r = 0; r < model.restraints.size(); ++r) {
        const Restraint& R = model.restraints[r];
        Measure m;
        measure(model, st, q, u, R, rs.length0[r], m);
        evaluate_components(model, R, rs, r, m, rs.commit_now, Q, Qd);
        apply(model, st, rs, R, m, Q);
        rs.last_damp[r] = Qd;
        // Each restraint's loads are built so that their power is Q . (rates of its
        // deflections) exactly (sections 2-4 of the theory), so the stage power needs no pass
        // over the bodies.
        for (size_t k = 0; k < 6; ++k) {
            pw += Q[k] * m.v[k];
            dissipation -= Qd[k] * m.v[k];
        }
    }
    rs.last_dissipation = dissipation;
    rs.last_power = pw;
}

void apply_point_loads(const Model& model, MbState& st, double time) {
    for (const PointLoad& L : model.point_loads) {
        Vec3 F, M;
        for (size_t i = 0; i < 3; ++i) {
            F[static_cast<Eigen::Index>(i)] = L.force[i] >= 0 ? model.functions[static_cast<size_t>(L.force[i])](time) : 0.0;
            M[static_cast<Eigen::Index>(i)] = L.moment[i] >= 0 ? model.functions[static_cast<size_t>(L.moment[i])](time) : 0.0;
        }
        const auto b = static_cast<size_t>(L.body);
        const Mat3& E = st.body_rot[b];
        if (L.body_axes) {
            F = E * F;
            M = E * M;
        }
        const Vec3 p = st.body_pos[b] + E * L.point;
        st.stage_force[b] += F;
        st.stage_torque[b] += (p - st.body_com[b]).cross(F) + M;
    }
}

double power(const MbState& st, const double* u, const std::vector<Vec3>& force, const std::vector<Vec3>& torque,
             const std::vector<double>& tau) {
    double p = 0;
    for (size_t b = 0; b < force.size(); ++b) {
        const Vec3& w = st.body_omega[b];
        const Vec3 vcom = st.body_vel[b] + w.cross(st.body_com[b] - st.body_pos[b]);
        p += force[b].dot(vcom) + torque[b].dot(w);
    }
    for (size_t i = 0; i < tau.size(); ++i) p += tau[i] * u[i];
    return p;
}

bool evaluation_at_state(const Model& model, const MbState& st, bool in_step, int calls, const double* q, const double* u) {
    const int stages = model.control.method == IntegrationMethod::RungeKutta4 ? 4 : 1;
    return in_step ? (calls == 0 || calls >= stages) : (q == st.q.data() && u == st.u.data());
}

void restraint_hook(const Model& model, MbState& st, double time, const double* q, const double* u, void* user) {
    RestraintState& rs = *static_cast<RestraintState*>(user);
    apply_point_loads(model, st, time);   // external loads: not in rs.load_*, so their work stays external
    // The histories are committed at every evaluation at the state itself: the first of a step
    // (the state the previous step ended on), the end evaluation of an Outputs::Full step,
    // forward(). Never at an intermediate stage (section 1.5 of the theory); committing the
    // same state twice changes nothing, and a step needs no evaluation of its own to commit.
    const int stages = model.control.method == IntegrationMethod::RungeKutta4 ? 4 : 1;
    rs.commit_now = evaluation_at_state(model, st, rs.in_step, rs.calls, q, u);
    apply_restraint_loads(model, st, q, u, rs);
    rs.commit_now = false;
    if (!rs.in_step) return;
    if (rs.calls < stages) {
        const auto s = static_cast<size_t>(rs.calls);
        rs.stage_power[s] = rs.last_power;
        rs.stage_dissipation[s] = rs.last_dissipation;
        if (s == 0 && stages == 1) {   // Euler holds the first evaluation's loads over the step
            rs.first_force = rs.load_force;   // same sizes: no allocation
            rs.first_torque = rs.load_torque;
            rs.first_tau = rs.load_tau;
            rs.first_damp = rs.last_damp;
        }
    }
    ++rs.calls;
}

void init_restraints(const Model& model, MbState& st, RestraintState& rs) {
    const size_t nr = model.restraints.size(), nb = model.bodies.size(), nu = st.u.size();
    rs = RestraintState{};
    rs.out.assign(nr, {});
    rs.length0.assign(nr, 0.0);
    rs.first.assign(nr + 1, 0);
    for (size_t r = 0; r < nr; ++r) rs.first[r + 1] = rs.first[r] + static_cast<int>(model.restraints[r].components.size());
    rs.history.assign(static_cast<size_t>(rs.first[nr]), CharHistory{});
    rs.committed.assign(static_cast<size_t>(rs.first[nr]), 0.0);
    rs.hint.assign(static_cast<size_t>(rs.first[nr]), {1, 1});
    rs.keep_loads = model.control.method == IntegrationMethod::Euler;
    for (auto* v : {&rs.load_force, &rs.load_torque, &rs.first_force, &rs.first_torque}) v->assign(nb, Vec3::Zero());
    rs.load_tau.assign(nu, 0.0);
    rs.first_tau.assign(nu, 0.0);
    rs.last_damp.assign(nr, {});
    rs.first_damp.assign(nr, {});
    for (size_t r = 0; r < nr; ++r) {
        const Restraint& R = model.restraints[r];
        if (R.kind != RestraintKind::Kelvin) continue;
        if (R.length0 >= 0) {
            rs.length0[r] = R.length0;
        } else {
            Measure m;
            measure(model, st, st.q.data(), st.u.data(), R, 0.0, m);
            rs.length0[r] = m.x[0];   // the initial distance
        }
    }
    if (nr == 0 && model.point_loads.empty()) return;   // nothing to hook in
    commit(model, st, rs);
    st.hook = restraint_hook;
    st.hook_user = &rs;
    forward(model, st);
}

void step_with_restraints(const Model& model, MbState& st, RestraintState& rs, double dt) {
    if (model.restraints.empty()) {
        step(model, st, dt);
        return;
    }
    rs.in_step = true;
    rs.calls = 0;
    step(model, st, dt);
    rs.in_step = false;
    if (st.failed) return;
    // Work and dissipation with the kernel's quadrature (docs/theory-multibody.md section 6):
    // RK4 the stage values with the weights 1 2 2 1; Euler the trapezoid of the first
    // evaluation's loads with the start and the end velocities. (The histories are committed
    // at the end state by its next evaluation: restraint_hook.)
    if (model.control.method == IntegrationMethod::RungeKutta4) {
        const auto& P = rs.stage_power;
        const auto& D = rs.stage_dissipation;
        rs.work += dt / 6 * (P[0] + 2 * P[1] + 2 * P[2] + P[3]);
        rs.damping += dt / 6 * (D[0] + 2 * D[1] + 2 * D[2] + D[3]);
    } else {
        const double p1 = power(st, st.u.data(), rs.first_force, rs.first_torque, rs.first_tau);
        double d1 = 0;   // the held damping loads with the end state's deflection rates
        for (size_t r = 0; r < model.restraints.size(); ++r) {
            const auto& Qd = rs.first_damp[r];
            if (std::all_of(Qd.begin(), Qd.end(), [](double x) { return x == 0; })) continue;
            Measure m;
            measure(model, st, st.q.data(), st.u.data(), model.restraints[r], rs.length0[r], m);
            for (size_t k = 0; k < 6; ++k) d1 -= Qd[k] * m.v[k];
        }
        rs.work += 0.5 * dt * (rs.stage_power[0] + p1);
        rs.damping += 0.5 * dt * (rs.stage_dissipation[0] + d1);
    }
}

RestraintEnergies restraint_energies(const Model& model, const RestraintState& rs) {
    RestraintEnergies e;
    for (size_t r = 0; r < model.restraints.size(); ++r) {
        const Restraint& R = model.restraints[r];
        const int c0 = rs.first[r];
        for (int ci = c0; ci < rs.first[r + 1]; ++ci) {
            const RestraintComponent& k = R.components[static_cast<size_t>(ci - c0)];
            if (k.damping) continue;
            const double x = rs.committed[static_cast<size_t>(ci)];
            if (k.characteristic < 0) {
                e.elastic += 0.5 * k.stiffness * x * x;
                continue;
            }
            const CharEnergy ce = char_energy(model.characteristics[static_cast<size_t>(k.characteristic)],
                                              rs.history[static_cast<size_t>(ci)], x);
            e.elastic += ce.stored;
            e.hysteresis += ce.hysteresis;
        }
    }
    e.damping = rs.damping;
    e.work = rs.work;
    return e;
}

}  // namespace occ::solver::mb
