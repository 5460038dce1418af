#include "reports/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace robocert::reports {
namespace {

std::string Printf(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

// Rounds x to `digits` digits in the direction `sign` (−1 down, +1 up): print, read back, and
// step the last printed digit while the printed value is on the wrong side of x.
std::string Directed(double x, int digits, int sign) {
  if (!std::isfinite(x)) return FormatNumber(x, digits);
  std::string text = Printf(x, digits);
  for (int attempt = 0; attempt < 4; ++attempt) {
    const double printed = std::strtod(text.c_str(), nullptr);
    if (sign < 0 ? printed <= x : printed >= x) return text;
    const double ulp = std::pow(10.0, std::floor(std::log10(std::abs(printed))) - (digits - 1));
    text = Printf(printed + sign * ulp, digits);
  }
  return text;
}

}  // namespace

std::string FormatNumber(double x, int digits) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return Printf(x, digits);
}

std::string FormatLower(double x, int digits) { return Directed(x, digits, -1); }

std::string FormatUpper(double x, int digits) { return Directed(x, digits, +1); }

std::string FormatRange(double lower, double upper, int digits) {
  if (lower == upper) return FormatNumber(lower, digits);
  std::string range = "[";
  range += FormatLower(lower, digits);
  range += ", ";
  range += FormatUpper(upper, digits);
  range += "]";
  return range;
}

}  // namespace robocert::reports
