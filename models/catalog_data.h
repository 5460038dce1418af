#pragma once
/// @file
/// Internal: the robot files of data/robots/, compiled into the library.

#include <string>
#include <vector>

namespace robocert::models {

struct CatalogFile {
  std::string file_name;  ///< e.g. "cicese-2dof.yaml"
  std::string text;       ///< the file's contents
};

/// Every file of data/robots/ (YAML and URDF), in name order.
const std::vector<CatalogFile>& CatalogFiles();

}  // namespace robocert::models
