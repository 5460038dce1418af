#pragma once
/// @file
/// The boxes behind global statements. Joint limits are stops, not springs: nothing in the
/// closed loop keeps the state inside them (the simulator ignores them, and a real arm reaches
/// them), so a statement about every reachable state (a unique equilibrium, global asymptotic
/// stability, a steady-state error or torque bound) needs bounds over every position, not over
/// models::DefaultJointBox. M, C and g are 2π-periodic in a revolute joint, so one period covers
/// it whatever its limits; a prismatic joint's reachable set is unbounded.

#include <optional>

#include "models/robot_model.h"

namespace robocert::models {

/// True when bounds over [lower, upper] of `joint` hold at every position of it: a revolute
/// joint and an interval at least one period (2π) wide.
bool CoversEveryPosition(const Joint<double>& joint, double lower, double upper);

/// True when CoversEveryPosition holds on every joint of `box`.
bool CoversEveryPosition(const RobotModel<double>& robot, const JointBox& box);

/// [−π, π] on every joint when every joint is revolute; empty when some joint is prismatic
/// (then no box holds every reachable position).
std::optional<JointBox> PeriodJointBox(const RobotModel<double>& robot);

}  // namespace robocert::models
