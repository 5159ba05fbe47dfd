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
// (the central difference's bound for a damped oscillator). The penalty without a
// characteristic is k = kPenaltyScale m / dt_e^2, the element's own stiffness: a node then
// penetrates about as far as its element compresses under the same force, and the penalty
// follows the element's current (consistent) modulus as the material stiffens; the node's
// step falls by 2 / sqrt(5) (11 %). A tenth of it (LS-DYNA's SOFSCL) lets a foam column
// struck by a plate take the plate 35 mm into a 50 mm block: the column's elements in series
// are far softer than one element.
constexpr double kPenaltyScale = 1.0;

// The element penalty's force at penetration delta for its current k, updating its history
// (docs/theory-contact.md 5). The penalty k follows the element's current stiffness, which rises
// as the element under the node crushes and densifies and moves with a foam's strain rate:
// - while the node goes in (or stays), the total form F = k delta: the penetration is bounded by
//   the current stiffness, whatever k did before (applied in increments, F += k d(delta), a k
//   that fell and rose again left the force short for good: a Cowper-Symonds crush let the plate
//   9.8 mm into the foam, a node sat inside at zero force; review, session 7);
// - while it comes out, the force is the one whose unloading on the current k returns exactly
//   the energy E the spring holds, F = min(k delta, sqrt(2 k E)): a k that rises as it comes out
//   (a hysteretic foam's steeper unloading) cannot give back more than the spring held (as the
//   total form, the DoTSID LGI deck's arm foam on its rib pads gained 58 J in 5 ms).
// Its slope in delta is k on both branches (no jump at a turn, which an explicit step would turn
// into work). What it can give back unpaid is the potential k delta^2 / 2 that a k rising under
// a loaded node adds, bounded by the spring's fullest potential: the price of the penalty's
// compliance, which an energy-exact law pays in penetration instead (measured: the LGI's arm
// foam sank 6.6 mm into its rib pads, 1.3 mm as here).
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
