#pragma once
/// @file
/// Built-in robots and the one entry point that turns a name or a path into a model.

#include <string>
#include <vector>

#include "models/robot_model.h"

namespace robocert::models {

/// Names of the built-in robots ("cicese-2dof", "iiwa14", "pendulum", "ucsc-exo-7dof").
std::vector<std::string> CatalogNames();

/// A built-in robot, validated. Throws InputError listing the known names when unknown.
RobotModel<double> CatalogRobot(const std::string& name);

/// A robot from a catalog name, a `.yaml`/`.yml` robot file or a `.urdf` file (its chain from
/// the root to the only leaf link). Throws InputError naming the file and field on bad input.
RobotModel<double> LoadRobot(const std::string& name_or_path);

}  // namespace robocert::models
