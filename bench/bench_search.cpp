// FE-FE contact search (solver/contact/search.hpp) on two contacting surfaces: a gently wavy
// sheet of quads (master, spacing 1) and a second sheet of nodes 0.3 above it (slave, offset
// half a spacing), N surface nodes in all (N / 2 each). Per size:
//   BM_SearchRebuild       one full build of the candidate list (boxes, grid, lookups);
//   BM_SearchUpdateIdle    update() when nothing has to be rebuilt (the displacement check);
//   BM_SearchRebuildCell   the build with the cell set to f times the segment size L (the
//                          automatic cell is 2.5 L), for choosing it.
// ns_per_node = the CPU time divided by N: constant for O(n), growing like log n for O(n log n);
// cand_per_slave, entries_per_seg (grid entries per master segment) and MB (the search's
// vectors) describe the build.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "solver/contact/search.hpp"

namespace {

namespace ct = occ::solver::contact;

struct Scene {
    std::vector<double> x;
    ct::SurfaceMesh master;
    std::vector<std::int32_t> slave;
};

const Scene& scene(int total_nodes) {
    static std::map<int, Scene> cache;
    auto it = cache.find(total_nodes);
    if (it != cache.end()) return it->second;
    Scene& s = cache[total_nodes];
    const int m = static_cast<int>(std::lround(std::sqrt(total_nodes / 2.0)));
    auto height = [](double i, double j) { return 0.5 * std::sin(0.05 * i) * std::cos(0.07 * j); };
    s.x.reserve(6 * static_cast<std::size_t>(m) * m);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) s.x.insert(s.x.end(), {double(i), double(j), height(i, j)});
    for (int j = 0; j + 1 < m; ++j)
        for (int i = 0; i + 1 < m; ++i) s.master.segments.push_back({j * m + i, j * m + i + 1, (j + 1) * m + i + 1, (j + 1) * m + i});
    ct::fill_nodes(s.master);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            s.slave.push_back(static_cast<std::int32_t>(s.x.size() / 3));
            s.x.insert(s.x.end(), {i + 0.5, j + 0.5, height(i + 0.5, j + 0.5) + 0.3});
        }
    return s;
}

// The thread's CPU time (ns): the machine is shared, and wall time would count the other jobs'
// preemption.
double cpu_ns() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e9 * double(t.tv_sec) + double(t.tv_nsec);
}

// ns_per_node from the loop's CPU time (a kInvert rate counter would print its unit as seconds).
void counters(benchmark::State& state, const ct::BucketSearch& bs, double nodes, double start) {
    const double ns = cpu_ns() - start;
    state.counters["nodes"] = nodes;
    state.counters["ns_per_node"] = ns / (double(state.iterations()) * nodes);
    state.counters["cand_per_slave"] = double(bs.candidate_count()) / bs.slave_count();
    state.counters["entries_per_seg"] = double(bs.grid_entries()) / bs.segment_count();
    state.counters["MB"] = bs.memory_bytes() / 1e6;
}

void BM_SearchRebuild(benchmark::State& state) {
    const Scene& s = scene(static_cast<int>(state.range(0)));
    ct::BucketSearch bs;
    bs.init(s.master, s.slave, false, {}, s.x.data());
    const double start = cpu_ns();
    for (auto _ : state) {
        bs.rebuild(s.x.data());
        benchmark::DoNotOptimize(bs.candidate_count());
    }
    counters(state, bs, double(s.x.size() / 3), start);
}

void BM_SearchUpdateIdle(benchmark::State& state) {
    const Scene& s = scene(static_cast<int>(state.range(0)));
    ct::BucketSearch bs;
    bs.init(s.master, s.slave, false, {}, s.x.data());
    const double start = cpu_ns();
    for (auto _ : state) benchmark::DoNotOptimize(bs.update(s.x.data()));
    counters(state, bs, double(s.x.size() / 3), start);
    if (bs.rebuilds() != 1) state.SkipWithError("update rebuilt with nothing moved");
}

void BM_SearchRebuildCell(benchmark::State& state) {
    const Scene& s = scene(static_cast<int>(state.range(0)));
    ct::BucketSearch probe;
    probe.init(s.master, s.slave, false, {}, s.x.data());
    ct::SearchParams p;
    p.cell = 0.1 * state.range(1) * probe.segment_size();
    ct::BucketSearch bs;
    bs.init(s.master, s.slave, false, p, s.x.data());
    const double start = cpu_ns();
    for (auto _ : state) {
        bs.rebuild(s.x.data());
        benchmark::DoNotOptimize(bs.candidate_count());
    }
    counters(state, bs, double(s.x.size() / 3), start);
}

void sizes(benchmark::internal::Benchmark* b) {
    for (int n : {10000, 30000, 100000, 300000, 1000000}) b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_SearchRebuild)->Apply(sizes);
BENCHMARK(BM_SearchUpdateIdle)->Apply(sizes);
BENCHMARK(BM_SearchRebuildCell)
    ->ArgsProduct({{300000}, {10, 15, 20, 25, 30, 40}})
    ->ArgNames({"nodes", "cell_x10"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
