#pragma once
/// @file
/// Loader for URDF robot descriptions, through urdfdom.

#include <string>

#include "models/robot_model.h"

namespace robocert::models {

struct UrdfOptions {
  std::string tip_link;  ///< last link of the chain; empty: the only leaf of the tree
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< base-frame gravity [m/s²] (URDF has none)
};

/// Parses URDF text into the serial chain from the root link to the tip link. Fixed joints are
/// merged into their parent link's inertial; continuous joints become unlimited revolute joints;
/// links without <inertial> have no mass. `source` names the text in errors. Throws InputError
/// for malformed XML, a branching chain with no tip named, an unknown tip, floating or planar
/// joints on the chain, and invalid values.
RobotModel<double> ParseRobotUrdf(const std::string& xml, const std::string& source,
                                  const UrdfOptions& options = {});

/// Reads and parses a URDF file. Throws InputError when it cannot be read.
RobotModel<double> LoadRobotUrdf(const std::string& path, const UrdfOptions& options = {});

}  // namespace robocert::models
