#pragma once
/// @file
/// The gravity regressor: g(q) = Y(q) π is linear in the links' first moments and masses, so
/// gravity identification and bounds on ĝ's error work on Y(q) and a parameter vector π.
/// The rotational inertias do not enter g and have no columns here.

#include <string>
#include <vector>

#include "models/robot_model.h"

namespace robocert::models {

/// Standard gravity parameters per link: four, in this order, each link k taking columns
/// 4k … 4k+3 of Y(q).
inline constexpr int kGravityParametersPerLink = 4;

/// π = (m₀c₀ₓ, m₀c₀ᵧ, m₀c₀𝓏, m₀, m₁c₁ₓ, …), size 4n: each link's first moment m_k c_k [kg·m]
/// in its own frame, then its mass m_k [kg].
template <typename T>
VectorX<T> GravityParameters(const RobotModel<T>& robot);

/// Y(q), n × 4n [N·m per kg·m or per kg; N per kg·m or kg for prismatic rows], with
/// g(q) = Y(q) · GravityParameters(robot) for every q. Row j, link k: zero for k < j, else
/// −S_jᵀ ((R_k e_i) × g⃗, 0) for the first moment's component i and −S_jᵀ (p_k × g⃗, g⃗) for the
/// mass, with S_j the motion of joint j and (R_k, p_k) the pose of link k in the base frame.
template <typename T>
MatrixX<T> GravityRegressor(const RobotModel<T>& robot, const VectorX<T>& q);

/// The names of π's entries, e.g. "m*c_x[link2]" and "m[link2]", in GravityParameters' order.
std::vector<std::string> GravityParameterNames(const RobotModel<double>& robot);

}  // namespace robocert::models
