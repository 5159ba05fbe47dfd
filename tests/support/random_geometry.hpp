#pragma once
// Random rotations and directions, and a near-uniform lattice of directions, for the geometry
// tests (seeded generators: every run draws the same cases).
#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace occ_test {

// A rotation uniform over SO(3): a normalised Gaussian quaternion.
inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// A unit vector uniform over the sphere.
inline Eigen::Vector3d random_unit(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// Point i of an N-point Fibonacci lattice on the unit sphere (nearly uniform, spacing ~ sqrt(4 pi / N)).
inline Eigen::Vector3d fibonacci(int i, int N) {
    const double z = 1 - (2.0 * i + 1) / N, r = std::sqrt(1 - z * z), phi = i * M_PI * (3 - std::sqrt(5.0));
    return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace occ_test
