#pragma once
// The per-formulation kernels behind elements.hpp's dispatch (internal to solver/fe).
// Each formulation file (solid8.cpp, shell.cpp, ...) defines its five functions.
#include "solver/fe/elements.hpp"

namespace occ::solver::fe::kernels {

#define OCC_FE_KERNEL(name)                                                                               \
    void init_##name(const KernelContext& ctx, const double* x0, BlockState& state);                      \
    BatchResult forces_##name(const KernelContext& ctx, int begin, int end, const double* x, const double* v, \
                              double dt, BlockState& state);                                              \
    void time_steps_##name(const KernelContext& ctx, const double* x, BlockState& state);                 \
    double volume_##name(const KernelContext& ctx, int element, const double* x);                       \
    void stress_##name(const KernelContext& ctx, const double* x, const BlockState& state, double* out);

OCC_FE_KERNEL(truss)
OCC_FE_KERNEL(membrane3)
OCC_FE_KERNEL(membrane4)
OCC_FE_KERNEL(shell3)
OCC_FE_KERNEL(shell4)
OCC_FE_KERNEL(solid8_reduced)
OCC_FE_KERNEL(solid8_full)
OCC_FE_KERNEL(tetra4)

#undef OCC_FE_KERNEL

}  // namespace occ::solver::fe::kernels
