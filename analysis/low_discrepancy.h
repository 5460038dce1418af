#pragma once
/// @file
/// Deterministic low-discrepancy points (Halton) and box corners: the starting points of the
/// multi-start searches, identical on every run and every machine.

#include <vector>

#include <Eigen/Core>

namespace robocert::analysis {

/// The index-th point (index ≥ 1) of the Halton sequence in [0, 1)^dims, bases the first dims
/// primes. @pre 1 ≤ dims ≤ 32.
Eigen::VectorXd HaltonPoint(int index, int dims);

/// The 2ⁿ corners of the box [lower, upper], in binary order (bit j set: upper in joint j).
std::vector<Eigen::VectorXd> BoxCorners(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

}  // namespace robocert::analysis
