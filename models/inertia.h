#pragma once
/// @file
/// The joint-space inertia matrix M(q) of eq. (1) in each paper, and its partial derivatives.

#include <vector>

#include "models/robot_model.h"

namespace robocert::models {

/// M(q), n × n, symmetric positive definite [kg·m², kg·m, kg], by the composite rigid-body
/// algorithm in the base frame: M_ij = S_jᵀ I^C_i S_i for j ≤ i, with S the joint motions and
/// I^C_i the composite inertia of links i…n−1. q has size n [rad or m].
template <typename T>
MatrixX<T> Inertia(const RobotModel<T>& robot, const VectorX<T>& q);

/// D_i = ∂M/∂q_i for i = 0…n−1, each n × n and symmetric. In closed form from the chain's
/// structure (for j ≤ k): ∂M_kj/∂q_i is 0 when i ≤ j (the subchain moves rigidly);
/// S_jᵀ (S_i ×* I^C_k S_k) when j < i ≤ k; and S_jᵀ (S_i ×* I^C_i S_k − I^C_i (S_i ×m S_k))
/// when k < i.
template <typename T>
std::vector<MatrixX<T>> InertiaDerivatives(const RobotModel<T>& robot, const VectorX<T>& q);

/// Kinetic energy ½ q̇ᵀ M(q) q̇ [J].
template <typename T>
T KineticEnergy(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd);

}  // namespace robocert::models
