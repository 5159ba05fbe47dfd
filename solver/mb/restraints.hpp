#pragma once
// Restraints: RESTRAINT.JOINT (characteristics on joint coordinates), RESTRAINT.JOINT_STOP
// (range-of-motion stops on one coordinate), RESTRAINT.KELVIN (a spring-damper between two
// points), RESTRAINT.SIX_DOF (characteristics on the relative translation and rotation of a
// joint's two frames, with resultant coupling), RESTRAINT.CARDAN (the x-y-z angles between two
// frames on two bodies) and RESTRAINT.POINT (three translations between two points). Their
// loads go into the multibody kernel through its LoadHook, so they are evaluated at every
// stage of the integrator; their history (largest deflections) and energies live here, in the
// State. The same hook applies the point loads (LOAD.POINT), whose work is external.
// Theory, conventions, hysteresis and energy bookkeeping: docs/theory-restraints.md.
//
//   mb::MbState st;            mb::init(model, st);
//   mb::RestraintState rs;     mb::init_restraints(model, st, rs);   // installs the hook
//   while (...) { mb::clear_loads(st); ...; mb::step_with_restraints(model, st, rs, dt); }
//   rs.out[r][k].load, mb::restraint_energies(model, rs).internal() ...
//
// The RestraintState must not move while it is installed (st.hook_user points at it).
#include <array>
#include <vector>

#include "solver/mb/characteristic.hpp"
#include "solver/mb/mb_state.hpp"

