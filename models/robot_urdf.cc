#include "models/robot_urdf.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <tinyxml.h>  // urdfdom's own XML parser (linked through urdfdom), for line numbers
#include <urdf_parser/urdf_parser.h>

#include "models/frame.h"
#include "models/input_error.h"
#include "models/text_file.h"

namespace robocert::models {
namespace {

Frame ToFrame(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return {Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

std::string Number(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  return out.str();
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& word : words) out += (out.empty() ? "" : ", ") + word;
  return out;
}

std::string LinkField(const std::string& link) { return "link[" + link + "]"; }
std::string JointField(const std::string& joint) { return "joint[" + joint + "]"; }

/// Collects the errors urdfdom reports through console_bridge while it parses, instead of
/// letting it print them to stderr, so that the InputError can carry them. urdfdom returns a
/// model even after some errors (a mass that is not a number leaves the inertial at zero), so
/// any error counts as a failure. The handler is global state: a mutex keeps concurrent parses
/// from swapping it under each other.
class CapturedUrdfErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors_ += (errors_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

/// Routes console_bridge output to `handler` for the scope's lifetime, even if parsing throws.
class HandlerScope {
 public:
  explicit HandlerScope(console_bridge::OutputHandler* handler) {
    console_bridge::useOutputHandler(handler);
  }
  ~HandlerScope() { console_bridge::restorePreviousOutputHandler(); }
  HandlerScope(const HandlerScope&) = delete;
  HandlerScope& operator=(const HandlerScope&) = delete;
};

urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, const std::string& source) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error()) {
    throw InputError(source,
                     "line " + std::to_string(document.ErrorRow()) + ", column " +
                         std::to_string(document.ErrorCol()),
                     "well-formed XML", document.ErrorDesc());
  }
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  CapturedUrdfErrors log;
  urdf::ModelInterfaceSharedPtr model;
  {
    const HandlerScope scope(&log);
    model = urdf::parseURDF(xml);
  }
  if (!model || !log.errors().empty()) {
    throw InputError(source, "robot", "a well-formed URDF",
                     log.errors().empty() ? "urdfdom rejected it" : log.errors());
  }
  return model;
}

/// A URDF link's mass properties in the link frame: the inertial frame's rotation turns the
/// tensor, I_link = R I_urdf Rᵀ. No <inertial> means no mass.
LinkInertial<double> LinkFrameInertial(const urdf::Link& link, const std::string& source) {
  LinkInertial<double> out;
  out.name = link.name;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  const std::string field = LinkField(link.name) + ".inertial";
  if (!std::isfinite(in.mass) || in.mass < 0.0) {
    throw InputError(source, field + ".mass", "a finite non-negative mass in kg", Number(in.mass));
  }
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I.allFinite()) {
    throw InputError(source, field + ".inertia", "finite moments of inertia [kg·m²]",
                     "a NaN or infinity");
  }
  const Frame X = ToFrame(in.origin);
  if (!X.p.allFinite()) {
    throw InputError(source, field + ".origin", "a finite centre of mass [m]", "a NaN or infinity");
  }
  out.mass = in.mass;
  out.com = X.p;
  out.inertia = X.R * I * X.R.transpose();
  return out;
}

/// The mass properties of two bodies rigidly joined, all in one frame: masses add, the centre
/// of mass is the mass-weighted mean, and each tensor is shifted to it by the parallel-axis
/// theorem, I += m (|d|² 1 − d dᵀ) with d the body's offset from the combined centre.
LinkInertial<double> Combined(const LinkInertial<double>& a, const LinkInertial<double>& b) {
  LinkInertial<double> out;
  out.name = a.name;
  out.mass = a.mass + b.mass;
  if (out.mass == 0.0) return out;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  out.inertia.setZero();
  for (const LinkInertial<double>* body : {&a, &b}) {
    const Eigen::Vector3d d = body->com - out.com;
    out.inertia += body->inertia + body->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                 d * d.transpose());
  }
  out.inertia = 0.5 * (out.inertia + out.inertia.transpose()).eval();
  return out;
}

/// The inertial of `link` with every link welded to it through fixed joints (on the chain or
/// off it) merged in, in `link`'s frame.
LinkInertial<double> WeldedInertial(const urdf::Link& link, const std::string& source) {
  LinkInertial<double> total = LinkFrameInertial(link, source);
  struct Pending {
    const urdf::Link* link;
    Frame X;  // pose of the link in the frame of `link`
  };
  std::vector<Pending> stack = {{&link, Frame{}}};
  while (!stack.empty()) {
    const Pending current = stack.back();
    stack.pop_back();
    for (std::size_t k = 0; k < current.link->child_joints.size(); ++k) {
      const urdf::Joint& joint = *current.link->child_joints[k];
      if (joint.type != urdf::Joint::FIXED) continue;
      const urdf::Link& child = *current.link->child_links[k];
      const Frame X = current.X * ToFrame(joint.parent_to_joint_origin_transform);
      LinkInertial<double> part = LinkFrameInertial(child, source);
      part.com = X.R * part.com + X.p;
      part.inertia = X.R * part.inertia * X.R.transpose();
      total = Combined(total, part);
      stack.push_back({&child, X});
    }
  }
  return total;
}

