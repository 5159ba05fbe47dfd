#pragma once
// CONTACT.MB_FE: the nodes of an FE surface (the slave) against multibody ellipsoids, cylinders and planes
// (the master), a penalty force per node evaluated at every FE cycle (solver/coupling.cpp):
//   depth     delta = the node's depth in the ellipsoid (point_in_ellipsoid: the ball of the
//             shell's half thickness around it) or below the plane, minus the INITIAL_TYPE
//             REMOVE offset;
//   normal    F_n = max(0, char(delta) + damping (DAMP_COEF_char + DAMP_COEF) d delta/dt):
//             the characteristic per node (FORCE), or times the node's area the push presses
//             on (STRESS: |n . A_j|, its faces' current area vectors' shares), or
//             without one k_node delta (FeSurface::stiffness, the material's penalty);
//   friction  regularised Coulomb, as CONTACT.MB_MB (contact.hpp);
//   the node gets F in f_ext, the body -F at the node's place.
// The surfaces move over the multibody step t -> t + h along BodyPath: the origin on its chord,
// the rotation at the constant secant rate, the FE cycle at t + s h seeing the pose of s (as the
// supported nodes do). The bodies take the reactions' mean over the step (impulse / h) during
// the next multibody step, through the contact hook at every stage: the bodies receive exactly
// the nodes' impulse, one step late (an extrapolation would overshoot when contact switches).
// Energy: the work of the forces on the nodes (fe_work, the central-difference quadrature of
// fe::step) and on the bodies (ContactState::work, the kernel's quadrature) is the contact's.
// docs/theory-contact.md section 5.
#include <span>
#include <string>
#include <vector>

#include "solver/contact/contact.hpp"
#include "solver/fe/fe.hpp"

namespace occ::solver::contact {

// The bodies' motion over one multibody step of length h, as the FE cycles see it.
struct BodyPath {
    const std::vector<Vec3>& pos0;    // origins at t
    const std::vector<Vec3>& pos1;    // ... at t + h
    const std::vector<Mat3>& rot0;    // rotations at t
    const std::vector<Vec3>& omega;   // the secant angular velocity R(t) -> R(t + h)
    double h;
};

// Whether the model has CONTACT.MB_FE contacts.
bool has_fe_contacts(const Model& model);

// Sizes the MB_FE part of the state (init_contacts calls it).
void init_fe_contacts(const Model& model, ContactState& cs);

// The contact springs stiffen the slave nodes, so they bound the FE step. A node of mass m on
// elements whose smallest stable step is dt_e (their stiffness k_e = m (2 / dt_e)^2 / 4 as the
// highest mode sees it) with a contact tangent k and damping c:
//   omega^2 = 4 / dt_e^2 + k / m,  zeta = c / (2 m omega),  dt = 2 / omega (sqrt(1 + zeta^2) - zeta)
// (the central difference's bound for a damped oscillator).
//
// The penalty without a characteristic is k = kPenaltyScale m / dt^2, m the node's mass and dt
// the FE cycle's own step: a soft constraint (LS-DYNA's SOFT=1 form) as stiff as the explicit
// step allows, whatever the node's elements do. Its step bound is that of the spring and damper
// applied (node_spring; 17 % of a node's step with the damping, before the cycles are chosen).
// It was the element's own stiffness, m / dt_e^2 with dt_e its elements' current step, so that
// a node penetrated about as far as its element compressed. That k moved under a node in
// contact, x 100 as the DoTSID LGI's arm foam densified under the plate and from cycle to cycle
// with a foam's strain rate, and every law for a moving k failed one way or another (measured,
// docs/theory-contact.md 5): the total form k delta gave back work it never took (the LGI's
// contacts went to -15 J of 713 J, more at a smaller step); increments F += k d(delta) left the
// force short for good where k fell and rose again (a Cowper-Symonds crush let the plate 9.8 mm
// into its foam, the contacts absorbed 40 J of the LGI); an energy-exact law let the plate sink
// 6.6 mm into the arm foam. With k from the cycle's step it is constant while the step is, the
// spring is elastic, and the law below is only needed where the step changes.
constexpr double kPenaltyScale = 0.25;
// The penalty's damping as a fraction of its critical damping, 2 sqrt(k m): as stiff as the step
// allows, an undamped penalty throws a struck node back off (restitution 1): the DoTSID LGI's
// arm foam chattered on its plate, the plate's load dropping to zero every other sample. At
// 0.5 a node striking a surface keeps 16 % of its speed (exp(-pi zeta / sqrt(1 - zeta^2))).
constexpr double kPenaltyDamping = 0.5;

// The penalty's force at penetration delta for its current k, updating its history. Its state is
// the net work E the spring has taken, and its force the one whose unloading on the current k
// returns exactly that: F = min(k delta, sqrt(2 k E)). With k constant it is the total form
// k delta. Where k changes (the FE step's cycles per multibody step change, a node slides onto
// a segment whose nodes are lighter), a k rising adds no energy (the force rises as sqrt(k)), a k
// falling costs none (F returns to k delta when k comes back), and the spring never gives back
// more than it took. Its slope in delta is k on both branches: no jump at a turn, which an
// explicit step would turn into work.
double penalty_force(PenaltyHistory& p, double k, double delta);

// After fe::init (init_coupling calls it): builds the FE_FE searches (allocates; the cycles do
// not) and the bound of every FE model with every slave node touching at its characteristic's
// initial tangent (the run's constant step starts inside it).
void init_fe_contact_steps(const Model& model, const fe::FeState& fe, ContactState& cs);

// The step the contacts allow FE model m: the initial bound and the last multibody step's
// touching nodes at their tangents (infinity when m has no slave nodes).
double fe_contact_step(const ContactState& cs, int m);

// The contact forces of the contacts whose slave is in one of the FE models `models` (all:
// empty) at the FE cycle of length dt that starts at t + s h: adds them to fe.f_ext (after the
// caller set f_ext for the cycle) and their reactions' impulse to the bodies' sums. An FE_FE
// contact also loads its master's nodes: the caller steps the models it joins together.
// No allocation.
void fe_contact_forces(const Model& model, const BodyPath& path, double s, double dt, fe::FeState& fe,
                       ContactState& cs, std::span<const int> models);

// After fe::step of that cycle: the work of its contact forces with the nodes' new velocities.
void fe_contact_work(const fe::FeState& fe, ContactState& cs, double dt);

// After the FE cycles of the step of length h: the reactions' mean force and torque, held by
// the bodies over the next multibody step (the contact hook applies them).
void fe_contact_reactions(ContactState& cs, double h);

// `occusim check`: per MB_FE contact its nodes, and how many start penetrating each master
// surface and how deep (the initial state: bodies at their initial pose, nodes at x0).
std::string fe_contact_summary(const Model& model);

}  // namespace occ::solver::contact
