#pragma once
/// @file
/// The simulator's plant: q̈ = M(q)⁻¹(τ − C(q, q̇)q̇ − g(q) − τ_f(q̇)), eq. (1) of each paper with
/// viscous and Coulomb friction, for doubles, without heap allocation per call. It computes the
/// same quantities as models::ForwardDynamics (composite rigid-body M, Newton–Euler bias, all in
/// the base frame) in a workspace it owns, because the simulator calls it millions of times.

#include <vector>

#include <Eigen/Core>

#include "models/robot_model.h"

namespace robocert::analysis {

/// Forward dynamics of one fixed robot. Not thread-safe (the workspace is mutable): give each
/// thread its own copy.
class PlantDynamics {
 public:
  /// @param coulomb_velocity_scale v_s > 0 replaces sign(q̇) in the Coulomb term by
  /// tanh(q̇/v_s) [rad/s]; 0 keeps the exact sign (models::FrictionTorques).
  explicit PlantDynamics(const models::RobotModel<double>& robot,
                         double coulomb_velocity_scale = 0.0);

  int dof() const { return n_; }
  /// Writes q̈ [rad/s²] for q [rad], q̇ [rad/s], τ [N·m], all of size n (raw arrays so the
  /// integrator's state can be used in place).
  void Acceleration(const double* q, const double* qd, const double* tau, double* qdd);
  const models::RobotModel<double>& robot() const { return robot_; }

 private:
  struct Body {
    Eigen::Matrix3d R;   // R_WL
    Eigen::Vector3d p;   // p_WL
    Eigen::Vector3d z;   // joint axis in W
    Eigen::Vector3d o;   // point on the joint axis in W
    Eigen::Vector3d Sw, Sv;  // joint motion S = (ω, v_O)
    double m{0.0};
    Eigen::Vector3d h;   // first moment about the base origin
    Eigen::Matrix3d I;   // rotational inertia about the base origin
    Eigen::Vector3d fn, ff;  // Newton–Euler force
    double mc{0.0};      // composite inertia
    Eigen::Vector3d hc;
    Eigen::Matrix3d Ic;
  };

  models::RobotModel<double> robot_;
  double coulomb_velocity_scale_;
  int n_;
  std::vector<Body> bodies_;
  std::vector<bool> identity_R_PJ_;
  Eigen::MatrixXd M_;  // M(q), then its Cholesky factor
  Eigen::VectorXd rhs_;
};

}  // namespace robocert::analysis
