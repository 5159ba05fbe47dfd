#pragma once
// Shared by the solid-element tests: a deterministic random sequence (the tests must not depend
// on a library's RNG) and the materials they use.
#include <cstdint>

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

}  // namespace occ_test::solid
