#include "controllers/reyes_family.h"

#include <stdexcept>

#include "controllers/gain_checks.h"
#include "models/gravity.h"

namespace robocert::controllers {

std::string Validate(const ReyesParameters& parameters, int n, const std::string& prefix) {
  if (std::string m = CheckGains(parameters.Kp, n, prefix + ".kp", true); !m.empty()) return m;
  if (std::string m = CheckGains(parameters.Kv, n, prefix + ".kv", true); !m.empty()) return m;
  if (std::string m = CheckGains(parameters.lambda, n, prefix + ".lambda", true); !m.empty()) {
    return m;
  }
  return CheckGains(parameters.lambda_v, n, prefix + ".lambda_v", true);
}

ReyesFamily::ReyesFamily(ReyesParameters parameters,
                         std::optional<models::RobotModel<double>> gravity_model, int n)
    : parameters_(std::move(parameters)), gravity_model_(std::move(gravity_model)) {
  if (const std::string m = Validate(parameters_, n, "reyes"); !m.empty()) {
    throw std::invalid_argument(m);
  }
}

Eigen::VectorXd ReyesFamily::Torque(const ControllerInput& input) const {
  Eigen::VectorXd tau(dof());
  TorqueInto(input, tau);
  return tau;
}

void ReyesFamily::TorqueInto(const ControllerInput& input, Eigen::Ref<Eigen::VectorXd> tau) const {
  // ReyesTorque<double> element by element, without its temporaries.
  const ReyesParameters& p = parameters_;
  for (int i = 0; i < dof(); ++i) {
    tau[i] = p.Kp[i] * Shape(p.shape, p.lambda[i] * (input.q_d[i] - input.q[i])) -
             p.Kv[i] * Shape(p.shape, p.lambda_v[i] * input.qd[i]);
  }
  if (gravity_model_) tau += models::Gravity(*gravity_model_, input.q);
}

double ReyesFamily::Potential(const Eigen::VectorXd& q_tilde) const {
  double U = 0.0;
  for (Eigen::Index i = 0; i < q_tilde.size(); ++i) {
    U += parameters_.Kp[i] / parameters_.lambda[i] *
         ShapePotential(parameters_.shape, parameters_.lambda[i] * q_tilde[i]);
  }
  return U;
}

Eigen::VectorXd ReyesFamily::TorqueBound() const {
  return (parameters_.Kp + parameters_.Kv) * ShapeBound(parameters_.shape);
}

}  // namespace robocert::controllers
