#include "models/catalog.h"

#include <algorithm>
#include <filesystem>

#include "models/catalog_data.h"
#include "models/input_error.h"
#include "models/robot_urdf.h"
#include "models/robot_yaml.h"

namespace robocert::models {
namespace {

/// The tip link of each catalog URDF whose tree branches. iiwa14 ends in two massless frames
/// welded to the flange of link 7 (iiwa_link_ee_kuka and iiwa_link_ee, 0.045 m out along z_7):
/// we take iiwa_link_ee, the end-effector frame ROS tools use, as the tool frame.
std::string CatalogTipLink(const std::string& name) { return name == "iiwa14" ? "iiwa_link_ee" : ""; }

std::string Stem(const std::string& file_name) {
  return std::filesystem::path(file_name).stem().string();
}

std::string Extension(const std::string& file_name) {
  return std::filesystem::path(file_name).extension().string();
}

std::string KnownNames() {
  std::string out;
  for (const std::string& name : CatalogNames()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

const CatalogFile* FindCatalogFile(const std::string& name) {
  for (const CatalogFile& file : CatalogFiles()) {
    if (Stem(file.file_name) == name) return &file;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> CatalogNames() {
  std::vector<std::string> names;
  for (const CatalogFile& file : CatalogFiles()) names.push_back(Stem(file.file_name));
  std::sort(names.begin(), names.end());
  return names;
}

RobotModel<double> CatalogRobot(const std::string& name) {
  const CatalogFile* file = FindCatalogFile(name);
  if (file == nullptr) {
    throw InputError("catalog", "robot", "one of the built-in robots " + KnownNames(),
                     "\"" + name + "\"");
  }
  const std::string source = "catalog:" + name;
  if (Extension(file->file_name) == ".urdf") {
    UrdfOptions options;
    options.tip_link = CatalogTipLink(name);
    return ParseRobotUrdf(file->text, source, options);
  }
  return ParseRobotYaml(file->text, source);
}

RobotModel<double> LoadRobot(const std::string& name_or_path) {
  if (FindCatalogFile(name_or_path) != nullptr) return CatalogRobot(name_or_path);
  const std::string extension = Extension(name_or_path);
  if (extension == ".yaml" || extension == ".yml") return LoadRobotYaml(name_or_path);
  if (extension == ".urdf") return LoadRobotUrdf(name_or_path);
  throw InputError(name_or_path, "",
                   "the name of a built-in robot (" + KnownNames() +
                       ") or a robot file ending in .yaml, .yml or .urdf",
                   "neither");
}

}  // namespace robocert::models