namespace occ::solver::mb {

// What a restraint measured at its last evaluation, per coordinate (index = Dof for JOINT,
// JOINT_STOP, SIX_DOF, CARDAN (R1..R3) and POINT (D1..D3 = x y z); index 0 for KELVIN):
// deflection (m or rad; KELVIN: elongation; JOINT_STOP: the penetration beyond the range, 0
// inside it), its rate (JOINT_STOP: the coordinate's), and the load of the characteristic,
// positive when it resists a positive deflection (KELVIN: positive in tension), damping included.
struct RestraintValue {
    double deflection = 0, rate = 0, load = 0;
};

struct RestraintEnergies {
    double elastic = 0;      // stored in the characteristics at the current state (recoverable)
    double hysteresis = 0;   // lost in the loading-unloading cycles so far
    double damping = 0;      // dissipated by damping, integrated over the run
    double work = 0;         // work the restraint loads did on the bodies (= -(internal - internal at start))
    double internal() const { return elastic + hysteresis + damping; }
};

struct RestraintState {
    // ---- per restraint ----
    std::vector<std::array<RestraintValue, 6>> out;  // last evaluation
    std::vector<double> length0;                     // KELVIN unloaded length (LENGTH_0 or initial distance)
    std::vector<int> first;                          // components of restraint r: [first[r], first[r + 1])
    // ---- per component (flat over all restraints, Model order) ----
    std::vector<CharHistory> history;                // committed at the ends of steps
    std::vector<double> committed;                   // deflection at the last commit (the energies' state)
    std::vector<std::array<int, 2>> hint;            // table segments of the last evaluation (a search cache)
    // ---- integrated over the run ----
    double work = 0;                                 // of the restraint loads on the bodies
    double damping = 0;                              // dissipated by damping
    // ---- step bookkeeping (mirrors the kernel's quadrature of the work) ----
    bool in_step = false;
    int calls = 0;                                   // hook calls since the step began
    bool commit_now = false;                         // this evaluation is at the state: commit the histories
    std::array<double, 4> stage_power{}, stage_dissipation{};
    // Restraint loads of the current evaluation per body and per velocity coordinate, kept
    // (keep_loads) only for the Euler method, whose work quadrature needs the held loads with
    // the step's end velocities; RK4 integrates the stage powers Q . (deflection rates).
    bool keep_loads = false;
    std::vector<Vec3> load_force, load_torque;
    std::vector<double> load_tau;
    std::vector<Vec3> first_force, first_torque;     // ... of the step's first evaluation (Euler holds them; Euler only)
    std::vector<double> first_tau;
    std::vector<std::array<double, 6>> last_damp;    // generalised damping loads of the current evaluation
    std::vector<std::array<double, 6>> first_damp;   // ... of the step's first evaluation
    double last_dissipation = 0;                     // damping power of the current evaluation
    double last_power = 0;                           // power of the restraint loads of the current evaluation
};

// After mb::init: sizes the state, resolves the KELVIN unloaded lengths from the initial
// state, installs the hook (st.hook = restraint_hook, st.hook_user = &rs) and calls
// mb::forward so that the initial accelerations and outputs include the restraint loads.
// The initial deflections count as reached (committed): a pre-loaded restraint starts on its
// loading function.
void init_restraints(const Model& model, MbState& st, RestraintState& rs);

// mb::step with the restraint bookkeeping around it: the work and the damping dissipation of
// the step are integrated with the integrator's own quadrature. The histories are committed
// at every evaluation at the state itself (the first of each step, which is at the state the
// previous one ended on; the end evaluation of an Outputs::Full step; forward()), so after a
// step in Outputs::Kinematics mode rs.out and restraint_energies describe the step's start
// until forward() (which the time loop calls at output times) or the next step.
void step_with_restraints(const Model& model, MbState& st, RestraintState& rs, double dt);

// The LoadHook (user = RestraintState*): apply_point_loads, apply_restraint_loads and the
// stage bookkeeping. Installed by init_restraints when the model has restraints or point loads.
void restraint_hook(const Model& model, MbState& st, double time, const double* q, const double* u, void* user);

// Evaluates every restraint at the stage (q, u) whose kinematics are in st (LoadHook
// contract), adds its loads to st.stage_force / stage_torque / stage_tau (and to rs.load_*
// when rs.keep_loads), and updates rs.out (committing the histories when rs.commit_now). For a composite hook
// (restraints plus contact): call restraint_hook from it, which does the bookkeeping too.
void apply_restraint_loads(const Model& model, MbState& st, const double* q, const double* u, RestraintState& rs);

// Adds the LOAD.POINT loads at `time` (their functions of time) to st.stage_force / stage_torque,
// with the stage's body kinematics (LoadHook contract). Their work is external work.
void apply_point_loads(const Model& model, MbState& st, double time);

// The power of loads held on the bodies (per body: force at the centre of gravity, torque)
// and of generalised joint loads tau, with the bodies' velocities in st and u: the kernel's own
// form of the work of its external loads (the Euler quadrature of hook loads uses it).
double power(const MbState& st, const double* u, const std::vector<Vec3>& force, const std::vector<Vec3>& torque,
             const std::vector<double>& tau);

// Whether a LoadHook evaluation is at the state itself, where histories are committed: the
// first of a step (in_step, calls == 0: the state the previous step ended on), the end
// evaluation of an Outputs::Full step (calls >= the integrator's stages), or forward() (q, u
// are the state's own). Never an intermediate stage (docs/theory-restraints.md section 1.5).
bool evaluation_at_state(const Model& model, const MbState& st, bool in_step, int calls, const double* q,
                         const double* u);

// Energies at the last committed state.
RestraintEnergies restraint_energies(const Model& model, const RestraintState& rs);

// The x-y-z successive angles (R = Rx(r1) Ry(r2) Rz(r3)) and the map between their rates and
// the relative angular velocity in the rotated (child) frame: omega_c = B(r2, r3) r_dot.
// rates: r_dot = B^-1 omega_c. torque: the torque tau_c (child frame) whose power equals
// Q . r_dot, tau_c = B^-T Q. Singular at r2 = +-pi/2 (there cos r2 is clamped to 1e-9).
Vec3 xyz_rates(double r2, double r3, const Vec3& omega_c);
// atan2 as the restraints compute their angles (a rational approximation, relative error
// 1.8e-16; finite arguments).
double restraint_atan2(double y, double x);
Vec3 xyz_torque(double r2, double r3, const Vec3& q);

}  // namespace occ::solver::mb
