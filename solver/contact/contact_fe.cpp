#include "solver/contact/contact_fe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "solver/contact/placement.hpp"
#include "solver/mb/multibody.hpp"

namespace occ::solver::contact {
namespace {

// What a node slot is doing. A node in front of a plane that moves behind it within its
// bounds is in contact; one that gets behind the plane beyond its edges (around it), or
// starts behind it with INITIAL_TYPE IGNORE, is left alone until it is in front again: a
// plane has no depth, so without this a node that went round the edge would be pulled
// through the plane from behind.
enum NodeSlotState : std::int8_t { kFront = 0, kTouching = 1, kBehind = 2 };

// A master surface at one FE cycle.
struct Placed {
    const Surface* s = nullptr;
    int body = -1;
    Vec3 c = Vec3::Zero();            // ellipsoid, cylinder: centre and axes
    Mat3 R = Mat3::Identity();
    Ellipsoid e;
    Cylinder cyl;
    double reach = 0;                 // the bounding sphere's radius
    Vec3 p1 = Vec3::Zero(), e1 = Vec3::Zero(), e2 = Vec3::Zero(), n = Vec3::Zero();   // plane
    double area = 0;
    // the body's motion at the cycle: origin, velocity of the origin, angular velocity, centre of gravity
    Vec3 pos = Vec3::Zero(), vel = Vec3::Zero(), omega = Vec3::Zero(), com = Vec3::Zero();
};

Placed place_at(const Model& model, const BodyPath* path, const mb::MbState* st, const Surface& S, double s) {
    Placed p;
    p.s = &S;
    p.body = S.body;
    Mat3 rot = Mat3::Identity();
    if (S.body >= 0) {
        const auto b = static_cast<size_t>(S.body);
        if (path) {
            const Vec3& w = path->omega[b];
            const double angle = w.norm() * s * path->h;
            rot = angle > 0 ? Mat3(Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() * path->rot0[b]) : path->rot0[b];
            p.pos = path->pos0[b] + s * (path->pos1[b] - path->pos0[b]);
            p.vel = (path->pos1[b] - path->pos0[b]) / path->h;
            p.omega = w;
        } else {
            rot = st->body_rot[b];
            p.pos = st->body_pos[b];
            p.vel = st->body_vel[b];
            p.omega = st->body_omega[b];
        }
        p.com = p.pos + rot * model.bodies[b].com;
    }
    if (S.kind == SurfaceKind::Ellipsoid) {
        place_centred(S, p.pos, rot, p.c, p.R);
        p.e = Ellipsoid{S.semi_axis, S.degree};
        // a super-ellipsoid lies in its box [-a, a] (an ellipsoid within its largest semi-axis)
        p.reach = S.degree == 2 ? S.semi_axis.maxCoeff() : S.semi_axis.norm();
    } else if (S.kind == SurfaceKind::Cylinder) {
        place_centred(S, p.pos, rot, p.c, p.R);
        p.cyl = Cylinder{S.radius, S.half_length};
        p.reach = std::hypot(S.radius, S.half_length);
    } else {
        place_plane(S, p.pos, rot, p.p1, p.e1, p.e2);
        const Vec3 m = p.e1.cross(p.e2);
        p.area = m.norm();
        p.n = m / p.area;
    }
    return p;
}

struct NodeHit {
    bool inside = true;       // within the plane's bounds (ellipsoids: always)
    double depth = 0;         // > 0 penetrating
    Vec3 normal = Vec3::Zero(), point = Vec3::Zero();   // master -> node; the master surface point
};

// The node at x with the half thickness r against a placed master surface.
NodeHit node_hit(const Placed& M, const Vec3& x, double r, const Vec3& guess) {
    NodeHit h;
    if (M.s->kind == SurfaceKind::Plane) {
        const double above = M.n.dot(x - M.p1);   // the node's height over the plane
        h.depth = r - above;
        h.normal = M.n;
        h.point = x - above * M.n;
        // coordinates in the parallelogram with the dual basis (geometry.cpp ellipsoid_plane)
        const Vec3 q = h.point - M.p1;
        const double a = q.dot(M.e2.cross(M.n)) / M.area, b = q.dot(M.n.cross(M.e1)) / M.area;
        h.inside = a >= 0 && a <= 1 && b >= 0 && b <= 1;
        return h;
    }
    const Vec3 d = x - M.c;
    const double dist2 = d.squaredNorm(), reach = M.reach + r;
    if (dist2 > reach * reach) {   // outside the bounding sphere: apart, no Newton solve
        const double dist = std::sqrt(dist2);
        h.depth = reach - dist;
        h.normal = d / dist;
        h.point = M.c + M.reach * h.normal;
        return h;
    }
    const ContactPoint cp = M.s->kind == SurfaceKind::Cylinder ? point_in_cylinder(M.c, M.R, M.cyl, x, r)
                                                               : point_in_ellipsoid(M.c, M.R, M.e, x, guess, r);
    h.depth = cp.penetration;
    h.normal = cp.normal;
    h.point = cp.point_master;
    return h;
}

// The slot's state at the first evaluation, from INITIAL_TYPE. In self contact an initial
// penetration is left alone as IGNORE would (unless REMOVE): a node of a thin or sheared part
// lies behind its own part's other faces, through its own material, which no contact should
// push (an unsheared 2 mm plate in self contact at rest was thrown at 16 m/s).
void start_slot(const Contact& C, const NodeHit& h, NodeSlot& slot) {
    slot.guess = h.normal;
    if (!(h.depth > 0)) return;
    if (!h.inside || C.initial == InitialPenetration::Ignore || (C.self && C.initial == InitialPenetration::None)) {
        slot.state = kBehind;
        return;
    }
    slot.state = kTouching;
    if (C.initial == InitialPenetration::Remove) slot.offset = h.depth;
}

// The effective penetration after the slot's state update; <= 0: no force.
double update_slot(const NodeHit& h, NodeSlot& slot) {
    slot.guess = h.normal;
    if (!(h.depth > 0)) {   // apart: the next contact loads afresh, from its real depth
        slot.state = kFront;
        slot.offset = 0;
        slot.history = mb::CharHistory{};
        slot.penalty = PenaltyHistory{};
        return 0;
    }
    if (slot.state == kBehind) return 0;
    if (!h.inside) {
        slot.state = kBehind;
        slot.history = mb::CharHistory{};
        slot.penalty = PenaltyHistory{};
        return 0;
    }
    slot.state = kTouching;
    slot.offset = std::min(slot.offset, h.depth);   // REMOVE: the least depth reached stays the zero
    return h.depth - slot.offset;
}

double friction_coefficient(const Model& model, const Contact& c, double speed) {
    return c.friction_function >= 0 ? model.functions[static_cast<size_t>(c.friction_function)](speed) : c.friction;
}

Vec3 node_x(const fe::FeState& fe, std::int32_t n) {
    const double* p = fe.x.data() + 3 * static_cast<size_t>(n);
    return Vec3(p[0], p[1], p[2]);
}

// The smallest current stable step of node j's elements (mass scaling included).
double node_element_step(const Model& model, const fe::FeState& fe, const FeSurface& S, size_t j) {
    double dt = std::numeric_limits<double>::infinity();
    for (auto i = static_cast<size_t>(S.elem_first[j]); i < static_cast<size_t>(S.elem_first[j + 1]); ++i) {
        const auto b = static_cast<size_t>(S.elem_block[i]);
        const int e = S.elem_index[i];
        dt = std::min(dt, fe::scaled_step(model.fe.blocks[b], e, fe.blocks[b].dt_crit[static_cast<size_t>(e)]));
    }
    return dt;
}

// The slope of a piecewise-linear function at x (its end segments extended).
double slope(const FunctionXY& f, double x) {
    const size_t n = f.x.size();
    if (n < 2) return 0;
    size_t i = 1;
    while (i + 1 < n && !(x < f.x[i])) ++i;
    return (f.y[i] - f.y[i - 1]) / (f.x[i] - f.x[i - 1]);
}

// The characteristic's stiffest tangent at penetration d: loading, unloading, hysteresis slope.
double tangent(const Characteristic& c, double d) {
    double k = slope(c.load[0], d);
    if (c.has_unload) k = std::max(k, slope(c.unload[0], d));
    if (c.hysteresis == Hysteresis::Slope) k = std::max(k, c.hys_slope);
    return std::max(k, 0.0);
}

// The central-difference bound of a node (contact_fe.hpp): mass m, element step dt_e, contact
// tangent k, damping c.
double node_step(double m, double dt_e, double k, double c) {
    const double omega = std::sqrt(4 / (dt_e * dt_e) + k / m);
    if (!(omega > 0)) return c > 0 ? 2 * m / c : std::numeric_limits<double>::infinity();   // a damper alone: its limit
    const double zeta = c / (2 * m * omega);
    return 2 / omega * (std::sqrt(1 + zeta * zeta) - zeta);
}

// Contact tangent and damping of a node of area A under the characteristic ci (-1: the
// penalty) at penetration d, for the step bound. The penalty is the one applied, s m / dt_pen^2
// with its damping 2 zeta sqrt(k m), where dt_pen is known (> 0); before the cycles are chosen
// (init_fe_contact_steps, dt_pen 0) it is the spring that, undamped, gives node_step the step the
// damped penalty made for that very step allows: 4 x^2 + s + 4 zeta sqrt(s) <= 4, x = dt / dt_e
// (the central difference with a damper on the lagged velocity; review, session 8), that is
// k / m = (4 / dt_e^2) (1 / x^2 - 1).
// The penalty's spring on a node of mass m, made for the step dt_pen (contact_fe.hpp).
double penalty_k(double m, double dt_pen) { return kPenaltyScale * m / (dt_pen * dt_pen); }

void node_spring(const Model& model, const Contact& C, int ci, double A, double m, double dt_e, double d, double dt_pen,
                 double& k, double& c) {
    c = C.damp_coef;
    if (ci < 0) {
        if (dt_pen > 0) {
            k = penalty_k(m, dt_pen);
            c += 2 * kPenaltyDamping * std::sqrt(k * m);
        } else {
            const double x2 = 1 - kPenaltyScale / 4 - kPenaltyDamping * std::sqrt(kPenaltyScale);
            k = m * 4 / (dt_e * dt_e) * (1 / x2 - 1);
        }
        return;
    }
    const Characteristic& ch = model.characteristics[static_cast<size_t>(ci)];
    const double scale = ch.stress ? A : 1.0;
    k = scale * tangent(ch, d);
    c += scale * ch.damp_coef;
}

// A node's contact force at penetration delta > 0 along the unit normal n (pointing where the
// node is pushed), with the node's velocity relative to the surface v_rel: the characteristic
// ci (FORCE per node, STRESS x the node's area A; -1 the penalty from the node's mass m and the
// model's longest cycle step dt_penalty; dt_e its elements' step, for the step bound), DAMP_COEF,
// friction (capped for a free node of mass m over the cycle dt). Commits the
// slot's history; returns its contact spring in `spring` for the step bound (node_spring_add).
// The contact springs on one node add up for its step bound (a foam node between the impactor
// and a rib is in two contacts): summed here over the cycle, bounded at its end (fe_step_bounds).
void node_spring_add(ContactState& cs, std::int32_t node, double m, double dt_e, double k, double c) {
    const auto n = static_cast<size_t>(node);
    if (cs.fe_node_k[n] == 0 && cs.fe_node_c[n] == 0 && cs.fe_node_dt[n] == 0) cs.fe_touched.push_back(node);
    cs.fe_node_k[n] += k;
    cs.fe_node_c[n] += c;
    cs.fe_node_m[n] = cs.fe_node_dt[n] == 0 ? m : std::min(cs.fe_node_m[n], m);
    cs.fe_node_dt[n] = cs.fe_node_dt[n] == 0 ? dt_e : std::min(cs.fe_node_dt[n], dt_e);
}

// The mass a contact spring of lighter side m bounds the step with: between two free sides it acts
// on their reduced mass, at least half the lighter one (review, session 8: two equal foam cubes
// went unstable at the one-side bound).
double bound_mass(double m, bool both_free) { return both_free ? 0.5 * m : m; }

// The step the penalty of contact ci is made for (ContactState::fe_penalty_dt), the cycle's own
// before init_coupling has set it.
double penalty_step(const ContactState& cs, size_t ci, double dt) {
    return ci < cs.fe_penalty_dt.size() && cs.fe_penalty_dt[ci] > 0 ? cs.fe_penalty_dt[ci] : dt;
}

struct Spring {
    double k = 0, c = 0;   // the contact tangent and damping (zero where the node does not integrate)
};

Vec3 node_force(const Model& model, const Contact& C, int ci, NodeSlot& slot, double delta, const Vec3& n,
                const Vec3& v_rel, double A, double m, double dt_e, double dt, double dt_penalty, bool free,
                Spring& spring) {
    const double vn = v_rel.dot(n), rate = -vn;
    double Fn = C.damp_coef * rate;
    if (ci >= 0) {
        const Characteristic& ch = model.characteristics[static_cast<size_t>(ci)];
        // FE cycles are states, not stages: the history is committed at every one
        mb::char_commit(ch, slot.history, delta);
        const double scale = ch.stress ? A : 1.0;
        Fn += scale * (mb::char_elastic(ch, slot.history, delta) + mb::char_damping(model, ch, rate));
    } else {
        // the model's longest cycle step (contact_fe.hpp); none where the node has no element
        const double k = std::isfinite(dt_e) ? penalty_k(m, dt_penalty) : 0.0;
        Fn += penalty_force(slot.penalty, k, delta) + 2 * kPenaltyDamping * std::sqrt(k * m) * rate;
    }
    spring = Spring{};
    // (a bare node, on no element, has no step of its own: its characteristic's spring still bounds it)
    if (free && m > 0 && (ci >= 0 || std::isfinite(dt_e)))
        node_spring(model, C, ci, A, m, dt_e, delta, dt_penalty, spring.k, spring.c);
    if (!(Fn > 0)) return Vec3::Zero();   // never pulls
    Vec3 F = Fn * n;
    const Vec3 vt = v_rel - vn * n;
    const double speed = vt.norm();
    const double mu = friction_coefficient(model, C, speed);
    if (mu > 0 && speed > 0) {
        // Regularised Coulomb acts as a damper of mu F_n / v_eps near sticking, far stiffer than a
        // light node's explicit step allows (mu F_n dt / (m v_eps) ~ 100): capped at the force
        // that stops the node's slip within the cycle, m |v_t| / dt, it cannot reverse the slip
        // (which would make friction do positive work).
        double Ft = mu * Fn * speed / std::sqrt(speed * speed + kFrictionSlip * kFrictionSlip);
        if (free && m > 0) Ft = std::min(Ft, m * speed / dt);
        F -= Ft / speed * vt;
    }
    return F;
}

Vec3 node_v(const fe::FeState& fe, std::int32_t n) {
    const double* p = fe.v.data() + 3 * static_cast<size_t>(n);
    return Vec3(p[0], p[1], p[2]);
}

// Adds F to node n's f_ext and to the cycle's work list.
void push_force(fe::FeState& fe, ContactState& cs, std::int32_t n, const Vec3& F) {
    double* f = fe.f_ext.data() + 3 * static_cast<size_t>(n);
    for (int i = 0; i < 3; ++i) f[i] += F[i];
    cs.fe_forced_node.push_back(n);
    cs.fe_forced.push_back(F);
    cs.fe_forced_free.push_back(fe.prescribed[static_cast<size_t>(n)] ? 0 : 1);
    cs.fe_forced_v.push_back(node_v(fe, n));
}


// A segment's area vector: twice its area along its outward normal ((x2 - x0) x (x3 - x1) for a
// quadrilateral, exact when flat; (x1 - x0) x (x2 - x0) for a triangle).
Vec3 segment_area_vector(const double* x, const std::array<std::int32_t, 4>& g) {
    auto X = [x](std::int32_t n) { return Vec3(x[3 * static_cast<size_t>(n)], x[3 * static_cast<size_t>(n) + 1], x[3 * static_cast<size_t>(n) + 2]); };
    return g[3] < 0 ? Vec3((X(g[1]) - X(g[0])).cross(X(g[2]) - X(g[0]))) : Vec3((X(g[2]) - X(g[0])).cross(X(g[3]) - X(g[1])));
}
Vec3 segment_area_vector(const fe::FeState& fe, const std::array<std::int32_t, 4>& g) { return segment_area_vector(fe.x.data(), g); }

// The slave surface's node area vectors at this cycle, cs.fe_node_normal[j]: the sum over node
// j's segments of its share of their area along their outward normal. A pressure p pushing
// the node along n gives it the force p |n . A_j|: the area of its faces that n presses on (a
// block's edge node pressed on its bottom face carries that face's share, not its side
// faces'). Its direction is the node's outward normal (the facing test of FE_FE).
void node_area_vectors(const double* x, const FeSurface& S, std::vector<Vec3>& out) {
    std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(S.nodes.size()), Vec3::Zero());
    for (size_t si = 0; si < S.segments.size(); ++si) {
        const int k = S.segments[si][3] < 0 ? 3 : 4;
        const Vec3 a = segment_area_vector(x, S.segments[si]) / (2.0 * k);   // |a| is twice the area
        for (const std::int32_t sl : S.segment_slots[si])
            if (sl >= 0) out[static_cast<size_t>(sl)] += a;
    }
}
void node_area_vectors(const fe::FeState& fe, const FeSurface& S, ContactState& cs) { node_area_vectors(fe.x.data(), S, cs.fe_node_normal); }

// The smallest current stable step of a master segment's element.
double segment_step(const Model& model, const fe::FeState& fe, const FeSurface& M, size_t si) {
    const auto b = static_cast<size_t>(M.segment_block[si]);
    const int e = M.segment_element[si];
    return fe::scaled_step(model.fe.blocks[b], e, fe.blocks[b].dt_crit[static_cast<size_t>(e)]);
}

// CONTACT.FE_FE at one cycle: every slave node against the master segments its search found.
// A node takes the segment it penetrates least deeply among those it projects into (the
// nearest surface: near an edge it penetrates two), within the search's capture depth; a
// shell segment is two-sided (the node is pushed back to the side it is on), a solid's face
// one-sided. A solid's node only against segments that face it (its own surface's normal
// there opposes the push); in self contact never against its own. The reaction -F goes to the segment's
// nodes by the projection's weights, so momentum is exchanged exactly.
void fe_fe_forces(const Model& model, size_t ci, double dt, bool start, fe::FeState& fe, ContactState& cs) {
    const Contact& C = model.contacts[ci];
    const FeSurface& M = model.fe_surfaces[static_cast<size_t>(C.fe_master)];
    const FeSurface& S = model.fe_surfaces[static_cast<size_t>(C.fe_slave)];
    BucketSearch& search = cs.fe_search[ci];   // built by init_fe_contact_steps
    if (search.slave_count() != static_cast<int>(S.nodes.size()))
        throw std::logic_error("CONTACT.FE_FE \"" + C.name + "\": its search was not built (init_coupling needs the contact state)");
    search.update(fe.x.data());
    const double capture = search.params().depth;
    node_area_vectors(fe, S, cs);
    Vec3& resultant = cs.fe_resultant[ci];
    NodeSlot* slots = cs.fe_slots.data() + cs.fe_first[ci];
    for (size_t j = 0; j < S.nodes.size(); ++j) {
        const std::int32_t node = S.nodes[j];
        const Vec3 x = node_x(fe, node);
        NodeSlot& slot = slots[j];
        const Vec3 v_node = node_v(fe, node);
        const bool touching = slot.state == kTouching && slot.segment >= 0;
        int best = -1;
        SegmentHit best_hit;
        Vec3 best_normal = Vec3::Zero();
        double best_depth = 0, best_align = -2;
        auto consider = [&](std::int32_t si) {
            // a cheap reject first: the node's distance from the plane of the segment's diagonals,
            // less the corners' own distances from it (a warped quadrilateral), beyond the
            // capture depth and the thicknesses
            {
                const auto& g = M.segments[static_cast<size_t>(si)];
                const Vec3 x0 = node_x(fe, g[0]), x1 = node_x(fe, g[1]), x2 = node_x(fe, g[2]);
                const Vec3 x3 = g[3] >= 0 ? node_x(fe, g[3]) : x2;
                const Vec3 nrm = g[3] >= 0 ? Vec3((x2 - x0).cross(x3 - x1)) : Vec3((x1 - x0).cross(x2 - x0));
                const double len = nrm.norm();
                if (len > 0) {
                    const Vec3 u = nrm / len, c = 0.25 * (x0 + x1 + x2 + x3);
                    const double warp = std::max({std::abs(u.dot(x0 - c)), std::abs(u.dot(x1 - c)), std::abs(u.dot(x2 - c)),
                                                  std::abs(u.dot(x3 - c))});
                    if (std::abs(u.dot(x - c)) - warp > capture + 2 * (S.half_thickness[j] + M.segment_half_thickness[static_cast<size_t>(si)]))
                        return;
                }
            }
            const auto s = static_cast<size_t>(si);
            // its own segment, while touching, with 5 % of slack at the edges: a node sliding over
            // a convex edge, or crossing one as it presses in, keeps its contact until a neighbour
            // takes it (without, it would fall to no segment and, already penetrating, pass through)
            const SegmentHit hit = node_segment(fe.x.data(), M.segments[s], x, touching && si == slot.segment ? 0.05 : 1e-6);
            if (!hit.inside) return;
            const double r = S.half_thickness[j] + M.segment_half_thickness[s];
            const bool two_sided = M.segment_half_thickness[s] > 0;
            // a shell pushes the node back to the side it touches from (kept while touching)
            const bool back = two_sided && (touching ? slot.guess.dot(hit.normal) < 0 : hit.gap < 0);
            const Vec3 n = back ? Vec3(-hit.normal) : hit.normal;
            const double depth = r - (back ? -hit.gap : hit.gap);
            if (!(depth > 0) || depth > capture + r) return;
            // Only segments that face the node: the push opposes the node's own outward normal
            // (a solid's surface node; a shell's node has two sides). Without it a node on the
            // plane of a side face (two blocks' edges aligned) would be pushed sideways, and in
            // self contact a node would push off its own surface's neighbours.
            if (!(S.half_thickness[j] > 0) && !cs.fe_node_normal[j].isZero(0) && !(cs.fe_node_normal[j].dot(n) < 0)) return;
            if (touching) {
                // stay on the segment it touches; across an edge, the one whose normal turns least
                const double align = si == slot.segment ? 2.0 : n.dot(slot.guess);
                if (align <= best_align) return;
                best_align = align;
            } else if (!start) {
                // (at the first evaluation a penetration is an initial one: INITIAL_TYPE decides)
                // a new contact only with a segment the node was in front of, within its bounds,
                // at the previous cycle: x - dt (v_node - v_segment) is where the node was relative
                // to the segment (v(n-1/2) moved both there; the previous cycle's length is this
                // one's, or close to it), so a node at rest struck by a moving face counts too
                Vec3 v_seg = Vec3::Zero();
                for (int q = 0; q < 4; ++q)
                    if (M.segments[s][static_cast<size_t>(q)] >= 0)
                        v_seg += hit.w[static_cast<size_t>(q)] * node_v(fe, M.segments[s][static_cast<size_t>(q)]);
                const SegmentHit before = node_segment(fe.x.data(), M.segments[s], x - dt * (v_node - v_seg));
                if (!before.inside || r - (back ? -before.gap : before.gap) > 0) return;
                if (best >= 0 && depth >= best_depth) return;
            } else if (best >= 0 && depth >= best_depth) {
                return;
            }
            best = si;
            best_hit = hit;
            best_normal = n;
            best_depth = depth;
        };
        // a touching node stays on its segment while it can: tried first, the rest only if not
        if (touching) consider(slot.segment);
        if (best_align < 2)
            for (const std::int32_t si : search.candidates(static_cast<int>(j))) consider(si);
        NodeHit h;
        h.depth = best >= 0 ? best_depth : -1;
        h.normal = best_normal;
        if (start) start_slot(C, h, slot);
        const double delta = update_slot(h, slot);
        slot.segment = delta > 0 || slot.state == kTouching ? best : -1;
        if (!(delta > 0)) continue;
        const auto& seg = M.segments[static_cast<size_t>(best)];
        Vec3 v_master = Vec3::Zero();
        double m_eff = model.fe.mass[static_cast<size_t>(node)];
        for (int i = 0; i < 4; ++i)
            if (seg[static_cast<size_t>(i)] >= 0 && best_hit.w[static_cast<size_t>(i)] != 0) {
                v_master += best_hit.w[static_cast<size_t>(i)] * node_v(fe, seg[static_cast<size_t>(i)]);
                const double mi = model.fe.mass[static_cast<size_t>(seg[static_cast<size_t>(i)])];
                if (mi > 0) m_eff = m_eff > 0 ? std::min(m_eff, mi) : mi;
            }
        // the step bound and the friction cap where either side integrates: the slave node, or the
        // segment's free nodes (each under at most the whole spring: w_i <= 1)
        bool master_free = false;
        for (int i = 0; i < 4; ++i)
            if (seg[static_cast<size_t>(i)] >= 0 && best_hit.w[static_cast<size_t>(i)] != 0)
                master_free = master_free || !fe.prescribed[static_cast<size_t>(seg[static_cast<size_t>(i)])];
        const bool any_free = master_free || !fe.prescribed[static_cast<size_t>(node)];
        // each side's own element step bounds its own nodes; the penalty takes the stiffer side
        // that deforms (a prescribed or rigid master has no stiffness of its own to lend)
        const double dt_slave = node_element_step(model, fe, S, j), dt_seg = segment_step(model, fe, M, static_cast<size_t>(best));
        const double dt_e = master_free ? std::min(dt_slave, dt_seg) : dt_slave;
        Spring spring;
        const Vec3 F = node_force(model, C, C.characteristic, slot, delta, best_normal, v_node - v_master,
                                  std::abs(best_normal.dot(cs.fe_node_normal[j])),
                                  m_eff, dt_e, dt, penalty_step(cs, ci, dt), any_free, spring);
        if (spring.k + spring.c > 0) {
            const double m_b = bound_mass(m_eff, master_free && !fe.prescribed[static_cast<size_t>(node)]);
            if (!fe.prescribed[static_cast<size_t>(node)]) node_spring_add(cs, node, m_b, dt_slave, spring.k, spring.c);
            for (int i = 0; i < 4; ++i) {
                const std::int32_t mn = seg[static_cast<size_t>(i)];
                const double w = mn >= 0 ? best_hit.w[static_cast<size_t>(i)] : 0;
                if (w > 0 && !fe.prescribed[static_cast<size_t>(mn)]) node_spring_add(cs, mn, m_b, dt_seg, w * spring.k, w * spring.c);
            }
        }
        if (F.isZero(0)) continue;
        push_force(fe, cs, node, F);
        for (int i = 0; i < 4; ++i)
            if (seg[static_cast<size_t>(i)] >= 0 && best_hit.w[static_cast<size_t>(i)] != 0)
                push_force(fe, cs, seg[static_cast<size_t>(i)], -best_hit.w[static_cast<size_t>(i)] * F);
        resultant += F;
    }
}

// EDGE_TO_EDGE: an edge takes part where it is a convex, sharp edge of its solid: its two faces
// turn by more than kEdgeAngle (on a flat or gently curved surface node to segment covers it)
// and each face lies behind the other's plane. n: its outward bisector.
constexpr double kEdgeAngle = 15 * 3.14159265358979323846 / 180;

bool edge_wedge(const fe::FeState& fe, const FeSurface& F, size_t e, Vec3& n) {
    const auto& sg = F.edge_segments[e];
    const auto& g0 = F.segments[static_cast<size_t>(sg[0])];
    const auto& g1 = F.segments[static_cast<size_t>(sg[1])];
    const Vec3 a0 = segment_area_vector(fe, g0), a1 = segment_area_vector(fe, g1);
    const double l0 = a0.norm(), l1 = a1.norm();
    if (!(l0 > 0) || !(l1 > 0)) return false;
    const Vec3 n0 = a0 / l0, n1 = a1 / l1;
    if (n0.dot(n1) > std::cos(kEdgeAngle)) return false;
    auto centre = [&](const std::array<std::int32_t, 4>& g) {
        Vec3 c = Vec3::Zero();
        const int k = g[3] < 0 ? 3 : 4;
        for (int i = 0; i < k; ++i) c += node_x(fe, g[static_cast<size_t>(i)]);
        return Vec3(c / k);
    };
    if ((centre(g1) - centre(g0)).dot(n0) > 0) return false;   // concave: the faces enclose the outside
    n = (n0 + n1).normalized();
    return true;
}

// CONTACT.FE_FE EDGE_TO_EDGE at one cycle: every sharp slave edge against the sharp master edges
// its search found. Two edges cross where their lines' closest points P (slave) and Q (master)
// lie inside both (0 < s, t < 1); the push m is the edges' common normal d1 x d2, turned out of
// the master (along its edge's bisector), and the depth -(P - Q).m. A new contact only where the
// slave edge was in front at the previous cycle (relative to the master, as for nodes) and the
// two edges face each other; a touching edge stays on its master edge (5 % slack along both).
// The force, as a node's (its history in the edge's slot), goes to the slave edge's nodes with
// the weights (1 - s, s) and, opposite, to the master's with (1 - t, t): P - Q is parallel to m,
// so momentum and angular momentum are exchanged exactly (frictionless). In self contact each
// pair of edges is taken once. As the crossing slides along the edges it is handed on, not
// lost: a touching edge moves to a master edge next to its own once the crossing has left its
// own (5 % slack along the master edge), and a slave edge next to one that touched at the
// cycle's start takes a crossing at that master edge or one next to it; both without the
// in-front test (already deep, they would be dropped) and with the push's side kept.
void fe_fe_edge_forces(const Model& model, size_t ci, double dt, bool start, fe::FeState& fe, ContactState& cs) {
    const Contact& C = model.contacts[ci];
    const FeSurface& M = model.fe_surfaces[static_cast<size_t>(C.fe_master)];
    const FeSurface& S = model.fe_surfaces[static_cast<size_t>(C.fe_slave)];
    BucketSearch& search = cs.fe_edge_search[ci];
    if (search.slave_count() != static_cast<int>(S.edges.size()))
        throw std::logic_error("CONTACT.FE_FE \"" + C.name + "\": its edge search was not built (init_coupling needs the contact state)");
    double* mid = cs.fe_edge_mid.data();
    for (size_t e = 0; e < S.edges.size(); ++e) {
        const Vec3 c = 0.5 * (node_x(fe, S.edges[e][0]) + node_x(fe, S.edges[e][1]));
        for (int i = 0; i < 3; ++i) mid[3 * e + static_cast<size_t>(i)] = c[i];
    }
    search.update(fe.x.data(), mid);
    const double capture = 0.5 * search.segment_size();   // as a node's: half the master's edge length
    auto slot_of = [](const FeSurface& F, std::int32_t n) {
        return static_cast<size_t>(std::lower_bound(F.nodes.begin(), F.nodes.end(), n) - F.nodes.begin());
    };
    Vec3& resultant = cs.fe_resultant[ci];
    NodeSlot* slots = cs.fe_edge_slots.data() + cs.fe_edge_first[ci];
    std::int32_t* prev = cs.fe_edge_prev.data();
    Vec3* prev_side = cs.fe_edge_prev_guess.data();   // their push's side then (a slot updated earlier this cycle has lost it)
    for (size_t k = 0; k < S.edges.size(); ++k) {
        prev[k] = slots[k].state == kTouching ? slots[k].segment : -1;
        prev_side[k] = slots[k].guess;
    }
    auto next_to = [&M](std::int32_t e1, std::int32_t e2) {   // master edges sharing a node (or one edge)
        const auto& a = M.edges[static_cast<size_t>(e1)];
        const auto& b = M.edges[static_cast<size_t>(e2)];
        return a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1];
    };
    for (size_t k = 0; k < S.edges.size(); ++k) {
        NodeSlot& slot = slots[k];
        const std::int32_t a = S.edges[k][0], b = S.edges[k][1];
        const Vec3 p0 = node_x(fe, a), p1 = node_x(fe, b);
        Vec3 ns;
        const bool sharp = edge_wedge(fe, S, k, ns);
        const bool touching = slot.state == kTouching && slot.segment >= 0;
        int best = -1;
        EdgeHit best_hit;
        Vec3 best_m = Vec3::Zero();
        double best_depth = 0;
        // where a crossing is handed on from (the side its push keeps), null: none
        auto handed = [&](std::int32_t me) -> const Vec3* {
            if (touching) return next_to(me, slot.segment) ? &slot.guess : nullptr;
            for (std::int32_t i = S.edge_first[k]; i < S.edge_first[k + 1]; ++i) {
                const auto k2 = static_cast<size_t>(S.edge_neighbours[static_cast<size_t>(i)]);
                if (prev[k2] >= 0 && next_to(me, prev[k2]) && !prev_side[k2].isZero(0)) return &prev_side[k2];
            }
            return nullptr;
        };
        auto consider = [&](std::int32_t me) {
            const auto e = static_cast<size_t>(me);
            const std::int32_t c = M.edges[e][0], d = M.edges[e][1];
            if (c == a || c == b || d == a || d == b) return;   // neighbours (and itself)
            if (C.self && me < static_cast<std::int32_t>(k)) return;   // each pair once
            const bool own = touching && me == slot.segment;
            const Vec3 q0 = node_x(fe, c), q1 = node_x(fe, d);
            const EdgeHit h = edge_edge(p0, p1, q0, q1);
            const double slack = own ? 0.05 : 0.0;   // along the master edge (the slave's neighbour takes over at its node)
            if (h.parallel || !(h.s >= 0 && h.s <= 1 && h.t > -slack && h.t < 1 + slack)) return;
            Vec3 nm;
            if (!edge_wedge(fe, M, e, nm)) return;
            const Vec3* side = handed(me);
            Vec3 m = (p1 - p0).cross(q1 - q0).normalized();
            if (side ? m.dot(*side) < 0 : m.dot(nm) < 0) m = -m;
            if (!side && !(m.dot(nm) > 0 && m.dot(ns) < 0)) return;   // the edges face each other
            const double gap = (h.P - h.Q).dot(m), depth = -gap;
            if (!(depth > 0) || depth > capture) return;
            if (!side && !start) {   // it crossed in this cycle: in front of the master edge before
                const Vec3 vP = (1 - h.s) * node_v(fe, a) + h.s * node_v(fe, b), vQ = (1 - h.t) * node_v(fe, c) + h.t * node_v(fe, d);
                if (gap - dt * (vP - vQ).dot(m) < 0) return;
            }
            if (best >= 0 && !own && depth >= best_depth) return;
            best = me;
            best_hit = h;
            best_m = m;
            best_depth = depth;
        };
        if (sharp) {
            if (touching) consider(slot.segment);
            if (best < 0)
                for (const std::int32_t me : search.candidates(static_cast<int>(k))) consider(me);
        }
        NodeHit hit;
        hit.depth = best >= 0 ? best_depth : -1;
        hit.normal = best_m;
        if (start) start_slot(C, hit, slot);
        const double delta = update_slot(hit, slot);
        slot.segment = delta > 0 || slot.state == kTouching ? best : -1;
        if (!(delta > 0)) continue;
        const auto e = static_cast<size_t>(best);
        const std::int32_t nodes[4] = {a, b, M.edges[e][0], M.edges[e][1]};
        const double s = best_hit.s, t = best_hit.t;
        const double w[4] = {1 - s, s, -(1 - t), -t};   // the force's shares (the master's opposite)
        Vec3 v_rel = Vec3::Zero();
        double m_eff = 0;
        bool free_side[2] = {false, false};   // slave, master
        for (int i = 0; i < 4; ++i) {
            const auto n = static_cast<size_t>(nodes[i]);
            v_rel += w[i] * node_v(fe, nodes[i]);
            const double mi = model.fe.mass[n];
            if (mi > 0) m_eff = m_eff > 0 ? std::min(m_eff, mi) : mi;
            free_side[i / 2] = free_side[i / 2] || !fe.prescribed[n];
        }
        const bool any_free = free_side[0] || free_side[1];
        // each edge's own faces bound its own nodes; the penalty takes the stiffer side that moves
        double dt_side[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
        for (const std::int32_t sg : S.edge_segments[k]) dt_side[0] = std::min(dt_side[0], segment_step(model, fe, S, static_cast<size_t>(sg)));
        for (const std::int32_t sg : M.edge_segments[e]) dt_side[1] = std::min(dt_side[1], segment_step(model, fe, M, static_cast<size_t>(sg)));
        const double dt_e = std::min(free_side[0] ? dt_side[0] : std::numeric_limits<double>::infinity(),
                                     free_side[1] ? dt_side[1] : std::numeric_limits<double>::infinity());
        const double area = std::abs(best_m.dot((1 - s) * cs.fe_node_normal[slot_of(S, a)] + s * cs.fe_node_normal[slot_of(S, b)]));
        Spring spring;
        const Vec3 F = node_force(model, C, C.characteristic, slot, delta, best_m, v_rel, area, m_eff, dt_e, dt,
                                  penalty_step(cs, ci, dt), any_free, spring);
        if (spring.k + spring.c > 0) {
            const double m_b = bound_mass(m_eff, free_side[0] && free_side[1]);
            for (int i = 0; i < 4; ++i)
                if (!fe.prescribed[static_cast<size_t>(nodes[i])])
                    node_spring_add(cs, nodes[i], m_b, dt_side[i / 2], std::abs(w[i]) * spring.k, std::abs(w[i]) * spring.c);
        }
        if (F.isZero(0)) continue;
        for (int i = 0; i < 4; ++i) push_force(fe, cs, nodes[i], w[i] * F);
        resultant += F;
    }
}

// The FE_FE search's parameters: the automatic ones, the capture depth and the cell widened by
// the contact's thickness (a node is seen before it reaches the shells' faces, else a thick
// shell would be met already penetrated and passed through).
SearchParams widened_search(const FeSurface& S, const FeSurface& M) {
    SearchParams p;
    p.reach = *std::max_element(S.half_thickness.begin(), S.half_thickness.end()) +
              (M.segment_half_thickness.empty() ? 0.0
                                                : *std::max_element(M.segment_half_thickness.begin(), M.segment_half_thickness.end()));
    return p;
}

}  // namespace

