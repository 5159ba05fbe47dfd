#pragma once
// Element kernels: one function per formulation, all with one signature. A kernel takes
// a range of elements of one block (a batch), the current node positions and velocities,
// advances the stress of its integration points over dt through the material kernel
// (material.hpp), and writes each element's internal nodal forces (hourglass included)
// into its slot of BlockState::force. Assembly into nodes happens elsewhere, in a fixed
// order (determinism on any number of threads, design.md). Kernels never allocate: the
// scratch they need lives in BlockState, sized by init_block_state().
//
// Sign convention: BlockState::force holds the internal force f_int (the force the node
// exerts on the element); the nodal equation is m a = f_ext - f_int.
#include <cstdint>
#include <vector>

#include "solver/fe/fe_model.hpp"

namespace occ::solver::fe {

// Everything of one block that changes in time.
struct BlockState {
    int points_per_element = 1;          // integration points (shells: in-plane x thickness)
    int history_per_point = 0;           // history_size(material, mode)
    std::vector<double> stress;          // 6 per point, element-major (the element's stress frame)
    std::vector<double> history;         // history_per_point per point
    std::vector<double> element_state;   // per element, formulation-specific (hourglass forces,
                                         // shell thickness, co-rotational frame ...): see the kernel
    int element_state_size = 0;          // doubles per element
    std::vector<double> force;           // 3 * nodes_per_element per element: f_int
    std::vector<double> moment;          // shells only (empty otherwise): 3 * nodes_per_element per element,
                                         // the internal nodal moments m_int (global frame), same layout and
                                         // assembly slots as force; m_int of a node is conjugate to its
                                         // angular velocity (FeState::omega): I domega/dt = m_ext - m_int
    std::vector<double> dt_crit;         // per element: stable step of its current state (s)
    std::vector<double> internal_energy; // per element: integral of stress power (J)
    std::vector<double> hourglass_energy;// per element: work of the hourglass forces (J)
    // Scratch for one batch (PointBatch arrays), sized for kBatch elements.
    std::vector<double> scratch;
};

constexpr int kBatch = 64;   // elements per batch: kernels see at most this many at once

// What a kernel reports about its batch.
struct BatchResult {
    int inverted = -1;           // index (within the block) of an element whose volume / area
                                 // became non-positive or non-finite; -1 none. The kernel stops there.
};

struct KernelContext {
    const FeModel& fe;
    const ElementBlock& block;
    const Part& part;
    const Material& material;
    const Property& property;
    const std::vector<FunctionXY>& functions;
    bool hourglass = true;       // CONTROL_FE_MODEL HOURGLASS
    double* scratch = nullptr;       // the calling thread's batch scratch (at least BlockState::scratch.size()
                                     // doubles); null: BlockState::scratch (single-threaded callers). Batches
                                     // of one block run on several threads: never write BlockState::scratch
                                     // when this is set.
    const double* omega = nullptr;   // 3 per node (all nodes): angular velocities at t_n+1/2 (FeState::omega);
                                     // shells read them (null: zero). The kernel signature carries only
                                     // translations, so fe::step sets this before element_forces.
};

// Sizes and zeroes the state of a block (stress, history, scratch, element_state) and sets
// the element state that depends on the initial geometry (shell thickness, reference
// frames). Allocates; called once by init.
void init_block_state(const KernelContext& ctx, const double* x0, BlockState& state);

// Elements [begin, end) of the block, end - begin <= kBatch. x, v: 3 per node (all nodes).
BatchResult element_forces(const KernelContext& ctx, int begin, int end, const double* x, const double* v,
                           double dt, BlockState& state);

// The stable (Courant) step of every element of the block in the geometry x with the
// initial modulus (check, and the constant time step of the run). Writes state.dt_crit.
void initial_time_steps(const KernelContext& ctx, const double* x, BlockState& state);

// The element's volume (solids), area x thickness (shells, membranes) or length x area
// (truss) in the geometry x: the lumped mass and the checks use it.
double element_volume(const KernelContext& ctx, int element, const double* x);

// ---- Element stress for output (OUTPUT_FE ELEMENT_STRESS=ON; the recorder calls it at output
// times only). Every element of the block, at the geometry x of the state (the one its stress
// belongs to: after a step, x(n+1)), kStressValues doubles per element into out:
//   [0, 6)   the Cauchy stress in the GLOBAL frame, Voigt xx yy zz xy yz zx (Pa), the mean over the
//            element's integration points weighted by their volume (eight-point hexahedra: det J at
//            the point; shells: the Gauss weights through the thickness, i.e. N / t, which is also
//            the mid-surface value of the stress's linear part)
//   [6, 12)  shells: the bottom surface (z = -t/2, opposite the normal e3 of shell.hpp) value of the
//            stress's linear part through the thickness (its L2 projection on 1 and z: exact for
//            elastic membrane + bending states, a smoothed value once layers yield); others: the mean
//   [12, 18) shells: the top surface (z = +t/2) value; others: the mean
//   [18]     the equivalent plastic strain (MATERIAL.ISOPLA), averaged like the stress; 0 otherwise
// The stored stress is brought to the global frame per formulation: solids without
// needs_stretch() keep it there (Jaumann, Hughes-Winget); with needs_stretch() (MOONEY_RIVLIN,
// FOAM) it is the unrotated sigma^ of F = R U, so sigma = R sigma^ R^T with R recomputed from the
// current nodes exactly as the kernel does; shells and membranes keep it in their co-rotational
// frame (rebuilt from x); trusses store the axial stress (sigma n n^T, n the current axis).
// Rigid and NULL parts: zeros. A degenerate shell frame: NaN. No allocation.
constexpr int kStressValues = 19;
void element_stress(const KernelContext& ctx, const double* x, const BlockState& state, double* out);

// Von Mises equivalent stress of a Voigt tensor (xx yy zz xy yz zx): sqrt(3 J2).
inline double von_mises(const double* s) {
    const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
    const double v = 0.5 * (a * a + b * b + c * c) + 3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
    return v > 0 ? __builtin_sqrt(v) : 0.0;
}

}  // namespace occ::solver::fe
