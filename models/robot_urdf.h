#pragma once
/// @file
/// Loader for URDF robot descriptions, through urdfdom: the serial chain between two links of
/// the tree, with everything else that moves with it welded on.

#include <map>
#include <string>
#include <vector>

#include "models/robot_model.h"

namespace robocert::models {

/// How the user spelled each chain option, so that errors name it as typed ("--tip-link" on the
/// command line, "robot.tip_link" in a config).
struct UrdfOptionNames {
  std::string base_link{"base_link"};
  std::string tip_link{"tip_link"};
  std::string fixed_positions{"fixed_positions"};
};

struct UrdfOptions {
  std::string base_link;  ///< first link of the chain, fixed to the ground; empty: the root link
  std::string tip_link;   ///< last link of the chain; empty: chosen by mass (ReadRobotUrdf)
  /// Positions at which joints off the chain are welded [rad or m, see angle_unit]; joints not
  /// named are welded at zero.
  std::map<std::string, double> fixed_positions;
  double angle_unit{1.0};  ///< radians per unit of a revolute joint's fixed position
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< gravity in the root link's frame [m/s²]
  UrdfOptionNames names;
};

/// How the tip link was found.
enum class TipChoice {
  kNamed,       ///< given by the user
  kOnlyLeaf,    ///< the tree below the base is a single chain
  kOnlyMassive  ///< at each branching, the only branch carrying mass was followed
};

/// "named", "the only leaf" or "the only branch carrying mass".
std::string ToString(TipChoice choice);

/// A URDF's chain and how it was chosen.
struct UrdfChain {
  RobotModel<double> robot;
  std::string base_link;
  std::string tip_link;
  TipChoice tip_choice{TipChoice::kNamed};
  /// Exporters' conventions read as "not set" (limit lower = upper = 0, effort or velocity 0),
  /// one message per joint and field, for the caller to show.
  std::vector<std::string> warnings;
};

/// Parses URDF text into the serial chain from the base link to the tip link.
///
/// The tip, when not named: from the base, follow the only child whose subtree carries mass;
/// where no child does, follow a single fixed child (a tool frame) and stop at a branching of
/// massless frames. Two or more children carrying mass is an error listing them.
///
/// Fixed joints on the chain merge their child into the moving link before them. Every link off
/// the chain or beyond the tip is welded to the chain link it hangs from at its joints'
/// positions (`fixed_positions`, else zero), its mass lumped in by the parallel-axis theorem.
/// Links before the first moving joint are the ground. Gravity is turned from the root frame
/// into the base link's frame. Continuous joints become unlimited revolute joints; links without
/// <inertial> have no mass; limit lower = upper = 0 means no position limit and a zero effort or
/// velocity means unlimited (with a warning).
///
/// `source` names the text in errors. Throws InputError for text nested too deep or too large,
/// malformed XML, unknown or misplaced base and tip links, an ambiguous tip, floating or planar
/// joints on the chain, bad fixed positions, and invalid values.
UrdfChain ReadRobotUrdf(const std::string& xml, const std::string& source,
                        const UrdfOptions& options = {});

/// ReadRobotUrdf's robot alone (its warnings dropped).
RobotModel<double> ParseRobotUrdf(const std::string& xml, const std::string& source,
                                  const UrdfOptions& options = {});

/// Reads a URDF file (a regular file of at most kMaxUrdfFileBytes) and its chain.
UrdfChain LoadUrdfChain(const std::string& path, const UrdfOptions& options = {});

/// LoadUrdfChain's robot alone (its warnings dropped).
RobotModel<double> LoadRobotUrdf(const std::string& path, const UrdfOptions& options = {});

}  // namespace robocert::models
