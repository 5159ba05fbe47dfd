#include "solver/fe/fe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <omp.h>

namespace occ::solver::fe {

KernelContext kernel_context(const FeModel& fe, const std::vector<FunctionXY>& functions, int block) {
    const ElementBlock& b = fe.blocks[static_cast<std::size_t>(block)];
    const Part& part = fe.parts[static_cast<std::size_t>(b.part)];
    return KernelContext{fe,
                         b,
                         part,
                         fe.materials[static_cast<std::size_t>(part.material)],
                         fe.properties[static_cast<std::size_t>(part.property)],
                         functions,
                         fe.models.empty() ? true : fe.models[static_cast<std::size_t>(part.fe_model)].hourglass};
}

void compute_lumped_mass(FeModel& fe, const std::vector<FunctionXY>& functions) {
    fe.mass.assign(fe.node_ids.size(), 0.0);
    fe.added_mass.assign(fe.node_ids.size(), 0.0);
    for (int b = 0; b < static_cast<int>(fe.blocks.size()); ++b) {
        const KernelContext ctx = kernel_context(fe, functions, b);
        const int nn = nodes_per_element(ctx.block.formulation);
        const double share = ctx.material.density / nn;
        for (int e = 0; e < ctx.block.count; ++e) {
            const double m = share * element_volume(ctx, e, fe.x0.data());
            for (int k = 0; k < nn; ++k) fe.mass[static_cast<std::size_t>(ctx.block.nodes[static_cast<std::size_t>(e * nn + k)])] += m;
        }
    }
    compute_rotational_inertia(fe, functions);
}

void apply_mass_scaling(FeModel& fe, const std::vector<FunctionXY>& functions) {
    fe.added_mass.assign(fe.node_ids.size(), 0.0);
    for (int b = 0; b < static_cast<int>(fe.blocks.size()); ++b) {
        ElementBlock& blk = fe.blocks[static_cast<std::size_t>(b)];
        const KernelContext ctx = kernel_context(fe, functions, b);
        const FeModelInfo& info = fe.models[static_cast<std::size_t>(ctx.part.fe_model)];
        blk.mass_scale.clear();
        if (info.min_step <= 0 || ctx.part.rigid || blk.inert) continue;
        BlockState bs;
        init_block_state(ctx, fe.x0.data(), bs);
        initial_time_steps(ctx, fe.x0.data(), bs);
        const int nn = nodes_per_element(blk.formulation);
        std::vector<double> scale(static_cast<std::size_t>(blk.count), 1.0);
        bool any = false;
        for (int e = 0; e < blk.count; ++e) {
            const double dt = info.reduction_factor * bs.dt_crit[static_cast<std::size_t>(e)];
            if (!(dt < info.min_step)) continue;
            // dt ~ L / c ~ sqrt(density): the density factor that brings it to MIN_STEP.
            const double f = (info.min_step / dt) * (info.min_step / dt);
            scale[static_cast<std::size_t>(e)] = f;
            any = true;
            const double added = (f - 1) * ctx.material.density * element_volume(ctx, e, fe.x0.data()) / nn;
            for (int k = 0; k < nn; ++k) {
                const auto n = static_cast<std::size_t>(blk.nodes[static_cast<std::size_t>(e * nn + k)]);
                fe.added_mass[n] += added;
                fe.mass[n] += added;
            }
        }
        if (any) blk.mass_scale = std::move(scale);
    }
    compute_rotational_inertia(fe, functions);   // shell rotations scale with their elements' mass
}

double initial_stable_step(const FeModel& fe, const std::vector<FunctionXY>& functions, int* block, int* element) {
    double best = std::numeric_limits<double>::infinity();
    for (int b = 0; b < static_cast<int>(fe.blocks.size()); ++b) {
        const KernelContext ctx = kernel_context(fe, functions, b);
        if (ctx.part.rigid || ctx.block.inert) continue;
        BlockState bs;
        init_block_state(ctx, fe.x0.data(), bs);
        initial_time_steps(ctx, fe.x0.data(), bs);
        for (int e = 0; e < ctx.block.count; ++e)
            if (scaled_step(ctx.block, e, bs.dt_crit[static_cast<std::size_t>(e)]) < best) {
                best = scaled_step(ctx.block, e, bs.dt_crit[static_cast<std::size_t>(e)]);
                if (block) *block = b;
                if (element) *element = e;
            }
    }
    return best;
}

namespace {

int model_of_block(const FeModel& fe, int block) {
    return fe.parts[static_cast<std::size_t>(fe.blocks[static_cast<std::size_t>(block)].part)].fe_model;
}

// Per FE model: its contiguous node and batch ranges (the compiler numbers nodes and creates
// blocks one FE_MODEL after the other; a model built otherwise is a programming error).
void init_ranges(const FeModel& fe, FeState& st) {
    const int models = std::max<int>(1, static_cast<int>(fe.models.size()));
    st.ranges.assign(static_cast<std::size_t>(models), FeModelRange{});
    auto model_of_node = [&](std::size_t i) { return fe.node_model.empty() ? 0 : fe.node_model[i]; };
    auto model_of_batch = [&](std::size_t k) { return fe.models.empty() ? 0 : model_of_block(fe, st.batch_block[k]); };
    auto ranges = [&](std::size_t count, auto&& of, int FeModelRange::*begin, int FeModelRange::*end) {
        for (auto& r : st.ranges) r.*begin = r.*end = -1;
        int last = -1;
        for (std::size_t i = 0; i < count; ++i) {
            const int m = of(i);
            if (m < last) throw std::logic_error("fe::init: the FE models' nodes or blocks are not in model order");
            FeModelRange& r = st.ranges[static_cast<std::size_t>(m)];
            if (r.*begin < 0) r.*begin = static_cast<int>(i);
            r.*end = static_cast<int>(i) + 1;
            last = m;
        }
        int at = 0;   // empty ranges sit where the next model starts
        for (auto& r : st.ranges) {
            if (r.*begin < 0) r.*begin = r.*end = at;
            at = r.*end;
        }
    };
    ranges(fe.node_ids.size(), model_of_node, &FeModelRange::node_begin, &FeModelRange::node_end);
    ranges(st.batch_block.size(), model_of_batch, &FeModelRange::batch_begin, &FeModelRange::batch_end);
}

// The smallest step of FE model `model` (all: -1) from its batches' last values, then the
// smallest of all models (only the updated model's batches are scanned: a small stiff model
// that cycles often does not rescan a large soft one).
void update_stable_steps(FeState& st, int model) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < st.ranges.size(); ++m) {
        if (model >= 0 && static_cast<int>(m) != model) continue;
        FeModelRange& r = st.ranges[m];
        r.dt_stable = inf;
        r.dt_block = r.dt_element = -1;
        for (int i = r.batch_begin; i < r.batch_end; ++i) {
            const auto k = static_cast<std::size_t>(i);
            if (st.batch_dt[k] < r.dt_stable) {
                r.dt_stable = st.batch_dt[k];
                r.dt_block = st.batch_block[k];
                r.dt_element = st.batch_dt_element[k];
            }
        }
    }
    st.dt_stable = inf;
    for (const FeModelRange& r : st.ranges)
        if (r.dt_stable < st.dt_stable) {
            st.dt_stable = r.dt_stable;
            st.dt_stable_block = r.dt_block;
            st.dt_stable_element = r.dt_element;
        }
}

}  // namespace

