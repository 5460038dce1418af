#pragma once
/// @file
/// 3 × 3 products that skip the factors known to be exactly 0 or 1. Joint rotations about a
/// coordinate axis and identity joint placements are mostly exact zeros and ones; for intervals
/// and Jets over intervals every skipped product is several rounded multiplications saved. The
/// result is the same set: x · [0, 0] = [0, 0], x + [0, 0] = x and x · [1, 1] = x exactly (only
/// the order of the remaining additions may differ from Eigen's, which stays sound).
///
/// Uses the scalar's IsExactly (models/scalars.h, or found by argument-dependent lookup).

#include "models/scalars.h"

namespace robocert::models {

namespace structured {

/// sum += a · b, skipping exact zeros and ones; `started` says whether sum holds a term yet.
template <typename T>
void AddProduct(const T& a, const T& b, bool* started, T* sum) {
  if (IsExactly(a, 0.0) || IsExactly(b, 0.0)) return;
  const T term = IsExactly(a, 1.0) ? b : (IsExactly(b, 1.0) ? a : T(a * b));
  if (*started) {
    *sum += term;
  } else {
    *sum = term;
    *started = true;
  }
}

/// a · b − c · d, skipping exact zeros and ones; [0, 0] − y is −y exactly.
template <typename T>
T DifferenceOfProducts(const T& a, const T& b, const T& c, const T& d) {
  bool started = false;
  T sum(0.0);
  AddProduct(a, b, &started, &sum);
  if (IsExactly(c, 0.0) || IsExactly(d, 0.0)) return sum;
  const T term = IsExactly(c, 1.0) ? d : (IsExactly(d, 1.0) ? c : T(c * d));
  return started ? T(sum - term) : T(-term);
}

}  // namespace structured

/// A · B.
template <typename T>
Matrix3<T> StructuredProduct(const Matrix3<T>& A, const Matrix3<T>& B) {
  Matrix3<T> C;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      bool started = false;
      T sum(0.0);
      for (int k = 0; k < 3; ++k) structured::AddProduct(A(i, k), B(k, j), &started, &sum);
      C(i, j) = sum;
    }
  }
  return C;
}

/// A · x.
template <typename T>
Vector3<T> StructuredProduct(const Matrix3<T>& A, const Vector3<T>& x) {
  Vector3<T> y;
  for (int i = 0; i < 3; ++i) {
    bool started = false;
    T sum(0.0);
    for (int k = 0; k < 3; ++k) structured::AddProduct(A(i, k), x[k], &started, &sum);
    y[i] = sum;
  }
  return y;
}

/// Aᵀ · x.
template <typename T>
Vector3<T> StructuredTransposeProduct(const Matrix3<T>& A, const Vector3<T>& x) {
  Vector3<T> y;
  for (int i = 0; i < 3; ++i) {
    bool started = false;
    T sum(0.0);
    for (int k = 0; k < 3; ++k) structured::AddProduct(A(k, i), x[k], &started, &sum);
    y[i] = sum;
  }
  return y;
}

/// a × b, in Eigen's order of operations.
template <typename T>
Vector3<T> StructuredCross(const Vector3<T>& a, const Vector3<T>& b) {
  return Vector3<T>(structured::DifferenceOfProducts(a[1], b[2], a[2], b[1]),
                    structured::DifferenceOfProducts(a[2], b[0], a[0], b[2]),
                    structured::DifferenceOfProducts(a[0], b[1], a[1], b[0]));
}

/// a · b.
template <typename T>
T StructuredDot(const Vector3<T>& a, const Vector3<T>& b) {
  bool started = false;
  T sum(0.0);
  for (int k = 0; k < 3; ++k) structured::AddProduct(a[k], b[k], &started, &sum);
  return sum;
}

}  // namespace robocert::models
