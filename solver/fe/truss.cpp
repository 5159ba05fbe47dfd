// TRUSS2 + PROPERTY.TRUSS (kernels.hpp): two-node axial element for large displacements.
//
// Co-rotational along its own axis n = (x2 - x1) / L: the axial rate of deformation at the
// mid-step geometry (x - dt/2 v, where a rigid rotation gives exactly zero stretching),
//   D_xx = n . (v2 - v1) / L,
// advances the Cauchy stress through the material (StressMode::Uniaxial); the internal force
// at x(n+1) is f2 = -f1 = sigma A n. The cross-section area A stays constant (AREA of the
// deck: no Poisson thinning), so sigma A is the axial force. Stable step L / c with
// c = sqrt(M / rho) (thesis eq. B.11-B.12), times the damping factor of B.22.
// element_state: the initial length (to call a truss of zero length degenerate).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "parser/deck.hpp"
#include "solver/fe/kernels.hpp"

namespace occ::solver::fe::kernels {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCollapsed = 1e-9;   // a truss shorter than this times its initial length has collapsed

inline double length(const double* a, const double* b, double* n) {
    double l2 = 0;
    for (int k = 0; k < 3; ++k) {
        n[k] = b[k] - a[k];
        l2 += n[k] * n[k];
    }
    const double l = std::sqrt(l2);
    for (int k = 0; k < 3; ++k) n[k] /= l;
    return l;
}

inline double damped(double dte, double r) { return r > 0 ? dte * (std::sqrt(1 + r * r) - r) : dte; }
inline double courant(double L, double M, double rho) { return M > 0 && rho > 0 ? L / std::sqrt(M / rho) : kInf; }

}  // namespace

void init_truss(const KernelContext& ctx, const double* x0, BlockState& st) {
    if (!(ctx.property.area > 0))
        throw parser::DeckError("PART \"" + ctx.part.name + "\" (TRUSS): AREA must be positive", ctx.property.loc);
    if (needs_stretch(ctx.material))
        throw parser::DeckError("PART \"" + ctx.part.name + "\" (TRUSS): the material \"" + ctx.material.name +
                                    "\" needs the stretch tensor, which the truss kernel does not compute",
                                ctx.property.loc);
    const auto count = static_cast<std::size_t>(ctx.block.count);
    st.points_per_element = 1;
    st.history_per_point = history_size(ctx.material, StressMode::Uniaxial);
    st.stress.assign(6 * count, 0.0);
    st.history.assign(count * static_cast<std::size_t>(st.history_per_point), 0.0);
    st.element_state_size = 1;
    st.element_state.assign(count, 0.0);
    st.force.assign(6 * count, 0.0);
    st.moment.clear();
    st.dt_crit.assign(count, kInf);
    st.internal_energy.assign(count, 0.0);
    st.hourglass_energy.assign(count, 0.0);
    st.scratch.clear();   // batch scratch on the kernel's stack (batches may run on several threads)
    for (std::size_t e = 0; e < count; ++e) {
        double n[3];
        st.element_state[e] = length(x0 + 3 * ctx.block.nodes[2 * e], x0 + 3 * ctx.block.nodes[2 * e + 1], n);
    }
}