void init(const FeModel& fe, const std::vector<FunctionXY>& functions, FeState& st) {
    const std::size_t n = fe.node_ids.size();
    st.x = fe.x0;
    st.v.assign(3 * n, 0.0);
    st.f_ext.assign(3 * n, 0.0);
    st.f_int.assign(3 * n, 0.0);
    st.prescribed.assign(n, 0);
    const bool rotations = !fe.rot_inertia.empty();
    st.omega.assign(rotations ? 3 * n : 0, 0.0);
    st.moment_ext.assign(rotations ? 3 * n : 0, 0.0);
    st.moment_int.assign(rotations ? 3 * n : 0, 0.0);
    for (std::size_t i = 0; i < n && i < fe.node_supported.size(); ++i) st.prescribed[i] = fe.node_supported[i];
    st.work_external = st.work_prescribed = 0;
    st.failed = false;
    st.failure.clear();
    st.failed_block = st.failed_element = st.failed_node = st.failed_rigid = -1;
    const std::size_t nr = fe.rigid_elements.size();
    st.rigid_c.assign(nr, Vec3::Zero());
    st.rigid_v.assign(nr, Vec3::Zero());
    st.rigid_l.assign(nr, Vec3::Zero());
    st.rigid_omega.assign(nr, Vec3::Zero());
    st.rigid_q.assign(nr, Eigen::Quaterniond::Identity());
    for (std::size_t r = 0; r < nr; ++r) st.rigid_c[r] = fe.rigid_elements[r].com0;

    st.blocks.assign(fe.blocks.size(), BlockState{});
    st.batch_block.clear();
    st.batch_begin.clear();
    std::vector<std::int32_t> count(n + 1, 0);
    for (int b = 0; b < static_cast<int>(fe.blocks.size()); ++b) {
        const KernelContext ctx = kernel_context(fe, functions, b);
        init_block_state(ctx, fe.x0.data(), st.blocks[static_cast<std::size_t>(b)]);
        initial_time_steps(ctx, fe.x0.data(), st.blocks[static_cast<std::size_t>(b)]);
        // Rigid and NULL-material parts move with their supports: no stress, no batches.
        for (int e = 0; !ctx.part.rigid && !ctx.block.inert && e < ctx.block.count; e += kBatch) {
            st.batch_block.push_back(b);
            st.batch_begin.push_back(e);
        }
        for (std::int32_t node : ctx.block.nodes) ++count[static_cast<std::size_t>(node) + 1];
    }
    std::size_t scratch = 0;
    for (const BlockState& b : st.blocks) scratch = std::max(scratch, b.scratch.size());
    st.thread_scratch.assign(static_cast<std::size_t>(std::max(1, st.threads)), std::vector<double>(scratch, 0.0));
    const std::size_t nb = st.batch_block.size();
    st.batch_dt.assign(nb, std::numeric_limits<double>::infinity());
    init_ranges(fe, st);
    st.batch_dt_element.assign(nb, -1);
    st.batch_inverted.assign(nb, -1);

    // Assembly map (CSR by node), slots in block then element order: the summation order
    // is fixed whatever the number of threads.
    for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
    st.assembly_first = count;
    st.assembly_block.assign(static_cast<std::size_t>(count[n]), 0);
    st.assembly_offset.assign(static_cast<std::size_t>(count[n]), 0);
    std::vector<std::int32_t> fill(count.begin(), count.end() - 1);
    for (int b = 0; b < static_cast<int>(fe.blocks.size()); ++b) {
        const ElementBlock& blk = fe.blocks[static_cast<std::size_t>(b)];
        const int nn = nodes_per_element(blk.formulation);
        for (int e = 0; e < blk.count; ++e)
            for (int k = 0; k < nn; ++k) {
                const auto node = static_cast<std::size_t>(blk.nodes[static_cast<std::size_t>(e * nn + k)]);
                const auto slot = static_cast<std::size_t>(fill[node]++);
                st.assembly_block[slot] = b;
                st.assembly_offset[slot] = 3 * (e * nn + k);
            }
    }
    // Stable steps of the initial geometry, per batch as update_forces keeps them.
    for (std::size_t k = 0; k < nb; ++k) {
        const auto b = static_cast<std::size_t>(st.batch_block[k]);
        const int begin = st.batch_begin[k], end = std::min(begin + kBatch, fe.blocks[b].count);
        for (int e = begin; e < end; ++e) {
            const double dte = scaled_step(fe.blocks[b], e, st.blocks[b].dt_crit[static_cast<std::size_t>(e)]);
            if (dte < st.batch_dt[k]) {
                st.batch_dt[k] = dte;
                st.batch_dt_element[k] = e;
            }
        }
    }
    update_stable_steps(st, -1);
}