// The force of this cycle solves E = E' + F dd / 2, E' = E_prev + F_prev dd / 2 (the trapezoidal
// rule, as the cycle's work sums), with F = sqrt(2 k E): F^2 - k dd F - 2 k E' = 0. With k
// constant it is F = k delta exactly (the discriminant is k^2 (dd + 2 delta_prev)^2). Where
// E' < 0 the spring has nothing left: F = 0, after one cycle's overdraw by the trapezoidal rule
// of at most k' dd^2 / 8 (k' the stiffness F_prev had).
double penalty_force(PenaltyHistory& p, double k, double delta) {
    const double d = std::max(delta, 0.0), dd = d - p.delta;
    const double e = p.energy + 0.5 * p.force * dd;
    const double disc = k * k * dd * dd + 8 * k * e;
    const double f_energy = disc > 0 ? std::max(0.0, 0.5 * (k * dd + std::sqrt(disc))) : 0.0;
    p.force = std::min(k * d, f_energy);
    p.energy = std::max(e + 0.5 * p.force * dd, 0.0);
    p.delta = d;
    return p.force;
}

void init_fe_contact_steps(const Model& model, const fe::FeState& fe, ContactState& cs) {
    const size_t models = fe.ranges.size();
    const double inf = std::numeric_limits<double>::infinity();
    cs.fe_dt_initial.assign(models, inf);
    cs.fe_dt_last.assign(models, inf);
    cs.fe_dt_now.assign(models, inf);
    for (size_t ci = 0; ci < model.contacts.size(); ++ci) {
        const Contact& C = model.contacts[ci];
        if (C.kind == ContactKind::MbMb) continue;
        const FeSurface& S = model.fe_surfaces[static_cast<size_t>(C.fe_slave)];
        // FE_FE: the master's lightest free node joins each slave node's mass, and the shortest
        // step of the master's segments that move its penalty (the force uses the smaller of the
        // two sides'); the slave node's own oscillation is bounded by its own elements' step
        double m_master = std::numeric_limits<double>::infinity(), dt_master = m_master;
        if (C.kind == ContactKind::FeFe) {
            const FeSurface& M = model.fe_surfaces[static_cast<size_t>(C.fe_master)];
            for (const std::int32_t n : M.nodes)
                if (model.fe.mass[static_cast<size_t>(n)] > 0 && !fe.prescribed[static_cast<size_t>(n)])
                    m_master = std::min(m_master, model.fe.mass[static_cast<size_t>(n)]);
            for (size_t si = 0; si < M.segments.size(); ++si) {
                bool free = false;
                for (const std::int32_t n : M.segments[si])
                    if (n >= 0) free = free || !fe.prescribed[static_cast<size_t>(n)];
                if (free) dt_master = std::min(dt_master, segment_step(model, fe, M, si));
            }
            // The search, built once here (the time loop allocates nothing). Its capture depth
            // takes the contact's thickness too: a node is seen before it reaches the shells'
            // faces, else a thick shell would be met already penetrated and passed through.
            SurfaceMesh mesh;
            mesh.segments = M.segments;
            mesh.nodes = M.nodes;
            BucketSearch& search = cs.fe_search[ci];
            search.init(mesh, S.nodes, C.self, widened_search(S, M), fe.x.data());
            if (C.edge_to_edge) {
                // the master's edges as segments (a, b, b), the slave's edges by their midpoints,
                // the capture reaching half the longest slave edge further
                SurfaceMesh edges;
                for (const auto& ed : M.edges) edges.segments.push_back({ed[0], ed[1], ed[1], -1});
                std::vector<std::int32_t> ids(S.edges.size());
                double half = 0;
                for (size_t e = 0; e < S.edges.size(); ++e) {
                    ids[e] = static_cast<std::int32_t>(e);
                    const Vec3 pa = node_x(fe, S.edges[e][0]), pb = node_x(fe, S.edges[e][1]);
                    half = std::max(half, 0.5 * (pb - pa).norm());
                    for (int i = 0; i < 3; ++i) cs.fe_edge_mid[3 * e + static_cast<size_t>(i)] = 0.5 * (pa[i] + pb[i]);
                }
                BucketSearch& es = cs.fe_edge_search[ci];
                SearchParams p;
                p.reach = half;
                es.init(edges, ids, false, p, fe.x.data(), cs.fe_edge_mid.data());
            }
        }
        const std::vector<ContactPair> own{ContactPair{-1, -1, C.characteristic}};
        const std::vector<ContactPair>& pairs = C.kind == ContactKind::FeFe ? own : C.pairs;
        double& bound = cs.fe_dt_initial[static_cast<size_t>(S.fe_model)];
        for (const ContactPair& pair : pairs)
            for (size_t j = 0; j < S.nodes.size(); ++j) {
                const auto n = static_cast<size_t>(S.nodes[j]);
                const double m = std::min(model.fe.mass[n], m_master), dt_own = node_element_step(model, fe, S, j);
                if (fe.prescribed[n] || !(m > 0)) continue;                                   // it does not integrate
                if (pair.characteristic < 0 && !std::isfinite(std::min(dt_own, dt_master))) continue;   // no penalty
                double k, c;
                node_spring(model, C, pair.characteristic, S.area[j], m, std::min(dt_own, dt_master), 0.0, 0.0, k, c);
                // the slave node on its own elements, and the free master nodes on theirs under the same spring
                const double m_b = bound_mass(m, std::isfinite(dt_master));
                bound = std::min(bound, node_step(m_b, dt_own, k, c));
                if (std::isfinite(dt_master)) bound = std::min(bound, node_step(m_b, dt_master, k, c));
            }
    }
}

