#pragma once
/// @file
/// Spatial (6-D) vectors in the base frame, Featherstone's notation, for the chain algorithms.
/// Internal to models/: a motion m = (ω, v_O) and a force f = (n_O, f) are both taken at the base
/// origin O, so vectors of different links add without transforms.

#include "models/scalars.h"

namespace robocert::models::spatial {

template <typename T>
struct Motion {
  Vector3<T> w;  ///< angular velocity [rad/s]
  Vector3<T> v;  ///< velocity of the point at the base origin [m/s]
};

template <typename T>
struct Force {
  Vector3<T> n;  ///< moment about the base origin [N·m]
  Vector3<T> f;  ///< force [N]
};

/// Mass properties about the base origin: mass m, first moment h = m c, and rotational inertia
/// about the origin Ī = I_c + m([c]×[c]×ᵀ). Composite bodies are plain sums.
template <typename T>
struct SpatialInertia {
  T m;
  Vector3<T> h;
  Matrix3<T> I;
  SpatialInertia& operator+=(const SpatialInertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }
};

/// Momentum I·s of a body with inertia I moving with s: (Ī ω + h × v, m v − h × ω).
template <typename T>
Force<T> Apply(const SpatialInertia<T>& I, const Motion<T>& s) {
  return {I.I * s.w + I.h.cross(s.v), I.m * s.v - I.h.cross(s.w)};
}

/// Motion cross product a ×m b = (ω_a × ω_b, ω_a × v_b + v_a × ω_b).
template <typename T>
Motion<T> Cross(const Motion<T>& a, const Motion<T>& b) {
  return {a.w.cross(b.w), a.w.cross(b.v) + a.v.cross(b.w)};
}

/// Force cross product a ×* f = (ω_a × n + v_a × f, ω_a × f).
template <typename T>
Force<T> Cross(const Motion<T>& a, const Force<T>& f) {
  return {a.w.cross(f.n) + a.v.cross(f.f), a.w.cross(f.f)};
}

/// Power pairing sᵀ f = ω·n + v·f.
template <typename T>
T Dot(const Motion<T>& s, const Force<T>& f) {
  return s.w.dot(f.n) + s.v.dot(f.f);
}

template <typename T>
Force<T> operator+(const Force<T>& a, const Force<T>& b) {
  return {a.n + b.n, a.f + b.f};
}
template <typename T>
Force<T> operator-(const Force<T>& a, const Force<T>& b) {
  return {a.n - b.n, a.f - b.f};
}
template <typename T>
Motion<T> operator+(const Motion<T>& a, const Motion<T>& b) {
  return {a.w + b.w, a.v + b.v};
}
template <typename T>
Motion<T> operator*(const Motion<T>& a, const T& s) {
  return {a.w * s, a.v * s};
}

}  // namespace robocert::models::spatial