void update_forces(const FeModel& fe, const std::vector<FunctionXY>& functions, FeState& st, double dt, int model) {
    const FeModelRange all{0, static_cast<int>(fe.node_ids.size()), 0, static_cast<int>(st.batch_block.size()), 0};
    const FeModelRange& range = model < 0 ? all : st.ranges[static_cast<std::size_t>(model)];
    const std::int64_t b0 = range.batch_begin, b1 = range.batch_end;
    // Elements: each batch writes only its own elements' slots.
#pragma omp parallel for schedule(static) num_threads(std::max(1, st.threads)) if (st.threads > 1)
    for (std::int64_t i = b0; i < b1; ++i) {
        const int b = st.batch_block[static_cast<std::size_t>(i)];
        const int begin = st.batch_begin[static_cast<std::size_t>(i)];
        KernelContext ctx = kernel_context(fe, functions, b);
        if (!st.omega.empty()) ctx.omega = st.omega.data();
        auto& scratch = st.thread_scratch[static_cast<std::size_t>(st.threads > 1 ? omp_get_thread_num() : 0)];
        if (!scratch.empty()) ctx.scratch = scratch.data();
        const int end = std::min(begin + kBatch, ctx.block.count);
        BlockState& bs = st.blocks[static_cast<std::size_t>(b)];
        const BatchResult r = element_forces(ctx, begin, end, st.x.data(), st.v.data(), dt, bs);
        st.batch_inverted[static_cast<std::size_t>(i)] = r.inverted;
        double best = std::numeric_limits<double>::infinity();
        int at = -1;
        for (int e = begin; e < end; ++e) {
            const double dte = scaled_step(ctx.block, e, bs.dt_crit[static_cast<std::size_t>(e)]);
            if (dte < best) {
                best = dte;
                at = e;
            }
        }
        st.batch_dt[static_cast<std::size_t>(i)] = best;
        st.batch_dt_element[static_cast<std::size_t>(i)] = at;
    }
    for (std::int64_t i = b0; i < b1; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (st.batch_inverted[k] >= 0 && !st.failed) {
            st.failed = true;
            st.failed_block = st.batch_block[k];
            st.failed_element = st.batch_inverted[k];
            st.failure = "inverted (its volume became zero or negative)";
        }
    }
    update_stable_steps(st, model);
    // Assembly by node, in the fixed slot order.
    const std::int64_t n0 = range.node_begin, n = range.node_end;
    bool finite = true;
#pragma omp parallel for schedule(static) num_threads(std::max(1, st.threads)) if (st.threads > 1) reduction(&& : finite)
    for (std::int64_t i = n0; i < n; ++i) {
        // node i's sum over its element slots, in the slots' fixed order
        auto assemble = [&](std::vector<double> BlockState::*field, double* out) {
            double a0 = 0, a1 = 0, a2 = 0;
            for (std::int32_t s = st.assembly_first[static_cast<std::size_t>(i)]; s < st.assembly_first[static_cast<std::size_t>(i) + 1]; ++s) {
                const std::vector<double>& v = st.blocks[static_cast<std::size_t>(st.assembly_block[static_cast<std::size_t>(s)])].*field;
                if (v.empty()) continue;   // blocks without rotations have no moments
                const double* f = v.data() + st.assembly_offset[static_cast<std::size_t>(s)];
                a0 += f[0];
                a1 += f[1];
                a2 += f[2];
            }
            out[0] = a0;
            out[1] = a1;
            out[2] = a2;
            return std::isfinite(a0 + a1 + a2);
        };
        finite = assemble(&BlockState::force, st.f_int.data() + 3 * i) && finite;
        // Shell moments through the same slots.
        if (!st.moment_int.empty()) finite = assemble(&BlockState::moment, st.moment_int.data() + 3 * i) && finite;
    }
    if (!finite && !st.failed) {
        for (std::int64_t i = n0; i < n; ++i)
            if (!std::isfinite(st.f_int[3 * i] + st.f_int[3 * i + 1] + st.f_int[3 * i + 2])) {
                st.failed = true;
                st.failed_node = static_cast<int>(i);
                st.failure = "the internal force became non-finite";
                // Name the first element on that node.
                const auto s = static_cast<std::size_t>(st.assembly_first[static_cast<std::size_t>(i)]);
                if (s < st.assembly_block.size() && static_cast<std::int32_t>(s) < st.assembly_first[static_cast<std::size_t>(i) + 1]) {
                    st.failed_block = st.assembly_block[s];
                    st.failed_element = st.assembly_offset[s] / (3 * nodes_per_element(fe.blocks[static_cast<std::size_t>(st.failed_block)].formulation));
                }
                break;
            }
    }
}

