// Subcycling (thesis B.2) pays when the multibody step costs something next to the FE cycle:
// the 20-body benchmark tree (Runge-Kutta 4) with a block of one-point hexahedra supported on
// its pelvis. One iteration simulates the same interval, 10 FE steps:
//   BM_CoupledNoSubcycling: 10 multibody steps of one FE cycle each (h = dt_fe)
//   BM_CoupledSubcycling:   1 multibody step of ten FE cycles (h = 10 dt_fe)
// The ratio of the two is the saving; the FE block's size (elements) sets how much FE work
// the multibody steps are compared with.
#include <benchmark/benchmark.h>

#include <vector>

#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "solver/mb/example_models.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"

namespace {

using namespace occ::solver;

// The tree, with an nx x 4 x 4 block of rubber supported on body 0 (the pelvis) by its x = 0 face.
Model hybrid_model(int nx) {
    Model m = mb::dummy_tree_model(IntegrationMethod::RungeKutta4);
    m.accelerations.clear();   // no gravity: the benchmark runs long, and a falling, tumbling tree
                               // would crush the block; the cost per step does not depend on it
    // The block sits at the pelvis (its origin is at z = 1 in the tree).
    const fe::BoxMesh mesh = fe::box_mesh(nx, 4, 4, {0.01 * nx, 0.04, 0.04}, {0.0, -0.02, 1 - 0.02});
    fe::Material mat;
    mat.name = "/bench/rubber";
    mat.kind = fe::MaterialKind::IsoLin;
    mat.E = 5e6;
    mat.nu = 0.45;
    mat.density = 1100;
    m.fe = fe::single_block_model(mesh.x, mesh.hexa, fe::Formulation::Solid8Reduced, mat, fe::Property{});
    fe::Support s;
    s.body = 0;
    m.fe.node_supported.assign(static_cast<std::size_t>(m.fe.node_count()), 0);
    mb::MbState st;
    mb::init(m, st);
    for (int k = 0; k <= 4; ++k)
        for (int j = 0; j <= 4; ++j) {
            const int n = mesh.node(0, j, k);
            s.nodes.push_back(n);
            const Vec3 x(mesh.x[3 * n], mesh.x[3 * n + 1], mesh.x[3 * n + 2]);
            s.local.push_back(st.body_rot[0].transpose() * (x - st.body_pos[0]));
            m.fe.node_supported[static_cast<std::size_t>(n)] = 1;
        }
    m.fe.supports.push_back(std::move(s));
    return m;
}

void run(benchmark::State& bs, int cycles_per_step) {
    const int nx = static_cast<int>(bs.range(0));
    Model m = hybrid_model(nx);
    mb::MbState mbs;
    mb::init(m, mbs);
    mb::RestraintState rs;
    mb::init_restraints(m, mbs, rs);
    mbs.outputs = mb::Outputs::Kinematics;
    fe::FeState fes;
    fe::init(m.fe, m.functions, fes);
    // Below REDUCTION_FACTOR x the stable step with a margin, so that the stable step shrinking
    // a little as the block deforms does not add a cycle (the coupling never runs an unstable step).
    const double dt_fe = 0.85 * fes.dt_stable;   // 0.85 / 0.9: 5.5 % of margin
    const double h = dt_fe * cycles_per_step;
    m.control.time_step = h;
    Coupling c;
    init_coupling(m, mbs, fes, c, h);
    const int steps = 10 / cycles_per_step;
    for (auto _ : bs) {
        for (int i = 0; i < steps; ++i) {
            mb::clear_loads(mbs);
            apply_support_loads(m, mbs, c);
            mb::step_with_restraints(m, mbs, rs, h);
            advance_fe(m, mbs, fes, c, h);
        }
        benchmark::DoNotOptimize(fes.x.data());
    }
    if (fes.failed) bs.SkipWithError(fes.failure.c_str());
    bs.counters["elements"] = m.fe.blocks[0].count;
    bs.counters["cycles_per_step"] = c.cycles;
}

void BM_CoupledNoSubcycling(benchmark::State& s) { run(s, 1); }
void BM_CoupledSubcycling(benchmark::State& s) { run(s, 10); }

}  // namespace

BENCHMARK(BM_CoupledNoSubcycling)->Arg(16)->Arg(128);
BENCHMARK(BM_CoupledSubcycling)->Arg(16)->Arg(128);
