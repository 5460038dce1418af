#include "controllers/joint_units.h"

#include <numbers>

namespace robocert::controllers {
namespace {

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + value.size())) {
    text.replace(at, key.size(), value);
  }
  return text;
}

std::vector<models::JointType> TypesOf(const models::RobotModel<double>& robot) {
  std::vector<models::JointType> types;
  for (const auto& joint : robot.joints) types.push_back(joint.type);
  return types;
}

}  // namespace

double RadiansPer(AngleUnits units) {
  return units == AngleUnits::kDeg ? std::numbers::pi / 180.0 : 1.0;
}

std::string ToString(AngleUnits units) { return units == AngleUnits::kDeg ? "deg" : "rad"; }

JointUnits::JointUnits(AngleUnits angles, const std::vector<models::JointType>& types)
    : angles_(angles), types_(types) {}

JointUnits::JointUnits(AngleUnits angles, int n)
    : JointUnits(angles, std::vector<models::JointType>(n, models::JointType::kRevolute)) {}

JointUnits::JointUnits(AngleUnits angles, const models::RobotModel<double>& robot)
    : JointUnits(angles, TypesOf(robot)) {}

bool JointUnits::has_prismatic() const {
  for (int i = 0; i < size(); ++i) {
    if (!revolute(i)) return true;
  }
  return false;
}

Eigen::VectorXd JointUnits::SiPer() const {
  Eigen::VectorXd factors(size());
  for (int i = 0; i < size(); ++i) factors[i] = si_per(i);
  return factors;
}

Eigen::VectorXd JointUnits::ToSi(const Eigen::VectorXd& positions) const {
  return positions.cwiseProduct(SiPer());
}

Eigen::VectorXd JointUnits::FromSi(const Eigen::VectorXd& positions) const {
  return positions.cwiseQuotient(SiPer());
}

Eigen::VectorXd JointUnits::PerPositionToSi(const Eigen::VectorXd& gains) const {
  return gains.cwiseQuotient(SiPer());
}

std::string JointUnits::Describe(const std::string& pattern) const {
  const std::string revolute_text =
      Replace(Replace(pattern, "{p}", ToString(angles_)), "{e}", "N·m");
  if (!has_prismatic()) return revolute_text;
  // The unit part of the pattern: what follows its last " in ".
  const std::size_t in = pattern.rfind(" in ");
  if (in == std::string::npos) return revolute_text;
  const std::string prismatic_text =
      Replace(Replace(pattern.substr(in + 4), "{p}", "m"), "{e}", "N");
  return revolute_text + " (" + prismatic_text + " for prismatic joints)";
}

}  // namespace robocert::controllers
