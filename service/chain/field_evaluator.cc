#include "service/chain/field_evaluator.h"

#include <algorithm>
#include <cmath>

#include "service/params/pitch_geometry.h"

namespace ss2d::chain {

DefaultFieldEvaluator::DefaultFieldEvaluator(const ChainModels& models)
    : DefaultFieldEvaluator(models, Options()) {}

DefaultFieldEvaluator::DefaultFieldEvaluator(const ChainModels& models, const Options& options)
    : models_(models), options_(options) {}

bool DefaultFieldEvaluator::CanShootFrom(const PredictState& state, const Vector2D& from,
                                         bool self) const {
  const ServerParam& sp = models_.server();
  const double goal_x = sp.pitch_length * 0.5;
  if (from.Dist(Vector2D(goal_x, 0.0)) > options_.shoot_max_dist || from.x >= goal_x) return false;
  const double half = sp.goal_width * 0.5 - 0.5;
  const double left = (Vector2D(goal_x, -half) - from).Angle();
  const double right = (Vector2D(goal_x, half) - from).Angle();
  const double width = std::abs(AngleDiff(right, left));
  const double step = std::max(2.0, width / 10.0);
  const double need = self ? options_.shoot_min_gap_self : options_.shoot_min_gap_teammate;
  for (double a = 0.0; a <= width + 1e-9; a += step) {
    const double ray = NormalizeAngle(left + (AngleDiff(right, left) >= 0 ? a : -a));
    double gap = 180.0;
    for (int i = 0; i < state.num_opponents; ++i) {
      const PlayerSnap& o = state.opponents[static_cast<size_t>(i)];
      const Vector2D rel = o.pos - from;
      const double d = rel.Length();
      if (d > 20.0 || d < 1e-6) continue;
      const double control = models_.type(o.type_id).type.kickable_area;
      const double hide = RadToDeg(std::asin(std::min(1.0, control / d)));
      gap = std::min(gap, std::abs(AngleDiff(rel.Angle(), ray)) - hide);
    }
    if (gap >= need) return true;
  }
  return false;
}

double DefaultFieldEvaluator::Evaluate(const PredictState& state, const ChainSummary& chain) const {
  const ServerParam& sp = models_.server();
  const Vector2D goal(sp.pitch_length * 0.5, 0.0);
  const double time_cost = options_.time_weight * state.spent_cycles;
  if (state.goal_scored) return options_.goal_value * chain.safety - time_cost;

  const Vector2D ball = state.ball_pos;
  double value =
      options_.x_weight * std::min(ball.x, options_.x_cap) +
      options_.goal_dist_weight * std::max(0.0, options_.goal_dist_range - ball.Dist(goal));
  value -= options_.risk_weight * (1.0 - chain.safety) + time_cost;

  const PlayerSnap* holder = state.holder();
  if (holder == nullptr) return value - options_.lost_ball_penalty;

  if (options_.goal_angle_weight != 0.0) {
    value += options_.goal_angle_weight * TheirGoalMouthAngle(models_.server(), ball);
  }
  const bool self = holder->unum == state.self_unum;
  if (CanShootFrom(state, holder->pos, self)) {
    value += options_.shootable_bonus + (self ? options_.shootable_self_bonus : 0.0);
  }
  double nearest = 1e9;
  for (int i = 0; i < state.num_opponents; ++i) {
    nearest = std::min(nearest, state.opponents[static_cast<size_t>(i)].pos.Dist(ball));
  }
  const size_t idx = static_cast<size_t>(
      std::clamp(std::floor(nearest), 0.0, static_cast<double>(options_.danger_table.size() - 1)));
  const double scale = ball.x < options_.danger_back_x  ? 1.0
                       : ball.x < options_.danger_mid_x ? options_.danger_mid_scale
                                                        : options_.danger_front_scale;
  value -= scale * options_.danger_table[idx];
  return value;
}

}  // namespace ss2d::chain
