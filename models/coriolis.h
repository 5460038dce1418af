#pragma once
/// @file
/// The Coriolis and centripetal matrix C(q, q̇) of eq. (1) in each paper, from Christoffel
/// symbols, so that Ṁ − 2C is skew-symmetric (Reyes et al., Property 1, eq. (2)).

#include <vector>

#include "models/robot_model.h"

namespace robocert::models {

/// Christoffel symbols of the first kind, Γ[k](i, j) = ½(∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k),
/// symmetric in i and j [kg·m²]. C(q, x)_kj = Σ_i Γ[k](i, j) x_i.
template <typename T>
std::vector<MatrixX<T>> Christoffel(const RobotModel<T>& robot, const VectorX<T>& q);

/// C(q, q̇), n × n, with C_kj = Σ_i Γ[k](i, j) q̇_i [kg·m²/s]. C(q, q̇) q̇ are the Coriolis and
/// centripetal torques, and q̇ᵀ(Ṁ − 2C)q̇ = 0.
template <typename T>
MatrixX<T> Coriolis(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd);

}  // namespace robocert::models
