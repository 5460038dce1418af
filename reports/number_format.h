#pragma once
/// @file
/// Numbers as a reader sees them in a report: 6 significant digits, and bounds rounded outward
/// on purpose (a printed lower bound never exceeds the stored one, a printed upper bound is
/// never below it), so rounding for display cannot make a bound claim more than was proven.

#include <string>

namespace robocert::reports {

/// x to `digits` significant digits ("inf", "-inf", "nan" as such).
std::string FormatNumber(double x, int digits = 6);
/// The largest `digits`-digit decimal ≤ x.
std::string FormatLower(double x, int digits = 6);
/// The smallest `digits`-digit decimal ≥ x.
std::string FormatUpper(double x, int digits = 6);
/// "[lower, upper]" with FormatLower and FormatUpper; one number when lower == upper.
std::string FormatRange(double lower, double upper, int digits = 6);

}  // namespace robocert::reports
