#pragma once
/// @file
/// Eigen values as JSON: vectors as lists, matrices as row-major nested lists.

#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace robocert::cli {

template <typename Derived>
nlohmann::json ToJson(const Eigen::MatrixBase<Derived>& m) {
  if (m.cols() == 1) {
    nlohmann::json list = nlohmann::json::array();
    for (int i = 0; i < m.rows(); ++i) list.push_back(static_cast<double>(m(i, 0)));
    return list;
  }
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(static_cast<double>(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

/// A finite number, or null for ±∞ (JSON has no infinity): "unlimited".
inline nlohmann::json FiniteOrNull(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

}  // namespace robocert::cli
