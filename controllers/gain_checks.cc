#include "controllers/gain_checks.h"

#include <cmath>
#include <sstream>

namespace robocert::controllers {

std::string FormatVector(const Eigen::VectorXd& values) {
  std::ostringstream out;
  out << "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << "]";
  return out.str();
}

std::string CheckGains(const Eigen::VectorXd& gains, int n, const std::string& name,
                       bool strictly_positive) {
  if (gains.size() != n) {
    return name + " = " + FormatVector(gains) + ": must have " + std::to_string(n) +
           " entries (one per joint)";
  }
  for (int i = 0; i < n; ++i) {
    const double v = gains[i];
    const bool ok = std::isfinite(v) && (strictly_positive ? v > 0.0 : v >= 0.0);
    if (!ok) {
      std::ostringstream out;
      out << name << "[" << i << "] = " << v << ": must be a finite gain "
          << (strictly_positive ? "> 0" : ">= 0");
      return out.str();
    }
  }
  return "";
}

}  // namespace robocert::controllers