double fe_contact_step(const ContactState& cs, int m) {
    const auto i = static_cast<size_t>(m);
    if (i >= cs.fe_dt_initial.size()) return std::numeric_limits<double>::infinity();
    return std::min(cs.fe_dt_initial[i], cs.fe_dt_last[i]);
}

bool has_fe_contacts(const Model& model) {
    return std::any_of(model.contacts.begin(), model.contacts.end(),
                       [](const Contact& c) { return c.kind != ContactKind::MbMb; });
}

void init_fe_contacts(const Model& model, ContactState& cs) {
    const size_t nc = model.contacts.size();
    cs.fe_first.assign(nc + 1, 0);
    size_t nodes_max = 0, surface_max = 0;
    for (size_t c = 0; c < nc; ++c) {
        const Contact& C = model.contacts[c];
        int n = 0;
        const size_t nodes = C.fe_slave >= 0 ? model.fe_surfaces[static_cast<size_t>(C.fe_slave)].nodes.size() : 0;
        surface_max = std::max(surface_max, nodes);
        if (C.kind == ContactKind::MbFe) {
            n = static_cast<int>(C.pairs.size() * nodes);
            nodes_max += C.pairs.size() * nodes;
        } else if (C.kind == ContactKind::FeFe) {
            n = static_cast<int>(nodes);
            nodes_max += 5 * nodes;   // the node and its segment's four
        }
        cs.fe_first[c + 1] = cs.fe_first[c] + n;
    }
    cs.fe_slots.assign(static_cast<size_t>(cs.fe_first[nc]), NodeSlot{});
    cs.fe_edge_first.assign(nc + 1, 0);
    size_t edges_max = 0;
    for (size_t c = 0; c < nc; ++c) {
        const Contact& C = model.contacts[c];
        const size_t ne = C.edge_to_edge ? model.fe_surfaces[static_cast<size_t>(C.fe_slave)].edges.size() : 0;
        cs.fe_edge_first[c + 1] = cs.fe_edge_first[c] + static_cast<int>(ne);
        nodes_max += 4 * ne;   // an edge pair's four nodes
        edges_max = std::max(edges_max, ne);
    }
    cs.fe_edge_slots.assign(static_cast<size_t>(cs.fe_edge_first[nc]), NodeSlot{});
    cs.fe_edge_search.assign(nc, BucketSearch{});
    cs.fe_edge_mid.assign(3 * edges_max, 0.0);
    cs.fe_edge_prev.assign(edges_max, -1);
    cs.fe_edge_prev_guess.assign(edges_max, Vec3::Zero());
    cs.fe_contact_started.assign(nc, 0);
    cs.fe_search.assign(nc, BucketSearch{});
    cs.fe_node_normal.assign(surface_max, Vec3::Zero());
    const size_t fe_nodes = model.fe.node_ids.size();
    for (auto* v : {&cs.fe_node_k, &cs.fe_node_c, &cs.fe_node_dt, &cs.fe_node_m}) v->assign(fe_nodes, 0.0);
    cs.fe_touched.clear();
    cs.fe_touched.reserve(fe_nodes);
    cs.fe_resultant.assign(nc, Vec3::Zero());
    // at most one force per slot and cycle: reserved once, no allocation in the cycles
    cs.fe_forced_node.clear();
    cs.fe_forced.clear();
    cs.fe_forced_free.clear();
    cs.fe_forced_v.clear();
    cs.fe_forced_v.reserve(nodes_max);
    cs.fe_forced_node.reserve(nodes_max);
    cs.fe_forced.reserve(nodes_max);
    cs.fe_forced_free.reserve(nodes_max);
    const size_t nb = model.bodies.size();
    for (auto* v : {&cs.fe_impulse, &cs.fe_angular_impulse, &cs.fe_force, &cs.fe_torque}) v->assign(nb, Vec3::Zero());
    cs.fe_work = cs.fe_work_free = 0;
}

