#pragma once
// The highest frequency of an FE model (free, no supports) from a power iteration on M^-1 K
// with the element kernels themselves, independently of any step estimate: K u is the force
// after one step that moves the nodes (and shell rotations) by eps u from rest, and the
// mass-weighted Rayleigh quotient approaches omega_max^2 from below, so "dt_stable <= 2 /
// omega" checked with it cannot pass through a slow convergence.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fe/solid_util.hpp"
#include "solver/fe/fe.hpp"

namespace occ_test {

inline double highest_frequency(const occ::solver::fe::FeModel& model, int iterations) {
    namespace fe = occ::solver::fe;
    // K alone: the bulk viscosity is a damping (its forces grow with eps / h, not with eps)
    fe::FeModel m = model;
    for (fe::Property& p : m.properties) p.bulk_quadratic = p.bulk_linear = 0;
    static const std::vector<occ::solver::FunctionXY> none;
    const std::size_t n = static_cast<std::size_t>(m.node_count());
    const bool rot = !m.rot_inertia.empty();
    const std::size_t dofs = rot ? 6 : 3;
    auto mass = [&](std::size_t k) { return k % dofs < 3 ? m.mass[k / dofs] : m.rot_inertia[k / dofs]; };
    std::vector<double> u(dofs * n), y(dofs * n);
    solid::Rng rng;
    for (double& a : u) a = rng();
    for (std::size_t k = 0; k < u.size(); ++k)
        if (!(mass(k) > 0)) u[k] = 0;   // nodes without shells have no rotational inertia
    const double eps = 1e-8, h = 1e-7;
    double lambda = 0;
    fe::FeState w;
    for (int it = 0; it < iterations; ++it) {
        double norm = 0;
        for (std::size_t k = 0; k < u.size(); ++k) norm += u[k] * u[k] * mass(k);
        for (double& a : u) a /= std::sqrt(norm);
        fe::init(m, none, w);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < 3; ++c) {
                w.v[3 * i + c] = u[dofs * i + c] * eps / h;
                if (rot) w.omega[3 * i + c] = u[dofs * i + 3 + c] * eps / h;
            }
        fe::step(m, none, w, h);   // x = x0 + eps u: f_int = K eps u + O(eps^2)
        lambda = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t c = 0; c < dofs; ++c) {
                const std::size_t k = dofs * i + c;
                const double f = c < 3 ? w.f_int[3 * i + c] : w.moment_int[3 * i + c - 3];
                y[k] = mass(k) > 0 ? f / eps / mass(k) : 0;
                lambda += y[k] * u[k] * mass(k);
            }
        std::swap(u, y);
    }
    return std::sqrt(lambda);
}

}  // namespace occ_test
