#pragma once
/// @file
/// Potential energy U(q), the gravity vector g(q) = ∂U/∂q of eq. (1) in each paper, and its
/// Jacobian ∂g/∂q (the quantity bounded in Meza et al., eq. (10)).

#include "models/robot_model.h"

namespace robocert::models {

/// U(q) = −Σ_k m_k g⃗ · c_k(q) [J], with g⃗ the robot's gravity vector and c_k the centre of mass
/// of link k in the base frame. Zero when every centre of mass lies at the base's height.
template <typename T>
T PotentialEnergy(const RobotModel<T>& robot, const VectorX<T>& q);

/// g(q) = ∂U/∂q, size n [N·m or N]: the torques that hold the robot still against gravity.
/// g_j = −S_jᵀ (H_j × g⃗, M_j g⃗), with M_j and H_j the mass and first moment of links j…n−1.
template <typename T>
VectorX<T> Gravity(const RobotModel<T>& robot, const VectorX<T>& q);

/// ∂g/∂q (n × n, symmetric: the Hessian of U) [N·m/rad], in closed form: with
/// ∂H_j/∂q_i = ω_i × H_m + M_m v_i for m = max(i, j) and S_i = (ω_i, v_i),
/// ∂g_j/∂q_i = −(S_i ×m S_j)ᵀ W_j − S_jᵀ (∂H_j/∂q_i × g⃗, 0) for i ≤ j, and
/// −ω_j · (∂H_j/∂q_i × g⃗) for i > j, where W_j = (H_j × g⃗, M_j g⃗).
template <typename T>
MatrixX<T> GravityJacobian(const RobotModel<T>& robot, const VectorX<T>& q);

}  // namespace robocert::models