namespace {

bool in_rigid(const FeModel& fe, std::size_t node) { return !fe.node_rigid.empty() && fe.node_rigid[node] >= 0; }

// p rotated by the rotation vector th (Rodrigues; series near zero, where the closed form
// loses digits).
Vec3 rotate(const Vec3& th, const Vec3& p) {
    const double a2 = th.squaredNorm();
    double s, c;   // sin(a) / a, (1 - cos(a)) / a^2
    if (a2 < 1e-8) {
        s = 1 - a2 / 6;
        c = 0.5 - a2 / 24;
    } else {
        const double a = std::sqrt(a2);
        s = std::sin(a) / a;
        c = (1 - std::cos(a)) / a2;
    }
    const Vec3 t = th.cross(p);
    return p + s * t + c * th.cross(t);
}

Eigen::Quaterniond quaternion(const Vec3& th) {
    const double a2 = th.squaredNorm();
    if (a2 < 1e-8) {
        const double h = 0.5 - a2 / 48;   // sin(a/2) / a
        return Eigen::Quaterniond(1 - a2 / 8, h * th.x(), h * th.y(), h * th.z());
    }
    const double a = std::sqrt(a2), h = std::sin(a / 2) / a;
    return Eigen::Quaterniond(std::cos(a / 2), h * th.x(), h * th.y(), h * th.z());
}

// The free rigid elements' central-difference step, after the nodes' x update (their nodes'
// positions are then overwritten here). With F, M the resultant of f_ext - f_int (and the
// shell moments) over the nodes, M about the centre c(n):
//   V(n+1/2) = V(n-1/2) + dt F / m,  c(n+1) = c(n) + dt V(n+1/2)           (B.8 on the centre)
//   L(n+1/2) = L(n-1/2) + dt M                                            (spatial angular momentum)
// then the rotation R(n) -> R(n+1) = R(n) exp(th) of a torque-free body holding L(n+1/2),
// by the midpoint rule of Simo & Wong (1991) in the body frame (J the inertia about the centre):
//   P = R(n)^T L,  th = dt J^-1 (P + exp(-th) P) / 2                       (solved by iteration)
// It keeps L exactly and 1/2 P . J^-1 P exactly (exp(-th) P - P is orthogonal to th), so the
// kinetic energy changes only by the kick, dt M . J^-1 (L(n-1/2) + L(n+1/2)) / 2, as a node's
// changes by dt f . (v(n-1/2) + v(n+1/2)) / 2. The nodes go to c + R offset (the distances
// cannot drift) with the chord velocities (x(n+1) - x(n)) / dt: the kernels' mid-step
// geometry x - dt v / 2 then sees an exactly rigid motion (Hughes-Winget, D = 0), whose spin
// the shell nodes' omega take.
void rigid_step(const FeModel& fe, FeState& st, double dt, double& w_ext, int model) {
    const bool rotations = !st.omega.empty();
    for (std::size_t r = 0; r < fe.rigid_elements.size(); ++r) {
        const RigidElement& re = fe.rigid_elements[r];
        if (model >= 0 && re.fe_model != model) continue;
        if (!re.free || st.prescribed[static_cast<std::size_t>(re.nodes.front())]) continue;   // held
        const Mat3 R0 = st.rigid_q[r].toRotationMatrix();
        Vec3 F = Vec3::Zero(), M = Vec3::Zero(), Fe = Vec3::Zero(), Me = Vec3::Zero();
        for (std::size_t j = 0; j < re.nodes.size(); ++j) {
            const auto n = static_cast<std::size_t>(re.nodes[j]);
            const Vec3 arm = R0 * Vec3(re.offset[3 * j], re.offset[3 * j + 1], re.offset[3 * j + 2]);
            const Vec3 fe_(st.f_ext[3 * n], st.f_ext[3 * n + 1], st.f_ext[3 * n + 2]);
            const Vec3 f = fe_ - Vec3(st.f_int[3 * n], st.f_int[3 * n + 1], st.f_int[3 * n + 2]);
            F += f;
            Fe += fe_;
            M += arm.cross(f);
            Me += arm.cross(fe_);
            if (!rotations) continue;
            const Vec3 me(st.moment_ext[3 * n], st.moment_ext[3 * n + 1], st.moment_ext[3 * n + 2]);
            M += me - Vec3(st.moment_int[3 * n], st.moment_int[3 * n + 1], st.moment_int[3 * n + 2]);
            Me += me;
        }
        Vec3& V = st.rigid_v[r];
        Vec3& L = st.rigid_l[r];
        const Vec3 V_old = V;
        if (!st.mass_damping.empty()) {
            // B.7 with M alpha v, as the nodes (the settling phase: no work bookkeeping).
            const double a = st.mass_damping[static_cast<std::size_t>(re.fe_model)] * dt / 2;
            V = ((1 - a) * V + dt / re.mass * F) / (1 + a);
            L = ((1 - a) * L + dt * M) / (1 + a);
        } else {
            V += dt / re.mass * F;
            L += dt * M;
        }
        st.rigid_c[r] += dt * V;
        const Vec3 P = R0.transpose() * L;
        Vec3 th = dt * (re.inertia_inv * P);
        bool converged = false;
        for (int it = 0; it < 50 && !converged; ++it) {
            const Vec3 next = 0.5 * dt * (re.inertia_inv * (P + rotate(-th, P)));
            const double d = (next - th).norm();
            th = next;
            converged = d <= 1e-14 * th.norm();
        }
        if (!converged || !(th.norm() < 1)) {
            st.failed = true;
            st.failed_rigid = static_cast<int>(r);
            st.failure = converged ? "turns " + std::to_string(th.norm()) +
                                         " rad in one FE step (more than 1 rad): too fast for the step"
                                   : "its rotation update did not converge (turning " + std::to_string(th.norm()) +
                                         " rad in one FE step): too fast for the step";
            return;
        }
        st.rigid_q[r] = (st.rigid_q[r] * quaternion(th)).normalized();
        // The spin of the chord velocities about the mid-step geometry: the Cayley rate
        // 2 tan(|th| / 2) / dt of the step's rotation (the shell kernels compare their nodes'
        // omega with it; th / dt would bend them by (|th|^2 / 12) per step).
        const double a2 = th.squaredNorm(), a = std::sqrt(a2);
        const Vec3 w = (a2 < 1e-8 ? 1 + a2 / 12 : 2 * std::tan(a / 2) / a) / dt * (R0 * th);
        st.rigid_omega[r] = w;
        if (st.mass_damping.empty()) w_ext += dt * (0.5 * (V_old + V).dot(Fe) + w.dot(Me));
        const Mat3 R1 = st.rigid_q[r].toRotationMatrix();
        const Vec3& c1 = st.rigid_c[r];
        for (std::size_t j = 0; j < re.nodes.size(); ++j) {
            const auto n = static_cast<std::size_t>(re.nodes[j]);
            const Vec3 off(re.offset[3 * j], re.offset[3 * j + 1], re.offset[3 * j + 2]);
            const Vec3 x = c1 + R1 * off, v = V + (R1 - R0) * off / dt;
            for (int k = 0; k < 3; ++k) {
                st.x[3 * n + k] = x[k];
                st.v[3 * n + k] = v[k];
                if (rotations) st.omega[3 * n + k] = w[k];
            }
        }
    }
}

}  // namespace

