#include "service/physics/tackle_and_catch.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

struct CatchArea {
  double l_min;
  double l_max;
  double half_w;
};

CatchArea AreaOf(const ServerParam& sp, const PlayerType& type) {
  const double delta = sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
  return {sp.catchable_area_l - delta, sp.catchable_area_l + delta, sp.catchable_area_w * 0.5};
}

// Probability for the ball at (x, y) in the catch frame.
double CatchProbAt(const ServerParam& sp, const CatchArea& a, double x, double y) {
  // RArea::inArea: x in [0, l], |y| <= w/2 (S:src/player.cpp goalieCatch).
  if (x < 0.0 || x > a.l_max || std::fabs(y) > a.half_w) return 0.0;
  if (x <= a.l_min) return sp.catch_probability;
  if (a.l_max - a.l_min <= 0.0) return 0.0;
  const double p =
      sp.catch_probability - sp.catch_probability * ((x - a.l_min) / (a.l_max - a.l_min));
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace

double TackleSuccessProbability(const ServerParam& sp, const Vector2D& player_pos, double body,
                                const Vector2D& ball_pos, bool foul_exponent) {
  const Vector2D rel = (ball_pos - player_pos).Rotated(-body);
  const double len = rel.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(len) <= 1.0e-5) return 0.0;
  const double e = foul_exponent ? sp.foul_exponent : sp.tackle_exponent;
  const double fail =
      std::pow(std::fabs(rel.x) / len, e) + std::pow(std::fabs(rel.y) / sp.tackle_width, e);
  return fail < 1.0 ? 1.0 - fail : 0.0;
}

Vector2D TackleAccel(const ServerParam& sp, const Vector2D& player_pos, double body,
                     const Vector2D& ball_pos, double dir) {
  const double angle = std::clamp(dir, sp.min_moment, sp.max_moment);
  double eff = (sp.max_back_tackle_power + (sp.max_tackle_power - sp.max_back_tackle_power) *
                                               (1.0 - std::fabs(angle) / 180.0)) *
               sp.tackle_power_rate;
  const double ball_dir = AngleDiff((ball_pos - player_pos).Angle(), body);
  eff *= 1.0 - 0.5 * (std::fabs(ball_dir) / 180.0);
  return Vector2D::Polar(eff, angle + body);
}

double CatchProbability(const ServerParam& sp, const PlayerType& type, const Vector2D& goalie_pos,
                        double body, double dir, const Vector2D& ball_pos) {
  const double d = std::clamp(dir, sp.min_catch_angle, sp.max_catch_angle);
  const Vector2D rel = (ball_pos - goalie_pos).Rotated(-(body + d));
  return CatchProbAt(sp, AreaOf(sp, type), rel.x, rel.y);
}

BestCatch BestCatchDirection(const ServerParam& sp, const PlayerType& type,
                             const Vector2D& goalie_pos, double body, const Vector2D& ball_pos) {
  const CatchArea a = AreaOf(sp, type);
  const Vector2D rel = ball_pos - goalie_pos;
  const double dist = rel.Length();
  const double ball_dir = AngleDiff(rel.Angle(), body);
  BestCatch best;
  // The probability only depends on the forward offset x, which is
  // smallest when the ball sits at the side edge |y| = w/2; but a ball
  // straight ahead (y = 0) is the most robust. Try the direct aim and the
  // two edge aims and keep the best legal one.
  const double edge = dist > a.half_w ? RadToDeg(std::asin(a.half_w / dist)) : 90.0;
  const double candidates[3] = {ball_dir, ball_dir - edge * 0.999, ball_dir + edge * 0.999};
  for (double c : candidates) {
    const double d = std::clamp(NormalizeAngle(c), sp.min_catch_angle, sp.max_catch_angle);
    const double p = CatchProbability(sp, type, goalie_pos, body, d, ball_pos);
    if (p > best.probability + 1e-12) {
      best.probability = p;
      best.dir = d;
    }
  }
  return best;
}

double ReliableCatchDistance(const ServerParam& sp, const PlayerType& type) {
  const CatchArea a = AreaOf(sp, type);
  return std::hypot(a.l_min, a.half_w);
}

double MaxCatchDistance(const ServerParam& sp, const PlayerType& type) {
  const CatchArea a = AreaOf(sp, type);
  return std::hypot(a.l_max, a.half_w);
}

}  // namespace ss2d
