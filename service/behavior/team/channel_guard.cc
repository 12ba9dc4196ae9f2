#include "service/behavior/team/channel_guard.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

// An opponent this close to the ball is the chaser's (metres).
constexpr double kOnBallDist = 2.0;
// Spots stay this far inside the pitch (metres).
constexpr double kPitchInset = 1.0;

}  // namespace

std::optional<Vector2D> ChannelGuard::Spot(const WorldState& w, int unum, double line_x,
                                           const Vector2D& home, const ServerParam& sp,
                                           int chaser_unum) const {
  const ProximityAssignerOptions& o = options_;
  double side = 0.0;
  if (unum == 4 || unum == 5) {
    if (chaser_unum == unum) return std::nullopt;
    side = unum == 4 ? -1.0 : 1.0;
  } else if ((unum == 2 || unum == 3) && o.channel_centre_back_covers && chaser_unum == unum + 2) {
    side = unum == 2 ? -1.0 : 1.0;
  } else {
    return std::nullopt;
  }
  if (w.ball.pos.x > o.channel_max_ball_x) return std::nullopt;
  const PlayerState* guarded = nullptr;
  for (const PlayerState& opp : w.opponents) {
    if (opp.goalie) continue;
    if (opp.pos.y * side < o.channel_min_abs_y) continue;
    if (opp.pos.x > line_x + o.channel_ahead_of_line) continue;
    if (opp.pos.Dist(w.ball.pos) < kOnBallDist) continue;
    if (guarded == nullptr || opp.pos.x < guarded->pos.x) guarded = &opp;
  }
  if (guarded == nullptr) return std::nullopt;
  const double half_l = sp.pitch_length * 0.5 - kPitchInset;
  const double half_w = sp.pitch_width * 0.5 - kPitchInset;
  const Vector2D spot(std::max(guarded->pos.x - o.channel_goal_side_dist, -half_l),
                      std::clamp(guarded->pos.y - side * o.channel_inside_dist, -half_w, half_w));
  if (spot.Dist(home) > o.channel_max_dist) return std::nullopt;
  return spot;
}

}  // namespace ss2d
