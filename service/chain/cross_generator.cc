#include "service/chain/cross_generator.h"

#include <cmath>

#include "service/chain/pass_course.h"
#include "service/chain/reach_check.h"

namespace ss2d::chain {

CrossGenerator::CrossGenerator(const ChainModels& models) : CrossGenerator(models, Options()) {}

CrossGenerator::CrossGenerator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {}

void CrossGenerator::Generate(const PredictState& state, int depth,
                              std::vector<CooperativeAction>* out) const {
  if (depth >= options_.max_depth) return;
  const PlayerSnap* kicker = state.holder();
  if (kicker == nullptr) return;
  const Vector2D ball = state.ball_pos;
  if (ball.x < options_.min_ball_x || std::abs(ball.y) < options_.min_abs_y) return;
  const ServerParam& sp = models_.server();
  const Vector2D goal(sp.pitch_length * 0.5, 0.0);

  for (int i = 0; i < state.num_teammates; ++i) {
    const PlayerSnap& r = state.teammates[static_cast<size_t>(i)];
    if (r.unum <= 0 || r.unum == state.holder_unum || r.tackling) continue;
    if (r.pos.Dist(goal) > options_.max_receiver_goal_dist || r.pos.x > state.offside_line_x) {
      continue;
    }
    const Vector2D rel = r.pos - ball;
    const double base_dist = rel.Length();
    const double base_dir = rel.Angle();
    bool found = false;
    CooperativeAction best;
    CooperativeAction a;
    for (int ai = -options_.half_angles; ai <= options_.half_angles; ++ai) {
      for (int di = -options_.half_dists; di <= options_.half_dists; ++di) {
        const double dist = base_dist + di * options_.dist_step;
        if (dist < 3.0) continue;
        const Vector2D target = ball + Vector2D::Polar(dist, base_dir + ai * options_.angle_step);
        if (!InsidePitch(sp, target, 0.5)) continue;
        PassCourseRequest req;
        req.kind = ActionKind::kCross;
        req.pass_kind = PassKind::kNone;
        req.target = target;
        req.receiver_cycles = CyclesToPoint(models_, r, true, target);
        if (req.receiver_cycles >= InterceptResult::kNever) continue;
        req.step_range = options_.step_range;
        req.min_first_speed = options_.min_first_speed;
        req.max_receive_speed = sp.ball_speed_max;
        req.opponent_margin = options_.opponent_margin;
        if (CheckPassCourse(models_, state, *kicker, r, req, &a) &&
            (!found || a.opponent_margin > best.opponent_margin)) {
          best = a;
          found = true;
        }
      }
    }
    if (found) out->push_back(best);
  }
}

}  // namespace ss2d::chain
