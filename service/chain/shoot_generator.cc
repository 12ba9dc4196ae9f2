#include "service/chain/shoot_generator.h"

#include <algorithm>
#include <cmath>

#include "service/chain/reach_check.h"

namespace ss2d::chain {
ShootGenerator::ShootGenerator(const ChainModels& models) : ShootGenerator(models, Options()) {}

ShootGenerator::ShootGenerator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {
  options_.points = std::max(1, options_.points);
}

void ShootGenerator::Generate(const PredictState& state, int depth,
                              std::vector<CooperativeAction>* out) const {
  if (depth >= options_.max_depth) return;
  const PlayerSnap* h = state.holder();
  if (h == nullptr) return;
  const ServerParam& sp = models_.server();
  const BallModel& ballm = models_.ball();
  const double goal_x = sp.pitch_length * 0.5;
  const Vector2D ball = state.ball_pos;
  const double goal_dist = ball.Dist(Vector2D(goal_x, 0.0));
  if (goal_dist > options_.max_dist || ball.x >= goal_x) return;

  const double half = sp.goal_width * 0.5 - std::min(1.5, 0.6 + 0.042 * goal_dist);
  const double need_speed = std::max(options_.min_speed, (goal_dist + 5.0) * (1.0 - ballm.decay()));
  // Ties between equally safe shots go to the target farthest (in angle)
  // from the goalie.
  const PlayerSnap* goalie = nullptr;
  for (int i = 0; i < state.num_opponents; ++i) {
    if (state.opponents[static_cast<size_t>(i)].goalie)
      goalie = &state.opponents[static_cast<size_t>(i)];
  }
  auto goalie_angle = [&](const Vector2D& target) {
    if (goalie == nullptr) return -std::abs(target.y);
    return std::abs(AngleDiff((target - ball).Angle(), (goalie->pos - ball).Angle()));
  };
  bool found = false;
  double best_angle = 0.0;
  CooperativeAction best;
  for (int k = 0; k < options_.points; ++k) {
    const double y = options_.points == 1 ? 0.0 : -half + 2.0 * half * k / (options_.points - 1);
    const Vector2D target(goal_x, y);
    const Vector2D diff = target - ball;
    const double dist = diff.Length();
    const double dir = diff.Angle();
    const double one = OneKickSpeed(models_, state, *h, dir);
    for (int variant = 0; variant < 2; ++variant) {
      const double speed = variant == 0 ? one : ballm.speed_max();
      if (variant == 1 && one >= ballm.speed_max() - 1e-9) break;
      if (speed < need_speed) continue;
      const int kicks = KickCountFor(speed, one, ballm.speed_max());
      if (kicks == 0) continue;
      const std::optional<int> cycles = ballm.CyclesToTravel(dist, speed);
      if (!cycles) continue;
      const int horizon = *cycles + kicks - 1 + options_.opponent_margin;
      const OpponentReach reach = FirstOpponentReach(models_, state, {ball, diff * (speed / dist)},
                                                     horizon + kSafetyWindow);
      if (reach.cycles <= horizon) continue;
      CooperativeAction a;
      a.kind = ActionKind::kShoot;
      a.kicker_unum = h->unum;
      a.receiver_unum = 0;
      a.ball_start = ball;
      a.target = target;
      a.first_ball_speed = speed;
      a.kick_count = kicks;
      a.ball_cycles = *cycles;
      a.duration_cycles = *cycles + kicks - 1;
      a.opponent_margin = std::min(reach.cycles - (*cycles + kicks - 1), 100);
      a.safety =
          reach.cycles >= InterceptResult::kNever ? 1.0 : SafetyFromMargin(a.opponent_margin);
      a.final_action = true;
      const double angle = goalie_angle(target);
      const bool better = !found || a.opponent_margin > best.opponent_margin ||
                          (a.opponent_margin == best.opponent_margin &&
                           (a.kick_count < best.kick_count ||
                            (a.kick_count == best.kick_count && angle > best_angle)));
      if (better) {
        best = a;
        best_angle = angle;
        found = true;
      }
    }
  }
  if (found) out->push_back(best);
}

}  // namespace ss2d::chain
