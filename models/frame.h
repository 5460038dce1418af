#pragma once
/// @file
/// Internal to the loaders: a rigid transform, composed left to right (X_AC = X_AB * X_BC).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace robocert::models {

/// The pose (R, p) of a frame in its parent.
struct Frame {
  Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d p{Eigen::Vector3d::Zero()};
  Frame operator*(const Frame& child) const { return {R * child.R, p + R * child.p}; }
};

}  // namespace robocert::models
