#include "controllers/controller.h"

#include <stdexcept>
#include <string>

namespace robocert::controllers {

Eigen::VectorXd Controller::StateDerivative(const ControllerInput& /*input*/) const {
  return Eigen::VectorXd::Zero(state_size());
}

namespace {

// out = value, for an `out` that cannot resize: a law returning the wrong size is a bug.
void CopyChecked(const Eigen::VectorXd& value, Eigen::Ref<Eigen::VectorXd> out,
                 const std::string& what) {
  if (value.size() != out.size()) {
    throw std::logic_error(what + " has size " + std::to_string(value.size()) + ", expected " +
                           std::to_string(out.size()));
  }
  out = value;
}

}  // namespace

void Controller::TorqueInto(const ControllerInput& input, Eigen::Ref<Eigen::VectorXd> tau) const {
  CopyChecked(Torque(input), tau, Name() + ": the torque");
}

void Controller::StateDerivativeInto(const ControllerInput& input,
                                     Eigen::Ref<Eigen::VectorXd> z_dot) const {
  CopyChecked(StateDerivative(input), z_dot, Name() + ": the state derivative");
}

}  // namespace robocert::controllers
