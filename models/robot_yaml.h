#pragma once
/// @file
/// Loader for robocert's own YAML robot schema (docs/robot-yaml.md).

#include <string>

#include "models/robot_model.h"

namespace robocert::models {

/// Parses a robot file's text; `source` names it in errors. Returns a validated model in SI
/// units. Throws InputError naming the source, the field path (e.g. "joints[1].link.mass") and
/// what was expected, for malformed YAML, missing or unknown keys, wrong types and invalid values.
RobotModel<double> ParseRobotYaml(const std::string& text, const std::string& source);

/// Reads and parses a robot file. Throws InputError when it cannot be read.
RobotModel<double> LoadRobotYaml(const std::string& path);

}  // namespace robocert::models
