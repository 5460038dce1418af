#pragma once
/// @file
/// Built-in robots and the one entry point that turns a name or a path into a model.

#include <string>
#include <vector>

#include "models/robot_model.h"
#include "models/robot_urdf.h"

namespace robocert::models {

/// Names of the built-in robots ("cicese-2dof", "iiwa14", "pendulum", "ucsc-exo-7dof").
std::vector<std::string> CatalogNames();

/// A built-in robot, validated. Throws InputError listing the known names when unknown.
RobotModel<double> CatalogRobot(const std::string& name);

/// What a user names as a robot: a catalog name or a file, and for a URDF how to cut its chain.
struct RobotSpec {
  std::string name_or_path;
  /// base_link, tip_link, fixed_positions (and their names as typed). Only URDF robots take them:
  /// naming a base, a tip or a fixed position for a YAML robot is an error.
  UrdfOptions urdf;
};

/// A robot and, for a URDF, the chain chosen from it.
struct LoadedRobot {
  RobotModel<double> robot;
  bool from_urdf{false};
  std::string base_link;  ///< the chain's first link; empty unless from a URDF
  std::string tip_link;   ///< the chain's last link; empty unless from a URDF
  TipChoice tip_choice{TipChoice::kNamed};
};

/// A robot from a catalog name, a `.yaml`/`.yml` robot file or a `.urdf` file (extensions in any
/// case). A URDF's exporter conventions are reported as warnings on stderr. Throws InputError
/// naming the file and field on bad input.
LoadedRobot LoadRobotSpec(const RobotSpec& spec);

/// LoadRobotSpec's robot with a URDF's default chain (ReadRobotUrdf).
RobotModel<double> LoadRobot(const std::string& name_or_path);

/// True when `path` ends in `.yaml`, `.yml` or `.urdf`, in any case.
bool HasRobotFileExtension(const std::string& path);

/// True when `path` ends in `.urdf`, in any case.
bool IsUrdfPath(const std::string& path);

}  // namespace robocert::models
