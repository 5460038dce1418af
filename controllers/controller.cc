#include "controllers/controller.h"

namespace robocert::controllers {

Eigen::VectorXd Controller::StateDerivative(const ControllerInput& /*input*/) const {
  return Eigen::VectorXd::Zero(state_size());
}

}  // namespace robocert::controllers
