#pragma once
/// @file
/// M(q) computed in the links' own frames (composite-rigid-body algorithm in link coordinates,
/// Featherstone, Rigid Body Dynamics Algorithms, §6.2), for tight interval enclosures.
///
/// models/inertia.h works about the base origin: every link's inertia is moved there by the
/// parallel-axis theorem (terms m |c|² of a metre-long arm) and the large terms cancel only in
/// exact arithmetic, so intervals over a box of configurations blow up. Here, with L_j the frame
/// of link j (origin on joint j's axis, as in local_frame_gravity.h):
///   I^C_j = I_j + X_{j,j+1} I^C_{j+1}   (composite inertia of links j…n−1 about L_j's origin,
///            in L_j; depends on q_{j+1}…q_{n−1} only),
///   f_j = I^C_j s_j, s_j = (a_j, 0) revolute or (0, a_j) prismatic (constant in L_j),
///   M_jj = s_j · f_j, and M_ij = s_i · (X*_{i,j} f_j) for i < j, the force carried to L_i one
///            joint at a time (X*_{i,i+1} depends on q_{i+1} only).
/// q_0 never enters, so M is exactly independent of the first joint. In exact arithmetic the
/// result equals Inertia of inertia.h.

#include "models/robot_model.h"

namespace robocert::models {

/// M(q), n × n symmetric [kg·m², kg·m or kg], evaluated in local link frames.
template <typename T>
MatrixX<T> LocalFrameInertia(const RobotModel<T>& robot, const VectorX<T>& q);

}  // namespace robocert::models
