#include "service/chain/chain_models.h"

#include <algorithm>

namespace ss2d::chain {
namespace {

InterceptEstimator::Options EstimatorOptions(int max_cycles) {
  InterceptEstimator::Options o;
  o.max_cycles = max_cycles;
  return o;
}

MatchParams WithTypes(const MatchParams& params) {
  MatchParams p = params;
  if (p.types.empty()) p.types.push_back(PlayerType{}.Derive(p.server));
  return p;
}

}  // namespace

TypeModels::TypeModels(const ServerParam& sp, const PlayerType& t)
    : type(t), body(sp, t), kick(sp, t), planner(sp, t) {
  dash_reach.assign(static_cast<size_t>(ChainModels::kMaxCycles) + 1, 0.0);
  const double accel =
      std::min(sp.max_dash_power * t.dash_power_rate * t.effort_max, sp.player_accel_max);
  double speed = 0.0;
  double dist = 0.0;
  for (size_t n = 1; n < dash_reach.size(); ++n) {
    speed = std::min(speed + accel, t.player_speed_max);
    dist += speed;
    speed *= t.player_decay;
    dash_reach[n] = dist;
  }
  KickGeometry g;
  g.player_pos = Vector2D();
  g.body = 0.0;
  g.ball_pos = Vector2D(t.player_size + sp.ball_size + 0.3 * t.kickable_margin, 0.0);
  typical_one_kick_speed = kick.BestOneKick(g, 0.0).speed;
}

ChainModels::ChainModels(const MatchParams& params)
    : params_(WithTypes(params)), ball_(params_.server) {
  bounded_.reserve(static_cast<size_t>(kMaxCycles) + 1);
  for (int h = 0; h <= kMaxCycles; ++h) {
    bounded_.push_back(std::make_unique<InterceptEstimator>(params_, EstimatorOptions(h)));
  }
  types_.reserve(params_.types.size());
  for (const PlayerType& t : params_.types) types_.emplace_back(params_.server, t);
}

const InterceptEstimator& ChainModels::intercept(int horizon) const {
  return *bounded_[static_cast<size_t>(std::clamp(horizon, 0, kMaxCycles))];
}

const TypeModels& ChainModels::type(int type_id) const {
  if (type_id >= 0 && static_cast<size_t>(type_id) < types_.size()) {
    return types_[static_cast<size_t>(type_id)];
  }
  return types_[0];
}

}  // namespace ss2d::chain
