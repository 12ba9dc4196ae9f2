// OffBallMovement: where a player without the ball goes while we attack.
//
// The interface takes the formation home and returns the target; the
// default SupportPositioner looks for open space for a pass around the
// home: candidate points on a grid within `search_radius`, scored by how
// open the pass lane from the ball is (distance of opponents from the
// segment and from the point), forward progress, and distance from home;
// candidates beyond the offside line (minus a margin), outside the pitch,
// or too close to / too far from the ball are dropped. Immutable;
// thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_OFF_BALL_MOVEMENT_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_OFF_BALL_MOVEMENT_H_

#include "service/behavior/skills/decision_context.h"

namespace ss2d {

class OffBallMovement {
 public:
  virtual ~OffBallMovement() = default;
  // The target of self given its formation `home` when our team has the
  // ball (or will get it) at `ball_at`.
  virtual Vector2D SupportTarget(const DecisionContext& ctx, const Vector2D& home,
                                 const Vector2D& ball_at) const = 0;
};

struct SupportOptions {
  double search_radius = 7.0;  // metres around home
  double grid_step = 3.5;
  double min_ball_dist = 6.0;  // a pass shorter than this gains nothing
  double max_ball_dist = 32.0;
  double offside_margin = 1.0;
  double pitch_inset = 2.0;
  // Weights: lane openness (per metre, capped at lane_cap), progress (per
  // metre of x), distance from home (per metre).
  double lane_weight = 1.0;
  double lane_cap = 6.0;
  double progress_weight = 0.15;
  double home_weight = 0.25;
  // Cut-back support (CutbackSupport): while we attack with the ball at
  // x >= cutback_min_ball_x and |y| >= cutback_min_ball_abs_y (wide at
  // their by-line), the midfielder, winger or forward (unums 6-11, not the
  // ball's receiver) nearest each spot runs to it: the cut-back spot (ball
  // x - cutback_back_dist, ball y * cutback_y_share), then, with
  // cutback_supporters 2, the far side of the penalty spot (cutback_far_x,
  // cutback_far_abs_y across from the ball's side). Session 20: with the
  // ball at x > 30, |y| > 15 (92-142 of our on-ball decisions a match, 4 a
  // match nearer the middle) the holder had 0.07 teammates within 15 m;
  // from x 30 (rules_cutback, 10 matches) 1.7 of ours stood in their box
  // then, the holder passed 9.5 times a match from the corner, shot 0.4
  // times a match and conceded 2.40 (the default 2.30 over 60). Sessions
  // 24-25 (rules_nearpost): the first spot at the near post (ball x - 3,
  // 0.45 ball y), where the centre forward had scored most of our goals
  // from the winger's pass; over 70 matches beside 70 of the default it
  // nearly tripled our goals and is the default since session 25
  // (docs/TEAM.md; rules_s24 is the old default). Beyond the pitch = off.
  double cutback_min_ball_x = 30.0;
  double cutback_min_ball_abs_y = 12.0;
  double cutback_back_dist = 3.0;
  double cutback_y_share = 0.45;
  int cutback_supporters = 2;
  double cutback_far_x = 41.5;
  double cutback_far_abs_y = 4.0;
};

class SupportPositioner : public OffBallMovement {
 public:
  explicit SupportPositioner(const SupportOptions& options = {}) : options_(options) {}
  Vector2D SupportTarget(const DecisionContext& ctx, const Vector2D& home,
                         const Vector2D& ball_at) const override;

 private:
  SupportOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_OFF_BALL_MOVEMENT_H_
