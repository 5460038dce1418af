#include "models/reachable_box.h"

#include <cmath>

namespace robocert::models {

bool CoversEveryPosition(const Joint<double>& joint, double lower, double upper) {
  return joint.type == JointType::kRevolute && upper - lower >= 2 * M_PI;
}

bool CoversEveryPosition(const RobotModel<double>& robot, const JointBox& box) {
  for (int i = 0; i < robot.dof(); ++i)
    if (!CoversEveryPosition(robot.joints[i], box.lower[i], box.upper[i])) return false;
  return true;
}

std::optional<JointBox> PeriodJointBox(const RobotModel<double>& robot) {
  const int n = robot.dof();
  for (const Joint<double>& joint : robot.joints)
    if (joint.type != JointType::kRevolute) return std::nullopt;
  return JointBox{Eigen::VectorXd::Constant(n, -M_PI), Eigen::VectorXd::Constant(n, M_PI)};
}

}  // namespace robocert::models
