// Solid element throughput: element-cycles per second of the one-point hexahedron
// (SOLID8 FULL_INT=OFF) with ISOLIN on a ~100k element block, one thread. design.md aims at
// 5 M element-cycles / s / core (200 ns per element). Counter time_per_element: CPU seconds per
// element and cycle (shown as e.g. 150n = 150 ns).
//   element_forces: the kernel alone over all batches (gather, stress, hourglass, scatter)
//   fe_step:        a full central-difference step (node update, kernels, assembly)
// The others (eight-point hexahedron, tetrahedron) for comparison.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_tools.hpp"

namespace {

namespace fe = occ::solver::fe;
const std::vector<occ::solver::FunctionXY> kNoFunctions;

fe::FeModel block_model(fe::Formulation f, int nx, int ny, int nz) {
    fe::BoxMesh m = fe::box_mesh(nx, ny, nz, {0.01 * nx, 0.01 * ny, 0.01 * nz});
    // a mild distortion, so no element is a perfect cube (no special-case arithmetic)
    for (std::size_t i = 0; i < m.x.size(); ++i) m.x[i] += 1e-4 * std::sin(1.7 * static_cast<double>(i));
    fe::Material mat;
    mat.name = "/bench/isolin";
    mat.kind = fe::MaterialKind::IsoLin;
    mat.E = 2e9;
    mat.nu = 0.3;
    mat.density = 1000;
    fe::Property p;
    p.full_integration = f == fe::Formulation::Solid8Full;
    const std::vector<std::int32_t> conn = f == fe::Formulation::Tetra4 ? fe::hexa_to_tetra(m.hexa, m.x) : m.hexa;
    return fe::single_block_model(m.x, conn, f, mat, p);
}

// Velocities of a smooth non-uniform field (strain and hourglass content).
void set_velocities(const fe::FeModel& model, std::vector<double>& v) {
    v.resize(model.x0.size());
    for (int i = 0; i < model.node_count(); ++i) {
        const double* x = model.x0.data() + 3 * i;
        v[3 * i] = 0.1 * std::sin(20 * x[1] + 3 * x[2]);
        v[3 * i + 1] = 0.1 * std::cos(15 * x[0] - 7 * x[2]);
        v[3 * i + 2] = 0.1 * std::sin(11 * x[0] + 9 * x[1]) + 0.01 * ((i % 2) ? 1 : -1);
    }
}

void element_forces(benchmark::State& bs, fe::Formulation f, int nx, int ny, int nz) {
    const fe::FeModel model = block_model(f, nx, ny, nz);
    const fe::KernelContext ctx = fe::kernel_context(model, kNoFunctions, 0);
    fe::BlockState st;
    fe::init_block_state(ctx, model.x0.data(), st);
    std::vector<double> v;
    set_velocities(model, v);
    const double dt = 1e-7;
    const int n = ctx.block.count;
    for (auto _ : bs) {
        for (int b = 0; b < n; b += fe::kBatch) {
            const fe::BatchResult r =
                fe::element_forces(ctx, b, std::min(b + fe::kBatch, n), model.x0.data(), v.data(), dt, st);
            if (r.inverted >= 0) bs.SkipWithError("inverted");
        }
        benchmark::DoNotOptimize(st.force.data());
    }
    bs.counters["elements"] = n;
    bs.counters["time_per_element"] = benchmark::Counter(
        static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// range(0): threads (whole batches per thread; wall-clock time, UseRealTime).
void fe_step(benchmark::State& bs, fe::Formulation f, int nx, int ny, int nz) {
    const fe::FeModel model = block_model(f, nx, ny, nz);
    fe::FeState st;
    st.threads = static_cast<int>(bs.range(0));
    fe::init(model, kNoFunctions, st);
    set_velocities(model, st.v);
    const double dt = 1e-3 * st.dt_stable;   // small: the state stays in the linear range for many iterations
    for (auto _ : bs) {
        fe::step(model, kNoFunctions, st, dt);
        benchmark::DoNotOptimize(st.f_int.data());
    }
    if (st.failed) bs.SkipWithError(st.failure.c_str());
    bs.counters["elements"] = model.blocks[0].count;
    bs.counters["time_per_element"] =
        benchmark::Counter(static_cast<double>(model.blocks[0].count),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// 50 x 50 x 40 = 100k hexahedra
void BM_Solid8ReducedElementForces(benchmark::State& s) {
    element_forces(s, fe::Formulation::Solid8Reduced, 50, 50, 40);
}
void BM_Solid8ReducedFeStep(benchmark::State& s) { fe_step(s, fe::Formulation::Solid8Reduced, 50, 50, 40); }
void BM_Solid8FullElementForces(benchmark::State& s) { element_forces(s, fe::Formulation::Solid8Full, 50, 50, 40); }
// 25 x 25 x 27 x 6 = 101k tetrahedra
void BM_Tetra4ElementForces(benchmark::State& s) { element_forces(s, fe::Formulation::Tetra4, 25, 25, 27); }

}  // namespace

BENCHMARK(BM_Solid8ReducedElementForces)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solid8ReducedFeStep)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solid8FullElementForces)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Tetra4ElementForces)->Unit(benchmark::kMillisecond);
