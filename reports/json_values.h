#pragma once
/// @file
/// Numbers and Eigen vectors as JSON values for the records: JSON has no infinity or NaN, so
/// those become null ("unlimited" or "undefined", as the key's documentation says).

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace robocert::reports {

/// x, or null when x is ±∞ or NaN.
inline nlohmann::json Number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

/// The text of a JSON output: indented by 2, newline-terminated, and invalid UTF-8 (a robot
/// name read from a file) replaced by U+FFFD rather than thrown on.
inline std::string JsonText(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

/// The entries of v as a list of Number(v[i]).
inline nlohmann::json List(const Eigen::VectorXd& v) {
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) list.push_back(Number(v[i]));
  return list;
}

}  // namespace robocert::reports
