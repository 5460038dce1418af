#include "models/scalars.h"

#include <stdexcept>

namespace robocert {

#ifndef NDEBUG
void UpwardRoundingArith::CheckUpward() {
  if (std::fegetround() != FE_UPWARD) {
    throw std::logic_error(
        "interval arithmetic used outside an UpwardRounding scope: the enclosure would be unsound");
  }
}
#endif

namespace {

// glibc documents sin/cos to within a few ulp in every rounding mode; 1e-15 absolute is about
// nine ulp at 1 and covers that for every result in [−1, 1].
constexpr double kTrigSlack = 1e-15;
constexpr double kTwoPi = 6.283185307179586;
// An extremum within this many periods of an endpoint counts as inside: conservative, and the
// value there differs from ±1 by far less than kTrigSlack.
constexpr double kPeriodMargin = 1e-9;

Interval Widen(double a, double b) {
  const double lo = std::min(a, b);
  const double hi = std::max(a, b);
  return Interval(std::max(-1.0, lo - kTrigSlack), std::min(1.0, hi + kTrigSlack));
}

// Does [lo, hi] contain a point phase + 2kπ for some integer k? Conservative: may say yes for a
// point just outside.
bool ContainsPhase(double lo, double hi, double phase) {
  const double k_lo = std::ceil((lo - phase) / kTwoPi - kPeriodMargin);
  const double k_hi = std::floor((hi - phase) / kTwoPi + kPeriodMargin);
  return k_lo <= k_hi;
}

// f is sin or cos; max_phase/min_phase are where f reaches +1 and −1.
template <typename F>
Interval PeriodicEnclosure(const Interval& x, F f, double max_phase, double min_phase) {
  const double lo = x.lower();
  const double hi = x.upper();
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo >= kTwoPi) return Interval(-1.0, 1.0);
  Interval y = Widen(f(lo), f(hi));
  if (ContainsPhase(lo, hi, max_phase)) y = Interval(y.lower(), 1.0);
  if (ContainsPhase(lo, hi, min_phase)) y = Interval(-1.0, y.upper());
  return y;
}

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kPi = 3.141592653589793;

}  // namespace

Interval sin(const Interval& x) {
  if (x.lower() == 0.0 && x.upper() == 0.0) return Interval(0.0);
  return PeriodicEnclosure(x, [](double v) { return std::sin(v); }, kHalfPi, -kHalfPi);
}

Interval cos(const Interval& x) {
  if (x.lower() == 0.0 && x.upper() == 0.0) return Interval(1.0);
  return PeriodicEnclosure(x, [](double v) { return std::cos(v); }, 0.0, kPi);
}

}  // namespace robocert
