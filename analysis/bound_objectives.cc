#include "analysis/bound_objectives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "analysis/interval_matrix.h"
#include "models/scalars.h"

namespace robocert {

/// Forward-mode Jets over intervals: derivative enclosures of the templated dynamics.
template <int N>
using IntervalJet = ceres::Jet<Interval, N>;

/// Structural zeros of a Jet over intervals (the value and every derivative exactly v and 0);
/// found by argument-dependent lookup from the templated kinematics.
template <int N>
bool IsExactly(const IntervalJet<N>& x, double v) {
  if (!IsExactly(x.a, v)) return false;
  for (int k = 0; k < N; ++k)
    if (!IsExactly(x.v[k], 0.0)) return false;
  return true;
}

}  // namespace robocert

#include "models/coriolis_impl.h"
#include "models/gravity_impl.h"
#include "models/local_frame_gravity_impl.h"

namespace robocert::analysis {

using models::RobotModel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

VectorX<Interval> BoxIntervals(const Box& box) {
  VectorX<Interval> q(box.lower.size());
  for (int j = 0; j < q.size(); ++j) q[j] = Interval(box.lower[j], box.upper[j]);
  return q;
}

Eigen::VectorXd BoxCentre(const Box& box) {
  Eigen::VectorXd c(box.lower.size());
  for (int j = 0; j < c.size(); ++j)
    c[j] = std::clamp(box.lower[j] + 0.5 * (box.upper[j] - box.lower[j]), box.lower[j], box.upper[j]);
  return c;
}

VectorX<Interval> Points(const Eigen::VectorXd& q) {
  VectorX<Interval> out(q.size());
  for (int j = 0; j < q.size(); ++j) out[j] = Interval(q[j]);
  return out;
}

/// B_k − c_k for every k: the offsets of the mean-value form.
VectorX<Interval> Offsets(const Box& box, const Eigen::VectorXd& c) {
  VectorX<Interval> d(c.size());
  for (int j = 0; j < c.size(); ++j) d[j] = Interval(box.lower[j], box.upper[j]) - Interval(c[j]);
  return d;
}

/// Both enclose the same set, so their intersection does too.
Interval Intersect(const Interval& a, const Interval& b) {
  const double lo = std::max(a.lower(), b.lower());
  const double hi = std::min(a.upper(), b.upper());
  if (lo > hi) throw std::logic_error("two enclosures of the same value are disjoint: a soundness bug");
  return Interval(lo, hi);
}

int SignOf(const Interval& x) {
  if (x.lower() > 0.0) return 1;
  if (x.upper() < 0.0) return -1;
  return 0;
}

/// Upper bound of |f| and the monotonicity of |f| from an enclosure of f and of ∂f/∂q.
void AbsoluteBound(const Interval& f, const std::vector<Interval>& df, ObjectiveBound* out) {
  const int n = static_cast<int>(df.size());
  out->upper = Magnitude(f);
  out->sensitivity.resize(n);
  out->monotone = Eigen::VectorXi::Zero(n);
  const int sf = SignOf(f);
  for (int j = 0; j < n; ++j) {
    out->sensitivity[j] = Magnitude(df[j]);
    out->monotone[j] = sf * SignOf(df[j]);
  }
}

/// Max row sum of |A|, ≥ ‖A‖₂ for symmetric A: a bound on |∂λ/∂q_k| and ‖∂A/∂q_k‖.
double NormBound(const MatrixX<Interval>& A) {
  double worst = 0.0;
  for (int i = 0; i < A.rows(); ++i) {
    double row = 0.0;
    for (int j = 0; j < A.cols(); ++j) row += Magnitude(A(i, j));
    worst = std::max(worst, row);
  }
  return worst;
}

MatrixX<Interval> SymmetricIntersection(const MatrixX<Interval>& A) {
  MatrixX<Interval> S = A;
  for (int i = 0; i < A.rows(); ++i)
    for (int j = 0; j < i; ++j) S(i, j) = S(j, i) = Intersect(A(i, j), A(j, i));
  return S;
}

// ---- Derivative enclosures with Jets over intervals, dispatched on the number of joints. ----

class JetKernel {
 public:
  virtual ~JetKernel() = default;
  /// ∂g/∂q over the box (natural enclosure) and its derivatives d[k] = ∂(∂g/∂q)/∂q_k.
  virtual void GravityJacobian(const Box& box, MatrixX<Interval>* value,
                               std::vector<MatrixX<Interval>>* d) const = 0;
  /// Γ[k] over the box and derivatives d[m][k] = ∂Γ[k]/∂q_m.
  virtual void Christoffel(const Box& box, std::vector<MatrixX<Interval>>* value,
                           std::vector<std::vector<MatrixX<Interval>>>* d) const = 0;
};

template <int N>
class JetKernelN : public JetKernel {
 public:
  explicit JetKernelN(const RobotModel<double>& robot)
      : robot_(robot.Cast<IntervalJet<N>>()), n_(robot.dof()) {}