void set_rigid_velocity(const FeModel& fe, FeState& st, int r, const Vec3& v, const Vec3& omega) {
    const auto i = static_cast<std::size_t>(r);
    const RigidElement& re = fe.rigid_elements[i];
    const Mat3 R = st.rigid_q[i].toRotationMatrix();
    st.rigid_v[i] = v;
    st.rigid_l[i] = R * (re.inertia * (R.transpose() * omega));
    st.rigid_omega[i] = omega;
    for (std::size_t j = 0; j < re.nodes.size(); ++j) {
        const auto n = static_cast<std::size_t>(re.nodes[j]);
        const Vec3 vn = v + omega.cross(R * Vec3(re.offset[3 * j], re.offset[3 * j + 1], re.offset[3 * j + 2]));
        for (int k = 0; k < 3; ++k) {
            st.v[3 * n + k] = vn[k];
            if (!st.omega.empty()) st.omega[3 * n + k] = omega[k];
        }
    }
}

Vec3 rigid_angular_velocity(const FeModel& fe, const FeState& st, int r) {
    const auto i = static_cast<std::size_t>(r);
    const Mat3 R = st.rigid_q[i].toRotationMatrix();
    return R * (fe.rigid_elements[i].inertia_inv * (R.transpose() * st.rigid_l[i]));
}

