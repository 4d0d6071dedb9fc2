// A small 2D vector and angle helpers for the soccer simulator. Plain doubles, no SIMD
// tricks, so that results are bit-identical for a seed (see soccer/README.md).
#pragma once

#include <cmath>

namespace horde::soccer {

// pi to double precision.
inline constexpr double kPi = 3.14159265358979323846;

// A point or a displacement on the field, metres.
struct Vec2 {
  double x = 0;  // along the field length, towards the opponent goal of the left team
  double y = 0;  // across the field, to the left of +x

  // The origin, or (x, y).
  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  // Component-wise arithmetic and comparison.
  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;
};

// Scalar times vector.
inline constexpr Vec2 operator*(double s, Vec2 v) { return {s * v.x, s * v.y}; }
// Scalar product.
inline constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// z-component of the 3D cross product: > 0 when b is to the left of a.
inline constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// Squared length (no square root on hot paths that only compare).
inline constexpr double norm2(Vec2 v) { return dot(v, v); }
// Euclidean length.
inline double norm(Vec2 v) { return std::sqrt(norm2(v)); }
// Distance between two points.
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
// Unit vector along v; (1, 0) for a zero vector so callers never divide by zero.
inline Vec2 unit(Vec2 v) {
  const double n = norm(v);
  return n > 1e-12 ? v / n : Vec2{1, 0};
}
// v turned by +90 degrees (the left normal).
inline constexpr Vec2 left_normal(Vec2 v) { return {-v.y, v.x}; }
// Unit vector at angle a (radians from +x).
inline Vec2 from_angle(double a) { return {std::cos(a), std::sin(a)}; }
// Direction of v in (-pi, pi].
inline double angle_of(Vec2 v) { return std::atan2(v.y, v.x); }
// v rotated by angle a.
inline Vec2 rotated(Vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
// v rotated by the angle whose cosine and sine are given (saves trig in loops).
inline constexpr Vec2 rotated(Vec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
// a wrapped into (-pi, pi].
inline double wrap_angle(double a) {
  if (a > -kPi && a <= kPi) return a;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}
// Degrees to radians.
inline constexpr double deg(double degrees) { return degrees * (kPi / 180.0); }
// x limited to [lo, hi].
inline constexpr double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

}  // namespace horde::soccer
