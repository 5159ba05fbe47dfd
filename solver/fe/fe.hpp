#pragma once
// The finite-element part of the State and its explicit central-difference step
// (thesis eq. B.8; lumped mass, so every node is one uncoupled equation):
//   v(n+1/2) = v(n-1/2) + dt (f_ext - f_int(n)) / m       free nodes
//   v(n+1/2) = given                                      prescribed nodes (supports)
//   x(n+1)   = x(n) + dt v(n+1/2)
//   free rigid elements: the same on their centre and angular momentum (rigid_step in fe.cpp)
//   stress(n+1), f_int(n+1) from the element kernels at x(n+1) with D of v(n+1/2).
//
//   fe::FeState st;  fe::init(model.fe, model.functions, st);
//   loop: set st.f_ext (gravity, contact) and the velocities of prescribed nodes;
//         fe::step(model.fe, model.functions, st, dt);   // no allocation
//
// The kinetic energy uses the mid-step velocities; the internal energy is integrated by
// the kernels; the external work uses the mid-step velocities and the step's f_ext, so
// the balance kinetic + internal - external - work_prescribed stays near zero.
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "solver/fe/elements.hpp"
#include "solver/fe/fe_model.hpp"

namespace occ::solver::fe {

struct FeEnergies {
    double kinetic = 0;            // 1/2 sum m v^2 of the free nodes (mid-step velocities), + free rigid elements
                                   // 1/2 m V^2 + 1/2 L . omega
    double internal = 0;           // stress work, hourglass excluded
    double hourglass = 0;
    double work_external = 0;      // of f_ext on the free nodes and the free rigid elements
    double work_prescribed = 0;    // done through the prescribed nodes (their reaction times v)
    double balance_error() const { return kinetic + internal + hourglass - work_external - work_prescribed; }
};

// The nodes and element batches of one FE model: contiguous, in the compiler's order (one
// FE_MODEL after the other), so that each model can run its own step (per-model subcycling,
// solver/coupling.hpp). fe::init builds them and checks the order.
struct FeModelRange {
    int node_begin = 0, node_end = 0;
    int batch_begin = 0, batch_end = 0;
    double dt_stable = 0;              // its smallest element step of its last force evaluation
    int dt_block = -1, dt_element = -1;   // where it is
};

struct FeState {
    double time = 0;
    std::vector<double> x, v;              // 3 per node: positions (t_n), velocities (t_n - dt/2)
    std::vector<double> f_ext;             // 3 per node: external loads for the next step (caller)
    std::vector<double> f_int;             // 3 per node: assembled internal forces at x
    std::vector<std::int8_t> prescribed;   // per node: 1 when the caller sets its velocity
    // Rotations (shells: SHELL3, SHELL4). Sized 3 per node when a block is a shell, else empty;
    // nodes without shells keep zeros (FeModel::rot_inertia = 0 there). Integrated like v:
    //   omega(n+1/2) = omega(n-1/2) + dt (moment_ext - moment_int(n)) / rot_inertia   free shell nodes
    // (a prescribed node gets its omega from the caller too). No rotation angle is needed:
    // the shell kernels are rate forms in a co-rotational frame (Belytschko, Lin & Tsay 1984).
    // fe::step passes omega to the kernels through KernelContext::omega and assembles
    // BlockState::moment into moment_int through the same slots as force.
    std::vector<double> omega;             // 3 per node: angular velocities (t_n - dt/2), global frame (rad/s)
    std::vector<double> moment_ext;        // 3 per node: external moments for the next step (caller)
    std::vector<double> moment_int;        // 3 per node: assembled internal moments at x
    // Free rigid elements (per FeModel::rigid_elements; entries of those on a body unused):
    // centre of mass and orientation at t_n (its nodes are at c + R(q) offset), the centre's
    // velocity and the angular momentum about it at t_n - dt/2, and the spin of the last step
    // (the Cayley rate of its rotation, t_n - dt/2), which the nodes' velocities and the shell
    // nodes' omega follow. All in the reference space. A caller holds a rigid element by
    // prescribing its nodes (the pre-stressed start freezes models that way).
    std::vector<Vec3> rigid_c, rigid_v, rigid_l, rigid_omega;
    std::vector<Eigen::Quaterniond> rigid_q;
    std::vector<BlockState> blocks;        // per FeModel::blocks
    double work_external = 0, work_prescribed = 0;   // integrated by step()
    // Mass-proportional damping alpha of thesis eq. B.7 (1/s), per FE model; empty: none
    // (the run itself is undamped; the pre-stressed start's settling phase uses it).
    std::vector<double> mass_damping;
    double dt_stable = 0;                  // smallest element step of the last force evaluation (all models)
    std::vector<FeModelRange> ranges;      // per FE model (FeModel::models; one when it has none)
    int dt_stable_block = -1, dt_stable_element = -1;
    int threads = 1;
    // Failure: an element inverted or a value became non-finite. The step stops; `failure`
    // says which element of which part, at what time, defined where.
    bool failed = false;
    std::string failure;                   // what happened ("inverted", "non-finite force at node 12")
    int failed_block = -1, failed_element = -1, failed_node = -1, failed_rigid = -1;
    // Assembly map (built by init): node n's force is the sum, in this fixed order, of the
    // element slots slot[first[n] .. first[n+1]) (block index, offset into its force).
    std::vector<std::int32_t> assembly_first;
    std::vector<std::int32_t> assembly_block, assembly_offset;
    // The element batches (block, first element), the threads' unit of work, and each
    // batch's smallest stable step (reduced in batch order: deterministic).
    std::vector<std::int32_t> batch_block, batch_begin;
    std::vector<double> batch_dt;
    std::vector<std::int32_t> batch_dt_element;
    std::vector<std::int32_t> batch_inverted;
    std::vector<std::vector<double>> thread_scratch;   // per thread: batch scratch (KernelContext::scratch)
};

// Energies at the current state (sums over nodes and elements; call at output times).
FeEnergies energies(const FeModel& fe, const FeState& state);

// Allocates everything, x = x0, v = 0, computes the initial internal forces (zero stress:
// zero) and the initial stable steps. Nodes flagged node_supported start prescribed.
void init(const FeModel& fe, const std::vector<FunctionXY>& functions, FeState& state);

// One central-difference step of length dt (see the header comment) of every FE model, or of
// FE model `model` alone (its nodes, elements and rigid elements; the others keep their state).
// No allocation. Sets state.failed (and leaves the state at the failing step) instead of throwing.
void step(const FeModel& fe, const std::vector<FunctionXY>& functions, FeState& state, double dt, int model = -1);

// Gives free rigid element r the velocity v of its centre and the angular velocity omega
// (reference space), and its nodes the velocities of that rigid motion (initial conditions).
void set_rigid_velocity(const FeModel& fe, FeState& state, int r, const Vec3& v, const Vec3& omega);

// Angular velocity of free rigid element r: R J^-1 R^T L with R at t_n (L at t_n - dt/2).
Vec3 rigid_angular_velocity(const FeModel& fe, const FeState& state, int r);

// Recomputes the element forces and stable steps at the current x without moving (after the
// caller moved prescribed nodes by hand, e.g. a pre-stressed start); all models or one.
void update_forces(const FeModel& fe, const std::vector<FunctionXY>& functions, FeState& state, double dt,
                   int model = -1);

// Lumped masses from the element volumes and densities: each element's mass is shared
// equally by its nodes (NULL material: DENSITY_NULL). Fills fe.mass (and zero added_mass).
void compute_lumped_mass(FeModel& fe, const std::vector<FunctionXY>& functions);

// Rotational lumped inertia of the shell nodes (fills fe.rot_inertia; empty without shells):
// each shell element gives every node (its mass / nodes) x max(t^2/12, A/8) (quads) or
// max(t^2/12, A/4) (triangles), scaled so the rotational modes never set the time step
// (Key & Beisinger 1971; argued in shell.cpp), times the element's mass_scale. Defined in
// shell.cpp; compute_lumped_mass and apply_mass_scaling call it.
void compute_rotational_inertia(FeModel& fe, const std::vector<FunctionXY>& functions);

// Smallest stable step over all elements in the initial geometry, times nothing (the
// caller applies REDUCTION_FACTOR); block / element of the minimum through the pointers.
double initial_stable_step(const FeModel& fe, const std::vector<FunctionXY>& functions, int* block = nullptr,
                           int* element = nullptr);

// An element's stable step with its mass scaling (ElementBlock::mass_scale).
inline double scaled_step(const ElementBlock& b, int element, double dt) {
    return b.mass_scale.empty() ? dt : dt * std::sqrt(b.mass_scale[static_cast<std::size_t>(element)]);
}

// Selective mass scaling (CONTROL_FE_TIME_STEP MIN_STEP): every element whose step times
// the FE model's REDUCTION_FACTOR is below MIN_STEP gets the mass that brings it there,
// shared by its nodes (fe.added_mass, fe.mass, ElementBlock::mass_scale). After
// compute_lumped_mass.
void apply_mass_scaling(FeModel& fe, const std::vector<FunctionXY>& functions);

KernelContext kernel_context(const FeModel& fe, const std::vector<FunctionXY>& functions, int block);

// Element stress of one block at the state's current geometry (OUTPUT_FE ELEMENT_STRESS=ON; what
// the kStressValues doubles per element hold: elements.hpp element_stress). `out` holds at least
// kStressValues x the block's element count doubles (std::invalid_argument otherwise). For
// output times: no allocation, but a polar decomposition per point for stretch materials.
void element_stress(const FeModel& fe, const std::vector<FunctionXY>& functions, const FeState& state, int block,
                    std::span<double> out);

}  // namespace occ::solver::fe
