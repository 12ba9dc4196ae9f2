// Vector2D: a 2-D point or vector in metres, the value type of all geometry.
//
// A thin value wrapper over Eigen::Vector2d with the soccer-simulation
// vocabulary (polar construction in degrees, angle of a vector, rotation).
// Angles follow rcssserver: degrees, measured from +x toward +y.
// Cheap to copy; safe to share between threads (immutable use).
#ifndef SS2D_SERVICE_GEOM_VECTOR2D_H_
#define SS2D_SERVICE_GEOM_VECTOR2D_H_

#include <Eigen/Core>
#include <cmath>

#include "service/geom/angle.h"

namespace ss2d {

struct Vector2D {
  double x = 0.0;
  double y = 0.0;

  constexpr Vector2D() = default;
  constexpr Vector2D(double x_in, double y_in) : x(x_in), y(y_in) {}
  explicit Vector2D(const Eigen::Vector2d& v) : x(v.x()), y(v.y()) {}

  // The vector of length `r` in direction `dir_deg`.
  static Vector2D Polar(double r, double dir_deg) {
    const double rad = DegToRad(dir_deg);
    return {r * std::cos(rad), r * std::sin(rad)};
  }

  Eigen::Vector2d ToEigen() const { return {x, y}; }

  // sqrt rather than std::hypot: pitch-sized values cannot overflow, and
  // hypot's care for that was 5 % of the brain's CPU (session 18, perf).
  double Length() const { return std::sqrt(x * x + y * y); }
  double SquaredLength() const { return x * x + y * y; }
  // Degrees in (-180, 180]; 0 for the zero vector.
  double Angle() const { return (x == 0.0 && y == 0.0) ? 0.0 : RadToDeg(std::atan2(y, x)); }
  double Dist(const Vector2D& o) const { return std::sqrt(SquaredDist(o)); }
  double SquaredDist(const Vector2D& o) const {
    return (x - o.x) * (x - o.x) + (y - o.y) * (y - o.y);
  }
  double Dot(const Vector2D& o) const { return x * o.x + y * o.y; }
  double Cross(const Vector2D& o) const { return x * o.y - y * o.x; }

  // This vector rotated by `deg` degrees.
  Vector2D Rotated(double deg) const {
    const double rad = DegToRad(deg);
    const double c = std::cos(rad), s = std::sin(rad);
    return {x * c - y * s, x * s + y * c};
  }
  // This vector scaled to length `len` (the zero vector stays zero).
  Vector2D WithLength(double len) const {
    const double l = Length();
    return l > 0.0 ? Vector2D(x * len / l, y * len / l) : Vector2D();
  }

  constexpr Vector2D operator+(const Vector2D& o) const { return {x + o.x, y + o.y}; }
  constexpr Vector2D operator-(const Vector2D& o) const { return {x - o.x, y - o.y}; }
  constexpr Vector2D operator-() const { return {-x, -y}; }
  constexpr Vector2D operator*(double s) const { return {x * s, y * s}; }
  constexpr Vector2D operator/(double s) const { return {x / s, y / s}; }
  Vector2D& operator+=(const Vector2D& o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  Vector2D& operator-=(const Vector2D& o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  Vector2D& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  constexpr bool operator==(const Vector2D& o) const { return x == o.x && y == o.y; }
  constexpr bool operator!=(const Vector2D& o) const { return !(*this == o); }
};

inline constexpr Vector2D operator*(double s, const Vector2D& v) { return v * s; }

}  // namespace ss2d

#endif  // SS2D_SERVICE_GEOM_VECTOR2D_H_
