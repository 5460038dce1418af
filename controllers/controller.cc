#include "controllers/controller.h"

namespace robocert::controllers {

Eigen::VectorXd Controller::StateDerivative(const ControllerInput& /*input*/) const {
  return Eigen::VectorXd::Zero(state_size());
}

void Controller::TorqueInto(const ControllerInput& input, Eigen::Ref<Eigen::VectorXd> tau) const {
  tau = Torque(input);
}

void Controller::StateDerivativeInto(const ControllerInput& input,
                                     Eigen::Ref<Eigen::VectorXd> z_dot) const {
  if (state_size() > 0) z_dot = StateDerivative(input);
}

}  // namespace robocert::controllers
