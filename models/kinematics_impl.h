#pragma once
/// @file
/// Bodies of the templates in kinematics.h. Include only from .cc files that instantiate them.

#include "models/kinematics.h"

namespace robocert::models {

/// k when `axis` is exactly ±e_k (exact zeros and a ±1), else −1: rotations about such an axis
/// are written with exact zeros and ones, so interval evaluation does not widen them.
template <typename T>
int CoordinateAxis(const Vector3<T>& axis) {
  for (int k = 0; k < 3; ++k) {
    if (IsExactly(axis[(k + 1) % 3], 0.0) && IsExactly(axis[(k + 2) % 3], 0.0) &&
        (IsExactly(axis[k], 1.0) || IsExactly(axis[k], -1.0)))
      return k;
  }
  return -1;
}

template <typename T>
Matrix3<T> AxisRotation(const Vector3<T>& axis, const T& q) {
  T s, c;
  SinCos(q, &s, &c);
  const T zero(0.0);
  const T one(1.0);
  if (const int k = CoordinateAxis(axis); k >= 0) {
    const int a = (k + 1) % 3;
    const int b = (k + 2) % 3;
    const T sk = IsExactly(axis[k], 1.0) ? s : T(-s);
    Matrix3<T> R;
    R.setConstant(zero);
    R(k, k) = one;
    R(a, a) = c;
    R(b, b) = c;
    R(a, b) = -sk;
    R(b, a) = sk;
    return R;
  }
  Matrix3<T> K;
  K << zero, -axis.z(), axis.y(), axis.z(), zero, -axis.x(), -axis.y(), axis.x(), zero;
  const Matrix3<T> K2 = K * K;
  return Matrix3<T>::Identity() + K * s + K2 * (one - c);
}

template <typename T>
ChainKinematics<T> ForwardKinematics(const RobotModel<T>& robot, const VectorX<T>& q) {
  const int n = robot.dof();
  ChainKinematics<T> fk;
  fk.R_WL.reserve(n);
  fk.p_WL.reserve(n);
  fk.axis_W.reserve(n);
  fk.origin_W.reserve(n);
  Matrix3<T> R_WP = Matrix3<T>::Identity();
  Vector3<T> p_WP = Vector3<T>::Zero();
  for (int i = 0; i < n; ++i) {
    const Joint<T>& joint = robot.joints[i];
    const Matrix3<T> R_WJ = R_WP * joint.R_PJ;
    const Vector3<T> p_WJ = p_WP + R_WP * joint.p_PJ;
    const Vector3<T> axis_W = R_WJ * joint.axis;
    Matrix3<T> R_WC = R_WJ;
    Vector3<T> p_WC = p_WJ;
    if (joint.type == JointType::kRevolute) {
      R_WC = R_WJ * AxisRotation(joint.axis, q[i]);
    } else {
      p_WC = p_WJ + axis_W * q[i];
    }
    fk.R_WL.push_back(R_WC);
    fk.p_WL.push_back(p_WC);
    fk.axis_W.push_back(axis_W);
    fk.origin_W.push_back(p_WJ);
    R_WP = R_WC;
    p_WP = p_WC;
  }
  return fk;
}

template <typename T>
Vector3<T> TipPosition(const RobotModel<T>& robot, const VectorX<T>& q) {
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  if (fk.p_WL.empty()) return robot.p_LT;
  return fk.p_WL.back() + fk.R_WL.back() * robot.p_LT;
}

template <typename T>
Matrix3<T> TipOrientation(const RobotModel<T>& robot, const VectorX<T>& q) {
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  if (fk.R_WL.empty()) return robot.R_LT;
  return fk.R_WL.back() * robot.R_LT;
}

template <typename T>
MatrixX<T> TipJacobian(const RobotModel<T>& robot, const VectorX<T>& q) {
  const int n = robot.dof();
  const ChainKinematics<T> fk = ForwardKinematics(robot, q);
  MatrixX<T> J(6, n);
  J.setConstant(T(0.0));
  if (n == 0) return J;
  const Vector3<T> p_WT = fk.p_WL.back() + fk.R_WL.back() * robot.p_LT;
  for (int j = 0; j < n; ++j) {
    const Vector3<T>& z = fk.axis_W[j];
    if (robot.joints[j].type == JointType::kRevolute) {
      J.template block<3, 1>(0, j) = z.cross(p_WT - fk.origin_W[j]);
      J.template block<3, 1>(3, j) = z;
    } else {
      J.template block<3, 1>(0, j) = z;
    }
  }
  return J;
}

}  // namespace robocert::models
