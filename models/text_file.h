#pragma once
/// @file
/// Reading a whole input file (a config, a robot YAML or URDF) with the errors a user can act on.

#include <string>

namespace robocert::models {

/// The contents of `path`. @throws InputError naming `path` and expecting `what` (e.g. "a
/// readable URDF file") when it is a directory, cannot be opened, or fails while being read.
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace robocert::models
