#include "controllers/fuzzy_pid.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace robocert::controllers {

std::string Validate(const FuzzyPidParameters& parameters, int n, const std::string& prefix) {
  if (!std::isfinite(parameters.alpha) || parameters.alpha <= 0.0) {
    std::ostringstream out;
    out << prefix << ".alpha = " << parameters.alpha << ": must be a finite number > 0 [1/s]";
    return out.str();
  }
  if (static_cast<int>(parameters.joints.size()) != n) {
    return prefix + ".joints: has " + std::to_string(parameters.joints.size()) +
           " entries, must have " + std::to_string(n) + " (one per joint of the robot)";
  }
  for (int i = 0; i < n; ++i) {
    const std::string joint = prefix + ".joints[" + std::to_string(i) + "]";
    if (std::string m = Validate(parameters.joints[i].kp, joint + ".kp"); !m.empty()) return m;
    if (std::string m = Validate(parameters.joints[i].kv, joint + ".kv"); !m.empty()) return m;
    if (std::string m = Validate(parameters.joints[i].ki, joint + ".ki"); !m.empty()) return m;
  }
  return "";
}

FuzzyPid::FuzzyPid(FuzzyPidParameters parameters, int n) : parameters_(std::move(parameters)) {
  if (const std::string m = Validate(parameters_, n, "fuzzy-pid"); !m.empty()) {
    throw std::invalid_argument(m);
  }
  for (const FuzzyPidJoint& joint : parameters_.joints) {
    kp_.emplace_back(joint.kp);
    kv_.emplace_back(joint.kv);
    ki_.emplace_back(joint.ki);
  }
}

Eigen::Vector3d FuzzyPid::Gains(int i, double q_tilde_i, double omega_i) const {
  return {kp_[i].Gain(std::abs(q_tilde_i)), kv_[i].Gain(std::abs(q_tilde_i)),
          ki_[i].Gain(std::abs(omega_i))};
}

Eigen::VectorXd FuzzyPid::Torque(const ControllerInput& input) const {
  Eigen::VectorXd tau(dof());
  TorqueInto(input, tau);
  return tau;
}

Eigen::VectorXd FuzzyPid::StateDerivative(const ControllerInput& input) const {
  Eigen::VectorXd z_dot(state_size());
  StateDerivativeInto(input, z_dot);
  return z_dot;
}

void FuzzyPid::TorqueInto(const ControllerInput& input, Eigen::Ref<Eigen::VectorXd> tau) const {
  const int n = dof();
  for (int i = 0; i < n; ++i) {
    const double q_tilde = input.q_d[i] - input.q[i];
    const double e = std::abs(q_tilde);
    const double kp = kp_[i].Gain(e), kv = kv_[i].Gain(e), ki = ki_[i].Gain(std::abs(input.z[n + i]));
    tau[i] = kp * q_tilde - kv * input.qd[i] + ki * input.z[i];
  }
}

void FuzzyPid::StateDerivativeInto(const ControllerInput& input,
                                   Eigen::Ref<Eigen::VectorXd> z_dot) const {
  const int n = dof();
  for (int i = 0; i < n; ++i) {
    const double q_tilde = input.q_d[i] - input.q[i];
    z_dot[i] = q_tilde;
    z_dot[n + i] = parameters_.alpha * q_tilde - input.qd[i];
  }
}

}  // namespace robocert::controllers
