#pragma once
// Multibody <-> finite elements (thesis appendix B.2, figure B.2): supports tie FE nodes to
// bodies both ways, and the FE models are subcycled inside each multibody step.
//
// One multibody step of length h from t (solver/simulation.cpp):
//   1. the bodies take the supported nodes' reactions averaged over the FE cycles of the
//      previous step, extrapolated to t: 3/2 a(n) - 1/2 a(n-1) (apply_support_loads). The
//      average is centred half a step back; the extrapolation removes that lag to second
//      order, and the impulse the bodies get differs from the impulse the nodes received only
//      by a bounded, non-accumulating term h (a(last) - a(first)) / 2: momentum is conserved;
//   2. the multibody step t -> t + h;
//   3. the supported nodes get the constant velocity that lands them at their places on
//      the bodies at t + h: no drift between nodes and bodies;
//   4. each FE model runs its own k_m cycles of h / k_m from its own stable step and its
//      CONTROL_FE_TIME_STEP (thesis B.2: models that are not in contact may subcycle
//      independently; models joined by a CONTACT.FE_FE run together, the most cycles of
//      them): gravity on the free nodes, the MB_FE contact forces (with the bodies'
//      surfaces moving along the step: contact_fe.hpp), the central-difference step, the
//      reactions accumulated. Steps 3 and 4 are advance_fe. The contacts' reactions on the
//      bodies are held over the next step (applied by the contact hook).
// The supported nodes' mass is part of their bodies (compile_fe), so the nodes carry none.
#include <vector>

#include "solver/contact/contact.hpp"
#include "solver/fe/fe.hpp"
#include "solver/mb/mb_state.hpp"
#include "solver/model/model.hpp"

namespace occ::solver {

struct Coupling {
    std::vector<double> reaction_sum;   // 3 per node: sum over the cycles of f_ext - f_int (supported nodes)
    std::vector<double> moment_sum;     // 3 per node: ... of m_ext - m_int (supported shell nodes; empty without shells)
    std::vector<double> reaction_prev, moment_prev;   // the averages the last apply used (a(n-1))
    bool have_prev = false;
    std::vector<int> cycles_summed;     // per FE model: its cycles summed since the last apply
    std::vector<Vec3> system_gravity;   // per FE model: its system's acceleration at the cycle's time
    // Per FE model: cycles per multibody step chosen at t = 0 (constant step), its NR_OF_CYCLES
    // (1 without), its own step at t = 0 (REDUCTION_FACTOR x its smallest stable step, at most
    // MAX_STEP), and the cycles of the current step (advance_fe).
    std::vector<int> model_cycles, model_cycles_given, model_cycles_now;
    std::vector<double> model_fe_step;
    int cycles = 1;                     // the most cycles any FE model runs per multibody step (t = 0)
    double fe_step = 0;                 // the pre-stressed start's step: the smallest REDUCTION_FACTOR x stable step
    std::vector<Vec3> secant;           // per body: its secant angular velocity over the step (advance_fe)
    // Per body: its rotation at the start of the coming multibody step (R(t)); the supported
    // shell nodes turn at the secant rate log(R(t+h) R(t)^T) / h, as their positions move on
    // the chord to x_body(t+h).
    std::vector<Mat3> body_rot_prev;
    std::vector<Vec3> body_pos_prev;    // per body: its origin at the start of the coming step (CONTACT.MB_FE)
    // The FE models that CONTACT.FE_FE joins run one step (fe_step_groups, model.hpp): each
    // group the most cycles of its members.
    std::vector<std::vector<int>> groups;
};

// Sizes the coupling, places the supported nodes on their bodies (init state) and chooses
// the FE cycles per multibody step of length h from the stable step (NR_OF_CYCLES when the
// deck gives one and it is stable). The free nodes start with the rigid motion of the body
// that carries their model (CONTROL_FE_MODEL INITIAL_MOTION).
// `contacts` (or null): the run's contact state, whose MB_FE contacts also bound the FE steps.
void init_coupling(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c, double h,
                   contact::ContactState* contacts = nullptr);

// The pre-stressed start (INITIAL.FE_MODEL): the FE models with a settling time cycle
// before TIME_START with their supports held where the bodies start (the others frozen),
// the system accelerations of TIME_START and mass-proportional damping; then velocities are
// zeroed (the free nodes then start with their carrying bodies, as after init_coupling) and
// the work counters reset, the deformation and stress kept. Returns the cycles
// run. After init_coupling, before the first step.
// `contacts` (or null): the run's contact state. Its FE contacts act during the settling (a
// flesh settles onto its seat, a foam against its neighbour) against the bodies where they
// start, at rest; the bodies take no reaction then (they are held), and begin the run with the
// last settling cycle's (as they begin with the settled supports'). The contact work of the
// settling is not the run's: it is reset with the other counters.
long settle(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c,
            contact::ContactState* contacts = nullptr);

// `occusim check`: the FE cycles per multibody step the run starts with, per FE model (or per
// group of models that CONTACT.FE_FE joins, which share one step), with the bounds that set
// them: the elements' stable step and the contact springs' (contact_fe.hpp). Builds the initial
// state as the run does. Empty for a model without FE.
std::string coupling_summary(const Model& model);

// 1. Adds the averaged reactions of the last cycles to the bodies (after mb::clear_loads).
void apply_support_loads(const Model& model, mb::MbState& mb, Coupling& c);

// 3 and 4, after the multibody step t -> t + h: the supported nodes' velocities for the coming
// cycles, then every FE model's cycles (the constant number, or more when its stable step
// shrank; VARIABLE: from its current stable step). The FE clock ends at t + h. Stops at an FE
// failure (fe.failed). No allocation.
struct FeAdvance {
    double dt_min = 0, dt_max = 0;      // the shortest and longest FE step taken
    int cycles_max = 0;                 // the most cycles of one model
};
// `contacts`: the run's contact state (its MB_FE part is evaluated at every cycle), or null.
FeAdvance advance_fe(const Model& model, const mb::MbState& mb, fe::FeState& fe, Coupling& c, double h,
                     contact::ContactState* contacts = nullptr);

}  // namespace occ::solver
