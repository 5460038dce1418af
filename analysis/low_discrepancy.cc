#include "analysis/low_discrepancy.h"

#include <stdexcept>

namespace robocert::analysis {

Eigen::VectorXd HaltonPoint(int index, int dims) {
  static constexpr int kPrimes[32] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29, 31,
                                      37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79,
                                      83, 89, 97, 101, 103, 107, 109, 113, 127, 131};
  if (dims < 1 || dims > 32 || index < 1) throw std::logic_error("HaltonPoint: bad arguments");
  Eigen::VectorXd x(dims);
  for (int d = 0; d < dims; ++d) {
    const int base = kPrimes[d];
    double f = 1.0, r = 0.0;
    for (int i = index; i > 0; i /= base) {
      f /= base;
      r += f * (i % base);
    }
    x[d] = r;
  }
  return x;
}

std::vector<Eigen::VectorXd> BoxCorners(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const int n = static_cast<int>(lower.size());
  std::vector<Eigen::VectorXd> corners;
  for (long mask = 0; mask < (1L << n); ++mask) {
    Eigen::VectorXd c = lower;
    for (int j = 0; j < n; ++j)
      if (mask & (1L << j)) c[j] = upper[j];
    corners.push_back(c);
  }
  return corners;
}

}  // namespace robocert::analysis
