/// `robocert model ROBOT [--json]`: what robocert knows about a robot.

#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/json_eigen.h"
#include "models/catalog.h"
#include "reports/json_values.h"

namespace robocert::cli {
namespace {

using models::JointType;
using models::RobotModel;

nlohmann::json ModelJson(const RobotModel<double>& robot) {
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < robot.dof(); ++i) {
    const models::Joint<double>& j = robot.joints[i];
    const models::LinkInertial<double>& l = robot.links[i];
    joints.push_back({
        {"name", j.name},
        {"type", models::ToString(j.type)},
        {"axis", ToJson(j.axis)},
        {"origin_xyz", ToJson(j.p_PJ)},
        {"origin_rotation", ToJson(j.R_PJ)},
        {"position_lower", FiniteOrNull(j.position_lower)},
        {"position_upper", FiniteOrNull(j.position_upper)},
        {"velocity_limit", FiniteOrNull(j.velocity_limit)},
        {"effort_limit", FiniteOrNull(j.effort_limit)},
        {"viscous_friction", j.viscous_friction},
        {"coulomb_friction", j.coulomb_friction},
        {"link", {{"name", l.name}, {"mass", l.mass}, {"com", ToJson(l.com)},
                  {"inertia", ToJson(l.inertia)}}},
    });
  }
  double total_mass = 0.0;
  for (const auto& link : robot.links) total_mass += link.mass;
  return {{"name", robot.name},
          {"source", robot.source},
          {"model_hash", models::ModelHash(robot)},
          {"dof", robot.dof()},
          {"units", "SI: rad, m, kg, s, N·m; null = unlimited"},
          {"gravity", ToJson(robot.gravity)},
          {"total_mass", total_mass},
          {"tool_xyz", ToJson(robot.p_LT)},
          {"joints", joints}};
}

std::string Limit(double lower, double upper, JointType type) {
  if (!std::isfinite(lower) && !std::isfinite(upper)) return "unlimited";
  std::ostringstream out;
  if (type == JointType::kRevolute)
    out << std::setprecision(4) << lower * 180 / M_PI << " .. " << upper * 180 / M_PI << " deg";
  else
    out << std::setprecision(4) << lower << " .. " << upper << " m";
  return out.str();
}

std::string Number(double x, const char* unit) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream out;
  out << std::setprecision(4) << x << " " << unit;
  return out.str();
}

// Left-aligns `text` in `width` columns, counting UTF-8 code points (setw counts bytes, which
// misaligns "N·m").
std::string Pad(const std::string& text, std::size_t width) {
  std::size_t columns = 0;
  for (const unsigned char c : text) columns += (c & 0xC0) != 0x80;
  return text + std::string(columns < width ? width - columns : 1, ' ');
}

void PrintModel(const RobotModel<double>& robot) {
  double total_mass = 0.0;
  for (const auto& link : robot.links) total_mass += link.mass;
  std::cout << robot.name << " (" << robot.source << ", model " << models::ModelHash(robot)
            << ")\n"
            << robot.dof() << " joints, moving mass " << total_mass << " kg, gravity ["
            << robot.gravity.transpose() << "] m/s²\n\n";
  std::cout << Pad("#", 4) << Pad("joint", 20) << Pad("type", 11) << Pad("position", 24)
            << Pad("velocity", 14) << Pad("effort", 12) << Pad("link", 18) << "mass\n";
  for (int i = 0; i < robot.dof(); ++i) {
    const models::Joint<double>& j = robot.joints[i];
    const bool revolute = j.type == JointType::kRevolute;
    std::cout << Pad(std::to_string(i + 1), 4) << Pad(j.name, 20)
              << Pad(models::ToString(j.type), 11)
              << Pad(Limit(j.position_lower, j.position_upper, j.type), 24)
              << Pad(Number(revolute ? j.velocity_limit * 180 / M_PI : j.velocity_limit,
                            revolute ? "deg/s" : "m/s"),
                     14)
              << Pad(Number(j.effort_limit, revolute ? "N·m" : "N"), 12)
              << Pad(robot.links[i].name, 18) << robot.links[i].mass << " kg\n";
  }
}

}  // namespace

void AddModelCommand(CLI::App& app, int* exit_code) {
  CLI::App* command = app.add_subcommand("model", "Print a robot's joints, masses and limits");
  auto robot_name = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  command->add_option("ROBOT", *robot_name, "catalog name (" + [] {
    std::string names;
    for (const auto& n : models::CatalogNames()) names += (names.empty() ? "" : ", ") + n;
    return names;
  }() + ") or a .yaml/.urdf file")->required();
  command->add_flag("--json", *json, "print JSON (SI units) instead of a table");
  command->callback([=] {
    const RobotModel<double> robot = models::LoadRobot(*robot_name);
    if (*json)
      std::cout << reports::JsonText(ModelJson(robot));
    else
      PrintModel(robot);
    *exit_code = kOk;
  });
}

}  // namespace robocert::cli