  void GravityJacobian(const Box& box, MatrixX<Interval>* value,
                       std::vector<MatrixX<Interval>>* d) const override {
    const MatrixX<IntervalJet<N>> G = models::LocalFrameGravityJacobian(robot_, Seeds(box));
    value->resize(n_, n_);
    d->assign(n_, MatrixX<Interval>(n_, n_));
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        (*value)(i, j) = G(i, j).a;
        for (int k = 0; k < n_; ++k) (*d)[k](i, j) = G(i, j).v[k];
      }
    }
  }

  void Christoffel(const Box& box, std::vector<MatrixX<Interval>>* value,
                   std::vector<std::vector<MatrixX<Interval>>>* d) const override {
    const std::vector<MatrixX<IntervalJet<N>>> gamma = models::Christoffel(robot_, Seeds(box));
    value->assign(n_, MatrixX<Interval>(n_, n_));
    d->assign(n_, std::vector<MatrixX<Interval>>(n_, MatrixX<Interval>(n_, n_)));
    for (int k = 0; k < n_; ++k) {
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j < n_; ++j) {
          (*value)[k](i, j) = gamma[k](i, j).a;
          for (int m = 0; m < n_; ++m) (*d)[m][k](i, j) = gamma[k](i, j).v[m];
        }
      }
    }
  }

 private:
  VectorX<IntervalJet<N>> Seeds(const Box& box) const {
    VectorX<IntervalJet<N>> q(n_);
    for (int j = 0; j < n_; ++j) q[j] = IntervalJet<N>(Interval(box.lower[j], box.upper[j]), j);
    return q;
  }
  RobotModel<IntervalJet<N>> robot_;
  int n_;
};

std::unique_ptr<JetKernel> MakeJetKernel(const RobotModel<double>& robot) {
  switch (robot.dof()) {
    case 1: return std::make_unique<JetKernelN<1>>(robot);
    case 2: return std::make_unique<JetKernelN<2>>(robot);
    case 3: return std::make_unique<JetKernelN<3>>(robot);
    case 4: return std::make_unique<JetKernelN<4>>(robot);
    case 5:
    case 6: return std::make_unique<JetKernelN<6>>(robot);
    case 7: return std::make_unique<JetKernelN<7>>(robot);
    case 8: return std::make_unique<JetKernelN<8>>(robot);
    default:
      throw std::logic_error("joint-space bounds support at most 8 joints; the caller checks this");
  }
}

/// The first joint, when gravity cannot depend on it: a revolute joint about the (fixed)
/// gravity axis, or a prismatic joint perpendicular to gravity. Exact tests only.
std::vector<bool> GravityIrrelevant(const RobotModel<double>& robot) {
  std::vector<bool> out(robot.dof(), false);
  const models::Joint<double>& first = robot.joints[0];
  const Eigen::Vector3d axis_W = first.R_PJ * first.axis;
  if (first.type == models::JointType::kRevolute) {
    out[0] = axis_W.cross(robot.gravity).isZero(0.0);
  } else {
    out[0] = axis_W.dot(robot.gravity) == 0.0;
  }
  return out;
}

/// M(q) never depends on the first joint: it moves the whole chain rigidly (D[0] = 0).
std::vector<bool> InertiaIrrelevant(const RobotModel<double>& robot) {
  std::vector<bool> out(robot.dof(), false);
  out[0] = true;
  return out;
}

// ---- The families. ----

