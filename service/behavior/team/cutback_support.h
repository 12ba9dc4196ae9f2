// CutbackSupport: who of us runs to the spots a holder wide at their
// by-line can pass back to, and where those spots are.
//
// Active while the ball (where our receiver gets it) is at x >=
// SupportOptions::cutback_min_ball_x with |y| >= cutback_min_ball_abs_y.
// The spots, in order: the cut-back spot (ball x - cutback_back_dist,
// ball y * cutback_y_share) and, with cutback_supporters 2, the far side of
// the penalty spot (cutback_far_x, cutback_far_abs_y across from the ball's
// side); each kept onside (offside_margin) and inside the pitch
// (pitch_inset). The candidates are self and the teammates with unums
// 6-11 (midfielders, wingers, forwards) other than the ball's receiver;
// spot by spot, the candidate nearest it takes it (ties: the lower unum),
// from the world's positions, so teammates deciding from similar worlds
// agree. Immutable; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_CUTBACK_SUPPORT_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_CUTBACK_SUPPORT_H_

#include <optional>
#include <vector>

#include "service/behavior/skills/decision_context.h"
#include "service/behavior/team/off_ball_movement.h"

namespace ss2d {

class CutbackSupport {
 public:
  explicit CutbackSupport(const SupportOptions& options = {}) : options_(options) {}

  // The spots for a ball at `ball_at` (empty when not active).
  std::vector<Vector2D> Spots(const WorldState& w, const ServerParam& sp,
                              const Vector2D& ball_at) const;
  // Self's spot, when self is one of the supporters. `receiver_index` is
  // the ball's receiver in WorldState::teammates (-1: none of them).
  std::optional<Vector2D> Target(const DecisionContext& ctx, const Vector2D& ball_at,
                                 int receiver_index) const;

 private:
  SupportOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_CUTBACK_SUPPORT_H_