void fe_contact_forces(const Model& model, const BodyPath& path, double s, double dt, fe::FeState& fe,
                       ContactState& cs, std::span<const int> models) {
    cs.fe_forced_node.clear();
    cs.fe_forced.clear();
    cs.fe_forced_free.clear();
    cs.fe_forced_v.clear();
    for (size_t ci = 0; ci < model.contacts.size(); ++ci) {
        const Contact& C = model.contacts[ci];
        if (C.kind == ContactKind::MbMb) continue;
        const FeSurface& S = model.fe_surfaces[static_cast<size_t>(C.fe_slave)];
        if (!models.empty() && std::find(models.begin(), models.end(), S.fe_model) == models.end()) continue;
        Vec3& resultant = cs.fe_resultant[ci];
        resultant.setZero();
        const bool start = !cs.fe_contact_started[ci];   // INITIAL_TYPE at the contact's first evaluation
        cs.fe_contact_started[ci] = 1;
        if (C.kind == ContactKind::FeFe) {
            fe_fe_forces(model, ci, dt, start, fe, cs);
            if (C.edge_to_edge) fe_fe_edge_forces(model, ci, dt, start, fe, cs);
            continue;
        }
        const size_t nn = S.nodes.size();
        // the nodes' pressed areas, for STRESS characteristics only (FORCE and the penalty act per node)
        const bool stress = std::any_of(C.pairs.begin(), C.pairs.end(), [&](const ContactPair& p) {
            return p.characteristic >= 0 && model.characteristics[static_cast<size_t>(p.characteristic)].stress;
        });
        if (stress) node_area_vectors(fe, S, cs);
        for (size_t k = 0; k < C.pairs.size(); ++k) {
            const ContactPair& pair = C.pairs[k];
            const Placed M = place_at(model, &path, nullptr, model.surfaces[static_cast<size_t>(pair.master)], s);
            NodeSlot* slots = cs.fe_slots.data() + cs.fe_first[ci] + k * nn;
            for (size_t j = 0; j < nn; ++j) {
                const std::int32_t node = S.nodes[j];
                const Vec3 x = node_x(fe, node);
                NodeSlot& slot = slots[j];
                const NodeHit h = node_hit(M, x, S.half_thickness[j], slot.guess);
                if (start) start_slot(C, h, slot);
                const double delta = update_slot(h, slot);
                if (!(delta > 0)) continue;
                const Vec3 v_rel = node_v(fe, node) - (M.vel + M.omega.cross(h.point - M.pos));
                const auto n = static_cast<size_t>(node);
                const bool free = !fe.prescribed[n];
                Spring spring;
                const double mass = model.fe.mass[n], dt_e = node_element_step(model, fe, S, j);
                const Vec3 F = node_force(model, C, pair.characteristic, slot, delta, h.normal, v_rel,
                                          std::abs(h.normal.dot(cs.fe_node_normal[j])), mass, dt_e,
                                          dt, penalty_step(cs, ci, dt), free, spring);
                if (free && spring.k + spring.c > 0) node_spring_add(cs, node, mass, dt_e, spring.k, spring.c);
                if (F.isZero(0)) continue;
                push_force(fe, cs, node, F);
                resultant += F;
                if (M.body >= 0) {   // the reaction, at the node: collinear with the node's force
                    const auto b = static_cast<size_t>(M.body);
                    cs.fe_impulse[b] -= dt * F;
                    cs.fe_angular_impulse[b] -= dt * (x - M.com).cross(F);
                }
            }
        }
    }
    // the step bound of every node touched this cycle, its springs summed
    for (const std::int32_t node : cs.fe_touched) {
        const auto n = static_cast<size_t>(node);
        double& bound = cs.fe_dt_now[static_cast<size_t>(model.fe.node_model[n])];
        bound = std::min(bound, node_step(cs.fe_node_m[n], cs.fe_node_dt[n], cs.fe_node_k[n], cs.fe_node_c[n]));
        cs.fe_node_k[n] = cs.fe_node_c[n] = cs.fe_node_dt[n] = cs.fe_node_m[n] = 0;
    }
    cs.fe_touched.clear();
}

