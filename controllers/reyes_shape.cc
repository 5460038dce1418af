#include "controllers/reyes_shape.h"

#include <limits>
#include <numbers>

namespace robocert::controllers {

std::string ToString(ReyesShape shape) {
  switch (shape) {
    case ReyesShape::kTanh:
      return "tanh";
    case ReyesShape::kSinh:
      return "sinh";
    case ReyesShape::kAtan:
      return "atan";
  }
  return "?";
}

double ShapeBound(ReyesShape shape) {
  switch (shape) {
    case ReyesShape::kTanh:
      return 1.0;
    case ReyesShape::kAtan:
      return std::numbers::pi / 2.0;
    case ReyesShape::kSinh:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

double ShapePotential(ReyesShape shape, double x) {
  const double a = std::abs(x);
  switch (shape) {
    case ReyesShape::kTanh:
      // ln cosh a = a + ln((1 + e^{−2a})/2), stable for large a.
      return a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0);
    case ReyesShape::kSinh:
      // cosh a − 1 = 2 sinh²(a/2), without cancellation near 0.
      return 2.0 * std::sinh(a / 2.0) * std::sinh(a / 2.0);
    case ReyesShape::kAtan:
      return a * std::atan(a) - 0.5 * std::log1p(a * a);
  }
  return 0.0;
}

}  // namespace robocert::controllers
