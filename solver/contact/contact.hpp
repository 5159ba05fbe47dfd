#pragma once
// Multibody contact (CONTACT.MB_MB): penalty forces between ellipsoids, cylinders and planes on bodies.
// Each pair of the model's contacts is evaluated at every stage of the multibody integrator
// through the kernel's LoadHook (after the restraints and point loads, whose hook it calls),
// so contact keeps the integrator's order. Per pair, at a stage:
//   geometry (geometry.hpp): penetration delta, normal n (master -> slave), the two points;
//   normal force  F_n = max(0, char(delta) + (DAMP_COEF_char + DAMP_COEF) d delta/dt), the
//                 characteristic a CHARACTERISTIC.CONTACT with its hysteresis (history
//                 committed at the states, reset when the pair separates);
//   friction      F_t = -mu F_n v_t / sqrt(|v_t|^2 + v_eps^2) (regularised Coulomb, v_eps =
//                 kFrictionSlip; mu FRIC_COEF or FRIC_FUNC(|v_t|));
//   the slave gets F_n n + F_t at its point, the master the opposite at its point.
// The contact energy is the work the contact forces took from the bodies, integrated with the
// kernel's own quadrature (stored + dissipated). Theory: docs/theory-contact.md.
//
//   mb::init(model, st); mb::init_restraints(model, st, rs);
//   contact::ContactState cs; contact::init_contacts(model, st, rs, cs);   // installs the hook
//   while (...) { mb::clear_loads(st); ...; contact::step_with_contacts(model, st, rs, cs, dt); }
//
// The states must not move while the hook is installed (st.hook_user points at cs).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/contact/geometry.hpp"
#include "solver/contact/search.hpp"
#include "solver/mb/characteristic.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/mb_state.hpp"
#include "solver/mb/restraints.hpp"

