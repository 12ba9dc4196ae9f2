// Angle helpers in degrees, the unit rcssserver uses everywhere.
#ifndef SS2D_SERVICE_GEOM_ANGLE_H_
#define SS2D_SERVICE_GEOM_ANGLE_H_

#include <cmath>

namespace ss2d {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// `deg` normalized into (-180, 180].
inline double NormalizeAngle(double deg) {
  if (!std::isfinite(deg)) return 0.0;
  deg = std::fmod(deg, 360.0);
  if (deg > 180.0) deg -= 360.0;
  if (deg <= -180.0) deg += 360.0;
  return deg;
}

// The signed difference a - b, normalized into (-180, 180].
inline double AngleDiff(double a, double b) { return NormalizeAngle(a - b); }

}  // namespace ss2d

#endif  // SS2D_SERVICE_GEOM_ANGLE_H_