void fe_contact_work(const fe::FeState& fe, ContactState& cs, double dt) {
    for (size_t i = 0; i < cs.fe_forced_node.size(); ++i) {
        // fe::step's quadrature of f_ext's work: the step's mean velocity
        const double w = 0.5 * dt * cs.fe_forced[i].dot(node_v(fe, cs.fe_forced_node[i]) + cs.fe_forced_v[i]);
        cs.fe_work += w;
        if (cs.fe_forced_free[i]) cs.fe_work_free += w;
    }
}

void fe_contact_reactions(ContactState& cs, double h) {
    cs.fe_dt_last.swap(cs.fe_dt_now);
    std::fill(cs.fe_dt_now.begin(), cs.fe_dt_now.end(), std::numeric_limits<double>::infinity());
    for (size_t b = 0; b < cs.fe_force.size(); ++b) {
        cs.fe_force[b] = cs.fe_impulse[b] / h;
        cs.fe_torque[b] = cs.fe_angular_impulse[b] / h;
        cs.fe_impulse[b].setZero();
        cs.fe_angular_impulse[b].setZero();
    }
}

namespace {
const char* initial_name(InitialPenetration i) {
    return i == InitialPenetration::Ignore ? "IGNORE" : i == InitialPenetration::Remove ? "REMOVE" : "NONE";
}
}  // namespace

