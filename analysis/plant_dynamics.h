#pragma once
/// @file
/// The simulator's plant: q̈ = M(q)⁻¹(τ − C(q, q̇)q̇ − g(q) − τ_f(q̇)), eq. (1) of each paper with
/// viscous and Coulomb friction, for doubles, without heap allocation per call. It computes the
/// same quantities as models::ForwardDynamics (composite rigid-body M, Newton–Euler bias, all in
/// the base frame, from one forward-kinematics pass) in a workspace it owns, because the
/// simulator calls it millions of times.

#include <array>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "models/robot_model.h"

namespace robocert::analysis {

/// Forward dynamics of one fixed robot with N joints, N = Eigen::Dynamic for any number. The
/// fixed sizes (1 to 7, see kMaxFixedPlantDof) keep the workspace on the stack and let the
/// compiler unroll the recursions. Not thread-safe (the workspace is mutable): give each thread
/// its own copy.
template <int N>
class PlantDynamicsN {
 public:
  /// @param coulomb_velocity_scale v_s > 0 replaces sign(q̇) in the Coulomb term by
  /// tanh(q̇/v_s) [rad/s]; 0 keeps the exact sign (models::FrictionTorques).
  /// @throws std::invalid_argument when N is fixed and differs from robot.dof().
  explicit PlantDynamicsN(const models::RobotModel<double>& robot,
                          double coulomb_velocity_scale = 0.0);

  int dof() const { return n_; }
  /// Writes q̈ [rad/s²] for q [rad], q̇ [rad/s], τ [N·m], all of size n (raw arrays so the
  /// integrator's state can be used in place).
  /// @throws std::runtime_error when M(q) is not positive definite.
  void Acceleration(const double* q, const double* qd, const double* tau, double* qdd);
  /// Adds M(q)⁻¹ Δτ to qdd: the change of q̈ at the same state when τ changes by Δτ (q̈ is affine
  /// in τ). Reuses the factor of M from the last Acceleration call when that call had this very
  /// q (bitwise), and factors M(q) afresh otherwise.
  void AddAccelerationChange(const double* q, const double* delta_tau, double* qdd);
  const models::RobotModel<double>& robot() const { return robot_; }

 private:
  // Constants of joint i and its link, unpacked once.
  struct JointData {
    bool revolute{true};
    bool identity_R_PJ{true};
    int axis_index{-1};      // 0, 1, 2 when the axis is ±x, ±y, ±z; −1 otherwise
    double axis_sign{1.0};   // the sign of that coordinate axis
    Eigen::Matrix3d R_PJ;
    Eigen::Vector3d p_PJ;
    Eigen::Vector3d axis;
    double mass{0.0};
    Eigen::Vector3d com;
    Eigen::Matrix3d inertia;  // about the centre of mass, link frame
    bool diagonal_inertia{false};
    double viscous{0.0}, coulomb{0.0};
  };
  // A symmetric 3 × 3 matrix by its six entries (rotational inertias).
  struct Symmetric3 {
    double xx{0.0}, yy{0.0}, zz{0.0}, xy{0.0}, xz{0.0}, yz{0.0};
  };
  // The quantities of body i in the base frame W at the current q.
  struct Body {
    Eigen::Vector3d Sw, Sv;  // joint motion S = (ω, v_O)
    Eigen::Vector3d h;       // first moment about the base origin (m c)
    Symmetric3 I;            // rotational inertia about the base origin
    Eigen::Vector3d fn, ff;  // Newton–Euler force, then its sum over the subtree
    double mc{0.0};          // composite inertia of the subtree
    Eigen::Vector3d hc;
    Symmetric3 Ic;
  };
  template <typename T>
  using PerJoint = std::conditional_t<N == Eigen::Dynamic, std::vector<T>,
                                      std::array<T, static_cast<std::size_t>(N > 0 ? N : 1)>>;

  // n as a compile-time constant when N is fixed, so that the loops unroll.
  int size() const {
    if constexpr (N == Eigen::Dynamic) {
      return n_;
    } else {
      return N;
    }
  }
  void Kinematics(const double* q);  // S, h, I of every body from one forward pass
  void Composites();                 // the subtree inertias mc, hc, Ic
  void FactorInertia(const double* q);  // M = L Lᵀ from the composites, remembering q
  void Solve(double* x) const;          // x ← M⁻¹ x with the current factor

  models::RobotModel<double> robot_;
  double coulomb_velocity_scale_;
  int n_;
  PerJoint<JointData> joints_;
  PerJoint<Body> bodies_;
  Eigen::Matrix<double, N, 1> factored_q_;  // the q of the factor in L_
  bool factored_{false};
  Eigen::Matrix<double, N, N> L_;  // Cholesky factor of M(q), lower triangle
  Eigen::Matrix<double, N, 1> rhs_;
};

/// The largest n with a fixed-size PlantDynamicsN<n> (and fixed-size simulator loop).
inline constexpr int kMaxFixedPlantDof = 7;

/// Forward dynamics for any number of joints.
using PlantDynamics = PlantDynamicsN<Eigen::Dynamic>;

extern template class PlantDynamicsN<Eigen::Dynamic>;
extern template class PlantDynamicsN<1>;
extern template class PlantDynamicsN<2>;
extern template class PlantDynamicsN<3>;
extern template class PlantDynamicsN<4>;
extern template class PlantDynamicsN<5>;
extern template class PlantDynamicsN<6>;
extern template class PlantDynamicsN<7>;

}  // namespace robocert::analysis
