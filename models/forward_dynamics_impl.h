#pragma once
/// @file
/// Bodies of the templates in forward_dynamics.h. Include only from .cc files that instantiate
/// them.

#include <Eigen/Cholesky>

#include "models/chain_spatial.h"
#include "models/forward_dynamics.h"
#include "models/inertia_impl.h"

namespace robocert::models {

template <typename T>
VectorX<T> InverseDynamics(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd,
                           const VectorX<T>& qdd) {
  using namespace spatial;
  const int n = robot.dof();
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  std::vector<Motion<T>> S;
  std::vector<Force<T>> f;
  S.reserve(n);
  f.reserve(n);
  // Gravity enters as an upward acceleration of the base: a_0 = (0, −g⃗).
  Motion<T> v{Vector3<T>::Zero(), Vector3<T>::Zero()};
  Motion<T> a{Vector3<T>::Zero(), -robot.gravity};
  for (int i = 0; i < n; ++i) {
    S.push_back(JointMotion(robot, fk, i));
    const Motion<T> vJ = S[i] * qd[i];
    v = v + vJ;
    a = a + S[i] * qdd[i] + Cross(v, vJ);
    const SpatialInertia<T> I = LinkInertia(robot, fk, i);
    f.push_back(Apply(I, a) + Cross(v, Apply(I, v)));
  }
  VectorX<T> tau(n);
  for (int i = n - 1; i >= 0; --i) {
    if (i + 1 < n) f[i] = f[i] + f[i + 1];
    tau[i] = Dot(S[i], f[i]);
  }
  return tau;
}

template <typename T>
VectorX<T> BiasTorques(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd) {
  const VectorX<T> zero = VectorX<T>::Constant(robot.dof(), T(0.0));
  return InverseDynamics(robot, q, qd, zero);
}

template <typename T>
VectorX<T> FrictionTorques(const RobotModel<T>& robot, const VectorX<T>& qd) {
  VectorX<T> tau_f(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint<T>& joint = robot.joints[i];
    tau_f[i] = joint.viscous_friction * qd[i] + joint.coulomb_friction * Sign(qd[i]);
  }
  return tau_f;
}

template <typename T>
VectorX<T> ForwardDynamics(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd,
                           const VectorX<T>& tau) {
  const MatrixX<T> M = Inertia(robot, q);
  const VectorX<T> rhs = tau - BiasTorques(robot, q, qd) - FrictionTorques(robot, qd);
  return M.llt().solve(rhs);
}

}  // namespace robocert::models
