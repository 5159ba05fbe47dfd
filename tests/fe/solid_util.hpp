#pragma once
// Shared by the solid-element tests: a deterministic random sequence (the tests must not depend
// on a library's RNG) and the materials they use.
#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Dense>
#include <vector>

#include "solver/fe/elements.hpp"
#include "solver/fe/fe_model.hpp"
#include "solver/fe/material.hpp"

namespace occ_test::solid {

namespace fe = occ::solver::fe;

// Deterministic uniform numbers in [-1, 1] (xorshift64).
struct Rng {
    std::uint64_t s = 0x9E3779B97F4A7C15ull;
    double operator()() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        return static_cast<double>(s >> 11) / static_cast<double>(1ull << 52) - 1.0;
    }
};

inline fe::Material isolin(double E, double nu, double rho) {
    fe::Material m;
    m.name = "/test/isolin";
    m.kind = fe::MaterialKind::IsoLin;
    m.density = rho;
    m.E = E;
    m.nu = nu;
    return m;
}

// E: the small-strain modulus of A, B, NU (mu0 = 2 (A + B)).
// The foam of thesis figure B.3's shape (elastic to 5 %, plateau, densification): nominal
// stress (Pa) against log strain, density 360 (the pelvis flesh's), LOAD_FUNC function 0.
inline occ::solver::FunctionXY figure_b3_curve() {
    return {"foam", {-2.0, -1.2, -0.6, -0.05, 0.0}, {-16e6, -1.0e6, -0.2e6, -0.1e6, 0.0}};
}
inline fe::Material figure_b3_foam() {
    fe::Material m;
    m.name = "/test/foam";
    m.kind = fe::MaterialKind::Foam;
    m.density = 360;
    m.load_function = 0;
    return m;
}

inline fe::Material mooney_rivlin(double A, double B, double nu, double rho) {
    fe::Material m;
    m.name = "/test/mooney_rivlin";
    m.kind = fe::MaterialKind::MooneyRivlin;
    m.density = rho;
    m.mr_a = A;
    m.mr_b = B;
    m.nu = nu;
    m.E = 4 * (A + B) * (1 + nu);
    return m;
}

// Principal Cauchy stresses of W = A (I1 - 3) + B (I2 - 3) + C (I3^-2 - 1) + D (I3 - 1)^2
// (thesis eq. B.23-B.28) for F = diag(l1, l2, l2): sigma_i = 2 / J [(W1 + I1 W2) l_i^2 - W2 l_i^4
// + I3 W3], written here from the strain energy, independently of the material kernel.
inline std::array<double, 2> mr_principal(double A, double B, double nu, double l1, double l2) {
    const double C = 0.5 * A + B, Dp = (A * (5 * nu - 2) + B * (11 * nu - 5)) / (2 * (1 - 2 * nu));
    const double c1 = l1 * l1, c2 = l2 * l2;
    const double I1 = c1 + 2 * c2, I3 = c1 * c2 * c2, J = std::sqrt(I3);
    const double W3 = -2 * C / (I3 * I3 * I3) + 2 * Dp * (I3 - 1);
    auto s = [&](double c) { return 2 / J * ((A + I1 * B) * c - B * c * c + I3 * W3); };
    return {s(c1), s(c2)};
}

// Moves every node of `m` to F X0 over one step dt (x and v: positions and the velocities that
// get there) and evaluates element 0 of the kernel context; returns its inverted index (-1: none).
inline int deform_element_to(const fe::FeModel& m, const fe::KernelContext& ctx, fe::BlockState& bs,
                             std::vector<double>& x, std::vector<double>& v, const Eigen::Matrix3d& F, double dt) {
    for (int i = 0; i < m.node_count(); ++i) {
        const Eigen::Vector3d p = F * Eigen::Vector3d(m.x0[3 * i], m.x0[3 * i + 1], m.x0[3 * i + 2]);
        for (int k = 0; k < 3; ++k) {
            v[3 * i + k] = (p(k) - x[3 * i + k]) / dt;
            x[3 * i + k] = p(k);
        }
    }
    return fe::element_forces(ctx, 0, 1, x.data(), v.data(), dt, bs).inverted;
}

}  // namespace occ_test::solid
