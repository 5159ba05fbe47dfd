#include "solver/fe/elements.hpp"

#include <algorithm>

#include "solver/fe/kernels.hpp"

namespace occ::solver::fe {

int nodes_per_element(Formulation f) {
    switch (f) {
        case Formulation::Truss: return 2;
        case Formulation::Membrane3:
        case Formulation::Shell3: return 3;
        case Formulation::Membrane4:
        case Formulation::Shell4:
        case Formulation::Tetra4: return 4;
        case Formulation::Solid8Reduced:
        case Formulation::Solid8Full: return 8;
    }
    return 0;
}

const char* formulation_name(Formulation f) {
    switch (f) {
        case Formulation::Truss: return "TRUSS";
        case Formulation::Membrane3: return "MEM3";
        case Formulation::Membrane4: return "MEM4";
        case Formulation::Shell3: return "SHELL3";
        case Formulation::Shell4: return "SHELL4";
        case Formulation::Solid8Reduced: return "SOLID8 (FULL_INT=OFF)";
        case Formulation::Solid8Full: return "SOLID8 (FULL_INT=ON)";
        case Formulation::Tetra4: return "SOLID8 on TETRA4";
    }
    return "?";
}

// One switch per entry point; the formulation is fixed per block, so this costs one
// branch per batch, not per element.
#define OCC_FE_DISPATCH(call)                                          \
    switch (ctx.block.formulation) {                                   \
        case Formulation::Truss: return kernels::call(truss);          \
        case Formulation::Membrane3: return kernels::call(membrane3);  \
        case Formulation::Membrane4: return kernels::call(membrane4);  \
        case Formulation::Shell3: return kernels::call(shell3);        \
        case Formulation::Shell4: return kernels::call(shell4);        \
        case Formulation::Solid8Reduced: return kernels::call(solid8_reduced); \
        case Formulation::Solid8Full: return kernels::call(solid8_full); \
        case Formulation::Tetra4: return kernels::call(tetra4);        \
    }

#define OCC_INIT(name) init_##name(ctx, x0, state)
#define OCC_FORCES(name) forces_##name(ctx, begin, end, x, v, dt, state)
#define OCC_STEPS(name) time_steps_##name(ctx, x, state)
#define OCC_VOLUME(name) volume_##name(ctx, element, x)
#define OCC_STRESS(name) stress_##name(ctx, x, state, out)

void init_block_state(const KernelContext& ctx, const double* x0, BlockState& state) { OCC_FE_DISPATCH(OCC_INIT) }

BatchResult element_forces(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                           BlockState& state) {
    OCC_FE_DISPATCH(OCC_FORCES)
    return {};
}

void initial_time_steps(const KernelContext& ctx, const double* x, BlockState& state) { OCC_FE_DISPATCH(OCC_STEPS) }

double element_volume(const KernelContext& ctx, int element, const double* x) {
    OCC_FE_DISPATCH(OCC_VOLUME)
    return 0;
}

void element_stress(const KernelContext& ctx, const double* x, const BlockState& state, double* out) {
    if (ctx.part.rigid) {   // rigid and NULL parts: no stress is computed
        std::fill(out, out + static_cast<std::ptrdiff_t>(kStressValues) * ctx.block.count, 0.0);
        return;
    }
    OCC_FE_DISPATCH(OCC_STRESS)
}

}  // namespace occ::solver::fe
