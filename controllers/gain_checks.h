#pragma once
/// @file
/// Checks shared by the controllers' Validate functions: a gain vector of the right size with
/// finite, non-negative (or strictly positive) entries, reported with its field name.

#include <string>

#include <Eigen/Core>

namespace robocert::controllers {

/// Empty when `gains` has size n and finite entries that are > 0 (`strictly_positive`) or
/// >= 0; otherwise "NAME = [..]: must have n entries" or "NAME[i] = v: must be > 0".
std::string CheckGains(const Eigen::VectorXd& gains, int n, const std::string& name,
                       bool strictly_positive);

/// "[a, b, c]" for messages.
std::string FormatVector(const Eigen::VectorXd& values);

}  // namespace robocert::controllers
