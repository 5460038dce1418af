#include "analysis/plant_dynamics.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace robocert::analysis {
namespace {

// Rodrigues: I + sin q [k]× + (1 − cos q)[k]×², for a unit axis k; exact and cheap for the
// coordinate axes (as models::AxisRotation).
Eigen::Matrix3d Rotation(const Eigen::Vector3d& k, double q) {
  const double c = std::cos(q), s = std::sin(q);
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    if (k[a] == 0.0 && k[b] == 0.0 && (k[i] == 1.0 || k[i] == -1.0)) {
      const double si = k[i] * s;
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      R(i, i) = 1.0;
      R(a, a) = c;
      R(b, b) = c;
      R(a, b) = -si;
      R(b, a) = si;
      return R;
    }
  }
  Eigen::Matrix3d K;
  K << 0.0, -k.z(), k.y(), k.z(), 0.0, -k.x(), -k.y(), k.x(), 0.0;
  return Eigen::Matrix3d::Identity() + s * K + (1.0 - c) * (K * K);
}

}  // namespace

PlantDynamics::PlantDynamics(const models::RobotModel<double>& robot,
                             double coulomb_velocity_scale)
    : robot_(robot),
      coulomb_velocity_scale_(coulomb_velocity_scale),
      n_(robot.dof()),
      bodies_(robot.dof()),
      M_(robot.dof(), robot.dof()),
      rhs_(robot.dof()) {
  for (const auto& joint : robot.joints) identity_R_PJ_.push_back(joint.R_PJ.isIdentity(0.0));
}

void PlantDynamics::Acceleration(const double* q, const double* qd, const double* tau,
                                 double* qdd) {
  const Eigen::Vector3d& gravity = robot_.gravity;
  // Kinematics and mass properties about the base origin.
  Eigen::Matrix3d R_WP = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();
  for (int i = 0; i < n_; ++i) {
    const models::Joint<double>& joint = robot_.joints[i];
    Body& b = bodies_[i];
    const Eigen::Matrix3d R_WJ = identity_R_PJ_[i] ? R_WP : Eigen::Matrix3d(R_WP * joint.R_PJ);
    b.o = p_WP + R_WP * joint.p_PJ;
    b.z = R_WJ * joint.axis;
    if (joint.type == models::JointType::kRevolute) {
      b.R = R_WJ * Rotation(joint.axis, q[i]);
      b.p = b.o;
      b.Sw = b.z;
      b.Sv = b.o.cross(b.z);
    } else {
      b.R = R_WJ;
      b.p = b.o + b.z * q[i];
      b.Sw.setZero();
      b.Sv = b.z;
    }
    const models::LinkInertial<double>& link = robot_.links[i];
    const Eigen::Vector3d c = b.p + b.R * link.com;
    b.m = link.mass;
    b.h = link.mass * c;
    b.I = b.R * link.inertia * b.R.transpose() +
          link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    R_WP = b.R;
    p_WP = b.p;
  }
  // Newton–Euler at zero acceleration: bias C q̇ + g; gravity as an upward base acceleration.
  Eigen::Vector3d vw = Eigen::Vector3d::Zero(), vv = Eigen::Vector3d::Zero();
  Eigen::Vector3d aw = Eigen::Vector3d::Zero(), av = -gravity;
  for (int i = 0; i < n_; ++i) {
    Body& b = bodies_[i];
    const Eigen::Vector3d jw = b.Sw * qd[i], jv = b.Sv * qd[i];
    vw += jw;
    vv += jv;
    // a += v ×m vJ
    aw += vw.cross(jw);
    av += vw.cross(jv) + vv.cross(jw);
    // f = I a + v ×* (I v), with I s = (Ī ω + h × v, m v − h × ω)
    const Eigen::Vector3d Ia_n = b.I * aw + b.h.cross(av);
    const Eigen::Vector3d Ia_f = b.m * av - b.h.cross(aw);
    const Eigen::Vector3d Iv_n = b.I * vw + b.h.cross(vv);
    const Eigen::Vector3d Iv_f = b.m * vv - b.h.cross(vw);
    b.fn = Ia_n + vw.cross(Iv_n) + vv.cross(Iv_f);
    b.ff = Ia_f + vw.cross(Iv_f);
  }
  for (int i = n_ - 1; i >= 0; --i) {
    Body& b = bodies_[i];
    b.mc = b.m;
    b.hc = b.h;
    b.Ic = b.I;
    if (i + 1 < n_) {
      const Body& child = bodies_[i + 1];
      b.fn += child.fn;
      b.ff += child.ff;
      b.mc += child.mc;
      b.hc += child.hc;
      b.Ic += child.Ic;
    }
    double friction = robot_.joints[i].viscous_friction * qd[i];
    const double fc = robot_.joints[i].coulomb_friction;
    if (fc != 0.0) {
      friction += fc * (coulomb_velocity_scale_ > 0.0 ? std::tanh(qd[i] / coulomb_velocity_scale_)
                                                      : static_cast<double>((qd[i] > 0.0) -
                                                                            (qd[i] < 0.0)));
    }
    rhs_[i] = tau[i] - (b.Sw.dot(b.fn) + b.Sv.dot(b.ff)) - friction;
  }
  // Composite rigid-body inertia: M_ij = S_jᵀ (I^C_i S_i) for j ≤ i.
  for (int i = 0; i < n_; ++i) {
    const Body& b = bodies_[i];
    const Eigen::Vector3d Fn = b.Ic * b.Sw + b.hc.cross(b.Sv);
    const Eigen::Vector3d Ff = b.mc * b.Sv - b.hc.cross(b.Sw);
    for (int j = 0; j <= i; ++j) {
      const double Mij = bodies_[j].Sw.dot(Fn) + bodies_[j].Sv.dot(Ff);
      M_(i, j) = Mij;
      M_(j, i) = Mij;
    }
  }
  // Cholesky M = L Lᵀ in place (lower triangle), then two triangular solves: plain loops beat
  // Eigen's blocked dynamic-size LLT at these sizes.
  for (int j = 0; j < n_; ++j) {
    double d = M_(j, j);
    for (int k = 0; k < j; ++k) d -= M_(j, k) * M_(j, k);
    if (!(d > 0.0)) {
      throw std::runtime_error("plant: M(q) is not positive definite (a joint moves no mass?)");
    }
    const double l = std::sqrt(d);
    M_(j, j) = l;
    for (int i = j + 1; i < n_; ++i) {
      double v = M_(i, j);
      for (int k = 0; k < j; ++k) v -= M_(i, k) * M_(j, k);
      M_(i, j) = v / l;
    }
  }
  for (int i = 0; i < n_; ++i) {
    double v = rhs_[i];
    for (int k = 0; k < i; ++k) v -= M_(i, k) * qdd[k];
    qdd[i] = v / M_(i, i);
  }
  for (int i = n_ - 1; i >= 0; --i) {
    double v = qdd[i];
    for (int k = i + 1; k < n_; ++k) v -= M_(k, i) * qdd[k];
    qdd[i] = v / M_(i, i);
  }
}

}  // namespace robocert::analysis
