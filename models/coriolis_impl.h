#pragma once
/// @file
/// Bodies of the templates in coriolis.h. Include only from .cc files that instantiate them.

#include "models/coriolis.h"
#include "models/inertia_impl.h"

namespace robocert::models {

template <typename T>
std::vector<MatrixX<T>> Christoffel(const RobotModel<T>& robot, const VectorX<T>& q) {
  const int n = robot.dof();
  const std::vector<MatrixX<T>> D = InertiaDerivatives(robot, q);  // D[i](k, j) = ∂M_kj/∂q_i
  std::vector<MatrixX<T>> gamma(n, MatrixX<T>(n, n));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        const T value = T(0.5) * (D[i](k, j) + D[j](k, i) - D[k](i, j));
        gamma[k](i, j) = value;
        gamma[k](j, i) = value;
      }
    }
  }
  return gamma;
}

template <typename T>
MatrixX<T> Coriolis(const RobotModel<T>& robot, const VectorX<T>& q, const VectorX<T>& qd) {
  const int n = robot.dof();
  const std::vector<MatrixX<T>> gamma = Christoffel(robot, q);
  MatrixX<T> C(n, n);
  for (int k = 0; k < n; ++k) C.row(k) = (gamma[k].transpose() * qd).transpose();
  return C;
}

}  // namespace robocert::models
