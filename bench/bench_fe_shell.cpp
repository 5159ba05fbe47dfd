// Shell kernels: element-cycles per second on a ~100k element plate, one thread.
// design.md aims at 5 M element-cycles/s/core for four-node shells (200 ns per element).
//   BM_Shell4Kernel/3: Shell4 (Belytschko-Tsay), ISOLIN, 3 thickness points, the kernel alone
//   BM_Shell4Step/3/T: the same inside fe::step (nodal update, assembly of forces and moments), T threads
#include <benchmark/benchmark.h>

#include <cmath>

#include "solver/fe/elements.hpp"
#include "solver/fe/fe.hpp"
#include "tests/fe/shell_mesh.hpp"

namespace {

namespace fe = occ::solver::fe;
using namespace occ_test::shell;

constexpr int kSide = 316;   // 316 x 316 = 99 856 quads (twice that in triangles)

fe::FeModel bench_plate(fe::Formulation f, int points) {
    const int side = fe::nodes_per_element(f) == 4 ? kSide : static_cast<int>(kSide / std::sqrt(2.0));
    return plate(f, side, side, 1.0, 1.0, isolin(2.1e11, 0.3, 7850), property(0.002, points, 0.1), 0.2);
}

// A smooth, non-trivial motion: every element strains, bends and has hourglass content.
void motion(const fe::FeModel& m, std::vector<double>& v, std::vector<double>& w) {
    v.resize(m.x0.size());
    w.resize(m.x0.size());
    for (std::size_t i = 0; i < m.x0.size(); ++i) {
        v[i] = 1e-2 * std::sin(17.0 * m.x0[i - i % 3] + 5.0 * m.x0[i - i % 3 + 1] + static_cast<double>(i % 3));
        w[i] = 1e-1 * std::cos(11.0 * m.x0[i - i % 3 + 1] + static_cast<double>(i));
    }
}

void kernel(benchmark::State& state, fe::Formulation f) {
    const fe::FeModel m = bench_plate(f, static_cast<int>(state.range(0)));
    fe::BlockState bs;
    fe::KernelContext ctx = fe::kernel_context(m, {}, 0);
    fe::init_block_state(ctx, m.x0.data(), bs);
    std::vector<double> v, w;
    motion(m, v, w);
    ctx.omega = w.data();
    const double dt = 1e-7;
    const int n = ctx.block.count;
    for (auto _ : state) {
        for (int e = 0; e < n; e += fe::kBatch) {
            const fe::BatchResult r =
                fe::element_forces(ctx, e, std::min(e + fe::kBatch, n), m.x0.data(), v.data(), dt, bs);
            if (r.inverted >= 0) state.SkipWithError("inverted");
        }
        benchmark::DoNotOptimize(bs.force.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["elements"] = n;
    state.counters["ns_per_element"] =
        benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}

void step(benchmark::State& state, fe::Formulation f) {
    const fe::FeModel m = bench_plate(f, static_cast<int>(state.range(0)));
    fe::FeState st;
    st.threads = static_cast<int>(state.range(1));   // whole batches per thread (wall-clock time)
    fe::init(m, {}, st);
    std::vector<double> v, w;
    motion(m, v, w);
    st.v = v;
    if (!st.omega.empty()) st.omega = w;
    const double dt = 0.5 * st.dt_stable;
    const int n = m.blocks[0].count;
    for (auto _ : state) {
        fe::step(m, {}, st, dt);
        benchmark::DoNotOptimize(st.x.data());
    }
    if (st.failed) state.SkipWithError(st.failure.c_str());
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["elements"] = n;
    state.counters["ns_per_element"] =
        benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}

void BM_Shell4Kernel(benchmark::State& s) { kernel(s, fe::Formulation::Shell4); }
void BM_Shell4Step(benchmark::State& s) { step(s, fe::Formulation::Shell4); }
void BM_Shell3Kernel(benchmark::State& s) { kernel(s, fe::Formulation::Shell3); }
void BM_Membrane4Kernel(benchmark::State& s) { kernel(s, fe::Formulation::Membrane4); }
void BM_Membrane3Kernel(benchmark::State& s) { kernel(s, fe::Formulation::Membrane3); }

}  // namespace

BENCHMARK(BM_Shell4Kernel)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Shell4Step)->Args({3, 1})->Args({3, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Shell3Kernel)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Membrane4Kernel)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Membrane3Kernel)->Arg(1)->Unit(benchmark::kMillisecond);
