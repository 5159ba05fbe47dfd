#include "solver/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <sstream>
#include <utility>
#include "solver/contact/contact_fe.hpp"
#include "solver/mb/multibody.hpp"

namespace occ::solver {

namespace {

Vec3 node_target(const Model& model, const mb::MbState& mb, int body, const Vec3& local) {
    (void)model;
    if (body < 0) return local;
    const auto b = static_cast<std::size_t>(body);
    return mb.body_pos[b] + mb.body_rot[b] * local;
}

// CONTROL_FE_MODEL INITIAL_MOTION=BODY: the free nodes (and free rigid elements) of each FE
// model start with the rigid motion of the body that carries it, v + omega x r, so that a part
// on a moving sled starts moving with it and is not struck by its own supports. The supported
// nodes get their velocities from the bodies at every step (set_support_motion).
void start_with_carrying_bodies(const Model& model, const mb::MbState& mb, fe::FeState& fe) {
    const fe::FeModel& F = model.fe;
    if (F.models.empty()) return;
    auto carrier = [&](int fe_model) { return F.models[static_cast<std::size_t>(fe_model)].initial_motion_body; };
    auto velocity_at = [&](int body, const Vec3& x) {
        const auto b = static_cast<std::size_t>(body);
        return Vec3(mb.body_vel[b] + mb.body_omega[b].cross(x - mb.body_pos[b]));
    };
    for (std::size_t n = 0; n < F.node_ids.size(); ++n) {
        const int body = carrier(F.node_model[n]);
        if (body < 0 || fe.prescribed[n] || (!F.node_rigid.empty() && F.node_rigid[n] >= 0)) continue;
        const Vec3 v = velocity_at(body, Vec3(fe.x[3 * n], fe.x[3 * n + 1], fe.x[3 * n + 2]));
        for (int k = 0; k < 3; ++k) fe.v[3 * n + k] = v[k];
        if (!fe.omega.empty())
            for (int k = 0; k < 3; ++k) fe.omega[3 * n + k] = mb.body_omega[static_cast<std::size_t>(body)][k];
    }
    for (std::size_t r = 0; r < F.rigid_elements.size(); ++r) {
        const fe::RigidElement& re = F.rigid_elements[r];
        const int body = carrier(re.fe_model);
        if (!re.free || body < 0) continue;
        fe::set_rigid_velocity(F, fe, static_cast<int>(r), velocity_at(body, fe.rigid_c[r]),
                               mb.body_omega[static_cast<std::size_t>(body)]);
    }
}

void system_gravity(const Model& model, double t, Coupling& c) {
    for (std::size_t m = 0; m < model.fe.models.size(); ++m) {
        c.system_gravity[m].setZero();
        const int sys = model.fe.models[m].system;
        for (const SystemAcceleration& a : model.accelerations) {
            if (std::find(a.systems.begin(), a.systems.end(), sys) == a.systems.end()) continue;
            for (int k = 0; k < 3; ++k)
                if (a.function[static_cast<std::size_t>(k)] >= 0)
                    c.system_gravity[m][k] += model.functions[static_cast<std::size_t>(a.function[static_cast<std::size_t>(k)])](t);
        }
    }
}

// The nodes of FE model m (all for m < 0).
std::pair<std::size_t, std::size_t> node_range(const Model& model, const fe::FeState& fe, int m) {
    if (m < 0) return {0, model.fe.node_ids.size()};
    const fe::FeModelRange& r = fe.ranges[static_cast<std::size_t>(m)];
    return {static_cast<std::size_t>(r.node_begin), static_cast<std::size_t>(r.node_end)};
}

// Adds f_ext - f_int (and the moments) of the prescribed nodes of FE model m (all: m < 0)
// to the coupling's sums.
void fe_accumulate_reactions(const Model& model, const fe::FeState& fe, Coupling& c, int m) {
    const auto [n0, n] = node_range(model, fe, m);
    for (std::size_t i = n0; i < n; ++i) {
        if (!fe.prescribed[i]) continue;
        for (int k = 0; k < 3; ++k) c.reaction_sum[3 * i + k] += fe.f_ext[3 * i + k] - fe.f_int[3 * i + k];
        if (!c.moment_sum.empty())
            for (int k = 0; k < 3; ++k) c.moment_sum[3 * i + k] += fe.moment_ext[3 * i + k] - fe.moment_int[3 * i + k];
    }
    if (m >= 0)
        ++c.cycles_summed[static_cast<std::size_t>(m)];
    else
        for (int& k : c.cycles_summed) ++k;
}

// The MB_FE contacts of a cycle: the run's contact state and the bodies' path over the step.
struct CycleContacts {
    contact::ContactState* state = nullptr;
    const contact::BodyPath* path = nullptr;
    double s = 0;   // the cycle's start as a fraction of the multibody step
};

// One FE cycle of length dt of the FE models `models` together (empty: all, as one): gravity
// at the cycle's start time, the contact forces, the reactions accumulated, the steps.
void fe_cycle(const Model& model, fe::FeState& fe, Coupling& c, double dt, std::span<const int> models,
              const CycleContacts& contacts = {}) {
    const fe::FeModel& F = model.fe;
    system_gravity(model, fe.time, c);
    static const int kAll[1] = {-1};
    const std::span<const int> each = models.empty() ? std::span<const int>(kAll) : models;
    for (const int m : each) {
        const auto [n0, n] = node_range(model, fe, m);
        for (std::size_t i = n0; i < n; ++i) {
            if (fe.prescribed[i]) {
                if (contacts.state) std::fill_n(fe.f_ext.begin() + static_cast<std::ptrdiff_t>(3 * i), 3, 0.0);   // contact may load it
                continue;
            }
            const Vec3& g = c.system_gravity[static_cast<std::size_t>(F.node_model[i])];
            for (int k = 0; k < 3; ++k) fe.f_ext[3 * i + k] = F.mass[i] * g[k];
        }
    }
    if (contacts.state) contact::fe_contact_forces(model, *contacts.path, contacts.s, dt, fe, *contacts.state, models);
    // The reactions are those of the internal forces this cycle's velocity update uses (the
    // forces at the cycle's start): the free nodes receive exactly the opposite impulse.
    const double t = fe.time;
    for (const int m : each) {
        fe_accumulate_reactions(model, fe, c, m);
        fe.time = t;   // each model of the group steps t -> t + dt
        fe::step(F, model.functions, fe, dt, m);
    }
    if (contacts.state) contact::fe_contact_work(fe, *contacts.state, dt);
}

// An FE model's own step (FeModelInfo::own_step; infinite: nothing deformable).
double own_step(const fe::FeModelInfo* info, double dt_stable) { return info ? info->own_step(dt_stable) : dt_stable; }

// Cycles per multibody step of length h for an own step `step`.
int cycles_for(double h, double step) {
    if (!(step > 0) || !std::isfinite(step)) return 1;   // nothing deformable: one cycle
    return std::max(1, static_cast<int>(std::ceil(h / step * (1 - 1e-12))));
}

// FE model m's stable step: its elements' and its contacts' (contact_fe.hpp).
double stable_step(const fe::FeState& fe, const contact::ContactState* contacts, std::size_t m) {
    const double dt = fe.ranges[m].dt_stable;
    return contacts ? std::min(dt, contact::fe_contact_step(*contacts, static_cast<int>(m))) : dt;
}

// Each FE contact's penalty is made for a step that does not change through the run
// (contact_fe.hpp kPenaltyScale), the one its slave's group of FE models (one step: FE_FE joins
// them) is made for: a model with MAX_STEP contributes its own step at t = 0 (REDUCTION_FACTOR x
// Courant, at most MAX_STEP), which the multibody step does not change; one without, the cycle
// the group starts with, h / cycles (with one cycle per multibody step the penalty then stiffens
// as h shrinks: docs/dotsid.md 10.3); a model with nothing deformable and no MAX_STEP (a NULL
// plate's face) none. Every cycle the group runs is at most that step, so the penalty is never
// stiffer than the cycle allows (a CONSTANT step's cycles only grow; a VARIABLE one's follow the
// stable step, which counts the contact springs). The pre-stressed start runs at most that
// step (settle).
void set_penalty_steps(const Model& model, const Coupling& c, double h, contact::ContactState& cs) {
    cs.fe_penalty_dt.assign(model.contacts.size(), 0.0);
    for (std::size_t ci = 0; ci < model.contacts.size(); ++ci) {
        const Contact& C = model.contacts[ci];
        if (C.fe_slave < 0) continue;
        const int slave = model.fe_surfaces[static_cast<std::size_t>(C.fe_slave)].fe_model;
        double dt = std::numeric_limits<double>::infinity();
        for (const std::vector<int>& group : c.groups) {
            if (std::find(group.begin(), group.end(), slave) == group.end()) continue;
            int cycles = 1;
            for (const int gm : group) cycles = std::max(cycles, c.model_cycles[static_cast<std::size_t>(gm)]);
            for (const int gm : group) {
                const auto m = static_cast<std::size_t>(gm);
                const bool capped = !model.fe.models.empty() && model.fe.models[m].max_step > 0;
                if (capped) dt = std::min(dt, c.model_fe_step[m]);
                else if (std::isfinite(c.model_fe_step[m])) dt = std::min(dt, h / cycles);
            }
        }
        cs.fe_penalty_dt[ci] = std::isfinite(dt) ? dt : h;
    }
}

}  // namespace

std::string coupling_summary(const Model& model) {
    if (model.fe.empty()) return "";
    mb::MbState mb;
    mb::init(model, mb);
    mb::RestraintState rs;
    mb::init_restraints(model, mb, rs);
    contact::ContactState cs;
    contact::init_contacts(model, mb, rs, cs);
    fe::FeState fe;
    fe::init(model.fe, model.functions, fe);
    fe.time = model.control.time_start;
    Coupling c;
    init_coupling(model, mb, fe, c, model.control.time_step, &cs);
    std::ostringstream o;
    o.precision(4);
    o << "\nFE cycles per multibody step of " << model.control.time_step << " s, as the run starts (contact springs included):\n";
    for (const std::vector<int>& group : c.groups) {
        int most = 1;
        for (const int m : group) most = std::max(most, c.model_cycles[static_cast<std::size_t>(m)]);
        o << "  " << (group.size() > 1 ? "FE models" : "FE model");
        for (std::size_t i = 0; i < group.size(); ++i)
            o << (i == 0 ? " " : i + 1 == group.size() ? " and " : ", ") << model.fe.models[static_cast<std::size_t>(group[i])].name;
        o << ": " << most << (group.size() > 1 ? " (one step: CONTACT.FE_FE joins them)" : "") << ";";
        for (const int m : group) {
            const auto i = static_cast<std::size_t>(m);
            const double contact = contact::fe_contact_step(cs, m);
            o << " " << model.fe.models[i].name << " elements " << fe.ranges[i].dt_stable << " s";
            if (std::isfinite(contact)) o << ", contacts " << contact << " s";
            if (model.fe.models[i].max_step > 0) o << ", MAX_STEP " << model.fe.models[i].max_step << " s";
        }
        o << "\n";
    }
    bool any = false;
    for (std::size_t ci = 0; ci < model.contacts.size(); ++ci) {
        if (model.contacts[ci].fe_slave < 0) continue;
        if (!any) o << "FE contacts: the penalty where no characteristic applies is made for a step of (MAX_STEP makes it independent of the multibody step):\n";
        any = true;
        o << "  " << model.contacts[ci].name << ": " << cs.fe_penalty_dt[ci] << " s\n";
    }
    return o.str();
}

void init_coupling(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c, double h,
                   contact::ContactState* contacts) {
    const fe::FeModel& F = model.fe;
    c.reaction_sum.assign(3 * F.node_ids.size(), 0.0);
    c.moment_sum.assign(fe.omega.empty() ? 0 : 3 * F.node_ids.size(), 0.0);
    c.reaction_prev.assign(c.reaction_sum.size(), 0.0);
    c.moment_prev.assign(c.moment_sum.size(), 0.0);
    c.have_prev = false;
    const std::size_t models = fe.ranges.size();
    c.cycles_summed.assign(models, 0);
    c.system_gravity.assign(F.models.size(), Vec3::Zero());
    c.secant.assign(mb.body_rot.size(), Vec3::Zero());
    c.body_rot_prev = mb.body_rot;
    c.body_pos_prev = mb.body_pos;
    // The supported nodes start where their bodies put them (the same as x0 unless the
    // compile-time pose and the initial state differ by rounding).
    for (const fe::Support& s : F.supports)
        for (std::size_t i = 0; i < s.nodes.size(); ++i) {
            const Vec3 x = node_target(model, mb, s.body, s.local[i]);
            for (int k = 0; k < 3; ++k) fe.x[3 * static_cast<std::size_t>(s.nodes[i]) + k] = x[k];
        }
    // Each FE model its own step (thesis B.2; with FE contact, models in contact will share one).
    c.model_cycles.assign(models, 1);
    c.model_cycles_given.assign(models, 1);
    c.model_cycles_now.assign(models, 1);
    c.model_fe_step.assign(models, std::numeric_limits<double>::infinity());
    c.cycles = 1;
    c.fe_step = std::numeric_limits<double>::infinity();
    if (contacts) contact::init_fe_contact_steps(model, fe, *contacts);
    c.groups = fe_step_groups(model);
    for (std::size_t m = 0; m < models; ++m) {
        const fe::FeModelInfo* info = F.models.empty() ? nullptr : &F.models[m];
        const int given = info ? info->cycles : 0;
        const double dt_stable = stable_step(fe, contacts, m);
        c.model_fe_step[m] = own_step(info, dt_stable);
        c.model_cycles_given[m] = std::max(1, given);
        c.model_cycles[m] = std::max(cycles_for(h, c.model_fe_step[m]), c.model_cycles_given[m]);
        c.cycles = std::max(c.cycles, c.model_cycles[m]);
        // the pre-stressed start is quasi-static: it takes the stable step, not MAX_STEP
        const double settle_step = (info ? info->reduction_factor : 1.0) * dt_stable;
        if (settle_step > 0) c.fe_step = std::min(c.fe_step, settle_step);
    }
    if (!std::isfinite(c.fe_step)) c.fe_step = 0;   // nothing deformable (only rigid / NULL parts)
    if (contacts) set_penalty_steps(model, c, h, *contacts);
    start_with_carrying_bodies(model, mb, fe);
}

long settle(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c, contact::ContactState* contacts) {
    const fe::FeModel& F = model.fe;
    double longest = 0;
    for (const fe::FeModelInfo& m : F.models) longest = std::max(longest, m.settle_time);
    if (longest <= 0 || !(c.fe_step > 0) || !std::isfinite(c.fe_step)) return 0;
    // Nodes of FE models that do not settle are held (prescribed, at rest) meanwhile.
    const std::vector<std::int8_t> prescribed = fe.prescribed;
    fe.mass_damping.assign(F.models.size(), 0.0);
    for (std::size_t m = 0; m < F.models.size(); ++m) fe.mass_damping[m] = F.models[m].settle_damping;
    for (std::size_t i = 0; i < F.node_ids.size(); ++i)
        if (F.models[static_cast<std::size_t>(F.node_model[i])].settle_time <= 0) fe.prescribed[i] = 1;
    auto at_rest = [&fe] {
        std::fill(fe.v.begin(), fe.v.end(), 0.0);
        std::fill(fe.omega.begin(), fe.omega.end(), 0.0);
        for (auto* r : {&fe.rigid_v, &fe.rigid_l, &fe.rigid_omega})
            for (Vec3& x : *r) x.setZero();
    };
    at_rest();   // supports held: the bodies have not started
    const double t0 = fe.time;
    const auto cycles = static_cast<long>(std::ceil(longest / c.fe_step));
    const bool with_contacts = contacts && contact::has_fe_contacts(model);
    const std::vector<Vec3> still(model.bodies.size(), Vec3::Zero());
    const contact::BodyPath path{mb.body_pos, mb.body_pos, mb.body_rot, still, c.fe_step};   // the bodies held
    const CycleContacts cycle_contacts = with_contacts ? CycleContacts{contacts, &path, 0} : CycleContacts{};
    // the penalty made for the settling step where it is longer than the run's (stable), the
    // run's restored after
    std::vector<double> run_penalty_dt;
    if (with_contacts) {
        run_penalty_dt = contacts->fe_penalty_dt;
        for (double& d : contacts->fe_penalty_dt) d = std::max(d, c.fe_step);
    }
    for (long j = 0; j < cycles && !fe.failed; ++j) {
        // A model stops settling (frozen) once its own time is over.
        for (std::size_t i = 0; i < F.node_ids.size(); ++i) {
            const double own = F.models[static_cast<std::size_t>(F.node_model[i])].settle_time;
            if (own > 0 && j * c.fe_step >= own && !fe.prescribed[i]) {
                fe.prescribed[i] = 1;
                for (int k = 0; k < 3; ++k) fe.v[3 * i + k] = 0;
            }
        }
        fe.time = t0;   // the system accelerations of TIME_START throughout
        fe_cycle(model, fe, c, c.fe_step, {}, cycle_contacts);
        if (with_contacts) contact::fe_contact_reactions(*contacts, c.fe_step);   // the last cycle's stays
    }
    if (with_contacts) {
        contacts->fe_work = contacts->fe_work_free = 0;
        contacts->fe_penalty_dt = run_penalty_dt;
    }
    fe.time = t0;
    fe.prescribed = prescribed;
    fe.mass_damping.clear();
    at_rest();
    start_with_carrying_bodies(model, mb, fe);   // settled at rest, then the run's start
    fe.work_external = fe.work_prescribed = 0;
    // The settled internal energy stays: it is stored in the model at TIME_START (the
    // recorder's balance starts from the state it finds).
    // The reactions of the settled state start the coupling: the bodies feel the sag at once.
    std::fill(c.reaction_sum.begin(), c.reaction_sum.end(), 0.0);
    std::fill(c.moment_sum.begin(), c.moment_sum.end(), 0.0);
    std::fill(c.cycles_summed.begin(), c.cycles_summed.end(), 0);
    c.have_prev = false;
    fe_accumulate_reactions(model, fe, c, -1);
    return cycles;
}

void apply_support_loads(const Model& model, mb::MbState& mb, Coupling& c) {
    if (std::all_of(c.cycles_summed.begin(), c.cycles_summed.end(), [](int k) { return k == 0; })) return;
    double inv = 0;
    // a(n) = the average; applied 3/2 a(n) - 1/2 a(n-1) (the first time: a(n)).
    auto extrapolate = [&](std::vector<double>& sum, std::vector<double>& prev, std::size_t i) {
        Vec3 a;
        for (int k = 0; k < 3; ++k) {
            const double now = sum[i + k] * inv;
            a[k] = c.have_prev ? 1.5 * now - 0.5 * prev[i + k] : now;
            prev[i + k] = now;
        }
        return a;
    };
    for (const fe::Support& s : model.fe.supports) {
        if (s.body < 0) continue;
        for (std::size_t j = 0; j < s.nodes.size(); ++j) {
            // the average over the node's own FE model's cycles (a SUPPORT is of one FE model)
            const int summed = c.cycles_summed[static_cast<std::size_t>(model.fe.node_model[static_cast<std::size_t>(s.nodes[j])])];
            if (summed == 0) continue;
            inv = 1.0 / summed;
            const auto i = 3 * static_cast<std::size_t>(s.nodes[j]);
            // Applied at the node's current place on the body.
            mb::add_force_at_point(model, mb, s.body, extrapolate(c.reaction_sum, c.reaction_prev, i),
                                   node_target(model, mb, s.body, s.local[j]));
            if (!c.moment_sum.empty())
                mb.body_torque[static_cast<std::size_t>(s.body)] += extrapolate(c.moment_sum, c.moment_prev, i);
        }
    }
    c.have_prev = true;
    std::fill(c.moment_sum.begin(), c.moment_sum.end(), 0.0);
    std::fill(c.reaction_sum.begin(), c.reaction_sum.end(), 0.0);
    std::fill(c.cycles_summed.begin(), c.cycles_summed.end(), 0);
}

namespace {

// Step 3: the supported nodes' velocities that land them on their bodies at t + h.
void set_support_motion(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c, double h) {
    // The secant angular velocity of each body over the step: the constant rate that turns
    // R(t) into R(t+h). The shell elements' frames follow the chord of their nodes, so the
    // nodes' rotation rate must be this one; the body's omega(t+h) differs from it by
    // O(h dω/dt), which the rate-form shells integrate into bending strain (a plate on a
    // precessing body stored more energy than the body's kinetic energy).
    // The MB_FE contacts move the bodies' surfaces at the same rate.
    if (c.body_rot_prev.size() != mb.body_rot.size()) c.body_rot_prev = mb.body_rot;
    if (c.body_pos_prev.size() != mb.body_pos.size()) c.body_pos_prev = mb.body_pos;
    for (std::size_t b = 0; b < mb.body_rot.size(); ++b) {
        const Eigen::AngleAxisd aa(Mat3(mb.body_rot[b] * c.body_rot_prev[b].transpose()));
        c.secant[b] = aa.angle() / h * aa.axis();
    }
    for (const fe::Support& s : model.fe.supports)
        for (std::size_t i = 0; i < s.nodes.size(); ++i) {
            const Vec3 x = node_target(model, mb, s.body, s.local[i]);
            const auto n = 3 * static_cast<std::size_t>(s.nodes[i]);
            for (int k = 0; k < 3; ++k) fe.v[n + k] = (x[k] - fe.x[n + k]) / h;
            // Shell nodes turn with the body.
            if (!fe.omega.empty())
                for (int k = 0; k < 3; ++k)
                    fe.omega[n + k] = s.body < 0 ? 0.0 : c.secant[static_cast<std::size_t>(s.body)][k];
        }
}

}  // namespace

FeAdvance advance_fe(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c, double h,
                     contact::ContactState* contacts) {
    set_support_motion(model, mb, fe, c, h);
    if (contacts && !contact::has_fe_contacts(model)) contacts = nullptr;
    const contact::BodyPath path{c.body_pos_prev, mb.body_pos, c.body_rot_prev, c.secant, h};
    FeAdvance r;
    r.dt_min = std::numeric_limits<double>::infinity();
    const double t0 = fe.time;
    for (const std::vector<int>& group : c.groups) {
        if (fe.failed) break;
        int k = 1;
        for (const int gm : group) {
            const auto m = static_cast<std::size_t>(gm);
            const fe::FeModelInfo* info = model.fe.models.empty() ? nullptr : &model.fe.models[m];
            const int now = cycles_for(h, own_step(info, stable_step(fe, contacts, m)));
            // VARIABLE follows the current stable step both ways (never below the deck's NR_OF_CYCLES);
            // CONSTANT keeps the initial step while it is stable and shortens it only when deformation
            // (a densifying foam, a crushed element) makes the stable step shorter: never unstable.
            k = std::max(k, info && info->variable_step ? std::max(now, c.model_cycles_given[m])
                                                       : std::max(c.model_cycles[m], now));
        }
        for (const int gm : group) c.model_cycles_now[static_cast<std::size_t>(gm)] = k;
        const double dt = h / k;
        fe.time = t0;   // every group runs t -> t + h on its own clock
        for (int j = 0; j < k && !fe.failed; ++j)
            fe_cycle(model, fe, c, dt, group, CycleContacts{contacts, &path, static_cast<double>(j) / k});
        r.dt_min = std::min(r.dt_min, dt);
        r.dt_max = std::max(r.dt_max, dt);
        r.cycles_max = std::max(r.cycles_max, k);
    }
    fe.time = t0 + h;
    if (contacts) contact::fe_contact_reactions(*contacts, h);
    c.body_rot_prev = mb.body_rot;
    c.body_pos_prev = mb.body_pos;
    return r;
}

}  // namespace occ::solver
