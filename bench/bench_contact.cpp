// Contact geometry per pair test (solver/contact/geometry.hpp), as the multibody contact calls
// it at every integrator stage: an ellipsoid on a plane, two ellipsoids warm-started from the
// last normal (the normal case once a pair has been tested) and cold (first contact), and an
// FE node inside an ellipsoid. The pose turns a little between calls, as between stages.
#include <benchmark/benchmark.h>

#include <cmath>

#include "solver/contact/geometry.hpp"

namespace {

using namespace occ::solver;
namespace ct = occ::solver::contact;

Mat3 turned(int i) { return Eigen::AngleAxisd(1e-3 * (i % 1000), Vec3(0.3, 0.5, 0.8).normalized()).toRotationMatrix(); }

void BM_EllipsoidPlane(benchmark::State& bs) {
    const ct::Ellipsoid e{Vec3(0.1, 0.06, 0.05), static_cast<int>(bs.range(0))};
    int i = 0;
    for (auto _ : bs) {
        const ct::ContactPoint cp = ct::ellipsoid_plane(Vec3(0, 0, 0.045), turned(i++), e, Vec3(-1, -1, 0), Vec3(2, 0, 0),
                                                        Vec3(0, 2, 0));
        benchmark::DoNotOptimize(cp.penetration);
    }
}
BENCHMARK(BM_EllipsoidPlane)->Arg(2)->Arg(4);

void BM_EllipsoidEllipsoid(benchmark::State& bs) {
    const ct::Ellipsoid em{Vec3(0.1, 0.06, 0.05), static_cast<int>(bs.range(0))}, es{Vec3(0.08, 0.05, 0.05), 2};
    const bool warm = bs.range(1) != 0;
    Vec3 guess = Vec3::Zero();
    int i = 0;
    for (auto _ : bs) {
        const ct::ContactPoint cp = ct::ellipsoid_ellipsoid(Vec3::Zero(), turned(i), em, Vec3(0.16, 0.02, 0.01),
                                                            turned(3 * i), es, warm ? guess : Vec3::Zero());
        ++i;
        guess = cp.normal;
        benchmark::DoNotOptimize(cp.penetration);
    }
}
BENCHMARK(BM_EllipsoidEllipsoid)->Args({2, 1})->Args({4, 1})->Args({2, 0})->Args({4, 0});

void BM_PointInEllipsoid(benchmark::State& bs) {
    const ct::Ellipsoid e{Vec3(0.1, 0.06, 0.05), 2};
    Vec3 guess = Vec3::Zero();
    int i = 0;
    for (auto _ : bs) {
        const ct::ContactPoint cp = ct::point_in_ellipsoid(Vec3::Zero(), turned(i++), e, Vec3(0.05, 0.02, 0.01), guess);
        guess = cp.normal;
        benchmark::DoNotOptimize(cp.penetration);
    }
}
BENCHMARK(BM_PointInEllipsoid);

}  // namespace