void step(const FeModel& fe, const std::vector<FunctionXY>& functions, FeState& st, double dt, int model) {
    if (st.failed) return;
    const std::size_t n0 = model < 0 ? 0 : static_cast<std::size_t>(st.ranges[static_cast<std::size_t>(model)].node_begin);
    const std::size_t n = model < 0 ? fe.node_ids.size()
                                    : static_cast<std::size_t>(st.ranges[static_cast<std::size_t>(model)].node_end);
    double w_ext = 0, w_pre = 0;
    for (std::size_t i = n0; i < n; ++i) {
        double* v = st.v.data() + 3 * i;
        const double* fe_ = st.f_ext.data() + 3 * i;
        const double* fi = st.f_int.data() + 3 * i;
        if (st.prescribed[i]) {
            // The node's motion is given: what it takes is the reaction f_int - f_ext (its
            // mass belongs to the body that drives it).
            // Half of the trapezoidal rule: f_int(n) now, f_int(n+1) after the kernels (below).
            for (int k = 0; k < 3; ++k) w_pre += dt * v[k] * (0.5 * fi[k] - fe_[k]);
            continue;
        }
        if (in_rigid(fe, i)) continue;   // rigid_step moves it
        const double m = fe.mass[i];
        if (!(m > 0)) continue;   // massless (NULL) nodes must be supported: check rejects them
        const double inv = dt / m;
        if (!st.mass_damping.empty()) {
            // B.7 with M alpha v: v(n+1/2) = ((1 - alpha dt / 2) v(n-1/2) + dt a) / (1 + alpha dt / 2),
            // the central difference of B.9 written with alpha in 1/s.
            const double a = st.mass_damping[static_cast<std::size_t>(fe.node_model[i])] * dt / 2;
            for (int k = 0; k < 3; ++k) v[k] = ((1 - a) * v[k] + inv * (fe_[k] - fi[k])) / (1 + a);
            continue;   // settling: no work bookkeeping (the energies restart at TIME_START)
        }
        for (int k = 0; k < 3; ++k) {
            // the work that changes the mid-step kinetic energy 1/2 m v^2 exactly: f_ext . the
            // step's mean velocity (v(n-1/2) + v(n+1/2)) / 2 (f . v(n+1/2) alone adds dt^2 f^2 / 2m a step)
            const double v_old = v[k];
            v[k] += inv * (fe_[k] - fi[k]);   // thesis eq. B.8
            w_ext += 0.5 * dt * (v_old + v[k]) * fe_[k];
        }
    }
    if (!st.omega.empty()) {
        // Shell rotations: the same central difference on the angular velocities.
        for (std::size_t i = n0; i < n; ++i) {
            double* w = st.omega.data() + 3 * i;
            const double* me = st.moment_ext.data() + 3 * i;
            const double* mi = st.moment_int.data() + 3 * i;
            if (st.prescribed[i]) {
                for (int k = 0; k < 3; ++k) w_pre += dt * w[k] * (0.5 * mi[k] - me[k]);
                continue;
            }
            if (in_rigid(fe, i)) continue;
            const double I = fe.rot_inertia[i];
            if (!(I > 0)) continue;
            for (int k = 0; k < 3; ++k) {
                const double w_old = w[k];
                w[k] += dt / I * (me[k] - mi[k]);
                w_ext += 0.5 * dt * (w_old + w[k]) * me[k];
            }
        }
    }
    for (std::size_t i = 3 * n0; i < 3 * n; ++i) st.x[i] += dt * st.v[i];
    if (!fe.rigid_elements.empty()) {
        rigid_step(fe, st, dt, w_ext, model);
        if (st.failed) return;
    }
    st.work_external += w_ext;
    st.time += dt;
    update_forces(fe, functions, st, dt, model);
    // The work through the prescribed nodes over the step, v(n+1/2) . (f_int(n) + f_int(n+1)) / 2
    // - f_ext: second order, as the kernels' midpoint internal energy (first order with f(n) alone).
    for (std::size_t i = n0; i < n; ++i) {
        if (!st.prescribed[i]) continue;
        const double* v = st.v.data() + 3 * i;
        const double* fi = st.f_int.data() + 3 * i;
        for (int k = 0; k < 3; ++k) w_pre += 0.5 * dt * v[k] * fi[k];
        if (st.omega.empty()) continue;
        const double* w = st.omega.data() + 3 * i;
        const double* mi = st.moment_int.data() + 3 * i;
        for (int k = 0; k < 3; ++k) w_pre += 0.5 * dt * w[k] * mi[k];
    }
    st.work_prescribed += w_pre;
}

