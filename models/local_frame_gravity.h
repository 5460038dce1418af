#pragma once
/// @file
/// g(q) and ∂g/∂q computed in the links' own frames, for tight interval enclosures.
///
/// models/gravity.h computes about the base origin: terms like m₂·l₁·g₀ appear in several
/// products and cancel only in exact arithmetic, so interval evaluation over a box widens them
/// (the dependency problem). Here every quantity is expressed in the frame of the joint it
/// belongs to: for link j's frame L_j (origin on joint j's axis),
///   ĥ_j = m_j c_j + M_{j+1} p_{j,j+1} + R_{j,j+1} ĥ_{j+1}   (first moment of links j…n−1
///          about L_j's origin, in L_j; depends on q_{j+1}…q_{n−1} only),
///   γ_j = R_{j−1,j}ᵀ γ_{j−1}, γ_{−1} = g⃗            (gravity in L_j; depends on q_0…q_j),
///   w_j = a_j × ĥ_j (revolute) or M_j a_j (prismatic), a_j joint j's axis,
///   g_j = −w_j · γ_j,
///   ∂g_b/∂q_a = ∂g_a/∂q_b = −(a_a × R_{a,b} w_b) · γ_a for a ≤ b, a revolute (0 if prismatic),
/// with R_{a,b} the rotation of L_b in L_a (depends on q_{a+1}…q_b). Each product pairs
/// factors that depend on disjoint sets of joints, so intervals widen far less. In exact
/// arithmetic the results equal Gravity and GravityJacobian of gravity.h.

#include "models/robot_model.h"

namespace robocert::models {

/// g(q), size n [N·m or N], evaluated in local link frames (equal to Gravity in exact arithmetic).
template <typename T>
VectorX<T> LocalFrameGravity(const RobotModel<T>& robot, const VectorX<T>& q);

/// ∂g/∂q, n × n symmetric [N·m/rad], evaluated in local link frames (equal to GravityJacobian
/// in exact arithmetic).
template <typename T>
MatrixX<T> LocalFrameGravityJacobian(const RobotModel<T>& robot, const VectorX<T>& q);

}  // namespace robocert::models
