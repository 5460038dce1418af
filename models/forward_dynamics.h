#pragma once
/// @file
/// Inverse dynamics τ = M q̈ + C q̇ + g (recursive Newton–Euler) and forward dynamics
/// q̈ = M⁻¹(τ − C q̇ − g − τ_f) of eq. (1), with the robot's joint friction τ_f.

#include "models/robot_model.h"

namespace robocert::models {

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) by the recursive Newton–Euler algorithm in the base frame,
/// O(n); friction is not included. All vectors have size n (SI).
template <typename T>
VectorX<T> InverseDynamics(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd,
                           const VectorX<T>& qdd);

/// C(q, q̇) q̇: the Coriolis and centripetal torques by one Newton–Euler pass without gravity
/// and acceleration, O(n) (equal to Coriolis(robot, q, q̇) * q̇, which is O(n³)) [N·m].
template <typename T>
VectorX<T> CoriolisTorques(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd);

/// C(q, q̇) q̇ + g(q): inverse dynamics at zero acceleration [N·m].
template <typename T>
VectorX<T> BiasTorques(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd);

/// τ_f = b q̇ + f_c sign(q̇) per joint, from the robot's viscous and Coulomb coefficients [N·m].
template <typename T>
VectorX<T> FrictionTorques(const RobotModel<T>& robot, const VectorX<T>& qd);

/// q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) − τ_f(q̇)) [rad/s²], solved by Cholesky (M is SPD).
/// Defined for double and Jet scalars (an interval solve would not be sharp).
template <typename T>
VectorX<T> ForwardDynamics(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd,
                           const VectorX<T>& tau);

}  // namespace robocert::models