class GravityObjectives : public BoxObjectives {
 public:
  explicit GravityObjectives(const RobotModel<double>& robot)
      : robot_(robot), robot_I_(robot.Cast<Interval>()), n_(robot.dof()) {}
  int count() const override { return n_; }
  std::vector<bool> StructurallyIrrelevant() const override { return GravityIrrelevant(robot_); }

  void Bound(const Box& box, const std::vector<char>& active,
             std::vector<ObjectiveBound>* out) const override {
    const Eigen::VectorXd c = BoxCentre(box);
    const VectorX<Interval> qb = BoxIntervals(box);
    const VectorX<Interval> d = Offsets(box, c);
    const VectorX<Interval> gc = models::LocalFrameGravity(robot_I_, Points(c));
    const VectorX<Interval> gn = models::LocalFrameGravity(robot_I_, qb);
    const MatrixX<Interval> G = models::LocalFrameGravityJacobian(robot_I_, qb);
    std::vector<Interval> df(n_);
    for (int i = 0; i < n_; ++i) {
      if (!active[i]) continue;
      Interval f = gc[i];
      for (int j = 0; j < n_; ++j) {
        df[j] = G(i, j);
        f += G(i, j) * d[j];
      }
      AbsoluteBound(Intersect(f, gn[i]), df, &(*out)[i]);
    }
  }

  void Attained(const Eigen::VectorXd& q, std::vector<double>* out) const override {
    const VectorX<Interval> g = models::LocalFrameGravity(robot_I_, Points(q));
    out->resize(n_);
    for (int i = 0; i < n_; ++i) (*out)[i] = Mignitude(g[i]);
  }

 private:
  const RobotModel<double>& robot_;
  RobotModel<Interval> robot_I_;
  int n_;
};

class GravityJacobianObjectives : public BoxObjectives {
 public:
  explicit GravityJacobianObjectives(const RobotModel<double>& robot)
      : robot_(robot),
        robot_I_(robot.Cast<Interval>()),
        kernel_(MakeJetKernel(robot)),
        n_(robot.dof()),
        pairs_(UpperTriangle(n_)) {}
  int count() const override { return static_cast<int>(pairs_.size()) + 1; }
  std::vector<bool> StructurallyIrrelevant() const override { return GravityIrrelevant(robot_); }

  void Bound(const Box& box, const std::vector<char>& active,
             std::vector<ObjectiveBound>* out) const override {
    const Eigen::VectorXd c = BoxCentre(box);
    const VectorX<Interval> d = Offsets(box, c);
    MatrixX<Interval> natural;
    std::vector<MatrixX<Interval>> dG;
    kernel_->GravityJacobian(box, &natural, &dG);
    const MatrixX<Interval> Gc = models::LocalFrameGravityJacobian(robot_I_, Points(c));
    MatrixX<Interval> F(n_, n_);
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        Interval f = Gc(i, j);
        for (int k = 0; k < n_; ++k) f += dG[k](i, j) * d[k];
        F(i, j) = Intersect(f, natural(i, j));
      }
    }
    F = SymmetricIntersection(F);
    std::vector<Interval> df(n_);
    for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
      if (!active[p]) continue;
      const auto [i, j] = pairs_[p];
      for (int k = 0; k < n_; ++k) {
        // ∂G_ij/∂q_k = ∂G_ji/∂q_k: both enclosures hold it.
        df[k] = Intersect(dG[k](i, j), dG[k](j, i));
      }
      AbsoluteBound(F(i, j), df, &(*out)[p]);
    }
    const int norm = static_cast<int>(pairs_.size());
    if (active[norm]) {
      ObjectiveBound& b = (*out)[norm];
      b.upper = SymmetricNormUpperBound(F);
      b.sensitivity.resize(n_);
      for (int k = 0; k < n_; ++k) b.sensitivity[k] = NormBound(dG[k]);
      b.monotone = Eigen::VectorXi::Zero(n_);
    }
  }

  void Attained(const Eigen::VectorXd& q, std::vector<double>* out) const override {
    const MatrixX<Interval> G = SymmetricIntersection(models::LocalFrameGravityJacobian(robot_I_, Points(q)));
    out->resize(count());
    for (int p = 0; p < static_cast<int>(pairs_.size()); ++p)
      (*out)[p] = Mignitude(G(pairs_[p].first, pairs_[p].second));
    (*out)[pairs_.size()] = SymmetricNormLowerBound(G);
  }

 private:
  const RobotModel<double>& robot_;
  RobotModel<Interval> robot_I_;
  std::unique_ptr<JetKernel> kernel_;
  int n_;
  std::vector<std::pair<int, int>> pairs_;
};