namespace occ::solver::contact {

// Sliding speed below which Coulomb friction is regularised (m/s): a sticking contact creeps
// at about this speed times the ratio of the tangential load to mu F_n.
constexpr double kFrictionSlip = 1e-3;

// What a pair measured at its last evaluation.
struct PairValue {
    ContactPoint point;            // geometry (touching, penetration, normal, points)
    double rate = 0;               // d penetration / dt (m/s)
    double normal_force = 0;       // F_n >= 0 (N)
    Vec3 force = Vec3::Zero();     // on the slave (N, reference space), friction included
};

// The penalty of one node over one contact episode (contact_fe.hpp penalty_force): its last force
// and penetration, and the net work its spring has taken, all it may give back.
struct PenaltyHistory {
    double force = 0, delta = 0;
    double energy = 0;
};

// CONTACT.MB_FE: one node against one master surface (contact_fe.hpp).
struct NodeSlot {
    mb::CharHistory history;       // committed at every FE cycle
    Vec3 guess = Vec3::Zero();     // last normal (ellipsoids: the warm start)
    double offset = 0;             // INITIAL_TYPE REMOVE: the initial depth still subtracted
    std::int8_t state = 0;         // NodeSlotState (contact_fe.cpp)
    std::int32_t segment = -1;     // FE_FE: the master segment it touches
    PenaltyHistory penalty;        // without a characteristic: the element penalty's (contact_fe.hpp)
};

struct ContactState {
    mb::RestraintState* restraints = nullptr;    // chained: its hook runs first
    // ---- per pair (flat over the contacts, Model order: first[c] .. first[c + 1]) ----
    std::vector<int> first;
    std::vector<PairValue> out;                  // last evaluation
    std::vector<mb::CharHistory> history;        // committed at the states
    std::vector<Vec3> guess;                     // last normal, or separating direction when apart (warm start)
    // ---- integrated over the run ----
    double work = 0;                             // of the contact forces on the bodies
    // ---- step bookkeeping (as mb::RestraintState's) ----
    bool in_step = false;
    int calls = 0;
    bool commit_now = false;
    std::array<double, 4> stage_power{};
    double last_power = 0;
    std::vector<Vec3> load_force, load_torque;   // per body, this evaluation (about the centre of gravity)
    std::vector<Vec3> first_force, first_torque;   // Euler: the first evaluation's, held over the step
    // ---- CONTACT.MB_FE (contact_fe.hpp), evaluated at the FE cycles ----
    // Slots of contact c: fe_first[c] + pair x (its slave's node count) + node (FE_FE: + node).
    std::vector<int> fe_first;
    std::vector<NodeSlot> fe_slots;
    std::vector<Vec3> fe_resultant;              // per contact: force on its slave nodes, last cycle (N)
    // Per contact: the FE cycle step its penalty is made for (contact_fe.hpp kPenaltyScale), the
    // longest its slave's model can take: set by init_coupling once the cycles are chosen.
    std::vector<double> fe_penalty_dt;
    std::vector<std::int32_t> fe_forced_node;    // this cycle's forced nodes and forces (for the work)
    std::vector<Vec3> fe_forced;
    std::vector<std::int8_t> fe_forced_free;     // ... whether the node is free (not prescribed)
    std::vector<Vec3> fe_forced_v;               // ... the node's velocity before the cycle's step (v(n-1/2))
    std::vector<std::int8_t> fe_contact_started; // per contact: its slots' states are set (at its first evaluation)
    std::vector<BucketSearch> fe_search;         // per contact: CONTACT.FE_FE's search (built at its first evaluation)
    // CONTACT.FE_FE EDGE_TO_EDGE: per slave edge of contact c (fe_edge_first[c] + edge) its state,
    // its master edge in `segment`; per contact the search of master edges by slave edge midpoints
    std::vector<int> fe_edge_first;
    std::vector<NodeSlot> fe_edge_slots;
    std::vector<BucketSearch> fe_edge_search;
    std::vector<double> fe_edge_mid;             // scratch: the slave edges' midpoints (3 per edge)
    std::vector<std::int32_t> fe_edge_prev;      // scratch: each slave edge's master edge at the cycle's start (-1 none)
    std::vector<Vec3> fe_edge_prev_guess;        // ... and its push's side then
    std::vector<Vec3> fe_node_normal;            // scratch: the slave surface's node normals
    std::vector<double> fe_node_k, fe_node_c, fe_node_dt, fe_node_m;   // per FE node: its contact springs summed over
                                                 // the cycle, its elements' step, its mass (the step bound)
    std::vector<std::int32_t> fe_touched;        // the nodes with springs this cycle
    std::vector<Vec3> fe_impulse, fe_angular_impulse;   // per body: the reactions' impulse over the cycles, and its
                                                 // moment about the centre of gravity
    std::vector<Vec3> fe_force, fe_torque;       // per body: the reactions held over the multibody step
    std::vector<double> fe_dt_initial;           // per FE model: the step its slave nodes allow with the initial tangents
    std::vector<double> fe_dt_last, fe_dt_now;   // ... with the tangents of the last step's / this step's touching nodes
    double fe_work = 0;                          // of the contact forces on the FE nodes
    double fe_work_free = 0;                     // ... on the free nodes (the part fe::step counts as external)
};

// After mb::init_restraints: sizes the state and, when the model has contacts, installs the
// composite hook (restraints, point loads, contacts) and calls mb::forward.
void init_contacts(const Model& model, mb::MbState& st, mb::RestraintState& rs, ContactState& cs);

// mb::step_with_restraints plus the contact work of the step (the kernel's quadrature).
void step_with_contacts(const Model& model, mb::MbState& st, mb::RestraintState& rs, ContactState& cs, double dt);

// The LoadHook (user = ContactState*).
void contact_hook(const Model& model, mb::MbState& st, double time, const double* q, const double* u, void* user);

// The contact energy: work the contact forces took from the bodies and the FE nodes so far (J).
inline double contact_energy(const ContactState& cs) { return -(cs.work + cs.fe_work); }

// Resultant force of contact c on its slave surfaces (MB_FE: nodes) at the last evaluation (reference space).
Vec3 contact_force(const Model& model, const ContactState& cs, int c);

// Penetration of every pair in the initial state, flat as ContactState::out.
std::vector<ContactPoint> initial_penetrations(const Model& model);

// `occusim check`: every contact, its pairs and characteristics, and the pairs that start
// penetrating (with their depth). Empty for a model without contacts.
std::string contact_summary(const Model& model);

}  // namespace occ::solver::contact