// `check`: a node this close to a surface (a mesh laid on a seat, two faces meant to coincide)
// starts on it, not into it: the depth is the coordinates' round-off.
constexpr double kTouchingDepth = 1e-9;   // m

std::string fe_contact_summary(const Model& model) {
    std::ostringstream o;
    mb::MbState st;
    bool have_state = false;
    for (const Contact& C : model.contacts) {
        if (C.kind == ContactKind::FeFe) {
            const FeSurface& M = model.fe_surfaces[static_cast<size_t>(C.fe_master)];
            const FeSurface& S = model.fe_surfaces[static_cast<size_t>(C.fe_slave)];
            o << "  " << C.name << " (CONTACT.FE_FE" << (C.self ? ", self contact" : "")
              << (C.edge_to_edge ? ", edge to edge: " + std::to_string(S.edges.size()) + " slave edge(s)" : std::string()) << "): " << S.nodes.size()
              << " node(s) of GROUP_FE \"" << S.name << "\" against " << M.segments.size() << " segment(s) of \"" << M.name
              << "\", " << (C.characteristic >= 0 ? model.characteristics[static_cast<size_t>(C.characteristic)].name
                                                   : std::string("penalty from the elements"))
              << ", INITIAL_TYPE " << initial_name(C.initial);
            // the slave nodes that start inside a master segment, chosen as the first evaluation
            // chooses (fe_fe_forces): the least deep segment the node lies inside and faces, within
            // the run's capture depth (a solid's face: behind it; a shell: within the thicknesses)
            const double* x0 = model.fe.x0.data();
            SurfaceMesh mesh;
            mesh.segments = M.segments;
            BucketSearch search;
            search.init(mesh, S.nodes, C.self, widened_search(S, M), x0);
            const double capture = search.params().depth;
            std::vector<Vec3> normal(S.nodes.size());
            node_area_vectors(x0, S, normal);
            int count = 0, touching = 0;
            double deepest = 0;
            for (size_t j = 0; j < S.nodes.size(); ++j) {
                const auto n = static_cast<size_t>(S.nodes[j]);
                const Vec3 x(x0[3 * n], x0[3 * n + 1], x0[3 * n + 2]);
                double depth = std::numeric_limits<double>::infinity();
                for (const std::int32_t si : search.candidates(static_cast<int>(j))) {
                    const SegmentHit hit = node_segment(x0, M.segments[static_cast<size_t>(si)], x);
                    if (!hit.inside) continue;
                    const double t = M.segment_half_thickness[static_cast<size_t>(si)], r = S.half_thickness[j] + t;
                    const bool back = t > 0 && hit.gap < 0;
                    const Vec3 push = back ? Vec3(-hit.normal) : hit.normal;
                    const double d = r - (back ? -hit.gap : hit.gap);
                    if (!(d > 0) || d > capture + r) continue;
                    if (!(S.half_thickness[j] > 0) && !normal[j].isZero(0) && !(normal[j].dot(push) < 0)) continue;   // faces it
                    depth = std::min(depth, d);
                }
                if (std::isfinite(depth) && depth < kTouchingDepth) ++touching;
                else if (std::isfinite(depth)) ++count, deepest = std::max(deepest, depth);
            }
            if (count > 0) {
                char b[160];
                std::snprintf(b, sizeof b, "; %d node(s) start penetrating, the deepest by %.4g m%s", count, deepest,
                              C.self && C.initial == InitialPenetration::None ? " (self contact: left alone until they separate)" : "");
                o << b;
            }
            if (touching > 0) o << "; " << touching << " node(s) start on it (touching, to round-off)";
            o << "\n";
            continue;
        }
        if (C.kind != ContactKind::MbFe) continue;
        if (!have_state) {
            mb::init(model, st);
            have_state = true;
        }
        const FeSurface& S = model.fe_surfaces[static_cast<size_t>(C.fe_slave)];
        o << "  " << C.name << " (CONTACT.MB_FE): " << S.nodes.size() << " node(s) of GROUP_FE \"" << S.name << "\" ("
          << S.segments.size() << " segment(s)) against " << C.pairs.size() << " surface(s)";
        if (C.friction_function >= 0) o << ", friction FRIC_FUNC";
        else if (C.friction > 0) o << ", friction " << C.friction;
        o << ", INITIAL_TYPE " << initial_name(C.initial) << "\n";
        for (const ContactPair& p : C.pairs) {
            const Surface& M = model.surfaces[static_cast<size_t>(p.master)];
            const Placed P = place_at(model, nullptr, &st, M, 0);
            int count = 0, touching = 0;
            double deepest = 0;
            for (size_t j = 0; j < S.nodes.size(); ++j) {
                const Vec3 x(model.fe.x0[3 * static_cast<size_t>(S.nodes[j])], model.fe.x0[3 * static_cast<size_t>(S.nodes[j]) + 1],
                             model.fe.x0[3 * static_cast<size_t>(S.nodes[j]) + 2]);
                const NodeHit h = node_hit(P, x, S.half_thickness[j], Vec3::Zero());
                if (!(h.depth > 0 && h.inside)) continue;
                if (h.depth < kTouchingDepth) {
                    ++touching;
                    continue;
                }
                ++count;
                deepest = std::max(deepest, h.depth);
            }
            o << "    " << M.name << " (master), "
              << (p.characteristic >= 0 ? model.characteristics[static_cast<size_t>(p.characteristic)].name
                                        : std::string("penalty from the slave's material"));
            if (count > 0) {
                char b[128];
                std::snprintf(b, sizeof b, "; %d node(s) start penetrating, the deepest by %.4g m", count, deepest);
                o << b;
            }
            if (touching > 0) o << "; " << touching << " node(s) start on it (touching, to round-off)";
            o << "\n";
        }
    }
    return o.str();
}

}  // namespace occ::solver::contact