class InertiaObjectives : public BoxObjectives {
 public:
  explicit InertiaObjectives(const RobotModel<double>& robot)
      : robot_(robot), robot_I_(robot.Cast<Interval>()), n_(robot.dof()), pairs_(UpperTriangle(n_)) {}
  int count() const override { return static_cast<int>(pairs_.size()) + 2; }
  std::vector<bool> StructurallyIrrelevant() const override { return InertiaIrrelevant(robot_); }

  void Bound(const Box& box, const std::vector<char>& active,
             std::vector<ObjectiveBound>* out) const override {
    const Eigen::VectorXd c = BoxCentre(box);
    const VectorX<Interval> qb = BoxIntervals(box);
    const VectorX<Interval> d = Offsets(box, c);
    const MatrixX<Interval> Mc = models::Inertia(robot_I_, Points(c));
    const MatrixX<Interval> Mn = models::Inertia(robot_I_, qb);
    const std::vector<MatrixX<Interval>> D = models::InertiaDerivatives(robot_I_, qb);
    MatrixX<Interval> F(n_, n_);
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        Interval f = Mc(i, j);
        for (int k = 0; k < n_; ++k) f += D[k](i, j) * d[k];
        F(i, j) = Intersect(f, Mn(i, j));
      }
    }
    std::vector<Interval> df(n_);
    for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
      if (!active[p]) continue;
      const auto [i, j] = pairs_[p];
      for (int k = 0; k < n_; ++k) df[k] = D[k](i, j);
      AbsoluteBound(F(i, j), df, &(*out)[p]);
    }
    const int top = static_cast<int>(pairs_.size());
    Eigen::VectorXd sensitivity(n_);
    for (int k = 0; k < n_; ++k) sensitivity[k] = NormBound(D[k]);
    if (active[top]) {
      (*out)[top] = {LambdaMaxUpperBound(F), sensitivity, Eigen::VectorXi::Zero(n_)};
    }
    if (active[top + 1]) {
      (*out)[top + 1] = {-LambdaMinLowerBound(F), sensitivity, Eigen::VectorXi::Zero(n_)};
    }
  }

  void Attained(const Eigen::VectorXd& q, std::vector<double>* out) const override {
    const MatrixX<Interval> M = models::Inertia(robot_I_, Points(q));
    out->resize(count());
    for (int p = 0; p < static_cast<int>(pairs_.size()); ++p)
      (*out)[p] = Mignitude(M(pairs_[p].first, pairs_[p].second));
    (*out)[pairs_.size()] = LambdaMaxAttained(M);
    (*out)[pairs_.size() + 1] = -LambdaMinAttained(M);
  }

 private:
  const RobotModel<double>& robot_;
  RobotModel<Interval> robot_I_;
  int n_;
  std::vector<std::pair<int, int>> pairs_;
};

/// Upper bound of sqrt(Σ_k ‖Γ_k‖₂²) for interval slices Γ_k, rounded up.
double SliceNormBound(const std::vector<MatrixX<Interval>>& gamma) {
  double sum = 0.0;
  for (const MatrixX<Interval>& g : gamma) {
    const double s = SymmetricNormUpperBound(g);
    sum += s * s;
  }
  return std::sqrt(sum);  // IEEE sqrt honours the upward rounding mode
}

class CoriolisObjectives : public BoxObjectives {
 public:
  explicit CoriolisObjectives(const RobotModel<double>& robot)
      : robot_(robot), robot_I_(robot.Cast<Interval>()), kernel_(MakeJetKernel(robot)), n_(robot.dof()) {}
  int count() const override { return 1; }
  std::vector<bool> StructurallyIrrelevant() const override { return InertiaIrrelevant(robot_); }

