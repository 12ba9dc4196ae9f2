// FieldEvaluator: the value of the state a chain leads to; the search
// maximises it.
//
// DefaultFieldEvaluator is agent2d's SampleFieldEvaluator (ball x +
// closeness to their goal + a bonus when the holder could shoot from
// there), optionally with x capped and a term for the goal mouth's angle
// from the ball, and with Cyrus-style additions: a danger penalty for
// opponents near the final ball position (table by distance, scaled by
// field third), a risk penalty from the chain's success probability, and a
// small time cost. Weights live in Options. Implementations are immutable
// and thread-safe.
#ifndef SS2D_SERVICE_CHAIN_FIELD_EVALUATOR_H_
#define SS2D_SERVICE_CHAIN_FIELD_EVALUATOR_H_

#include <array>

#include "service/chain/chain_models.h"
#include "service/chain/cooperative_action.h"
#include "service/chain/predict_state.h"

namespace ss2d::chain {

// What the evaluator may know about the chain that led to a state.
struct ChainSummary {
  int length = 0;
  // Product of the actions' safety estimates.
  double safety = 1.0;
  // The chain's last action (nullptr for the root).
  const CooperativeAction* last = nullptr;
};

class FieldEvaluator {
 public:
  virtual ~FieldEvaluator() = default;
  virtual double Evaluate(const PredictState& state, const ChainSummary& chain) const = 0;
};

class DefaultFieldEvaluator : public FieldEvaluator {
 public:
  struct Options {
    // HB: value = ball.x + max(0, 40 - dist(ball, their goal)).
    double x_weight = 1.0;
    double goal_dist_weight = 1.0;
    double goal_dist_range = 40.0;
    // A state with the ball in their goal (HB: 1e7), multiplied by the
    // chain's safety. Scaled down from HB so that safety still ranks shots.
    double goal_value = 1000.0;
    // HB adds 1e6 when the holder can shoot from its position
    // (can_shoot_from) and 5e5 more when the holder is self; kept below
    // goal_value here.
    double shootable_bonus = 30.0;
    double shootable_self_bonus = 15.0;
    // can_shoot_from (HB field_analyzer): within shoot_max_dist of the goal
    // and some ray across the mouth at least shoot_min_gap degrees from
    // every opponent (20 for self, 15 for a teammate in HB).
    double shoot_max_dist = 17.0;
    double shoot_min_gap_self = 20.0;
    double shoot_min_gap_teammate = 15.0;
    // Possession given away (clear, or no holder): subtracted (ours).
    double lost_ball_penalty = 20.0;
    // Danger by the nearest opponent's distance to the ball, floor(metres)
    // -> penalty (CB action_chain_graph: [20,10,5,3,2,1,0]), scaled x1 when
    // the ball is behind x = -20, x0.5 behind x = 20, x0.25 beyond.
    std::array<double, 7> danger_table = {20.0, 10.0, 5.0, 3.0, 2.0, 1.0, 0.0};
    double danger_back_x = -20.0;
    double danger_mid_x = 20.0;
    double danger_mid_scale = 0.5;
    double danger_front_scale = 0.25;
    // Subtracted risk_weight * (1 - chain safety) (ours; CT multiplies the
    // value by 0.7 / 0.85 for reachable balls instead).
    double risk_weight = 40.0;
    // Subtracted per cycle the chain takes (CT: spend_time / 10).
    double time_weight = 0.1;
    // The ball-x term counts x only up to x_cap (metres; beyond the pitch
    // = off, HB). agent2d's value ranks the corner of their by-line (52,
    // 17: 75) above the penalty spot (41.5, 0: 70.5) and the edge of the box
    // (34, 9: 53), so a chain held the ball at the by-line (session 12:
    // 1328 of 2167 decisions within 25 m of their goal were holds at x
    // 50-55, |y| 15-20) with its forwards 15-20 m behind it.
    double x_cap = 1e9;
    // Added goal_angle_weight x the goal mouth's angle (degrees, posts
    // to posts: TheirGoalMouthAngle) seen from the ball, when we hold it:
    // a shot's chance grows with the angle (the corner of the by-line,
    // 51 / 17: 5 degrees; the penalty spot: 65; the edge of the box,
    // centre: 46). 0 = off (HB). Session 13, x_cap 36 and weight 0.5
    // with chain_stay's settings (strategies/chain_central.textproto), 15
    // matches alone:
    // kicks in their box 96 -> 10 a match, shots 0.2 -> 0.8, conceded
    // 4.40 (main the same day: 5.88 over 8).
    double goal_angle_weight = 0.0;
  };

  explicit DefaultFieldEvaluator(const ChainModels& models);
  DefaultFieldEvaluator(const ChainModels& models, const Options& options);

  double Evaluate(const PredictState& state, const ChainSummary& chain) const override;

  // agent2d's can_shoot_from for a player at `from` (self or teammate).
  bool CanShootFrom(const PredictState& state, const Vector2D& from, bool self) const;

 private:
  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_FIELD_EVALUATOR_H_
