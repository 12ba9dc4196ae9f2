// HoldBall: keep the ball in the kickable area, on the side away from the
// nearest opponent, for one more cycle.
//
// Candidate ball positions for the next cycle lie on a polar grid around
// self's inertia point (inside the kickable area, clear of the body). The
// kick that puts the ball there (KickModel::KickForVelocity) must exist;
// the candidate's score is its distance from the opponents' next
// positions, minus a penalty near the touch lines. When the ball already
// stays kickable and no opponent is within `safe_dist`, the player turns
// toward `face` instead of kicking. Pure function; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_HOLD_BALL_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_HOLD_BALL_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct HoldBallOptions {
  // Grid: rings between body + margin and kickable - margin, angles.
  int rings = 3;
  int angles = 16;
  double body_margin = 0.15;
  double edge_margin = 0.2;
  // No opponent within this (metres): just turn, the ball is safe.
  double safe_dist = 4.0;
  // Keep the ball this far inside the pitch (metres).
  double pitch_margin = 1.0;
};

// The command for this cycle, or nullopt when the ball is not kickable.
std::optional<BodyCmd> HoldBallCmd(const DecisionContext& ctx, const Vector2D& face,
                                   const HoldBallOptions& options = {});

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_HOLD_BALL_H_
