#pragma once
/// @file
/// The units a config file writes each joint's quantities in. `units:` names the angle unit
/// only: a revolute joint's positions are in it, a prismatic joint's are in metres. A gain per
/// position converts with the inverse factor, and its effort is N·m on a revolute joint, N on a
/// prismatic one (17.45 N·m/deg ≈ 1000 N·m/rad; 1000 N/m stays 1000 N/m).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/robot_model.h"

namespace robocert::controllers {

/// The angle unit a config is written in (its `units:` key).
enum class AngleUnits { kRad, kDeg };

/// Radians per unit: 1 or π/180.
double RadiansPer(AngleUnits units);

/// "rad" or "deg".
std::string ToString(AngleUnits units);

/// Per joint: the unit of its position in a config, and the factor to SI (rad or m).
class JointUnits {
 public:
  JointUnits(AngleUnits angles, const std::vector<models::JointType>& types);
  /// n revolute joints.
  JointUnits(AngleUnits angles, int n);
  /// The joints of `robot`.
  JointUnits(AngleUnits angles, const models::RobotModel<double>& robot);

  int size() const { return static_cast<int>(types_.size()); }
  AngleUnits angles() const { return angles_; }
  bool revolute(int i) const { return types_[i] == models::JointType::kRevolute; }
  bool has_prismatic() const;
  /// SI (rad or m) per config unit of joint i's position.
  double si_per(int i) const { return revolute(i) ? RadiansPer(angles_) : 1.0; }
  /// si_per of every joint.
  Eigen::VectorXd SiPer() const;
  /// Positions (or velocities) as written → SI.
  Eigen::VectorXd ToSi(const Eigen::VectorXd& positions) const;
  /// SI positions (or velocities) → as written.
  Eigen::VectorXd FromSi(const Eigen::VectorXd& positions) const;
  /// Gains per position (per velocity, per position·s) as written → per SI unit.
  Eigen::VectorXd PerPositionToSi(const Eigen::VectorXd& gains) const;
  /// "deg", "rad" or "m".
  std::string position(int i) const { return revolute(i) ? ToString(angles_) : "m"; }
  /// "N·m" or "N".
  std::string effort(int i) const { return revolute(i) ? "N·m" : "N"; }
  /// `pattern` with {p} and {e} replaced by the position and effort units of a revolute joint,
  /// followed by the prismatic joints' units when the robot has some:
  /// "gains in {e}/{p}" → "gains in N·m/deg (N/m for prismatic joints)".
  std::string Describe(const std::string& pattern) const;

 private:
  AngleUnits angles_;
  std::vector<models::JointType> types_;
};

}  // namespace robocert::controllers