std::vector<std::string> LeafNames(const urdf::ModelInterface& model) {
  std::vector<std::string> leaves;
  for (const auto& [name, link] : model.links_) {
    if (link->child_links.empty()) leaves.push_back(name);
  }
  return leaves;
}

/// The joints from the root link to `tip`, base first.
std::vector<const urdf::Joint*> ChainTo(const urdf::ModelInterface& model, const UrdfOptions& options,
                                        const std::string& source) {
  std::string tip = options.tip_link;
  if (tip.empty()) {
    const std::vector<std::string> leaves = LeafNames(model);
    if (leaves.size() != 1) {
      throw InputError(source, "tip_link",
                       "a tip link to be named, since the tree branches (its leaves are " +
                           Join(leaves) + ")",
                       "none");
    }
    tip = leaves.front();
  }
  urdf::LinkConstSharedPtr link = model.getLink(tip);
  if (!link) {
    std::vector<std::string> names;
    for (const auto& entry : model.links_) names.push_back(entry.first);
    throw InputError(source, "tip_link", "a link of the URDF (" + Join(names) + ")",
                     "\"" + tip + "\"");
  }
  std::vector<const urdf::Joint*> chain;
  for (; link->parent_joint; link = model.getLink(link->parent_joint->parent_link_name)) {
    chain.insert(chain.begin(), link->parent_joint.get());
  }
  return chain;
}

Joint<double> MovingJoint(const urdf::Joint& in, const Frame& X_PJ, const std::string& source) {
  Joint<double> joint;
  joint.name = in.name;
  joint.type = in.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  joint.R_PJ = X_PJ.R;
  joint.p_PJ = X_PJ.p;
  const Eigen::Vector3d axis(in.axis.x, in.axis.y, in.axis.z);
  if (!axis.allFinite() || axis.norm() == 0.0) {
    throw InputError(source, JointField(in.name) + ".axis", "a finite non-zero axis",
                     Number(axis.x()) + " " + Number(axis.y()) + " " + Number(axis.z()));
  }
  joint.axis = axis.normalized();
  if (in.limits) {
    if (in.type != urdf::Joint::CONTINUOUS) {
      joint.position_lower = in.limits->lower;
      joint.position_upper = in.limits->upper;
    }
    joint.velocity_limit = in.limits->velocity;
    joint.effort_limit = in.limits->effort;
  }
  if (in.dynamics) {
    joint.viscous_friction = in.dynamics->damping;
    joint.coulomb_friction = in.dynamics->friction;
  }
  return joint;
}

/// Validated() names model fields ("joints[2].link.mass"); say instead where they came from in
/// the URDF ("link[iiwa_link_3].inertial.mass").
std::string UrdfFieldOf(const std::string& field, const RobotModel<double>& robot) {
  const std::string prefix = "joints[";
  if (field.rfind(prefix, 0) != 0) return field;
  const std::size_t close = field.find(']');
  const int i = std::stoi(field.substr(prefix.size(), close - prefix.size()));
  if (i < 0 || i >= robot.dof()) return field;
  const std::string rest = field.substr(close + 1);
  const std::string joint = JointField(robot.joints[i].name);
  const std::string link = LinkField(robot.links[i].name);
  const std::vector<std::pair<std::string, std::string>> renames = {
      {".link.mass", link + ".inertial.mass"},
      {".link.com", link + ".inertial.origin"},
      {".link.inertia", link + ".inertial.inertia"},
      {".friction.viscous", joint + ".dynamics.damping"},
      {".friction.coulomb", joint + ".dynamics.friction"},
      {".limits", joint + ".limit"},
      {".origin", joint + ".origin"},
  };
  for (const auto& [from, to] : renames) {
    if (rest.rfind(from, 0) == 0) return to + rest.substr(from.size());
  }
  return joint + rest;
}

}  // namespace

RobotModel<double> ParseRobotUrdf(const std::string& xml, const std::string& source,
                                  const UrdfOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = ParseWithUrdfdom(xml, source);
  RobotModel<double> robot;
  robot.name = model->getName();
  robot.source = source;
  robot.gravity = options.gravity;
  // X: the pose of the current chain link in the frame of the last moving link (or the base).
  Frame X;
  for (const urdf::Joint* joint : ChainTo(*model, options, source)) {
    const Frame X_origin = X * ToFrame(joint->parent_to_joint_origin_transform);
    switch (joint->type) {
      case urdf::Joint::FIXED:
        X = X_origin;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        robot.joints.push_back(MovingJoint(*joint, X_origin, source));
        robot.links.push_back(WeldedInertial(*model->getLink(joint->child_link_name), source));
        X = Frame{};
        break;
      default:
        throw InputError(source, JointField(joint->name) + ".type",
                         "revolute, continuous, prismatic or fixed on the chain",
                         joint->type == urdf::Joint::FLOATING ? "floating"
                         : joint->type == urdf::Joint::PLANAR ? "planar"
                                                              : "unknown");
    }
  }
  robot.R_LT = X.R;
  robot.p_LT = X.p;
  try {
    return Validated(robot);
  } catch (const InputError& e) {
    throw InputError(e.file(), UrdfFieldOf(e.field(), robot), e.expected(), e.found());
  }
}

RobotModel<double> LoadRobotUrdf(const std::string& path, const UrdfOptions& options) {
  return ParseRobotUrdf(ReadTextFile(path, "a readable URDF file"), path, options);
}

}  // namespace robocert::models
