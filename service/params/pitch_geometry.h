// Pitch geometry derived from ServerParam, in our frame (we attack toward
// +x; their goal line at x = pitch_length / 2).
//
// Free functions of plain values; thread-safe.
#ifndef SS2D_SERVICE_PARAMS_PITCH_GEOMETRY_H_
#define SS2D_SERVICE_PARAMS_PITCH_GEOMETRY_H_

#include <cmath>

#include "service/geom/angle.h"
#include "service/geom/vector2d.h"
#include "service/params/server_param.h"

namespace ss2d {

// The angle (degrees, 0..180) between their goal posts seen from `from`:
// about 65 at the penalty spot, 46 at the edge of the box in the middle,
// 5 at the corner of their by-line (51, 17).
inline double TheirGoalMouthAngle(const ServerParam& sp, const Vector2D& from) {
  const double goal_x = sp.pitch_length * 0.5;
  const double half = sp.goal_width * 0.5;
  const double a = (Vector2D(goal_x, half) - from).Angle();
  const double b = (Vector2D(goal_x, -half) - from).Angle();
  return std::fabs(AngleDiff(a, b));
}

}  // namespace ss2d

#endif  // SS2D_SERVICE_PARAMS_PITCH_GEOMETRY_H_
