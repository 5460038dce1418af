#pragma once
/// @file
/// Bodies of the templates in gravity.h. Include only from .cc files that instantiate them.

#include "models/chain_spatial.h"
#include "models/gravity.h"
#include "models/kinematics_impl.h"

namespace robocert::models {

template <typename T>
T PotentialEnergy(const RobotModel<T>& robot, const VectorX<T>& q) {
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  T U(0.0);
  for (int k = 0; k < robot.dof(); ++k) {
    const Vector3<T> c = fk.p_WL[k] + fk.R_WL[k] * robot.links[k].com;
    U -= robot.links[k].mass * robot.gravity.dot(c);
  }
  return U;
}

template <typename T>
VectorX<T> Gravity(const RobotModel<T>& robot, const VectorX<T>& q) {
  using namespace spatial;
  const int n = robot.dof();
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  const std::vector<SpatialInertia<T>> composite = CompositeInertias(robot, fk);
  VectorX<T> g(n);
  for (int j = 0; j < n; ++j) {
    const Force<T> W{composite[j].h.cross(robot.gravity), robot.gravity * composite[j].m};
    g[j] = -Dot(JointMotion(robot, fk, j), W);
  }
  return g;
}

template <typename T>
MatrixX<T> GravityJacobian(const RobotModel<T>& robot, const VectorX<T>& q) {
  using namespace spatial;
  const int n = robot.dof();
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  const std::vector<SpatialInertia<T>> composite = CompositeInertias(robot, fk);
  std::vector<Motion<T>> S;
  for (int i = 0; i < n; ++i) S.push_back(JointMotion(robot, fk, i));
  const Vector3<T>& gv = robot.gravity;
  MatrixX<T> G(n, n);
  for (int j = 0; j < n; ++j) {
    const Force<T> W{composite[j].h.cross(gv), gv * composite[j].m};
    for (int i = 0; i < n; ++i) {
      const SpatialInertia<T>& moved = composite[std::max(i, j)];
      const Vector3<T> dH = S[i].w.cross(moved.h) + S[i].v * moved.m;  // ∂H_j/∂q_i
      const Vector3<T> dn = dH.cross(gv);
      if (i <= j) {
        G(j, i) = -(Dot(Cross(S[i], S[j]), W) + S[j].w.dot(dn));
      } else {
        G(j, i) = -S[j].w.dot(dn);
      }
    }
  }
  return G;
}

}  // namespace robocert::models