void element_stress(const FeModel& fe, const std::vector<FunctionXY>& functions, const FeState& state, int block,
                    std::span<double> out) {
    const auto b = static_cast<std::size_t>(block);
    if (block < 0 || b >= fe.blocks.size() || b >= state.blocks.size())
        throw std::invalid_argument("element_stress: no block " + std::to_string(block));
    const std::size_t need = static_cast<std::size_t>(kStressValues) * static_cast<std::size_t>(fe.blocks[b].count);
    if (out.size() < need)
        throw std::invalid_argument("element_stress: block " + std::to_string(block) + " needs " +
                                    std::to_string(need) + " values, got " + std::to_string(out.size()));
    element_stress(kernel_context(fe, functions, block), state.x.data(), state.blocks[b], out.data());
}

FeEnergies energies(const FeModel& fe, const FeState& st) {
    FeEnergies e;
    for (std::size_t i = 0; i < fe.node_ids.size(); ++i) {
        if (st.prescribed[i] || in_rigid(fe, i)) continue;   // a rigid element's mass is its own (below)
        const double* v = st.v.data() + 3 * i;
        e.kinetic += 0.5 * fe.mass[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (!st.omega.empty()) {
            const double* w = st.omega.data() + 3 * i;
            e.kinetic += 0.5 * fe.rot_inertia[i] * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        }
    }
    for (std::size_t r = 0; r < fe.rigid_elements.size(); ++r) {
        const RigidElement& re = fe.rigid_elements[r];
        if (!re.free || st.prescribed[static_cast<std::size_t>(re.nodes.front())]) continue;
        // The kick's midpoint energy (rigid_step): with R(n+1), which the drift left it at.
        e.kinetic += 0.5 * re.mass * st.rigid_v[r].squaredNorm() +
                     0.5 * st.rigid_l[r].dot(rigid_angular_velocity(fe, st, static_cast<int>(r)));
    }
    for (const BlockState& b : st.blocks) {
        for (double w : b.internal_energy) e.internal += w;
        for (double w : b.hourglass_energy) e.hourglass += w;
    }
    e.work_external = st.work_external;
    e.work_prescribed = st.work_prescribed;
    return e;
}

}  // namespace occ::solver::fe
