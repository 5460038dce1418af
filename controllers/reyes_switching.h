#pragma once
/// @file
/// The sinh/tanh switching law (10) of Reyes et al., in joint space (J = I, R(θ) = I):
/// f_i = k_pi sinh(λ_i q̃_i) while |k_pi sinh(λ_i q̃_i)| < σ_i, else k_pi tanh(λ_i q̃_i);
/// τ = f − Kv q̇ + ĝ(q).

#include <optional>
#include <string>

#include "controllers/controller.h"
#include "models/robot_model.h"

namespace robocert::controllers {

/// Parameters of law (10), diagonal, in SI.
struct ReyesSwitchingParameters {
  Eigen::VectorXd Kp;      ///< [N·m], size n, > 0
  Eigen::VectorXd Kv;      ///< linear damping [N·m·s/rad], size n, > 0 (law (10) uses −Kv q̇)
  Eigen::VectorXd lambda;  ///< Λ [1/rad], size n, > 0
  Eigen::VectorXd sigma;   ///< σ⁺, the switching level of |k_pi sinh(λ_i q̃_i)| [N·m], size n, > 0
};

/// Empty when valid; else names `prefix`.kp, .kv, .lambda or .sigma.
std::string Validate(const ReyesSwitchingParameters& parameters, int n, const std::string& prefix);

/// Law (10) in joint space. The proportional term jumps (from σ_i down to k_pi tanh) where the
/// sinh branch reaches σ_i; each f_i depends on q̃_i only, so the potential U = Σ ∫₀^{q̃_i} f_i is
/// still continuous and positive definite, and V = ½q̇ᵀMq̇ + U does not increase.
class ReyesSwitching final : public Controller {
 public:
  /// @throws std::invalid_argument on invalid parameters.
  ReyesSwitching(ReyesSwitchingParameters parameters,
                 std::optional<models::RobotModel<double>> gravity_model, int n);

  std::string Name() const override { return "reyes-switching"; }
  int dof() const override { return static_cast<int>(parameters_.Kp.size()); }
  Eigen::VectorXd Torque(const ControllerInput& input) const override;

  /// The proportional term f(q̃) of (10) [N·m].
  Eigen::VectorXd Proportional(const Eigen::VectorXd& q_tilde) const;
  /// U = Σ ∫₀^{q̃_i} f_i(s) ds [J], in closed form on each branch.
  double Potential(const Eigen::VectorXd& q_tilde) const;

 private:
  ReyesSwitchingParameters parameters_;
  std::optional<models::RobotModel<double>> gravity_model_;
};

}  // namespace robocert::controllers
