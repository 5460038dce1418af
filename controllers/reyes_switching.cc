#include "controllers/reyes_switching.h"

#include <cmath>
#include <stdexcept>

#include "controllers/gain_checks.h"
#include "controllers/reyes_shape.h"
#include "models/gravity.h"

namespace robocert::controllers {

std::string Validate(const ReyesSwitchingParameters& parameters, int n, const std::string& prefix) {
  if (std::string m = CheckGains(parameters.Kp, n, prefix + ".kp", true); !m.empty()) return m;
  if (std::string m = CheckGains(parameters.Kv, n, prefix + ".kv", true); !m.empty()) return m;
  if (std::string m = CheckGains(parameters.lambda, n, prefix + ".lambda", true); !m.empty()) {
    return m;
  }
  return CheckGains(parameters.sigma, n, prefix + ".sigma", true);
}

ReyesSwitching::ReyesSwitching(ReyesSwitchingParameters parameters,
                               std::optional<models::RobotModel<double>> gravity_model, int n)
    : parameters_(std::move(parameters)), gravity_model_(std::move(gravity_model)) {
  if (const std::string m = Validate(parameters_, n, "reyes-switching"); !m.empty()) {
    throw std::invalid_argument(m);
  }
}

Eigen::VectorXd ReyesSwitching::Proportional(const Eigen::VectorXd& q_tilde) const {
  Eigen::VectorXd f(q_tilde.size());
  for (Eigen::Index i = 0; i < q_tilde.size(); ++i) {
    const double x = parameters_.lambda[i] * q_tilde[i];
    const double f_sinh = parameters_.Kp[i] * std::sinh(x);
    f[i] = std::abs(f_sinh) >= parameters_.sigma[i] ? parameters_.Kp[i] * std::tanh(x) : f_sinh;
  }
  return f;
}

Eigen::VectorXd ReyesSwitching::Torque(const ControllerInput& input) const {
  Eigen::VectorXd tau = Proportional(PositionError(input)) - parameters_.Kv.cwiseProduct(input.qd);
  if (gravity_model_) tau += models::Gravity(*gravity_model_, input.q);
  return tau;
}

double ReyesSwitching::Potential(const Eigen::VectorXd& q_tilde) const {
  double U = 0.0;
  for (Eigen::Index i = 0; i < q_tilde.size(); ++i) {
    const double k = parameters_.Kp[i];
    const double lambda = parameters_.lambda[i];
    const double x = lambda * std::abs(q_tilde[i]);
    const double x_switch = std::asinh(parameters_.sigma[i] / k);  // k sinh(x_switch) = σ
    if (x < x_switch) {
      U += k / lambda * ShapePotential(ReyesShape::kSinh, x);
    } else {
      U += k / lambda *
           (ShapePotential(ReyesShape::kSinh, x_switch) + ShapePotential(ReyesShape::kTanh, x) -
            ShapePotential(ReyesShape::kTanh, x_switch));
    }
  }
  return U;
}

}  // namespace robocert::controllers
