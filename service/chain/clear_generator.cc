#include "service/chain/clear_generator.h"

#include <algorithm>
#include <cmath>

#include "service/chain/reach_check.h"

namespace ss2d::chain {

ClearGenerator::ClearGenerator(const ChainModels& models) : ClearGenerator(models, Options()) {}

ClearGenerator::ClearGenerator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {
  options_.angles = std::max(1, options_.angles);
}

void ClearGenerator::Generate(const PredictState& state, int depth,
                              std::vector<CooperativeAction>* out) const {
  if (depth >= options_.max_depth) return;
  const PlayerSnap* h = state.holder();
  if (h == nullptr) return;
  const Vector2D ball = state.ball_pos;
  bool active = ball.x < options_.max_ball_x;
  for (int i = 0; !active && i < state.num_opponents; ++i) {
    active = state.opponents[static_cast<size_t>(i)].pos.Dist(ball) < options_.pressure_dist;
  }
  if (!active) return;

  const ServerParam& sp = models_.server();
  const BallModel& ballm = models_.ball();
  bool found = false;
  CooperativeAction best;
  double best_score = 0.0;
  for (int k = 0; k < options_.angles; ++k) {
    const double dir = options_.angles == 1
                           ? 0.5 * (options_.min_angle + options_.max_angle)
                           : options_.min_angle + (options_.max_angle - options_.min_angle) * k /
                                                      (options_.angles - 1);
    const double speed = OneKickSpeed(models_, state, *h, dir);
    if (speed < options_.min_speed) continue;
    const Vector2D vel = Vector2D::Polar(speed, dir);
    const OpponentReach reach =
        FirstOpponentReach(models_, state, {ball, vel}, ChainModels::kMaxCycles);
    // The ball's end: the first opponent's control, leaving the pitch, or
    // (nearly) stopping -- whichever comes first.
    int end = std::min(reach.cycles, ChainModels::kMaxCycles);
    Vector2D p = ball;
    Vector2D v = vel;
    for (int c = 1; c <= end; ++c) {
      const Vector2D next = p + v;
      if (!InsidePitch(sp, next, 0.0) || v.Length() < 0.1) {
        end = c - 1;
        break;
      }
      p = next;
      v *= ballm.decay();
    }
    const double score = end + 0.05 * p.x;
    if (!found || score > best_score) {
      CooperativeAction a;
      a.kind = ActionKind::kClear;
      a.kicker_unum = h->unum;
      a.receiver_unum = 0;
      a.ball_start = ball;
      a.target = p;
      a.first_ball_speed = speed;
      a.kick_count = 1;
      a.ball_cycles = std::max(1, end);
      a.duration_cycles = std::max(1, end);
      a.opponent_margin = std::min(reach.cycles, 100);
      a.safety = 1.0;  // a clear gives the ball away; the evaluator prices that
      a.final_action = true;
      best = a;
      best_score = score;
      found = true;
    }
  }
  if (found) out->push_back(best);
}

}  // namespace ss2d::chain
