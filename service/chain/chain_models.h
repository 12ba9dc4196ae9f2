// ChainModels: the physics models the chain-action search uses, built once
// per match from its MatchParams.
//
// Bundles the ball model, InterceptEstimators (one per look-ahead up to
// one long enough for passes), and per player type a PlayerModel, KickModel,
// KickPlanner, a forward dash-reach table and the speed a typical one-step
// kick gives. Immutable after construction; safe to share between threads
// and between sessions of the same match.
#ifndef SS2D_SERVICE_CHAIN_CHAIN_MODELS_H_
#define SS2D_SERVICE_CHAIN_CHAIN_MODELS_H_

#include <cstddef>  // before match_params.h, which uses size_t without it
#include <memory>
#include <vector>

#include "service/params/match_params.h"
#include "service/physics/ball_model.h"
#include "service/physics/intercept_table.h"
#include "service/physics/kick_model.h"
#include "service/physics/kick_planner.h"
#include "service/physics/player_model.h"

namespace ss2d::chain {

// Everything the chain needs to know about one player type.
struct TypeModels {
  TypeModels(const ServerParam& sp, const PlayerType& t);

  PlayerType type;
  PlayerModel body;
  KickModel kick;
  KickPlanner planner;
  // dash_reach[n]: distance covered by n full-power forward dashes from
  // rest at effort_max (0 for n = 0); n up to ChainModels::kMaxCycles.
  std::vector<double> dash_reach;
  // The first ball speed one full kick gives a still ball that sits in
  // front of the body at 30 % of the kickable margin (how a received or
  // trapped ball usually lies). Used for kick counts when the exact ball
  // position relative to the kicker is not known (predicted states).
  double typical_one_kick_speed = 0.0;
};

class ChainModels {
 public:
  // Longest look-ahead (cycles) of reach checks; a 3.0 m/cycle pass covers
  // 45 m in about 45 cycles, so 50 covers every pass the generators make.
  static constexpr int kMaxCycles = 50;

  explicit ChainModels(const MatchParams& params);

  const ServerParam& server() const { return params_.server; }
  const MatchParams& params() const { return params_; }
  const BallModel& ball() const { return ball_; }
  const InterceptEstimator& intercept() const { return *bounded_.back(); }
  // An estimator that looks at most `horizon` cycles ahead (clamped to
  // 0..kMaxCycles): a reach check only needs "by cycle h or not", and the
  // estimator's cost grows with its look-ahead.
  const InterceptEstimator& intercept(int horizon) const;
  // The models of type `type_id`; the default type when unknown.
  const TypeModels& type(int type_id) const;

 private:
  MatchParams params_;
  BallModel ball_;
  // bounded_[h] looks h cycles ahead.
  std::vector<std::unique_ptr<InterceptEstimator>> bounded_;
  std::vector<TypeModels> types_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_CHAIN_MODELS_H_
