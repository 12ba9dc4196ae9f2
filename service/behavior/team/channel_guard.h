// ChannelGuard: where a side back stands while a winger of theirs runs in
// his channel (between our back line and the touch line), so that the
// ball played down the line into our by-line corner is his first.
//
// Active in defence while the ball is at x <= channel_max_ball_x (our
// frame). The side back of a side is unum 4 (y < 0) or 5 (y > 0); his
// channel holds the opponents at |y| >= channel_min_abs_y on his side,
// within channel_ahead_of_line of our back line (x <= line_x + that) and
// not on the ball (within 2 m of it: the chaser's). Of those, the deepest
// (smallest x) is guarded: the spot is channel_goal_side_dist nearer our
// by-line and channel_inside_dist nearer the middle than he is, inside the
// pitch, and only when it is within channel_max_dist of the side back's
// home (ProximityAssignerOptions holds the parameters). While the side
// back is our ball chaser, nobody guards his channel, or with
// channel_centre_back_covers the centre back of that side (2 for y < 0,
// 3 for y > 0) does. The caller decides when it applies (ChainStrategy:
// in defence in play on, and with channel_at_kick_ins at their kick-ins).
// Immutable; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_CHANNEL_GUARD_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_CHANNEL_GUARD_H_

#include <optional>

#include "service/behavior/team/defensive_assigner.h"
#include "service/geom/vector2d.h"
#include "service/params/server_param.h"
#include "service/world/world_state.h"

namespace ss2d {

class ChannelGuard {
 public:
  explicit ChannelGuard(const ProximityAssignerOptions& options = {}) : options_(options) {}

  // The spot of `unum` (4 and 5, or with channel_centre_back_covers 2 and
  // 3 while `chaser_unum` is their side's side back) with our back line at
  // `line_x` and `home` self's formation home; nullopt when the channel is
  // empty, self does not guard it, or the guard is off.
  std::optional<Vector2D> Spot(const WorldState& w, int unum, double line_x, const Vector2D& home,
                               const ServerParam& sp, int chaser_unum = 0) const;

 private:
  ProximityAssignerOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_CHANNEL_GUARD_H_