  void Bound(const Box& box, const std::vector<char>& active,
             std::vector<ObjectiveBound>* out) const override {
    if (!active[0]) return;
    const Eigen::VectorXd c = BoxCentre(box);
    const VectorX<Interval> d = Offsets(box, c);
    std::vector<MatrixX<Interval>> natural;
    std::vector<std::vector<MatrixX<Interval>>> dgamma;
    kernel_->Christoffel(box, &natural, &dgamma);
    const std::vector<MatrixX<Interval>> gc = models::Christoffel(robot_I_, Points(c));
    std::vector<MatrixX<Interval>> gamma(n_, MatrixX<Interval>(n_, n_));
    for (int k = 0; k < n_; ++k) {
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j < n_; ++j) {
          Interval f = gc[k](i, j);
          for (int m = 0; m < n_; ++m) f += dgamma[m][k](i, j) * d[m];
          gamma[k](i, j) = Intersect(f, natural[k](i, j));
        }
      }
    }
    ObjectiveBound& b = (*out)[0];
    b.upper = SliceNormBound(gamma);
    b.sensitivity = Eigen::VectorXd::Zero(n_);
    for (int m = 0; m < n_; ++m)
      for (int k = 0; k < n_; ++k) b.sensitivity[m] += NormBound(dgamma[m][k]);
    b.monotone = Eigen::VectorXi::Zero(n_);
  }

  void Attained(const Eigen::VectorXd& q, std::vector<double>* out) const override {
    const std::vector<MatrixX<Interval>> gamma = models::Christoffel(robot_I_, Points(q));
    Interval sum(0.0);
    for (const MatrixX<Interval>& g : gamma) {
      const Interval s(SymmetricNormLowerBound(g));
      sum += s * s;
    }
    out->assign(1, std::nextafter(std::sqrt(sum.lower()), 0.0));
  }

 private:
  const RobotModel<double>& robot_;
  RobotModel<Interval> robot_I_;
  std::unique_ptr<JetKernel> kernel_;
  int n_;
};

}  // namespace

std::vector<std::pair<int, int>> UpperTriangle(int n) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) pairs.emplace_back(i, j);
  return pairs;
}

std::unique_ptr<BoxObjectives> MakeGravityObjectives(const RobotModel<double>& robot) {
  return std::make_unique<GravityObjectives>(robot);
}
std::unique_ptr<BoxObjectives> MakeGravityJacobianObjectives(const RobotModel<double>& robot) {
  return std::make_unique<GravityJacobianObjectives>(robot);
}
std::unique_ptr<BoxObjectives> MakeInertiaObjectives(const RobotModel<double>& robot) {
  return std::make_unique<InertiaObjectives>(robot);
}
std::unique_ptr<BoxObjectives> MakeCoriolisObjectives(const RobotModel<double>& robot) {
  return std::make_unique<CoriolisObjectives>(robot);
}

double CoriolisConstantAttained(const RobotModel<double>& robot, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& x) {
  const int n = robot.dof();
  const std::vector<MatrixX<Interval>> gamma = models::Christoffel(robot.Cast<Interval>(), Points(q));
  std::vector<Eigen::MatrixXd> mid;
  for (const MatrixX<Interval>& g : gamma) mid.push_back(Midpoint(g));
  // ‖B(x, x)‖ / ‖x‖², soundly, for one x.
  auto value = [&](const Eigen::VectorXd& v) {
    Interval norm2(0.0), vv(0.0);
    for (int i = 0; i < n; ++i) vv += Interval(v[i]) * v[i];
    for (int k = 0; k < n; ++k) {
      Interval y(0.0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) y += Interval(v[i]) * gamma[k](i, j) * v[j];
      norm2 += y * y;
    }
    const double lower = std::nextafter(std::sqrt(norm2.lower()), 0.0);
    return -((-lower) / vv.upper());  // lower / ‖x‖², rounded down
  };
  if (x.size() == n && x.squaredNorm() > 0.0) return value(x);
  double best = 0.0;
  for (int start = 0; start < n; ++start) {
    Eigen::VectorXd v = Eigen::VectorXd::Constant(n, 0.3);
    v[start] = 1.0;
    v.normalize();
    for (int iteration = 0; iteration < 30; ++iteration) {
      Eigen::VectorXd next = Eigen::VectorXd::Zero(n);  // ∝ ∇_x ‖B(x,x)‖²
      for (int k = 0; k < n; ++k) next += (v.dot(mid[k] * v)) * (mid[k] * v);
      if (next.norm() == 0.0) break;
      v = next.normalized();
    }
    best = std::max(best, value(v));
  }
  return best;
}

}  // namespace robocert::analysis
