#include "solver/contact/contact.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/contact/contact_fe.hpp"
#include "solver/contact/placement.hpp"

namespace occ::solver::contact {
namespace {

struct Placed {   // a surface in the reference space at the current stage
    Vec3 c = Vec3::Zero();
    Mat3 R = Mat3::Identity();
};

const Vec3 kOrigin = Vec3::Zero();
const Mat3 kIdentity = Mat3::Identity();
const Vec3& body_pos(const mb::MbState& st, int b) { return b < 0 ? kOrigin : st.body_pos[static_cast<size_t>(b)]; }
const Mat3& body_rot(const mb::MbState& st, int b) { return b < 0 ? kIdentity : st.body_rot[static_cast<size_t>(b)]; }

Placed place(const mb::MbState& st, const Surface& s) {
    Placed p;
    place_centred(s, body_pos(st, s.body), body_rot(st, s.body), p.c, p.R);
    return p;
}

void place_plane(const mb::MbState& st, const Surface& s, Vec3& p1, Vec3& e1, Vec3& e2) {
    contact::place_plane(s, body_pos(st, s.body), body_rot(st, s.body), p1, e1, e2);
}

Ellipsoid ellipsoid_of(const Surface& s) { return Ellipsoid{s.semi_axis, s.degree}; }
Cylinder cylinder_of(const Surface& s) { return Cylinder{s.radius, s.half_length}; }

// The pair seen from the other side: master and slave swapped.
ContactPoint reversed(ContactPoint cp) {
    std::swap(cp.point_master, cp.point_slave);
    cp.normal = -cp.normal;
    return cp;
}

// A body (ellipsoid or cylinder) as the slave of the plane master.
ContactPoint against_plane(const mb::MbState& st, const Surface& plane, const Surface& body) {
    Vec3 p1, e1, e2;
    place_plane(st, plane, p1, e1, e2);
    const Placed b = place(st, body);
    return body.kind == SurfaceKind::Cylinder ? cylinder_plane(b.c, b.R, cylinder_of(body), p1, e1, e2)
                                              : ellipsoid_plane(b.c, b.R, ellipsoid_of(body), p1, e1, e2);
}

// Every pair compile admits: a plane and a body, an ellipsoid and an ellipsoid or a cylinder
// (either way round). The geometry functions take the plane, or the cylinder, as the master;
// the other order is the same test reversed.
ContactPoint geometry(const Model& model, const mb::MbState& st, const ContactPair& pair, const Vec3& guess) {
    const Surface& M = model.surfaces[static_cast<size_t>(pair.master)];
    const Surface& S = model.surfaces[static_cast<size_t>(pair.slave)];
    if (M.kind == SurfaceKind::Plane) return against_plane(st, M, S);
    if (S.kind == SurfaceKind::Plane) return reversed(against_plane(st, S, M));
    const Placed m = place(st, M), s = place(st, S);
    if (M.kind == SurfaceKind::Cylinder) return cylinder_ellipsoid(m.c, m.R, cylinder_of(M), s.c, s.R, ellipsoid_of(S), guess);
    if (S.kind == SurfaceKind::Cylinder)
        return reversed(cylinder_ellipsoid(s.c, s.R, cylinder_of(S), m.c, m.R, ellipsoid_of(M), -guess));
    return ellipsoid_ellipsoid(m.c, m.R, ellipsoid_of(M), s.c, s.R, ellipsoid_of(S), guess);
}

// Velocity of the world point x moving with body b (the reference space: at rest).
Vec3 point_velocity(const mb::MbState& st, int body, const Vec3& x) {
    if (body < 0) return Vec3::Zero();
    const auto b = static_cast<size_t>(body);
    return st.body_vel[b] + st.body_omega[b].cross(x - st.body_pos[b]);
}

void add_load(mb::MbState& st, ContactState& cs, int body, const Vec3& x, const Vec3& F) {
    if (body < 0) return;
    const auto b = static_cast<size_t>(body);
    const Vec3 T = (x - st.body_com[b]).cross(F);
    st.stage_force[b] += F;
    st.stage_torque[b] += T;
    cs.load_force[b] += F;
    cs.load_torque[b] += T;
}

double friction_coefficient(const Model& model, const Contact& c, double speed) {
    return c.friction_function >= 0 ? model.functions[static_cast<size_t>(c.friction_function)](speed) : c.friction;
}

// CONTACT_MODEL=STRESS: the area over which an ellipsoid (semi-axes a b c, DEGREE 2) penetrates a
// plane by d along its normal n. Its section by the plane n.x = h - d, h = h_E(n) = |A R^T n| (A =
// diag(a, b, c)), is an ellipse of area pi a b c / h (1 - (h - d)^2 / h^2): the section at
// distance t from the centre of {x^T M x <= 1} has area pi (1 - t^2 / (n^T M^-1 n)) /
// sqrt(det M n^T M^-1 n). A sphere: pi (2 R d - d^2). Deeper than h (past the centre) the
// largest section, at d = h, is kept: the force never falls as the body sinks.
double section_area(const Model& model, const ContactPair& pair, const mb::MbState& st, const ContactPoint& cp) {
    const Surface& M = model.surfaces[static_cast<size_t>(pair.master)];
    const Surface& E = M.kind == SurfaceKind::Plane ? model.surfaces[static_cast<size_t>(pair.slave)] : M;
    const Placed p = place(st, E);
    const Vec3& a = E.semi_axis;
    const double h = a.cwiseProduct(p.R.transpose() * cp.normal).norm();
    const double d = std::min(cp.penetration, h);
    const double kPi = 3.14159265358979323846;
    return kPi * a.prod() / h * (2 * d / h - d * d / (h * h));
}

// Evaluates every pair at the stage in st, applies the loads, sets cs.last_power.
void apply_contact_loads(const Model& model, mb::MbState& st, ContactState& cs) {
    for (auto* v : {&cs.load_force, &cs.load_torque}) std::fill(v->begin(), v->end(), Vec3::Zero());
    double power = 0;
    for (size_t ci = 0; ci < model.contacts.size(); ++ci) {
        const Contact& C = model.contacts[ci];
        for (int k = cs.first[ci]; k < cs.first[ci + 1]; ++k) {
            const auto i = static_cast<size_t>(k);
            const ContactPair& pair = C.pairs[static_cast<size_t>(k - cs.first[ci])];
            PairValue& out = cs.out[i];
            out = PairValue{};
            out.point = geometry(model, st, pair, cs.guess[i]);
            const ContactPoint& cp = out.point;
            if (cs.commit_now) {
                if (!cp.touching) cs.history[i] = mb::CharHistory{};   // apart: the next contact loads afresh
                // Apart, the normal is a direction that separates the pair: the next test exits at
                // once from it (no cold start every stage), and at first contact, which begins
                // shallow, it is close to the contact normal.
                cs.guess[i] = cp.normal;
            }
            if (!cp.touching) continue;
            const Characteristic& ch = model.characteristics[static_cast<size_t>(pair.characteristic)];
            const int bm = model.surfaces[static_cast<size_t>(pair.master)].body;
            const int bs = model.surfaces[static_cast<size_t>(pair.slave)].body;
            // Both forces act at one point, the midpoint of the two surface points (on the normal
            // line for a plane): equal, opposite and collinear, so momentum and angular momentum
            // are exchanged, never made.
            const Vec3 x = 0.5 * (cp.point_master + cp.point_slave);
            const Vec3 v_rel = point_velocity(st, bs, x) - point_velocity(st, bm, x);
            const double vn = v_rel.dot(cp.normal);
            out.rate = -vn;
            if (cs.commit_now) mb::char_commit(ch, cs.history[i], cp.penetration);
            const double area = ch.stress ? section_area(model, pair, st, cp) : 1.0;
            const double Fn = std::max(0.0, area * (mb::char_elastic(ch, cs.history[i], cp.penetration) +
                                                    mb::char_damping(model, ch, out.rate)) +
                                                C.damp_coef * out.rate);
            out.normal_force = Fn;
            Vec3 F = Fn * cp.normal;
            const Vec3 vt = v_rel - vn * cp.normal;
            const double speed = vt.norm();
            const double mu = friction_coefficient(model, C, speed);
            if (mu > 0 && Fn > 0) F -= mu * Fn / std::sqrt(speed * speed + kFrictionSlip * kFrictionSlip) * vt;
            out.force = F;
            add_load(st, cs, bs, x, F);
            add_load(st, cs, bm, x, -F);
            power += F.dot(v_rel);
        }
    }
    // CONTACT.MB_FE: the reactions of the FE nodes, held over the step (contact_fe.hpp)
    for (size_t b = 0; b < cs.fe_force.size(); ++b) {
        const Vec3& F = cs.fe_force[b];
        const Vec3& T = cs.fe_torque[b];
        if (F.isZero(0) && T.isZero(0)) continue;
        st.stage_force[b] += F;
        st.stage_torque[b] += T;
        cs.load_force[b] += F;
        cs.load_torque[b] += T;
        power += F.dot(point_velocity(st, static_cast<int>(b), st.body_com[b])) + T.dot(st.body_omega[b]);
    }
    cs.last_power = power;
}

}  // namespace

void contact_hook(const Model& model, mb::MbState& st, double time, const double* q, const double* u, void* user) {
    ContactState& cs = *static_cast<ContactState*>(user);
    mb::restraint_hook(model, st, time, q, u, cs.restraints);
    cs.commit_now = mb::evaluation_at_state(model, st, cs.in_step, cs.calls, q, u);   // the restraints' rule
    const int stages = model.control.method == IntegrationMethod::RungeKutta4 ? 4 : 1;
    apply_contact_loads(model, st, cs);
    cs.commit_now = false;
    if (!cs.in_step) return;
    if (cs.calls < stages) {
        cs.stage_power[static_cast<size_t>(cs.calls)] = cs.last_power;
        if (cs.calls == 0 && stages == 1) {
            cs.first_force = cs.load_force;   // same sizes: no allocation
            cs.first_torque = cs.load_torque;
        }
    }
    ++cs.calls;
}

void init_contacts(const Model& model, mb::MbState& st, mb::RestraintState& rs, ContactState& cs) {
    cs = ContactState{};
    cs.restraints = &rs;
    const size_t nc = model.contacts.size(), nb = model.bodies.size();
    cs.first.assign(nc + 1, 0);
    for (size_t c = 0; c < nc; ++c)   // the multibody pairs (MB_FE pairs are node slots: contact_fe.hpp)
        cs.first[c + 1] = cs.first[c] + (model.contacts[c].kind == ContactKind::MbMb ? static_cast<int>(model.contacts[c].pairs.size()) : 0);
    const auto np = static_cast<size_t>(cs.first[nc]);
    cs.out.assign(np, PairValue{});
    cs.history.assign(np, mb::CharHistory{});
    cs.guess.assign(np, Vec3::Zero());
    for (auto* v : {&cs.load_force, &cs.load_torque, &cs.first_force, &cs.first_torque}) v->assign(nb, Vec3::Zero());
    init_fe_contacts(model, cs);
    if (np == 0 && !has_fe_contacts(model)) return;
    st.hook = contact_hook;
    st.hook_user = &cs;
    mb::forward(model, st);   // the initial accelerations include the contact loads (and commit)
}

void step_with_contacts(const Model& model, mb::MbState& st, mb::RestraintState& rs, ContactState& cs, double dt) {
    if (st.hook != contact_hook) {   // no contacts
        mb::step_with_restraints(model, st, rs, dt);
        return;
    }
    cs.in_step = true;
    cs.calls = 0;
    mb::step_with_restraints(model, st, rs, dt);
    cs.in_step = false;
    if (st.failed) return;
    // The work with the kernel's quadrature (docs/theory-multibody.md section 6): RK4 the
    // stage powers 1 2 2 1; Euler the trapezoid of the held loads with the start and end velocities.
    if (model.control.method == IntegrationMethod::RungeKutta4) {
        const auto& P = cs.stage_power;
        cs.work += dt / 6 * (P[0] + 2 * P[1] + 2 * P[2] + P[3]);
    } else {
        static const std::vector<double> no_tau;   // contact loads act on bodies, not on joint coordinates
        cs.work += 0.5 * dt * (cs.stage_power[0] + mb::power(st, st.u.data(), cs.first_force, cs.first_torque, no_tau));
    }
}

Vec3 contact_force(const Model& model, const ContactState& cs, int c) {
    if (model.contacts[static_cast<size_t>(c)].kind != ContactKind::MbMb) return cs.fe_resultant[static_cast<size_t>(c)];
    Vec3 F = Vec3::Zero();
    for (int k = cs.first[static_cast<size_t>(c)]; k < cs.first[static_cast<size_t>(c) + 1]; ++k)
        F += cs.out[static_cast<size_t>(k)].force;
    return F;
}

std::vector<ContactPoint> initial_penetrations(const Model& model) {
    mb::MbState st;
    mb::init(model, st);
    std::vector<ContactPoint> out;
    for (const Contact& C : model.contacts)
        if (C.kind == ContactKind::MbMb)
            for (const ContactPair& p : C.pairs) out.push_back(geometry(model, st, p, Vec3::Zero()));
    return out;
}

std::string contact_summary(const Model& model) {
    if (model.contacts.empty()) return "";
    std::ostringstream o;
    const std::vector<ContactPoint> initial = initial_penetrations(model);
    o << "\ncontacts: " << model.contacts.size() << "\n";
    std::size_t k = 0;
    for (const Contact& C : model.contacts) {
        if (C.kind != ContactKind::MbMb) continue;   // fe_contact_summary
        o << "  " << C.name << " (CONTACT.MB_MB)" << ": " << C.pairs.size() << " pair(s)";
        if (C.friction_function >= 0) o << ", friction FRIC_FUNC";
        else if (C.friction > 0) o << ", friction " << C.friction;
        o << "\n";
        for (const ContactPair& p : C.pairs) {
            const ContactPoint& cp = initial[k++];
            o << "    " << model.surfaces[static_cast<std::size_t>(p.master)].name << " (master) - "
              << model.surfaces[static_cast<std::size_t>(p.slave)].name << " (slave), "
              << model.characteristics[static_cast<std::size_t>(p.characteristic)].name;
            if (cp.touching) {
                char b[96];
                std::snprintf(b, sizeof b, "; starts penetrating by %.4g m", cp.penetration);
                o << b;
            }
            o << "\n";
        }
    }
    return o.str() + fe_contact_summary(model);
}

}  // namespace occ::solver::contact