BatchResult forces_truss(const KernelContext& ctx, int begin, int end, const double* x, const double* v, double dt,
                         BlockState& st) {
    const double A = ctx.property.area, rho = ctx.material.density;
    const bool damped_mat = ctx.material.damping != DampMethod::None && ctx.material.damp_coef > 0;
    const double M0 = damped_mat ? initial_modulus(ctx.material, ctx.functions, StressMode::Uniaxial) : 0;
    const int hist = st.history_per_point;
    double D[6 * kBatch], modulus[kBatch], ratio[kBatch], dte[kBatch], lmid[kBatch], p_old[kBatch];
    for (int e = begin; e < end; ++e) {
        const int j = e - begin;
        const std::int32_t* nd = ctx.block.nodes.data() + 2 * static_cast<std::size_t>(e);
        const double *x1 = x + 3 * nd[0], *x2 = x + 3 * nd[1], *v1 = v + 3 * nd[0], *v2 = v + 3 * nd[1];
        double a[3], b[3], n[3];
        for (int k = 0; k < 3; ++k) {
            a[k] = x1[k] - 0.5 * dt * v1[k];
            b[k] = x2[k] - 0.5 * dt * v2[k];
        }
        const double L = length(a, b, n);
        if (!(L > kCollapsed * st.element_state[static_cast<std::size_t>(e)])) return {e};
        const double rate = (n[0] * (v2[0] - v1[0]) + n[1] * (v2[1] - v1[1]) + n[2] * (v2[2] - v1[2])) / L;
        double* d = D + 6 * j;
        d[0] = rate;
        d[1] = d[2] = d[3] = d[4] = d[5] = 0;
        lmid[j] = L;
        p_old[j] = st.stress[6 * static_cast<std::size_t>(e)] * rate;
        if (damped_mat) dte[j] = courant(L, M0, rho);
    }
    PointBatch pb;
    pb.n = end - begin;
    pb.dt = dt;
    pb.mode = StressMode::Uniaxial;
    pb.D = D;
    pb.dt_element = damped_mat ? dte : nullptr;
    pb.stress = st.stress.data() + 6 * static_cast<std::size_t>(begin);
    pb.history = hist > 0 ? st.history.data() + static_cast<std::size_t>(begin) * hist : nullptr;
    pb.modulus = modulus;
    pb.damping_ratio = ratio;
    update_stress(ctx.material, ctx.functions, pb);
    for (int e = begin; e < end; ++e) {
        const int j = e - begin;
        const std::int32_t* nd = ctx.block.nodes.data() + 2 * static_cast<std::size_t>(e);
        double n[3];
        const double L = length(x + 3 * nd[0], x + 3 * nd[1], n);
        if (!(L > kCollapsed * st.element_state[static_cast<std::size_t>(e)])) return {e};
        const double s = st.stress[6 * static_cast<std::size_t>(e)];
        st.internal_energy[static_cast<std::size_t>(e)] += 0.5 * dt * A * lmid[j] * (p_old[j] + s * D[6 * j]);
        double* f = st.force.data() + 6 * static_cast<std::size_t>(e);
        for (int k = 0; k < 3; ++k) {
            f[3 + k] = s * A * n[k];
            f[k] = -f[3 + k];
        }
        st.dt_crit[static_cast<std::size_t>(e)] = damped(courant(L, modulus[j], rho), ratio[j]);
    }
    return {};
}

void time_steps_truss(const KernelContext& ctx, const double* x, BlockState& st) {
    const double M = initial_modulus(ctx.material, ctx.functions, StressMode::Uniaxial);
    const Material& m = ctx.material;
    st.dt_crit.assign(static_cast<std::size_t>(ctx.block.count), kInf);
    for (int e = 0; e < ctx.block.count; ++e) {
        double n[3];
        const double L = length(x + 3 * ctx.block.nodes[2 * static_cast<std::size_t>(e)],
                                x + 3 * ctx.block.nodes[2 * static_cast<std::size_t>(e) + 1], n);
        const double dte = courant(L, M, m.density);
        // B.22 with r = gamma / (E dt_e): d (B.20) or d / dt_e (B.21).
        double r = 0;
        if (m.damping != DampMethod::None && m.damp_coef > 0)
            r = m.damping == DampMethod::ElementStep ? m.damp_coef : (dte > 0 ? m.damp_coef / dte : 0);
        st.dt_crit[static_cast<std::size_t>(e)] = damped(dte, r);
    }
}

double volume_truss(const KernelContext& ctx, int element, const double* x) {
    double n[3];
    const double L = length(x + 3 * ctx.block.nodes[2 * static_cast<std::size_t>(element)],
                            x + 3 * ctx.block.nodes[2 * static_cast<std::size_t>(element) + 1], n);
    return std::isfinite(L) ? L * ctx.property.area : 0;
}

// The axial stress s as the global tensor s n n^T (n the current axis); ISOPLA: its plastic strain.
void stress_truss(const KernelContext& ctx, const double* x, const BlockState& st, double* out) {
    const int hist = st.history_per_point;
    const bool plastic = ctx.material.kind == MaterialKind::IsoPla && hist > 0;
    for (int e = 0; e < ctx.block.count; ++e) {
        double* o = out + static_cast<std::ptrdiff_t>(kStressValues) * e;
        double n[3];
        length(x + 3 * ctx.block.nodes[2 * static_cast<std::size_t>(e)],
               x + 3 * ctx.block.nodes[2 * static_cast<std::size_t>(e) + 1], n);
        const double s = st.stress[6 * static_cast<std::size_t>(e)];
        const double g[6] = {s * n[0] * n[0], s * n[1] * n[1], s * n[2] * n[2],
                             s * n[0] * n[1], s * n[1] * n[2], s * n[2] * n[0]};
        for (int k = 0; k < 6; ++k) o[k] = o[6 + k] = o[12 + k] = g[k];
        o[18] = plastic ? st.history[static_cast<std::size_t>(e) * hist] : 0.0;
    }
}

}  // namespace occ::solver::fe::kernels
