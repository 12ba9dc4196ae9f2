#include "service/chain/pass_course.h"

#include <algorithm>
#include <cmath>

#include "service/chain/reach_check.h"

namespace ss2d::chain {

bool CheckPassCourse(const ChainModels& models, const PredictState& state, const PlayerSnap& kicker,
                     const PlayerSnap& receiver, const PassCourseRequest& req,
                     CooperativeAction* out) {
  const BallModel& ball = models.ball();
  const Vector2D start = state.ball_pos;
  const Vector2D diff = req.target - start;
  const double dist = diff.Length();
  if (dist < 1e-6) return false;
  const double dir = diff.Angle();
  const double speed_max = ball.speed_max();
  const std::optional<int> fastest = ball.CyclesToTravel(dist, speed_max);
  if (!fastest) return false;
  const int first = std::max({1, *fastest, req.receiver_cycles});
  const double one_kick = OneKickSpeed(models, state, kicker, dir);
  const Vector2D unit = diff / dist;

  for (int step = first; step <= first + req.step_range; ++step) {
    const double speed = ball.FirstSpeedForDistance(dist, step);
    if (speed > speed_max) continue;
    if (speed < req.min_first_speed) break;  // slower steps only get slower
    const double receive_speed = speed * std::pow(ball.decay(), step);
    if (receive_speed > req.max_receive_speed) continue;
    const int kicks = KickCountFor(speed, one_kick, speed_max);
    if (kicks == 0) continue;
    const int horizon = step + kicks - 1 + req.opponent_margin;
    const OpponentReach reach =
        FirstOpponentReach(models, state, {start, unit * speed}, horizon + req.safety_window);
    if (reach.cycles <= horizon) {
      // A slower ball with no fewer kicks only gives the opponents more
      // time; stop unless a slower ball needs fewer kicks.
      if (kicks == 1) break;
      continue;
    }

    CooperativeAction a;
    a.kind = req.kind;
    a.pass_kind = req.pass_kind;
    a.kicker_unum = kicker.unum;
    a.receiver_unum = receiver.unum;
    a.ball_start = start;
    a.target = req.target;
    a.first_ball_speed = speed;
    a.kick_count = kicks;
    a.ball_cycles = step;
    a.duration_cycles = step + kicks - 1;
    a.opponent_margin = std::min(reach.cycles, step + kicks - 1 + 100) - (step + kicks - 1);
    a.safety = reach.cycles >= InterceptResult::kNever ? 1.0 : SafetyFromMargin(a.opponent_margin);
    *out = a;
    return true;
  }
  return false;
}

}  // namespace ss2d::chain
