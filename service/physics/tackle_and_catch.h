// Tackle and goalie-catch probabilities and the tackle's effect on the
// ball, noise-free (S:src/player.cpp Player::tackle, Player::goalieCatch).
//
// Tackle: with the ball at (x, y) in the tackler's body frame,
//   L = tackle_dist if x > 0 else tackle_back_dist (L = 0: always fails)
//   fail = (|x|/L)^e + (|y|/tackle_width)^e, e = tackle_exponent, or
//          foul_exponent for a foul tackle while an opponent can kick;
//   success = max(0, 1 - fail).
// Catch: the area is a rectangle along body + dir, x in [0, l], |y| <= w/2,
// with l_min/l_max = catchable_area_l -/+ catchable_area_l*(stretch - 1).
// The probability is catch_probability inside l_min and falls linearly to
// 0 at l_max. Pure functions; thread-safe.
#ifndef SS2D_SERVICE_PHYSICS_TACKLE_AND_CATCH_H_
#define SS2D_SERVICE_PHYSICS_TACKLE_AND_CATCH_H_

#include "service/geom/vector2d.h"
#include "service/params/player_type.h"
#include "service/params/server_param.h"

namespace ss2d {

// The probability that (tackle ...) from `player_pos` facing `body` gets
// the ball at `ball_pos`. `foul_exponent` selects the foul variant (a foul
// tackle while an opponent can kick the ball).
double TackleSuccessProbability(const ServerParam& sp, const Vector2D& player_pos, double body,
                                const Vector2D& ball_pos, bool foul_exponent = false);

// The ball acceleration (before the cap) of a successful v12+ tackle
// toward `dir` degrees relative to the body:
//   (max_back + (max - max_back)(1 - |dir|/180)) * tackle_power_rate
//   * (1 - 0.5 |ball direction relative to body| / 180).
Vector2D TackleAccel(const ServerParam& sp, const Vector2D& player_pos, double body,
                     const Vector2D& ball_pos, double dir);

// The probability that (catch dir) catches the ball at `ball_pos`; dir is
// relative to the body and clamped to [min_catch_angle, max_catch_angle].
double CatchProbability(const ServerParam& sp, const PlayerType& type, const Vector2D& goalie_pos,
                        double body, double dir, const Vector2D& ball_pos);

// The catch direction (relative to the body) that maximises the catch
// probability for the ball at `ball_pos`, and that probability.
struct BestCatch {
  double dir = 0.0;
  double probability = 0.0;
};
BestCatch BestCatchDirection(const ServerParam& sp, const PlayerType& type,
                             const Vector2D& goalie_pos, double body, const Vector2D& ball_pos);

// The longest distance at which a catch is certain (catch_probability = 1)
// for a well-aimed catch: hypot(l_min, w/2); and the longest distance at
// which it is possible: hypot(l_max, w/2).
double ReliableCatchDistance(const ServerParam& sp, const PlayerType& type);
double MaxCatchDistance(const ServerParam& sp, const PlayerType& type);

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_TACKLE_AND_CATCH_H_
